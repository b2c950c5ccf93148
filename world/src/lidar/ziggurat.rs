//! Standard normal samples by the ziggurat method (Marsaglia & Tsang 2000, "The Ziggurat
//! Method for Generating Random Variables", 128 layers), from a FIXED number of draws: one
//! 64-bit word serves the first attempt (layer from the low 7 bits, signed uniform from the
//! high 53), which is accepted ~99% of the time with one multiply and one compare (no ln, no
//! cos, as Box-Muller needs); the rare wedge and tail cases, and any retry, continue on a
//! SplitMix64 stream seeded by a second word. So a caller can draw exactly two words per
//! sample whatever happens, and the distribution is exactly the ziggurat's (every accepted
//! point is one the full algorithm accepts; a retry restarts the whole algorithm).

use std::sync::OnceLock;

/// Number of layers.
const LAYERS: usize = 128;
/// Start of the tail (the base layer's right edge) for 128 layers.
const R: f64 = 3.442_619_855_899;
/// Area of every layer for 128 layers (of the unnormalised density `exp(-x^2 / 2)`).
const V: f64 = 9.912_563_035_262_17e-3;

/// `x[i]`: right edge of layer `i` (`x[0] = V / f(R)` for the base layer with its tail,
/// `x[1] = R`, decreasing, `x[LAYERS] = 0`); `f[i] = exp(-x[i]^2 / 2)`.
struct Tables {
    x: [f64; LAYERS + 1],
    f: [f64; LAYERS + 1],
}

fn tables() -> &'static Tables {
    static T: OnceLock<Tables> = OnceLock::new();
    T.get_or_init(|| {
        let pdf = |x: f64| (-0.5 * x * x).exp();
        let mut x = [0.0; LAYERS + 1];
        x[0] = V / pdf(R);
        x[1] = R;
        for i in 2..LAYERS {
            // Layer i-1 spans heights f(x[i-1]) .. f(x[i-1]) + V / x[i-1].
            let top = (V / x[i - 1] + pdf(x[i - 1])).min(1.0);
            x[i] = (-2.0 * top.ln()).sqrt();
        }
        x[LAYERS] = 0.0;
        let f = x.map(pdf);
        Tables { x, f }
    })
}

/// SplitMix64 (Steele, Lea & Flood 2014): the small portable generator for the rare slow
/// path, seeded by a fresh 64-bit word of the caller's stream.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in (0, 1) (never 0: its ln is finite).
    fn open01(&mut self) -> f64 {
        ((self.next_u64() >> 11) as f64 + 0.5) * (1.0 / (1u64 << 53) as f64)
    }
}

/// One attempt of the ziggurat on the word `bits`: `Ok(x)` when the fast rectangle test
/// accepts, else `Err((layer, x))` for the slow test.
#[inline]
fn attempt(t: &Tables, bits: u64) -> Result<f64, (usize, f64)> {
    let i = (bits & (LAYERS as u64 - 1)) as usize;
    // Signed uniform in (-1, 1) from the 53 high bits (disjoint from the layer bits).
    let u = ((bits >> 11) as f64 + 0.5) * (1.0 / (1u64 << 52) as f64) - 1.0;
    let x = u * t.x[i];
    if x.abs() < t.x[i + 1] {
        Ok(x)
    } else {
        Err((i, x))
    }
}

/// The first attempt of [`normal`] alone, for a caller looping over many samples: returns a
/// function of the first word giving `(true, x)` when the rectangle test accepts it (then
/// `normal(first, any seed)` is exactly `x`), `(false, _)` when [`normal`] must finish.
/// The tables are fetched once, not per sample.
pub(crate) fn first_attempts() -> impl Fn(u64) -> (bool, f64) {
    let t = tables();
    move |first| match attempt(t, first) {
        Ok(x) => (true, x),
        Err(_) => (false, 0.0),
    }
}

/// A standard normal sample from two words of the caller's stream (see the module doc).
/// The ~99% first-attempt case is inlined into the caller's loop; the rest is out of line.
#[inline]
pub(crate) fn normal(first: u64, seed: u64) -> f64 {
    let t = tables();
    match attempt(t, first) {
        Ok(x) => x,
        Err((i, x)) => slow(t, i, x, seed),
    }
}

/// The rest of [`normal`] after a rejected first attempt in layer `i` at `x`: the tail or
/// wedge test, and any retry, on the SplitMix64 stream seeded by `seed`.
#[cold]
#[inline(never)]
fn slow(t: &Tables, mut i: usize, mut x: f64, seed: u64) -> f64 {
    let mut rng = SplitMix64(seed);
    loop {
        if i == 0 {
            // The tail beyond R (Marsaglia 1964): exact, by rejection.
            loop {
                let xt = -rng.open01().ln() / R;
                let y = -rng.open01().ln();
                if 2.0 * y >= xt * xt {
                    return if x < 0.0 { -(R + xt) } else { R + xt };
                }
            }
        }
        // The wedge between the rectangle and the curve.
        if t.f[i] + (t.f[i + 1] - t.f[i]) * rng.open01() < (-0.5 * x * x).exp() {
            return x;
        }
        (i, x) = match attempt(t, rng.next_u64()) {
            Ok(x) => return x,
            Err(e) => e,
        };
    }
}

#[cfg(test)]
mod tests {
    use super::{LAYERS, normal, tables};
    use rand::{Rng, SeedableRng};
    use rand_xoshiro::Xoshiro256PlusPlus;

    #[test]
    fn tables_decrease_to_zero_and_layers_have_equal_area() {
        let t = tables();
        for i in 0..LAYERS {
            assert!(t.x[i] > t.x[i + 1], "x[{i}] = {}", t.x[i]);
        }
        // The recurrence closes: the top layer's area V = x[127] * (1 - f(x[127])) to 1e-6.
        let top = t.x[LAYERS - 1] * (1.0 - t.f[LAYERS - 1]);
        assert!((top - super::V).abs() < 1e-6 * super::V, "{top}");
    }

    /// 1 000 000 seeded samples: mean 0 and std 1 to 0.005 (standard errors 0.001 and
    /// 0.0007), the two-sided tail masses beyond 1, 2, 3 and the one-sided mass beyond R = 3.44
    /// (the tail algorithm) within 5 standard errors of the normal's.
    #[test]
    fn samples_are_standard_normal() {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(5);
        let n = 1_000_000;
        let (mut s1, mut s2) = (0.0, 0.0);
        let mut beyond = [0usize; 4];
        for _ in 0..n {
            let z = normal(rng.next_u64(), rng.next_u64());
            s1 += z;
            s2 += z * z;
            for (k, lim) in [1.0, 2.0, 3.0].iter().enumerate() {
                beyond[k] += usize::from(z.abs() > *lim);
            }
            beyond[3] += usize::from(z > 3.5);
        }
        let mean = s1 / n as f64;
        let std = (s2 / n as f64 - mean * mean).sqrt();
        assert!(
            mean.abs() < 0.005 && (std - 1.0).abs() < 0.005,
            "{mean} {std}"
        );
        for (k, p) in [0.317_310_5, 0.045_500_3, 0.002_699_8, 0.000_232_6]
            .into_iter()
            .enumerate()
        {
            let got = beyond[k] as f64 / n as f64;
            let se = (p * (1.0 - p) / n as f64).sqrt();
            assert!((got - p).abs() < 5.0 * se, "tail {k}: {got} vs {p}");
        }
    }
}
