//! Fuzz target `spline`: see `tests/fuzz/checks/spline.rs` (shared with `cargo test`).
#![no_main]

#[path = "../../tests/fuzz/checks/common.rs"]
mod common;
#[path = "../../tests/fuzz/checks/spline.rs"]
mod spline;

libfuzzer_sys::fuzz_target!(|data: &[u8]| spline::check(data));
