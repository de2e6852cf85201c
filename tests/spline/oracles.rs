//! Spline fast paths against brute-force oracles: arc length against a
//! 10⁶-chord polyline, the inverse by re-measuring, nearest point against
//! dense sampling.

use crate::support::{
    KINDS, Kind, brute_nearest, extras2, extras3, points2, points3, reference_distance,
};
use diegetic::glam::{Vec2, Vec3};
use diegetic::spline::{Spline, SplinePoint};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

fn check_length<P: SplinePoint>(s: &Spline<P>, kind: Kind) {
    let n = s.segments().len() as f64;
    let reference = reference_distance(s, n, 1_000_000);
    let len = s.length() as f64;
    assert!(
        (len - reference).abs() <= 1e-5 * reference,
        "{kind:?}: length {len} vs polyline {reference}"
    );
}

fn check_inverse<P: SplinePoint>(s: &Spline<P>, kind: Kind, fractions: &[f64]) {
    let len = s.length() as f64;
    for &f in fractions {
        let d = (f * len) as f32;
        let t = s.param_at_distance(d) as f64;
        let truth = reference_distance(s, t, 200_000);
        assert!(
            (truth - d as f64).abs() <= 1e-4 * len,
            "{kind:?}: param_at_distance({d}) = {t}, which is at {truth}"
        );
        let p = s.position_at_distance(d).to_dvec3();
        let q = s.position(t as f32).to_dvec3();
        assert!(
            (p - q).length() <= 1e-4 * len,
            "{kind:?}: position_at_distance"
        );
        // And back again.
        let back = s.distance_at_param(t as f32) as f64;
        assert!(
            (back - d as f64).abs() <= 1e-4 * len,
            "{kind:?}: distance_at_param"
        );
    }
}

fn check_nearest<P: SplinePoint>(s: &Spline<P>, kind: Kind, queries: &[P]) {
    let len = s.length() as f64;
    let per = 4000;
    for &q in queries {
        let near = s.nearest(q);
        let (brute, _) = brute_nearest(s, q, per);
        let ours = near.distance as f64;
        // Global: never worse than the dense sampling (up to f32 rounding)...
        assert!(
            ours <= brute + 1e-5 * len.max(1.0),
            "{kind:?}: nearest {ours} but sampling found {brute} for {q:?}"
        );
        // ...and not better than the true minimum, which sampling
        // overestimates by at most half the largest sample gap.
        let gap = len / (s.segments().len() * per) as f64 * 4.0;
        assert!(
            ours >= brute - gap - 1e-5,
            "{kind:?}: {ours} below the curve's minimum {brute}"
        );
        // The answer is self-consistent.
        let p = near.point.to_dvec3();
        assert!(((p - q.to_dvec3()).length() - ours).abs() <= 1e-4 * len.max(1.0));
        assert!((s.position(near.t).to_dvec3() - p).length() <= 1e-4 * len.max(1.0));
        let along = s.distance_at_param(near.t) as f64;
        assert!((near.distance_along as f64 - along).abs() <= 1e-4 * len.max(1.0));
    }
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 24,
        // Past failures are kept next to this file; by default proptest
        // would keep them in tests/proptest-regressions/, apart from it.
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::default()
    })]

    #[test]
    fn length_matches_polyline_2d(points in points2(8)) {
        let extra = extras2(&points);
        for kind in KINDS {
            check_length(&kind.build(&points, &extra), kind);
        }
    }

    #[test]
    fn length_matches_polyline_3d(points in points3(6)) {
        let extra = extras3(&points);
        for kind in [Kind::Natural, Kind::Closed, Kind::CatmullCentripetal, Kind::PathBroken] {
            check_length(&kind.build(&points, &extra), kind);
        }
    }

    #[test]
    fn inverse_lands_at_the_distance(
        points in points2(8),
        fractions in prop::collection::vec(0.0f64..=1.0, 4),
    ) {
        let extra = extras2(&points);
        for kind in KINDS {
            check_inverse(&kind.build(&points, &extra), kind, &fractions);
        }
    }

    #[test]
    fn nearest_is_the_global_minimum_2d(
        points in points2(8),
        queries in prop::collection::vec((-30.0f32..30.0, -30.0f32..30.0), 6),
    ) {
        let extra = extras2(&points);
        let queries: Vec<Vec2> = queries.into_iter().map(Vec2::from).collect();
        for kind in KINDS {
            check_nearest(&kind.build(&points, &extra), kind, &queries);
        }
    }

    #[test]
    fn nearest_is_the_global_minimum_3d(
        points in points3(6),
        queries in prop::collection::vec((-30.0f32..30.0, -30.0f32..30.0, -30.0f32..30.0), 4),
    ) {
        let extra = extras3(&points);
        let queries: Vec<Vec3> = queries.into_iter().map(Vec3::from).collect();
        for kind in [Kind::Natural, Kind::CatmullUniformClosed, Kind::Hermite, Kind::PathMirrored] {
            check_nearest(&kind.build(&points, &extra), kind, &queries);
        }
    }
}

