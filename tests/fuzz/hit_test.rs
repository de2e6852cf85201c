//! The `hit_test` fuzz checker (`tests/fuzz/checks/hit_test.rs`) on stable:
//! over the committed corpus `fuzz/corpus/hit_test/`, fixed-seed random
//! bytes, and a proptest budget.

use crate::checks::{common, hit_test};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

#[test]
fn corpus() {
    assert!(common::run_corpus("hit_test", hit_test::check) > 0);
}

#[test]
fn replay() {
    // `DIEGETIC_FUZZ_INPUT=path cargo test --test fuzz hit_test::replay` reruns one input.
    common::replay_env(hit_test::check);
}

#[test]
fn random_inputs() {
    common::run_random(0x5eed_0001, 3000, 600, hit_test::check);
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 256,
        // Past failures are kept next to this file; by default proptest
        // would keep them in tests/proptest-regressions/, apart from it.
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::default()
    })]
    #[test]
    fn proptest_bytes(data in prop::collection::vec(any::<u8>(), 0..800)) {
        hit_test::check(&data);
    }
}
