//! What a ray cast or a UV lookup reports about a point on a surface.

use glam::{Vec2, Vec3};

use super::Ray;

/// A point on a surface together with its local frame, in world space.
///
/// Returned by [`SurfaceRaycaster::locate`](crate::SurfaceRaycaster::locate)
/// (UV → 3D) and contained in every [`SurfaceHit`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfacePoint {
    /// Position, world units.
    pub position: Vec3,
    /// Unit surface normal, world space, on the surface's *front* side (the side
    /// from which the UVs read unmirrored: `dpdv × dpdu` points the same way).
    /// Per-vertex normals of a [`MeshSurface`](crate::MeshSurface) are
    /// interpolated when given.
    pub normal: Vec3,
    /// UV coordinate of the point (UV space).
    pub uv: Vec2,
    /// World-space derivative of the position with respect to u: world units
    /// per unit of u. Zero when the surface's UVs are degenerate there.
    pub dpdu: Vec3,
    /// World-space derivative of the position with respect to v: world units
    /// per unit of v. Zero when the surface's UVs are degenerate there.
    pub dpdv: Vec3,
    /// The mesh triangle (index into the index buffer / 3), `None` for analytic
    /// surfaces.
    pub triangle: Option<u32>,
    /// Barycentric weights of the triangle's three vertices (in index-buffer
    /// order), summing to 1. `Vec3::ZERO` for analytic surfaces.
    pub barycentric: Vec3,
}

impl SurfacePoint {
    /// The UV where `ray` crosses this point's tangent plane, extrapolated
    /// linearly with `dpdu`/`dpdv`. This is how a captured pointer keeps moving
    /// past the edge of a surface: the UV may lie outside `[0,1]²`.
    ///
    /// `None` when the ray is invalid, parallel to the plane, the plane lies
    /// behind the ray, or the tangent frame is degenerate.
    pub fn tangent_plane_uv(&self, ray: &Ray) -> Option<Vec2> {
        if !ray.is_valid() {
            return None;
        }
        let n = self.dpdv.cross(self.dpdu);
        let denom = n.dot(ray.direction());
        if denom == 0.0 || !denom.is_finite() {
            return None;
        }
        let t = n.dot(self.position - ray.origin()) / denom;
        if !(t >= 0.0) || !t.is_finite() {
            return None;
        }
        let offset = ray.at(t) - self.position;
        // Solve offset = du * dpdu + dv * dpdv in the least-squares sense (the
        // frame need not be orthogonal).
        let (a, b, c) = (
            self.dpdu.dot(self.dpdu),
            self.dpdu.dot(self.dpdv),
            self.dpdv.dot(self.dpdv),
        );
        let det = a * c - b * b;
        if det == 0.0 || !det.is_finite() {
            return None;
        }
        let (pu, pv) = (offset.dot(self.dpdu), offset.dot(self.dpdv));
        let du = (c * pu - b * pv) / det;
        let dv = (a * pv - b * pu) / det;
        let uv = self.uv + Vec2::new(du, dv);
        uv.is_finite().then_some(uv)
    }
}

/// Where a [`Ray`] hit a surface. Everything is in world space except `uv`.
///
/// What the library reads, for a custom [`SurfaceRaycaster`](crate::SurfaceRaycaster)
/// (the trait's docs have the whole table, `locate` included):
///
/// | field | used for | when missing or wrong |
/// |---|---|---|
/// | `uv` | every pointer feature: click, hover, scroll, dwell, drag | input lands on the wrong widget |
/// | `distance` | the nearest of several panels wins ([`route_pointer_ray`](crate::panel::route_pointer_ray)) | a panel behind takes the pointer |
/// | `position` | drag past the edge: origin of the tangent plane | the drag jumps when the ray leaves the surface |
/// | `dpdu`, `dpdv` | drag past the edge: the tangent plane and its UV scale | left zero (or non-finite): derived from `locate` by finite differences around `uv`; without `locate` either, the move is held ([`Contact::Held`](crate::panel::Contact::Held)) |
/// | `normal`, `front_face` | the host (cursor dots, decals, culling); not read by the library | — |
/// | `triangle`, `barycentric` | the host; not read by the library | — |
///
/// [`triangle_hit`](crate::surface::triangle_hit) fills all of it from a
/// triangle's corners, UVs and barycentrics.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceHit {
    /// Distance from the ray origin to the hit, world units along the ray's
    /// unit direction (`>= 0`).
    pub distance: f32,
    /// Hit position, world units.
    pub position: Vec3,
    /// Unit surface normal, world space, on the surface's front side (see
    /// [`SurfacePoint::normal`]); it is *not* flipped towards the ray — use
    /// `front_face`.
    pub normal: Vec3,
    /// UV coordinate of the hit (UV space).
    pub uv: Vec2,
    /// World-space ∂position/∂u at the hit (world units per unit u).
    pub dpdu: Vec3,
    /// World-space ∂position/∂v at the hit (world units per unit v).
    pub dpdv: Vec3,
    /// True when the ray hit the front side (it travels against `normal`).
    pub front_face: bool,
    /// The mesh triangle that was hit (index into the index buffer / 3);
    /// `None` for analytic surfaces.
    pub triangle: Option<u32>,
    /// Barycentric weights of the hit triangle's vertices (index-buffer order);
    /// `Vec3::ZERO` for analytic surfaces.
    pub barycentric: Vec3,
}

impl SurfaceHit {
    /// The hit as a [`SurfacePoint`] (drops distance and facing).
    pub fn point(&self) -> SurfacePoint {
        SurfacePoint {
            position: self.position,
            normal: self.normal,
            uv: self.uv,
            dpdu: self.dpdu,
            dpdv: self.dpdv,
            triangle: self.triangle,
            barycentric: self.barycentric,
        }
    }

    /// The answer of [`SurfaceRaycaster::project`](crate::SurfaceRaycaster::project)
    /// for the world-space `query` whose nearest surface point is `point`:
    /// `distance` is `|query − position|` (world units) and `front_face`
    /// whether `query` lies on the front side of `point`'s normal (or on
    /// the surface).
    pub fn projected(point: SurfacePoint, query: Vec3) -> Self {
        let offset = query - point.position;
        Self {
            distance: offset.length(),
            position: point.position,
            normal: point.normal,
            uv: point.uv,
            dpdu: point.dpdu,
            dpdv: point.dpdv,
            front_face: offset.dot(point.normal) >= 0.0,
            triangle: point.triangle,
            barycentric: point.barycentric,
        }
    }

    /// Whether this [`projected`](Self::projected) answer may be returned by
    /// `project` with the limit `max_distance`: finite (a query far out in
    /// f32's range can put the distance past it) and within the limit.
    pub(crate) fn answers_within(&self, max_distance: f32) -> bool {
        self.distance.is_finite() && self.distance <= max_distance && self.position.is_finite()
    }

    /// Builds a hit from a surface point reached along `ray` at `distance`.
    pub(crate) fn from_point(point: SurfacePoint, ray: &Ray, distance: f32) -> Self {
        let front_face = ray.direction().dot(point.normal) < 0.0;
        Self {
            distance,
            position: point.position,
            normal: point.normal,
            uv: point.uv,
            dpdu: point.dpdu,
            dpdv: point.dpdv,
            front_face,
            triangle: point.triangle,
            barycentric: point.barycentric,
        }
    }
}
