//! The `big_tree` fuzz checker (`tests/fuzz/checks/big_tree.rs`: trees of up to 100,000 widgets against the brute-force hit oracle) on
//! stable: over the committed corpus `fuzz/corpus/big_tree/`, fixed-seed random
//! bytes.

use crate::checks::{big_tree, common};

#[test]
fn corpus() {
    assert!(common::run_corpus("big_tree", big_tree::check) > 0);
}

#[test]
fn replay() {
    // `DIEGETIC_FUZZ_INPUT=path cargo test --test fuzz big_tree::replay` reruns one input.
    common::replay_env(big_tree::check);
}

#[test]
fn random_inputs() {
    common::run_random(0x5eed_0025, 6, 64, big_tree::check);
}
