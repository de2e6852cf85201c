//! A conformance kit for [`SurfaceRaycaster`] implementations: does a custom
//! raycaster (over Rapier, PhysX, Jolt, an analytic shape) answer the way the
//! panel relies on? See the table on [`SurfaceRaycaster`] for what each part
//! of the answer is used for.
//!
//! ```
//! use diegetic::glam::Vec3;
//! use diegetic::testing::{CheckOptions, check_raycaster};
//! use diegetic::QuadSurface;
//!
//! let quad = QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::Y, 2.0, 1.0).expect("quad");
//! let report = check_raycaster(&quad, &CheckOptions::default());
//! assert!(report.is_ok(), "{report}");
//! ```
//!
//! The check is deterministic (a seeded sampler, no property-test framework)
//! and fast (a few hundred casts). Every call into the raycaster runs under
//! [`catch_unwind`], so a panic is reported as
//! [`Property::Panic`] rather than propagated (the panic hook still prints
//! it; builds with `panic = "abort"` cannot catch it). After eight panics the
//! raycaster is not called again and the report says it
//! [stopped](Report::stopped) early.
//!
//! What is checked, each failure naming an example input:
//!
//! - at random UVs of the region, `locate` answers with the UV asked for and
//!   finite values; its `dpdu` / `dpdv` match finite differences of `locate`;
//! - a ray aimed at each located point from its front (oblique, with a
//!   non-unit direction) comes back with the same UV and position, a
//!   `distance` in world units along the unit direction, `dpdu` / `dpdv`
//!   matching the finite differences, a unit normal perpendicular to the
//!   surface on the documented (unmirrored) side, and `front_face` set; from
//!   behind, the same or a miss (one-sided surfaces);
//! - hits of a nearer part of the surface (occlusion) are cross-checked:
//!   `locate(hit.uv)` must give `hit.position`;
//! - invalid rays (NaN, infinite, zero direction) miss and non-finite UVs do
//!   not locate;
//! - grazing rays and rays in the tangent plane give a miss or a consistent
//!   hit; rays just inside the UV border hit, rays on and just past it give a
//!   miss or a consistent hit.

// `!(x <= tol)` is used on purpose: unlike `x > tol` it also fails NaN,
// which is what a checker of untrusted answers needs.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

mod report;

use std::panic::{AssertUnwindSafe, catch_unwind};

use glam::{Vec2, Vec3};

use crate::surface::{Ray, SurfaceHit, SurfacePoint, SurfaceRaycaster};

pub use report::{Failure, Property, Report};

/// Settings of [`check_raycaster`]. Start from [`Default`] and change fields:
/// `CheckOptions { shading_normals: true, ..CheckOptions::default() }`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CheckOptions {
    /// Seed of the deterministic sampler; the same seed checks the same inputs.
    pub seed: u64,
    /// Number of random UVs sampled (each gives two or three rays).
    pub samples: u32,
    /// Corner of the UV region the surface carries (UV space), default `(0,0)`.
    pub uv_min: Vec2,
    /// Opposite corner of the UV region, default `(1,1)`.
    pub uv_max: Vec2,
    /// How far from the surface test rays start, in multiples of the
    /// surface's local size (the mean of `|dpdu|` and `|dpdv|`, world units
    /// per UV unit, at the sample). Default 0.5.
    pub approach: f32,
    /// Largest accepted UV error (UV units). Default 1e-3.
    pub uv_tolerance: f32,
    /// Largest accepted position and distance error, relative to the local
    /// size. Default 1e-3.
    pub position_tolerance: f32,
    /// Largest accepted relative error of `dpdu` / `dpdv` against finite
    /// differences of `locate`. Default 0.02.
    pub derivative_tolerance: f32,
    /// The normals are shading normals (interpolated per vertex, like
    /// [`MeshSurface::with_normals`](crate::MeshSurface::with_normals)): do not
    /// require them perpendicular to the surface. Default false.
    pub shading_normals: bool,
    /// Require the documented orientation: the normal on the side from which
    /// the UVs read unmirrored (`normal · (dpdv × dpdu) > 0`). Turn off for a
    /// surface placed with a mirroring transform or with mirrored UVs.
    /// Default true.
    pub unmirrored: bool,
    /// Each UV is carried by one point only. Turn off where UVs overlap, so
    /// occluded hits are not cross-checked with `locate`. Default true.
    pub unique_uvs: bool,
    /// Also cast from behind the surface (a hit there must be the same point
    /// with `front_face == false`; a miss is fine). Default true.
    pub back_rays: bool,
}

