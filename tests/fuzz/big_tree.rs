//! The `big_tree` fuzz checker (`tests/fuzz/checks/big_tree.rs`: trees of up to 100,000 widgets against the brute-force hit oracle) on
//! stable: over the committed corpus `fuzz/corpus/big_tree/`, fixed-seed random
//! bytes.

checker_tests!(big_tree, seed: 0x5eed_0025, random: (6, 64));
