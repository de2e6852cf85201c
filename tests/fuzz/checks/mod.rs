//! The fuzz checkers, one module per cargo-fuzz target. The targets in
//! `fuzz/fuzz_targets/` include these files with `#[path]` as modules of their
//! crate root, so the checkers name each other through `super::`, which is the
//! crate root there and this module here.

pub mod big_tree;
pub mod canvas;
pub mod common;
pub mod crt;
pub mod damage;
pub mod events;
pub mod font;
pub mod hit_test;
#[path = "../../support/hit_tree.rs"]
pub mod hit_tree;
pub mod image;
pub mod raycast;
pub mod spline;
pub mod terrain;
pub mod text;
