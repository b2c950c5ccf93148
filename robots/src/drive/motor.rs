//! The motor controller's speed reference: the commanded wheel speed, capped and ramped by
//! the acceleration limit. (The torque-limited tracking of that reference happens in the
//! contact solve, [`crate::drive::tyre`], where it is coupled to the tyre.)

/// One wheel's speed command and ramped reference.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MotorReference {
    /// The commanded spin, rad/s.
    pub target: f64,
    /// The reference the controller tracks this step, rad/s.
    pub reference: f64,
}

impl MotorReference {
    /// Moves the reference towards the target by at most `max_step` (rad/s).
    pub fn ramp(&mut self, max_step: f64) -> f64 {
        let delta = (self.target - self.reference).clamp(-max_step, max_step);
        self.reference += delta;
        self.reference
    }
}

/// Caps a wheel-speed pair at `max_spin` (rad/s) by scaling both, so the ratio (and so the
/// path's curvature) is kept.
pub fn cap_pair(left: f64, right: f64, max_spin: f64) -> (f64, f64) {
    let worst = left.abs().max(right.abs());
    if worst > max_spin {
        let k = max_spin / worst;
        (left * k, right * k)
    } else {
        (left, right)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ramp_reaches_target_in_steps() {
        let mut m = MotorReference {
            target: 1.0,
            reference: 0.0,
        };
        assert_eq!(m.ramp(0.4), 0.4);
        assert_eq!(m.ramp(0.4), 0.8);
        assert_eq!(m.ramp(0.4), 1.0);
        m.target = -1.0;
        assert_eq!(m.ramp(0.5), 0.5);
    }

    #[test]
    fn cap_keeps_the_ratio() {
        assert_eq!(cap_pair(10.0, -20.0, 10.0), (5.0, -10.0));
        assert_eq!(cap_pair(1.0, 2.0, 10.0), (1.0, 2.0));
    }
}
