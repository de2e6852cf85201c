//! The splat mask: per texel of a terrain texture, the signed distance to
//! the road's edge, from which the blend alpha follows.

use glam::Vec2;

use super::Road;
use super::nearest_grid::Grid;
use crate::terrain::{HeightField, edge_alpha};

/// Edge distance stored where no road is near (world units): far outside.
const FAR: f32 = 1e9;

/// Per texel of a `width × height` texture laid over a height field (UVs as
/// [`HeightField`]'s ray casts report them: u along +x, v along +z, texel
/// centres at `(x + 0.5) / width`), the signed distance from the road's edge:
/// `|offset from the centreline| − half width` in world units, negative on
/// the road. [`SplatMask::edges`] feeds the road-blend shader
/// ([`ROAD_BLEND_WGSL`](crate::terrain::ROAD_BLEND_WGSL)); [`SplatMask::alpha`]
/// is the CPU value.
#[derive(Clone, Debug, PartialEq)]
pub struct SplatMask {
    width: u32,
    height: u32,
    falloff: f32,
    edges: Vec<f32>,
}

impl SplatMask {
    /// Texture width in texels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Texture height in texels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The road's edge falloff (world units) the alpha uses.
    pub fn falloff(&self) -> f32 {
        self.falloff
    }

    /// Signed edge distances, row-major, one per texel (world units; `1e9`
    /// far from the road, never NaN).
    pub fn edges(&self) -> &[f32] {
        &self.edges
    }

    /// The blend alpha of texel `(x, y)` (texture space), 0 out of range.
    pub fn alpha(&self, x: u32, y: u32) -> f32 {
        if x >= self.width || y >= self.height {
            return 0.0;
        }
        let e = self.edges[y as usize * self.width as usize + x as usize];
        edge_alpha(e, self.falloff)
    }
}

impl Road {
    /// The splat mask of this road for a `width × height` texel texture over
    /// `field` (see [`SplatMask`]). Sizes are clamped to 1..=8192. The edge
    /// falloff is the road's ([`RoadStyle::edge_falloff`](super::RoadStyle::edge_falloff),
    /// at most half the narrowest width).
    pub fn splat_mask(&self, field: &HeightField, width: u32, height: u32) -> SplatMask {
        let (width, height) = (width.clamp(1, 8192), height.clamp(1, 8192));
        let extent = field.extent();
        let step = extent / Vec2::new(width as f32, height as f32);
        let grid = Grid {
            origin: field.origin() + 0.5 * step,
            step,
            columns: width,
            rows: height,
        };
        let reach = 0.5 * self.style().width.max() + step.max_element();
        let polyline = self.centreline_polyline((0.25 * step.min_element()).clamp(0.01, 0.5));
        let near = self.nearest_on_grid(&grid, reach, &polyline);
        let edges = near
            .distance
            .iter()
            .zip(&near.along)
            .map(|(&d, &s)| {
                if d.is_finite() {
                    d - 0.5 * self.width_at(s)
                } else {
                    FAR
                }
            })
            .collect();
        SplatMask {
            width,
            height,
            falloff: self.style().edge_falloff.min(0.5 * min_width(self)),
            edges,
        }
    }
}

fn min_width(road: &Road) -> f32 {
    // Width keys are linear between keys, so the minimum is at a key.
    road.style().width.min()
}
