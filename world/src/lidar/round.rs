//! Exact, inlined `floor`, `ceil`, `rem_euclid`, `min` and `max` for the sweep's bearing
//! arithmetic. The x86-64 baseline has no rounding instruction (SSE4.1's `roundsd`), so
//! `f64::floor` and `f64::ceil` are library calls, and `%` on f64 is a software `fmod`: a
//! few of each per facing edge were a tenth of a scan. These give the very same f64 (bit for
//! bit, zero signs aside where noted) for the arguments a scan produces, and fall back to the
//! library otherwise.

/// Below this magnitude every f64 has a fractional part that `as i64` truncation drops
/// exactly (2^52: from there on every f64 is an integer).
const EXACT: f64 = 4_503_599_627_370_496.0;

/// `x.floor()`, except that a result of zero may be `+0.0` where libm gives `-0.0` (the
/// callers only compare and convert it to an index).
#[inline]
pub(super) fn floor(x: f64) -> f64 {
    if x.abs() < EXACT {
        // Truncation toward zero is exact here; one below it when x is negative and not an
        // integer. Both are integers below 2^52 in magnitude, so representable.
        let t = x as i64 as f64;
        if t > x { t - 1.0 } else { t }
    } else {
        x.floor()
    }
}

/// `x.ceil()`, except that a result of zero may be `+0.0` where libm gives `-0.0` (as
/// [`floor`]).
#[inline]
pub(super) fn ceil(x: f64) -> f64 {
    if x.abs() < EXACT {
        let t = x as i64 as f64;
        if t < x { t + 1.0 } else { t }
    } else {
        x.ceil()
    }
}

/// `x.rem_euclid(p)` for `p > 0`, bit for bit (zero signs included). `fmod` is exact, and
/// within two periods either side of zero so is one subtraction or addition of `p`
/// (Sterbenz's lemma: `p <= |x| <= 2p` makes `|x| - p` exact), after which
/// `f64::rem_euclid` adds `p` to a negative remainder with the same rounding as here.
#[inline]
pub(super) fn rem_euclid(x: f64, p: f64) -> f64 {
    let r = if (0.0..p).contains(&x) {
        x
    } else if p < x && x < 2.0 * p {
        x - p
    } else if -p < x && x < 0.0 {
        x
    } else if -2.0 * p < x && x < -p {
        x + p
    } else {
        return x.rem_euclid(p);
    };
    if r < 0.0 { r + p } else { r }
}

/// The larger of `a` and `b`, for operands that are never NaN: one `maxsd`, where
/// `f64::max`'s NaN rule costs a compare and a blend besides. Same value as `f64::max`
/// (of two equal zeros it may keep the other sign; the callers only compare the result or
/// square it).
#[inline]
pub(super) fn max(a: f64, b: f64) -> f64 {
    if a > b { a } else { b }
}

/// The smaller of `a` and `b`, for operands that are never NaN (as [`max`]).
#[inline]
pub(super) fn min(a: f64, b: f64) -> f64 {
    if a < b { a } else { b }
}

#[cfg(test)]
mod tests {
    use rand::{RngExt, SeedableRng};
    use rand_xoshiro::Xoshiro256PlusPlus;

    use super::{EXACT, ceil, floor, rem_euclid};

    /// Same value as libm (and the same bits, zeros compared by value) on hand-picked edges:
    /// integers, halves, values next to integers, zeros of both signs, the 2^52 boundary,
    /// infinities and NaN.
    #[test]
    fn floor_and_ceil_match_libm_on_edges() {
        let mut xs = vec![
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.0,
            -1.0,
            359.0,
            -359.0,
            EXACT,
            -EXACT,
            EXACT - 0.5,
            -(EXACT - 0.5),
            1e300,
            -1e300,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::MIN_POSITIVE,
            -f64::MIN_POSITIVE,
        ];
        for k in [1.0f64, 2.0, 360.0, 1000.0, 1e9] {
            xs.extend([k.next_up(), k.next_down(), -k.next_up(), -k.next_down()]);
        }
        for x in xs {
            assert_eq!(floor(x), x.floor(), "floor {x:e}");
            assert_eq!(ceil(x), x.ceil(), "ceil {x:e}");
            // Bits too, but for the sign of a zero result.
            assert!(
                floor(x).to_bits() == x.floor().to_bits() || x.floor() == 0.0,
                "{x:e}"
            );
            assert!(
                ceil(x).to_bits() == x.ceil().to_bits() || x.ceil() == 0.0,
                "{x:e}"
            );
        }
        assert!(floor(f64::NAN).is_nan() && ceil(f64::NAN).is_nan());
    }

    /// 1 000 000 seeded values over the bearing range (|x| < 4000 beam units, a third of them
    /// integers or a step off one): identical to libm.
    #[test]
    fn floor_and_ceil_match_libm_on_seeded_values() {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(13);
        for k in 0..1_000_000 {
            let x: f64 = rng.random_range(-4000.0..4000.0);
            let x = match k % 6 {
                0 => x.round(),
                1 => x.round().next_up(),
                _ => x,
            };
            assert_eq!(floor(x), x.floor(), "floor {x:e}");
            assert_eq!(ceil(x), x.ceil(), "ceil {x:e}");
        }
    }

    /// Bit for bit `f64::rem_euclid` over 1 000 000 seeded values from five periods either
    /// side of zero (periods of 360 and 1000 beams, and fractional ones), and on the period's
    /// own multiples and their neighbours.
    #[test]
    fn rem_euclid_matches_std_bit_for_bit() {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(14);
        let check = |x: f64, p: f64| {
            assert_eq!(
                rem_euclid(x, p).to_bits(),
                x.rem_euclid(p).to_bits(),
                "{x:e} mod {p:e}"
            );
        };
        for p in [360.0, 1000.0, 137.5, std::f64::consts::TAU, 1.0 / 3.0] {
            for m in -5..=5 {
                let x = m as f64 * p;
                for x in [x, x.next_up(), x.next_down(), -x] {
                    check(x, p);
                }
            }
            check(-0.0, p);
            check(0.0, p);
        }
        for _ in 0..1_000_000 {
            let p: f64 = if rng.random::<bool>() {
                360.0
            } else {
                rng.random_range(0.1..2000.0)
            };
            check(rng.random_range(-5.0..5.0) * p, p);
        }
    }
}
