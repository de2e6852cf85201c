//! [`QuadSurface`]: a flat parallelogram (usually a rectangle).

use glam::{Vec2, Vec3};

use super::shape::{LocalPoint, ShapeCommon, all_finite, in_unit_square};
use super::tessellation::{TriangleMesh, grid};
use super::{Ray, ShapeError, SurfaceHit, SurfacePoint, SurfaceRaycaster};

/// A flat panel: `P(u, v) = origin + u · u_edge + v · v_edge` for UV in
/// `[0,1]²`. `origin` is the UV (0,0) corner (top-left as seen from the front),
/// `u_edge` runs to the top-right corner and `v_edge` to the bottom-left one;
/// all in world units (before the optional [`with_transform`](Self::with_transform)).
///
/// The front side is the one `v_edge × u_edge` points to: seen from there, u
/// runs right and v runs down. The edges need not be orthogonal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QuadSurface {
    origin: Vec3,
    u_edge: Vec3,
    v_edge: Vec3,
    /// Unnormalised front normal `v_edge × u_edge`.
    n: Vec3,
    /// Inverse Gram matrix of (u_edge, v_edge) for projecting onto the frame.
    inv_gram: [f32; 3],
    common: ShapeCommon,
}

super::shape::placement_builders!(QuadSurface, "the quad");

impl QuadSurface {
    /// A quad from its UV (0,0) corner and two edge vectors (world units).
    ///
    /// Errors: [`ShapeError::NonFinite`]; [`ShapeError::Degenerate`] when the
    /// edges are zero or parallel.
    pub fn new(origin: Vec3, u_edge: Vec3, v_edge: Vec3) -> Result<Self, ShapeError> {
        if !(origin.is_finite() && u_edge.is_finite() && v_edge.is_finite()) {
            return Err(ShapeError::NonFinite);
        }
        let n = v_edge.cross(u_edge);
        let (a, b, c) = (u_edge.dot(u_edge), u_edge.dot(v_edge), v_edge.dot(v_edge));
        let det = a * c - b * b;
        if !(n.length() > 1e-6 * u_edge.length() * v_edge.length())
            || !(det > 0.0)
            || !det.is_finite()
        {
            return Err(ShapeError::Degenerate);
        }
        Ok(Self {
            origin,
            u_edge,
            v_edge,
            n,
            inv_gram: [c / det, -b / det, a / det],
            common: ShapeCommon::default(),
        })
    }

    /// A `width × height` rectangle (world units) centred on `center`, with
    /// `right` the direction of +u and `up` the direction of −v (both are
    /// normalised; `up` is made orthogonal to `right`). The front faces
    /// `right × up`.
    ///
    /// Errors as for [`new`](Self::new), plus [`ShapeError::Degenerate`] for
    /// non-positive sizes.
    pub fn from_center(
        center: Vec3,
        right: Vec3,
        up: Vec3,
        width: f32,
        height: f32,
    ) -> Result<Self, ShapeError> {
        if !(all_finite(&[width, height])
            && center.is_finite()
            && right.is_finite()
            && up.is_finite())
        {
            return Err(ShapeError::NonFinite);
        }
        if !(width > 0.0 && height > 0.0) {
            return Err(ShapeError::Degenerate);
        }
        let r = right.normalize_or_zero();
        let u = (up - r * up.dot(r)).normalize_or_zero();
        let u_edge = r * width;
        let v_edge = -u * height;
        Self::new(center - u_edge * 0.5 - v_edge * 0.5, u_edge, v_edge)
    }

    /// A `segments × segments` grid of the quad (world space), counter-clockwise
    /// from the front. Segments are clamped to `1..=4096`.
    pub fn tessellate(&self, segments: u32) -> TriangleMesh {
        grid(segments, segments, |uv| {
            self.common.place(self.local(uv)).position
        })
    }

    fn local(&self, uv: Vec2) -> LocalPoint {
        LocalPoint {
            position: self.origin + self.u_edge * uv.x + self.v_edge * uv.y,
            normal: self.n,
            uv,
            dpdu: self.u_edge,
            dpdv: self.v_edge,
        }
    }
}

impl SurfaceRaycaster for QuadSurface {
    fn cast(&self, ray: &Ray) -> Option<SurfaceHit> {
        let (o, d) = self.common.local_ray(ray)?;
        let denom = d.dot(self.n);
        if denom == 0.0 || !denom.is_finite() {
            return None;
        }
        let t = (self.origin - o).dot(self.n) / denom;
        let front = denom < 0.0;
        if !self.common.accepts(t, front) {
            return None;
        }
        let q = o + d * t - self.origin;
        let (pu, pv) = (q.dot(self.u_edge), q.dot(self.v_edge));
        let [g00, g01, g11] = self.inv_gram;
        let uv = Vec2::new(g00 * pu + g01 * pv, g01 * pu + g11 * pv);
        if !in_unit_square(uv) {
            return None;
        }
        Some(self.common.hit(self.local(uv), ray, t, front))
    }

    /// The point at `uv`; `None` outside the closed unit square.
    fn locate(&self, uv: Vec2) -> Option<SurfacePoint> {
        in_unit_square(uv).then(|| self.common.place(self.local(uv)))
    }

    /// Exact under any placement: a placed parallelogram is a parallelogram.
    fn project(&self, point: Vec3, max_distance: f32) -> Option<SurfaceHit> {
        if !point.is_finite() || !(max_distance >= 0.0) {
            return None;
        }
        let corner = |uv: Vec2| self.common.place(self.local(uv)).position;
        let o = corner(Vec2::ZERO);
        let (ue, ve) = (corner(Vec2::X) - o, corner(Vec2::Y) - o);
        let uv = nearest_on_parallelogram(point - o, ue, ve);
        let hit = SurfaceHit::projected(self.common.place(self.local(uv)), point);
        hit.answers_within(max_distance).then_some(hit)
    }
}

/// The `(u, v)` in `[0,1]²` minimising `|u·ue + v·ve − r|`: the projection
/// onto the plane when it falls inside, else the nearest point of the four
/// edges (a convex region's nearest point to an outside point is on its
/// boundary).
fn nearest_on_parallelogram(r: Vec3, ue: Vec3, ve: Vec3) -> Vec2 {
    let (a, b, c) = (ue.dot(ue), ue.dot(ve), ve.dot(ve));
    let det = a * c - b * b;
    let (pu, pv) = (r.dot(ue), r.dot(ve));
    if det > 0.0 && det.is_finite() {
        let uv = Vec2::new((c * pu - b * pv) / det, (a * pv - b * pu) / det);
        if in_unit_square(uv) {
            return uv;
        }
    }
    let clamp01 = |x: f32| {
        if x.is_finite() {
            x.clamp(0.0, 1.0)
        } else {
            0.0
        }
    };
    let candidates = [
        Vec2::new(clamp01(pu / a), 0.0),
        Vec2::new(clamp01((r - ve).dot(ue) / a), 1.0),
        Vec2::new(0.0, clamp01(pv / c)),
        Vec2::new(1.0, clamp01((r - ue).dot(ve) / c)),
    ];
    let dist = |uv: Vec2| (ue * uv.x + ve * uv.y - r).length_squared();
    let mut best = candidates[0];
    for &cand in &candidates[1..] {
        if dist(cand) < dist(best) {
            best = cand;
        }
    }
    best
}
