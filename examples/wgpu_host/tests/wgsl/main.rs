//! The WGSL the library ships (the CRT effect, the road blend), checked with
//! naga without a GPU: it parses and validates, translates to GLSL 450 and
//! SPIR-V, and its uniform blocks have the layout of the Rust structs.
//!
//! Here with the GPU host rather than in the core's tests: naga is what wgpu
//! compiles anyway, and the core's examples need not build it.

mod crt;
mod road_blend;
mod wgsl;
