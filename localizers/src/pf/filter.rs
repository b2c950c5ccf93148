//! The particle filter: propagate (Table 8.2 line 3), optionally reject beams (Table 8.4),
//! weight in log space (line 4, tempered by kappa), hand the weighted set to the recovery part,
//! normalize, and resample (low-variance comb, or KLD-sampling) with injection (Table 8.3).
//!
//! Determinism: propagation uses one sub-stream per fixed chunk of 512 particles, seeded from
//! one draw of the filter's generator per update; weighting is pure. Chunk boundaries do not
//! depend on the thread count, so a rayon update is bit-identical to a single-threaded one.

use std::cell::OnceCell;
use std::sync::Arc;

use rand::RngExt;
use rayon::prelude::*;

use crate::core::LaserScan;
use crate::core::LocalizerError;
use crate::core::{Diagnostics, Estimate, WeightedPose};
use crate::core::{FilterRng, filter_rng, substream_seed};
use crate::core::{OdometryControl, Pose2, normalize_angle};
use crate::models::BeamModel;
use crate::models::SensorModel;
use crate::models::nav2_converged;
use crate::models::sample_standard_normal;
use crate::models::sample_with_std_devs;
use crate::models::{omni_std_devs, sample_omni};

use super::cluster::dominant_cluster;
use super::config::FilterConfig;
use super::inject_resample::{ResampleTargets, resample_with_injection};
use super::injector::FreeSpace;
use super::range_test::RangeTest;
use super::recovery::{Recovery, WeightingContext};
use super::resample::effective_sample_size;

/// Particles per propagation/weighting chunk (fixed, so results ignore the thread count).
pub const CHUNK: usize = 512;

/// One particle filter with a sensor model `S` and a recovery part `R`.
pub struct ParticleFilter<S: SensorModel, R: Recovery> {
    pub(crate) name: String,
    pub(crate) config: FilterConfig,
    sensor: S,
    recovery: R,
    range_test: Option<RangeTest>,
    free: Arc<FreeSpace>,
    poses: Vec<Pose2>,
    weights: Vec<f64>,
    prior: Vec<Pose2>,
    log_q: Vec<f64>,
    log_w: Vec<f64>,
    next: Vec<Pose2>,
    /// Normalized weights of the weighted predicted set, kept when a resampling replaced it
    /// (its poses are then in `next`): the posterior the estimate is computed from.
    posterior_weights: Vec<f64>,
    /// Whether the estimate comes from (`next`, `posterior_weights`) rather than the current set.
    estimate_from_posterior: bool,
    rng: FilterRng,
    pub(crate) initialized: bool,
    pub(crate) last_odom: Option<Pose2>,
    /// Odometry pose of the latest update, gated or not (the estimate is carried to it).
    pub(crate) latest_odom: Option<Pose2>,
    estimate: OnceCell<Option<Estimate>>,
    /// Nav2's convergence flag of the set, updated at every resampling (beam skipping reads it).
    converged: bool,
    /// Corrections since initialization, for `resample_interval`.
    corrections: u64,
}

impl<S: SensorModel, R: Recovery> ParticleFilter<S, R> {
    /// A filter named `name` (for reports). `range_test_model` is the beam model whose
    /// mixture defines `test_range_measurement`; it is required when `config.range_test` is set.
    pub fn new(
        name: impl Into<String>,
        config: FilterConfig,
        sensor: S,
        recovery: R,
        range_test_model: Option<BeamModel>,
        free: Arc<FreeSpace>,
        seed: u64,
    ) -> Result<Self, LocalizerError> {
        config.validate()?;
        let range_test = match (config.range_test, range_test_model) {
            (Some(p), Some(model)) => Some(RangeTest {
                model,
                chi_rej: p.chi_rej,
                sample_size: p.sample_size,
            }),
            (Some(_), None) => {
                return Err(LocalizerError::invalid(
                    "chi_rej",
                    "a beam model for the range test",
                    "none",
                ));
            }
            (None, _) => None,
        };
        Ok(Self {
            name: name.into(),
            config,
            sensor,
            recovery,
            range_test,
            free,
            poses: Vec::new(),
            weights: Vec::new(),
            prior: Vec::new(),
            log_q: Vec::new(),
            log_w: Vec::new(),
            next: Vec::new(),
            posterior_weights: Vec::new(),
            estimate_from_posterior: false,
            rng: filter_rng(seed),
            initialized: false,
            last_odom: None,
            latest_odom: None,
            estimate: OnceCell::new(),
            converged: false,
            corrections: 0,
        })
    }

