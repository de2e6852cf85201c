//! Turning a host physics engine's triangle hit into a [`SurfaceHit`],
//! without our BVH (Rapier, PhysX, Jolt report a triangle index and either
//! barycentrics or a hit point).

use glam::Vec3;

use super::MeshSurface;
use crate::surface::{Ray, SurfaceHit, SurfacePoint, triangle_barycentric};

impl MeshSurface {
    /// The surface point at `barycentric` weights (of the triangle's vertices
    /// in index-buffer order) of `triangle` (index into the index buffer / 3).
    /// Weights are renormalised to sum to 1.
    ///
    /// `None` for an out-of-range or degenerate triangle, or non-finite /
    /// zero-sum weights.
    pub fn point_from_triangle(&self, triangle: u32, barycentric: Vec3) -> Option<SurfacePoint> {
        let sum = barycentric.element_sum();
        if !barycentric.is_finite() || sum == 0.0 || !sum.is_finite() {
            return None;
        }
        self.point_at(triangle, barycentric / sum)
    }

    /// A full hit from a physics engine's triangle index and barycentrics,
    /// reached along the world-space `ray`: `distance` is the world distance
    /// from the ray origin to the point along the ray, `front_face` follows the
    /// triangle's winding.
    ///
    /// `None` as for [`point_from_triangle`](Self::point_from_triangle), for
    /// an invalid ray, or for a point behind the ray's origin.
    pub fn hit_from_triangle(
        &self,
        triangle: u32,
        barycentric: Vec3,
        ray: &Ray,
    ) -> Option<SurfaceHit> {
        if !ray.is_valid() {
            return None;
        }
        let point = self.point_from_triangle(triangle, barycentric)?;
        let distance = (point.position - ray.origin()).dot(ray.direction());
        // Behind the ray's origin is no hit along it (the engine's answer
        // and the ray disagree); rounding at the origin itself is 0.
        let slack =
            1e-5 * (1.0 + point.position.abs().max_element() + ray.origin().abs().max_element());
        if distance.is_nan() || distance < -slack {
            return None;
        }
        let mut hit = SurfaceHit::from_point(point, ray, distance.max(0.0));
        hit.front_face = self.faces_front(triangle, ray.direction())?;
        Some(hit)
    }

    /// Like [`hit_from_triangle`](Self::hit_from_triangle), for engines that
    /// report the world-space hit point instead of barycentrics. The point is
    /// projected onto the triangle's plane; barycentrics outside `[0,1]` (a
    /// point beyond the triangle) are kept, so the result extrapolates.
    pub fn hit_from_triangle_point(
        &self,
        triangle: u32,
        world_point: Vec3,
        ray: &Ray,
    ) -> Option<SurfaceHit> {
        let [a, b, c] = self.corners(triangle)?;
        let p = match &self.placement {
            Some(pl) => pl.point_to_local(world_point),
            None => world_point,
        };
        let bary = triangle_barycentric([a, b, c], p)?;
        self.hit_from_triangle(triangle, bary, ray)
    }
}
