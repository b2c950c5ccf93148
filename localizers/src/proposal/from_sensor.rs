//! The sensor proposal: poses where the current scan could have been taken (Probabilistic
//! Robotics' Mixture-MCL proposal `x ~ eta p(z | x, m)`, and the chapter's exercise 7).
//!
//! # Algorithm (per call; everything map-dependent is precomputed in [`FromSensor::new`])
//! 1. **Anchor.** Take the scan's shortest local range minimum `r` at base-frame bearing `b`.
//!    For a full-circle scan in a static world that beam points at the nearest obstacle, so the
//!    sensor stands on the level set `EDT(S) = r` of the distance transform, and the beam's
//!    direction in the map is the direction from `S` to its nearest obstacle. That fixes the
//!    heading given the position and collapses the 3-D search to a 1-D curve.
//! 2. **Coarse sweep of the band.** The free cells with `|EDT - (r + res/2)| <= band_cells *
//!    res` (free cells are pre-sorted by EDT, so the band is a slice found by two binary
//!    searches; the `res/2` is because EDT runs between cell centres while a beam stops at the
//!    occupied cell's face) are swept, each with its precomputed nearest-obstacle direction
//!    giving the heading `dir - b`, and scored on `coarse_beams` beams. The sweep is
//!    exhaustive up to `coarse_budget` cells per anchor, an even stride from a random offset
//!    beyond, so the truth's cell and its twins' cells are all visited rather than drawn
//!    by luck.
//! 3. **Fine stage.** The `fine_candidates` best get a small heading search (rotating about the
//!    sensor) on `heading_beams` beams and a full score on `max_beams`; up to `refine_top`
//!    distinct ones are polished by a compass search. Every score is a least-trimmed sum (the
//!    worst `trim_fraction` of the beams left out), so a person in view costs every candidate
//!    the same few beams instead of deciding the ranking.
//! 4. **Keep by importance.** `n` poses are drawn from the fine pool with probability
//!    proportional to `exp(score / kappa)` (a low-variance draw) and jittered.
//!
//! # Why this, and not random draws or a branch-and-bound correlative matcher
//! The anchor turns the search space into the band (a few hundred to a few thousand cells in
//! an Apartment-sized map) with the heading known to within the beam spacing, so sweeping it
//! costs about `coarse_beams` lookups per cell and the whole call a fixed amount of work,
//! independent of how many poses are asked for (the bench `proposal` measures it, per call and
//! per injected pose). A first version drew ~1000 band cells at random instead of sweeping: it
//! found the truth in room B every time but missed one of the twin rooms A/C in 2 of 5 seeds
//! (a few basin cells among thousands is a lottery again); the sweep finds both in every
//! seed. A branch-and-bound matcher (Olson 2009; Cartographer's fast correlative matcher)
//! enumerates cells x headings, prunes with a max-pooled multi-resolution grid and finds the
//! single global optimum exactly; it does not need the anchor (so it survives a narrow field
//! of view), but it searches all headings (hundreds of root nodes per scan at one-degree
//! steps; not implemented or measured here), returns one answer where twin rooms need two (a
//! top-k variant prunes less), and buys exactness the filter does not need: the filter's own
//! weighting finishes the job from any pose inside the likelihood field's basin.
//!
//! # Limits
//! The anchor assumes the nearest obstacle is inside the field of view and in the map. The
//! further anchors (the next local minima, occlusion-aware, see [`BaseScan::local_minima`])
//! cover a person standing closer than any wall, and the filter's range test removes rejected
//! beams before the scan gets here. Twin places (a translate symmetry of the map) give identical
//! scores, so both are proposed; the draw keeps them in proportion to their scores. The poses
//! are mode-seeking (polished, then jittered by `jitter_xy`, `jitter_theta`), sharper than
//! `eta p(z | x)`; see `mixture::recovery` for what that means for Mixture-MCL's weights.

use rand::RngExt;

use crate::core::FilterRng;
use crate::core::LocalizerError;
use crate::core::{CellState, OccupancyGrid};
use crate::core::{Pose2, normalize_angle};

use super::base_scan::BaseScan;
use super::config::FromSensorConfig;
use super::feature_transform::FeatureTransform;
use super::fine::{Candidate, importance_draw};
use super::scorer::LikelihoodScorer;
use crate::models::sample_standard_normal as standard_normal;

/// Precomputed tables of one map for proposing poses from scans.
#[derive(Debug, Clone)]
pub struct FromSensor {
    pub(super) config: FromSensorConfig,
    width: usize,
    pub(super) resolution: f64,
    origin_x: f64,
    origin_y: f64,
    features: FeatureTransform,
    scorer: LikelihoodScorer,
    /// Free cells sorted by distance to the nearest obstacle, then index.
    band_index: Vec<BandCell>,
}

