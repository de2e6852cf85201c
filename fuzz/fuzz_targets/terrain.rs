//! Fuzz target `terrain`: see `tests/fuzz/checks/terrain.rs` (shared with `cargo test`).
#![no_main]

#[path = "../../tests/fuzz/checks/common.rs"]
mod common;
#[path = "../../tests/fuzz/checks/terrain.rs"]
mod terrain;

libfuzzer_sys::fuzz_target!(|data: &[u8]| terrain::check(data));
