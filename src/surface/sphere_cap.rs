//! [`SphereCapSurface`]: a CRT-style bulged screen.

use glam::{Vec2, Vec3};

use super::shape::{LocalPoint, ShapeCommon, all_finite, in_unit_square, quadratic};
use super::tessellation::{TriangleMesh, grid};
use super::{Ray, ShapeError, SurfaceHit, SurfacePoint, SurfaceRaycaster};

/// A bulged screen: the part of a sphere of `radius` that lies over a
/// `width × height` rectangle, like the glass of an old CRT. World units before
/// the optional [`with_transform`](Self::with_transform).
///
/// Local frame: the screen faces +Z (a viewer on +Z looking down −Z sees it,
/// x right, y up); its apex (centre) is the origin and the sphere's centre is
/// at `(0, 0, −radius)`, so the corners recede towards −Z.
///
/// UV parameterization: **planar projection** — u and v are the point's x
/// and y over the rectangle, as seen from the front:
/// `u = x / width + ½`, `v = ½ − y / height`, and
/// `P(u, v) = (x, y, √(r² − x² − y²) − r)`. So a flat UI texture looks
/// undistorted when viewed head-on, like a CRT image. The normal is the
/// outward sphere normal `(P − centre) / r`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SphereCapSurface {
    width: f32,
    height: f32,
    radius: f32,
    common: ShapeCommon,
}

super::shape::placement_builders!(SphereCapSurface, "the screen");

/// Relative slack of the radius / bulge limits for f32 rounding (8 ulps).
const ROUNDING: f32 = 8.0 * f32::EPSILON;

impl SphereCapSurface {
    /// A cap of `width × height` (world units, measured on the projection
    /// plane) on a sphere of `radius`, which must be at least half the diagonal.
    ///
    /// Errors: [`ShapeError::NonFinite`], [`ShapeError::Degenerate`] (sizes
    /// `<= 0`), [`ShapeError::RadiusTooSmall`].
    pub fn new(width: f32, height: f32, radius: f32) -> Result<Self, ShapeError> {
        if !all_finite(&[width, height, radius]) {
            return Err(ShapeError::NonFinite);
        }
        if !(width > 0.0 && height > 0.0 && radius > 0.0) {
            return Err(ShapeError::Degenerate);
        }
        let half_diag2 = 0.25 * (width * width + height * height);
        // A few ulps of slack: the half diagonal itself (a hemisphere),
        // squared in f32, may come out just below its own square.
        if radius * radius < half_diag2 * (1.0 - ROUNDING) {
            return Err(ShapeError::RadiusTooSmall);
        }
        Ok(Self {
            width,
            height,
            radius,
            common: ShapeCommon::default(),
        })
    }

    /// A cap whose centre stands `bulge` world units in front of its corners
    /// (the sagitta over the half-diagonal); `bulge` must be in
    /// `(0, half diagonal]`.
    ///
    /// Errors as for [`new`](Self::new); a bulge beyond the half diagonal is
    /// [`ShapeError::RadiusTooSmall`].
    pub fn from_bulge(width: f32, height: f32, bulge: f32) -> Result<Self, ShapeError> {
        if !all_finite(&[width, height, bulge]) {
            return Err(ShapeError::NonFinite);
        }
        if !(bulge > 0.0 && width > 0.0 && height > 0.0) {
            return Err(ShapeError::Degenerate);
        }
        let half_diag2 = 0.25 * (width * width + height * height);
        if bulge * bulge > half_diag2 * (1.0 + ROUNDING) {
            return Err(ShapeError::RadiusTooSmall);
        }
        let radius = (half_diag2 + bulge * bulge) / (2.0 * bulge);
        Self::new(width, height, radius)
    }

    /// The sphere radius, world units.
    pub fn radius(&self) -> f32 {
        self.radius
    }

    /// A `segments × segments` grid (uniform in UV), world space,
    /// counter-clockwise from the front. Clamped to `1..=4096`.
    pub fn tessellate(&self, segments: u32) -> TriangleMesh {
        grid(segments, segments, |uv| {
            self.common.place(self.local(uv)).position
        })
    }