/// A query at the centre of a closed loop has many near-equal local minima:
/// the nearest one must still be the global one.
#[test]
fn nearest_from_the_centre_of_a_wobbly_loop() {
    let points: Vec<Vec2> = (0..24)
        .map(|i| {
            let a = i as f32 / 24.0 * std::f32::consts::TAU;
            Vec2::from_angle(a) * (100.0 + 3.0 * (5.0 * a).sin())
        })
        .collect();
    let s = Spline::closed(&points).expect("valid");
    for q in [
        Vec2::ZERO,
        Vec2::new(1.0, 0.5),
        Vec2::new(-20.0, 7.0),
        Vec2::new(140.0, 3.0),
    ] {
        let (brute, _) = brute_nearest(&s, q, 20_000);
        let near = s.nearest(q);
        assert!(
            (near.distance as f64 - brute).abs() < 1e-3,
            "{q}: {} vs {brute}",
            near.distance
        );
    }
}

/// Even samples by distance are evenly spaced along the curve.
#[test]
fn samples_by_distance_are_even() {
    let points = [
        Vec2::ZERO,
        Vec2::new(50.0, 80.0),
        Vec2::new(100.0, 0.0),
        Vec2::new(300.0, 10.0),
    ];
    let s = Spline::catmull_rom(
        &points,
        diegetic::spline::CatmullRom::Centripetal,
        diegetic::spline::Closure::Open,
    )
    .expect("valid");
    let samples: Vec<(f32, Vec2)> = s.samples_by_distance(7.0).collect();
    let len = s.length();
    assert_eq!(samples.len(), (len / 7.0).ceil() as usize + 1);
    assert_eq!(samples[0], (0.0, points[0]));
    assert_eq!(samples.last().map(|p| p.0), Some(len));
    assert!((samples.last().map(|p| p.1).unwrap_or_default() - points[3]).length() < 1e-3);
    for w in samples.windows(2).take(samples.len() - 2) {
        let truth = reference_distance(&s, s.param_at_distance(w[1].0) as f64, 300_000)
            - reference_distance(&s, s.param_at_distance(w[0].0) as f64, 300_000);
        assert!((truth - 7.0).abs() < 1e-2, "gap {truth}");
    }
    // Bad spacing: just the ends.
    assert_eq!(s.samples_by_distance(f32::NAN).count(), 2);
    assert_eq!(s.samples_by_distance(-1.0).count(), 2);
    assert!(s.samples_by_distance(1e-30).count() <= diegetic::spline::MAX_SAMPLES + 2);
}

/// Winding number of a polygon (the oracle), crossing rule.
fn polygon_winding(poly: &[Vec2], q: Vec2) -> i32 {
    let (qx, qy) = (q.x as f64, q.y as f64);
    let mut w = 0;
    for i in 0..poly.len() {
        let a = poly[i].as_dvec2();
        let b = poly[(i + 1) % poly.len()].as_dvec2();
        let side = (b.x - a.x) * (qy - a.y) - (b.y - a.y) * (qx - a.x);
        if a.y <= qy && qy < b.y && side > 0.0 {
            w += 1;
        } else if b.y <= qy && qy < a.y && side < 0.0 {
            w -= 1;
        }
    }
    w
}

