//! Flattening a spline to a polyline within a distance tolerance.

use super::curve::Spline;
use super::point::SplinePoint;

/// Most chords per segment [`Spline::flatten`] emits (4096).
pub const MAX_CHORDS_PER_SEGMENT: usize = 4096;

impl<P: SplinePoint> Spline<P> {
    /// Replaces the contents of `out` with a polyline that stays within
    /// `tolerance` (in the points' units) of the curve: every point of the
    /// curve is that close to the polyline and every vertex lies on the
    /// curve.
    ///
    /// Each segment is cut into `n` equal parameter steps with
    /// `n = ⌈√(M / (8·tolerance))⌉`, where `M` bounds `|P″|` on the segment
    /// (the chord error of a step `h` is at most `M·h²/8`). Open curves
    /// include both end points; closed curves do not repeat the start (the
    /// polygon closes implicitly). A NaN, zero or negative tolerance
    /// flattens as finely as allowed ([`MAX_CHORDS_PER_SEGMENT`] chords per
    /// segment, which also caps tiny tolerances); an infinite one gives one
    /// chord per segment. Reuses `out`'s allocation.
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "a finite, non-negative chord count: float → usize saturates and is clamped into 1..=MAX_CHORDS_PER_SEGMENT right after"
    )]
    pub fn flatten(&self, tolerance: f32, out: &mut Vec<P>) {
        out.clear();
        let tol = tolerance as f64;
        for (i, b) in self.wide.iter().enumerate() {
            let a = b.p2 - b.p1 * 2.0 + b.p0;
            let c = b.p3 - b.p2 * 2.0 + b.p1;
            let m = 6.0 * a.length().max(c.length());
            let n = if tol.is_nan() || tol <= 0.0 {
                MAX_CHORDS_PER_SEGMENT
            } else {
                let n = (m / (8.0 * tol)).sqrt().ceil();
                if n.is_finite() {
                    (n as usize).clamp(1, MAX_CHORDS_PER_SEGMENT)
                } else {
                    MAX_CHORDS_PER_SEGMENT
                }
            };
            // The segment's own start point, bit-exact.
            out.push(self.segments()[i].p0);
            for k in 1..n {
                out.push(P::from_dvec3(b.position(k as f64 / n as f64)));
            }
        }
        if !self.is_closed() {
            if let Some(last) = self.segments().last() {
                out.push(last.p3);
            }
        }
    }
}
