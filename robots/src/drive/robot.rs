//! [`Robot`]: a spawned differential-drive robot, stepped with the world.
//!
//! Per physics step the caller does `robot.pre_step(&mut world)` (ramp the motor references,
//! solve motors + tyres + casters against the chassis velocity, write the new velocity into
//! rapier), then `world.step()` (rapier integrates and resolves contacts with walls, doors and
//! people), then `robot.post_step(&world)` (advance the wheel encoders by the wheels' spin and
//! integrate the odometry). [`Robot::step`] does the three for a single-robot world.

use rapier2d::prelude::*;
use world::{Pose2, World};

use super::chassis::insert_chassis;
use super::config::{DriveConfig, ResolvedDrive};
use super::motor::{MotorReference, cap_pair};
use super::slip::SlipStats;
use super::tyre::{CasterContact, ChassisState, WheelContact, creep_compliance, solve_contacts};
use crate::error::RobotError;
use crate::odometry::{DiffDriveOdometry, OdometryCalibration, WheelEncoder};
use crate::urdf::RobotModel;

/// A robot in a [`World`]: its rapier body, wheel states, encoders and odometry.
#[derive(Debug, Clone)]
pub struct Robot {
    body: RigidBodyHandle,
    model: RobotModel,
    drive: ResolvedDrive,
    calibration: OdometryCalibration,
    motors: [MotorReference; 2],
    spins: [f64; 2],
    contacts: Option<[WheelContact; 2]>,
    /// Wheel contact offsets from the centre of mass (world) and heading (cos, sin) when the
    /// step began.
    before_step: Option<([[f64; 2]; 2], [f64; 2])>,
    encoders: [WheelEncoder; 2],
    odometry: DiffDriveOdometry,
    slip: SlipStats,
    warm: WarmStart,
    casters: Vec<CasterContact>,
}

/// The previous step's impulses, the next solve's starting point.
#[derive(Debug, Clone, Default, PartialEq)]
struct WarmStart {
    motor: [f64; 2],
    tyre: [[f64; 2]; 2],
}

impl Robot {
    /// Inserts the robot's chassis into `world` at `true_pose` (base link pose, world frame),
    /// wheels at rest, odometry at the odom origin.
    pub fn spawn(
        world: &mut World,
        model: &RobotModel,
        true_pose: Pose2,
        config: &DriveConfig,
    ) -> Result<Robot, RobotError> {
        let drive = config.resolve(model)?;
        if !true_pose.is_finite() {
            return Err(RobotError::invalid(
                "<spawn>",
                "true_pose",
                "finite x, y, yaw",
                format!("{true_pose:?}"),
            ));
        }
        let body = insert_chassis(world, model, true_pose, config.body_friction);
        let cal = config.odometry;
        let mut odometry = DiffDriveOdometry::new(
            model.wheel_radius * cal.wheel_radius_factor,
            model.wheel_separation * cal.wheel_separation_factor,
            cal.ticks_per_rev,
        );
        // Latch the encoders' zero counts now, so the first step's roll is integrated too
        // (latching after the first step lost it: ~1 tick of yaw when spinning up).
        odometry.update([0, 0]);
        Ok(Robot {
            body,
            model: model.clone(),
            drive,
            calibration: cal,
            motors: [MotorReference::default(); 2],
            spins: [0.0; 2],
            contacts: None,
            before_step: None,
            encoders: [WheelEncoder::new(cal.ticks_per_rev); 2],
            odometry,
            slip: SlipStats::default(),
            warm: WarmStart::default(),
            casters: vec![
                CasterContact {
                    r: [0.0; 2],
                    max_impulse: 0.0,
                    impulse: [0.0; 2],
                };
                model.casters.len()
            ],
        })
    }

    /// The chassis' rigid body (exclude it from the robot's own LiDAR scan).
    pub fn body(&self) -> RigidBodyHandle {
        self.body
    }

    /// The robot description it was spawned from.
    pub fn model(&self) -> &RobotModel {
        &self.model
    }

    /// The drive configuration with defaults resolved.
    pub fn drive(&self) -> &ResolvedDrive {
        &self.drive
    }