impl Default for CheckOptions {
    fn default() -> Self {
        CheckOptions {
            seed: 0x5eed_d1e9_e71c,
            samples: 64,
            uv_min: Vec2::ZERO,
            uv_max: Vec2::ONE,
            approach: 0.5,
            uv_tolerance: 1e-3,
            position_tolerance: 1e-3,
            derivative_tolerance: 0.02,
            shading_normals: false,
            unmirrored: true,
            unique_uvs: true,
            back_rays: true,
        }
    }
}

/// Checks `surface` against the [`SurfaceRaycaster`] contract (see the
/// [module docs](self) for the list) and reports every failed property with
/// an example input. Never panics, even when the raycaster does.
pub fn check_raycaster(surface: &dyn SurfaceRaycaster, options: &CheckOptions) -> Report {
    let mut kit = Kit {
        surface,
        o: *options,
        report: Report::default(),
        rng: Rng(options.seed),
        panics: 0,
    };
    kit.invalid_inputs();
    let span = options.uv_max - options.uv_min;
    if !(span.x > 0.0 && span.y > 0.0 && span.is_finite() && options.uv_min.is_finite()) {
        kit.report.fail(Property::LocateMissing, || {
            format!(
                "the UV region {:?}..{:?} of the options is empty",
                options.uv_min, options.uv_max
            )
        });
        return kit.report;
    }
    for _ in 0..options.samples {
        // A small margin keeps the finite differences on the surface.
        let t = Vec2::new(kit.rng.range(0.01, 0.99), kit.rng.range(0.01, 0.99));
        kit.sample(options.uv_min + span * t);
    }
    if options.samples > 0 && kit.report.located() == 0 {
        kit.report.fail(Property::LocateMissing, || {
            format!(
                "locate answered None at all {} sampled UVs in {:?}..{:?}",
                options.samples, options.uv_min, options.uv_max
            )
        });
    }
    kit.edges();
    kit.report
}

/// After this many panics the raycaster is not called again (each panic
/// prints through the panic hook), and the report keeps only what it had.
const MAX_PANICS: u32 = 8;

/// Finite-difference steps, as fractions of the UV region.
const FD_STEPS: [f32; 2] = [1e-3, 1e-4];

/// Which side of the surface a test ray comes from.
#[derive(Clone, Copy, PartialEq)]
enum Side {
    Front,
    Back,
}

/// The surface's true local frame at a sample, from finite differences.
#[derive(Clone, Copy)]
struct Frame {
    /// Candidates for ∂p/∂u and ∂p/∂v (central, forward, backward at each step).
    du: [Option<Vec3>; 6],
    dv: [Option<Vec3>; 6],
    /// Mean of |∂p/∂u| and |∂p/∂v|, world units per UV unit.
    size: f32,
}

impl Frame {
    fn first(c: &[Option<Vec3>; 6]) -> Option<Vec3> {
        c.iter().flatten().next().copied()
    }
}

struct Kit<'a> {
    surface: &'a dyn SurfaceRaycaster,
    o: CheckOptions,
    report: Report,
    rng: Rng,
    panics: u32,
}

