//! Roads: a ribbon along a ground-plane spline, draped on a [`Terrain`]
//! (see [`Road`]).

mod edit;
mod error;
mod mesh;
mod nearest_grid;
mod profile;
mod splat;
mod style;
mod surface;

pub use edit::{EditMode, HeightEdit, TerrainEdit};
pub use error::RoadError;
pub use mesh::{MAX_ROAD_VERTICES, RoadMesh, STEP_RAMP, STEP_RAMP_MIN};
pub use splat::SplatMask;
pub use style::{Banking, RoadStyle, Width};
pub use surface::{RoadHit, RoadSurface};

use glam::Vec2;

use super::Terrain;
use crate::spline::Spline;
use profile::Profile;

/// A road laid along a ground-plane spline, draped on a [`Terrain`].
///
/// A [`Road`] is a centreline ([`Spline<Vec2>`](crate::spline::Spline) whose
/// points are world `(x, z)`) plus a [`RoadStyle`]. It samples the terrain
/// once for its smoothed height profile; [`Road::mesh`] then builds a
/// [`RoadMesh`] against any terrain (the original or an edited one), and
/// [`Road::flatten`] beds the road into a [`HeightField`](super::HeightField)
/// (flatten, raise or lower under it, [`TerrainEdit`]), non-destructively: a
/// new field, or an edit layer ([`HeightEdit`]) to apply later.
/// [`Road::splat_mask`] gives the per-texel edge distances for blending the
/// road into a terrain texture, [`RoadMesh::surface`] a ray-castable road
/// that reports where along and across it a ray lands ([`RoadHit`]).
///
/// Across the road, the signed offset is measured along the spline's
/// [`normal_at_distance`](crate::spline::Spline::normal_at_distance) read as
/// world `(x, z)`; with y up that is the right-hand side for someone facing
/// along the road. Distances along the road are the spline's arc length in
/// the ground plane.
#[derive(Clone, Debug)]
pub struct Road {
    centreline: Spline<Vec2>,
    style: RoadStyle,
    profile: Profile,
}

impl Road {
    /// A road along `centreline` (world `(x, z)` points, world units) in
    /// `style`, on `terrain` (sampled now for the height profile).
    ///
    /// Errors: [`RoadError::BadStyle`] (also for a texture scale so small that
    /// v overflows), [`RoadError::BadWidth`] for a width
    /// too narrow for f32 at these coordinates, [`RoadError::OutsideTerrain`] when the
    /// centreline or either edge leaves the terrain anywhere,
    /// [`RoadError::NonFiniteTerrain`].
    pub fn new(
        centreline: Spline<Vec2>,
        style: RoadStyle,
        terrain: &impl Terrain,
    ) -> Result<Self, RoadError> {
        style.validate()?;
        // v = length / texture scale must stay finite, with some headroom for
        // the draped (3D) length.
        if !(centreline.length() / style.texture_scale * 4.0).is_finite() {
            return Err(RoadError::BadStyle("texture_scale"));
        }
        let profile = Profile::sample(&centreline, &style, terrain)?;
        Ok(Self {
            centreline,
            style,
            profile,
        })
    }

    /// The centreline (world `(x, z)`).
    pub fn centreline(&self) -> &Spline<Vec2> {
        &self.centreline
    }

    /// The style the road was built with.
    pub fn style(&self) -> &RoadStyle {
        &self.style
    }

    /// Length of the centreline in the ground plane, world units.
    pub fn length(&self) -> f32 {
        self.centreline.length()
    }

    /// Full width at arc length `s`, world units.
    pub fn width_at(&self, s: f32) -> f32 {
        self.style.width.at(s)
    }

    /// The road's height (world y, without lift) at arc length `s`: the
    /// terrain under the centreline, smoothed over
    /// [`RoadStyle::height_smoothing`] (or more, to bound its vertical
    /// curvature: see there). At the ends of an open road it meets the
    /// terrain under the end points. The `Level` cross-section and the
    /// terrain edit use it.
    pub fn height_at(&self, s: f32) -> f32 {
        self.profile.at(s)
    }

    /// The blend alpha ([`edge_alpha`](super::edge_alpha)) at signed offset
    /// `offset` from the centreline at arc length `s`: 1 on the road's core,
    /// 0 at the edges.
    pub fn alpha_at(&self, s: f32, offset: f32) -> f32 {
        let half = 0.5 * self.width_at(s);
        super::edge_alpha(offset.abs() - half, self.edge_falloff(half))
    }

    /// The edge falloff clamped to the half width `half`.
    pub(crate) fn edge_falloff(&self, half: f32) -> f32 {
        self.style.edge_falloff.min(half)
    }
}
