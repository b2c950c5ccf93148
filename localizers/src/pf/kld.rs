//! KLD-sampling (Fox 2003): draw particles until their number exceeds the bound that keeps
//! the KL divergence between the sample-based and the true posterior below `pf_err` with
//! probability `pf_z`, given the number k of histogram bins the samples occupy.
//!
//! By default `pf_z` is the *probability* 1 - delta (Nav2's default 0.99) and the bound uses its
//! standard normal quantile z_{1-delta} = Phi^-1(pf_z) (2.326 for 0.99). Nav2 AMCL plugs the
//! number into the formula as the quantile itself (`pop_z` in `nav2_amcl/src/pf/pf.c`,
//! `pf_resample_limit`), which yields a smaller bound than its own documentation promises;
//! [`PfZKind::ZValue`] reproduces that, for configurations taken from Nav2.

use std::collections::HashSet;
use std::hash::{BuildHasherDefault, Hasher};

use rand::RngExt;

use crate::core::FilterRng;
use crate::core::LocalizerError;
use crate::core::Pose2;
use crate::models::normal_quantile;

use super::resample::AliasTable;

/// What the number `pf_z` means.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PfZKind {
    /// A probability 1 - delta in (0, 1), turned into its standard normal quantile.
    #[default]
    Probability,
    /// The z-value itself, used as is in Fox's bound (Nav2's `pop_z`, `pf.c`).
    ZValue,
}

/// KLD-sampling parameters (Nav2 names).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KldParams {
    /// Bound on the KL divergence, epsilon (Nav2 `pf_err`, default 0.05).
    pub pf_err: f64,
    /// Probability 1 - delta that the bound holds (Nav2 `pf_z`, default 0.99).
    pub pf_z: f64,
    /// Histogram bin edge in x and y, metres (Nav2 uses 0.5).
    pub bin_xy: f64,
    /// Histogram bin edge in heading, radians (Nav2 uses 10 degrees).
    pub bin_theta: f64,
    /// Whether `pf_z` is a probability or Nav2's raw z-value.
    pub pf_z_kind: PfZKind,
}

impl Default for KldParams {
    fn default() -> Self {
        Self {
            pf_err: 0.05,
            pf_z: 0.99,
            bin_xy: 0.5,
            bin_theta: 10f64.to_radians(),
            pf_z_kind: PfZKind::Probability,
        }
    }
}

impl KldParams {
    /// Refuses bad values, naming them.
    pub fn validate(&self) -> Result<(), LocalizerError> {
        if !(self.pf_err.is_finite() && self.pf_err > 0.0) {
            return Err(LocalizerError::invalid(
                "pf_err",
                "a finite value > 0",
                self.pf_err,
            ));
        }
        match self.pf_z_kind {
            PfZKind::Probability if !(self.pf_z > 0.0 && self.pf_z < 1.0) => {
                return Err(LocalizerError::invalid(
                    "pf_z",
                    "a probability in (0, 1), e.g. 0.99",
                    self.pf_z,
                ));
            }
            PfZKind::ZValue if !self.pf_z.is_finite() => {
                return Err(LocalizerError::invalid(
                    "pf_z",
                    "a finite z-value, e.g. 0.99 (Nav2)",
                    self.pf_z,
                ));
            }
            _ => {}
        }
        if !(self.bin_xy.is_finite() && self.bin_xy > 0.0) {
            return Err(LocalizerError::invalid(
                "kld_bin_xy",
                "a finite bin size > 0 m",
                self.bin_xy,
            ));
        }
        if !(self.bin_theta.is_finite() && self.bin_theta > 0.0) {
            return Err(LocalizerError::invalid(
                "kld_bin_theta",
                "a finite bin size > 0 rad",
                self.bin_theta,
            ));
        }
        Ok(())
    }

    /// The z of Fox's bound: Phi^-1(pf_z) for a probability, `pf_z` itself for a z-value.
    pub fn z_quantile(&self) -> f64 {
        match self.pf_z_kind {
            PfZKind::Probability => normal_quantile(self.pf_z).unwrap_or(f64::NAN),
            PfZKind::ZValue => self.pf_z,
        }
    }
}

