//! Input checks shared by the constructions that interpolate points.

use glam::DVec3;

use super::error::SplineError;
use super::point::SplinePoint;

/// Checks points for finiteness, merges consecutive coincident points (and,
/// on a closed curve, a last point equal to the first) and requires at least
/// `min` distinct points. Returns the indices of the kept points.
pub(crate) fn distinct_points<P: SplinePoint>(
    points: &[P],
    closed: bool,
    min: usize,
) -> Result<Vec<P>, SplineError> {
    if !points.iter().all(|p| p.is_finite_point()) {
        return Err(SplineError::NonFinite);
    }
    let mut kept: Vec<P> = Vec::with_capacity(points.len());
    for &p in points {
        if kept.last() != Some(&p) {
            kept.push(p);
        }
    }
    if closed && kept.len() > 1 && kept.first() == kept.last() {
        kept.pop();
    }
    if kept.len() < min {
        return Err(SplineError::TooFewPoints);
    }
    Ok(kept)
}

/// The points in f64.
pub(crate) fn widen<P: SplinePoint>(points: &[P]) -> Vec<DVec3> {
    points.iter().map(|p| p.to_dvec3()).collect()
}
