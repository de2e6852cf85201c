//! Cubic Hermite splines: points with explicit tangents.

use super::curve::{Closure, Spline};
use super::error::SplineError;
use super::interpolate::hermite_segments;
use super::point::SplinePoint;

impl<P: SplinePoint> Spline<P> {
    /// The cubic Hermite spline through `points` with derivative
    /// `dP/dt = tangents[i]` at point `i` (units per unit of parameter; a
    /// tangent about as long as the neighbouring chord gives an even speed).
    /// **C1** at every joint. A closed curve adds a segment from the last
    /// point back to the first (C1 at the seam too).
    ///
    /// Points are used as given: coincident points and zero tangents are
    /// allowed (the curve stops there; tangent queries then report the
    /// direction of travel next to it). Needs 2 points and one tangent per
    /// point ([`SplineError::LengthMismatch`] otherwise).
    pub fn hermite(points: &[P], tangents: &[P], closure: Closure) -> Result<Self, SplineError> {
        if points.len() != tangents.len() {
            return Err(SplineError::LengthMismatch);
        }
        if !points.iter().chain(tangents).all(|p| p.is_finite_point()) {
            return Err(SplineError::NonFinite);
        }
        if points.len() < 2 {
            return Err(SplineError::TooFewPoints);
        }
        let closed = closure == Closure::Closed;
        let d: Vec<_> = tangents.iter().map(|t| t.to_dvec3()).collect();
        Self::build(hermite_segments(points, &d, closed), closed)
    }
}
