//! The nearest point of the centreline for every point of a regular grid
//! near the road: stamping each chord of a fine polyline along the road onto
//! the grid points within reach, keeping the closest.

use glam::Vec2;

use super::Road;

/// A regular grid of points in the ground plane: point `(i, j)` at
/// `origin + (i, j) · step`, world units.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Grid {
    pub origin: Vec2,
    pub step: Vec2,
    pub columns: u32,
    pub rows: u32,
}

/// Per grid point: distance to the centreline (`INFINITY` where nothing is
/// within reach), arc length of the nearest point, signed offset. Beyond the
/// ends of an open road, `along` continues past them (negative before the
/// start, above the length after the end: the projection onto the end
/// tangent), while `distance` is to the end point.
#[derive(Clone, Debug)]
pub(crate) struct NearestGrid {
    pub distance: Vec<f32>,
    pub along: Vec<f32>,
    pub offset: Vec<f32>,
}

impl Road {
    /// The centreline as a polyline `(arc length, point)` sampled every
    /// `chord` world units, for [`nearest_on_grid`](Self::nearest_on_grid)
    /// and the terrain edit's margin.
    pub(crate) fn centreline_polyline(&self, chord: f32) -> Vec<(f32, Vec2)> {
        self.centreline().samples_by_distance(chord).collect()
    }

    /// The nearest centreline point for every point of `grid` within `reach`
    /// world units of the centreline, from its `polyline`
    /// ([`centreline_polyline`](Self::centreline_polyline) with a chord far
    /// below the grid step, so the polyline's error is too).
    pub(crate) fn nearest_on_grid(
        &self,
        grid: &Grid,
        reach: f32,
        polyline: &[(f32, Vec2)],
    ) -> NearestGrid {
        let n = grid.columns as usize * grid.rows as usize;
        let mut out = NearestGrid {
            distance: vec![f32::INFINITY; n],
            along: vec![0.0; n],
            offset: vec![0.0; n],
        };
        let c = self.centreline();
        let open = !c.is_closed();
        let length = c.length();
        let mut prev: Option<(f32, Vec2)> = None;
        for &(s, p) in polyline {
            if let Some((s0, p0)) = prev {
                let ends = (open && s0 <= 0.0, open && s >= length);
                stamp(&mut out, grid, reach, (s0, p0), (s, p), ends);
            }
            prev = Some((s, p));
        }
        out
    }
}

/// `ends`: whether this chord starts / ends the open road, where `along`
/// continues past the end.
#[expect(
    clippy::cast_possible_truncation,
    clippy::cast_sign_loss,
    reason = "cell ranges: floored at 0 (NaN too) or capped at the last sample, with negative upper ends returned early; float → u32 saturates"
)]
fn stamp(
    out: &mut NearestGrid,
    grid: &Grid,
    reach: f32,
    a: (f32, Vec2),
    b: (f32, Vec2),
    ends: (bool, bool),
) {
    let (s0, p0) = a;
    let (s1, p1) = b;
    let lo = (p0.min(p1) - Vec2::splat(reach) - grid.origin) / grid.step;
    let hi = (p0.max(p1) + Vec2::splat(reach) - grid.origin) / grid.step;
    let (i0, j0) = (lo.x.ceil().max(0.0) as u32, lo.y.ceil().max(0.0) as u32);
    let i1 = (hi.x.floor().min(grid.columns as f32 - 1.0)).max(-1.0);
    let j1 = (hi.y.floor().min(grid.rows as f32 - 1.0)).max(-1.0);
    if i1 < 0.0 || j1 < 0.0 {
        return;
    }
    let (i1, j1) = (i1 as u32, j1 as u32);
    let d = p1 - p0;
    let len2 = d.length_squared();
    // The chord's normal (the spline normal's side is positive).
    let normal = d.perp().normalize_or_zero();
    for j in j0..=j1 {
        for i in i0..=i1 {
            let q = grid.origin + Vec2::new(i as f32, j as f32) * grid.step;
            let free = if len2 > 0.0 {
                (q - p0).dot(d) / len2
            } else {
                0.0
            };
            let lambda = free.clamp(0.0, 1.0);
            let along = if (ends.0 && free < 0.0) || (ends.1 && free > 1.0) {
                free
            } else {
                lambda
            };
            let foot = p0 + d * lambda;
            let dist = q.distance(foot);
            let k = j as usize * grid.columns as usize + i as usize;
            if dist <= reach && out.distance.get(k).is_some_and(|&best| dist < best) {
                let side = if (q - foot).dot(normal) < 0.0 {
                    -1.0
                } else {
                    1.0
                };
                out.distance[k] = dist;
                out.along[k] = s0 + (s1 - s0) * along;
                out.offset[k] = side * dist;
            }
        }
    }
}
