//! [`Robot`]: a spawned wheeled robot (differential drive or skid steer), stepped with the
//! world.
//!
//! Each side has one motor command; every driven wheel on that side tracks it with its own
//! motor and tyre (a skid steer's two wheels per side therefore each scrub sideways when it
//! turns, which is what makes its effective track wider than the geometric one). Each side has
//! one encoder, fed by the mean spin of that side's wheels, as a skid-steer controller averages
//! its side's encoders; with one wheel per side that is the wheel's own spin.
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
use crate::urdf::{RobotModel, Side};

/// A robot in a [`World`]: its rapier body, wheel states, encoders and odometry.
#[derive(Debug, Clone)]
pub struct Robot {
    body: RigidBodyHandle,
    model: RobotModel,
    drive: ResolvedDrive,
    calibration: OdometryCalibration,
    motors: [MotorReference; 2],
    /// Per driven wheel (the model's `wheels` order).
    spins: Vec<f64>,
    /// Index of each driven wheel's side (0 left, 1 right).
    sides: Vec<usize>,
    contacts: Option<Vec<WheelContact>>,
    /// Wheel contact offsets from the centre of mass (world) and heading (cos, sin) when the
    /// step began.
    before_step: Option<(Vec<[f64; 2]>, [f64; 2])>,
    encoders: [WheelEncoder; 2],
    odometry: DiffDriveOdometry,
    slip: SlipStats,
    warm: WarmStart,
    casters: Vec<CasterContact>,
}

/// The previous step's impulses, the next solve's starting point.
#[derive(Debug, Clone, Default, PartialEq)]
struct WarmStart {
    motor: Vec<f64>,
    tyre: Vec<[f64; 2]>,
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
        let n = model.wheels.len();
        let sides = model
            .wheels
            .iter()
            .map(|w| match w.side {
                Side::Left => 0,
                Side::Right => 1,
            })
            .collect();
        Ok(Robot {
            body,
            model: model.clone(),
            drive,
            calibration: cal,
            motors: [MotorReference::default(); 2],
            spins: vec![0.0; n],
            sides,
            contacts: None,
            before_step: None,
            encoders: [WheelEncoder::new(cal.ticks_per_rev); 2],
            odometry,
            slip: SlipStats::default(),
            warm: WarmStart {
                motor: vec![0.0; n],
                tyre: vec![[0.0; 2]; n],
            },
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
        let specs = &self.model.wheels;
        let sides = &self.sides;
        let motors = &mut self.motors;
        let ramped = [
            motors[0].ramp(d.max_spin_acceleration * dt),
            motors[1].ramp(d.max_spin_acceleration * dt),
        ];
        let mut wheels: Vec<WheelContact> = (0..specs.len())
            .map(|i| {
                let w = &specs[i];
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
                    spin_ref: ramped[sides[i]],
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
            })
            .collect();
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
        self.keep_solution(wheels, forward);
        let rb = self.rigid_body_mut(world)?;
        rb.set_linvel(Vector::new(chassis.v[0] as f32, chassis.v[1] as f32), true);
        rb.set_angvel(chassis.omega as f32, true);
        Ok(())
    }

    /// Keeps a solved step's wheel spins, contact offsets and impulses (the next step's warm
    /// start) and the contacts themselves.
    fn keep_solution(&mut self, wheels: Vec<WheelContact>, forward: [f64; 2]) {
        self.spins = wheels.iter().map(|w| w.spin).collect();
        self.before_step = Some((wheels.iter().map(|w| w.r).collect(), forward));
        self.warm = WarmStart {
            motor: wheels.iter().map(|w| w.motor_impulse).collect(),
            tyre: wheels.iter().map(|w| w.tyre_impulse).collect(),
        };
        self.contacts = Some(wheels);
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
        let side_spins = self.wheel_spins();
        for (side, spin) in side_spins.into_iter().enumerate() {
            self.encoders[side].advance(spin, dt);
        }
        for (i, w) in self.model.wheels.iter().enumerate() {
            let radius = w.radius;
            if let Some((r, f)) = &self.before_step {
                let u = [v[0] - omega * r[i][1], v[1] + omega * r[i][0]];
                let ground = (u[0] * f[0] + u[1] * f[1]) * dt;
                let sideways = (-u[0] * f[1] + u[1] * f[0]) * dt;
                let saturated = self.contacts.as_ref().is_some_and(|k| k[i].saturated());
                self.slip.record(
                    self.sides[i],
                    self.spins[i] * radius * dt,
                    ground,
                    sideways,
                    saturated,
                );
            }
        }
        if self.before_step.take().is_some() {
            self.slip.steps += 1;
        }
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
        self.warm.tyre.iter_mut().for_each(|t| *t = [0.0; 2]);
        for c in &mut self.casters {
            c.impulse = [0.0; 2];
        }
        Ok(())
    }

    /// Encoder counts `[left, right]`.
    pub fn encoder_ticks(&self) -> [i64; 2] {
        [self.encoders[0].ticks(), self.encoders[1].ticks()]
    }

    /// Wheel spins `[left, right]`, rad/s: each side's mean (a differential drive's wheels
    /// themselves).
    pub fn wheel_spins(&self) -> [f64; 2] {
        let mut out = [0.0; 2];
        for (side, slot) in out.iter_mut().enumerate() {
            let on: Vec<f64> = (0..self.spins.len())
                .filter(|&i| self.sides[i] == side)
                .map(|i| self.spins[i])
                .collect();
            // One wheel: its spin exactly (no arithmetic, so a differential drive is what it
            // always was).
            *slot = match on.as_slice() {
                [one] => *one,
                many => many.iter().sum::<f64>() / many.len() as f64,
            };
        }
        out
    }

    /// Every driven wheel's spin, rad/s, in the model's `wheels` order.
    pub fn all_wheel_spins(&self) -> &[f64] {
        &self.spins
    }

    /// The last step's wheel contacts (impulses, friction bounds), in the model's `wheels`
    /// order; `None` before the first.
    pub fn last_contacts(&self) -> Option<&[WheelContact]> {
        self.contacts.as_deref()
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
