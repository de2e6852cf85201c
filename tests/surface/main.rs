//! Surfaces: analytic and mesh casts against oracles, `project`, the
//! raycaster conformance kit, a host's own raycaster, and bad input.
//!
//! One test binary per area (each module below used to be a binary of its
//! own): fewer binaries to link when the library changes.

#[path = "../panel_support/mod.rs"]
mod panel_support;
#[path = "../support/point_triangle.rs"]
mod point_triangle;

mod analytic;
mod bad_input;
mod conformance;
mod custom;
mod helpers;
mod mesh_oracle;
mod project;
