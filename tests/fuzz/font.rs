//! The `font` fuzz checker (`tests/fuzz/checks/font.rs`: malformed font bytes (random, and DejaVu Sans with bytes overwritten or cut)) on
//! stable: over the committed corpus `fuzz/corpus/font/`, fixed-seed random
//! bytes, and a proptest budget.

use crate::checks::{common, font};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

#[test]
fn corpus() {
    assert!(common::run_corpus("font", font::check) > 0);
}

#[test]
fn replay() {
    // `DIEGETIC_FUZZ_INPUT=path cargo test --test fuzz font::replay` reruns one input.
    common::replay_env(font::check);
}

#[test]
fn random_inputs() {
    common::run_random(0x5eed_0022, 60, 300, font::check);
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 16,
        // Past failures are kept next to this file; by default proptest
        // would keep them in tests/proptest-regressions/, apart from it.
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::default()
    })]
    #[test]
    fn proptest_bytes(data in prop::collection::vec(any::<u8>(), 0..300)) {
        font::check(&data);
    }
}
