//! Fuzz target `hit_test`: see `tests/fuzz/checks/hit_test.rs` (shared with `cargo test`).
#![no_main]

#[path = "../../tests/fuzz/checks/common.rs"]
mod common;
#[path = "../../tests/fuzz/checks/hit_test.rs"]
mod hit_test;
#[path = "../../tests/support/hit_tree.rs"]
mod hit_tree;

libfuzzer_sys::fuzz_target!(|data: &[u8]| hit_test::check(data));
