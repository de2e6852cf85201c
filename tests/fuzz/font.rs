//! The `font` fuzz checker (`tests/fuzz/checks/font.rs`: malformed font bytes (random, and DejaVu Sans with bytes overwritten or cut)) on
//! stable: over the committed corpus `fuzz/corpus/font/`, fixed-seed random
//! bytes, and a proptest budget.

checker_tests!(font, seed: 0x5eed_0022, random: (60, 300), proptest: (16, 300));
