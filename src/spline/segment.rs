//! Positions on a spline's segments and per-segment measures, shared by the
//! spline's caches (arc-length table, segment tree) and its queries.

use glam::DVec3;

use super::bezier::CubicBezier;

/// A position on the spline as (segment index, local Bezier parameter in f64).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Loc {
    pub seg: usize,
    pub x: f64,
}

/// The segment's size: largest control-point offset from `p0` (0 for a point).
pub(crate) fn segment_size(b: &CubicBezier<DVec3>) -> f64 {
    let (lo, hi) = b.control_bounds();
    (hi - lo).max_element()
}
