//! Timing and sampling helpers shared by the sections: one definition of
//! "median of rounds" and of the seeded generator, so every figure is taken
//! the same way.

use std::time::Instant;

/// The median of `v` (the upper one for an even count); `v` must not be empty.
pub fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Seconds one call of `f` takes.
pub fn time(f: impl FnOnce()) -> f64 {
    let t = Instant::now();
    f();
    t.elapsed().as_secs_f64()
}

/// A tiny deterministic xorshift generator (the same seed, the same inputs
/// in every run, so runs compare).
pub struct Rng(pub u64);

impl Rng {
    /// Uniform in `[0, 1)`, 24 bits.
    pub fn f(&mut self) -> f32 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 40) as f32 / (1u64 << 24) as f32
    }
}
