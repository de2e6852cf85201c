//! The `text` fuzz checker (`tests/fuzz/checks/text.rs`) on stable:
//! over the committed corpus `fuzz/corpus/text/`, fixed-seed random
//! bytes, and a proptest budget.

use crate::checks::{common, text};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

#[test]
fn corpus() {
    assert!(common::run_corpus("text", text::check) > 0);
}

#[test]
fn replay() {
    // `DIEGETIC_FUZZ_INPUT=path cargo test --test fuzz text::replay` reruns one input.
    common::replay_env(text::check);
}

#[test]
fn random_inputs() {
    common::run_random(0x5eed_0005, 120, 400, text::check);
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 32,
        // Past failures are kept next to this file; by default proptest
        // would keep them in tests/proptest-regressions/, apart from it.
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::default()
    })]
    #[test]
    fn proptest_bytes(data in prop::collection::vec(any::<u8>(), 0..400)) {
        text::check(&data);
    }
}
