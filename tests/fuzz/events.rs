//! The `events` fuzz checker (`tests/fuzz/checks/events.rs`) on stable:
//! over the committed corpus `fuzz/corpus/events/`, fixed-seed random
//! bytes, and a proptest budget.

use crate::checks::{common, events};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

#[test]
fn corpus() {
    assert!(common::run_corpus("events", events::check) > 0);
}

#[test]
fn replay() {
    // `DIEGETIC_FUZZ_INPUT=path cargo test --test fuzz events::replay` reruns one input.
    common::replay_env(events::check);
}

#[test]
fn random_inputs() {
    common::run_random(0x5eed_0002, 1500, 800, events::check);
}

#[test]
fn random_widened_inputs() {
    // Inputs that also insert and edit `CurvedLabel`s (see `events::WIDENED`).
    common::run_random_prefixed(0x5eed_0012, 600, 800, &[events::WIDENED], events::check);
}

#[test]
fn random_text_inputs() {
    // Inputs that also add text fields and keyboards and feed IME
    // composition (see `events::WIDENED_TEXT`).
    common::run_random_prefixed(
        0x5eed_0022,
        600,
        800,
        &[events::WIDENED_TEXT],
        events::check,
    );
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 128,
        // Past failures are kept next to this file; by default proptest
        // would keep them in tests/proptest-regressions/, apart from it.
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::default()
    })]
    #[test]
    fn proptest_bytes(data in prop::collection::vec(any::<u8>(), 0..800)) {
        events::check(&data);
    }
}
