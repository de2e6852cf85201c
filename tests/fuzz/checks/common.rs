//! Decoding helpers shared by the fuzz checkers: fuzz bytes → numbers that
//! are likely to matter (grid values, edges, specials), plus the corpus
//! runner used by the stable `cargo test` side.
//!
//! Included with `#[path]` both by the cargo-fuzz targets in `fuzz/` and by
//! the stable tests in `tests/fuzz/`, so there is one copy of every checker.

#![allow(dead_code, reason = "each includer uses a subset")]

use arbitrary::{Result, Unstructured};

/// A value on the half-texel grid in `lo..=hi` (texels).
pub fn half(u: &mut Unstructured<'_>, lo: i32, hi: i32) -> Result<f32> {
    Ok(u.int_in_range(lo * 2..=hi * 2)? as f32 / 2.0)
}

/// Any f32 at all (NaN, infinities, subnormals, huge) from raw bits.
pub fn any_f32(u: &mut Unstructured<'_>) -> Result<f32> {
    Ok(f32::from_bits(u.arbitrary::<u32>()?))
}

/// Special values that break naive float code.
pub const SPECIAL_F32: [f32; 14] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    f32::NAN,
    f32::INFINITY,
    f32::NEG_INFINITY,
    f32::MAX,
    f32::MIN,
    f32::MIN_POSITIVE,
    1e-30,
    1e30,
    f32::EPSILON,
    1e-7,
];

/// Mostly `regular`, sometimes a special value, sometimes raw bits.
pub fn wild_f32(u: &mut Unstructured<'_>, regular: f32) -> Result<f32> {
    Ok(match u.int_in_range(0u8..=15)? {
        0 => *u.choose(&SPECIAL_F32)?,
        1 => any_f32(u)?,
        _ => regular,
    })
}

/// Deterministic xorshift64* for corpus-free random inputs.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }

    pub fn bytes(&mut self, len: usize) -> Vec<u8> {
        (0..len).map(|_| (self.next_u64() >> 56) as u8).collect()
    }
}

/// Runs `check` on every committed file of `fuzz/corpus/<target>/` (seeds and
/// regression inputs of past findings) and returns how many ran.
pub fn run_corpus(target: &str, check: impl Fn(&[u8])) -> usize {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz")
        .join("corpus")
        .join(target);
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("corpus {}: {e}", dir.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file())
        .collect();
    files.sort();
    for f in &files {
        let data = std::fs::read(f).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
        eprintln!("corpus input {}", f.display());
        check(&data);
    }
    files.len()
}

/// Runs `check` on `count` pseudo-random inputs of up to `max_len` bytes. A
/// failing input is saved as `target/fuzz-failure.bin` (to replay it or to
/// commit it under `fuzz/corpus/<target>/`) before the panic propagates.
pub fn run_random(seed: u64, count: usize, max_len: usize, check: impl Fn(&[u8])) {
    run_random_prefixed(seed, count, max_len, &[], check);
}

/// [`run_random`] with every input starting with `prefix` (a format marker);
/// a failing input is saved whole, prefix included, so it replays as is.
pub fn run_random_prefixed(
    seed: u64,
    count: usize,
    max_len: usize,
    prefix: &[u8],
    check: impl Fn(&[u8]),
) {
    let mut rng = Rng(seed | 1);
    for _ in 0..count {
        let len = (rng.next_u64() as usize) % (max_len + 1);
        let mut data = prefix.to_vec();
        data.extend(rng.bytes(len));
        let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| check(&data)));
        if let Err(panic) = r {
            let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("target")
                .join("fuzz-failure.bin");
            let _ = std::fs::write(&path, &data);
            eprintln!("failing input saved to {}", path.display());
            std::panic::resume_unwind(panic);
        }
    }
}

/// Replays the file named by `DIEGETIC_FUZZ_INPUT`, if set (debugging aid).
pub fn replay_env(check: impl Fn(&[u8])) {
    if let Some(path) = std::env::var_os("DIEGETIC_FUZZ_INPUT") {
        let data = std::fs::read(&path).unwrap_or_else(|e| panic!("{path:?}: {e}"));
        check(&data);
    }
}

/// Prints a decoded input when `DIEGETIC_FUZZ_DEBUG` is set (debugging aid).
pub fn debug_input(input: &impl std::fmt::Debug) {
    if std::env::var_os("DIEGETIC_FUZZ_DEBUG").is_some() {
        eprintln!("{input:#?}");
    }
}
