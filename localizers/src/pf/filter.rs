//! The particle filter's state and its life outside an update: construction, the global and
//! tracking initializations (Table 8.2's x_0), explicit particle sets, the estimate (the
//! dominant cluster) and the memory it holds. One update is in `step.rs`.

use std::cell::OnceCell;
use std::sync::Arc;

use crate::core::LocalizerError;
use crate::core::{Estimate, FilterRng, Pose2, filter_rng, normalize_angle};
use crate::models::BeamModel;
use crate::models::SensorModel;
use crate::models::sample_standard_normal;

use super::cluster::dominant_cluster;
use super::config::FilterConfig;
use super::injector::FreeSpace;
use super::range_test::RangeTest;
use super::recovery::Recovery;

/// Particles per propagation/weighting chunk (fixed, so results ignore the thread count).
pub const CHUNK: usize = 512;

/// One particle filter with a sensor model `S` and a recovery part `R`.
pub struct ParticleFilter<S: SensorModel, R: Recovery> {
    pub(crate) name: String,
    pub(crate) config: FilterConfig,
    pub(super) sensor: S,
    pub(super) recovery: R,
    pub(super) range_test: Option<RangeTest>,
    pub(super) free: Arc<FreeSpace>,
    pub(super) poses: Vec<Pose2>,
    pub(super) weights: Vec<f64>,
    pub(super) prior: Vec<Pose2>,
    pub(super) log_q: Vec<f64>,
    pub(super) log_w: Vec<f64>,
    pub(super) next: Vec<Pose2>,
    /// Normalized weights of the weighted predicted set, kept when a resampling replaced it
    /// (its poses are then in `next`): the posterior the estimate is computed from.
    pub(super) posterior_weights: Vec<f64>,
    /// Whether the estimate comes from (`next`, `posterior_weights`) rather than the current set.
    pub(super) estimate_from_posterior: bool,
    pub(super) rng: FilterRng,
    pub(crate) initialized: bool,
    pub(crate) last_odom: Option<Pose2>,
    /// Odometry pose of the latest update, gated or not (the estimate is carried to it).
    pub(crate) latest_odom: Option<Pose2>,
    pub(super) estimate: OnceCell<Option<Estimate>>,
    /// Nav2's convergence flag of the set, updated at every resampling (beam skipping reads it).
    pub(super) converged: bool,
    /// Corrections since initialization, for `resample_interval`.
    pub(super) corrections: u64,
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
