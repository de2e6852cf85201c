//! The `canvas` fuzz checker (`tests/fuzz/checks/canvas.rs`: huge, tiny and invalid canvas sizes in resize sequences) on
//! stable: over the committed corpus `fuzz/corpus/canvas/`, fixed-seed random
//! bytes, and a proptest budget.

checker_tests!(canvas, seed: 0x5eed_0024, random: (120, 200), proptest: (24, 200));
