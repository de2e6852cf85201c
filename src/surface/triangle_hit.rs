//! Complete surface points and hits from one triangle: the helper for a
//! custom [`SurfaceRaycaster`](crate::SurfaceRaycaster) over an engine that
//! reports a triangle and barycentrics (Rapier / parry, PhysX, Jolt, a GPU
//! picking pass).

use glam::{Vec2, Vec3};

use super::{Ray, SurfaceHit, SurfacePoint};

/// Degenerate triangles (repeated or collinear vertices, or non-finite) never
/// hit. "Collinear" means the sine of the angle between the two edges from
/// `a` is below 1e-6: below that, f32 cannot tell the triangle from a line.
pub(crate) fn is_degenerate(a: Vec3, b: Vec3, c: Vec3) -> bool {
    let e1 = b - a;
    let e2 = c - a;
    let cross = e1.cross(e2).length();
    let scale = e1.length() * e2.length();
    !(cross > 1e-6 * scale) || !cross.is_finite() || !scale.is_finite()
}

/// The tangent frame `(dpdu, dpdv)` of a triangle with edges `e1 = b − a`,
/// `e2 = c − a` (any space) and UV edges `d1 = uv_b − uv_a`, `d2 = uv_c − uv_a`:
/// the solution of `e1 = dpdu·d1.x + dpdv·d1.y`, `e2 = dpdu·d2.x + dpdv·d2.y`.
/// Both zero when the UV triangle has no area (the UVs cannot be inverted).
pub(crate) fn uv_frame(e1: Vec3, e2: Vec3, d1: Vec2, d2: Vec2) -> (Vec3, Vec3) {
    let det = d1.perp_dot(d2);
    if det == 0.0 || !det.is_finite() {
        return (Vec3::ZERO, Vec3::ZERO);
    }
    let dpdu = (e1 * d2.y - e2 * d1.y) / det;
    let dpdv = (e2 * d1.x - e1 * d2.x) / det;
    if dpdu.is_finite() && dpdv.is_finite() {
        (dpdu, dpdv)
    } else {
        (Vec3::ZERO, Vec3::ZERO)
    }
}

/// The surface point at `barycentric` weights of the triangle with corners
/// `positions` (world space) carrying `uvs` (UV space): position and UV
/// interpolated, the unit geometric normal `(b − a) × (c − a)` (the front is
/// the side from which the corners run counter-clockwise), and the exact
/// `dpdu` / `dpdv` of the triangle's linear UV map (world units per unit of
/// u / v). Weights are renormalised to sum to 1; weights outside `[0, 1]`
/// extrapolate in the triangle's plane.
///
/// `triangle` is `None` (set it to the host's triangle index if it has one);
/// `barycentric` holds the renormalised weights. Where the UV triangle has no
/// area, `dpdu` and `dpdv` are zero (a panel then derives its drag frame from
/// `locate`, see [`SurfaceRaycaster`](crate::SurfaceRaycaster)).
///
/// `None` for a degenerate triangle (repeated or collinear corners), non-finite
/// input or weights summing to 0.
///
/// ```
/// use diegetic::glam::{Vec2, Vec3};
/// use diegetic::surface::triangle_point;
///
/// let corners = [Vec3::ZERO, Vec3::new(2.0, 0.0, 0.0), Vec3::new(0.0, -2.0, 0.0)];
/// let uvs = [Vec2::ZERO, Vec2::X, Vec2::Y];
/// let p = triangle_point(corners, uvs, Vec3::new(0.5, 0.25, 0.25)).expect("valid");
/// assert_eq!(p.uv, Vec2::new(0.25, 0.25));
/// assert_eq!(p.dpdu, Vec3::new(2.0, 0.0, 0.0)); // 2 world units per unit of u
/// assert_eq!(p.normal, Vec3::new(0.0, 0.0, -1.0));
/// ```
pub fn triangle_point(
    positions: [Vec3; 3],
    uvs: [Vec2; 3],
    barycentric: Vec3,
) -> Option<SurfacePoint> {
    let [a, b, c] = positions;
    let sum = barycentric.element_sum();
    let finite = a.is_finite()
        && b.is_finite()
        && c.is_finite()
        && uvs.iter().all(|t| t.is_finite())
        && barycentric.is_finite();
    if !finite || sum == 0.0 || !sum.is_finite() || is_degenerate(a, b, c) {
        return None;
    }
    let w = barycentric / sum;
    let [ta, tb, tc] = uvs;
    let (e1, e2) = (b - a, c - a);
    let (dpdu, dpdv) = uv_frame(e1, e2, tb - ta, tc - ta);
    let point = SurfacePoint {
        position: a * w.x + b * w.y + c * w.z,
        normal: e1.cross(e2).normalize_or_zero(),
        uv: ta * w.x + tb * w.y + tc * w.z,
        dpdu,
        dpdv,
        triangle: None,
        barycentric: w,
    };
    (point.position.is_finite() && point.uv.is_finite() && point.normal != Vec3::ZERO)
        .then_some(point)
}

