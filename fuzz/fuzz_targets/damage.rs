//! Fuzz target `damage`: see `tests/fuzz/checks/damage.rs` (shared with `cargo test`).
#![no_main]

#[path = "../../tests/fuzz/checks/common.rs"]
mod common;
#[path = "../../tests/fuzz/checks/damage.rs"]
mod damage;
// Only its `drive` is used here.
#[allow(dead_code)]
#[path = "../../tests/fuzz/checks/events.rs"]
mod events;

libfuzzer_sys::fuzz_target!(|data: &[u8]| damage::check(data));
