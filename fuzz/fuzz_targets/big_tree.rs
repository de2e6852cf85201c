//! Fuzz target `big_tree`: see `tests/fuzz/checks/big_tree.rs` (shared with `cargo test`).
#![no_main]

#[path = "../../tests/fuzz/checks/common.rs"]
mod common;
#[path = "../../tests/fuzz/checks/big_tree.rs"]
mod big_tree;
#[path = "../../tests/support/hit_tree.rs"]
mod hit_tree;

libfuzzer_sys::fuzz_target!(|data: &[u8]| big_tree::check(data));
