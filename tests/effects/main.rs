//! The CRT effect: CPU reference, UV warp and input through it (its WGSL is
//! checked with naga in `examples/wgpu_host/tests/wgsl/`).
//!
//! One test binary per area (each module below used to be a binary of its
//! own): fewer binaries to link when the library changes.

mod cpu;
mod input;
mod oracle;
mod warp;
