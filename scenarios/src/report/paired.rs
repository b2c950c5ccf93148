//! Statistics for paired trials: every localizer (and every variant) of a results directory
//! replays the same sensor streams per trial, and a re-run with the same master seed replays
//! the same worlds, so a baseline and a candidate are compared trial by trial.
//!
//! - a measured quantity (position RMSE, recovery time, ...): the mean of the per-trial
//!   differences with its Student-t 95% interval;
//! - success / failure (and any other yes/no outcome): McNemar's exact test on the discordant
//!   pairs (trials that one side got right and the other wrong).
//!
//! Both stay valid when the pairs share nothing (results of two master seeds): the differences
//! are then independent with the same mean under "no change"; pairing by world only makes the
//! interval narrower.

/// The mean of paired differences with its two-sided 95% interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeanDiff {
    /// Pairs.
    pub n: usize,
    /// Mean of `new - base`.
    pub mean: f64,
    /// Lower end of the 95% interval.
    pub lo: f64,
    /// Upper end of the 95% interval.
    pub hi: f64,
}

/// The two-sided 95% critical value of Student's t (its 97.5% quantile) with `df` degrees
/// of freedom: the published table to 30, above it the Cornish-Fisher expansion about the
/// normal quantile (2.0423 at 30, as the table; the error falls with df).
pub fn t_975(df: usize) -> f64 {
    const TABLE: [f64; 30] = [
        12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646, 2.3060, 2.2622, 2.2281, 2.2010,
        2.1788, 2.1604, 2.1448, 2.1314, 2.1199, 2.1098, 2.1009, 2.0930, 2.0860, 2.0796, 2.0739,
        2.0687, 2.0639, 2.0595, 2.0555, 2.0518, 2.0484, 2.0452, 2.0423,
    ];
    match df {
        0 => f64::INFINITY,
        1..=30 => TABLE[df - 1],
        _ => {
            let z = 1.959_963_985_f64;
            let d = df as f64;
            let (z3, z5, z7) = (z.powi(3), z.powi(5), z.powi(7));
            z + (z3 + z) / (4.0 * d)
                + (5.0 * z5 + 16.0 * z3 + 3.0 * z) / (96.0 * d * d)
                + (3.0 * z7 + 19.0 * z5 + 17.0 * z3 - 15.0 * z) / (384.0 * d * d * d)
        }
    }
}

/// Mean and 95% interval of `diffs` (`None` with fewer than two, or a non-finite one).
pub fn mean_diff(diffs: &[f64]) -> Option<MeanDiff> {
    let n = diffs.len();
    if n < 2 || diffs.iter().any(|d| !d.is_finite()) {
        return None;
    }
    let mean = diffs.iter().sum::<f64>() / n as f64;
    let var = diffs.iter().map(|d| (d - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
    let half = t_975(n - 1) * (var / n as f64).sqrt();
    Some(MeanDiff {
        n,
        mean,
        lo: mean - half,
        hi: mean + half,
    })
}

/// Two-sided exact McNemar p-value for `lost` pairs (base right, new wrong) against `won`
/// (base wrong, new right): twice the smaller binomial(lost + won, 1/2) tail, capped at 1.
pub fn mcnemar_p(lost: u32, won: u32) -> f64 {
    let n = lost + won;
    if n == 0 {
        return 1.0;
    }
    let k = lost.min(won);
    // sum_{i <= k} C(n, i) / 2^n, in logs to stay finite for large n.
    let ln_half_n = -(n as f64) * std::f64::consts::LN_2;
    let mut ln_c = 0.0; // ln C(n, 0)
    let mut tail = 0.0;
    for i in 0..=k {
        if i > 0 {
            ln_c += ((n - i + 1) as f64).ln() - (i as f64).ln();
        }
        tail += (ln_c + ln_half_n).exp();
    }
    (2.0 * tail).min(1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn t_quantiles_match_the_tables() {
        // Published two-sided 95% critical values.
        for (df, t) in [
            (1, 12.706),
            (2, 4.303),
            (3, 3.182),
            (4, 2.776),
            (5, 2.571),
            (9, 2.262),
            (11, 2.201),
            (29, 2.045),
            (31, 2.040),
            (49, 2.010),
            (120, 1.980),
        ] {
            assert!(
                (t_975(df) - t).abs() < 0.002,
                "df {df}: {} vs {t}",
                t_975(df)
            );
        }
    }

    #[test]
    fn the_interval_of_a_known_sample() {
        // diffs 1..=5: mean 3, sd sqrt(2.5), half width 2.776 * sqrt(2.5 / 5) = 1.963.
        let m = mean_diff(&[1.0, 2.0, 3.0, 4.0, 5.0]).unwrap();
        assert_eq!(m.n, 5);
        assert!((m.mean - 3.0).abs() < 1e-12);
        assert!((m.hi - m.mean - 1.963).abs() < 0.002, "{m:?}");
        assert!(mean_diff(&[1.0]).is_none());
        assert!(mean_diff(&[1.0, f64::INFINITY]).is_none());
    }

    #[test]
    fn mcnemar_exact_values() {
        // n = 10 discordant, all lost: 2 / 2^10.
        assert!((mcnemar_p(10, 0) - 2.0 / 1024.0).abs() < 1e-12);
        // 7 vs 1: 2 * (1 + 8) / 256 = 0.0703.
        assert!((mcnemar_p(7, 1) - 18.0 / 256.0).abs() < 1e-12);
        assert_eq!(mcnemar_p(3, 3), 1.0);
        assert_eq!(mcnemar_p(0, 0), 1.0);
        assert!(mcnemar_p(400, 300) < 0.001);
    }
}
