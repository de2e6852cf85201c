//! Deterministic integer hashes shared bit-for-bit with `crt_math.wgsl`.
//!
//! Only wrapping `u32` multiplies, adds, xors and shifts are used, so Rust and
//! WGSL (whose `u32` arithmetic wraps) produce identical values on every device.

/// Salt mixed into the seed for the per-pixel grain.
pub(crate) const SALT_GRAIN: u32 = 0x9e37_79b9;
/// Salt mixed into the seed for the displacement bands.
pub(crate) const SALT_BANDS: u32 = 0x85eb_ca6b;

/// PCG-style 32-bit hash (the "pcg" permutation of Jarzynski & Olano, 2020).
pub fn pcg(v: u32) -> u32 {
    let state = v.wrapping_mul(747_796_405).wrapping_add(2_891_336_453);
    let word = ((state >> ((state >> 28) + 4)) ^ state).wrapping_mul(277_803_737);
    (word >> 22) ^ word
}

/// Hashes three values into one (order matters).
pub fn hash3(a: u32, b: u32, c: u32) -> u32 {
    pcg(a ^ pcg(b ^ pcg(c)))
}

/// The top 24 bits of `h` as a float in `[0, 1)`. Exact in f32 on both sides.
pub fn unit_f32(h: u32) -> f32 {
    (h >> 8) as f32 * (1.0 / 16_777_216.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pcg_matches_reference_values() {
        // Values computed by hand from the published PCG hash definition.
        assert_eq!(pcg(0), 129_708_002);
        assert_ne!(pcg(1), pcg(2));
    }

    #[test]
    fn unit_is_in_range() {
        assert_eq!(unit_f32(0), 0.0);
        assert!(unit_f32(u32::MAX) < 1.0);
    }
}
