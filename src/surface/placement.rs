//! A model transform with the derived matrices a ray caster needs.

use glam::{Mat3, Mat4, Vec2, Vec3};

use super::{Ray, SurfaceHit, SurfacePoint, SurfaceRaycaster};

/// Local (mesh / shape) space ↔ world space. Rays go in with their direction
/// transformed but *not* renormalised, so the ray parameter of a local hit is
/// the world distance along the world ray's unit direction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Placement {
    model: Mat4,
    inverse: Mat4,
    /// Linear part of `model`, for tangent vectors.
    linear: Mat3,
    /// Inverse transpose of `linear`, for normals (correct under non-uniform scale).
    normal: Mat3,
}

impl Placement {
    /// `None` when `model` has non-finite entries or is (numerically) singular.
    pub(crate) fn new(model: Mat4) -> Option<Self> {
        if !model.is_finite() {
            return None;
        }
        let linear = Mat3::from_mat4(model);
        let det = linear.determinant();
        if det == 0.0 || !det.is_finite() {
            return None;
        }
        let inverse = model.inverse();
        let normal = linear.inverse().transpose();
        if !inverse.is_finite() || !normal.is_finite() {
            return None;
        }
        Some(Self {
            model,
            inverse,
            linear,
            normal,
        })
    }

    /// The ray in local space: origin and *unnormalised* direction.
    pub(crate) fn ray_to_local(&self, ray: &Ray) -> (Vec3, Vec3) {
        (
            self.inverse.transform_point3(ray.origin()),
            self.inverse.transform_vector3(ray.direction()),
        )
    }

    pub(crate) fn point_to_world(&self, p: Vec3) -> Vec3 {
        self.model.transform_point3(p)
    }

    pub(crate) fn point_to_local(&self, p: Vec3) -> Vec3 {
        self.inverse.transform_point3(p)
    }

    pub(crate) fn vector_to_world(&self, v: Vec3) -> Vec3 {
        self.linear * v
    }

    /// Transforms and renormalises a normal; zero stays zero.
    pub(crate) fn normal_to_world(&self, n: Vec3) -> Vec3 {
        (self.normal * n).normalize_or_zero()
    }
}

/// An optional placement: `None` is the identity and skips the matrix work.
pub(crate) fn ray_to_local(placement: Option<&Placement>, ray: &Ray) -> (Vec3, Vec3) {
    match placement {
        Some(p) => p.ray_to_local(ray),
        None => (ray.origin(), ray.direction()),
    }
}

pub(crate) fn point_to_world(placement: Option<&Placement>, p: Vec3) -> Vec3 {
    placement.map_or(p, |pl| pl.point_to_world(p))
}

pub(crate) fn vector_to_world(placement: Option<&Placement>, v: Vec3) -> Vec3 {
    placement.map_or(v, |pl| pl.vector_to_world(v))
}

pub(crate) fn normal_to_world(placement: Option<&Placement>, n: Vec3) -> Vec3 {
    placement.map_or(n.normalize_or_zero(), |pl| pl.normal_to_world(n))
}

impl Placement {
    /// The model matrix (local → world).
    pub(crate) fn model(&self) -> Mat4 {
        self.model
    }

    pub(crate) fn vector_to_local(&self, v: Vec3) -> Vec3 {
        self.inverse.transform_vector3(v)
    }
}

impl Placement {
    /// The linear part of the model matrix (local → world vectors).
    pub(crate) fn linear(&self) -> Mat3 {
        self.linear
    }

    /// Whether the placement is a rotation with uniform scale (orthogonal
    /// columns of equal length, to 1e-5): it keeps nearest points nearest.
    pub(crate) fn is_similarity(&self) -> bool {
        let c = [self.linear.x_axis, self.linear.y_axis, self.linear.z_axis];
        let l = c.map(|v| v.length());
        let scale = l[0];
        l.iter().all(|&x| (x - scale).abs() <= 1e-5 * scale)
            && [(0, 1), (0, 2), (1, 2)]
                .iter()
                .all(|&(i, j)| c[i].dot(c[j]).abs() <= 1e-5 * scale * scale)
    }

    /// A lower bound on how much the placement stretches any vector
    /// (`|linear · v| >= min_stretch · |v|`): the common scale of a rotation
    /// with uniform scale (orthogonal columns of equal length, to 1e-5),
    /// else `1 / |linear⁻¹|_F` (the Frobenius norm bounds the spectral one).
    pub(crate) fn min_stretch(&self) -> f32 {
        let scale = self.linear.x_axis.length();
        if self.is_similarity() {
            // Rounding in the columns: shave the bound so it stays below.
            return scale * (1.0 - 1e-5);
        }
        let inv = self.linear.inverse();
        let f = (inv.x_axis.length_squared()
            + inv.y_axis.length_squared()
            + inv.z_axis.length_squared())
        .sqrt();
        if f > 0.0 && f.is_finite() {
            1.0 / f
        } else {
            0.0
        }
    }

