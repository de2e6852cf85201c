//! The CRT effect: CPU reference, WGSL shader, UV warp and input through it.
//!
//! One test binary per area (each module below used to be a binary of its
//! own): fewer binaries to link when the library changes.

mod cpu;
mod input;
mod shader;
mod warp;

// The naga checks shared with the other shipped shader.
#[path = "../support/wgsl.rs"]
mod wgsl;
