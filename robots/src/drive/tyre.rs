//! The wheel-ground contact solve: motors, tyres and casters as velocity constraints with
//! bounded impulses, solved together by projected Gauss-Seidel once per physics step.
//!
//! # Model
//! The chassis is a planar rigid body (mass `m`, yaw inertia `I` about its centre of mass).
//! Each drive wheel `i` has a spin `w_i` (rad/s), radius `R`, spin inertia `J`, a contact
//! point at `r_i` from the centre of mass, rolling direction `f` (the body's x axis) and
//! lateral direction `l` (its y axis). The ground velocity at the contact is
//! `u_i = v + Omega x r_i`. Three kinds of constraint act during one step `dt`:
//!
//! * **Motor** (velocity controller): drive `w_i` to the reference `w_ref_i` with an angular
//!   impulse `M_i`, `|M_i| <= tau_max dt` (torque limit). The reference itself is ramped by
//!   the acceleration limit before the solve ([`crate::drive::motor`]).
//! * **Tyre**: the slip velocity `s_i = (u_i . f - w_i R, u_i . l)` (longitudinal: ground speed
//!   minus wheel surface speed; lateral: sideways sliding) is driven to zero by a ground
//!   impulse `P_i` (2-D, in the `f, l` basis), limited by the **friction circle**
//!   `|P_i| <= mu(x_i, y_i) N_i dt`, with `mu` the floor zone's coefficient under the wheel and
//!   `N_i` the wheel's normal load. `P_i` pushes the chassis at `r_i` and its longitudinal part
//!   reacts on the wheel as the torque `-P_long R`.
//! * **Caster** (passive swivel): rolling resistance opposing the velocity at the caster,
//!   `|P_c| <= c_rr N_c dt`; a swivel caster gives no lateral grip beyond that.
//!
//! Each constraint's impulse is computed with its exact effective mass (for the tyre, the 2x2
//! matrix `K = I2/m + c c^T / I + diag(R^2/J, 0)`, `c = (r x f, r x l)`), accumulated, and
//! clamped to its bound, sweeping all constraints `iterations` times (Catto's sequential
//! impulses). By default a tyre below the friction limit therefore sticks exactly (the
//! zero-compliance limit of a brush tyre), and beyond it the force saturates at `mu N`: the
//! slip-velocity-to-force law is a stiff saturating one, but written in impulses it cannot
//! overshoot or blow up at any `dt` (each impulse removes at most the slip that exists).
//!
//! **Creep** (optional, [`crate::DriveConfig::longitudinal_stiffness`] `C`, force per unit
//! load per unit slip ratio): below the limit the longitudinal force follows the brush tyre's
//! linear range, `F = -C N kappa` with slip ratio `kappa = s_long / v_ref`,
//! `v_ref = max(|u . f|, |w R|, CREEP_MIN_SPEED)` at the start of the step. That is a damper
//! `F = -(C N / v_ref) s_long`, solved implicitly as a soft constraint: the longitudinal row
//! gets the compliance `gamma = v_ref / (C N dt)` (`(K + diag(gamma, 0)) dP = -(s + gamma P)`),
//! so a wheel pulling with a steady force `F` creeps at `kappa = F / (C N)` and the impulse is
//! still clipped to the friction circle. Lateral grip stays rigid.
//! Slip emerges wherever the bound binds: wheel spin under hard acceleration, skidding under
//! hard braking or against a wall, and sideways sliding in fast turns on low friction.
//!
//! Not modelled (documented simplifications): load transfer under acceleration, lateral
//! creep (slip angle), rolling resistance of the drive wheels, motor back-EMF (the torque
//! limit is flat).

/// Velocity state of the chassis during the solve (world frame, SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChassisState {
    /// Linear velocity of the centre of mass, m/s.
    pub v: [f64; 2],
    /// Yaw rate, rad/s.
    pub omega: f64,
    /// 1 / mass, 1/kg.
    pub inv_mass: f64,
    /// 1 / yaw inertia about the centre of mass, 1/(kg m^2).
    pub inv_inertia: f64,
}

