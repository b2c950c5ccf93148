//! Applying the noise model to a true range. Deterministic given the RNG state: every beam
//! draws exactly three 64-bit words, whichever branch it takes, so switching one noise part on
//! or off does not shift the random stream of the others. The range noise is a standard
//! normal by the ziggurat ([`super::ziggurat`], two of the three words), ~5 ns against
//! Box-Muller's ln + cos ~30 ns; [`gaussian`] (used outside the LiDAR) stays Box-Muller.

use rand::{Rng, RngExt};
use rand_xoshiro::Xoshiro256PlusPlus;

use super::spec::LidarNoise;
use super::ziggurat::{first_attempts, normal};

/// A standard normal sample by the Box-Muller transform (portable: no platform-dependent
/// library; two uniforms in, one normal out).
pub fn gaussian(rng: &mut Xoshiro256PlusPlus) -> f64 {
    let (u1, u2) = box_muller_uniforms(rng);
    box_muller(u1, u2)
}

/// The two uniforms [`gaussian`] draws, in its order: `u1` in (0, 1] (its ln is finite), `u2`
/// in [0, 1).
fn box_muller_uniforms(rng: &mut Xoshiro256PlusPlus) -> (f64, f64) {
    let u1: f64 = 1.0 - rng.random::<f64>();
    let u2: f64 = rng.random::<f64>();
    (u1, u2)
}

/// The Box-Muller normal of two uniforms from [`box_muller_uniforms`].
fn box_muller(u1: f64, u2: f64) -> f64 {
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

/// The three words one beam's noise draws (see the module doc), in the order [`measure`]
/// draws them: `u` for the mixture, then the normal's two words. Drawing them apart from
/// their use lets `World::scan` draw a whole scan's words inside the loop that rotates the
/// beam directions, so the generator's dependency chain overlaps the rotation's instead of
/// following it (the stream is consumed in exactly the same order).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Draw {
    u: f64,
    first: u64,
    seed: u64,
}

impl Draw {
    /// The next beam's three words of `rng`.
    #[inline]
    pub(crate) fn next(rng: &mut Xoshiro256PlusPlus) -> Self {
        let u: f64 = rng.random::<f64>();
        let (first, seed) = (rng.next_u64(), rng.next_u64());
        Draw { u, first, seed }
    }
}

/// The measured range for a beam whose true first hit is `truth` (`None` = nothing within
/// `range_max`). A noisy hit pushed to or beyond `range_max` reads as no return (`+inf`), one
/// pushed below zero reads 0.
#[cfg(test)]
pub(crate) fn measure(
    truth: Option<f64>,
    noise: &LidarNoise,
    range_min: f64,
    range_max: f64,
    rng: &mut Xoshiro256PlusPlus,
) -> f32 {
    if noise.is_off() {
        return truth.map_or(f32::INFINITY, |r| r as f32);
    }
    measure_drawn(truth, noise, range_min, range_max, Draw::next(rng))
}

/// [`measure`] given the beam's words `draw` (`noise` not off).
#[inline]
pub(crate) fn measure_drawn(
    truth: Option<f64>,
    noise: &LidarNoise,
    range_min: f64,
    range_max: f64,
    draw: Draw,
) -> f32 {
    let Draw { u, first, seed } = draw;
    // The normal's two words are drawn on every beam (the stream never depends on the
    // branch), but the ziggurat only runs for a beam that reports its hit.
    if u < noise.p_max {
        return f32::INFINITY;
    }
    if u < noise.p_max + noise.p_rand {
        // Reuse the mixture draw: given this branch, (u - p_max) / p_rand is uniform on [0, 1).
        let v = (u - noise.p_max) / noise.p_rand;
        return (range_min + v * (range_max - range_min)) as f32;
    }
    match truth {
        None => f32::INFINITY,
        Some(r) => {
            let m = (r + noise.sigma_hit * normal(first, seed)).max(0.0);
            if m >= range_max {
                f32::INFINITY
            } else {
                m as f32
            }
        }
    }
}

