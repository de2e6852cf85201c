//! Fuzz target `events`: see `tests/fuzz/checks/events.rs` (shared with `cargo test`).
#![no_main]

#[path = "../../tests/fuzz/checks/common.rs"]
mod common;
// Shared with the damage target, which uses a helper this one does not
// (`Scripted::is_viewport`).
#[allow(dead_code, reason = "helpers of the damage target, unused here")]
#[path = "../../tests/fuzz/checks/events.rs"]
mod events;

libfuzzer_sys::fuzz_target!(|data: &[u8]| events::check(data));