    /// The configuration.
    pub fn config(&self) -> &FilterConfig {
        &self.config
    }
    /// The sensor model.
    pub fn sensor(&self) -> &S {
        &self.sensor
    }
    /// The recovery part.
    pub fn recovery(&self) -> &R {
        &self.recovery
    }
    /// The recovery part, mutably.
    pub fn recovery_mut(&mut self) -> &mut R {
        &mut self.recovery
    }
    /// The current particles.
    pub fn particles(&self) -> &[Pose2] {
        &self.poses
    }
    /// Their normalized weights.
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    fn set_uniform(&mut self, poses: Vec<Pose2>) {
        let n = poses.len();
        self.poses = poses;
        self.weights = vec![1.0 / n as f64; n];
        self.estimate = OnceCell::new();
        self.estimate_from_posterior = false;
        self.initialized = true;
        self.last_odom = None;
        self.latest_odom = None;
        self.recovery.reset();
        // As Nav2's `pf_init`: a fresh set is not converged until its first resampling.
        self.converged = false;
        self.corrections = 0;
    }

    /// Replaces the particle set (weights are normalized here); for tests and experiments.
    pub fn set_particles(
        &mut self,
        poses: Vec<Pose2>,
        weights: Vec<f64>,
    ) -> Result<(), LocalizerError> {
        let s: f64 = weights.iter().sum();
        if poses.is_empty() || poses.len() != weights.len() || !(s > 0.0 && s.is_finite()) {
            return Err(LocalizerError::invalid(
                "particles",
                "a non-empty set with as many positive finite weights as poses",
                format!("{} poses, {} weights, sum {s}", poses.len(), weights.len()),
            ));
        }
        self.set_uniform(poses);
        self.weights = weights.iter().map(|w| w / s).collect();
        Ok(())
    }

    /// Global localization: `max_particles` poses uniform over free space.
    pub fn initialize_global(&mut self) {
        let n = self.config.target_count();
        let poses = (0..n).map(|_| self.free.sample(&mut self.rng)).collect();
        self.set_uniform(poses);
    }

    /// Position tracking: `max_particles` poses from N(mean, covariance) (x, y, theta; m^2,
    /// rad^2). Refuses a covariance that is not symmetric positive semi-definite.
    pub fn initialize_tracking(
        &mut self,
        mean: &Pose2,
        covariance: &[[f64; 3]; 3],
    ) -> Result<(), LocalizerError> {
        let l = cholesky_psd(covariance)?;
        let n = self.config.target_count();
        let mut poses = Vec::with_capacity(n);
        for _ in 0..n {
            let e = [
                sample_standard_normal(&mut self.rng),
                sample_standard_normal(&mut self.rng),
                sample_standard_normal(&mut self.rng),
            ];
            let d: Vec<f64> = (0..3)
                .map(|r| (0..=r).map(|c| l[r][c] * e[c]).sum())
                .collect();
            poses.push(Pose2::new(
                mean.x + d[0],
                mean.y + d[1],
                normalize_angle(mean.theta + d[2]),
            ));
        }
        self.set_uniform(poses);
        Ok(())
    }

    /// Approximate heap bytes: particle buffers plus the sensor model's tables.
    pub fn memory_bytes(&self) -> usize {
        let pose = std::mem::size_of::<Pose2>();
        let f = std::mem::size_of::<f64>();
        (self.poses.capacity() + self.prior.capacity() + self.next.capacity()) * pose
            + (self.weights.capacity()
                + self.posterior_weights.capacity()
                + self.log_q.capacity()
                + self.log_w.capacity())
                * f
            + self.sensor.memory_bytes()
            + self.recovery.memory_bytes()
            + self.free.len() * 8
    }

    /// The dominant cluster of the posterior (computed once per update, on demand). After a
    /// resampling that is the weighted predicted set the resampler drew from, not the new set:
    /// the new set holds injected poses no measurement has weighted yet, and at a high
    /// `p_inject` those spread over the whole map and join every bin into one cluster whose
    /// mean is meaningless. Resampling itself only adds noise to the estimate.
    pub fn estimate(&self) -> Option<Estimate> {
        *self.estimate.get_or_init(|| {
            if self.estimate_from_posterior {
                dominant_cluster(&self.next, &self.posterior_weights, &self.config.cluster)
            } else {
                dominant_cluster(&self.poses, &self.weights, &self.config.cluster)
            }
        })
    }

