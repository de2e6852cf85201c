//! `raycast`: MeshSurface ray casts on a ~100k-triangle displaced sphere,
//! against brute-force Möller–Trumbore and parry3d's TriMesh; and the
//! nearest-point query (`project`) against the nearest of all triangles.

use std::hint::black_box;
use std::time::Duration;

use diegetic::glam::{Vec2, Vec3};
use diegetic::{MeshSurface, Ray, SurfaceRaycaster};
use obvhs::BvhBuildParams;
use obvhs::ray::{Ray as BvhRay, RayHit};
use parry3d::query::RayCast;
use parry3d::shape::FeatureId;

use crate::alloc_counter;
use diegetic_benches::{Rng, interleaved, spread_sample, time};

#[path = "../../../tests/support/point_triangle.rs"]
mod point_triangle;
use point_triangle::point_triangle_distance;

const RAYS: usize = 10_000;
/// Interleaved timing rounds (each contender once per round).
const ROUNDS: usize = 21;
/// Interleaved rounds of the three BVH builds.
const BUILD_ROUNDS: usize = 11;
/// Rays the (very slow) brute force is checked on.
const BRUTE_RAYS: usize = 60;
/// Rays it is timed on every round; scaled per ray.
const BRUTE_RAYS_PER_ROUND: usize = 4;

/// A random unit vector, uniform over the sphere (rejection sampling).
fn unit(rng: &mut Rng) -> Vec3 {
    loop {
        let v = Vec3::new(rng.f() * 2. - 1., rng.f() * 2. - 1., rng.f() * 2. - 1.);
        let l = v.length();
        if l > 0.1 && l <= 1.0 {
            return v / l;
        }
    }
}

/// A displaced UV sphere of radius ~1 with `2 · n²` triangles.
fn displaced_sphere(n: u32) -> (Vec<Vec3>, Vec<Vec2>, Vec<u32>) {
    let (mut p, mut uv, mut idx) = (vec![], vec![], vec![]);
    for j in 0..=n {
        for i in 0..=n {
            let (u, v) = (i as f32 / n as f32, j as f32 / n as f32);
            let (th, ph) = (u * std::f32::consts::TAU, v * std::f32::consts::PI);
            let r = 1.0 + 0.05 * (17.0 * th).sin() * (13.0 * ph).sin() + 0.02 * (41.0 * th).cos();
            p.push(Vec3::new(ph.sin() * th.cos(), ph.cos(), ph.sin() * th.sin()) * r);
            uv.push(Vec2::new(u, v));
        }
    }
    let row = n + 1;
    for j in 0..n {
        for i in 0..n {
            let a = j * row + i;
            idx.extend_from_slice(&[a, a + 1, a + row, a + 1, a + row + 1, a + row]);
        }
    }
    (p, uv, idx)
}

fn brute_force(p: &[Vec3], idx: &[u32], ray: &Ray) -> Option<(f32, u32, f32, f32)> {
    let (o, d) = (ray.origin(), ray.direction());
    let mut best: Option<(f32, u32, f32, f32)> = None;
    for (k, t) in idx.chunks_exact(3).enumerate() {
        let (a, b, c) = (p[t[0] as usize], p[t[1] as usize], p[t[2] as usize]);
        let (e1, e2) = (b - a, c - a);
        let pv = d.cross(e2);
        let det = e1.dot(pv);
        if det == 0.0 {
            continue;
        }
        let inv = 1.0 / det;
        let s = o - a;
        let u = s.dot(pv) * inv;
        if !(0.0..=1.0).contains(&u) {
            continue;
        }
        let q = s.cross(e1);
        let v = d.dot(q) * inv;
        if v < 0.0 || u + v > 1.0 {
            continue;
        }
        let tt = e2.dot(q) * inv;
        if tt >= 0.0 && best.is_none_or(|b| tt < b.0) {
            best = Some((tt, k as u32, u, v));
        }
    }
    best
}

