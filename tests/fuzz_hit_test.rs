//! The `hit_test` fuzz checker (`tests/fuzz_checks/hit_test.rs`) on stable:
//! over the committed corpus `fuzz/corpus/hit_test/`, fixed-seed random
//! bytes, and a proptest budget.

#[path = "fuzz_checks/common.rs"]
mod common;
#[path = "fuzz_checks/hit_test.rs"]
mod hit_test;
#[path = "support/hit_tree.rs"]
mod hit_tree;

use proptest::prelude::*;

#[test]
fn corpus() {
    assert!(common::run_corpus("hit_test", hit_test::check) > 0);
}

#[test]
fn replay() {
    // `DIEGETIC_FUZZ_INPUT=path cargo test --test fuzz_hit_test replay` reruns one input.
    common::replay_env(hit_test::check);
}

#[test]
fn random_inputs() {
    common::run_random(0x5eed_0001, 3000, 600, hit_test::check);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]
    #[test]
    fn proptest_bytes(data in prop::collection::vec(any::<u8>(), 0..800)) {
        hit_test::check(&data);
    }
}
