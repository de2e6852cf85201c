//! One cubic Bezier segment: evaluation and its first and second derivatives.

use glam::DVec3;

use super::point::{BezierPoint, SplinePoint};

/// A cubic Bezier segment with control points `p0..p3`, evaluated for a
/// parameter `x` in `[0, 1]` (the seed paper's eq. 9):
///
/// `P(x) = (1−x)³ P0 + 3(1−x)²x P1 + 3(1−x)x² P2 + x³ P3`
///
/// Its derivatives with respect to `x`, derived from eq. 9:
///
/// - `P′(x) = 3(1−x)²(P1−P0) + 6(1−x)x(P2−P1) + 3x²(P3−P2)`
/// - `P″(x) = 6(1−x)(P2−2P1+P0) + 6x(P3−2P2+P1)`
///
/// The paper's printed eq. 10 carries a stray factor `x` on the `P0` term and
/// a wrong `P2` term, and its eq. 11 has a wrong coefficient on `P1`, so
/// neither is the derivative of eq. 9; the forms above are, and the tests
/// check them against central finite differences.
///
/// Coordinates are whatever the points are in (texels for `Vec2` in texture
/// space, world units for `Vec3`). `x` outside `[0, 1]` extrapolates the
/// polynomial. The `DVec2` / `DVec3` versions evaluate in f64.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CubicBezier<P> {
    /// Start point (`P(0)`).
    pub p0: P,
    /// First control point: `P′(0) = 3(p1 − p0)`.
    pub p1: P,
    /// Second control point: `P′(1) = 3(p3 − p2)`.
    pub p2: P,
    /// End point (`P(1)`).
    pub p3: P,
}

impl<P: BezierPoint> CubicBezier<P> {
    /// A segment from its four control points.
    pub fn new(p0: P, p1: P, p2: P, p3: P) -> Self {
        Self { p0, p1, p2, p3 }
    }

    /// `P(x)` (eq. 9).
    pub fn position(&self, x: P::Scalar) -> P {
        let one = P::Scalar::from(1.0);
        let three = P::Scalar::from(3.0);
        let u = one - x;
        self.p0 * (u * u * u)
            + self.p1 * (three * u * u * x)
            + self.p2 * (three * u * x * x)
            + self.p3 * (x * x * x)
    }

    /// `dP/dx = 3(1−x)²(P1−P0) + 6(1−x)x(P2−P1) + 3x²(P3−P2)`.
    pub fn derivative(&self, x: P::Scalar) -> P {
        let one = P::Scalar::from(1.0);
        let three = P::Scalar::from(3.0);
        let six = P::Scalar::from(6.0);
        let u = one - x;
        (self.p1 - self.p0) * (three * u * u)
            + (self.p2 - self.p1) * (six * u * x)
            + (self.p3 - self.p2) * (three * x * x)
    }

    /// `d²P/dx² = 6(1−x)(P2−2P1+P0) + 6x(P3−2P2+P1)`.
    pub fn second_derivative(&self, x: P::Scalar) -> P {
        let one = P::Scalar::from(1.0);
        let six = P::Scalar::from(6.0);
        let a = self.p2 - self.p1 - (self.p1 - self.p0);
        let b = self.p3 - self.p2 - (self.p2 - self.p1);
        a * (six * (one - x)) + b * (six * x)
    }

    /// `d³P/dx³ = 6(P3 − 3P2 + 3P1 − P0)`, constant over the segment.
    pub fn third_derivative(&self) -> P {
        let six = P::Scalar::from(6.0);
        let a = self.p2 - self.p1 - (self.p1 - self.p0);
        let b = self.p3 - self.p2 - (self.p2 - self.p1);
        (b - a) * six
    }

    /// Splits at `x` (de Casteljau) into the parts over `[0, x]` and
    /// `[x, 1]`, each reparameterised to `[0, 1]`.
    pub fn split(&self, x: P::Scalar) -> (Self, Self) {
        let lerp = |a: P, b: P| a + (b - a) * x;
        let a = lerp(self.p0, self.p1);
        let b = lerp(self.p1, self.p2);
        let c = lerp(self.p2, self.p3);
        let d = lerp(a, b);
        let e = lerp(b, c);
        let m = lerp(d, e);
        (Self::new(self.p0, a, d, m), Self::new(m, e, c, self.p3))
    }
}

impl<P: SplinePoint> CubicBezier<P> {
    /// The same segment in f64 3D space (2D gets `z = 0`): exact, since
    /// every f32 is an f64.
    pub fn to_dvec3(&self) -> CubicBezier<DVec3> {
        CubicBezier::new(
            self.p0.to_dvec3(),
            self.p1.to_dvec3(),
            self.p2.to_dvec3(),
            self.p3.to_dvec3(),
        )
    }

    /// Whether all four control points are finite.
    pub fn is_finite(&self) -> bool {
        self.p0.is_finite_point()
            && self.p1.is_finite_point()
            && self.p2.is_finite_point()
            && self.p3.is_finite_point()
    }
}

impl CubicBezier<DVec3> {
    /// Component-wise bounds of the control points, which contain the whole
    /// segment (convex hull property).
    pub(crate) fn control_bounds(&self) -> (DVec3, DVec3) {
        let lo = self.p0.min(self.p1).min(self.p2.min(self.p3));
        let hi = self.p0.max(self.p1).max(self.p2.max(self.p3));
        (lo, hi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{DVec2, Vec2};

    fn sample() -> CubicBezier<DVec2> {
        CubicBezier::new(
            DVec2::new(0.3, -1.0),
            DVec2::new(2.0, 4.5),
            DVec2::new(-3.0, 2.0),
            DVec2::new(5.0, 0.25),
        )
    }

    #[test]
    fn f64_derivatives_match_central_differences() {
        let b = sample();
        let h = 1e-5;
        for i in 0..=20 {
            let x = i as f64 / 20.0;
            let fd1 = (b.position(x + h) - b.position(x - h)) / (2.0 * h);
            let d1 = b.derivative(x);
            assert!((fd1 - d1).length() <= 1e-7 * d1.length().max(1.0), "x={x}");
            let fd2 = (b.derivative(x + h) - b.derivative(x - h)) / (2.0 * h);
            let d2 = b.second_derivative(x);
            assert!((fd2 - d2).length() <= 1e-7 * d2.length().max(1.0), "x={x}");
            let fd3 = (b.second_derivative(x + h) - b.second_derivative(x - h)) / (2.0 * h);
            assert!((fd3 - b.third_derivative()).length() <= 1e-6 * fd3.length().max(1.0));
        }
    }

    #[test]
    fn split_halves_trace_the_same_curve() {
        let b = CubicBezier::new(
            Vec2::new(0.0, 0.0),
            Vec2::new(1.0, 3.0),
            Vec2::new(4.0, 3.0),
            Vec2::new(5.0, 0.0),
        );
        let (l, r) = b.split(0.25);
        for i in 0..=10 {
            let u = i as f32 / 10.0;
            assert!((l.position(u) - b.position(0.25 * u)).length() < 1e-5);
            assert!((r.position(u) - b.position(0.25 + 0.75 * u)).length() < 1e-5);
        }
    }
}