    /// Commands wheel spins `[left, right]`, rad/s (positive rolls forward), capped at the
    /// maximum wheel speed keeping their ratio.
    pub fn set_wheel_targets(&mut self, left: f64, right: f64) {
        let (l, r) = cap_pair(left, right, self.drive.max_spin);
        self.motors[0].target = if l.is_finite() { l } else { 0.0 };
        self.motors[1].target = if r.is_finite() { r } else { 0.0 };
    }

    /// Commands a body twist: forward speed `v` (m/s) and yaw rate `omega` (rad/s), turned into
    /// wheel spins with the geometry the robot BELIEVES (calibration factors applied), as its
    /// own base controller would.
    pub fn set_twist(&mut self, v: f64, omega: f64) {
        let r = self.model.wheel_radius * self.calibration.wheel_radius_factor;
        let b = self.model.wheel_separation * self.calibration.wheel_separation_factor;
        self.set_wheel_targets((v - omega * b / 2.0) / r, (v + omega * b / 2.0) / r);
    }

    /// Applies the motor and tyre impulses for the coming physics step (see the module docs).
    pub fn pre_step(&mut self, world: &mut World) -> Result<(), RobotError> {
        let dt = world.dt();
        let d = self.drive;
        let rb = self.rigid_body(world)?;
        let pose = *rb.position();
        let (yaw_s, yaw_c) = (pose.rotation.sin() as f64, pose.rotation.cos() as f64);
        let origin = [pose.translation.x as f64, pose.translation.y as f64];
        let to_world = |x: f64, y: f64| {
            [
                origin[0] + yaw_c * x - yaw_s * y,
                origin[1] + yaw_s * x + yaw_c * y,
            ]
        };
        let [cx, cy] = self.model.center_of_mass;
        let com = to_world(cx, cy);
        let v = rb.linvel();
        let mut chassis = ChassisState {
            v: [v.x as f64, v.y as f64],
            omega: rb.angvel() as f64,
            inv_mass: 1.0 / self.model.mass,
            inv_inertia: 1.0 / self.model.yaw_inertia,
        };
        let forward = [yaw_c, yaw_s];
        let specs = [&self.model.left_wheel, &self.model.right_wheel];
        let mut wheels: [WheelContact; 2] = std::array::from_fn(|i| {
            let w = specs[i];
            let at = to_world(w.x, w.y);
            let mu = world.friction_at(at[0], at[1]);
            let r = [at[0] - com[0], at[1] - com[1]];
            let u = chassis.point_velocity(r);
            let ground = u[0] * forward[0] + u[1] * forward[1];
            WheelContact {
                r,
                forward,
                radius: w.radius,
                inv_wheel_inertia: 1.0 / d.wheel_inertia,
                spin: self.spins[i],
                spin_ref: self.motors[i].ramp(d.max_spin_acceleration * dt),
                max_motor_impulse: d.max_torque * dt,
                max_tyre_impulse: mu * d.wheel_load * dt,
                motor_impulse: self.warm.motor[i],
                tyre_impulse: self.warm.tyre[i],
                long_compliance: creep_compliance(
                    d.longitudinal_stiffness,
                    ground,
                    self.spins[i] * w.radius,
                    d.wheel_load,
                    dt,
                ),
            }
        });
        // The caster contacts persist between steps: their impulses are the warm start.
        for (c, p) in self.casters.iter_mut().zip(&self.model.casters) {
            let at = to_world(p[0], p[1]);
            c.r = [at[0] - com[0], at[1] - com[1]];
            c.max_impulse = d.caster_rolling_resistance * d.caster_load * dt;
        }
        solve_contacts(
            &mut chassis,
            &mut wheels,
            &mut self.casters,
            d.solver_iterations,
        );
        self.spins = [wheels[0].spin, wheels[1].spin];
        self.contacts = Some(wheels);
        self.before_step = Some(([wheels[0].r, wheels[1].r], forward));
        self.warm = WarmStart {
            motor: [wheels[0].motor_impulse, wheels[1].motor_impulse],
            tyre: [wheels[0].tyre_impulse, wheels[1].tyre_impulse],
        };
        let rb = self.rigid_body_mut(world)?;
        rb.set_linvel(Vector::new(chassis.v[0] as f32, chassis.v[1] as f32), true);
        rb.set_angvel(chassis.omega as f32, true);
        Ok(())
    }

