//! The `canvas` fuzz checker (`tests/fuzz/checks/canvas.rs`: huge, tiny and invalid canvas sizes in resize sequences) on
//! stable: over the committed corpus `fuzz/corpus/canvas/`, fixed-seed random
//! bytes, and a proptest budget.

use crate::checks::{canvas, common};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

#[test]
fn corpus() {
    assert!(common::run_corpus("canvas", canvas::check) > 0);
}

#[test]
fn replay() {
    // `DIEGETIC_FUZZ_INPUT=path cargo test --test fuzz canvas::replay` reruns one input.
    common::replay_env(canvas::check);
}

#[test]
fn random_inputs() {
    common::run_random(0x5eed_0024, 120, 200, canvas::check);
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 24,
        // Past failures are kept next to this file; by default proptest
        // would keep them in tests/proptest-regressions/, apart from it.
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::default()
    })]
    #[test]
    fn proptest_bytes(data in prop::collection::vec(any::<u8>(), 0..200)) {
        canvas::check(&data);
    }
}