/// The measured ranges of a whole scan: [`measure_drawn`] of beam `i`'s true hit `truths[i]`
/// (`>= range_max` = none) with its words `draws[i]`, bit for bit, into `out` (`noise` not
/// off). Two passes: the first gives every beam the common case's value straight-line (no
/// dropout, no random reading, the ziggurat's first attempt accepted: ~97% of beams) and
/// lists the others in `pending`, branch-free; the second redoes only those by
/// [`measure_drawn`]. So the loop over all beams has no call and no unpredictable branch.
pub(crate) fn measure_scan(
    truths: &[f64],
    draws: &[Draw],
    noise: &LidarNoise,
    (range_min, range_max): (f64, f64),
    out: &mut Vec<f32>,
    pending: &mut Vec<usize>,
) {
    let first_attempt = first_attempts();
    let mixture = noise.p_max + noise.p_rand;
    let n = truths.len().min(draws.len());
    pending.clear();
    pending.resize(n, 0);
    out.clear();
    out.resize(n, 0.0);
    // Plain slices and a local count, so the loop keeps everything in registers.
    let (list, ranges) = (&mut pending[..], &mut out[..]);
    let mut count = 0;
    for (i, ((range, &r), d)) in ranges.iter_mut().zip(truths).zip(draws).enumerate() {
        let (accepted, z) = first_attempt(d.first);
        // Neither mixture branch (`u` at or above both thresholds: p_rand >= 0), and the
        // normal is `z`: what `measure_drawn` computes for a hit, and `+inf` for none.
        let common = accepted & (d.u >= mixture);
        list[count] = i;
        count += usize::from(!common);
        let m = (r + noise.sigma_hit * z).max(0.0);
        let valid = (r < range_max) & (m < range_max);
        *range = if valid { m as f32 } else { f32::INFINITY };
    }
    for &i in &pending[..count] {
        let truth = Some(truths[i]).filter(|&r| r < range_max);
        out[i] = measure_drawn(truth, noise, range_min, range_max, draws[i]);
    }
}

#[cfg(test)]
mod tests {
    use rand::{Rng, SeedableRng};
    use rand_xoshiro::Xoshiro256PlusPlus;

    use super::{Draw, measure, measure_scan};
    use crate::lidar::LidarNoise;

    /// `measure_scan` over whole scans equals `measure` beam after beam, bit for bit and
    /// word for word: 200 seeded scans of 360 beams (a fifth with no hit, a few hits beyond
    /// range_max or near 0) under the typical noise and a heavy one (sigma 0.3 m, so the
    /// ziggurat's slow path, negative and over-range readings all occur; p_rand 0.2, p_max
    /// 0.1).
    #[test]
    fn measure_scan_equals_measure_beam_by_beam() {
        let heavy = LidarNoise {
            sigma_hit: 0.3,
            p_rand: 0.2,
            p_max: 0.1,
        };
        let mut world = Xoshiro256PlusPlus::seed_from_u64(11);
        let (mut rng, mut twin) = (world.clone(), world.clone());
        let (mut out, mut pending) = (Vec::new(), Vec::new());
        for k in 0..200 {
            let noise = if k % 2 == 0 {
                LidarNoise::typical()
            } else {
                heavy.clone()
            };
            let truths: Vec<f64> = (0..360)
                .map(|_| match world.next_u64() % 5 {
                    0 => 12.0,
                    1 => (world.next_u64() % 1000) as f64 * 1e-4,
                    _ => (world.next_u64() % 12_500) as f64 * 1e-3,
                })
                .collect();
            let draws: Vec<Draw> = truths.iter().map(|_| Draw::next(&mut rng)).collect();
            measure_scan(
                &truths,
                &draws,
                &noise,
                (0.12, 12.0),
                &mut out,
                &mut pending,
            );
            for (i, &t) in truths.iter().enumerate() {
                let want = measure(Some(t).filter(|&r| r < 12.0), &noise, 0.12, 12.0, &mut twin);
                assert_eq!(out[i].to_bits(), want.to_bits(), "scan {k} beam {i}");
            }
        }
        assert_eq!(rng.next_u64(), twin.next_u64());
    }

    /// Whichever branch a beam takes (dropout, random reading, hit, no hit), it consumes
    /// exactly three words of the stream: 3 000 beams leave the RNG where 9 000 draws do.
    #[test]
    fn every_beam_draws_three_words() {
        let noise = LidarNoise {
            sigma_hit: 0.05,
            p_rand: 0.2,
            p_max: 0.2,
        };
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(3);
        let mut twin = rng.clone();
        for k in 0..3_000 {
            let truth = (k % 3 != 0).then_some(4.0);
            measure(truth, &noise, 0.1, 12.0, &mut rng);
        }
        for _ in 0..9_000 {
            twin.next_u64();
        }
        assert_eq!(rng.next_u64(), twin.next_u64());
    }
}
