//! Quadrature wheel encoders: the wheel's true rotation, counted in whole ticks.

use std::f64::consts::TAU;

/// One wheel's encoder. The wheel angle is integrated from the simulated spin; the count is
/// `floor(angle * ticks_per_rev / 2 pi)`, so a reading is off by less than one tick.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelEncoder {
    angle: f64,
    ticks_per_rev: u32,
}

impl WheelEncoder {
    /// An encoder at angle 0 with the given resolution.
    pub fn new(ticks_per_rev: u32) -> WheelEncoder {
        WheelEncoder {
            angle: 0.0,
            ticks_per_rev,
        }
    }

    /// Advances the wheel by `spin * dt` radians (positive = rolling forward).
    pub fn advance(&mut self, spin: f64, dt: f64) {
        self.angle += spin * dt;
    }

    /// The tick count.
    pub fn ticks(&self) -> i64 {
        (self.angle * self.ticks_per_rev as f64 / TAU).floor() as i64
    }

    /// The true wheel angle, rad (what the ticks quantize).
    pub fn angle(&self) -> f64 {
        self.angle
    }

    /// Ticks per revolution.
    pub fn ticks_per_rev(&self) -> u32 {
        self.ticks_per_rev
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_floor_the_angle() {
        let mut e = WheelEncoder::new(4);
        e.advance(TAU / 4.0 * 0.999, 1.0);
        assert_eq!(e.ticks(), 0);
        e.advance(TAU / 4.0 * 0.002, 1.0);
        assert_eq!(e.ticks(), 1);
        e.advance(-TAU, 1.0);
        assert_eq!(e.ticks(), -3);
    }
}