impl ChassisState {
    /// Velocity of the body point at offset `r` from the centre of mass.
    pub fn point_velocity(&self, r: [f64; 2]) -> [f64; 2] {
        [self.v[0] - self.omega * r[1], self.v[1] + self.omega * r[0]]
    }

    /// Applies a world-frame impulse `p` at offset `r`.
    fn apply(&mut self, r: [f64; 2], p: [f64; 2]) {
        self.v[0] += p[0] * self.inv_mass;
        self.v[1] += p[1] * self.inv_mass;
        self.omega += cross(r, p) * self.inv_inertia;
    }
}

/// One drive wheel's contact for one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelContact {
    /// Contact point minus centre of mass, world frame, m.
    pub r: [f64; 2],
    /// Rolling direction (unit), world frame.
    pub forward: [f64; 2],
    /// Wheel radius, m.
    pub radius: f64,
    /// 1 / spin inertia, 1/(kg m^2).
    pub inv_wheel_inertia: f64,
    /// Spin, rad/s (positive rolls the robot forward); updated by the solve.
    pub spin: f64,
    /// Motor speed reference, rad/s.
    pub spin_ref: f64,
    /// Torque limit times dt, N m s.
    pub max_motor_impulse: f64,
    /// Friction-circle radius `mu N dt`, N s.
    pub max_tyre_impulse: f64,
    /// Accumulated motor impulse, N m s (in: warm start; out: this step's).
    pub motor_impulse: f64,
    /// Accumulated ground impulse (longitudinal, lateral), N s (in: warm start; out: this
    /// step's).
    pub tyre_impulse: [f64; 2],
    /// Compliance of the longitudinal row, `gamma = v_ref / (C N dt)`, (m/s) / (N s); 0 = a
    /// rigid (sticking) tyre. See [`creep_compliance`].
    pub long_compliance: f64,
}

/// Slip-ratio reference speed floor, m/s: below it the slip ratio is taken against this speed,
/// so a wheel starting from rest creeps by a bounded slip velocity instead of an unbounded
/// ratio (the usual low-speed fix of the slip-ratio definition).
pub const CREEP_MIN_SPEED: f64 = 0.05;

/// The longitudinal compliance for a wheel whose ground speed along its rolling direction is
/// `ground` and surface speed `surface` (m/s), with stiffness `stiffness` (force per unit
/// load per unit slip ratio), normal load `load` (N) and step `dt` (s); 0 (rigid) without a
/// stiffness.
pub fn creep_compliance(
    stiffness: Option<f64>,
    ground: f64,
    surface: f64,
    load: f64,
    dt: f64,
) -> f64 {
    match stiffness {
        Some(c) if c > 0.0 && load > 0.0 => {
            let v_ref = ground.abs().max(surface.abs()).max(CREEP_MIN_SPEED);
            v_ref / (c * load * dt)
        }
        _ => 0.0,
    }
}

impl WheelContact {
    /// Whether the friction circle was binding at the end of the solve (the tyre slid).
    pub fn saturated(&self) -> bool {
        let [a, b] = self.tyre_impulse;
        let limit = self.max_tyre_impulse * (1.0 - 1e-9);
        // Squared comparison: no square root (the impulses are far from overflow).
        a * a + b * b >= limit * limit
    }
}

/// One passive support (caster) for one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CasterContact {
    /// Contact point minus centre of mass, world frame, m.
    pub r: [f64; 2],
    /// Rolling-resistance bound `c_rr N dt`, N s.
    pub max_impulse: f64,
    /// Accumulated impulse, world frame, N s (in: warm start; out: this step's).
    pub impulse: [f64; 2],
}

