//! `spline`: a 1,000-segment natural C2 spline in texture space (a random
//! walk over a 4096-texel canvas): arc-length table build, inversion by
//! distance, global nearest point against brute-force sampling, and the
//! allocations of the query methods (none); then text laid along a spline
//! (`text_path.rs`).
//!
//! Brute force is what a game engine's "closest point" usually does: sample
//! every segment at `BRUTE_SAMPLES` evenly spaced parameters and keep the
//! closest sample (it is also less exact: within about half a sample gap).

use std::hint::black_box;

use diegetic::glam::Vec2;
use diegetic::spline::{CubicBezier, Spline};

use crate::alloc_counter::allocations;
use diegetic_benches::{Rng, interleaved, median, spread_sample, time};

const SEGMENTS: usize = 1_000;
const QUERIES: usize = 2_000;
/// Interleaved timing rounds (each contender once per round).
const ROUNDS: usize = 21;
/// Samples per segment of the brute-force nearest point.
const BRUTE_SAMPLES: usize = 100;
/// Queries timed for brute force every round (the same ones).
const BRUTE_QUERIES: usize = 4;

/// Closest of `BRUTE_SAMPLES` samples per segment: (distance, parameter).
fn brute_nearest(s: &Spline<Vec2>, q: Vec2) -> (f32, f32) {
    let mut best = (f32::INFINITY, 0.0);
    for (i, b) in s.segments().iter().enumerate() {
        for k in 0..=BRUTE_SAMPLES {
            let x = k as f32 / BRUTE_SAMPLES as f32;
            let d = b.position(x).distance_squared(q);
            if d < best.0 {
                best = (d, i as f32 + x);
            }
        }
    }
    (best.0.sqrt(), best.1)
}

pub fn run() {
    let mut rng = Rng(0x5eed_5914_u64);
    let mut p = Vec2::splat(2048.0);
    let points: Vec<Vec2> = (0..=SEGMENTS)
        .map(|_| {
            p += Vec2::new(rng.f() - 0.5, rng.f() - 0.5) * 120.0;
            p = p.clamp(Vec2::ZERO, Vec2::splat(4096.0));
            p
        })
        .collect();
    let Ok(spline) = Spline::natural(&points) else {
        println!("spline_error: natural spline rejected the random walk");
        return;
    };
    let segments: Vec<CubicBezier<Vec2>> = spline.segments().to_vec();

    // Table build: from_segments is copies + bounds + the arc-length table.
    let builds: Vec<f64> = (0..ROUNDS)
        .map(|_| {
            let segs = segments.clone();
            time(|| {
                black_box(Spline::from_segments(black_box(segs)).ok());
            })
        })
        .collect();
    let natural: Vec<f64> = (0..ROUNDS)
        .map(|_| time(|| drop(black_box(Spline::natural(black_box(&points)).ok()))))
        .collect();

    let len = spline.length();
    let distances: Vec<f32> = (0..QUERIES).map(|_| rng.f() * len).collect();
    let queries: Vec<Vec2> = (0..QUERIES)
        .map(|_| Vec2::new(rng.f(), rng.f()) * 4096.0)
        .collect();
    let small = Spline::natural(&points[..21]).ok();

    // Correctness: ours is never farther than the brute-force sample.
    let mut worse = 0;
    let mut brute_excess = 0.0f32;
    for &q in queries.iter().take(200) {
        let ours = spline.nearest(q).distance;
        let (brute, _) = brute_nearest(&spline, q);
        if ours > brute + 1e-3 {
            worse += 1;
        }
        brute_excess = brute_excess.max(brute - ours);
    }

    let brute_queries = spread_sample(&queries, BRUTE_QUERIES);
    let rounds = interleaved(
        ROUNDS,
        &mut [
            &mut |_| {
                time(|| {
                    for &d in &distances {
                        black_box(spline.param_at_distance(black_box(d)));
                    }
                }) / QUERIES as f64
            },
            &mut |_| {
                time(|| {
                    for &q in &queries {
                        black_box(spline.nearest(black_box(q)));
                    }
                }) / QUERIES as f64
            },
            &mut |_| {
                time(|| {
                    for &q in &brute_queries {
                        black_box(brute_nearest(&spline, black_box(q)));
                    }
                }) / brute_queries.len() as f64
            },
            &mut |_| {
                small.as_ref().map_or(0.0, |s| {
                    time(|| {
                        for &q in &queries {
                            black_box(s.nearest(black_box(q)));
                        }
                    }) / QUERIES as f64
                })
            },
        ],
    );
    let col = |k: usize| rounds.median(k);

    // Every query method, after one warm-up call each: no allocation.
    let mut out = Vec::new();
    spline.flatten(0.25, &mut out);
    let before = allocations();
    let mut sink = 0.0f32;
    for (&d, &q) in distances.iter().zip(&queries).take(500) {
        let t = spline.param_at_distance(d);
        sink += t
            + spline.position_at_distance(d).x
            + spline.tangent_at_distance(d).y
            + spline.normal_at_distance(d).x
            + spline.curvature_at_distance(d)
            + spline.distance_at_param(t)
            + spline.position(t).y
            + spline.derivative(t).x
            + spline.nearest(q).distance
            + spline.winding_number(q) as f32;
    }
    for (s, p) in spline.samples_by_distance(len / 500.0) {
        sink += s + p.x;
    }
    spline.flatten(0.25, &mut out);
    let query_allocs = allocations() - before;
    black_box(sink);

    println!("spline_segments: {SEGMENTS}");
    println!(
        "spline_arclen_build_us_1k_segments: {:.0}",
        median(builds) * 1e6
    );
    println!(
        "spline_natural_build_us_1k_points: {:.0}",
        median(natural) * 1e6
    );
    println!("spline_param_at_distance_ns: {:.0}", col(0) * 1e9);
    println!("spline_nearest_ns: {:.0}", col(1) * 1e9);
    println!("spline_nearest_ns_20_segments: {:.0}", col(3) * 1e9);
    println!("spline_nearest_bruteforce_ns: {:.0}", col(2) * 1e9);
    println!("spline_nearest_bruteforce_samples_per_segment: {BRUTE_SAMPLES}");
    rounds.ratio(2, 1).print("spline_nearest_vs_bruteforce", 0);
    println!("spline_nearest_worse_than_bruteforce: {worse}");
    println!("spline_nearest_bruteforce_max_excess_texels: {brute_excess:.4}");
    println!("spline_query_allocs: {query_allocs}");
    crate::text_path::run();
}