    fn propagate(&mut self, u: &OdometryControl) {
        if u.rot1 == 0.0 && u.trans == 0.0 && u.rot2 == 0.0 {
            return; // zero control: the motion model is the identity, draw nothing
        }
        let seed = self.rng.random::<u64>();
        let omni = self.config.omni_alpha5;
        let sd = match omni {
            None => self.config.motion.std_devs(u),
            Some(alpha5) => omni_std_devs(&self.config.motion, alpha5, u),
        };
        let f = |(k, chunk): (usize, &mut [Pose2])| {
            let mut r = filter_rng(substream_seed(seed, k as u64));
            for p in chunk {
                *p = match omni {
                    None => sample_with_std_devs(u, &sd, p, &mut r),
                    Some(_) => sample_omni(u, &sd, p, &mut r),
                };
            }
        };
        if self.config.parallel {
            self.poses.par_chunks_mut(CHUNK).enumerate().for_each(f);
        } else {
            self.poses.chunks_mut(CHUNK).enumerate().for_each(f);
        }
    }

    fn weigh(&mut self, scan: &crate::models::PreparedScan) {
        self.log_q.resize(self.poses.len(), 0.0);
        let sensor = &self.sensor;
        let f = |(p, o): (&[Pose2], &mut [f64])| sensor.log_likelihood_batch(scan, p, o);
        if self.config.parallel {
            self.poses
                .par_chunks(CHUNK)
                .zip(self.log_q.par_chunks_mut(CHUNK))
                .for_each(f);
        } else {
            self.poses
                .chunks(CHUNK)
                .zip(self.log_q.chunks_mut(CHUNK))
                .for_each(f);
        }
    }

    /// One full filter step with control `u` (no `update_min_d`/`update_min_a` gating; the
    /// [`crate::Localizer`] implementation gates and forms `u` from odometry poses).
    pub fn step(
        &mut self,
        u: &OdometryControl,
        scan: &LaserScan,
        want_particles: bool,
    ) -> Result<Diagnostics, LocalizerError> {
        if !self.initialized {
            return Err(LocalizerError::Diverged("update before initialize".into()));
        }
        self.estimate = OnceCell::new();
        self.estimate_from_posterior = false;
        let mut prepared = self.sensor.prepare(scan);
        self.prior.clear();
        self.prior.extend_from_slice(&self.poses);
        self.propagate(u);
        let mut d = Diagnostics {
            particle_count: self.poses.len(),
            ..Diagnostics::default()
        };
        if let Some(rt) = &self.range_test {
            d.rejected_beams = rt.apply(&mut prepared, &self.poses, &self.weights, &mut self.rng);
        }
        d.rejected_beams += self
            .sensor
            .skip_beams(&mut prepared, &self.poses, self.converged);
        if self.sensor.used_beams(&prepared) == 0 {
            // No usable beam: the scan carries no evidence; keep the prediction.
            d.lost_signal = false;
            d.corrected = false;
            self.recovery.report(&mut d);
            self.fill_particles(&mut d, want_particles);
            return Ok(d);
        }
        self.weigh(&prepared);
        let inv_kappa = 1.0 / self.config.kappa;
        self.log_w.clear();
        let mut w_avg = 0.0;
        for ((&w, &lq), _) in self.weights.iter().zip(&self.log_q).zip(&self.poses) {
            self.log_w.push(w.ln() + lq * inv_kappa);
            w_avg += w * self.sensor.level(lq, &prepared);
        }
        let target = self.config.target_count();
        let plan = self.recovery.after_weighting(WeightingContext {
            poses: &mut self.poses,
            log_weights: &mut self.log_w,
            log_likelihoods: &self.log_q,
            prior_poses: &self.prior,
            prior_weights: &self.weights,
            control: u,
            motion: &self.config.motion,
            scan: &prepared,
            sensor: &self.sensor,
            kappa: self.config.kappa,
            rng: &mut self.rng,
            w_avg,
            target_count: target,
        })?;
        if self.poses.len() != self.log_w.len() || self.poses.is_empty() {
            return Err(LocalizerError::Diverged(format!(
                "recovery left {} poses with {} weights",
                self.poses.len(),
                self.log_w.len()
            )));
        }
        // Normalize in log space.
        let max = self.log_w.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        if self.log_w.iter().any(|v| v.is_nan()) {
            return Err(LocalizerError::Diverged("NaN importance weight".into()));
        }
        let n = self.poses.len();
        if max == f64::NEG_INFINITY {
            // Every particle is impossible under the model: no information to resample on.
            // Keep the set with uniform weights and say so (Nav2 does the same silently).
            self.weights = vec![1.0 / n as f64; n];
            d.lost_signal = true;
        } else {
            self.weights.clear();
            self.weights
                .extend(self.log_w.iter().map(|v| (v - max).exp()));
            let s: f64 = self.weights.iter().sum();
            self.weights.iter_mut().for_each(|w| *w /= s);
        }
        let ess = effective_sample_size(&self.weights);
        d.ess = Some(ess);
        d.w_avg = Some(w_avg);
        let skip = match self.config.resample_ess_ratio {
            Some(r) => {
                ess >= r * n as f64 && !plan.force_resample && plan.p_inject <= 0.0 && n == target
            }
            None => false,
        };
        // Nav2's `resample_interval`: resample at every n-th correction only (a recovery part
        // that changed the set still gets its resampling).
        self.corrections += 1;
        let interval = self.config.resample_interval.max(1) as u64;
        let off_interval = !self.corrections.is_multiple_of(interval) && !plan.force_resample;
        if !skip && !off_interval {
            d.injected = self.resample(plan.p_inject, &prepared);
            self.converged = nav2_converged(&self.poses);
        }
        d.particle_count = self.poses.len();
        d.corrected = true;
        self.recovery.report(&mut d);
        self.fill_particles(&mut d, want_particles);
        Ok(d)
    }