/// One free cell of the band index.
#[derive(Debug, Clone, Copy)]
pub(super) struct BandCell {
    /// Centre-to-centre distance to the nearest occupied cell, m.
    dist: f32,
    /// Cell index, `iy * width + ix`.
    pub(super) cell: u32,
    /// Direction from the cell centre to the closest point of its nearest occupied cell, rad.
    pub(super) dir: f32,
    /// Its cosine and sine, so the coarse sweep rotates by the anchor's bearing without trig.
    cos: f32,
    sin: f32,
}

/// What one call proposed.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ProposalBatch {
    /// The proposed base poses in the map frame (empty when the scan has no usable anchor).
    pub poses: Vec<Pose2>,
    /// Each pose's likelihood-field score (summed log-likelihood on `max_beams` beams) before
    /// jitter.
    pub log_scores: Vec<f64>,
    /// Candidates drawn and scored to make them.
    pub candidates: usize,
}

/// Beams a score is summed over, and how many of the worst are left out.
pub(super) struct Subset {
    beams: Vec<usize>,
    drop: usize,
}

impl FromSensor {
    /// Precomputes the feature transform, the scoring table and the EDT-sorted free cells of
    /// `map`. `laser_max_range` (m) is the sensor's maximum range, for the uniform `z_rand`
    /// density of the scoring field.
    pub fn new(
        map: &OccupancyGrid,
        laser_max_range: f64,
        config: FromSensorConfig,
    ) -> Result<Self, LocalizerError> {
        config.validate()?;
        if !(laser_max_range.is_finite() && laser_max_range > 0.0) {
            return Err(LocalizerError::invalid(
                "laser_max_range",
                "a finite range > 0 m",
                laser_max_range,
            ));
        }
        let features = FeatureTransform::new(map);
        let scorer = LikelihoodScorer::new(
            map,
            config.z_hit,
            config.z_rand,
            config.sigma_hit,
            config.laser_likelihood_max_dist,
            laser_max_range,
        );
        let o = map.origin();
        let (w, res) = (map.width(), map.resolution());
        let mut band_index: Vec<BandCell> = map
            .cells()
            .iter()
            .enumerate()
            .filter(|(_, c)| **c == CellState::Free)
            .filter_map(|(i, _)| {
                let q = features.nearest(i)?;
                let sx = o.x + ((i % w) as f64 + 0.5) * res;
                let sy = o.y + ((i / w) as f64 + 0.5) * res;
                // The closest point of the occupied cell's square: a beam stops at the face.
                let (qx, qy) = (o.x + (q % w) as f64 * res, o.y + (q / w) as f64 * res);
                let px = sx.clamp(qx, qx + res);
                let py = sy.clamp(qy, qy + res);
                let dir = (py - sy).atan2(px - sx);
                Some(BandCell {
                    dist: features.distance(i) as f32,
                    cell: i as u32,
                    dir: dir as f32,
                    cos: dir.cos() as f32,
                    sin: dir.sin() as f32,
                })
            })
            .collect();
        if band_index.is_empty() {
            return Err(LocalizerError::NoFreeSpace);
        }
        band_index.sort_by(|a, b| a.dist.total_cmp(&b.dist).then(a.cell.cmp(&b.cell)));
        Ok(Self {
            config,
            width: map.width(),
            resolution: map.resolution(),
            origin_x: o.x,
            origin_y: o.y,
            features,
            scorer,
            band_index,
        })
    }

    /// The configuration in force.
    pub fn config(&self) -> &FromSensorConfig {
        &self.config
    }

    /// The scoring table (for callers that want to rank poses the same way).
    pub fn scorer(&self) -> &LikelihoodScorer {
        &self.scorer
    }

    /// Approximate heap size of the precomputed tables in bytes.
    pub fn memory_bytes(&self) -> usize {
        self.features.memory_bytes()
            + self.scorer.memory_bytes()
            + self.band_index.len() * std::mem::size_of::<BandCell>()
    }

    /// The slice of `band_index` whose distance is within the band around `range`.
    fn band(&self, range: f64) -> &[BandCell] {
        let centre = range + 0.5 * self.resolution;
        let half = self.config.band_cells * self.resolution;
        let (lo, hi) = ((centre - half) as f32, (centre + half) as f32);
        let a = self.band_index.partition_point(|e| e.dist < lo);
        let b = self.band_index.partition_point(|e| e.dist <= hi);
        &self.band_index[a..b.max(a)]
    }

