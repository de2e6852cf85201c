//! The `spline` fuzz checker (`tests/fuzz/checks/spline.rs`) on stable: over
//! the committed corpus `fuzz/corpus/spline/`, fixed-seed random bytes, and
//! a proptest budget.

checker_tests!(spline, seed: 0x5eed_0014, random: (2000, 600), proptest: (256, 600));
