//! Fuzz target `raycast`: see `tests/fuzz_checks/raycast.rs` (shared with `cargo test`).
#![no_main]

#[path = "../../tests/fuzz_checks/common.rs"]
mod common;
#[path = "../../tests/fuzz_checks/raycast.rs"]
mod raycast;

libfuzzer_sys::fuzz_target!(|data: &[u8]| raycast::check(data));
