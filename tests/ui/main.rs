//! The widget tree and Ui: arena, layout cache, rendering, idle frames, golden images.
//!
//! One test binary per area (each module below used to be a binary of its
//! own): fewer binaries to link when the library changes.

#[path = "../support/alloc_counter.rs"]
mod alloc_counter;
#[path = "../common/mod.rs"]
mod common;

mod anim;
mod compose;
mod golden;
mod idle;
mod layout_cache;
mod passes;
mod render;
mod tree_arena;
