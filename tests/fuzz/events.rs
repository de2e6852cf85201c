//! The `events` fuzz checker (`tests/fuzz/checks/events.rs`) on stable:
//! over the committed corpus `fuzz/corpus/events/`, fixed-seed random
//! bytes, and a proptest budget.

use crate::checks::{common, events};

checker_tests!(events, seed: 0x5eed_0002, random: (1500, 800), proptest: (128, 800));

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
