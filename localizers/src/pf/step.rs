//! One update of the particle filter as the book's steps, in order: predict (Table 8.2
//! line 3), reject beams (Table 8.4), weigh in log space (line 4, tempered by kappa), hand
//! the weighted set to the recovery part, normalize, and resample with injection (Table 8.3).
//! [`ParticleFilter::step`] reads as that list; each stage is a method below.
//!
//! Determinism: propagation uses one sub-stream per fixed chunk of [`CHUNK`] particles, seeded
//! from one draw of the filter's generator per update; weighting is pure. Chunk boundaries do
//! not depend on the thread count, so a rayon update is bit-identical to a single-threaded one.

use std::cell::OnceCell;

use rand::RngExt;
use rayon::prelude::*;

use crate::core::{Diagnostics, LaserScan, LocalizerError, OdometryControl, WeightedPose};
use crate::core::{Pose2, filter_rng, substream_seed};
use crate::models::{
    PreparedScan, SensorModel, nav2_converged, omni_std_devs, sample_omni, sample_with_std_devs,
};

use super::filter::{CHUNK, ParticleFilter};
use super::inject_resample::{ResampleTargets, resample_with_injection};
use super::recovery::{Recovery, RecoveryPlan, WeightingContext};
use super::resample::effective_sample_size;

impl<S: SensorModel, R: Recovery> ParticleFilter<S, R> {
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
        self.predict(u);
        let mut d = Diagnostics {
            particle_count: self.poses.len(),
            rejected_beams: self.reject_beams(&mut prepared),
            ..Diagnostics::default()
        };
        if self.sensor.used_beams(&prepared) == 0 {
            // No usable beam: the scan carries no evidence; keep the prediction.
            return Ok(self.finish(d, want_particles));
        }
        self.weigh(&prepared);
        let w_avg = self.importance_log_weights(&prepared);
        let plan = self.plan_recovery(u, &prepared, w_avg)?;
        d.lost_signal = self.normalize()?;
        let ess = effective_sample_size(&self.weights);
        d.ess = Some(ess);
        d.w_avg = Some(w_avg);
        if self.resample_due(ess, &plan) {
            d.injected = self.resample(plan.p_inject, &prepared);
            self.converged = nav2_converged(&self.poses);
        }
        d.particle_count = self.poses.len();
        d.corrected = true;
        Ok(self.finish(d, want_particles))
    }

    /// Keeps the previous set as the prior and moves every particle by the motion model.
    fn predict(&mut self, u: &OdometryControl) {
        self.prior.clear();
        self.prior.extend_from_slice(&self.poses);
        self.propagate(u);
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

    /// Rejects beams by the range test (Table 8.4), when configured, and by the sensor
    /// model's own beam skipping; returns how many were rejected.
    fn reject_beams(&mut self, prepared: &mut PreparedScan) -> usize {
        let mut rejected = 0;
        if let Some(rt) = &self.range_test {
            rejected = rt.apply(prepared, &self.poses, &self.weights, &mut self.rng);
        }
        rejected
            + self
                .sensor
                .skip_beams(prepared, &self.poses, self.converged)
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

    /// The unnormalized log importance weights `ln w_{t-1} + log q / kappa` into `log_w`;
    /// returns `w_avg`, the previous-weight mean of each particle's level statistic.
    fn importance_log_weights(&mut self, prepared: &PreparedScan) -> f64 {
        let inv_kappa = 1.0 / self.config.kappa;
        self.log_w.clear();
        let mut w_avg = 0.0;
        for (&w, &lq) in self.weights.iter().zip(&self.log_q) {
            self.log_w.push(w.ln() + lq * inv_kappa);
            w_avg += w * self.sensor.level(lq, prepared);
        }
        w_avg
    }

    /// Hands the weighted predicted set to the recovery part, which may append poses and asks
    /// for injection or a forced resampling.
    fn plan_recovery(
        &mut self,
        u: &OdometryControl,
        prepared: &PreparedScan,
        w_avg: f64,
    ) -> Result<RecoveryPlan, LocalizerError> {
        let target = self.config.target_count();
        let plan = self.recovery.after_weighting(WeightingContext {
            poses: &mut self.poses,
            log_weights: &mut self.log_w,
            log_likelihoods: &self.log_q,
            prior_poses: &self.prior,
            prior_weights: &self.weights,
            control: u,
            motion: &self.config.motion,
            scan: prepared,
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
        Ok(plan)
    }

    /// Normalizes `log_w` into `weights` in log space. Returns whether every particle was
    /// impossible under the model: the set is then kept with uniform weights (Nav2 does the
    /// same silently) and the update says it is lost, as there is nothing to resample on.
    fn normalize(&mut self) -> Result<bool, LocalizerError> {
        let max = self.log_w.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        if self.log_w.iter().any(|v| v.is_nan()) {
            return Err(LocalizerError::Diverged("NaN importance weight".into()));
        }
        let n = self.poses.len();
        if max == f64::NEG_INFINITY {
            self.weights = vec![1.0 / n as f64; n];
            return Ok(true);
        }
        self.weights.clear();
        self.weights
            .extend(self.log_w.iter().map(|v| (v - max).exp()));
        let s: f64 = self.weights.iter().sum();
        self.weights.iter_mut().for_each(|w| *w /= s);
        Ok(false)
    }

    /// Whether this correction resamples: not while the effective sample size stays above
    /// `resample_ess_ratio` of the set and nothing asks for it, and only at every
    /// `resample_interval`-th correction (Nav2's), unless the recovery part changed the set.
    fn resample_due(&mut self, ess: f64, plan: &RecoveryPlan) -> bool {
        let n = self.poses.len();
        let target = self.config.target_count();
        let skip = match self.config.resample_ess_ratio {
            Some(r) => {
                ess >= r * n as f64 && !plan.force_resample && plan.p_inject <= 0.0 && n == target
            }
            None => false,
        };
        self.corrections += 1;
        let interval = self.config.resample_interval.max(1) as u64;
        let off_interval = !self.corrections.is_multiple_of(interval) && !plan.force_resample;
        !skip && !off_interval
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

    /// Lets the recovery part report its state and attaches the hypotheses when asked.
    fn finish(&self, mut d: Diagnostics, want_particles: bool) -> Diagnostics {
        self.recovery.report(&mut d);
        self.fill_particles(&mut d, want_particles);
        d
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
