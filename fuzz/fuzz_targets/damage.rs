//! Fuzz target `damage`: see `tests/fuzz_checks/damage.rs` (shared with `cargo test`).
#![no_main]

#[path = "../../tests/fuzz_checks/common.rs"]
mod common;
#[path = "../../tests/fuzz_checks/damage.rs"]
mod damage;
// Only its `drive` is used here.
#[allow(dead_code)]
#[path = "../../tests/fuzz_checks/events.rs"]
mod events;

libfuzzer_sys::fuzz_target!(|data: &[u8]| damage::check(data));
