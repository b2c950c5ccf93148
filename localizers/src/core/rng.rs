//! The one random generator every localizer uses: portable, seeded, never `thread_rng`.

use rand::SeedableRng;

/// A portable seeded generator: the same seed gives the same stream on every platform.
pub type FilterRng = rand_xoshiro::Xoshiro256PlusPlus;

/// A generator seeded from `seed` (the harness derives it from master seed, scenario, trial
/// and purpose).
pub fn filter_rng(seed: u64) -> FilterRng {
    FilterRng::seed_from_u64(seed)
}

/// A child seed for an independent sub-stream (e.g. one per rayon chunk), mixed with
/// SplitMix64 so nearby `(seed, stream)` pairs give unrelated streams.
pub fn substream_seed(seed: u64, stream: u64) -> u64 {
    let mut z = seed ^ stream.wrapping_mul(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}
