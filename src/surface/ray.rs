//! World-space rays.

use glam::Vec3;

/// A half-line in world space: `origin + t * direction` for `t >= 0`, where
/// `direction` is unit length and `t` is a distance in world units.
///
/// [`Ray::new`] accepts any input and never panics: a non-finite origin or a
/// zero-length / non-finite direction makes an *invalid* ray, which every
/// [`SurfaceRaycaster`](crate::SurfaceRaycaster) misses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    origin: Vec3,
    direction: Vec3,
    valid: bool,
}

impl Ray {
    /// A ray from `origin` (world units) towards `dir`. `dir` need not be unit
    /// length; it is normalised here, so hit distances are world units along it.
    pub fn new(origin: Vec3, dir: Vec3) -> Self {
        // Pre-scale by the largest component so huge or subnormal (but
        // non-zero, finite) directions normalise without overflow/underflow.
        let scale = dir.abs().max_element();
        let valid = origin.is_finite() && scale.is_finite() && scale > 0.0;
        let direction = if valid {
            (dir / scale).normalize_or_zero()
        } else {
            Vec3::ZERO
        };
        let valid = valid && direction.is_finite() && direction != Vec3::ZERO;
        Self {
            origin,
            direction: if valid { direction } else { Vec3::ZERO },
            valid,
        }
    }

    /// The start point, world units.
    pub fn origin(&self) -> Vec3 {
        self.origin
    }

    /// The unit direction (world space); `Vec3::ZERO` for an invalid ray.
    pub fn direction(&self) -> Vec3 {
        self.direction
    }

    /// False when the ray was built from non-finite or zero-length input; such
    /// a ray hits nothing.
    pub fn is_valid(&self) -> bool {
        self.valid
    }

    /// The point at distance `t` (world units) along the ray.
    pub fn at(&self, t: f32) -> Vec3 {
        self.origin + self.direction * t
    }
}