    /// The inverse model matrix (world → local).
    pub(crate) fn inverse(&self) -> Mat4 {
        self.inverse
    }

    /// A local-space surface point in world space.
    pub(crate) fn surface_point_to_world(&self, p: SurfacePoint) -> SurfacePoint {
        SurfacePoint {
            position: self.point_to_world(p.position),
            normal: self.normal_to_world(p.normal),
            dpdu: self.vector_to_world(p.dpdu),
            dpdv: self.vector_to_world(p.dpdv),
            ..p
        }
    }
}

/// The world-space `ray` in local space with a unit direction, and the
/// factor turning local ray parameters into world distances (world =
/// local / factor). `None` for invalid rays and ones the transform takes out
/// of f32 range.
#[inline]
pub(crate) fn unit_local_ray(
    placement: Option<&Placement>,
    ray: &Ray,
) -> Option<(Vec3, Vec3, f32)> {
    if !ray.is_valid() {
        return None;
    }
    let (o, d) = ray_to_local(placement, ray);
    let len = d.length();
    if !o.is_finite() || !(len > 0.0) || !len.is_finite() {
        return None;
    }
    Some((o, d / len, len))
}

/// The hit of the world-space `ray` at the world-space `point`, `distance`
/// world units along it. A hit beyond f32 range (origins near `f32::MAX`
/// under a scaling transform) has no representable distance: a miss.
#[inline]
pub(crate) fn world_hit(
    point: SurfacePoint,
    ray: &Ray,
    distance: f32,
    front_face: bool,
) -> Option<SurfaceHit> {
    if !distance.is_finite() || !point.position.is_finite() {
        return None;
    }
    let mut hit = SurfaceHit::from_point(point, ray, distance);
    hit.front_face = front_face;
    Some(hit)
}

/// Casts the world-space `ray` at `surface` placed in the world by
/// `placement` (`None`: the identity): the ray goes into the surface's space,
/// the hit comes back in world space, distance in world units along the
/// world ray.
pub(crate) fn cast_placed(
    surface: &dyn SurfaceRaycaster,
    placement: Option<&Placement>,
    ray: &Ray,
) -> Option<SurfaceHit> {
    let Some(p) = placement else {
        return surface.cast(ray);
    };
    let (o, d, scale) = unit_local_ray(Some(p), ray)?;
    let local = surface.cast(&Ray::new(o, d))?;
    let point = p.surface_point_to_world(local.point());
    world_hit(point, ray, local.distance / scale, local.front_face)
}

/// [`SurfaceRaycaster::locate`] on a placed surface, in world space.
pub(crate) fn locate_placed(
    surface: &dyn SurfaceRaycaster,
    placement: Option<&Placement>,
    uv: Vec2,
) -> Option<SurfacePoint> {
    let point = surface.locate(uv)?;
    Some(match placement {
        Some(p) => p.surface_point_to_world(point),
        None => point,
    })
}

/// [`SurfaceRaycaster::project`] on a placed surface, in world space: the
/// query goes into the surface's space (with its limit widened by the
/// placement's least stretch), the answer comes back with its world
/// distance. Exact for rigid and uniformly scaled placements. Under a
/// non-uniform scale the surface's own nearest point (in its space) is not
/// the world's: it is refined by casting from the query along the world
/// normal there (exact for a flat surface after one step, a few steps on a
/// curved one), so a fingertip pushing straight in stays on its texel and
/// its depth is the world distance.
pub(crate) fn project_placed(
    surface: &dyn SurfaceRaycaster,
    placement: Option<&Placement>,
    point: Vec3,
    max_distance: f32,
) -> Option<SurfaceHit> {
    let Some(p) = placement else {
        return surface.project(point, max_distance);
    };
    let sigma = p.min_stretch();
    if !(sigma > 0.0) || !(max_distance >= 0.0) {
        return None;
    }
    let local = surface.project(p.point_to_local(point), max_distance / sigma)?;
    let world = p.surface_point_to_world(local.point());
    let mut hit = SurfaceHit::projected(world, point);
    if !p.is_similarity() {
        for _ in 0..REFINE_STEPS {
            let side = (point - hit.position).dot(hit.normal);
            if !(side.abs() > 0.0) {
                break;
            }
            let toward = if side > 0.0 { -hit.normal } else { hit.normal };
            let Some(h) = cast_placed(surface, Some(p), &Ray::new(point, toward)) else {
                break;
            };
            let better = SurfaceHit::projected(h.point(), point);
            // Only ever nearer: a cast that finds another sheet further
            // away ends the refinement.
            if better.distance < hit.distance {
                hit = better;
            } else {
                break;
            }
        }
    }
    hit.answers_within(max_distance).then_some(hit)
}

/// Casts along the normal that refine a projection under a non-uniform
/// placement.
const REFINE_STEPS: usize = 4;
