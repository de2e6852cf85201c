//! Terrain: height fields, roads draped on them along a spline, the terrain
//! edit that beds a road in, and the road blend `Lerp(base, detail, alpha)`.
//!
//! What this part owns:
//!
//! - [`Terrain`], the small interface a host implements to plug in its own
//!   terrain (`height(x, z)`, `normal(x, z)`), and [`HeightField`], the
//!   shipped implementation: a regular grid sampled bilinearly, built from
//!   `&[f32]` or a grayscale PNG, ray cast exactly
//!   ([`SurfaceRaycaster`](crate::SurfaceRaycaster)) so a map UI can be drawn on
//!   the terrain itself.
//! - [`Road`]: a road along a ground-plane spline, meshed to conform to any
//!   [`Terrain`] ([`RoadMesh`]), bedded into a [`HeightField`]
//!   ([`Road::flatten`], [`TerrainEdit`]), hit-tested ([`RoadSurface`],
//!   [`RoadHit`]), with a [`SplatMask`] for blending it into a terrain texture.
//! - The road blend of eq. 12, `Lerp(base, detail, alpha)`: [`edge_alpha`]
//!   and [`blend_cpu`] on the CPU, [`ROAD_BLEND_WGSL`] with the same math on
//!   the GPU.
//!
//! What it never does: know about widgets, canvases or input routing. It
//! uses the `surface` part's rays and hits, and the `spline` part's curves.
//!
//! Coordinates: world space, y up, the ground plane is (x, z); all lengths,
//! heights and distances are world units (metres in the examples).

// `!(x >= 0.0)` is used on purpose: unlike `x < 0.0` it also rejects NaN.
#![allow(
    clippy::neg_cmp_op_on_partial_ord,
    reason = "a negated comparison also rejects NaN"
)]

mod blend;
mod error;
mod height_field;
mod png16;
mod project;
mod raycast;
mod road;

pub use blend::{ROAD_BLEND_WGSL, Rgba8, RoadBlendUniforms, blend_cpu, edge_alpha, lerp_rgba8};
pub use error::TerrainError;
pub use height_field::HeightField;
pub use road::{
    Banking, EditMode, HeightEdit, MAX_ROAD_VERTICES, Road, RoadError, RoadHit, RoadMesh,
    RoadStyle, RoadSurface, STEP_RAMP, STEP_RAMP_MIN, SplatMask, TerrainEdit, Width,
};

use glam::Vec3;

/// A terrain as roads see it: a height for every ground-plane point.
///
/// Coordinates are world (x, z); heights are world y. Implement it for a
/// host's own terrain (a procedural function, an engine's height map) to lay
/// roads on it; [`HeightField`] is the shipped implementation.
pub trait Terrain {
    /// Terrain height (world y) at world `(x, z)`. Should be finite for finite
    /// input; roads treat a non-finite height as an error.
    fn height(&self, x: f32, z: f32) -> f32;

    /// Unit upward surface normal (world space, y > 0) at world `(x, z)`.
    fn normal(&self, x: f32, z: f32) -> Vec3;

    /// The horizontal scale of the terrain's detail (world units): for a grid,
    /// its sample spacing. Road conforming samples the terrain at least this
    /// densely. `None` (the default) when unknown: conforming then samples
    /// relative to the road's width.
    fn detail_spacing(&self) -> Option<f32> {
        None
    }

    /// Whether world `(x, z)` is on the terrain. Roads refuse to leave it
    /// ([`RoadError::OutsideTerrain`]). The default says everywhere.
    fn contains(&self, x: f32, z: f32) -> bool {
        let _ = (x, z);
        true
    }
}

impl<T: Terrain + ?Sized> Terrain for &T {
    fn height(&self, x: f32, z: f32) -> f32 {
        (**self).height(x, z)
    }
    fn normal(&self, x: f32, z: f32) -> Vec3 {
        (**self).normal(x, z)
    }
    fn detail_spacing(&self) -> Option<f32> {
        (**self).detail_spacing()
    }
    fn contains(&self, x: f32, z: f32) -> bool {
        (**self).contains(x, z)
    }
}
