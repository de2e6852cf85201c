//! The point types a spline can be built from: [`glam::Vec2`] (texture space,
//! texels) and [`glam::Vec3`] (world space), plus their f64 twins for the
//! high-precision Bezier evaluation path.

use std::fmt::Debug;
use std::ops::{Add, Mul, Sub};

use glam::{DVec2, DVec3, Vec2, Vec3};

/// A vector a [`CubicBezier`](super::CubicBezier) can be evaluated over:
/// anything with addition, subtraction and scaling by its scalar type.
///
/// Implemented for `Vec2`, `Vec3` (scalar `f32`) and `DVec2`, `DVec3`
/// (scalar `f64`).
pub trait BezierPoint:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Self::Scalar, Output = Self>
{
    /// The scalar of the vector space (`f32` or `f64`); Bezier parameters use it too.
    type Scalar: Copy
        + From<f32>
        + Add<Output = Self::Scalar>
        + Sub<Output = Self::Scalar>
        + Mul<Output = Self::Scalar>;
}

impl BezierPoint for Vec2 {
    type Scalar = f32;
}
impl BezierPoint for Vec3 {
    type Scalar = f32;
}
impl BezierPoint for DVec2 {
    type Scalar = f64;
}
impl BezierPoint for DVec3 {
    type Scalar = f64;
}

/// A point type a [`Spline`](super::Spline) is built from: `Vec2` for curves
/// in texture space (texels, y down) and `Vec3` for curves in the world.
///
/// Splines keep their control points in this f32 type (what callers see) and
/// do their arc-length, nearest-point and frame arithmetic in f64 on the same
/// values embedded in [`DVec3`] (2D points get `z = 0`), so the two never
/// disagree about which curve they describe.
pub trait SplinePoint:
    BezierPoint<Scalar = f32> + Debug + PartialEq + Send + Sync + 'static
{
    /// Number of coordinates (2 or 3).
    const DIM: usize;
    /// The point embedded in f64 3D space (2D points get `z = 0`).
    fn to_dvec3(self) -> DVec3;
    /// The point back from f64 3D space (2D drops `z`); rounds to f32.
    fn from_dvec3(v: DVec3) -> Self;
    /// Whether every coordinate is finite.
    fn is_finite_point(self) -> bool;
}

impl SplinePoint for Vec2 {
    const DIM: usize = 2;
    fn to_dvec3(self) -> DVec3 {
        DVec3::new(self.x as f64, self.y as f64, 0.0)
    }
    #[expect(
        clippy::cast_possible_truncation,
        reason = "rounds to f32, as the trait documents (and as `Vec3`'s `as_vec3` does)"
    )]
    fn from_dvec3(v: DVec3) -> Self {
        Self::new(v.x as f32, v.y as f32)
    }
    fn is_finite_point(self) -> bool {
        self.is_finite()
    }
}

impl SplinePoint for Vec3 {
    const DIM: usize = 3;
    fn to_dvec3(self) -> DVec3 {
        self.as_dvec3()
    }
    fn from_dvec3(v: DVec3) -> Self {
        v.as_vec3()
    }
    fn is_finite_point(self) -> bool {
        self.is_finite()
    }
}