/// A complete [`SurfaceHit`] of `ray` at `barycentric` weights of a triangle,
/// for a custom [`SurfaceRaycaster::cast`](crate::SurfaceRaycaster::cast):
/// everything [`triangle_point`] fills, plus `distance` (world units along
/// the ray's unit direction, measured to the interpolated point, so it does
/// not depend on the engine's own distance units) and `front_face` (the ray
/// travels against the geometric normal).
///
/// `None` as for [`triangle_point`], for an invalid ray, or when the point
/// lies behind the ray's origin.
///
/// ```
/// use diegetic::glam::{Vec2, Vec3};
/// use diegetic::surface::triangle_hit;
/// use diegetic::Ray;
///
/// // The engine reported this triangle, hit at barycentrics (0.5, 0.25, 0.25).
/// let corners = [Vec3::ZERO, Vec3::new(0.0, -2.0, 0.0), Vec3::new(2.0, 0.0, 0.0)];
/// let uvs = [Vec2::ZERO, Vec2::Y, Vec2::X];
/// let ray = Ray::new(Vec3::new(0.5, -0.5, 3.0), Vec3::new(0.0, 0.0, -10.0));
/// let hit = triangle_hit(corners, uvs, Vec3::new(0.5, 0.25, 0.25), &ray).expect("hit");
/// assert_eq!(hit.distance, 3.0);
/// assert!(hit.front_face);
/// assert_eq!(hit.uv, Vec2::new(0.25, 0.25));
/// ```
pub fn triangle_hit(
    positions: [Vec3; 3],
    uvs: [Vec2; 3],
    barycentric: Vec3,
    ray: &Ray,
) -> Option<SurfaceHit> {
    if !ray.is_valid() {
        return None;
    }
    let point = triangle_point(positions, uvs, barycentric)?;
    let distance = (point.position - ray.origin()).dot(ray.direction());
    if !(distance >= 0.0) || !distance.is_finite() {
        return None;
    }
    Some(SurfaceHit::from_point(point, ray, distance))
}

/// The barycentric weights (of `positions` in order, summing to 1) of
/// `point` projected onto the triangle's plane, for engines that report a hit
/// point instead of barycentrics; feed them to [`triangle_hit`]. Weights
/// outside `[0, 1]` (a point beyond the triangle) are kept, so the result
/// extrapolates. All in one space (world space for a hit).
///
/// `None` for a degenerate triangle or non-finite input.
pub fn triangle_barycentric(positions: [Vec3; 3], point: Vec3) -> Option<Vec3> {
    let [a, b, c] = positions;
    // The projection onto the plane, through the normal: the Gram-matrix form
    // (d11·d22 − d12²) cancels catastrophically in f32 on thin triangles.
    let (e1, e2, ep) = (b - a, c - a, point - a);
    let n = e1.cross(e2);
    let det = n.dot(n);
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let u = ep.cross(e2).dot(n) / det;
    let v = e1.cross(ep).dot(n) / det;
    let w = Vec3::new(1.0 - u - v, u, v);
    w.is_finite().then_some(w)
}
