//! Fuzz target `font`: see `tests/fuzz/checks/font.rs` (shared with `cargo test`).
#![no_main]

#[path = "../../tests/fuzz/checks/common.rs"]
mod common;
#[path = "../../tests/fuzz/checks/font.rs"]
mod font;

libfuzzer_sys::fuzz_target!(|data: &[u8]| font::check(data));
