//! Fuzz target `canvas`: see `tests/fuzz/checks/canvas.rs` (shared with `cargo test`).
#![no_main]

#[path = "../../tests/fuzz/checks/common.rs"]
mod common;
#[path = "../../tests/fuzz/checks/canvas.rs"]
mod canvas;

libfuzzer_sys::fuzz_target!(|data: &[u8]| canvas::check(data));
