//! The interpolating C2 cubic spline through points: natural, clamped and
//! closed (periodic), by a tridiagonal / cyclic tridiagonal solve in f64 for
//! the derivatives at the knots.

use glam::DVec3;

use super::bezier::CubicBezier;
use super::curve::Spline;
use super::error::SplineError;
use super::input::{distinct_points, widen};
use super::point::SplinePoint;

impl<P: SplinePoint> Spline<P> {
    /// The natural cubic spline through `points` (uniform parameterisation:
    /// point `i` at `t = i`), with zero second derivative at both ends.
    ///
    /// **C2** at every joint: position, first and second derivative with
    /// respect to `t` agree (up to the rounding of control points to f32).
    /// Passes through every point exactly. Consecutive coincident points are
    /// merged first; fewer than 2 distinct points is
    /// [`SplineError::TooFewPoints`].
    pub fn natural(points: &[P]) -> Result<Self, SplineError> {
        let pts = distinct_points(points, false, 2)?;
        let w = widen(&pts);
        let d = natural_derivatives(&w);
        Self::build(hermite_segments(&pts, &d, false), false)
    }

    /// The C2 cubic spline through `points` with prescribed end derivatives
    /// `dP/dt` (`start_tangent` at the first point, `end_tangent` at the
    /// last; units per unit of parameter, so a tangent about as long as the
    /// neighbouring chord gives an even speed). Zero tangents are allowed (the
    /// curve starts / ends at rest). **C2** at every interior joint.
    /// Consecutive coincident points are merged first.
    pub fn clamped(points: &[P], start_tangent: P, end_tangent: P) -> Result<Self, SplineError> {
        if !start_tangent.is_finite_point() || !end_tangent.is_finite_point() {
            return Err(SplineError::NonFinite);
        }
        let pts = distinct_points(points, false, 2)?;
        let w = widen(&pts);
        let d = clamped_derivatives(&w, start_tangent.to_dvec3(), end_tangent.to_dvec3());
        Self::build(hermite_segments(&pts, &d, false), false)
    }

    /// The periodic cubic spline through `points`, closed by one more segment
    /// from the last point back to the first (a last point equal to the first
    /// is dropped). **C2** at every joint including the seam. Needs 3
    /// distinct points.
    pub fn closed(points: &[P]) -> Result<Self, SplineError> {
        let pts = distinct_points(points, true, 3)?;
        let w = widen(&pts);
        let d = periodic_derivatives(&w);
        Self::build(hermite_segments(&pts, &d, true), true)
    }
}

/// Bezier segments of the cubic Hermite interpolant with knot derivatives
/// `d` (`dP/dt`); knot positions stay bit-exact.
pub(crate) fn hermite_segments<P: SplinePoint>(
    pts: &[P],
    d: &[DVec3],
    closed: bool,
) -> Vec<CubicBezier<P>> {
    let n = pts.len();
    let count = if closed { n } else { n - 1 };
    (0..count)
        .map(|i| {
            let j = (i + 1) % n;
            let a = pts[i].to_dvec3();
            let b = pts[j].to_dvec3();
            CubicBezier::new(
                pts[i],
                P::from_dvec3(a + d[i] / 3.0),
                P::from_dvec3(b - d[j] / 3.0),
                pts[j],
            )
        })
        .collect()
}

/// Solves a tridiagonal system in place (Thomas algorithm): `sub[i]` ·
/// x[i−1] + `diag[i]` · x[i] + `sup[i]` · x[i+1] = rhs[i]. Diagonally dominant
/// systems only (all of ours are), so no pivoting.
fn solve_tridiagonal(sub: &[f64], diag: &[f64], sup: &[f64], rhs: &mut [DVec3]) {
    let n = rhs.len();
    let mut c = vec![0.0; n];
    let mut beta = diag[0];
    c[0] = sup[0] / beta;
    rhs[0] /= beta;
    for i in 1..n {
        beta = diag[i] - sub[i] * c[i - 1];
        c[i] = sup[i] / beta;
        rhs[i] = (rhs[i] - rhs[i - 1] * sub[i]) / beta;
    }
    for i in (0..n - 1).rev() {
        rhs[i] -= rhs[i + 1] * c[i];
    }
}

/// Knot derivatives of the natural spline (P″ = 0 at both ends).
pub(crate) fn natural_derivatives(p: &[DVec3]) -> Vec<DVec3> {
    let n = p.len();
    let mut sub = vec![1.0; n];
    let mut diag = vec![4.0; n];
    let mut sup = vec![1.0; n];
    diag[0] = 2.0;
    diag[n - 1] = 2.0;
    sub[0] = 0.0;
    sup[n - 1] = 0.0;
    let mut rhs: Vec<DVec3> = (0..n)
        .map(|i| {
            let prev = p[i.saturating_sub(1)];
            let next = p[(i + 1).min(n - 1)];
            (next - prev) * 3.0
        })
        .collect();
    solve_tridiagonal(&sub, &diag, &sup, &mut rhs);
    rhs
}

