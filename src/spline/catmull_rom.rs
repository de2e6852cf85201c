//! Catmull-Rom splines, uniform and centripetal (α = 0.5), as Hermite
//! segments with the Barry–Goldman tangents of the non-uniform form.

use glam::DVec3;

use super::curve::{Closure, Spline};
use super::error::SplineError;
use super::input::{distinct_points, widen};
use super::interpolate::hermite_segments;
use super::point::SplinePoint;

/// How a Catmull-Rom spline spaces its knots.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CatmullRom {
    /// Knots one apart: tangent at point `i` is `(P[i+1] − P[i−1]) / 2`.
    /// **C1** in the spline parameter; can overshoot, form cusps and loops
    /// where neighbouring chords differ a lot in length.
    Uniform,
    /// Knot intervals `|P[i+1] − P[i]|^0.5` (α = 0.5): no cusps and no
    /// self-intersections within a segment, whatever the spacing. **G1** at
    /// the joints in the spline parameter (tangent directions agree; speeds
    /// differ by the ratio of neighbouring knot intervals), C1 in the knot
    /// parameter.
    Centripetal,
}

impl<P: SplinePoint> Spline<P> {
    /// A Catmull-Rom spline through `points` (see [`CatmullRom`] for the
    /// continuity of each kind). An open curve's ends get a mirrored phantom
    /// neighbour (`2·P[0] − P[1]`), so it starts heading at the second
    /// point; a closed curve joins the last point back to the first with the
    /// same continuity at the seam. Consecutive coincident points are merged
    /// first (and a closing point equal to the first is dropped); needs 2
    /// distinct points open, 3 closed.
    #[expect(
        clippy::cast_possible_wrap,
        clippy::cast_sign_loss,
        reason = "a Vec holds at most isize::MAX points, so counts and indices convert to isize; an index goes back to usize only where it is non-negative (rem_euclid, or past the `i < 0` branch)"
    )]
    pub fn catmull_rom(
        points: &[P],
        kind: CatmullRom,
        closure: Closure,
    ) -> Result<Self, SplineError> {
        let closed = closure == Closure::Closed;
        let pts = distinct_points(points, closed, if closed { 3 } else { 2 })?;
        let w = widen(&pts);
        let n = w.len();
        let point = |i: isize| -> DVec3 {
            if closed {
                w[i.rem_euclid(n as isize) as usize]
            } else if i < 0 {
                w[0] * 2.0 - w[1]
            } else if i as usize >= n {
                w[n - 1] * 2.0 - w[n - 2]
            } else {
                w[i as usize]
            }
        };
        let interval = |a: DVec3, b: DVec3| match kind {
            CatmullRom::Uniform => 1.0,
            CatmullRom::Centripetal => (b - a).length().sqrt(),
        };
        let count = if closed { n } else { n - 1 };
        // Derivative dP/dt at each knot, per side: the segment after knot i
        // scales the knot-parameter velocity by its own interval.
        let mut out = vec![DVec3::ZERO; n];
        let mut inc = vec![DVec3::ZERO; n];
        for i in 0..count {
            let ii = i as isize;
            let (p0, p1, p2, p3) = (point(ii - 1), point(ii), point(ii + 1), point(ii + 2));
            let (d0, d1, d2) = (interval(p0, p1), interval(p1, p2), interval(p2, p3));
            let m1 = (p1 - p0) / d0 - (p2 - p0) / (d0 + d1) + (p2 - p1) / d1;
            let m2 = (p2 - p1) / d1 - (p3 - p1) / (d1 + d2) + (p3 - p2) / d2;
            out[i] = m1 * d1;
            inc[(i + 1) % n] = m2 * d1;
        }
        let segments = (0..count)
            .map(|i| {
                let j = (i + 1) % n;
                let mut s = hermite_segments(&[pts[i], pts[j]], &[out[i], inc[j]], false);
                s.remove(0)
            })
            .collect();
        Self::build(segments, closed)
    }
}
