//! A scan prepared once per update so that weighting a particle needs no trigonometry per
//! beam: the `max_beams` evenly spaced beams, their bearings in the robot's base frame (with
//! the [`SensorMount`] applied, including an inverted sensor) and their end points.

use crate::core::{LaserScan, SensorMount};

/// What a selected reading is, decided once from the scan alone.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BeamKind {
    /// A finite return in `[range_min, range_max)`.
    Return,
    /// No return within `range_max` (`+inf`, or a value at or beyond `range_max`).
    MaxRange,
    /// NaN or shorter than `range_min`: carries no information, never used.
    Invalid,
}

/// One selected beam, in the robot's base frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PreparedBeam {
    /// Index of the reading in the original `LaserScan::ranges`.
    pub index: usize,
    /// Measured range, metres (`range_max` for a max-range reading).
    pub range: f64,
    /// Beam direction in the base frame, radians (mount yaw and inversion applied).
    pub bearing: f64,
    /// `cos(bearing)`, precomputed.
    pub cos: f64,
    /// `sin(bearing)`, precomputed.
    pub sin: f64,
    /// Whether this is a return, a max-range reading or unusable.
    pub kind: BeamKind,
    /// True when `test_range_measurement` (Table 8.4) rejected the beam this update.
    pub rejected: bool,
}

/// Nav2's `laser_min_range` / `laser_max_range` (`nav2_amcl/src/amcl_node.cpp`, where the scan
/// is converted for the filter): a value <= 0 means "the scan's own". A positive
/// `laser_max_range` lowers the maximum range to `min(scan.range_max, laser_max_range)`
/// (readings at or beyond it are max-range readings, and it is the range the random component
/// is uniform over); a positive `laser_min_range` makes readings at or below it unusable (Nav2
/// turns them into max-range readings, which every model here ignores or scores alike).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RangeLimits {
    /// Readings at or below this are unused, metres; <= 0: only the scan's `range_min`.
    pub laser_min_range: f64,
    /// Maximum range, metres; <= 0: the scan's `range_max`.
    pub laser_max_range: f64,
}

impl Default for RangeLimits {
    /// The scan's own limits.
    fn default() -> Self {
        Self {
            laser_min_range: -1.0,
            laser_max_range: -1.0,
        }
    }
}

impl RangeLimits {
    /// The maximum range in force for a scan whose own is `scan_range_max`.
    pub fn effective_max(&self, scan_range_max: f64) -> f64 {
        if self.laser_max_range > 0.0 {
            scan_range_max.min(self.laser_max_range)
        } else {
            scan_range_max
        }
    }
}

/// A scan ready for weighting many particles.
///
/// The end points of the returns that are used (kind `Return`, not rejected) are kept as two
/// f32 arrays in the base frame, which is what the likelihood field's vectorized kernel reads.
#[derive(Debug, Clone, PartialEq)]
pub struct PreparedScan {
    /// The selected beams in scan order.
    pub beams: Vec<PreparedBeam>,
    /// Sensor origin x in the base frame, metres.
    pub sensor_x: f64,
    /// Sensor origin y in the base frame, metres.
    pub sensor_y: f64,
    /// Minimum valid range of the scan, metres.
    pub range_min: f64,
    /// Maximum range of the scan, metres.
    pub range_max: f64,
    end_x: Vec<f32>,
    end_y: Vec<f32>,
}

/// Indices of `max_beams` evenly spaced readings out of `count` (all of them when
/// `max_beams >= count`), first and last included, as Nav2 AMCL's `max_beams` does.
pub fn select_beams(count: usize, max_beams: usize) -> Vec<usize> {
    if count == 0 || max_beams == 0 {
        return Vec::new();
    }
    if max_beams >= count {
        return (0..count).collect();
    }
    if max_beams == 1 {
        return vec![0];
    }
    (0..max_beams)
        .map(|i| ((i * (count - 1)) as f64 / (max_beams - 1) as f64).round() as usize)
        .collect()
}

impl PreparedScan {
    /// Selects `max_beams` evenly spaced beams of `scan` and expresses them in the base frame
    /// of a robot carrying the sensor at `mount`, with the scan's own range limits.
    pub fn new(scan: &LaserScan, mount: &SensorMount, max_beams: usize) -> Self {
        Self::with_limits(scan, mount, max_beams, RangeLimits::default())
    }

