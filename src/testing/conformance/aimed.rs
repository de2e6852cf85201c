//! Rays aimed at located points: from the front and from behind, grazing
//! and in the tangent plane, and invalid ones; and the consistency checks
//! every hit goes through.

use glam::{Vec2, Vec3};

use super::frame::{Frame, facing_normal};
use super::{Kit, Property, hit_finite, point_finite, show_ray};
use crate::surface::{Ray, SurfaceHit, SurfacePoint};

/// Which side of the surface a test ray comes from.
#[derive(Clone, Copy, PartialEq)]
enum Side {
    Front,
    Back,
}

impl Kit<'_> {
    /// Invalid rays must miss and non-finite UVs must not locate.
    pub(super) fn invalid_inputs(&mut self) {
        for (q, limit) in [
            (Vec3::NAN, f32::INFINITY),
            (Vec3::splat(f32::INFINITY), 1.0),
            (Vec3::ZERO, -1.0),
            (Vec3::ZERO, f32::NAN),
        ] {
            if let Some(h) = self.project(q, limit) {
                self.report.fail(Property::Project, || {
                    format!("project({q:?}, {limit}) answered {h:?} for bad input")
                });
            }
        }
        let (nan, inf) = (f32::NAN, f32::INFINITY);
        let rays = [
            ("NaN origin", Vec3::new(nan, 0.0, 1.0), -Vec3::Z),
            (
                "NaN direction",
                Vec3::new(0.0, 0.0, 1.0),
                Vec3::new(0.0, nan, -1.0),
            ),
            ("infinite origin", Vec3::new(0.0, 0.0, inf), -Vec3::Z),
            (
                "infinite direction",
                Vec3::new(0.0, 0.0, 1.0),
                Vec3::new(0.0, 0.0, -inf),
            ),
            ("zero direction", Vec3::new(0.0, 0.0, 1.0), Vec3::ZERO),
        ];
        for (what, origin, dir) in rays {
            let ray = Ray::new(origin, dir);
            let panics = self.panics;
            let hit = self.cast(&ray);
            if self.panics > panics {
                // One example is enough; each panic prints a backtrace.
                break;
            }
            if let Some(h) = hit {
                self.report.fail(Property::InvalidInput, || {
                    format!(
                        "ray with {what} (origin {origin:?}, direction {dir:?}) hit at uv {:?}",
                        h.uv
                    )
                });
            }
        }
        for uv in [Vec2::new(nan, 0.5), Vec2::new(0.5, inf), Vec2::splat(-inf)] {
            if let Some(p) = self.locate(uv) {
                self.report.fail(Property::InvalidInput, || {
                    format!("locate({uv:?}) answered a point at {:?}", p.position)
                });
            }
        }
    }

    /// Everything about one sampled UV.
    pub(super) fn sample(&mut self, uv: Vec2) {
        let Some(p) = self.locate(uv) else { return };
        self.report.count_located();
        if !point_finite(&p) {
            self.report.fail(Property::NonFinite, || {
                format!("locate({uv:?}) answered {p:?}")
            });
            return;
        }
        if (p.uv - uv).abs().max_element() > self.o.uv_tolerance {
            self.report.fail(Property::LocateUv, || {
                format!("locate({uv:?}) reported uv {:?}", p.uv)
            });
        }
        let Some(frame) = self.frame(uv, &p, true) else {
            return;
        };
        let what = format!("locate({uv:?})");
        self.check_frame(&what, &p, &frame);
        let Some(normal) = facing_normal(&p, &frame) else {
            return;
        };
        let reach = self.o.approach * frame.size;
        // Oblique: tilted along the tangent plane by up to half the distance.
        let tu = Frame::first(&frame.du)
            .unwrap_or(Vec3::ZERO)
            .normalize_or_zero();
        let tv = Frame::first(&frame.dv)
            .unwrap_or(Vec3::ZERO)
            .normalize_or_zero();
        let tilt = (tu * self.rng.range(-0.5, 0.5) + tv * self.rng.range(-0.5, 0.5)) * reach;
        // Non-unit directions: distances must still be world units.
        let scale = [0.01, 0.37, 1.0, 13.0, 1e4][self.rng.below(5)];
        for side in [Side::Front, Side::Back] {
            if side == Side::Back && !self.o.back_rays {
                continue;
            }
            let n = if side == Side::Front { normal } else { -normal };
            let camera = p.position + n * reach + tilt;
            let ray = Ray::new(camera, (p.position - camera) * scale);
            let hit = self.cast(&ray);
            self.aimed(&ray, hit, &p, &frame, side);
        }
        self.grazing(&p, &frame, normal, reach);
        self.projected(&p, &frame, normal);
    }

    /// `project` of a point a hair in front of the located point `p` (a
    /// thousandth of the local size: nearer than any other part of an
    /// ordinary surface) must come back to `p`. Skipped for raycasters
    /// that never answer `project` (the default).
    fn projected(&mut self, p: &SurfacePoint, frame: &Frame, normal: Vec3) {
        let offset = 1e-3 * frame.size;
        let q = p.position + normal * offset;
        let Some(h) = self.project(q, f32::INFINITY) else {
            if self.report.projected() > 0 {
                self.report.fail(Property::Project, || {
                    format!(
                        "project({q:?}) just in front of uv {:?} answered None",
                        p.uv
                    )
                });
            }
            return;
        };
        self.report.count_projected();
        let slack = self.o.position_tolerance * frame.size;
        let wrong_point = !(h.position.distance(p.position) <= slack);
        let wrong_distance = !((h.distance - offset).abs() <= slack);
        let wrong_side = self.o.unmirrored && !h.front_face;
        if wrong_point || wrong_distance || wrong_side || !h.uv.is_finite() {
            self.report.fail(Property::Project, || {
                format!(
                    "project({q:?}), {offset} in front of uv {:?} at {:?}, answered position {:?}, \
                     distance {}, front_face {}",
                    p.uv, p.position, h.position, h.distance, h.front_face
                )
            });
        }
    }

    /// A ray aimed at the located point `p` from `side`.
    fn aimed(
        &mut self,
        ray: &Ray,
        hit: Option<SurfaceHit>,
        p: &SurfacePoint,
        frame: &Frame,
        side: Side,
    ) {
        let expected = (p.position - ray.origin()).length();
        let slack = self.o.position_tolerance * frame.size;
        let Some(h) = hit else {
            if side == Side::Front {
                self.report.fail(Property::CastMissed, || {
                    format!(
                        "{} aimed at uv {:?} (position {:?}, {expected} away) missed",
                        show_ray(ray),
                        p.uv,
                        p.position
                    )
                });
            }
            return;
        };
        if !self.consistent(
            [Property::Distance, Property::RoundTrip],
            ray,
            &h,
            frame,
            1.0,
        ) {
            return;
        }
        if h.distance < expected - slack {
            self.report.count_occluded();
            self.cross_check(Property::RoundTrip, ray, &h, frame);
            return;
        }
        if h.distance > expected + slack {
            self.report.fail(Property::CastMissed, || {
                format!(
                    "{} aimed at uv {:?} ({expected} away) hit farther, at distance {}",
                    show_ray(ray),
                    p.uv,
                    h.distance
                )
            });
            return;
        }
        let uv_err = (h.uv - p.uv).abs().max_element();
        let pos_err = (h.position - p.position).length();
        if pos_err <= slack && !(uv_err <= self.o.uv_tolerance) && self.on_seam(&h, frame) {
            self.front_face(ray, &h);
            return;
        }
        if !(uv_err <= self.o.uv_tolerance && pos_err <= slack) {
            self.report.fail(Property::RoundTrip, || {
                format!(
                    "{} aimed at uv {:?} (position {:?}) came back with uv {:?}, position {:?}",
                    show_ray(ray),
                    p.uv,
                    p.position,
                    h.uv,
                    h.position
                )
            });
            return;
        }
        let what = format!("cast({}) at uv {:?}", show_ray(ray), p.uv);
        self.check_frame(&what, &h.point(), frame);
        self.front_face(ray, &h);
    }

    /// Whether the hit's UV, other than the one aimed at, still locates to the
    /// hit's position: a point on a UV seam (a closed ring's u = 0 and u = 1)
    /// carries both.
    pub(super) fn on_seam(&mut self, h: &SurfaceHit, frame: &Frame) -> bool {
        let slack = self.o.position_tolerance * frame.size;
        self.locate(h.uv)
            .is_some_and(|q| (q.position - h.position).length() <= slack)
    }

    /// `front_face` is true exactly when the ray travels against `normal`.
    fn front_face(&mut self, ray: &Ray, h: &SurfaceHit) {
        let c = ray.direction().dot(h.normal.normalize_or_zero());
        let margin = if self.o.shading_normals { 0.5 } else { 0.05 };
        if c.abs() > margin && h.front_face != (c < 0.0) {
            self.report.fail(Property::FrontFace, || {
                format!(
                    "cast({}): front_face {} but direction · normal = {c}",
                    show_ray(ray),
                    h.front_face
                )
            });
        }
    }

    /// Any hit must be finite, its position on the ray (else `off_ray`
    /// fails) and `distance` the world distance to it along the unit
    /// direction, `>= 0` (else `distance` fails), within the tolerance times
    /// `conditioning`. Non-finite values fail [`Property::NonFinite`].
    /// Returns whether it held.
    pub(super) fn consistent(
        &mut self,
        [distance, off_ray]: [Property; 2],
        ray: &Ray,
        h: &SurfaceHit,
        frame: &Frame,
        conditioning: f32,
    ) -> bool {
        if !hit_finite(h) {
            self.report.fail(Property::NonFinite, || {
                format!("cast({}) answered {h:?}", show_ray(ray))
            });
            return false;
        }
        let slack = self.o.position_tolerance * frame.size.max(h.distance * 1e-3) * conditioning;
        let along = (h.position - ray.origin()).dot(ray.direction());
        let lateral = (ray.at(along) - h.position).length();
        if !(lateral <= slack) {
            self.report.fail(off_ray, || {
                format!(
                    "cast({}): the hit position {:?} (uv {:?}) is {lateral} off the ray",
                    show_ray(ray),
                    h.position,
                    h.uv
                )
            });
            return false;
        }
        if !(h.distance >= 0.0 && (h.distance - along).abs() <= slack) {
            self.report.fail(distance, || {
                format!(
                    "cast({}): distance {} but the hit position {:?} is {along} away along the ray",
                    show_ray(ray),
                    h.distance,
                    h.position,
                )
            });
            return false;
        }
        true
    }

    /// A hit that cannot be compared with an aimed-at point: its UV must
    /// locate back to its position (one-to-one UVs only).
    pub(super) fn cross_check(
        &mut self,
        property: Property,
        ray: &Ray,
        h: &SurfaceHit,
        frame: &Frame,
    ) {
        if !self.o.unique_uvs {
            return;
        }
        let Some(q) = self.locate(h.uv) else {
            // A UV the surface does not locate (outside its region, or
            // locate unimplemented — reported elsewhere).
            return;
        };
        let slack = 10.0 * self.o.position_tolerance * frame.size;
        if !((q.position - h.position).length() <= slack) {
            self.report.fail(property, || {
                format!(
                    "cast({}) hit {:?} at uv {:?}, but locate({:?}) is at {:?}",
                    show_ray(ray),
                    h.position,
                    h.uv,
                    h.uv,
                    q.position
                )
            });
        }
    }

    /// Rays at half a degree to the tangent plane, and in it. Where a ray
    /// meets the surface at an angle θ, a hit's position along the ray is
    /// ill-conditioned (errors grow like 1 / sin θ, as in any ray–plane
    /// intersection), so `distance` is held to the tolerance divided by
    /// sin θ; its UV must still locate back to its position.
    fn grazing(&mut self, p: &SurfacePoint, frame: &Frame, normal: Vec3, reach: f32) {
        let t = Frame::first(&frame.du)
            .unwrap_or(Vec3::ZERO)
            .normalize_or_zero();
        if t == Vec3::ZERO {
            return;
        }
        let a = 0.5f32.to_radians();
        for dir in [t * a.cos() - normal * a.sin(), t] {
            let camera = p.position - dir * reach;
            let ray = Ray::new(camera, dir);
            let Some(h) = self.cast(&ray) else { continue };
            // The geometric normal (the frame's) where there is one: shading
            // normals say nothing about the conditioning.
            let geometric = h.dpdv.cross(h.dpdu).normalize_or_zero();
            let n = if geometric == Vec3::ZERO {
                h.normal
            } else {
                geometric
            };
            let sin = ray.direction().dot(n.normalize_or_zero()).abs();
            if self.consistent([Property::Grazing; 2], &ray, &h, frame, 1.0 / sin.max(1e-6)) {
                self.cross_check(Property::Grazing, &ray, &h, frame);
            }
        }
    }
}
