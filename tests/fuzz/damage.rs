//! The `damage` fuzz checker (`tests/fuzz/checks/damage.rs`) on stable:
//! over the committed corpus `fuzz/corpus/damage/`, fixed-seed random
//! bytes, and a proptest budget.

use crate::checks::{common, damage, events};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

#[test]
fn corpus() {
    assert!(common::run_corpus("damage", damage::check) > 0);
}

#[test]
fn replay() {
    // `DIEGETIC_FUZZ_INPUT=path cargo test --test fuzz damage::replay` reruns one input.
    common::replay_env(damage::check);
}

#[test]
fn random_inputs() {
    common::run_random(0x5eed_0004, 300, 800, damage::check);
}

#[test]
fn random_widened_inputs() {
    // Inputs that also insert and edit `CurvedLabel`s (see `events::WIDENED`).
    common::run_random_prefixed(0x5eed_0014, 150, 800, &[events::WIDENED], damage::check);
}

#[test]
fn random_text_inputs() {
    // Inputs that also add text fields and keyboards and feed IME
    // composition (see `events::WIDENED_TEXT`).
    common::run_random_prefixed(
        0x5eed_0024,
        150,
        800,
        &[events::WIDENED_TEXT],
        damage::check,
    );
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 48,
        // Past failures are kept next to this file; by default proptest
        // would keep them in tests/proptest-regressions/, apart from it.
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::default()
    })]
    #[test]
    fn proptest_bytes(data in prop::collection::vec(any::<u8>(), 0..800)) {
        damage::check(&data);
    }
}
