//! The `raycast` fuzz checker (`tests/fuzz/checks/raycast.rs`) on stable: over the
//! committed corpus `fuzz/corpus/raycast/` (seeds and regression inputs),
//! fixed-seed random bytes, and a proptest budget.

use crate::checks::{common, raycast};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

#[test]
fn corpus() {
    assert!(common::run_corpus("raycast", raycast::check) > 0);
}

#[test]
fn replay() {
    // `DIEGETIC_FUZZ_INPUT=path cargo test --test fuzz raycast::replay` reruns one input.
    common::replay_env(raycast::check);
}

#[test]
fn random_inputs() {
    common::run_random(0x5eed_0003, 3000, 800, raycast::check);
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
        raycast::check(&data);
    }
}
