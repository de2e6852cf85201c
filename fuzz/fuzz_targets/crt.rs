//! Fuzz target `crt`: see `tests/fuzz/checks/crt.rs` (shared with `cargo test`).
#![no_main]

#[path = "../../tests/fuzz/checks/common.rs"]
mod common;
#[path = "../../tests/fuzz/checks/crt.rs"]
mod crt;

libfuzzer_sys::fuzz_target!(|data: &[u8]| crt::check(data));