    /// Proposes `n` base poses for `scan` (already in the base frame). Returns an empty batch
    /// when `n` is 0 or the scan has no return whose range matches any free cell's distance to
    /// an obstacle; the caller then falls back to its uniform injector.
    pub fn propose(&self, scan: &BaseScan, n: usize, rng: &mut FilterRng) -> ProposalBatch {
        if n == 0 || scan.beams.is_empty() {
            return ProposalBatch::default();
        }
        let cfg = &self.config;
        let anchors: Vec<(usize, &[BandCell])> = scan
            .local_minima(2, cfg.occlusion_jump, cfg.anchor_beams)
            .into_iter()
            .map(|a| (a, self.band(scan.beams[a].range)))
            .filter(|(_, band)| !band.is_empty())
            .collect();
        if anchors.is_empty() {
            return ProposalBatch::default();
        }
        let coarse_beams = self.subset(scan, cfg.coarse_beams);
        let heading_beams = self.subset(scan, cfg.heading_beams);
        let score_beams = self.subset(scan, cfg.max_beams);
        let mut coarse = self.coarse_sweep(scan, &anchors, &coarse_beams, rng);
        let swept = coarse.len();
        best_first(&mut coarse, cfg.fine_candidates);
        // Fine stage: heading search about the sensor, then the full score.
        let mut pool: Vec<Candidate> = coarse
            .iter()
            .map(|&(_, slot, c)| {
                let bearing = scan.beams[anchors[slot].0].bearing;
                let theta0 = c.dir as f64 - bearing;
                let pose = self.best_heading(scan, c, theta0, &heading_beams);
                let score = self.eval(&pose, scan, &score_beams);
                Candidate { pose, score }
            })
            .collect();
        self.refine_best(&mut pool, scan, &score_beams);
        let picked = importance_draw(&pool, n, cfg.kappa, rng);
        let mut batch = ProposalBatch {
            poses: Vec::with_capacity(n),
            log_scores: Vec::with_capacity(n),
            candidates: swept,
        };
        for i in picked {
            let c = pool[i];
            let pose = Pose2::new(
                c.pose.x + cfg.jitter_xy * standard_normal(rng),
                c.pose.y + cfg.jitter_xy * standard_normal(rng),
                normalize_angle(c.pose.theta + cfg.jitter_theta * standard_normal(rng)),
            );
            batch.poses.push(pose);
            batch.log_scores.push(c.score);
        }
        batch
    }

    /// Step 2, the coarse sweep: (score on `beams`, anchor slot, band cell) for every cell
    /// visited in each anchor's band (all of it up to `coarse_budget` cells, else an even
    /// stride from a random offset).
    fn coarse_sweep(
        &self,
        scan: &BaseScan,
        anchors: &[(usize, &[BandCell])],
        beams: &Subset,
        rng: &mut FilterRng,
    ) -> Vec<(f64, usize, BandCell)> {
        let budget = self.config.coarse_budget;
        let mut coarse = Vec::new();
        for (slot, &(a, band)) in anchors.iter().enumerate() {
            let bearing = scan.beams[a].bearing;
            let (sb, cb) = bearing.sin_cos();
            let visited: Vec<BandCell> = if band.len() <= budget {
                band.to_vec()
            } else {
                let stride = band.len() as f64 / budget as f64;
                let offset = rng.random::<f64>() * stride;
                (0..budget)
                    .map(|k| band[((offset + k as f64 * stride) as usize).min(band.len() - 1)])
                    .collect()
            };
            for c in visited {
                // Heading dir - bearing by the angle-difference identities.
                let (cd, sd) = (c.cos as f64, c.sin as f64);
                let (co, si) = (cd * cb + sd * sb, sd * cb - cd * sb);
                let (sx, sy) = self.cell_centre(c.cell as usize);
                let x = sx - (co * scan.origin_x - si * scan.origin_y);
                let y = sy - (si * scan.origin_x + co * scan.origin_y);
                let score =
                    self.scorer
                        .score_trimmed_cs(x, y, co, si, scan, &beams.beams, beams.drop);
                coarse.push((score, slot, c));
            }
        }
        coarse
    }

    /// `n` evenly spaced beams of `scan` with the count of worst ones to leave out.
    fn subset(&self, scan: &BaseScan, n: usize) -> Subset {
        let beams = scan.evenly_spaced(n);
        let drop = (self.config.trim_fraction * beams.len() as f64).round() as usize;
        Subset { beams, drop }
    }

    /// The trimmed likelihood-field score of `pose` on `subset`.
    #[inline]
    pub(super) fn eval(&self, pose: &Pose2, scan: &BaseScan, subset: &Subset) -> f64 {
        self.scorer
            .score_trimmed(pose, scan, &subset.beams, subset.drop)
    }

    /// World coordinates of the centre of cell `cell`.
    #[inline]
    pub(super) fn cell_centre(&self, cell: usize) -> (f64, f64) {
        (
            self.origin_x + ((cell % self.width) as f64 + 0.5) * self.resolution,
            self.origin_y + ((cell / self.width) as f64 + 0.5) * self.resolution,
        )
    }
}

/// Keeps the `keep` best of the coarse sweep (at least one), best first; ties by anchor slot,
/// then cell, so the order never depends on the sort's internals.
fn best_first(coarse: &mut Vec<(f64, usize, BandCell)>, keep: usize) {
    let keep = keep.min(coarse.len()).max(1);
    let by_score = |a: &(f64, usize, BandCell), b: &(f64, usize, BandCell)| {
        b.0.total_cmp(&a.0)
            .then(a.1.cmp(&b.1))
            .then(a.2.cell.cmp(&b.2.cell))
    };
    if keep < coarse.len() {
        coarse.select_nth_unstable_by(keep - 1, by_score);
        coarse.truncate(keep);
    }
    coarse.sort_by(by_score);
}
