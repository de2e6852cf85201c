//! [`CylinderSurface`]: a curved panel, part of a cylinder's side.

use std::f32::consts::TAU;

use glam::{Vec2, Vec3};

use super::shape::{LocalPoint, ShapeCommon, all_finite, in_unit_square, quadratic};
use super::tessellation::{TriangleMesh, grid};
use super::{Ray, ShapeError, SurfaceHit, SurfacePoint, SurfaceRaycaster};

/// Which side of the cylinder wall shows the UI.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CylinderFacing {
    /// Seen from the axis (a panel wrapped around the user). The arc is centred
    /// on local −Z: a viewer at the origin looking down −Z sees its middle.
    Inward,
    /// Seen from outside (an advertising column). The arc is centred on local
    /// +Z: a viewer on +Z looking towards the axis sees its middle.
    Outward,
}

/// A curved panel: the part of a cylinder of `radius` around the local Y axis
/// spanning `arc_angle` radians around it and `height` along it (centred on
/// y = 0), all in world units before the optional
/// [`with_transform`](Self::with_transform).
///
/// UV parameterization, as seen from the front side: u runs left → right
/// proportionally to the angle (arc length), v runs top (y = +height/2) →
/// bottom (y = −height/2). So with `φ = (u − ½)·arc_angle`:
/// - Inward: `P = (r sin φ, (½ − v)·h, −r cos φ)`, normal `(−sin φ, 0, cos φ)`;
/// - Outward: `P = (r sin φ, (½ − v)·h, r cos φ)`, normal `(sin φ, 0, cos φ)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CylinderSurface {
    radius: f32,
    arc_angle: f32,
    height: f32,
    facing: CylinderFacing,
    common: ShapeCommon,
}

super::shape::placement_builders!(CylinderSurface, "the panel");

impl CylinderSurface {
    /// A panel of `radius` and `height` (world units) spanning `arc_angle`
    /// radians (`0 < arc_angle <= 2π`).
    ///
    /// Errors: [`ShapeError::NonFinite`], [`ShapeError::Degenerate`] (radius or
    /// height `<= 0`), [`ShapeError::ArcOutOfRange`].
    pub fn new(
        radius: f32,
        arc_angle: f32,
        height: f32,
        facing: CylinderFacing,
    ) -> Result<Self, ShapeError> {
        if !all_finite(&[radius, arc_angle, height]) {
            return Err(ShapeError::NonFinite);
        }
        if !(radius > 0.0 && height > 0.0) {
            return Err(ShapeError::Degenerate);
        }
        if !(arc_angle > 0.0 && arc_angle <= TAU) {
            return Err(ShapeError::ArcOutOfRange);
        }
        Ok(Self {
            radius,
            arc_angle,
            height,
            facing,
            common: ShapeCommon::default(),
        })
    }

    /// `segments` straight strips along the arc (one row along the height), in
    /// world space, counter-clockwise from the front. Clamped to `1..=4096`.
    /// The chord error (max distance between arc and strip) is
    /// `radius · (1 − cos(arc_angle / (2 · segments)))`.
    pub fn tessellate(&self, segments: u32) -> TriangleMesh {
        grid(segments, 1, |uv| self.common.place(self.local(uv)).position)
    }

    fn sign(&self) -> f32 {
        match self.facing {
            CylinderFacing::Inward => -1.0,
            CylinderFacing::Outward => 1.0,
        }
    }

    fn local(&self, uv: Vec2) -> LocalPoint {
        let s = self.sign();
        let phi = (uv.x - 0.5) * self.arc_angle;
        let (sin, cos) = phi.sin_cos();
        let r = self.radius;
        LocalPoint {
            position: Vec3::new(r * sin, (0.5 - uv.y) * self.height, s * r * cos),
            normal: Vec3::new(s * sin, 0.0, cos),
            uv,
            dpdu: Vec3::new(cos, 0.0, -s * sin) * (r * self.arc_angle),
            dpdv: Vec3::new(0.0, -self.height, 0.0),
        }
    }
}

impl SurfaceRaycaster for CylinderSurface {
    fn cast(&self, ray: &Ray) -> Option<SurfaceHit> {
        let (o, d) = self.common.local_ray(ray)?;
        let a = d.x * d.x + d.z * d.z;
        let b = 2.0 * (o.x * d.x + o.z * d.z);
        let c = o.x * o.x + o.z * o.z - self.radius * self.radius;
        let (t0, t1) = quadratic(a, b, c)?;
        let s = self.sign();
        for t in [t0, t1] {
            let p = o + d * t;
            let y = 0.5 - p.y / self.height;
            let phi = p.x.atan2(s * p.z);
            let uv = Vec2::new(phi / self.arc_angle + 0.5, y);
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

    /// Exact under rigid or uniformly scaled placements: the squared
    /// distance separates into an angular part (nearest angle of the arc to
    /// the point's own angle) and a height part (clamped height). Under a
    /// non-uniform scale the answer is refined numerically (Newton steps over
    /// the UV square from the local answer and a grid of starts).
    fn project(&self, point: Vec3, max_distance: f32) -> Option<SurfaceHit> {
        let s = self.sign();
        let half = 0.5 * self.arc_angle;
        let nearest = |q: Vec3| {
            // On the axis every angle is as near: atan2(0, 0) = 0 takes the middle.
            let phi = q.x.atan2(s * q.z).clamp(-half, half);
            let v = (0.5 - q.y / self.height).clamp(0.0, 1.0);
            let u = (phi / self.arc_angle + 0.5).clamp(0.0, 1.0);
            Vec2::new(u, if v.is_finite() { v } else { 0.5 })
        };
        self.common
            .project_shape(point, max_distance, nearest, |uv| self.local(uv))
    }
}
