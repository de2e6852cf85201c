//! `road`: laying a 1 km road on a 1024² height field (1 m cells, cross-
//! sections at most 0.5 m apart), bedding it in, and exact height-field ray
//! casts against a dense marcher with bisection.

use std::hint::black_box;

use diegetic::glam::{Vec2, Vec3};
use diegetic::spline::Spline;
use diegetic::terrain::{HeightField, Road, RoadStyle, Terrain, TerrainEdit};
use diegetic::{Ray, SurfaceRaycaster};
use diegetic_benches::{interleaved, spread_sample, time};

const ROUNDS: usize = 9;
/// Interleaved rounds of the casts against the marcher.
const CAST_ROUNDS: usize = 31;
const RAYS: usize = 4000;
/// Rays cast in a timed sample, the same ones every round.
const TIMED_RAYS: usize = 1000;
/// Rays marched every round, the same ones (the marcher is slow).
const MARCH_RAYS: usize = 40;

fn field() -> HeightField {
    HeightField::from_fn(1024, 1024, 1.0, Vec2::ZERO, |x, z| {
        12.0 * (x * 0.011).sin() * (z * 0.007).cos()
            + 3.0 * (x * 0.05 + z * 0.03).sin()
            + 0.4 * (x * 0.31).sin() * (z * 0.27).sin()
    })
    .unwrap_or_else(|e| panic!("perf field: {e}"))
}

/// A winding centreline scaled to 1 km.
fn centreline() -> Spline<Vec2> {
    let raw: Vec<Vec2> = (0..12)
        .map(|k| {
            let t = k as f32;
            Vec2::new(t * 60.0, 90.0 * (t * 0.9).sin())
        })
        .collect();
    let s = Spline::natural(&raw).unwrap_or_else(|e| panic!("perf spline: {e}"));
    let scale = 1000.0 / s.length();
    let pts: Vec<Vec2> = raw
        .iter()
        .map(|p| *p * scale + Vec2::new(120.0, 512.0))
        .collect();
    Spline::natural(&pts).unwrap_or_else(|e| panic!("perf spline: {e}"))
}

/// The brute-force baseline: steps of a tenth of a cell, then bisection.
fn march(f: &HeightField, ray: &Ray, t_max: f32) -> Option<f32> {
    let g = |t: f32| {
        let p = ray.at(t);
        p.y - f.height(p.x, p.z)
    };
    let step = f.spacing() / 10.0;
    let mut prev = g(0.0);
    let mut t = 0.0;
    while t < t_max {
        let next = t + step;
        let v = g(next);
        if v.signum() != prev.signum() {
            let (mut lo, mut hi) = (t, next);
            for _ in 0..30 {
                let mid = 0.5 * (lo + hi);
                if g(mid).signum() == prev.signum() {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            return Some(0.5 * (lo + hi));
        }
        prev = v;
        t = next;
    }
    None
}

pub fn run() {
    let field = field();
    let centre = centreline();
    let mut style = RoadStyle::new(8.0).unwrap_or_else(|e| panic!("style: {e}"));
    style.max_segment = 0.5;
    style.tolerance = 0.02;
    let edit = TerrainEdit::flatten(&field, 6.0);

    // Rays from 60 m above the field, looking down at 20–70° across it.
    let mut seed = 0x9e37_79b9_7f4a_7c15u64;
    let mut rnd = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 40) as f32 / (1u64 << 24) as f32
    };
    let rays: Vec<Ray> = (0..RAYS)
        .map(|_| {
            let o = Vec3::new(100.0 + rnd() * 824.0, 60.0, 100.0 + rnd() * 824.0);
            let a = rnd() * std::f32::consts::TAU;
            let pitch = 0.35 + rnd() * 0.85;
            Ray::new(
                o,
                Vec3::new(a.cos() * pitch.cos(), -pitch.sin(), a.sin() * pitch.cos()),
            )
        })
        .collect();
    let hits = rays.iter().filter(|r| field.cast(r).is_some()).count();
    let disagree = rays
        .iter()
        .take(MARCH_RAYS)
        .filter(|r| {
            let exact = field.cast(r).map(|h| h.distance);
            let marched = march(&field, r, 400.0);
            match (exact, marched) {
                (Some(a), Some(b)) => (a - b).abs() > 1e-2,
                (a, b) => a.is_some() != b.is_some(),
            }
        })
        .count();

    let mut triangles = 0;
    let road =
        Road::new(centre.clone(), style.clone(), &field).unwrap_or_else(|e| panic!("road: {e}"));
    let builds = interleaved(
        ROUNDS,
        &mut [
            &mut |_| {
                time(|| {
                    let road = Road::new(centre.clone(), style.clone(), &field)
                        .unwrap_or_else(|e| panic!("road: {e}"));
                    let mesh = road.mesh(&field).unwrap_or_else(|e| panic!("mesh: {e}"));
                    triangles = mesh.indices.len() / 3;
                    black_box(mesh);
                })
            },
            &mut |_| {
                time(|| {
                    black_box(road.flatten(&field, &edit));
                })
            },
        ],
    );
    // The casts against the marcher in rounds of their own, short ones (a
    // millisecond or two a sample), the same rays every round: the
    // marcher's cost grows with the distance to the hit.
    let timed_rays = spread_sample(&rays, TIMED_RAYS);
    let march_rays = spread_sample(&rays, MARCH_RAYS);
    let casts = interleaved(
        CAST_ROUNDS,
        &mut [
            &mut |_| {
                time(|| {
                    for r in &timed_rays {
                        black_box(field.cast(black_box(r)));
                    }
                }) / timed_rays.len() as f64
            },
            &mut |_| {
                time(|| {
                    for r in &march_rays {
                        black_box(march(&field, black_box(r), 400.0));
                    }
                }) / march_rays.len() as f64
            },
        ],
    );
    let length = centre.length();
    println!("road_length_m: {length:.1}");
    println!("road_triangles_1km: {triangles}");
    println!("road_build_ms_1km: {:.1}", builds.median(0) * 1e3);
    println!("road_flatten_ms_1km: {:.1}", builds.median(1) * 1e3);
    println!("heightfield_cast_rays: {RAYS}");
    println!(
        "heightfield_cast_hit_fraction: {:.3}",
        hits as f64 / RAYS as f64
    );
    println!("heightfield_cast_ns: {:.0}", casts.median(0) * 1e9);
    casts.ratio(1, 0).print("heightfield_cast_vs_march", 0);
    println!("heightfield_cast_march_disagreements: {disagree}");
}
