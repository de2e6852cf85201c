//! The `big_tree` fuzz checker (`tests/fuzz_checks/big_tree.rs`: trees of up to 100,000 widgets against the brute-force hit oracle) on
//! stable: over the committed corpus `fuzz/corpus/big_tree/`, fixed-seed random
//! bytes.

#[path = "fuzz_checks/big_tree.rs"]
mod big_tree;
#[path = "fuzz_checks/common.rs"]
mod common;
#[path = "support/hit_tree.rs"]
mod hit_tree;

#[test]
fn corpus() {
    assert!(common::run_corpus("big_tree", big_tree::check) > 0);
}

#[test]
fn replay() {
    // `DIEGETIC_FUZZ_INPUT=path cargo test --test fuzz_big_tree replay` reruns one input.
    common::replay_env(big_tree::check);
}

#[test]
fn random_inputs() {
    common::run_random(0x5eed_0025, 6, 64, big_tree::check);
}