    fn local(&self, uv: Vec2) -> LocalPoint {
        let x = (uv.x - 0.5) * self.width;
        let y = (0.5 - uv.y) * self.height;
        let r = self.radius;
        let s = (r * r - x * x - y * y).max(0.0).sqrt();
        // ∂z/∂x = −x/s, ∂z/∂y = −y/s; s > 0 except at a corner of a cap whose
        // radius is exactly the half diagonal, where the frame is vertical.
        let inv_s = if s > 0.0 { 1.0 / s } else { 0.0 };
        LocalPoint {
            position: Vec3::new(x, y, s - r),
            normal: Vec3::new(x, y, s),
            uv,
            dpdu: Vec3::new(1.0, 0.0, -x * inv_s) * self.width,
            dpdv: Vec3::new(0.0, -1.0, y * inv_s) * self.height,
        }
    }
}

impl SurfaceRaycaster for SphereCapSurface {
    fn cast(&self, ray: &Ray) -> Option<SurfaceHit> {
        let (o, d) = self.common.local_ray(ray)?;
        let r = self.radius;
        // |o − c|² − r² with c = (0, 0, −r), expanded so large radii (flat
        // screens) do not cancel catastrophically.
        let a = d.dot(d);
        let b = 2.0 * (o.dot(d) + r * d.z);
        let c = o.dot(o) + 2.0 * r * o.z;
        let (t0, t1) = quadratic(a, b, c)?;
        for t in [t0, t1] {
            let p = o + d * t;
            // Only the front hemisphere carries the cap.
            if !(p.z + r > 0.0) {
                continue;
            }
            let uv = Vec2::new(p.x / self.width + 0.5, 0.5 - p.y / self.height);
            if !in_unit_square(uv) {
                continue;
            }
            let local = self.local(uv);
            let front = d.dot(local.normal) < 0.0;
            if self.common.accepts(t, front) {
                return Some(self.common.hit(local, ray, t, front));
            }
        }
        None
    }

    /// The point at `uv`; `None` outside the closed unit square.
    fn locate(&self, uv: Vec2) -> Option<SurfacePoint> {
        in_unit_square(uv).then(|| self.common.place(self.local(uv)))
    }

    /// Exact under rigid or uniformly scaled placements: the radial
    /// projection when it lands on the cap, else the nearest point of the
    /// four boundary arcs (a linear function on a sphere has no other
    /// extremum, so an outside projection puts the nearest point on the
    /// boundary). Under a non-uniform scale the answer is refined
    /// numerically.
    fn project(&self, point: Vec3, max_distance: f32) -> Option<SurfaceHit> {
        let (w, h, r) = (self.width, self.height, self.radius);
        let nearest = |q: Vec3| {
            let uv_of =
                |p: Vec3| Vec2::new(p.x / w + 0.5, 0.5 - p.y / h).clamp(Vec2::ZERO, Vec2::ONE);
            let c = Vec3::new(0.0, 0.0, -r);
            let d = q - c;
            let len = d.length();
            if !(len > 0.0) {
                return Vec2::splat(0.5);
            }
            let radial = c + d * (r / len);
            if d.z > 0.0 && radial.x.abs() <= 0.5 * w && radial.y.abs() <= 0.5 * h {
                return uv_of(radial);
            }
            // Boundary arcs: the circles where the sphere meets x = ±w/2 and
            // y = ±h/2, limited to the cap.
            let mut best = (f32::INFINITY, Vec2::splat(0.5));
            for (axis, edge, other_half) in [
                (0usize, 0.5 * w, 0.5 * h),
                (0, -0.5 * w, 0.5 * h),
                (1, 0.5 * h, 0.5 * w),
                (1, -0.5 * h, 0.5 * w),
            ] {
                let rho = (r * r - edge * edge).max(0.0).sqrt();
                let limit = if rho > 0.0 {
                    (other_half / rho).min(1.0).asin()
                } else {
                    0.0
                };
                // Angle of q around the circle's centre (0 = towards +z).
                let across = if axis == 0 { q.y } else { q.x };
                let beta = across.atan2(q.z + r).clamp(-limit, limit);
                let (sin, cos) = beta.sin_cos();
                let p = if axis == 0 {
                    Vec3::new(edge, rho * sin, rho * cos - r)
                } else {
                    Vec3::new(rho * sin, edge, rho * cos - r)
                };
                let dist = p.distance_squared(q);
                if dist < best.0 {
                    best = (dist, uv_of(p));
                }
            }
            best.1
        };
        self.common
            .project_shape(point, max_distance, nearest, |uv| self.local(uv))
    }
}
