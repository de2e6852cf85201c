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
        Self {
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

impl ShapeCommon {
    /// The world-space query point in local space, and whether local
    /// distances are world distances up to one common factor (no placement,
    /// or a rotation with uniform scale and a translation), so the nearest
    /// local point is the nearest world point.
    pub(crate) fn local_query(&self, point: Vec3) -> Option<(Vec3, bool)> {
        let (q, similar) = match &self.placement {
            None => (point, true),
            Some(p) => {
                let l = p.linear();
                let cols = [l.x_axis, l.y_axis, l.z_axis];
                let s = cols[0].length();
                let uniform = cols.iter().all(|c| (c.length() - s).abs() <= 1e-5 * s)
                    && cols[0].dot(cols[1]).abs() <= 1e-5 * s * s
                    && cols[0].dot(cols[2]).abs() <= 1e-5 * s * s
                    && cols[1].dot(cols[2]).abs() <= 1e-5 * s * s;
                (p.point_to_local(point), uniform)
            }
        };
        q.is_finite().then_some((q, similar))
    }

    /// The answer of `project` for a shape whose local nearest point to a
    /// local query is `nearest_local(q) -> uv`, and whose points are
    /// `local(uv)`. Under a placement that is not a similarity, the local
    /// answer is refined in world units by projected Newton steps over
    /// the UV square (also started from a 5 × 5 grid of UVs, keeping the
    /// nearest), since a non-uniform scale changes which point is nearest.
    pub(crate) fn project_shape(
        &self,
        point: Vec3,
        max_distance: f32,
        nearest_local: impl Fn(Vec3) -> Vec2,
        local: impl Fn(Vec2) -> LocalPoint,
    ) -> Option<SurfaceHit> {
        if !point.is_finite() || !(max_distance >= 0.0) {
            return None;
        }
        let (q, similar) = self.local_query(point)?;
        let mut uv = nearest_local(q);
        if !similar {
            let world = |uv: Vec2| self.place(local(uv));
            let dist = |uv: Vec2| world(uv).position.distance_squared(point);
            let mut best = (dist(uv), uv);
            let seeds = (0..25).map(|k| Vec2::new((k % 5) as f32 / 4.0, (k / 5) as f32 / 4.0));
            for seed in std::iter::once(uv).chain(seeds) {
                let refined = gauss_newton(seed, point, &world);
                let d = dist(refined);
                if d < best.0 {
                    best = (d, refined);
                }
            }
            uv = best.1;
        }
        let hit = SurfaceHit::projected(self.place(local(uv)), point);
        hit.answers_within(max_distance).then_some(hit)
    }
}

/// Projected Newton minimisation of `|world(uv) − q|²` over the UV square
/// from `uv`, with step halving; at most 64 steps. The Hessian's curvature
/// term (`(P − q) · ∂²P`) comes from central differences of the frame:
/// without it (Gauss–Newton) points farther away than the surface's radius
/// of curvature converge slowly or not at all. Where the Hessian is not
/// positive definite the Gauss–Newton step is taken instead.
fn gauss_newton(mut uv: Vec2, q: Vec3, world: &dyn Fn(Vec2) -> SurfacePoint) -> Vec2 {
    const H: f32 = 1e-3;
    let mut here = world(uv);
    let mut d = here.position.distance_squared(q);
    for _ in 0..64 {
        let r = here.position - q;
        let (mut a, mut b, mut c) = (
            here.dpdu.dot(here.dpdu),
            here.dpdu.dot(here.dpdv),
            here.dpdv.dot(here.dpdv),
        );
        let (gu, gv) = (r.dot(here.dpdu), r.dot(here.dpdv));
        // Second derivatives by central differences inside the square.
        let (u0, u1) = ((uv.x - H).max(0.0), (uv.x + H).min(1.0));
        let (v0, v1) = ((uv.y - H).max(0.0), (uv.y + H).min(1.0));
        if u1 > u0 && v1 > v0 {
            let (pu0, pu1) = (world(Vec2::new(u0, uv.y)), world(Vec2::new(u1, uv.y)));
            let (pv0, pv1) = (world(Vec2::new(uv.x, v0)), world(Vec2::new(uv.x, v1)));
            let puu = (pu1.dpdu - pu0.dpdu) / (u1 - u0);
            let puv = (pv1.dpdu - pv0.dpdu) / (v1 - v0);
            let pvv = (pv1.dpdv - pv0.dpdv) / (v1 - v0);
            let (na, nb, nc) = (a + r.dot(puu), b + r.dot(puv), c + r.dot(pvv));
            if na > 0.0 && na * nc - nb * nb > 0.0 {
                (a, b, c) = (na, nb, nc);
            }
        }
        // A coordinate held at a bound of the square by a gradient pushing
        // outwards stays there; the step minimises along the other.
        let held = |x: f32, g: f32| (x <= 0.0 && g > 0.0) || (x >= 1.0 && g < 0.0);
        let (hold_u, hold_v) = (held(uv.x, gu), held(uv.y, gv));
        let det = a * c - b * b;
        let mut step = match (hold_u, hold_v) {
            (true, true) => break,
            (true, false) if c > 0.0 => Vec2::new(0.0, -gv / c),
            (false, true) if a > 0.0 => Vec2::new(-gu / a, 0.0),
            (false, false) if det > 0.0 && det.is_finite() => {
                Vec2::new(-(c * gu - b * gv) / det, -(a * gv - b * gu) / det)
            }
            _ => break,
        };
        if !step.is_finite() {
            break;
        }
        let mut improved = false;
        for _ in 0..12 {
            let next = (uv + step).clamp(Vec2::ZERO, Vec2::ONE);
            let p = world(next);
            let dn = p.position.distance_squared(q);
            // Near the minimum f32 cannot see the distance fall any more;
            // a step that keeps it (to rounding) still moves towards the
            // foot point, where the gradient vanishes.
            if dn <= d * (1.0 + 1e-6) {
                (uv, here, d, improved) = (next, p, dn.min(d), true);
                break;
            }
            step *= 0.5;
        }
        if !improved || step.length() < 1e-7 {
            break;
        }
    }
    uv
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

/// The placement builders every analytic shape has, written once over its
/// `common: ShapeCommon` field: `with_transform`, `with_hit_faces`,
/// `with_max_distance` and `transform`. `$what` names the shape in the docs.
macro_rules! placement_builders {
    ($ty:ident, $what:literal) => {
        impl $ty {
            #[doc = concat!("Places ", $what, " with `model` (local → world). Errors:")]
            /// [`ShapeError::InvalidTransform`](crate::surface::ShapeError::InvalidTransform).
            pub fn with_transform(
                mut self,
                model: $crate::glam::Mat4,
            ) -> Result<Self, $crate::surface::ShapeError> {
                self.common.set_transform(model)?;
                Ok(self)
            }

            /// Which sides rays hit: [`HitFaces::Both`](crate::surface::HitFaces::Both)
            /// (the default) or the front side only.
            pub fn with_hit_faces(mut self, faces: $crate::surface::HitFaces) -> Self {
                self.common.two_sided = faces.two_sided();
                self
            }

            /// Ignore hits farther than `max_distance` world units. Errors:
            /// [`ShapeError::NonFinite`](crate::surface::ShapeError::NonFinite) for NaN or
            /// negative values.
            pub fn with_max_distance(
                mut self,
                max_distance: f32,
            ) -> Result<Self, $crate::surface::ShapeError> {
                self.common.set_max_distance(max_distance)?;
                Ok(self)
            }

            /// The placement matrix (local → world).
            pub fn transform(&self) -> $crate::glam::Mat4 {
                self.common.transform()
            }
        }
    };
}

pub(crate) use placement_builders;
