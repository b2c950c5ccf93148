//! The few Gaussian helpers the models need, written out so every stream is portable:
//! sampling, density, the CDF (for the beam model's normalizer) and the quantile (for
//! KLD-sampling's `pf_z`).

use rand::RngExt;

use crate::core::FilterRng;

/// A standard normal sample by Marsaglia's polar method (one of the pair is discarded so the
/// generator's consumption depends only on the stream, not on hidden cached state).
pub fn sample_standard_normal(rng: &mut FilterRng) -> f64 {
    loop {
        let u = 2.0 * rng.random::<f64>() - 1.0;
        let v = 2.0 * rng.random::<f64>() - 1.0;
        let s = u * u + v * v;
        if s > 0.0 && s < 1.0 {
            return u * (-2.0 * s.ln() / s).sqrt();
        }
    }
}

/// Two independent standard normal samples from one polar-method acceptance (one logarithm
/// and one square root for both), for samplers that need several per call.
pub fn sample_standard_normal_pair(rng: &mut FilterRng) -> (f64, f64) {
    loop {
        let u = 2.0 * rng.random::<f64>() - 1.0;
        let v = 2.0 * rng.random::<f64>() - 1.0;
        let s = u * u + v * v;
        if s > 0.0 && s < 1.0 {
            let f = (-2.0 * s.ln() / s).sqrt();
            return (u * f, v * f);
        }
    }
}

/// A zero-mean normal sample with variance `variance` (0 gives exactly 0, so the noise-free
/// motion model is exact).
pub fn sample_normal(rng: &mut FilterRng, variance: f64) -> f64 {
    if variance <= 0.0 {
        return 0.0;
    }
    variance.sqrt() * sample_standard_normal(rng)
}

/// Density of N(0, variance) at `x` (the book's `prob(a, b^2)`).
pub fn normal_pdf(x: f64, variance: f64) -> f64 {
    (-0.5 * x * x / variance).exp() / (2.0 * std::f64::consts::PI * variance).sqrt()
}

/// Complementary error function (Numerical Recipes' Chebyshev fit, fractional error below
/// 1.2e-7 everywhere), enough for the beam model's truncation normalizer.
pub fn erfc(x: f64) -> f64 {
    let z = x.abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let poly = -z * z - 1.265_512_23
        + t * (1.000_023_68
            + t * (0.374_091_96
                + t * (0.096_784_18
                    + t * (-0.186_288_06
                        + t * (0.278_868_07
                            + t * (-1.135_203_98
                                + t * (1.488_515_87 + t * (-0.822_152_23 + t * 0.170_872_77))))))));
    let r = t * poly.exp();
    if x >= 0.0 { r } else { 2.0 - r }
}

/// Standard normal CDF Phi(x).
pub fn normal_cdf(x: f64) -> f64 {
    0.5 * erfc(-x / std::f64::consts::SQRT_2)
}

/// The standard normal quantile Phi^-1(p) for p in (0, 1): Acklam's rational approximation
/// (relative error below 1.2e-9). `None` outside (0, 1).
pub fn normal_quantile(p: f64) -> Option<f64> {
    if !(p > 0.0 && p < 1.0) {
        return None;
    }
    const A: [f64; 6] = [
        -3.969_683_028_665_376e1,
        2.209_460_984_245_205e2,
        -2.759_285_104_469_687e2,
        1.383_577_518_672_69e2,
        -3.066_479_806_614_716e1,
        2.506_628_277_459_239,
    ];
    const B: [f64; 5] = [
        -5.447_609_879_822_406e1,
        1.615_858_368_580_409e2,
        -1.556_989_798_598_866e2,
        6.680_131_188_771_972e1,
        -1.328_068_155_288_572e1,
    ];
    const C: [f64; 6] = [
        -7.784_894_002_430_293e-3,
        -3.223_964_580_411_365e-1,
        -2.400_758_277_161_838,
        -2.549_732_539_343_734,
        4.374_664_141_464_968,
        2.938_163_982_698_783,
    ];
    const D: [f64; 4] = [
        7.784_695_709_041_462e-3,
        3.224_671_290_700_398e-1,
        2.445_134_137_142_996,
        3.754_408_661_907_416,
    ];
    const P_LOW: f64 = 0.02425;
    let tail = |q: f64| {
        (((((C[0] * q + C[1]) * q + C[2]) * q + C[3]) * q + C[4]) * q + C[5])
            / ((((D[0] * q + D[1]) * q + D[2]) * q + D[3]) * q + 1.0)
    };
    let z = if p < P_LOW {
        tail((-2.0 * p.ln()).sqrt())
    } else if p <= 1.0 - P_LOW {
        let q = p - 0.5;
        let r = q * q;
        (((((A[0] * r + A[1]) * r + A[2]) * r + A[3]) * r + A[4]) * r + A[5]) * q
            / (((((B[0] * r + B[1]) * r + B[2]) * r + B[3]) * r + B[4]) * r + 1.0)
    } else {
        -tail((-2.0 * (1.0 - p).ln()).sqrt())
    };
    Some(z)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::filter_rng;

    #[test]
    fn quantiles_match_published_values() {
        // Published values of Phi^-1 to 10 digits.
        assert!((normal_quantile(0.99).unwrap() - 2.326_347_874_0).abs() < 1e-8);
        assert!((normal_quantile(0.975).unwrap() - 1.959_963_984_5).abs() < 1e-8);
        assert!((normal_quantile(0.5).unwrap()).abs() < 1e-12);
        assert!((normal_quantile(0.001).unwrap() + 3.090_232_306_2).abs() < 1e-8);
        assert!((normal_quantile(0.75).unwrap() - 0.674_489_750_2).abs() < 1e-8);
        assert_eq!(normal_quantile(1.0), None);
        assert_eq!(normal_quantile(0.0), None);
    }

    #[test]
    fn cdf_matches_published_values() {
        assert!((normal_cdf(1.96) - 0.975_002_104_8).abs() < 2e-7);
        assert!((normal_cdf(-1.0) - 0.158_655_253_9).abs() < 2e-7);
        // The fit is accurate to 1.2e-7 relative, also at 0 (it gives 0.500000015 there).
        assert!((normal_cdf(0.0) - 0.5).abs() < 1e-7);
    }

    #[test]
    fn samples_have_unit_variance() {
        // 200 000 draws: the sample mean's standard error is 0.0022, the variance's 0.0032.
        let mut rng = filter_rng(7);
        let n = 200_000;
        let xs: Vec<f64> = (0..n).map(|_| sample_standard_normal(&mut rng)).collect();
        let mean = xs.iter().sum::<f64>() / n as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        assert!(mean.abs() < 0.01, "{mean}");
        assert!((var - 1.0).abs() < 0.015, "{var}");
    }
}
