//! The sensor proposal's fine stage (steps 3 and 4 of [`super::FromSensor`]'s algorithm): a
//! heading search about the sensor for each coarse candidate, a compass-search polish of the
//! best distinct ones, and the importance draw of the poses to return.

use rand::RngExt;

use crate::core::FilterRng;
use crate::core::{Pose2, normalize_angle};

use super::base_scan::BaseScan;
use super::from_sensor::{BandCell, FromSensor, Subset};

/// One scored candidate.
#[derive(Debug, Clone, Copy)]
pub(super) struct Candidate {
    pub pose: Pose2,
    pub score: f64,
}

impl FromSensor {
    /// The base pose with heading `theta` whose sensor sits at the centre of band cell `c`.
    #[inline]
    fn anchored_pose(&self, scan: &BaseScan, c: BandCell, theta: f64) -> Pose2 {
        let (sx, sy) = self.cell_centre(c.cell as usize);
        let (s, co) = theta.sin_cos();
        Pose2::new(
            sx - (co * scan.origin_x - s * scan.origin_y),
            sy - (s * scan.origin_x + co * scan.origin_y),
            normalize_angle(theta),
        )
    }

    /// The best of the headings `theta0 + k * heading_step`, `|k| <= heading_steps`, with the
    /// sensor kept at cell `c`, scored on `beams`.
    pub(super) fn best_heading(
        &self,
        scan: &BaseScan,
        c: BandCell,
        theta0: f64,
        beams: &Subset,
    ) -> Pose2 {
        let k = self.config.heading_steps as i64;
        let mut best = self.anchored_pose(scan, c, theta0);
        let mut best_score = f64::NEG_INFINITY;
        for step in -k..=k {
            let pose = self.anchored_pose(scan, c, theta0 + step as f64 * self.config.heading_step);
            let s = self.eval(&pose, scan, beams);
            if s > best_score {
                best_score = s;
                best = pose;
            }
        }
        best
    }

    /// Polishes up to `refine_top` distinct good candidates of `pool` in place by a compass
    /// (pattern) search over (x, y, theta): try one step each way per axis, move to the best
    /// improvement, halve the steps when nothing improves. Candidates are taken best first,
    /// skipping any within two cells and two heading steps of one already taken (neighbouring
    /// band cells of one place would all climb to the same optimum). Mode-seeking on purpose:
    /// twin places then reach the same score, so the importance draw keeps both.
    pub(super) fn refine_best(&self, pool: &mut [Candidate], scan: &BaseScan, beams: &Subset) {
        if self.config.refine_top == 0 || self.config.refine_iterations == 0 {
            return;
        }
        let mut order: Vec<usize> = (0..pool.len()).collect();
        order.sort_by(|&a, &b| pool[b].score.total_cmp(&pool[a].score).then(a.cmp(&b)));
        let (near_xy, near_th) = (
            2.0 * self.resolution,
            2.0 * self.config.heading_step.max(1e-3),
        );
        let mut taken: Vec<Pose2> = Vec::with_capacity(self.config.refine_top);
        for i in order {
            if taken.len() == self.config.refine_top {
                break;
            }
            let p = pool[i].pose;
            if taken
                .iter()
                .any(|t| t.distance(&p) < near_xy && t.heading_error(&p) < near_th)
            {
                continue;
            }
            taken.push(p);
            let (mut step_xy, mut step_th) = (self.resolution, self.config.heading_step.max(1e-3));
            let mut cur = pool[i];
            for _ in 0..self.config.refine_iterations {
                let moves = [
                    (step_xy, 0.0, 0.0),
                    (-step_xy, 0.0, 0.0),
                    (0.0, step_xy, 0.0),
                    (0.0, -step_xy, 0.0),
                    (0.0, 0.0, step_th),
                    (0.0, 0.0, -step_th),
                ];
                let mut best = cur;
                for (dx, dy, dt) in moves {
                    let pose = Pose2::new(
                        cur.pose.x + dx,
                        cur.pose.y + dy,
                        normalize_angle(cur.pose.theta + dt),
                    );
                    let score = self.eval(&pose, scan, beams);
                    if score > best.score {
                        best = Candidate { pose, score };
                    }
                }
                if best.score > cur.score {
                    cur = best;
                } else {
                    step_xy *= 0.5;
                    step_th *= 0.5;
                }
            }
            pool[i] = cur;
        }
    }
}

/// Indices of `n` pool entries drawn with probability proportional to `exp(score / kappa)` by
/// a low-variance (systematic) draw: one uniform, `n` evenly spaced pointers.
pub(super) fn importance_draw(
    pool: &[Candidate],
    n: usize,
    kappa: f64,
    rng: &mut FilterRng,
) -> Vec<usize> {
    let max = pool
        .iter()
        .map(|c| c.score)
        .fold(f64::NEG_INFINITY, f64::max);
    let weights: Vec<f64> = pool
        .iter()
        .map(|c| ((c.score - max) / kappa).exp())
        .collect();
    let total: f64 = weights.iter().sum();
    let step = total / n as f64;
    let mut pointer = rng.random::<f64>() * step;
    let mut out = Vec::with_capacity(n);
    let (mut i, mut cumulative) = (0usize, weights[0]);
    for _ in 0..n {
        while pointer > cumulative && i + 1 < weights.len() {
            i += 1;
            cumulative += weights[i];
        }
        out.push(i);
        pointer += step;
    }
    out
}