/// The dense polygon of a curve: 2000 chords per segment, closed.
fn dense_polygon(s: &Spline<Vec2>) -> Vec<Vec2> {
    let mut poly = Vec::new();
    for b in s.segments() {
        for k in 0..2000 {
            poly.push(b.position(k as f32 / 2000.0));
        }
    }
    if !s.is_closed() {
        poly.push(s.segments()[s.segments().len() - 1].p3);
    }
    poly
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 24,
        // Past failures are kept next to this file; by default proptest
        // would keep them in tests/proptest-regressions/, apart from it.
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::default()
    })]

    #[test]
    fn winding_number_matches_dense_polygon(
        points in points2(8),
        queries in prop::collection::vec((-25.0f32..25.0, -25.0f32..25.0), 40),
    ) {
        let extra = extras2(&points);
        for kind in KINDS {
            let s = kind.build(&points, &extra);
            let poly = dense_polygon(&s);
            for &(x, y) in &queries {
                let q = Vec2::new(x, y);
                // Within a hair of the curve either answer is right.
                if s.distance_to(q) < 1e-3 {
                    continue;
                }
                let w = s.winding_number(q);
                prop_assert_eq!(w, polygon_winding(&poly, q), "{:?} at {}", kind, q);
                prop_assert_eq!(s.contains(q), w != 0);
            }
        }
    }

    #[test]
    fn flatten_stays_within_tolerance(points in points2(6), fine in any::<bool>()) {
        let tol = if fine { 0.02f32 } else { 0.5 };
        let extra = extras2(&points);
        let mut poly = Vec::new();
        for kind in KINDS {
            let s = kind.build(&points, &extra);
            s.flatten(tol, &mut poly);
            let mut edges: Vec<(Vec2, Vec2)> = poly.windows(2).map(|w| (w[0], w[1])).collect();
            if s.is_closed() {
                edges.push((poly[poly.len() - 1], poly[0]));
            } else {
                prop_assert_eq!(poly[poly.len() - 1], s.segments()[s.segments().len() - 1].p3);
            }
            prop_assert_eq!(poly[0], s.segments()[0].p0);
            for &v in &poly {
                prop_assert!(s.distance_to(v) < 1e-3, "{:?}: vertex {} off the curve", kind, v);
            }
            let to_poly = |p: Vec2| {
                edges.iter().map(|&(a, b)| {
                    let ab = b - a;
                    let h = if ab.length_squared() > 0.0 { ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0) } else { 0.0 };
                    (a + ab * h).distance(p)
                }).fold(f32::INFINITY, f32::min)
            };
            for b in s.segments() {
                for k in 0..=64 {
                    let p = b.position(k as f32 / 64.0);
                    let d = to_poly(p);
                    prop_assert!(d <= tol * 1.001 + 1e-4, "{:?}: {} is {} from the polyline", kind, p, d);
                }
            }
        }
    }
}

#[test]
fn flatten_bad_tolerances_are_bounded() {
    let s =
        Spline::natural(&[Vec2::ZERO, Vec2::new(10.0, 5.0), Vec2::new(20.0, 0.0)]).expect("valid");
    let mut out = vec![Vec2::NAN; 3];
    s.flatten(f32::INFINITY, &mut out);
    assert_eq!(out.len(), 3);
    for tol in [f32::NAN, 0.0, -1.0, 1e-30] {
        s.flatten(tol, &mut out);
        assert_eq!(out.len(), 2 * diegetic::spline::MAX_CHORDS_PER_SEGMENT + 1);
        assert!(out.iter().all(|p| p.is_finite()));
    }
}

#[test]
fn winding_orientation_and_bad_points() {
    let square = [
        Vec2::ZERO,
        Vec2::new(10.0, 0.0),
        Vec2::new(10.0, 10.0),
        Vec2::new(0.0, 10.0),
    ];
    let ccw = Spline::closed(&square).expect("valid");
    let rev: Vec<Vec2> = square.iter().rev().copied().collect();
    let cw = Spline::closed(&rev).expect("valid");
    let c = Vec2::splat(5.0);
    assert_eq!(ccw.winding_number(c), 1);
    assert_eq!(cw.winding_number(c), -1);
    assert!(ccw.contains(c) && cw.contains(c));
    assert!(!ccw.contains(Vec2::new(30.0, 5.0)));
    assert_eq!(ccw.winding_number(Vec2::NAN), 0);
    assert_eq!(ccw.winding_number(Vec2::INFINITY), 0);
}

/// Regression: a sharp turn puts a local maximum and the true minimum of
/// the distance within 1/16 of a segment of each other; a fixed sample grid
/// missed the minimum (found 0.02 for a point on the curve).
#[test]
fn nearest_finds_points_on_a_sharp_turn() {
    let points = [
        Vec2::new(0.0, 0.0),
        Vec2::new(0.0, 5.5),
        Vec2::new(-0.5, -0.5),
    ];
    let extra = extras2(&points);
    for kind in [Kind::PathBroken, Kind::PathAligned] {
        let s = kind.build(&points, &extra);
        for k in 0..=400 {
            let t = k as f32 / 200.0;
            let p = s.position(t);
            let d = s.distance_to(p);
            assert!(d < 1e-4, "{kind:?}: point at t={t} is {d} from the curve");
        }
    }
}

