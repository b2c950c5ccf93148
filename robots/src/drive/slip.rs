//! Slip bookkeeping: how far each wheel's surface rolled versus how far the ground under it
//! moved along the rolling direction.

/// Per-side integrals since spawn, `[left, right]` (a skid steer's two wheels per side add up
/// in their side's entry).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SlipStats {
    /// Integral of `spin * R dt` (true radius): what perfect encoders would report, m.
    pub wheel_travel: [f64; 2],
    /// Integral of the ground velocity at the contact along the rolling direction, m.
    pub ground_travel: [f64; 2],
    /// Integral of `|spin R - ground|` dt: total longitudinal slip distance, m.
    pub slip_distance: [f64; 2],
    /// Integral of `|lateral ground velocity|` at the contact: sideways sliding, m.
    pub lateral_slide: [f64; 2],
    /// Steps in which the wheel's friction circle was binding.
    pub saturated_steps: [u64; 2],
    /// Steps recorded (counted by the robot, once per step whatever its wheel count).
    pub steps: u64,
}

impl SlipStats {
    pub(crate) fn record(
        &mut self,
        wheel: usize,
        rolled: f64,
        ground: f64,
        sideways: f64,
        saturated: bool,
    ) {
        self.lateral_slide[wheel] += sideways.abs();
        self.wheel_travel[wheel] += rolled;
        self.ground_travel[wheel] += ground;
        self.slip_distance[wheel] += (rolled - ground).abs();
        if saturated {
            self.saturated_steps[wheel] += 1;
        }
    }

    /// Mean longitudinal slip ratio of both wheels: `(wheel - ground) / |ground|`, summed over
    /// the wheels (positive = wheels turned more than the ground moved); 0 with no motion.
    pub fn slip_ratio(&self) -> f64 {
        let wheel: f64 = self.wheel_travel.iter().sum();
        let ground: f64 = self.ground_travel.iter().sum();
        if ground.abs() < 1e-12 {
            0.0
        } else {
            (wheel - ground) / ground.abs()
        }
    }
}