fn cross(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

/// Scales `p` back onto the disc of radius `limit` when outside it.
///
/// Inside the disc (the common, sticking case) this costs a squared comparison only; the
/// square root is taken only when clamping. Impulses are O(1) N s, so `x^2 + y^2` neither
/// overflows nor underflows and `hypot`'s extra care (a libm call, ~20 ns) buys nothing.
#[inline]
fn clamp_disc(p: [f64; 2], limit: f64) -> [f64; 2] {
    let n2 = p[0] * p[0] + p[1] * p[1];
    if n2 > limit * limit && n2 > 0.0 {
        let scale = limit / n2.sqrt();
        [p[0] * scale, p[1] * scale]
    } else {
        p
    }
}

/// One wheel's motor and tyre against the current chassis velocity, solved as a block:
/// first assuming the motor holds the spin at its reference (the tyre then sees a wheel
/// surface moving at `w_ref R` and only the chassis' effective mass); if that needs more than
/// the torque limit, the motor impulse is clamped and the tyre is solved against the free
/// wheel (effective mass including `R^2 / J`). Solving the pair exactly avoids the slow
/// Gauss-Seidel convergence of a light wheel between a stiff motor and a heavy chassis.
/// Returns the largest change this made to an impulse, N s (the motor's as `M / R`).
fn solve_wheel(body: &mut ChassisState, w: &mut WheelContact) -> f64 {
    let f = w.forward;
    let l = [-f[1], f[0]];
    let (cf, cl) = (cross(w.r, f), cross(w.r, l));
    let chassis_k = [
        body.inv_mass + cf * cf * body.inv_inertia,
        cf * cl * body.inv_inertia,
        body.inv_mass + cl * cl * body.inv_inertia,
    ];
    let ground = |body: &ChassisState| {
        let u = body.point_velocity(w.r);
        [u[0] * f[0] + u[1] * f[1], u[0] * l[0] + u[1] * l[1]]
    };
    let to_world = |d: [f64; 2]| [d[0] * f[0] + d[1] * l[0], d[0] * f[1] + d[1] * l[1]];
    // Case 1: the motor holds the reference. With creep the longitudinal row is soft:
    // (K + diag(gamma, 0)) dP = -(s + gamma P) (module docs); gamma = 0 is the rigid row.
    let gamma = w.long_compliance;
    let soft = |k: [f64; 3]| [k[0] + gamma, k[1], k[2]];
    let g = ground(body);
    let want = solve_sym2(
        soft(chassis_k),
        [
            g[0] - w.spin_ref * w.radius + gamma * w.tyre_impulse[0],
            g[1],
        ],
    );
    let p = clamp_disc(
        [w.tyre_impulse[0] - want[0], w.tyre_impulse[1] - want[1]],
        w.max_tyre_impulse,
    );
    let d = [p[0] - w.tyre_impulse[0], p[1] - w.tyre_impulse[1]];
    let motor = w.motor_impulse + (w.spin_ref - w.spin) / w.inv_wheel_inertia + d[0] * w.radius;
    if motor.abs() <= w.max_motor_impulse {
        let change = d[0]
            .abs()
            .max(d[1].abs())
            .max((motor - w.motor_impulse).abs() / w.radius);
        w.tyre_impulse = p;
        w.motor_impulse = motor;
        w.spin = w.spin_ref;
        body.apply(w.r, to_world(d));
        return change;
    }
    // Case 2: the motor is at its torque limit; the wheel is free under that torque.
    let motor = motor.clamp(-w.max_motor_impulse, w.max_motor_impulse);
    let motor_change = (motor - w.motor_impulse).abs() / w.radius;
    w.spin += (motor - w.motor_impulse) * w.inv_wheel_inertia;
    w.motor_impulse = motor;
    let g = ground(body);
    let k = [
        chassis_k[0] + w.radius * w.radius * w.inv_wheel_inertia,
        chassis_k[1],
        chassis_k[2],
    ];
    let want = solve_sym2(
        soft(k),
        [g[0] - w.spin * w.radius + gamma * w.tyre_impulse[0], g[1]],
    );
    let p = clamp_disc(
        [w.tyre_impulse[0] - want[0], w.tyre_impulse[1] - want[1]],
        w.max_tyre_impulse,
    );
    let d = [p[0] - w.tyre_impulse[0], p[1] - w.tyre_impulse[1]];
    w.tyre_impulse = p;
    body.apply(w.r, to_world(d));
    w.spin -= d[0] * w.radius * w.inv_wheel_inertia;
    motor_change.max(d[0].abs()).max(d[1].abs())
}

/// Solves `[[a, b], [b, c]] x = y` for a symmetric positive-definite matrix `[a, b, c]`.
fn solve_sym2(k: [f64; 3], y: [f64; 2]) -> [f64; 2] {
    let det = k[0] * k[2] - k[1] * k[1];
    [
        (k[2] * y[0] - k[1] * y[1]) / det,
        (k[0] * y[1] - k[1] * y[0]) / det,
    ]
}

/// A sweep whose largest impulse change moves the chassis by no more than this (m/s) has
/// converged for every purpose: the velocity goes to rapier in f32, whose resolution at
/// 0.1 m/s is 7.5e-9 m/s, so further sweeps could not change what rapier integrates (for a
/// 5 kg robot the bound is 5e-9 N s against impulses of ~1e-2 N s per step). The solve
/// stops there instead of running every sweep; the route benchmark's trajectory is bit-identical
/// with and without the early stop.
pub const CONVERGED_SPEED: f64 = 1e-9;

/// Solves motors, tyres and casters for one step (see the module docs); updates the chassis
/// velocity and the wheels' spins in place and leaves the impulses in the contacts. The
/// impulses the contacts hold on entry are the warm start (zero for a cold start). At most
/// `iterations` sweeps; fewer when a sweep changes no impulse by more than
/// [`CONVERGED_SPEED`] times the mass (a steady drive, warm-started, converges in one). Returns
/// the sweeps made.
pub fn solve_contacts(
    body: &mut ChassisState,
    wheels: &mut [WheelContact],
    casters: &mut [CasterContact],
    iterations: usize,
) -> usize {
    // Warm start: the impulses the caller carried over from the previous step (clamped to
    // this step's bounds) are applied first, so a steady drive starts converged and the sweeps
    // only correct the change.
    for w in wheels.iter_mut() {
        w.motor_impulse = w
            .motor_impulse
            .clamp(-w.max_motor_impulse, w.max_motor_impulse);
        w.spin += w.motor_impulse * w.inv_wheel_inertia;
        w.tyre_impulse = clamp_disc(w.tyre_impulse, w.max_tyre_impulse);
        let (f, p) = (w.forward, w.tyre_impulse);
        body.apply(w.r, [p[0] * f[0] - p[1] * f[1], p[0] * f[1] + p[1] * f[0]]);
        w.spin -= p[0] * w.radius * w.inv_wheel_inertia;
    }
    for c in casters.iter_mut() {
        c.impulse = clamp_disc(c.impulse, c.max_impulse);
        body.apply(c.r, c.impulse);
    }
    for sweep in 0..iterations {
        // Alternate the wheel order so neither side is systematically solved last (a one-sided
        // residual would yaw a straight drive).
        if sweep % 2 == 1 {
            wheels.reverse();
        }
        let mut change = 0.0f64;
        for w in wheels.iter_mut() {
            change = change.max(solve_wheel(body, w));
        }
        for c in casters.iter_mut() {
            let u = body.point_velocity(c.r);
            // Effective mass of a point impulse: K = I2/m + r_perp r_perp^T / I.
            let rp = [-c.r[1], c.r[0]];
            let k = [
                body.inv_mass + rp[0] * rp[0] * body.inv_inertia,
                rp[0] * rp[1] * body.inv_inertia,
                body.inv_mass + rp[1] * rp[1] * body.inv_inertia,
            ];
            let solved = solve_sym2(k, u);
            let want = [-solved[0], -solved[1]];
            let total = clamp_disc(
                [c.impulse[0] + want[0], c.impulse[1] + want[1]],
                c.max_impulse,
            );
            let d = [total[0] - c.impulse[0], total[1] - c.impulse[1]];
            change = change.max(d[0].abs()).max(d[1].abs());
            c.impulse = total;
            body.apply(c.r, d);
        }
        if sweep % 2 == 1 {
            wheels.reverse();
        }
        if change * body.inv_mass <= CONVERGED_SPEED {
            return sweep + 1;
        }
    }
    iterations
}