/// Regression: three nearly collinear points make curves that run out and
/// back along a line (cusps, zero speed). Arc length missed the speed's kink
/// (4e-3 off in 56) and nearest took a zero-speed end for a minimum.
#[test]
fn cusps_from_collinear_points() {
    let points = [
        Vec2::new(-19.0, 16.5),
        Vec2::new(-18.0, 15.5),
        Vec2::new(-1.0, -1.5),
    ];
    let extra = extras2(&points);
    for kind in KINDS {
        let s = kind.build(&points, &extra);
        check_length(&s, kind);
        check_inverse(&s, kind, &[0.1, 0.33, 0.5, 0.9]);
        check_nearest(
            &s,
            kind,
            &[Vec2::new(-29.582869, 7.303458), Vec2::new(-20.0, 17.5)],
        );
    }
}

/// Brute-force closest approach of a ray (origin, unit dir) to the curve.
fn brute_ray(s: &Spline<Vec3>, o: Vec3, d: Vec3, per: usize) -> f64 {
    let (o, d) = (o.as_dvec3(), d.as_dvec3().normalize());
    let mut best = f64::INFINITY;
    for b in s.segments() {
        let b = b.to_dvec3();
        for k in 0..=per {
            let w = b.position(k as f64 / per as f64) - o;
            let t = w.dot(d).max(0.0);
            best = best.min((w - d * t).length());
        }
    }
    best
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 32,
        // Past failures are kept next to this file; by default proptest
        // would keep them in tests/proptest-regressions/, apart from it.
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::default()
    })]

    #[test]
    fn closest_to_ray_is_the_global_minimum(
        points in points3(6),
        rays in prop::collection::vec(
            ((-40.0f32..40.0, -40.0f32..40.0, -40.0f32..40.0), (-1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0)),
            4,
        ),
    ) {
        let extra = extras3(&points);
        for kind in [Kind::Natural, Kind::CatmullCentripetalClosed, Kind::PathBroken] {
            let s = kind.build(&points, &extra);
            let len = s.length() as f64;
            for &(o, d) in &rays {
                let (o, d) = (Vec3::from(o), Vec3::from(d));
                let Some(a) = s.closest_to_ray(o, d) else {
                    prop_assert!(d.length() == 0.0);
                    continue;
                };
                let brute = brute_ray(&s, o, d, 4000);
                let ours = a.distance as f64;
                prop_assert!(ours <= brute + 1e-5 * len, "{:?}: {} vs brute {}", kind, ours, brute);
                prop_assert!(ours >= brute - len / (s.segments().len() as f64 * 1000.0) - 1e-5);
                // Self-consistent: the point is on the curve and at that distance from the ray.
                prop_assert!((s.position(a.t) - a.point).length() < 1e-3 * len as f32);
                let foot = o + d.normalize() * a.ray_distance;
                prop_assert!(((foot - a.point).length() - a.distance).abs() < 1e-3 * (len as f32).max(1.0));
                prop_assert_eq!(s.ray_tube(o, d, a.distance + 1e-3).is_some(), true);
                prop_assert!(s.ray_tube(o, d, a.distance * 0.9 - 1e-3).is_none());
            }
        }
    }
}

#[test]
fn ray_queries_reject_bad_rays() {
    let s = Spline::natural(&[
        Vec3::ZERO,
        Vec3::new(5.0, 1.0, 0.0),
        Vec3::new(9.0, 0.0, 3.0),
    ])
    .expect("valid");
    assert!(s.closest_to_ray(Vec3::NAN, Vec3::X).is_none());
    assert!(s.closest_to_ray(Vec3::ZERO, Vec3::ZERO).is_none());
    assert!(s.closest_to_ray(Vec3::ZERO, Vec3::INFINITY).is_none());
    assert!(
        s.ray_tube(Vec3::new(0.0, 5.0, 0.0), Vec3::NEG_Y, f32::NAN)
            .is_none()
    );
    // Straight down through the start: hit at distance 5 along the ray.
    let hit = s
        .ray_tube(Vec3::new(0.0, 5.0, 0.0), Vec3::NEG_Y * 3.0, 0.1)
        .expect("hits");
    assert!(
        hit.distance < 1e-4 && (hit.ray_distance - 5.0).abs() < 1e-4,
        "{hit:?}"
    );
    // Pointing away: the nearest ray point is its origin.
    let away = s
        .closest_to_ray(Vec3::new(0.0, 5.0, 0.0), Vec3::Y)
        .expect("valid ray");
    assert_eq!(away.ray_distance, 0.0);
}
