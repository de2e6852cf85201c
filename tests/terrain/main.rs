//! Terrain: height fields, roads bedded into them, editing, and the road
//! blend's CPU reference.
//!
//! One test binary per area (each module below used to be a binary of its
//! own): fewer binaries to link when the library changes.

mod support;

mod edit;
mod heightfield;
mod road;
mod road_blend;
