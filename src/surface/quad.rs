//! [`QuadSurface`]: a flat parallelogram (usually a rectangle).

use glam::{Mat4, Vec2, Vec3};

use super::shape::{LocalPoint, ShapeCommon, all_finite, in_unit_square};
use super::tessellation::{TriangleMesh, grid};
use super::{HitFaces, Ray, ShapeError, SurfaceHit, SurfacePoint, SurfaceRaycaster};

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

impl QuadSurface {
    /// A quad from its UV (0,0) corner and two edge vectors (world units).
    ///
    /// Errors: [`ShapeError::NonFinite`]; [`ShapeError::Degenerate`] when the
    /// edges are zero or parallel.
    pub fn new(origin: Vec3, u_edge: Vec3, v_edge: Vec3) -> Result<QuadSurface, ShapeError> {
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
        Ok(QuadSurface {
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
    ) -> Result<QuadSurface, ShapeError> {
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
        QuadSurface::new(center - u_edge * 0.5 - v_edge * 0.5, u_edge, v_edge)
    }

    /// Places the quad with `model` (local → world). Errors:
    /// [`ShapeError::InvalidTransform`].
    pub fn with_transform(mut self, model: Mat4) -> Result<QuadSurface, ShapeError> {
        self.common.set_transform(model)?;
        Ok(self)
    }

    /// Which sides rays hit: [`HitFaces::Both`] (the default) or the front
    /// side only.
    pub fn with_hit_faces(mut self, faces: HitFaces) -> QuadSurface {
        self.common.two_sided = faces.two_sided();
        self
    }

    /// Ignore hits farther than `max_distance` world units. Errors:
    /// [`ShapeError::NonFinite`] for NaN or negative values.
    pub fn with_max_distance(mut self, max_distance: f32) -> Result<QuadSurface, ShapeError> {
        self.common.set_max_distance(max_distance)?;
        Ok(self)
    }

    /// The placement matrix (local → world).
    pub fn transform(&self) -> Mat4 {
        self.common.transform()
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
}
