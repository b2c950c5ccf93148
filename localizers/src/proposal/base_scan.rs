//! A scan re-expressed in the robot's base frame, which is where the proposal reasons.
//!
//! The proposal inverts the sensor: it asks where the BASE must be for the scan to fit, so
//! every beam is turned into a bearing and an endpoint in the base frame once per update, using
//! the [`SensorMount`] (including an upside-down, clockwise-scanning sensor).

use crate::core::{LaserScan, SensorMount};
use crate::models::{BeamKind, PreparedScan};

/// One usable return in the base frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BaseBeam {
    /// Index of the beam in the original [`LaserScan`].
    pub index: usize,
    /// Direction of the beam in the base frame, radians.
    pub bearing: f64,
    /// Measured range from the sensor origin, metres.
    pub range: f64,
    /// Endpoint x in the base frame, metres.
    pub x: f64,
    /// Endpoint y in the base frame, metres.
    pub y: f64,
}

/// The valid returns of one scan in the base frame, with the sensor origin they start from.
#[derive(Debug, Clone, PartialEq)]
pub struct BaseScan {
    /// Sensor origin x in the base frame, metres.
    pub origin_x: f64,
    /// Sensor origin y in the base frame, metres.
    pub origin_y: f64,
    /// Every valid return (finite, within `[range_min, range_max)`), in scan order.
    pub beams: Vec<BaseBeam>,
    /// True when the scan covers the full circle, so that the first and last beams are
    /// neighbours (local minima wrap around).
    pub wraps: bool,
}

impl BaseScan {
    /// Re-expresses the valid returns of `scan` in the base frame of a robot whose sensor is
    /// mounted at `mount`. Max-range readings are dropped: they say where nothing is, which the
    /// likelihood field cannot use (Probabilistic Robotics, Table 6.3).
    pub fn new(scan: &LaserScan, mount: &SensorMount) -> Self {
        let (ox, oy) = (mount.pose.x, mount.pose.y);
        let beams = (0..scan.ranges.len())
            .filter(|&i| scan.is_valid_return(i))
            .map(|i| {
                let bearing = mount.bearing_in_base(scan.bearing(i));
                let range = scan.ranges[i] as f64;
                let (s, c) = bearing.sin_cos();
                BaseBeam {
                    index: i,
                    bearing,
                    range,
                    x: ox + range * c,
                    y: oy + range * s,
                }
            })
            .collect();
        let span = scan.angle_increment.abs() * scan.ranges.len() as f64;
        Self {
            origin_x: ox,
            origin_y: oy,
            beams,
            wraps: span >= 2.0 * std::f64::consts::PI - 1e-6,
        }
    }

    /// The returns of the filter's prepared scan that are in use: kind `Return` and not
    /// rejected by `test_range_measurement` (so a person the range test caught cannot become
    /// the anchor). The scan wraps when its readings cover the full circle; the prepared scan
    /// keeps the last reading, so the reading count is the last selected index + 1.
    pub fn from_prepared(scan: &PreparedScan) -> Self {
        let (ox, oy) = (scan.sensor_x, scan.sensor_y);
        let beams = scan
            .beams
            .iter()
            .filter(|b| b.kind == BeamKind::Return && !b.rejected)
            .map(|b| BaseBeam {
                index: b.index,
                bearing: b.bearing,
                range: b.range,
                x: ox + b.range * b.cos,
                y: oy + b.range * b.sin,
            })
            .collect();
        // Bearings are linear in the reading index, so two selected beams give the increment.
        let wraps = match (scan.beams.first(), scan.beams.last()) {
            (Some(a), Some(b)) if b.index > a.index => {
                let increment = (b.bearing - a.bearing).abs() / (b.index - a.index) as f64;
                increment * (b.index + 1) as f64 >= 2.0 * std::f64::consts::PI - 1e-6
            }
            _ => false,
        };
        Self {
            origin_x: ox,
            origin_y: oy,
            beams,
            wraps,
        }
    }

    /// Indices (into [`BaseScan::beams`]) of up to `n` beams spread evenly over the valid
    /// returns, as Nav2's `max_beams` picks them.
    pub fn evenly_spaced(&self, n: usize) -> Vec<usize> {
        let k = self.beams.len();
        if n == 0 || k == 0 {
            return Vec::new();
        }
        if n >= k {
            return (0..k).collect();
        }
        (0..n).map(|j| j * k / n).collect()
    }

    /// Indices of the scan's local range minima, sorted by range, shortest first, at most `n`
    /// of them. Beam `i` is a minimum when no valid beam within `half_window` positions on
    /// either side is shorter (ties go to the first), ignoring neighbours shorter by more than
    /// `occlusion_jump` metres: those lie on a nearer object occluding part of `i`'s surface,
    /// and must not hide the surface's own minimum.
    ///
    /// The shortest one is the anchor of the proposal: for a full-circle scan in a static world
    /// the shortest beam points at the nearest obstacle, so its range is the distance transform
    /// at the sensor and its bearing is the direction of the nearest obstacle. Further minima
    /// are kept because the shortest may hit a person the map does not contain.
    pub fn local_minima(&self, half_window: usize, occlusion_jump: f64, n: usize) -> Vec<usize> {
        let k = self.beams.len();
        let mut minima: Vec<usize> = (0..k)
            .filter(|&i| {
                let r = self.beams[i].range;
                let occluder = |j: usize| self.beams[j].range < r - occlusion_jump;
                (1..=half_window).all(|d| {
                    let left = if self.wraps {
                        Some((i + k - d % k) % k)
                    } else {
                        i.checked_sub(d)
                    };
                    let right = if self.wraps {
                        Some((i + d) % k)
                    } else {
                        Some(i + d).filter(|&j| j < k)
                    };
                    left.is_none_or(|j| j == i || self.beams[j].range > r || occluder(j))
                        && right.is_none_or(|j| j == i || self.beams[j].range >= r || occluder(j))
                })
            })
            .collect();
        minima.sort_by(|&a, &b| {
            self.beams[a]
                .range
                .total_cmp(&self.beams[b].range)
                .then(a.cmp(&b))
        });
        minima.truncate(n);
        minima
    }
}
