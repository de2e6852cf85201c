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
//!   miss or a consistent hit;
//! - where `project` is implemented (it answers at least once), a point a
//!   hair in front of each located point projects back onto it, with its
//!   distance and `front_face`; bad input gets no answer.

// `!(x <= tol)` is used on purpose: unlike `x > tol` it also fails NaN,
// which is what a checker of untrusted answers needs.
#![allow(
    clippy::neg_cmp_op_on_partial_ord,
    reason = "a negated comparison also rejects NaN"
)]

mod aimed;
mod border;
mod frame;
mod report;

use std::panic::{AssertUnwindSafe, catch_unwind};

use glam::Vec2;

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
        Self {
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

/// One run of the check: the raycaster, the options, the report so far and
/// the sampler. Its checks live in `frame`, `aimed` and `border`.
struct Kit<'a> {
    surface: &'a dyn SurfaceRaycaster,
    o: CheckOptions,
    report: Report,
    rng: Rng,
    panics: u32,
}

impl Kit<'_> {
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

    fn project(&mut self, q: glam::Vec3, limit: f32) -> Option<SurfaceHit> {
        if self.panics >= MAX_PANICS {
            return None;
        }
        let surface = self.surface;
        match catch_unwind(AssertUnwindSafe(|| surface.project(q, limit))) {
            Ok(h) => h,
            Err(payload) => {
                self.panicked(|| {
                    format!("project({q:?}, {limit}) panicked: {}", message(&*payload))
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
        // The remainder is below n, so it fits usize.
        usize::try_from(self.next() % n.max(1) as u64).unwrap_or(0)
    }
}
