//! How a road looks: width along its length, edge falloff, subdivisions,
//! lift, texture scale, banking and the conforming tolerance.

use super::RoadError;

/// A road's full width (world units, edge to edge) as keyed values along its
/// arc length, linearly interpolated between keys and held constant before
/// the first and after the last.
#[derive(Clone, Debug, PartialEq)]
pub struct Width {
    keys: Vec<(f32, f32)>,
}

impl Width {
    /// The same width everywhere.
    ///
    /// Errors: [`RoadError::BadWidth`] for zero, negative or non-finite widths.
    pub fn constant(width: f32) -> Result<Self, RoadError> {
        Self::keyed(&[(0.0, width)])
    }

    /// Keys `(distance along the road, width)`, world units, distances in
    /// ascending order (equal distances make a step; [`Road::mesh`](super::Road::mesh)
    /// builds it as a ramp over [`STEP_RAMP`](super::STEP_RAMP) of the road's
    /// length, at least 2 cm, so the surface still follows the terrain).
    ///
    /// Errors: [`RoadError::BadWidth`] for no keys, zero, negative or
    /// non-finite widths, non-finite or descending distances.
    pub fn keyed(keys: &[(f32, f32)]) -> Result<Self, RoadError> {
        let ascending = keys.windows(2).all(|w| w[0].0 <= w[1].0);
        let valid = keys
            .iter()
            .all(|&(s, w)| s.is_finite() && w.is_finite() && w > 0.0);
        if keys.is_empty() || !ascending || !valid {
            return Err(RoadError::BadWidth);
        }
        Ok(Self {
            keys: keys.to_vec(),
        })
    }

    /// The width at arc length `s` (world units); NaN `s` means 0.
    pub fn at(&self, s: f32) -> f32 {
        let s = if s.is_nan() { 0.0 } else { s };
        let Some(&(s0, w0)) = self.keys.first() else {
            return 0.0;
        };
        if s <= s0 {
            return w0;
        }
        for pair in self.keys.windows(2) {
            let ((sa, wa), (sb, wb)) = (pair[0], pair[1]);
            if s <= sb {
                return if sb > sa {
                    wa + (wb - wa) * ((s - sa) / (sb - sa))
                } else {
                    wb
                };
            }
        }
        self.keys.last().map_or(w0, |k| k.1)
    }

    /// [`at`](Self::at), with each step (equal distances) turned into a
    /// ramp over the `ramp` world units after it (or up to the next key):
    /// a mesh cannot follow the terrain across a sideways jump of its edge
    /// in no length, but it can over a short ramp, however steep.
    pub(crate) fn at_ramped(&self, s: f32, ramp: f32) -> f32 {
        let s = if s.is_nan() { 0.0 } else { s };
        for pair in self.keys.windows(2) {
            let at = pair[0].0;
            if pair[1].0 != at || s <= at {
                continue;
            }
            let next = self
                .keys
                .iter()
                .map(|k| k.0)
                .find(|&d| d > at)
                .unwrap_or(f32::INFINITY);
            let end = (at + ramp).min(next);
            if s < end {
                let (from, to) = (self.at(at), self.at(end));
                return from + (to - from) * ((s - at) / (end - at));
            }
        }
        self.at(s)
    }

    /// The narrowest point, world units.
    pub fn min(&self) -> f32 {
        self.keys.iter().fold(f32::INFINITY, |m, k| m.min(k.1))
    }

    /// The widest point, world units.
    pub fn max(&self) -> f32 {
        self.keys.iter().fold(0.0, |m, k| m.max(k.1))
    }
}

/// How a road's cross-section sits on the terrain.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Banking {
    /// Every vertex of the cross-section is draped on the terrain (plus the
    /// lift), so the section follows the terrain's roll and its bumps across.
    /// The mesh conforms to the terrain within the tolerance.
    FollowTerrain,
    /// The cross-section stays level at the road's smoothed centreline height
    /// ([`Road::height_at`](super::Road::height_at)). It conforms only where the
    /// terrain is level across, e.g. after [`Road::flatten`](super::Road::flatten).
    Level,
}

/// Everything about a road except its centreline. Lengths are world units.
#[derive(Clone, Debug, PartialEq)]
pub struct RoadStyle {
    /// Full width, edge to edge, along the arc length.
    pub width: Width,
    /// Width of the blend at each edge: alpha falls from 1 to 0 over the last
    /// `edge_falloff` units to the edge (clamped to half the width).
    pub edge_falloff: f32,
    /// The fewest quads across the road (raised where the terrain is finer).
    pub cross_segments: u32,
    /// Vertical offset of the road surface above the terrain against
    /// z-fighting; conformity is measured against `terrain + lift`.
    pub lift: f32,
    /// World units of road length per unit of v (the texture repeats every
    /// `texture_scale` units).
    pub texture_scale: f32,
    /// Cross-section mode.
    pub banking: Banking,
    /// Largest allowed distance between the road surface and `terrain + lift`
    /// (above or below). Values below 0.1 mm (or below what f32 resolves at
    /// the road's heights, 1e-6 of them) are raised to that.
    pub tolerance: f32,
    /// Longest distance between cross-sections along the road; they are
    /// added adaptively below it until the road conforms.
    pub max_segment: f32,
    /// Length of the moving average that smooths the centreline's height
    /// profile (the `Level` height and the terrain edit's road height). It
    /// is the shortest window: on a terrain that states its spacing `h`
    /// ([`Terrain::detail_spacing`](crate::terrain::Terrain::detail_spacing)),
    /// the window widens until the profile's vertical curvature is at most
    /// `3 · tolerance / h²` (a vertical curve radius of at least
    /// `h² / (3 · tolerance)`: 33 m for 1 m cells and a 1 cm tolerance), so
    /// that the terrain [`Road::flatten`](super::Road::flatten) leaves can
    /// carry a level road within the tolerance.
    pub height_smoothing: f32,
}

impl RoadStyle {
    /// A road `width` units wide: edge falloff a tenth of the width, 4 quads
    /// across, 2 cm lift, texture repeating every `width` units, following the
    /// terrain, 1 cm tolerance, cross-sections at most 1 unit apart,
    /// heights smoothed over twice the width.
    ///
    /// Errors: [`RoadError::BadWidth`].
    pub fn new(width: f32) -> Result<Self, RoadError> {
        Ok(Self {
            width: Width::constant(width)?,
            edge_falloff: width * 0.1,
            cross_segments: 4,
            lift: 0.02,
            texture_scale: width,
            banking: Banking::FollowTerrain,
            tolerance: 0.01,
            max_segment: 1.0,
            height_smoothing: width * 2.0,
        })
    }

    /// Checks the numbers. Errors: [`RoadError::BadStyle`] naming the field.
    pub(crate) fn validate(&self) -> Result<(), RoadError> {
        let checks: [(&'static str, bool); 6] = [
            (
                "edge_falloff",
                self.edge_falloff.is_finite() && self.edge_falloff >= 0.0,
            ),
            ("lift", self.lift.is_finite()),
            (
                "texture_scale",
                self.texture_scale.is_finite() && self.texture_scale > 0.0,
            ),
            (
                "tolerance",
                self.tolerance.is_finite() && self.tolerance > 0.0,
            ),
            (
                "max_segment",
                self.max_segment.is_finite() && self.max_segment > 0.0,
            ),
            (
                "height_smoothing",
                self.height_smoothing.is_finite() && self.height_smoothing >= 0.0,
            ),
        ];
        match checks.iter().find(|c| !c.1) {
            Some((field, _)) => Err(RoadError::BadStyle(field)),
            None => Ok(()),
        }
    }
}
