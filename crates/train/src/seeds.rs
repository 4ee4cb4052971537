//! Seed derivation: training seeds have the top bit clear, evaluation seeds set, so
//! the two sets are disjoint by construction.

/// Evaluation seeds have the top bit set; training seeds never do.
pub const EVAL_SEED_BIT: u64 = 1 << 63;

/// SplitMix64: a well-mixed function of its input (seed derivation).
pub fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A training seed: top bit clear (evaluation seeds have it set).
pub fn train_seed(seed: u64, tag: u64, k: u64) -> u64 {
    mix(seed ^ mix(tag ^ mix(k))) & !EVAL_SEED_BIT
}

/// The seed of evaluation run `run` at `flow` under base seed `base` (the same for
/// every controller, so all controllers face the same demand).
pub fn eval_seed(base: u64, flow: f64, run: usize) -> u64 {
    mix(base ^ mix((flow as u64) << 16 ^ run as u64)) | EVAL_SEED_BIT
}
