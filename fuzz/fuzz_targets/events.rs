//! Fuzz target `events`: see `tests/fuzz/checks/events.rs` (shared with `cargo test`).
#![no_main]

#[path = "../../tests/fuzz/checks/common.rs"]
mod common;
#[path = "../../tests/fuzz/checks/events.rs"]
mod events;

libfuzzer_sys::fuzz_target!(|data: &[u8]| events::check(data));
