//! The `raycast` fuzz checker (`tests/fuzz/checks/raycast.rs`) on stable: over the
//! committed corpus `fuzz/corpus/raycast/` (seeds and regression inputs),
//! fixed-seed random bytes, and a proptest budget.

checker_tests!(raycast, seed: 0x5eed_0003, random: (3000, 800), proptest: (256, 800));
