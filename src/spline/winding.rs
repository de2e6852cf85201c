//! Winding number of a planar spline outline around a point, on the curve
//! itself (not a flattened copy), so a widget's hit shape can be a closed
//! spline.

use glam::{DVec2, Vec2};

use super::bezier::CubicBezier;
use super::curve::Spline;

/// Deepest subdivision: pieces 2⁻²⁰ of a segment. Only points within about
/// that fraction of a segment's size from the curve get that far, and there
/// the chord decides.
const MAX_DEPTH: u32 = 20;

/// Signed crossing of the ray `y = q.y, x > q.x` by the edge `a → b`
/// (+1 upward, −1 downward, half-open in y so shared vertices count once).
fn edge_crossing(a: DVec2, b: DVec2, q: DVec2) -> i32 {
    let up = a.y <= q.y && q.y < b.y;
    let down = b.y <= q.y && q.y < a.y;
    if !(up || down) {
        return 0;
    }
    // Side of q relative to a → b; positive: q left of the edge.
    let side = (b - a).perp_dot(q - a);
    match (up, side > 0.0) {
        (true, true) => 1,
        (false, false) if side < 0.0 => -1,
        _ => 0,
    }
}

/// Net crossings of the ray from `q` by the piece `b`; pieces no larger
/// than `tiny` count as their chord.
fn crossings(b: &CubicBezier<DVec2>, q: DVec2, depth: u32, tiny: f64) -> i32 {
    let lo = b.p0.min(b.p1).min(b.p2.min(b.p3));
    let hi = b.p0.max(b.p1).max(b.p2.max(b.p3));
    if q.y < lo.y || q.y > hi.y || q.x > hi.x {
        // The ray misses the piece's hull; so does the chord (inside it).
        return 0;
    }
    if q.x < lo.x || depth >= MAX_DEPTH || (hi - lo).max_element() <= tiny {
        // Hull entirely right of q (or as fine as we go): the curve crosses
        // the ray's line as often, net, as its chord does.
        return edge_crossing(b.p0, b.p3, q);
    }
    let (l, r) = b.split(0.5);
    crossings(&l, q, depth + 1, tiny) + crossings(&r, q, depth + 1, tiny)
}

impl Spline<Vec2> {
    /// Winding number of the outline around `point`: how many times the
    /// curve turns around it, positive counter-clockwise in y-up maths
    /// (clockwise on screen in texture space, y down). An open spline is
    /// closed by a straight line from its end back to its start (as a fill
    /// would be). Computed on the curve by adaptive subdivision, exact except
    /// within about 10⁻⁶ of a segment's size from the curve (where the
    /// point is on the outline to within rounding). A NaN or
    /// infinite point gives 0. Never allocates.
    pub fn winding_number(&self, point: Vec2) -> i32 {
        let q = point.as_dvec2();
        if !q.is_finite() {
            return 0;
        }
        let mut w = 0;
        for b in &self.wide {
            let b2 = CubicBezier::new(
                b.p0.truncate(),
                b.p1.truncate(),
                b.p2.truncate(),
                b.p3.truncate(),
            );
            // Without the size floor a point-like segment sitting on q
            // would split into 2²⁰ pieces that all contain q.
            let tiny = 1e-7 * super::segment::segment_size(b);
            w += crossings(&b2, q, 0, tiny);
        }
        if !self.is_closed() {
            let start = self.wide[0].p0.truncate();
            let end = self.wide[self.wide.len() - 1].p3.truncate();
            w += edge_crossing(end, start, q);
        }
        w
    }

    /// Whether `point` is inside the outline by the non-zero rule
    /// (`winding_number != 0`), in texture space for a widget's hit shape.
    pub fn contains(&self, point: Vec2) -> bool {
        self.winding_number(point) != 0
    }
}
