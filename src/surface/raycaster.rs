//! The interface every hit-testable surface implements.

use glam::Vec2;

use super::{Ray, SurfaceHit, SurfacePoint};

/// A surface that maps world-space rays to UV coordinates and back.
///
/// Object safe: a panel can hold a `Box<dyn SurfaceRaycaster>`.
pub trait SurfaceRaycaster {
    /// The closest hit of `ray` with the surface, or `None` when it misses,
    /// when the hit is farther than the surface's maximum distance, or when the
    /// ray is invalid (non-finite / zero-length input). Never panics.
    fn cast(&self, ray: &Ray) -> Option<SurfaceHit>;

    /// The point of the surface at `uv` (UV space), with its world-space
    /// position, normal and tangent frame; `None` when no part of the surface
    /// carries that UV. Where several parts do (overlapping or mirrored UVs),
    /// the implementation documents which one it returns.
    fn locate(&self, uv: Vec2) -> Option<SurfacePoint>;
}

impl<T: SurfaceRaycaster + ?Sized> SurfaceRaycaster for &T {
    fn cast(&self, ray: &Ray) -> Option<SurfaceHit> {
        (**self).cast(ray)
    }
    fn locate(&self, uv: Vec2) -> Option<SurfacePoint> {
        (**self).locate(uv)
    }
}

impl<T: SurfaceRaycaster + ?Sized> SurfaceRaycaster for Box<T> {
    fn cast(&self, ray: &Ray) -> Option<SurfaceHit> {
        (**self).cast(ray)
    }
    fn locate(&self, uv: Vec2) -> Option<SurfacePoint> {
        (**self).locate(uv)
    }
}