    /// [`PreparedScan::new`] with Nav2's `laser_min_range` / `laser_max_range` applied (see
    /// [`RangeLimits`]); `range_max` is then the effective maximum range.
    pub fn with_limits(
        scan: &LaserScan,
        mount: &SensorMount,
        max_beams: usize,
        limits: RangeLimits,
    ) -> Self {
        let range_max = limits.effective_max(scan.range_max);
        let beams = select_beams(scan.ranges.len(), max_beams)
            .into_iter()
            .map(|index| {
                let r = scan.ranges[index] as f64;
                let kind = if r.is_nan()
                    || r < scan.range_min
                    || (limits.laser_min_range > 0.0 && r <= limits.laser_min_range)
                {
                    BeamKind::Invalid
                } else if !r.is_finite() || r >= range_max {
                    BeamKind::MaxRange
                } else {
                    BeamKind::Return
                };
                let bearing = mount.bearing_in_base(scan.bearing(index));
                let (sin, cos) = bearing.sin_cos();
                PreparedBeam {
                    index,
                    range: if kind == BeamKind::MaxRange {
                        range_max
                    } else {
                        r
                    },
                    bearing,
                    cos,
                    sin,
                    kind,
                    rejected: false,
                }
            })
            .collect();
        let mut out = Self {
            beams,
            sensor_x: mount.pose.x,
            sensor_y: mount.pose.y,
            range_min: scan.range_min.max(limits.laser_min_range),
            range_max,
            end_x: Vec::new(),
            end_y: Vec::new(),
        };
        out.rebuild_endpoints();
        out
    }

    fn rebuild_endpoints(&mut self) {
        self.end_x.clear();
        self.end_y.clear();
        for b in &self.beams {
            if b.kind == BeamKind::Return && !b.rejected {
                self.end_x.push((self.sensor_x + b.range * b.cos) as f32);
                self.end_y.push((self.sensor_y + b.range * b.sin) as f32);
            }
        }
    }

    /// Marks beams rejected (`mask[i]` for `beams[i]`) and rebuilds the end points. Passing a
    /// mask of the wrong length is a programming error and leaves the scan unchanged.
    pub fn set_rejected(&mut self, mask: &[bool]) {
        if mask.len() != self.beams.len() {
            return;
        }
        for (b, &m) in self.beams.iter_mut().zip(mask) {
            b.rejected = m;
        }
        self.rebuild_endpoints();
    }

    /// Also marks the beams of `mask` rejected, keeping those already rejected (beam skipping
    /// after the range test). A mask of the wrong length leaves the scan unchanged.
    pub fn add_rejected(&mut self, mask: &[bool]) {
        if mask.len() != self.beams.len() {
            return;
        }
        for (b, &m) in self.beams.iter_mut().zip(mask) {
            b.rejected |= m;
        }
        self.rebuild_endpoints();
    }

    /// Number of beams rejected by the range test.
    pub fn rejected_count(&self) -> usize {
        self.beams.iter().filter(|b| b.rejected).count()
    }

    /// End points (base frame, metres) of the returns in use: `(x, y)` arrays of equal length.
    pub fn endpoints(&self) -> (&[f32], &[f32]) {
        (&self.end_x, &self.end_y)
    }

    /// Number of returns in use (the `K` of the per-beam geometric mean for endpoint models).
    pub fn endpoint_count(&self) -> usize {
        self.end_x.len()
    }

    /// Beams in use by models that also score max-range readings (the beam model): every
    /// selected beam that is not invalid and not rejected.
    pub fn scored_beams(&self) -> impl Iterator<Item = &PreparedBeam> {
        self.beams
            .iter()
            .filter(|b| b.kind != BeamKind::Invalid && !b.rejected)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::Pose2;

    #[test]
    fn selects_evenly_spaced_beams_including_both_ends() {
        assert_eq!(select_beams(10, 4), vec![0, 3, 6, 9]);
        assert_eq!(select_beams(3, 10), vec![0, 1, 2]);
        assert_eq!(select_beams(360, 1), vec![0]);
        assert!(select_beams(0, 5).is_empty());
    }

    #[test]
    fn endpoints_use_the_mount_and_skip_max_range() {
        let scan = LaserScan {
            angle_min: 0.0,
            angle_increment: std::f64::consts::FRAC_PI_2,
            range_min: 0.1,
            range_max: 10.0,
            ranges: vec![1.0, f32::INFINITY, 2.0, 0.05],
        };
        let mount = SensorMount {
            pose: Pose2::new(0.2, 0.0, 0.0),
            inverted: true,
        };
        let p = PreparedScan::new(&scan, &mount, 10);
        assert_eq!(p.beams[1].kind, BeamKind::MaxRange);
        assert_eq!(p.beams[3].kind, BeamKind::Invalid);
        let (ex, ey) = p.endpoints();
        assert_eq!(ex.len(), 2);
        // Beam 0 points along +x: end at (1.2, 0).
        assert!((ex[0] - 1.2).abs() < 1e-6 && ey[0].abs() < 1e-6);
        // Beam 2 is at +pi in the sensor frame; inverted it is -pi in the base frame.
        assert!((ex[1] + 1.8).abs() < 1e-6 && ey[1].abs() < 1e-6);
        let mut q = p.clone();
        q.set_rejected(&[true, false, false, false]);
        assert_eq!(q.endpoint_count(), 1);
        assert_eq!(q.rejected_count(), 1);
        assert_eq!(q.scored_beams().count(), 2);
    }
}
