//! Panels in the world: rays, drags, dwell, effects, hosts, several panels, bad input.
//!
//! One test binary per area (each module below used to be a binary of its
//! own): fewer binaries to link when the library changes.

#[path = "../panel_support/mod.rs"]
mod panel_support;

mod drag;
mod dwell;
mod effect;
mod geometry_current;
mod host;
mod multi;
mod poke;
mod robust;
mod surfaces;
mod transform;
