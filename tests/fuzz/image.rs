//! The `image` fuzz checker (`tests/fuzz/checks/image.rs`: image data from arbitrary sizes and bytes, PNG decoding, scaled drawing) on
//! stable: over the committed corpus `fuzz/corpus/image/`, fixed-seed random
//! bytes, and a proptest budget.

checker_tests!(image, seed: 0x5eed_0021, random: (400, 1200), proptest: (48, 1200));