pub fn run() {
    let (positions, uvs, indices) = displaced_sphere(224);
    let tri_count = indices.len() / 3;

    let surface = match MeshSurface::new(&positions, &uvs, &indices) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("raycast: mesh rejected: {e}");
            return;
        }
    };

    // ~70% of the rays aim inside the sphere's silhouette.
    let mut rng = Rng(0x1234_5678_9abc_def1);
    let rays: Vec<Ray> = (0..RAYS)
        .map(|_| {
            let o = unit(&mut rng) * 4.0;
            let target = unit(&mut rng) * 1.6 * rng.f().sqrt();
            Ray::new(o, target - o)
        })
        .collect();

    let hits = rays.iter().filter(|r| surface.cast(r).is_some()).count();
    let before = alloc_counter::allocations();
    for r in &rays {
        black_box(surface.cast(black_box(r)));
    }
    let allocs = alloc_counter::allocations() - before;

    // Brute force agrees on the triangle hit (checked on the rays it is timed on).
    let disagree = rays
        .iter()
        .take(BRUTE_RAYS)
        .filter(|r| {
            brute_force(&positions, &indices, r).map(|x| x.1)
                != surface.cast(r).and_then(|h| h.triangle)
        })
        .count();

    // parry3d TriMesh + the same UV interpolation (hit_from_triangle_point).
    let pverts: Vec<parry3d::math::Vector> = positions
        .iter()
        .map(|p| parry3d::math::Vector::new(p.x, p.y, p.z))
        .collect();
    let ptris: Vec<[u32; 3]> = indices
        .chunks_exact(3)
        .map(|c| [c[0], c[1], c[2]])
        .collect();
    let Ok(trimesh) = parry3d::shape::TriMesh::new(pverts.clone(), ptris.clone()) else {
        eprintln!("raycast: parry3d rejected the mesh");
        return;
    };
    let parry_rays: Vec<parry3d::query::Ray> = rays
        .iter()
        .map(|r| {
            let (o, d) = (r.origin(), r.direction());
            parry3d::query::Ray::new(
                parry3d::math::Vector::new(o.x, o.y, o.z),
                parry3d::math::Vector::new(d.x, d.y, d.z),
            )
        })
        .collect();
    let parry_pass = || {
        let mut n = 0usize;
        for (r, pr) in rays.iter().zip(&parry_rays) {
            if let Some(hit) = trimesh.cast_local_ray_and_get_normal(pr, f32::MAX, false) {
                let FeatureId::Face(f) = hit.feature else {
                    continue;
                };
                let p = r.at(hit.time_of_impact);
                if black_box(surface.hit_from_triangle_point(f % tri_count as u32, p, r)).is_some()
                {
                    n += 1;
                }
            }
        }
        n
    };
    let parry_hits = parry_pass();

    // obvhs's own BVH2 and CWBVH traversals (fast_build trees, obvhs's
    // triangle test), for the record: why ours traverses by itself.
    let tris: Vec<obvhs::triangle::Triangle> = indices
        .chunks_exact(3)
        .map(|c| obvhs::triangle::Triangle {
            v0: positions[c[0] as usize].into(),
            v1: positions[c[1] as usize].into(),
            v2: positions[c[2] as usize].into(),
        })
        .collect();
    let mut dur = Duration::ZERO;
    let params = BvhBuildParams::fast_build();
    let cw = obvhs::cwbvh::builder::build_cwbvh_from_tris(&tris, params, &mut dur);
    let b2 = obvhs::bvh2::builder::build_bvh2_from_tris(&tris, params, &mut dur);
    let bvh_rays: Vec<BvhRay> = rays
        .iter()
        .map(|r| BvhRay::new_inf(r.origin().into(), (r.direction() + Vec3::ZERO).into()))
        .collect();

    // Brute force times the same few rays every round.
    let brute_rays = spread_sample(&rays, BRUTE_RAYS_PER_ROUND);
    // Seconds per ray of one obvhs traversal over every ray.
    let obvhs_pass = |cast: &dyn Fn(&BvhRay)| time(|| bvh_rays.iter().for_each(cast)) / RAYS as f64;
    let rounds = interleaved(
        ROUNDS,
        &mut [
            &mut |_| {
                time(|| {
                    for r in &rays {
                        black_box(surface.cast(black_box(r)));
                    }
                }) / RAYS as f64
            },
            &mut |_| {
                time(|| {
                    black_box(parry_pass());
                }) / RAYS as f64
            },
            &mut |_| {
                obvhs_pass(&|r| {
                    let mut h = RayHit::none();
                    black_box(cw.ray_traverse(*r, &mut h, |ray, id| {
                        tris[cw.primitive_indices[id] as usize].intersect(ray)
                    }));
                })
            },
            &mut |_| {
                obvhs_pass(&|r| {
                    let mut h = RayHit::none();
                    black_box(b2.ray_traverse(*r, &mut h, |ray, id| {
                        tris[b2.primitive_indices[id] as usize].intersect(ray)
                    }));
                })
            },
            &mut |_| {
                time(|| {
                    for r in &brute_rays {
                        black_box(brute_force(&positions, &indices, black_box(r)));
                    }
                }) / brute_rays.len() as f64
            },
        ],
    );

    // Builds: ours, parry3d's TriMesh (its BVH included) and obvhs's
    // CWBVH, each from its own copy of the input, interleaved.
    let builds = interleaved(
        BUILD_ROUNDS,
        &mut [
            &mut |_| time(|| drop(black_box(MeshSurface::new(&positions, &uvs, &indices)))),
            &mut |_| {
                let (v, t) = (pverts.clone(), ptris.clone());
                time(|| drop(black_box(parry3d::shape::TriMesh::new(v, t))))
            },
            &mut |_| {
                let mut dur = Duration::ZERO;
                time(|| {
                    drop(black_box(obvhs::cwbvh::builder::build_cwbvh_from_tris(
                        &tris, params, &mut dur,
                    )))
                })
            },
        ],
    );

    println!("raycast_triangles: {tri_count}");
    println!("raycast_rays: {RAYS}");
    println!("raycast_hit_fraction: {:.3}", hits as f64 / RAYS as f64);
    println!("raycast_ns_per_ray: {:.1}", rounds.median(0) * 1e9);
    rounds.ratio(4, 0).print("raycast_vs_bruteforce", 0);
    println!("raycast_bruteforce_disagreements: {disagree}");
    rounds.ratio(1, 0).print("raycast_vs_parry3d", 2);
    println!(
        "raycast_parry3d_hit_fraction: {:.3}",
        parry_hits as f64 / RAYS as f64
    );
    println!("parry3d_build_ms: {:.1}", builds.median(1) * 1e3);
    println!("bvh_build_ms: {:.1}", builds.median(0) * 1e3);
    builds.ratio(0, 1).print("bvh_build_vs_parry3d", 2);
    println!("raycast_allocs_per_ray: {}", allocs as f64 / RAYS as f64);
    println!("obvhs_cwbvh_build_ms: {:.1}", builds.median(2) * 1e3);
    rounds.ratio(2, 0).print("raycast_vs_obvhs_cwbvh", 2);
    rounds.ratio(3, 0).print("raycast_vs_obvhs_bvh2", 2);
    project(&surface, &positions, &indices);
}

