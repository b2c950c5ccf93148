//! The grid's initial beliefs: uniform over free space (global localization), a Gaussian
//! around a mean (position tracking), or equal mass on given poses.

use crate::core::LocalizerError;
use crate::core::{Pose2, normalize_angle};

use super::belief::Belief;
use super::layout::GridLayout;

impl Belief {
    /// Global localization: uniform over every free pose cell.
    pub fn set_uniform(&mut self, layout: &GridLayout) {
        self.clear(layout);
        let v = 1.0 / layout.pose_count() as f32;
        self.values.fill(v);
        self.active.extend(0..layout.xy_count() as u32);
        self.live.fill(1);
    }

    /// Position tracking: the Gaussian `mean`, `covariance` (m^2, rad^2) evaluated at the cell
    /// centres within 3.5 sigma, after adding each cell's half extent in quadrature so that a
    /// zero covariance still spreads over the cells around the mean.
    pub fn set_gaussian(
        &mut self,
        layout: &GridLayout,
        mean: &Pose2,
        covariance: &[[f64; 3]; 3],
    ) -> Result<(), LocalizerError> {
        let bad = |why: &str| {
            LocalizerError::invalid(
                "Initialization::Tracking",
                why,
                format!("mean {mean:?}, covariance {covariance:?}"),
            )
        };
        if !mean.is_finite() || covariance.iter().flatten().any(|v| !v.is_finite()) {
            return Err(bad("a finite mean and covariance"));
        }
        let mut s = *covariance;
        let half = [
            0.5 * layout.resolution,
            0.5 * layout.resolution,
            0.5 * layout.yaw_resolution,
        ];
        for (a, h) in half.iter().enumerate() {
            s[a][a] += h * h;
        }
        let inv = invert3(&s).ok_or_else(|| bad("a positive definite covariance"))?;
        let (sx, sy, st) = (s[0][0].sqrt(), s[1][1].sqrt(), s[2][2].sqrt());
        const CUT: f64 = 3.5;
        self.clear(layout);
        let t = layout.yaw_bins;
        let r = layout.resolution;
        let ix0 = ((mean.x - CUT * sx - layout.origin.0) / r).floor() as i64;
        let ix1 = ((mean.x + CUT * sx - layout.origin.0) / r).ceil() as i64;
        let iy0 = ((mean.y - CUT * sy - layout.origin.1) / r).floor() as i64;
        let iy1 = ((mean.y + CUT * sy - layout.origin.1) / r).ceil() as i64;
        let mut total = 0.0f64;
        for iy in iy0..=iy1 {
            for ix in ix0..=ix1 {
                let Some(c) = layout.cell_at_index(ix, iy) else {
                    continue;
                };
                let (x, y) = layout.centre(c);
                let mut any = false;
                for j in 0..t {
                    let e = [
                        x - mean.x,
                        y - mean.y,
                        normalize_angle(layout.bin_angle(j) - mean.theta),
                    ];
                    if e[2].abs() > CUT * st {
                        continue;
                    }
                    let m2: f64 = (0..3)
                        .map(|a| (0..3).map(|b| e[a] * inv[a][b] * e[b]).sum::<f64>())
                        .sum();
                    if m2 <= CUT * CUT {
                        let w = (-0.5 * m2).exp();
                        self.values[c * t + j] = w as f32;
                        total += w;
                        any = true;
                    }
                }
                if any {
                    self.active.push(c as u32);
                    self.live[c] = 1;
                }
            }
        }
        if total <= 0.0 {
            self.clear(layout);
            return Err(bad("a mean with a free grid cell within 3.5 sigma"));
        }
        self.active.sort_unstable();
        for &c in &self.active {
            let c = c as usize;
            for v in &mut self.values[c * t..(c + 1) * t] {
                *v = (*v as f64 / total) as f32;
            }
        }
        Ok(())
    }

    /// Equal mass on the cell of each of `poses` (duplicates add up).
    pub fn set_cells(
        &mut self,
        layout: &GridLayout,
        poses: &[Pose2],
    ) -> Result<(), LocalizerError> {
        let t = layout.yaw_bins;
        let mut slots = Vec::with_capacity(poses.len());
        for p in poses {
            let c = (p.is_finite())
                .then(|| layout.cell_at(p.x, p.y))
                .flatten()
                .ok_or_else(|| {
                    LocalizerError::invalid(
                        "initialize_particles",
                        "poses in free grid cells",
                        format!("{p:?}"),
                    )
                })?;
            slots.push((c, c * t + layout.bin_of(p.theta)));
        }
        if slots.is_empty() {
            return Err(LocalizerError::invalid(
                "initialize_particles",
                "at least one pose",
                "none",
            ));
        }
        self.clear(layout);
        let m = 1.0 / slots.len() as f32;
        for (c, k) in slots {
            self.values[k] += m;
            if self.live[c] == 0 {
                self.live[c] = 1;
                self.active.push(c as u32);
            }
        }
        self.active.sort_unstable();
        Ok(())
    }
}

/// Inverse of a symmetric positive definite 3x3 matrix, `None` when it is not.
fn invert3(m: &[[f64; 3]; 3]) -> Option<[[f64; 3]; 3]> {
    let c00 = m[1][1] * m[2][2] - m[1][2] * m[2][1];
    let c01 = m[1][2] * m[2][0] - m[1][0] * m[2][2];
    let c02 = m[1][0] * m[2][1] - m[1][1] * m[2][0];
    let det = m[0][0] * c00 + m[0][1] * c01 + m[0][2] * c02;
    // Sylvester's criterion: all leading principal minors positive.
    let minor2 = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    if !(det > 0.0 && det.is_finite() && m[0][0] > 0.0 && minor2 > 0.0) {
        return None;
    }
    let inv = [
        [
            c00 / det,
            (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / det,
            (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / det,
        ],
        [
            c01 / det,
            (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / det,
            (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / det,
        ],
        [
            c02 / det,
            (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / det,
            (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / det,
        ],
    ];
    Some(inv)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_of_a_correlated_covariance() {
        let m = [[2.0, 0.5, 0.1], [0.5, 1.0, 0.2], [0.1, 0.2, 0.5]];
        let inv = invert3(&m).unwrap();
        for (a, row) in m.iter().enumerate() {
            for (b, want) in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]][a]
                .iter()
                .enumerate()
            {
                let v: f64 = (0..3).map(|k| row[k] * inv[k][b]).sum();
                assert!((v - want).abs() < 1e-12);
            }
        }
        assert!(invert3(&[[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]).is_none());
    }
}