    /// Advances the encoders and odometry over the step the world just took, and books the
    /// slip: each wheel's rolled distance against the ground motion of its contact point, from
    /// the velocity rapier integrated (after its contacts) at the step's starting pose, which
    /// is how rapier moved the body (`x += v dt`), in f64 and free of position rounding.
    pub fn post_step(&mut self, world: &World) -> Result<(), RobotError> {
        let dt = world.dt();
        let rb = self.rigid_body(world)?;
        let (v, omega) = (rb.linvel(), rb.angvel() as f64);
        let v = [v.x as f64, v.y as f64];
        let radii = [self.model.left_wheel.radius, self.model.right_wheel.radius];
        for (i, radius) in radii.into_iter().enumerate() {
            self.encoders[i].advance(self.spins[i], dt);
            if let Some((r, f)) = self.before_step {
                let u = [v[0] - omega * r[i][1], v[1] + omega * r[i][0]];
                let ground = (u[0] * f[0] + u[1] * f[1]) * dt;
                let sideways = (-u[0] * f[1] + u[1] * f[0]) * dt;
                let saturated = self.contacts.is_some_and(|k| k[i].saturated());
                self.slip
                    .record(i, self.spins[i] * radius * dt, ground, sideways, saturated);
            }
        }
        self.before_step = None;
        self.odometry.update(self.encoder_ticks());
        Ok(())
    }

    /// `pre_step`, `world.step()`, `post_step`: one physics step of a one-robot world.
    pub fn step(&mut self, world: &mut World) -> Result<(), RobotError> {
        self.pre_step(world)?;
        world.step();
        self.post_step(world)
    }

    /// The base link's true pose in the world frame.
    pub fn true_pose(&self, world: &World) -> Result<Pose2, RobotError> {
        Ok(Pose2::from_physics(self.rigid_body(world)?.position()))
    }

    /// The odometry's pose in the odom frame (origin = spawn pose).
    pub fn odom_pose(&self) -> Pose2 {
        self.odometry.pose()
    }

    /// The LiDAR's true pose in the world frame and whether it is mounted upside down.
    pub fn laser_pose(&self, world: &World) -> Result<(Pose2, bool), RobotError> {
        let (x, y, yaw) = self.model.laser_mount.planar();
        let base = self.true_pose(world)?;
        Ok((
            base.compose(&Pose2::new(x, y, yaw)),
            self.model.laser_mount.inverted(),
        ))
    }

    /// Kidnaps the robot: moves the chassis to `true_pose` at rest. Wheels, encoders and
    /// odometry are untouched (a lifted robot's encoders do not see the lift).
    pub fn teleport(&mut self, world: &mut World, true_pose: Pose2) -> Result<(), RobotError> {
        world.teleport(self.body, true_pose)?;
        // The chassis is at rest now: last step's ground impulses no longer apply.
        self.warm.tyre = [[0.0; 2]; 2];
        for c in &mut self.casters {
            c.impulse = [0.0; 2];
        }
        Ok(())
    }

    /// Encoder counts `[left, right]`.
    pub fn encoder_ticks(&self) -> [i64; 2] {
        [self.encoders[0].ticks(), self.encoders[1].ticks()]
    }

    /// Wheel spins `[left, right]`, rad/s.
    pub fn wheel_spins(&self) -> [f64; 2] {
        self.spins
    }

    /// The last step's wheel contacts (impulses, friction bounds), `None` before the first.
    pub fn last_contacts(&self) -> Option<&[WheelContact; 2]> {
        self.contacts.as_ref()
    }

    /// Accumulated wheel-versus-ground travel.
    pub fn slip(&self) -> &SlipStats {
        &self.slip
    }

    fn rigid_body<'w>(&self, world: &'w World) -> Result<&'w RigidBody, RobotError> {
        world
            .physics()
            .bodies
            .get(self.body)
            .ok_or_else(|| RobotError::BodyMissing(format!("{:?}", self.body)))
    }

    fn rigid_body_mut<'w>(&self, world: &'w mut World) -> Result<&'w mut RigidBody, RobotError> {
        world
            .physics_mut()
            .bodies
            .get_mut(self.body)
            .ok_or_else(|| RobotError::BodyMissing(format!("{:?}", self.body)))
    }
}
