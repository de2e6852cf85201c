//! The `spline` fuzz checker (`tests/fuzz/checks/spline.rs`) on stable: over
//! the committed corpus `fuzz/corpus/spline/`, fixed-seed random bytes, and
//! a proptest budget.

use crate::checks::{common, spline};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

#[test]
fn corpus() {
    assert!(common::run_corpus("spline", spline::check) > 0);
}

#[test]
fn replay() {
    // `DIEGETIC_FUZZ_INPUT=path cargo test --test fuzz spline::replay` reruns one input.
    common::replay_env(spline::check);
}

#[test]
fn random_inputs() {
    common::run_random(0x5eed_0014, 2000, 600, spline::check);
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
    fn proptest_bytes(data in prop::collection::vec(any::<u8>(), 0..600)) {
        spline::check(&data);
    }
}
