//! Fuzz target `raycast`: see `tests/fuzz/checks/raycast.rs` (shared with `cargo test`).
#![no_main]

#[path = "../../tests/fuzz/checks/common.rs"]
mod common;
#[path = "../../tests/fuzz/checks/raycast.rs"]
mod raycast;

libfuzzer_sys::fuzz_target!(|data: &[u8]| raycast::check(data));
