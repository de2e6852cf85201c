//! The `hit_test` fuzz checker (`tests/fuzz/checks/hit_test.rs`) on stable:
//! over the committed corpus `fuzz/corpus/hit_test/`, fixed-seed random
//! bytes, and a proptest budget.

checker_tests!(hit_test, seed: 0x5eed_0001, random: (3000, 600), proptest: (256, 800));
