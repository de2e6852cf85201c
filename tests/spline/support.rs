//! Builders and brute-force oracles shared by the spline tests.

use diegetic::glam::{DVec3, Vec2, Vec3};
use diegetic::spline::{
    BezierKnot, CatmullRom, Closure, CubicBezier, Spline, SplinePoint, TangentMode,
};
use proptest::prelude::*;

/// Every construction, by name, with the continuity it promises at joints.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Natural,
    Clamped,
    Closed,
    CatmullUniform,
    CatmullUniformClosed,
    CatmullCentripetal,
    CatmullCentripetalClosed,
    Hermite,
    HermiteClosed,
    PathBroken,
    PathAligned,
    PathMirrored,
    PathAuto,
    PathAutoClosed,
}

pub const KINDS: [Kind; 14] = [
    Kind::Natural,
    Kind::Clamped,
    Kind::Closed,
    Kind::CatmullUniform,
    Kind::CatmullUniformClosed,
    Kind::CatmullCentripetal,
    Kind::CatmullCentripetalClosed,
    Kind::Hermite,
    Kind::HermiteClosed,
    Kind::PathBroken,
    Kind::PathAligned,
    Kind::PathMirrored,
    Kind::PathAuto,
    Kind::PathAutoClosed,
];

/// What a construction guarantees at every joint.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Continuity {
    C0,
    G1,
    C1,
    C2,
}

impl Kind {
    pub fn continuity(self) -> Continuity {
        match self {
            Self::Natural | Self::Clamped | Self::Closed => Continuity::C2,
            Self::CatmullUniform | Self::CatmullUniformClosed => Continuity::C1,
            Self::CatmullCentripetal | Self::CatmullCentripetalClosed => Continuity::G1,
            Self::Hermite | Self::HermiteClosed => Continuity::C1,
            Self::PathBroken => Continuity::C0,
            Self::PathAligned => Continuity::G1,
            Self::PathMirrored => Continuity::C1,
            Self::PathAuto | Self::PathAutoClosed => Continuity::G1,
        }
    }

    /// Builds this kind through `points` (tangents / handles derived from
    /// `extra`, one per point).
    pub fn build<P: SplinePoint>(self, points: &[P], extra: &[P]) -> Spline<P> {
        let half = |p: P| p * 0.5;
        let r = match self {
            Self::Natural => Spline::natural(points),
            Self::Clamped => Spline::clamped(points, extra[0], extra[extra.len() - 1]),
            Self::Closed => Spline::closed(points),
            Self::CatmullUniform => Spline::catmull_rom(points, CatmullRom::Uniform, Closure::Open),
            Self::CatmullUniformClosed => {
                Spline::catmull_rom(points, CatmullRom::Uniform, Closure::Closed)
            }
            Self::CatmullCentripetal => {
                Spline::catmull_rom(points, CatmullRom::Centripetal, Closure::Open)
            }
            Self::CatmullCentripetalClosed => {
                Spline::catmull_rom(points, CatmullRom::Centripetal, Closure::Closed)
            }
            Self::Hermite => Spline::hermite(points, extra, Closure::Open),
            Self::HermiteClosed => Spline::hermite(points, extra, Closure::Closed),
            Self::PathBroken | Self::PathAligned | Self::PathMirrored | Self::PathAuto => {
                let mode = match self {
                    Self::PathBroken => TangentMode::Broken,
                    Self::PathAligned => TangentMode::Aligned,
                    Self::PathMirrored => TangentMode::Mirrored,
                    _ => TangentMode::Auto,
                };
                let knots: Vec<_> = points
                    .iter()
                    .zip(extra)
                    .enumerate()
                    .map(|(i, (&p, &e))| BezierKnot {
                        position: p,
                        // Deliberately not opposite, so the mode has work to do.
                        in_handle: half(extra[(i + 1) % extra.len()]),
                        out_handle: half(e),
                        mode,
                    })
                    .collect();
                Spline::bezier_path(&knots, Closure::Open)
            }
            Self::PathAutoClosed => {
                let knots: Vec<_> = points.iter().map(|&p| BezierKnot::auto(p)).collect();
                Spline::bezier_path(&knots, Closure::Closed)
            }
        };
        match r {
            Ok(s) => s,
            Err(e) => panic!("{self:?} through {points:?}: {e}"),
        }
    }
}

