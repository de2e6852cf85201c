//! Empty: this crate only forwards Cargo features to `wgpu-hal` on its target
//! platforms (a local stand-in for the crates.io helper of the same name).
#![no_std]