impl Kit<'_> {
    // ----- guarded calls -------------------------------------------------------

    fn cast(&mut self, ray: &Ray) -> Option<SurfaceHit> {
        if self.panics >= MAX_PANICS {
            return None;
        }
        self.report.count_cast();
        let surface = self.surface;
        match catch_unwind(AssertUnwindSafe(|| surface.cast(ray))) {
            Ok(h) => h,
            Err(payload) => {
                self.panicked(|| {
                    format!("cast({}) panicked: {}", show_ray(ray), message(&*payload))
                });
                None
            }
        }
    }

    fn locate(&mut self, uv: Vec2) -> Option<SurfacePoint> {
        if self.panics >= MAX_PANICS {
            return None;
        }
        let surface = self.surface;
        match catch_unwind(AssertUnwindSafe(|| surface.locate(uv))) {
            Ok(p) => p,
            Err(payload) => {
                self.panicked(|| format!("locate({uv:?}) panicked: {}", message(&*payload)));
                None
            }
        }
    }

    fn panicked(&mut self, example: impl FnOnce() -> String) {
        self.report.fail(Property::Panic, example);
        self.panics += 1;
        if self.panics >= MAX_PANICS {
            // What follows would be misses of a raycaster no longer called.
            self.report.stop();
        }
    }

    // ----- the checks --------------------------------------------------------------

    fn invalid_inputs(&mut self) {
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
    fn sample(&mut self, uv: Vec2) {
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
    }

    /// The finite-difference frame of `locate` at `uv`; `None` when `locate`
    /// answers nowhere around it (a failure if `expected`).
    fn frame(&mut self, uv: Vec2, p: &SurfacePoint, expected: bool) -> Option<Frame> {
        let span = self.o.uv_max - self.o.uv_min;
        let mut du = [None; 6];
        let mut dv = [None; 6];
        for (k, step) in FD_STEPS.iter().enumerate() {
            for (axis, out) in [(Vec2::X, &mut du), (Vec2::Y, &mut dv)] {
                let h = step * (axis * span).max_element();
                let plus = self.locate(uv + axis * h).map(|q| q.position);
                let minus = self.locate(uv - axis * h).map(|q| q.position);
                let base = p.position;
                out[3 * k] = plus.zip(minus).map(|(a, b)| (a - b) / (2.0 * h));
                out[3 * k + 1] = plus.map(|a| (a - base) / h);
                out[3 * k + 2] = minus.map(|b| (base - b) / h);
            }
        }
        let (Some(a), Some(b)) = (Frame::first(&du), Frame::first(&dv)) else {
            if !expected {
                return None;
            }
            self.report.fail(Property::LocateMissing, || {
                format!("locate answers at {uv:?} but not around it: no finite differences")
            });
            return None;
        };
        let size = 0.5 * (a.length() + b.length());
        if !(size > 0.0 && size.is_finite()) {
            self.report.fail(Property::NonFinite, || {
                format!("finite differences of locate around {uv:?} are {a:?}, {b:?}")
            });
            return None;
        }
        Some(Frame { du, dv, size })
    }

    /// `dpdu` / `dpdv` against the finite differences, then the normal: unit,
    /// perpendicular to the surface, on the documented side.
    fn check_frame(&mut self, what: &str, p: &SurfacePoint, frame: &Frame) {
        let tol = self.o.derivative_tolerance;
        let du_ok = matches_any(p.dpdu, &frame.du, tol);
        let dv_ok = matches_any(p.dpdv, &frame.dv, tol);
        if !du_ok {
            let fd = Frame::first(&frame.du).unwrap_or(Vec3::ZERO);
            self.report.fail(Property::Dpdu, || {
                format!(
                    "{what}: dpdu {:?}, finite differences of locate give {fd:?}",
                    p.dpdu
                )
            });
        }
        if !dv_ok {
            let fd = Frame::first(&frame.dv).unwrap_or(Vec3::ZERO);
            self.report.fail(Property::Dpdv, || {
                format!(
                    "{what}: dpdv {:?}, finite differences of locate give {fd:?}",
                    p.dpdv
                )
            });
        }
        let len = p.normal.length();
        if !((len - 1.0).abs() <= 1e-3) {
            self.report.fail(Property::NormalUnit, || {
                format!("{what}: normal {:?} has length {len}", p.normal)
            });
        }
        // Judge the normal against the reported frame where it is right,
        // the finite differences otherwise.
        let u = if du_ok {
            p.dpdu
        } else {
            Frame::first(&frame.du).unwrap_or(Vec3::ZERO)
        };
        let v = if dv_ok {
            p.dpdv
        } else {
            Frame::first(&frame.dv).unwrap_or(Vec3::ZERO)
        };
        let n = p.normal.normalize_or_zero();
        if !self.o.shading_normals {
            let off = n
                .dot(u.normalize_or_zero())
                .abs()
                .max(n.dot(v.normalize_or_zero()).abs());
            if !(off <= 0.02) {
                self.report.fail(Property::NormalPerpendicular, || {
                    format!(
                        "{what}: normal {:?} is {:.1}° off the surface's perpendicular",
                        p.normal,
                        off.asin().to_degrees()
                    )
                });
            }
        }
        if self.o.unmirrored && !(n.dot(v.cross(u)) > 0.0) {
            self.report.fail(Property::Orientation, || {
                format!(
                    "{what}: normal {:?} points against dpdv × dpdu = {:?}",
                    p.normal,
                    v.cross(u)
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
    fn on_seam(&mut self, h: &SurfaceHit, frame: &Frame) -> bool {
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
    fn consistent(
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
    fn cross_check(&mut self, property: Property, ray: &Ray, h: &SurfaceHit, frame: &Frame) {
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

    /// Points on the border of the UV region, just inside and just past it.
    fn edges(&mut self) {
        let (lo, hi) = (self.o.uv_min, self.o.uv_max);
        let span = hi - lo;
        let per_edge = (self.o.samples / 8).clamp(2, 16);
        let mut border = vec![lo, Vec2::new(hi.x, lo.y), Vec2::new(lo.x, hi.y), hi];
        for _ in 0..per_edge {
            let (s, t) = (self.rng.range(0.0, 1.0), self.rng.range(0.0, 1.0));
            border.push(Vec2::new(lo.x + span.x * s, lo.y));
            border.push(Vec2::new(lo.x + span.x * t, hi.y));
            border.push(Vec2::new(lo.x, lo.y + span.y * s));
            border.push(Vec2::new(hi.x, lo.y + span.y * t));
        }
        for uv in border {
            // Inward: towards the region's centre, per axis on the border.
            let inward = Vec2::new(
                inward_sign(uv.x, lo.x, hi.x) * span.x,
                inward_sign(uv.y, lo.y, hi.y) * span.y,
            );
            let inside = uv + inward * 1e-3;
            self.edge_ray(inside, true);
            self.edge_ray(uv, false);
        }
    }

    /// A front ray at the located point of `uv`; `must_hit` for points just
    /// inside the border. Also a ray at a point just past the border, on the
    /// tangent plane, which must miss or hit consistently. UVs the surface
    /// does not carry (`locate` says `None`, as at a UV sphere's degenerate
    /// poles) are skipped, as in the samples.
    fn edge_ray(&mut self, uv: Vec2, must_hit: bool) {
        let Some(p) = self.locate(uv) else {
            return;
        };
        if !point_finite(&p) {
            return;
        }
        let Some(frame) = self.frame(uv, &p, false) else {
            return;
        };
        let Some(normal) = facing_normal(&p, &frame) else {
            return;
        };
        let reach = self.o.approach * frame.size;
        let camera = p.position + normal * reach;
        let ray = Ray::new(camera, p.position - camera);
        let expected = reach;
        let slack = self.o.position_tolerance * frame.size;
        match self.cast(&ray) {
            None if must_hit => self.report.fail(Property::Edge, || {
                format!(
                    "{} aimed at uv {uv:?}, just inside the border, missed",
                    show_ray(&ray)
                )
            }),
            None => {}
            Some(h) if self.consistent([Property::Edge; 2], &ray, &h, &frame, 1.0) => {
                let aimed_at = (h.distance - expected).abs() <= slack;
                let uv_err = (h.uv - uv).abs().max_element();
                if aimed_at && !(uv_err <= self.o.uv_tolerance) && !self.on_seam(&h, &frame) {
                    self.report.fail(Property::Edge, || {
                        format!(
                            "{} aimed at border uv {uv:?} came back with uv {:?}",
                            show_ray(&ray),
                            h.uv
                        )
                    });
                } else if !aimed_at {
                    self.cross_check(Property::Edge, &ray, &h, &frame);
                }
            }
            Some(_) => {}
        }
        if must_hit {
            return;
        }
        // Past the border: step off along the outward tangent.
        let (lo, hi) = (self.o.uv_min, self.o.uv_max);
        let du = Frame::first(&frame.du).unwrap_or(Vec3::ZERO);
        let dv = Frame::first(&frame.dv).unwrap_or(Vec3::ZERO);
        let out = du * -inward_sign(uv.x, lo.x, hi.x) + dv * -inward_sign(uv.y, lo.y, hi.y);
        let beyond = p.position + out * 0.05;
        let ray = Ray::new(beyond + normal * reach, -normal);
        if let Some(h) = self.cast(&ray)
            && self.consistent([Property::Edge; 2], &ray, &h, &frame, 1.0)
        {
            self.cross_check(Property::Edge, &ray, &h, &frame);
        }
    }
}

/// +1 on the low border, −1 on the high one, 0 in between.
fn inward_sign(x: f32, lo: f32, hi: f32) -> f32 {
    if x <= lo {
        1.0
    } else if x >= hi {
        -1.0
    } else {
        0.0
    }
}

/// The unit normal test rays approach along: the reported one when usable,
/// else the finite-difference one (oriented like the reported one, if any).
fn facing_normal(p: &SurfacePoint, frame: &Frame) -> Option<Vec3> {
    let n = p.normal.normalize_or_zero();
    if n != Vec3::ZERO && n.is_finite() {
        return Some(n);
    }
    let (u, v) = (Frame::first(&frame.du)?, Frame::first(&frame.dv)?);
    let n = v.cross(u).normalize_or_zero();
    (n != Vec3::ZERO).then_some(n)
}

/// Whether `v` matches any finite-difference candidate within relative `tol`.
fn matches_any(v: Vec3, candidates: &[Option<Vec3>; 6], tol: f32) -> bool {
    v.is_finite()
        && candidates.iter().flatten().any(|c| {
            let scale = c.length().max(v.length());
            (v - *c).length() <= tol * scale && scale > 0.0
        })
}

fn point_finite(p: &SurfacePoint) -> bool {
    p.position.is_finite()
        && p.normal.is_finite()
        && p.uv.is_finite()
        && p.dpdu.is_finite()
        && p.dpdv.is_finite()
}

fn hit_finite(h: &SurfaceHit) -> bool {
    h.distance.is_finite() && point_finite(&h.point())
}

fn show_ray(ray: &Ray) -> String {
    format!("ray from {:?} along {:?}", ray.origin(), ray.direction())
}

/// The text of a panic payload.
fn message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "(non-string payload)".to_string()
    }
}

/// SplitMix64: deterministic, tiny, good enough to spread samples.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[lo, hi)`.
    fn range(&mut self, lo: f32, hi: f32) -> f32 {
        let unit = (self.next() >> 40) as f32 / (1u64 << 24) as f32;
        lo + (hi - lo) * unit
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}