/// Fox's bound for `k` occupied bins: the Wilson-Hilferty approximation of the chi-square
/// quantile, n = (k-1)/(2 eps) * (1 - 2/(9(k-1)) + sqrt(2/(9(k-1))) z)^3. 0 for k <= 1.
pub fn kld_bound(k: usize, pf_err: f64, z: f64) -> f64 {
    if k <= 1 {
        return 0.0;
    }
    let km1 = (k - 1) as f64;
    let a = 2.0 / (9.0 * km1);
    let x = 1.0 - a + a.sqrt() * z;
    km1 / (2.0 * pf_err) * x * x * x
}

/// A deterministic hasher (FNV-1a) for bin keys: no random state, so runs replay exactly.
#[derive(Default)]
struct Fnv(u64);

impl Hasher for Fnv {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        let mut h = if self.0 == 0 {
            0xcbf2_9ce4_8422_2325
        } else {
            self.0
        };
        for b in bytes {
            h ^= *b as u64;
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
        self.0 = h;
    }
}

fn bin_of(p: &Pose2, params: &KldParams) -> (i32, i32, i32) {
    (
        (p.x / params.bin_xy).floor() as i32,
        (p.y / params.bin_xy).floor() as i32,
        (p.theta / params.bin_theta).floor() as i32,
    )
}

/// What one KLD-sampling pass drew.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct KldDraw {
    /// Samples appended (injected ones included).
    pub count: usize,
    /// Of those, samples that came from the injector.
    pub injected: usize,
}

/// KLD-sampling resampler: appends i.i.d. draws from (`poses`, `weights`) to `out` until
/// their count reaches max(Fox's bound, `min_particles`), or `max_particles`. Returns the count.
pub fn kld_resample(
    poses: &[Pose2],
    weights: &[f64],
    params: &KldParams,
    min_particles: usize,
    max_particles: usize,
    rng: &mut FilterRng,
    out: &mut Vec<Pose2>,
) -> usize {
    let none = |_: usize, _: &mut FilterRng| None;
    kld_resample_with(
        poses,
        weights,
        params,
        min_particles,
        max_particles,
        0.0,
        rng,
        out,
        none,
    )
    .count
}

/// KLD-sampling with injection, as Fox (2003) and Nav2's `pf_update_resample` do it: each new
/// sample is, with probability `p_inject`, `inject(drawn_so_far, rng)` (Table 8.3 line 13) and
/// otherwise an i.i.d. draw from (`poses`, `weights`); *every* sample enters the histogram, so
/// injected poses occupy bins and raise the bound. `inject` returning `None` falls back to a
/// resampled draw. No coin is flipped when `p_inject <= 0`, so plain KLD consumes the same
/// random numbers as [`kld_resample`].
#[allow(clippy::too_many_arguments)] // the sampler's inputs, each a distinct role
pub fn kld_resample_with<F>(
    poses: &[Pose2],
    weights: &[f64],
    params: &KldParams,
    min_particles: usize,
    max_particles: usize,
    p_inject: f64,
    rng: &mut FilterRng,
    out: &mut Vec<Pose2>,
    mut inject: F,
) -> KldDraw
where
    F: FnMut(usize, &mut FilterRng) -> Option<Pose2>,
{
    if poses.is_empty() || max_particles == 0 {
        return KldDraw::default();
    }
    let z = params.z_quantile();
    let table = AliasTable::new(weights);
    let mut bins: HashSet<(i32, i32, i32), BuildHasherDefault<Fnv>> = HashSet::default();
    let mut bound = 0.0f64;
    let mut draw = KldDraw::default();
    while draw.count < max_particles && (draw.count < min_particles || (draw.count as f64) < bound)
    {
        let injected = if p_inject > 0.0 && rng.random::<f64>() < p_inject {
            inject(draw.count, rng)
        } else {
            None
        };
        let p = match injected {
            Some(p) => {
                draw.injected += 1;
                p
            }
            None => poses[table.draw(rng)],
        };
        if bins.insert(bin_of(&p, params)) {
            bound = kld_bound(bins.len(), params.pf_err, z);
        }
        out.push(p);
        draw.count += 1;
    }
    draw
}
