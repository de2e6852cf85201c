//! The `damage` fuzz checker (`tests/fuzz/checks/damage.rs`) on stable:
//! over the committed corpus `fuzz/corpus/damage/`, fixed-seed random
//! bytes, and a proptest budget.

use crate::checks::{common, damage, events};

checker_tests!(damage, seed: 0x5eed_0004, random: (300, 800), proptest: (48, 800));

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
