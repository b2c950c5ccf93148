//! Statistics across seeds: Wilson score intervals for success rates and quantiles of times
//! that respect censoring (a run that never recovered is "later than the horizon", not dropped).

use serde::{Deserialize, Serialize};

/// The 97.5% standard normal quantile: a two-sided 95% interval.
pub const Z_95: f64 = 1.959_963_984_540_054;

/// A success rate with its Wilson 95% score interval (Wilson 1927), which unlike the normal
/// approximation stays inside [0, 1] and behaves at 0/n and n/n.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Rate {
    /// Number of successes.
    pub successes: u32,
    /// Number of trials.
    pub trials: u32,
    /// successes / trials (0 for no trials).
    pub rate: f64,
    /// Lower end of the 95% Wilson interval.
    pub lo95: f64,
    /// Upper end of the 95% Wilson interval.
    pub hi95: f64,
}

/// The Wilson score interval for `k` successes in `n` trials at normal quantile `z`:
/// centre (p + z^2/2n) / (1 + z^2/n), half-width z / (1 + z^2/n) * sqrt(p(1-p)/n + z^2/4n^2).
/// For `n = 0` the interval is the whole [0, 1].
pub fn wilson_interval(k: u32, n: u32, z: f64) -> (f64, f64) {
    if n == 0 {
        return (0.0, 1.0);
    }
    let n_f = f64::from(n);
    let p = f64::from(k) / n_f;
    let z2 = z * z;
    let denom = 1.0 + z2 / n_f;
    let centre = (p + z2 / (2.0 * n_f)) / denom;
    let half = z / denom * (p * (1.0 - p) / n_f + z2 / (4.0 * n_f * n_f)).sqrt();
    ((centre - half).max(0.0), (centre + half).min(1.0))
}

impl Rate {
    /// The rate of `successes` in `trials` with its Wilson 95% interval.
    pub fn new(successes: u32, trials: u32) -> Self {
        let (lo95, hi95) = wilson_interval(successes, trials, Z_95);
        let rate = if trials == 0 {
            0.0
        } else {
            f64::from(successes) / f64::from(trials)
        };
        Self {
            successes,
            trials,
            rate,
            lo95,
            hi95,
        }
    }

    /// True when the two 95% intervals do not overlap and `self` lies below `other`.
    pub fn clearly_below(&self, other: &Rate) -> bool {
        self.hi95 < other.lo95
    }
}

/// The `p`-quantile (0 <= p <= 1) of `values` by linear interpolation between order
/// statistics (Hyndman and Fan type 7, numpy's default): position h = (n - 1) p.
/// `+inf` stands for a censored value; a quantile that touches one is `+inf` ("beyond the
/// horizon"). `None` for an empty input. NaN inputs are refused as `None`.
pub fn quantile(values: &[f64], p: f64) -> Option<f64> {
    if values.is_empty() || values.iter().any(|v| v.is_nan()) || !(0.0..=1.0).contains(&p) {
        return None;
    }
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    let h = (v.len() - 1) as f64 * p;
    let lo = h.floor() as usize;
    let hi = h.ceil() as usize;
    if lo == hi {
        return Some(v[lo]);
    }
    if v[hi].is_infinite() {
        return Some(f64::INFINITY);
    }
    Some(v[lo] + (h - lo as f64) * (v[hi] - v[lo]))
}

/// Median, p90 and max of a set of times, with censored values as `+inf`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Spread {
    /// Number of values (including censored ones).
    pub n: u32,
    /// Number of censored values (never happened within the horizon).
    pub censored: u32,
    /// Median; `None` when it is censored or there are no values.
    pub median: Option<f64>,
    /// 90th percentile; `None` when censored or empty.
    pub p90: Option<f64>,
    /// Largest uncensored value; `None` when every value is censored or there are none.
    pub max: Option<f64>,
}

impl Spread {
    /// The spread of no values (what an older summary without the field reads as).
    pub fn empty() -> Self {
        Spread::of(&[])
    }

    /// The spread of `values`, where `None` marks a censored value. JSON has no infinity, so
    /// a censored quantile is reported as `None` next to the `censored` count.
    pub fn of(values: &[Option<f64>]) -> Self {
        let v: Vec<f64> = values.iter().map(|x| x.unwrap_or(f64::INFINITY)).collect();
        let finite = |q: Option<f64>| q.filter(|x| x.is_finite());
        Self {
            n: values.len() as u32,
            censored: values.iter().filter(|x| x.is_none()).count() as u32,
            median: finite(quantile(&v, 0.5)),
            p90: finite(quantile(&v, 0.9)),
            max: values.iter().flatten().copied().reduce(f64::max),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wilson_matches_hand_computed_values() {
        // 9/12 (the chapter's Augmented MCL figure): p = 0.75, centre 0.689377, half 0.221682.
        let r = Rate::new(9, 12);
        assert!((r.lo95 - 0.467_694_665).abs() < 1e-8, "{r:?}");
        assert!((r.hi95 - 0.911_058_332).abs() < 1e-8, "{r:?}");
        let r = Rate::new(0, 10);
        assert_eq!(r.lo95, 0.0);
        assert!((r.hi95 - 0.277_532_800).abs() < 1e-8);
        let r = Rate::new(10, 10);
        assert!((r.lo95 - 0.722_467_200).abs() < 1e-8);
        assert!(r.hi95 <= 1.0 && r.hi95 > 0.999_999);
        assert_eq!(Rate::new(0, 0).lo95, 0.0);
        assert_eq!(Rate::new(0, 0).hi95, 1.0);
    }

    #[test]
    fn clearly_below_needs_disjoint_intervals() {
        assert!(Rate::new(1, 12).clearly_below(&Rate::new(12, 12)));
        assert!(!Rate::new(9, 12).clearly_below(&Rate::new(12, 12)));
    }

    #[test]
    fn quantiles_interpolate_like_numpy() {
        let v = [4.0, 1.0, 3.0, 2.0];
        assert_eq!(quantile(&v, 0.5), Some(2.5));
        assert_eq!(quantile(&v, 0.0), Some(1.0));
        assert_eq!(quantile(&v, 1.0), Some(4.0));
        // h = 3 * 0.9 = 2.7: 3 + 0.7 * (4 - 3).
        assert!((quantile(&v, 0.9).unwrap() - 3.7).abs() < 1e-12);
        assert_eq!(quantile(&[], 0.5), None);
        assert_eq!(quantile(&[1.0, f64::NAN], 0.5), None);
    }

    #[test]
    fn censored_values_push_quantiles_beyond_the_horizon() {
        // 5 runs: 1, 2, 3 s and two never recovered.
        let s = Spread::of(&[Some(3.0), None, Some(1.0), Some(2.0), None]);
        assert_eq!(s.n, 5);
        assert_eq!(s.censored, 2);
        assert_eq!(s.median, Some(3.0));
        assert_eq!(s.p90, None); // h = 3.6 lies between two censored values
        assert_eq!(s.max, Some(3.0));
        let s = Spread::of(&[None, None]);
        assert_eq!((s.median, s.max), (None, None));
    }
}
