//! Rendering: partial repaint, painter properties, text, golden images, allocations.
//!
//! One test binary per area (each module below used to be a binary of its
//! own): fewer binaries to link when the library changes.

#[path = "../support/alloc_counter.rs"]
mod alloc_counter;
#[path = "../support/host_texture.rs"]
mod host_texture;

mod alloc;
mod golden;
mod mips;
mod partial;
mod props;
mod scripts;
mod scroll_copy;
mod shape_cache;
mod text;
