//! What the analytic surfaces share: placement, sidedness, max distance, and
//! turning a local-space surface point into a world-space one.

use glam::{Mat4, Vec2, Vec3};

use super::placement::{self, Placement};
use super::{Ray, ShapeError, SurfaceHit, SurfacePoint};

/// A local-space point with its frame, before placement.
pub(crate) struct LocalPoint {
    pub(crate) position: Vec3,
    /// Front normal, local space (any length).
    pub(crate) normal: Vec3,
    pub(crate) uv: Vec2,
    pub(crate) dpdu: Vec3,
    pub(crate) dpdv: Vec3,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ShapeCommon {
    placement: Option<Placement>,
    pub(crate) two_sided: bool,
    max_distance: f32,
}

impl Default for ShapeCommon {
    fn default() -> Self {
        ShapeCommon {
            placement: None,
            two_sided: true,
            max_distance: f32::INFINITY,
        }
    }
}

impl ShapeCommon {
    pub(crate) fn set_transform(&mut self, model: Mat4) -> Result<(), ShapeError> {
        self.placement = if model == Mat4::IDENTITY {
            None
        } else {
            Some(Placement::new(model).ok_or(ShapeError::InvalidTransform)?)
        };
        Ok(())
    }

    pub(crate) fn transform(&self) -> Mat4 {
        self.placement.map_or(Mat4::IDENTITY, |p| p.model())
    }

    pub(crate) fn set_max_distance(&mut self, d: f32) -> Result<(), ShapeError> {
        if !(d >= 0.0) {
            return Err(ShapeError::NonFinite);
        }
        self.max_distance = d;
        Ok(())
    }

    /// Local-space origin and *unnormalised* direction: a local ray parameter
    /// is the world distance.
    pub(crate) fn local_ray(&self, ray: &Ray) -> Option<(Vec3, Vec3)> {
        if !ray.is_valid() {
            return None;
        }
        let (o, d) = placement::ray_to_local(self.placement.as_ref(), ray);
        (o.is_finite() && d.is_finite() && d != Vec3::ZERO).then_some((o, d))
    }

    /// Whether a candidate at world distance `t` meeting the side `front` counts.
    pub(crate) fn accepts(&self, t: f32, front: bool) -> bool {
        t >= 0.0 && t <= self.max_distance && (self.two_sided || front)
    }

    pub(crate) fn place(&self, p: LocalPoint) -> SurfacePoint {
        let pl = self.placement.as_ref();
        SurfacePoint {
            position: placement::point_to_world(pl, p.position),
            normal: placement::normal_to_world(pl, p.normal),
            uv: p.uv,
            dpdu: placement::vector_to_world(pl, p.dpdu),
            dpdv: placement::vector_to_world(pl, p.dpdv),
            triangle: None,
            barycentric: Vec3::ZERO,
        }
    }

    pub(crate) fn hit(&self, p: LocalPoint, ray: &Ray, t: f32, front: bool) -> SurfaceHit {
        let mut hit = SurfaceHit::from_point(self.place(p), ray, t);
        hit.front_face = front;
        hit
    }
}

/// Both roots of `a t² + b t + c = 0` in ascending order, computed the
/// numerically stable way; `None` without real roots.
pub(crate) fn quadratic(a: f32, b: f32, c: f32) -> Option<(f32, f32)> {
    if a == 0.0 || !a.is_finite() {
        return None;
    }
    let disc = b * b - 4.0 * a * c;
    if !(disc >= 0.0) {
        return None;
    }
    let q = -0.5 * (b + b.signum() * disc.sqrt());
    let (t0, t1) = if q == 0.0 {
        // b == 0 and c == 0: a double root at 0.
        (0.0, 0.0)
    } else {
        (q / a, c / q)
    };
    Some((t0.min(t1), t0.max(t1)))
}

/// True when every value is finite.
pub(crate) fn all_finite(values: &[f32]) -> bool {
    values.iter().all(|v| v.is_finite())
}

/// True when `uv` lies in the closed unit square.
pub(crate) fn in_unit_square(uv: Vec2) -> bool {
    uv.x >= 0.0 && uv.x <= 1.0 && uv.y >= 0.0 && uv.y <= 1.0
}