/// Query points (the index is timed on some of them, the brute force on
/// fewer).
const PROJECT_POINTS: usize = 2_000;
/// Interleaved rounds of the projections.
const PROJECT_ROUNDS: usize = 31;
/// Points the brute force is checked on.
const BRUTE_POINTS: usize = 60;
/// Points it is timed on every round.
const BRUTE_POINTS_PER_ROUND: usize = 2;
/// Points the index projects in a timed sample (a few milliseconds).
const TIMED_POINTS: usize = 500;

/// `SurfaceRaycaster::project` (nearest surface point, no distance limit)
/// at points near and around the mesh, against the nearest of all
/// triangles, in interleaved rounds like the casts.
fn project(surface: &MeshSurface, positions: &[Vec3], indices: &[u32]) {
    let mut rng = Rng(0xC0FF_EE00_1234_5678);
    // Fingertip-like queries: within 5 cm of the radius-1 surface, and a
    // quarter of them anywhere within twice the radius.
    let points: Vec<Vec3> = (0..PROJECT_POINTS)
        .map(|k| {
            if k % 4 == 0 {
                unit(&mut rng) * (rng.f() * 2.0)
            } else {
                let v = positions[(rng.f() * positions.len() as f32) as usize % positions.len()];
                v + unit(&mut rng) * (rng.f() * 0.05)
            }
        })
        .collect();
    let brute = |q: Vec3| -> f32 {
        indices
            .chunks_exact(3)
            .map(|t| {
                let [a, b, c] = [0, 1, 2].map(|k| positions[t[k] as usize]);
                point_triangle_distance(q.as_dvec3(), a.as_dvec3(), b.as_dvec3(), c.as_dvec3())
                    as f32
            })
            .fold(f32::INFINITY, f32::min)
    };
    let mut disagree = 0;
    for &q in points.iter().take(BRUTE_POINTS) {
        let ours = surface
            .project(q, f32::INFINITY)
            .map_or(f32::INFINITY, |h| h.distance);
        if (ours - brute(q)).abs() > 1e-5 {
            disagree += 1;
        }
    }
    let brute_points = spread_sample(&points, BRUTE_POINTS_PER_ROUND);
    // The first points, not a strided pick: every fourth point is a far one.
    let timed_points = &points[..TIMED_POINTS.min(points.len())];
    let rounds = interleaved(
        PROJECT_ROUNDS,
        &mut [
            &mut |_| {
                time(|| {
                    for &q in timed_points {
                        black_box(surface.project(black_box(q), f32::INFINITY));
                    }
                }) / timed_points.len() as f64
            },
            &mut |_| {
                time(|| {
                    for &q in &brute_points {
                        black_box(brute(black_box(q)));
                    }
                }) / brute_points.len() as f64
            },
        ],
    );
    println!("project_ns_per_point: {:.0}", rounds.median(0) * 1e9);
    rounds.ratio(1, 0).print("project_vs_bruteforce", 0);
    println!("project_bruteforce_disagreements: {disagree}");
}
