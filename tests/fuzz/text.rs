//! The `text` fuzz checker (`tests/fuzz/checks/text.rs`) on stable:
//! over the committed corpus `fuzz/corpus/text/`, fixed-seed random
//! bytes, and a proptest budget.

checker_tests!(text, seed: 0x5eed_0005, random: (120, 400), proptest: (32, 400));