    /// Resamples with each new sample injected with probability `p_inject` (see
    /// [`super::inject_resample`]); returns the injected count.
    fn resample(&mut self, p_inject: f64, scan: &crate::models::PreparedScan) -> usize {
        let targets = ResampleTargets {
            kld: self.config.kld.as_ref(),
            min_particles: self.config.min_particles,
            max_particles: self.config.max_particles,
            p_inject,
        };
        let injected = resample_with_injection(
            &self.poses,
            &self.weights,
            &targets,
            &mut self.recovery,
            scan,
            &mut self.rng,
            &mut self.next,
        );
        std::mem::swap(&mut self.poses, &mut self.next);
        std::mem::swap(&mut self.weights, &mut self.posterior_weights);
        self.estimate_from_posterior = true;
        let n = self.poses.len();
        self.weights.clear();
        self.weights.resize(n, 1.0 / n as f64);
        injected
    }

    fn fill_particles(&self, d: &mut Diagnostics, want: bool) {
        if want {
            d.particles = Some(
                self.poses
                    .iter()
                    .zip(&self.weights)
                    .map(|(p, w)| WeightedPose {
                        pose: *p,
                        weight: *w,
                    })
                    .collect(),
            );
        }
    }
}

/// Lower-triangular L with L L^T = c for a symmetric positive semi-definite 3x3 matrix.
#[allow(clippy::needless_range_loop)] // index notation mirrors the textbook algorithm
fn cholesky_psd(c: &[[f64; 3]; 3]) -> Result<[[f64; 3]; 3], LocalizerError> {
    let bad = |why: &str| {
        LocalizerError::invalid(
            "covariance",
            format!("a symmetric positive semi-definite 3x3 matrix ({why})"),
            format!("{c:?}"),
        )
    };
    for r in 0..3 {
        for k in 0..3 {
            if !c[r][k].is_finite() || (c[r][k] - c[k][r]).abs() > 1e-9 * (1.0 + c[r][k].abs()) {
                return Err(bad("not symmetric or not finite"));
            }
        }
    }
    let mut l = [[0.0f64; 3]; 3];
    for j in 0..3 {
        let mut s = c[j][j];
        for k in 0..j {
            s -= l[j][k] * l[j][k];
        }
        if s < -1e-12 {
            return Err(bad("not positive semi-definite"));
        }
        let d = s.max(0.0).sqrt();
        l[j][j] = d;
        for i in j + 1..3 {
            let mut t = c[i][j];
            for k in 0..j {
                t -= l[i][k] * l[j][k];
            }
            l[i][j] = if d > 1e-150 { t / d } else { 0.0 };
            if d <= 1e-150 && t.abs() > 1e-9 {
                return Err(bad("not positive semi-definite"));
            }
        }
    }
    Ok(l)
}
