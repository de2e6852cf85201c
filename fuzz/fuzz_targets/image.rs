//! Fuzz target `image`: see `tests/fuzz/checks/image.rs` (shared with `cargo test`).
#![no_main]

#[path = "../../tests/fuzz/checks/common.rs"]
mod common;
#[path = "../../tests/fuzz/checks/image.rs"]
mod image;

libfuzzer_sys::fuzz_target!(|data: &[u8]| image::check(data));