/// Knot derivatives with the end derivatives given.
fn clamped_derivatives(p: &[DVec3], start: DVec3, end: DVec3) -> Vec<DVec3> {
    let n = p.len();
    let mut sub = vec![1.0; n];
    let mut diag = vec![4.0; n];
    let mut sup = vec![1.0; n];
    diag[0] = 1.0;
    diag[n - 1] = 1.0;
    sub[0] = 0.0;
    sup[0] = 0.0;
    sub[n - 1] = 0.0;
    sup[n - 1] = 0.0;
    let mut rhs: Vec<DVec3> = (0..n)
        .map(|i| {
            if i == 0 {
                start
            } else if i == n - 1 {
                end
            } else {
                (p[i + 1] - p[i - 1]) * 3.0
            }
        })
        .collect();
    solve_tridiagonal(&sub, &diag, &sup, &mut rhs);
    rhs
}

/// Knot derivatives of the periodic spline: the cyclic system
/// D[i−1] + 4 D[i] + D[i+1] = 3 (P[i+1] − P[i−1]) (indices mod n, n ≥ 3),
/// solved by Sherman–Morrison on a tridiagonal system.
pub(crate) fn periodic_derivatives(p: &[DVec3]) -> Vec<DVec3> {
    let n = p.len();
    let rhs: Vec<DVec3> = (0..n)
        .map(|i| (p[(i + 1) % n] - p[(i + n - 1) % n]) * 3.0)
        .collect();
    // A = T + u vᵀ with the corner entries (both 1) moved into u vᵀ.
    let (alpha, beta) = (1.0, 1.0);
    let gamma = -4.0;
    let sub = vec![1.0; n];
    let sup = vec![1.0; n];
    let mut diag = vec![4.0; n];
    diag[0] -= gamma;
    diag[n - 1] -= alpha * beta / gamma;
    let mut x = rhs;
    solve_tridiagonal(&sub, &diag, &sup, &mut x);
    let mut z = vec![DVec3::ZERO; n];
    z[0] = DVec3::splat(gamma);
    z[n - 1] = DVec3::splat(beta);
    solve_tridiagonal(&sub, &diag, &sup, &mut z);
    // z is the same for every coordinate; use its x lane.
    let denom = 1.0 + z[0].x + alpha * z[n - 1].x / gamma;
    let factor = (x[0] + x[n - 1] * (alpha / gamma)) / denom;
    for i in 0..n {
        x[i] -= factor * z[i].x;
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    fn points() -> Vec<DVec3> {
        [
            (0.0, 0.0),
            (3.0, 4.5),
            (4.0, -1.0),
            (9.0, 2.0),
            (11.5, 7.0),
            (13.0, 0.5),
        ]
        .iter()
        .map(|&(x, y)| DVec3::new(x, y, 0.5 * x - y))
        .collect()
    }

    /// f64 Hermite segment through knots with derivatives `d`.
    fn segment(p: &[DVec3], d: &[DVec3], i: usize, j: usize) -> CubicBezier<DVec3> {
        CubicBezier::new(p[i], p[i] + d[i] / 3.0, p[j] - d[j] / 3.0, p[j])
    }

    /// In f64 (before rounding control points to f32) the solved knot
    /// derivatives make the spline C2 to 1e-9, natural ends have P″ = 0,
    /// and the periodic one is C2 across the seam.
    #[test]
    fn solves_are_c2_in_f64() {
        let p = points();
        let n = p.len();
        let check = |segs: &[CubicBezier<DVec3>], closed: bool| {
            let joints = if closed { segs.len() } else { segs.len() - 1 };
            for k in 0..joints {
                let (a, b) = (&segs[k], &segs[(k + 1) % segs.len()]);
                assert!((a.derivative(1.0) - b.derivative(0.0)).length() < 1e-9);
                assert!(
                    (a.second_derivative(1.0) - b.second_derivative(0.0)).length() < 1e-9,
                    "joint {k}"
                );
            }
        };
        let d = natural_derivatives(&p);
        let segs: Vec<_> = (0..n - 1).map(|i| segment(&p, &d, i, i + 1)).collect();
        check(&segs, false);
        assert!(segs[0].second_derivative(0.0).length() < 1e-9);
        assert!(segs[n - 2].second_derivative(1.0).length() < 1e-9);

        let (start, end) = (DVec3::new(1.0, 2.0, 0.0), DVec3::new(0.0, -3.0, 1.0));
        let d = clamped_derivatives(&p, start, end);
        let segs: Vec<_> = (0..n - 1).map(|i| segment(&p, &d, i, i + 1)).collect();
        check(&segs, false);
        assert!((segs[0].derivative(0.0) - start).length() < 1e-12);
        assert!((segs[n - 2].derivative(1.0) - end).length() < 1e-12);

        let d = periodic_derivatives(&p);
        let segs: Vec<_> = (0..n).map(|i| segment(&p, &d, i, (i + 1) % n)).collect();
        check(&segs, true);
    }
}
