//! The `terrain` fuzz checker (`tests/fuzz/checks/terrain.rs`) on stable: over
//! the committed corpus `fuzz/corpus/terrain/`, fixed-seed random bytes, and a
//! proptest budget.

checker_tests!(terrain, seed: 0x5eed_0015, random: (1500, 600), proptest: (128, 600));