/// Points on a coarse grid, consecutive ones at least 1 apart, so every
/// construction accepts them (closed ones need 3 distinct).
pub fn points2(max: usize) -> impl Strategy<Value = Vec<Vec2>> {
    prop::collection::vec((-40i32..=40, -40i32..=40), 3..=max).prop_map(|v| {
        let mut out: Vec<Vec2> = Vec::new();
        for (x, y) in v {
            let p = Vec2::new(x as f32 * 0.5, y as f32 * 0.5);
            if out.last().is_none_or(|q| q.distance(p) >= 1.0) {
                out.push(p);
            }
        }
        while out.len() < 3 {
            let k = out.len() as f32;
            out.push(Vec2::new(30.0 + 3.0 * k, -7.0 * k));
        }
        out
    })
}

pub fn points3(max: usize) -> impl Strategy<Value = Vec<Vec3>> {
    (points2(max), prop::collection::vec(-40i32..=40, max)).prop_map(|(p, z)| {
        p.iter()
            .zip(z.iter().cycle())
            .map(|(p, &z)| p.extend(z as f32 * 0.5))
            .collect()
    })
}

/// Tangents / handles: one per point, length 1..20.
pub fn extras2(points: &[Vec2]) -> Vec<Vec2> {
    points
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let a = i as f32 * 1.7 + p.x * 0.3;
            Vec2::from_angle(a) * (2.0 + (i % 5) as f32 * 4.0)
        })
        .collect()
}

pub fn extras3(points: &[Vec3]) -> Vec<Vec3> {
    extras2(&points.iter().map(|p| p.truncate()).collect::<Vec<_>>())
        .iter()
        .zip(points)
        .map(|(e, p)| e.extend(0.5 + p.z * 0.1))
        .collect()
}

/// Polyline length of one segment with `n` chords (f64).
pub fn polyline_segment(b: &CubicBezier<DVec3>, n: usize, upto: f64) -> f64 {
    let mut prev = b.position(0.0);
    let mut len = 0.0;
    for k in 1..=n {
        let p = b.position(upto * k as f64 / n as f64);
        len += (p - prev).length();
        prev = p;
    }
    len
}

/// Reference arc length from the start to parameter `t`, with about
/// `total_samples` chords over the whole curve.
pub fn reference_distance<P: SplinePoint>(s: &Spline<P>, t: f64, total_samples: usize) -> f64 {
    let segs = s.segments();
    let per = (total_samples / segs.len()).max(1);
    let seg = (t.floor() as usize).min(segs.len() - 1);
    let x = t - seg as f64;
    let full: f64 = segs[..seg]
        .iter()
        .map(|b| polyline_segment(&b.to_dvec3(), per, 1.0))
        .sum();
    full + polyline_segment(
        &segs[seg].to_dvec3(),
        ((per as f64 * x).ceil() as usize).max(1),
        x,
    )
}

/// Brute-force nearest: squared-distance minimum over `per` samples per
/// segment; returns (distance, global parameter).
pub fn brute_nearest<P: SplinePoint>(s: &Spline<P>, q: P, per: usize) -> (f64, f64) {
    let q = q.to_dvec3();
    let mut best = (f64::INFINITY, 0.0);
    for (i, b) in s.segments().iter().enumerate() {
        let b = b.to_dvec3();
        for k in 0..=per {
            let x = k as f64 / per as f64;
            let d = (b.position(x) - q).length();
            if d < best.0 {
                best = (d, i as f64 + x);
            }
        }
    }
    best
}

/// Largest coordinate magnitude of the control points (≥ 1): the scale
/// against which f32 rounding is judged.
pub fn scale<P: SplinePoint>(s: &Spline<P>) -> f64 {
    s.segments()
        .iter()
        .flat_map(|b| [b.p0, b.p1, b.p2, b.p3])
        .map(|p| p.to_dvec3().abs().max_element())
        .fold(1.0, f64::max)
}
