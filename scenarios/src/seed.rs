//! Seeds derived from the master seed and a run's identity, never from run order.
//!
//! Every random stream of a run (the world's people, the LiDAR noise, the random route, the
//! kidnap target, each localizer) is seeded by [`derive_seed`] from the master seed, the
//! scenario's name, the trial index and a purpose string. Two runs with the same key get the
//! same streams whatever the thread count or the order rayon picks; adding a scenario or a
//! localizer does not shift anybody else's streams.
//!
//! The hash is FNV-1a (64 bit) over the components, each followed by a 0xFF separator byte
//! (which never occurs in UTF-8, so `("ab", "c")` and `("a", "bc")` differ), finished with the
//! SplitMix64 mixer so nearby inputs give unrelated seeds. Both are fixed, documented
//! algorithms: a seed printed in a report can be recomputed by hand on any platform.

/// FNV-1a 64-bit offset basis.
pub(crate) const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
/// FNV-1a 64-bit prime.
const FNV_PRIME: u64 = 0x0000_0100_0000_01b3;
/// Separator after each component; 0xFF is not a valid UTF-8 byte.
const SEPARATOR: u8 = 0xFF;

/// FNV-1a 64 over `bytes`, continuing from `state`.
pub(crate) fn fnv1a(mut state: u64, bytes: &[u8]) -> u64 {
    for &b in bytes {
        state ^= u64::from(b);
        state = state.wrapping_mul(FNV_PRIME);
    }
    state
}

/// The SplitMix64 finaliser (Steele, Lea and Flood 2014): a bijection on u64 that spreads
/// every input bit over the output.
pub fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A stable 64-bit hash of a sequence of string components (FNV-1a with separators, then
/// SplitMix64). Used for seeds and for `--partition hash:M/N`.
pub fn stable_hash(components: &[&str]) -> u64 {
    let mut h = FNV_OFFSET;
    for c in components {
        h = fnv1a(h, c.as_bytes());
        h = fnv1a(h, &[SEPARATOR]);
    }
    splitmix64(h)
}

/// The seed of one random stream: master seed, scenario name, trial index and purpose (for
/// example `"world"`, `"lidar"`, `"route"`, `"kidnap"`, `"localizer"`).
///
/// The master seed and trial enter as their little-endian bytes, so the result is
/// `splitmix64(fnv1a(le(master) 0xFF scenario 0xFF le(trial) 0xFF purpose 0xFF))`.
pub fn derive_seed(master: u64, scenario: &str, trial: u32, purpose: &str) -> u64 {
    let mut h = FNV_OFFSET;
    h = fnv1a(h, &master.to_le_bytes());
    h = fnv1a(h, &[SEPARATOR]);
    h = fnv1a(h, scenario.as_bytes());
    h = fnv1a(h, &[SEPARATOR]);
    h = fnv1a(h, &trial.to_le_bytes());
    h = fnv1a(h, &[SEPARATOR]);
    h = fnv1a(h, purpose.as_bytes());
    h = fnv1a(h, &[SEPARATOR]);
    splitmix64(h)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv1a_matches_published_vectors() {
        // Reference values of FNV-1a 64 from the FNV test suite (isthe.com/chongo/tech/comp/fnv).
        assert_eq!(fnv1a(FNV_OFFSET, b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a(FNV_OFFSET, b"a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(fnv1a(FNV_OFFSET, b"foobar"), 0x8594_4171_f739_67e8);
    }

    #[test]
    fn splitmix64_matches_reference_stream() {
        // SplitMix64 seeded with 0 yields 0xE220A8397B1DCDAF as its first output
        // (the generator adds the golden gamma, then mixes: exactly `splitmix64(0)`).
        assert_eq!(splitmix64(0), 0xE220_A839_7B1D_CDAF);
    }

    #[test]
    fn derive_seed_is_stable_and_sensitive_to_every_component() {
        let s = derive_seed(42, "tracking", 3, "world");
        // Pinned: changing the algorithm would silently change every published result.
        let mut h = FNV_OFFSET;
        for part in [
            &42u64.to_le_bytes()[..],
            b"tracking",
            &3u32.to_le_bytes()[..],
            b"world",
        ] {
            h = fnv1a(h, part);
            h = fnv1a(h, &[0xFF]);
        }
        assert_eq!(s, splitmix64(h));
        assert_ne!(s, derive_seed(43, "tracking", 3, "world"));
        assert_ne!(s, derive_seed(42, "trackinG", 3, "world"));
        assert_ne!(s, derive_seed(42, "tracking", 4, "world"));
        assert_ne!(s, derive_seed(42, "tracking", 3, "lidar"));
    }

    #[test]
    fn separators_keep_component_boundaries() {
        assert_ne!(stable_hash(&["ab", "c"]), stable_hash(&["a", "bc"]));
        assert_ne!(stable_hash(&["a", ""]), stable_hash(&["a"]));
        assert_eq!(stable_hash(&["x", "y"]), stable_hash(&["x", "y"]));
    }
}
