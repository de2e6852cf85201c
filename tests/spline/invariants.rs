//! Spline invariants: derivatives against central finite differences (f32
//! API and the f64 Bezier path), the continuity every construction claims
//! at every joint, Figure 8's observation about F″, and bad input.

use crate::support::{Continuity, KINDS, Kind, extras2, extras3, points2, points3, scale};
use diegetic::glam::{DVec3, Vec2, Vec3};
use diegetic::spline::{
    BezierKnot, CatmullRom, Closure, CubicBezier, Spline, SplineError, SplinePoint, TangentMode,
};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

/// Derivative and second derivative of the f32 API match central
/// differences of the level below within 1e-3 (relative). The five-point
/// central stencil is exact on cubics, so only f32 rounding remains and the
/// step can stay well inside a segment.
fn check_f32_derivatives<P: SplinePoint>(s: &Spline<P>, kind: Kind) {
    let n = s.segments().len();
    let h = 0.05f32;
    let fd = |f: &dyn Fn(f32) -> DVec3, t: f32| {
        (f(t - 2.0 * h) - f(t - h) * 8.0 + f(t + h) * 8.0 - f(t + 2.0 * h)) / (12.0 * h as f64)
    };
    let sc = scale(s);
    for seg in 0..n {
        for &x in &[0.15f32, 0.37, 0.5, 0.85] {
            let t = seg as f32 + x;
            let fd1 = fd(&|t| s.position(t).to_dvec3(), t);
            let d1 = s.derivative(t).to_dvec3();
            let fd2 = fd(&|t| s.derivative(t).to_dvec3(), t);
            let d2 = s.second_derivative(t).to_dvec3();
            assert!(
                (fd1 - d1).length() <= 1e-3 * d1.length().max(sc * 1e-2),
                "{kind:?} t={t}: P' {d1} vs fd {fd1}"
            );
            assert!(
                (fd2 - d2).length() <= 1e-3 * d2.length().max(sc * 1e-2),
                "{kind:?} t={t}: P'' {d2} vs fd {fd2}"
            );
        }
    }
}

/// The f64 Bezier path (segments widened exactly): 1e-7 relative.
fn check_f64_derivatives<P: SplinePoint>(s: &Spline<P>, kind: Kind) {
    let h = 1e-5;
    for b in s.segments() {
        let b: CubicBezier<DVec3> = b.to_dvec3();
        for &x in &[0.0, 0.13, 0.5, 0.77, 1.0] {
            let fd1 = (b.position(x + h) - b.position(x - h)) / (2.0 * h);
            let d1 = b.derivative(x);
            let fd2 = (b.derivative(x + h) - b.derivative(x - h)) / (2.0 * h);
            let d2 = b.second_derivative(x);
            let sc = (b.p0.abs().max(b.p1.abs()).max(b.p2.abs()).max(b.p3.abs()))
                .max_element()
                .max(1.0);
            assert!(
                (fd1 - d1).length() <= 1e-7 * d1.length().max(sc),
                "{kind:?} x={x}"
            );
            assert!(
                (fd2 - d2).length() <= 1e-7 * d2.length().max(sc),
                "{kind:?} x={x}"
            );
        }
    }
}

/// Checks the continuity a construction claims at every joint (and at the
/// seam of a closed curve).
fn check_joints<P: SplinePoint>(s: &Spline<P>, kind: Kind) {
    let segs = s.segments();
    let n = segs.len();
    let joints = if s.is_closed() { n } else { n - 1 };
    let tol = 1e-5 * scale(s);
    for j in 0..joints {
        let (a, b) = (segs[j].to_dvec3(), segs[(j + 1) % n].to_dvec3());
        assert_eq!(a.position(1.0), b.position(0.0), "{kind:?} joint {j}: C0");
        let (da, db) = (a.derivative(1.0), b.derivative(0.0));
        match kind.continuity() {
            Continuity::C0 => {}
            Continuity::G1 => {
                if da.length() > tol && db.length() > tol {
                    let cos = da.normalize().dot(db.normalize());
                    assert!(cos > 1.0 - 1e-6, "{kind:?} joint {j}: G1 {da} vs {db}");
                }
            }
            Continuity::C1 | Continuity::C2 => {
                assert!(
                    (da - db).length() <= tol * 10.0,
                    "{kind:?} joint {j}: C1 {da} vs {db}"
                );
            }
        }
        if kind.continuity() == Continuity::C2 {
            let (sa, sb) = (a.second_derivative(1.0), b.second_derivative(0.0));
            assert!(
                (sa - sb).length() <= tol * 100.0,
                "{kind:?} joint {j}: C2 {sa} vs {sb}"
            );
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 64,
        // Past failures are kept next to this file; by default proptest
        // would keep them in tests/proptest-regressions/, apart from it.
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::default()
    })]

    #[test]
    fn derivatives_and_joints_2d(points in points2(10)) {
        let extra = extras2(&points);
        for kind in KINDS {
            let s = kind.build(&points, &extra);
            check_f32_derivatives(&s, kind);
            check_f64_derivatives(&s, kind);
            check_joints(&s, kind);
        }
    }

    #[test]
    fn derivatives_and_joints_3d(points in points3(8)) {
        let extra = extras3(&points);
        for kind in KINDS {
            let s = kind.build(&points, &extra);
            check_f32_derivatives(&s, kind);
            check_f64_derivatives(&s, kind);
            check_joints(&s, kind);
        }
    }

    /// Interpolating constructions pass through every point exactly.
    #[test]
    fn interpolation_hits_the_points(points in points2(10)) {
        for s in [
            Spline::natural(&points),
            Spline::closed(&points),
            Spline::catmull_rom(&points, CatmullRom::Centripetal, Closure::Open),
            Spline::catmull_rom(&points, CatmullRom::Uniform, Closure::Closed),
        ] {
            let s = s.map_err(|e| TestCaseError::fail(e.to_string()))?;
            for (i, p) in points.iter().enumerate() {
                prop_assert_eq!(s.position(i as f32), *p);
            }
        }
    }
}

/// Figure 8's observation: for the natural C2 spline through points of a
/// function F(x) (equally spaced x), F″ is linear within each segment and
/// continuous across joints, and zero at both ends.
#[test]
fn natural_spline_second_derivative_is_piecewise_linear_and_continuous() {
    let ys = [0.0f32, 2.0, 1.0, 3.5, -1.0, 0.5, 2.5];
    let points: Vec<Vec2> = ys
        .iter()
        .enumerate()
        .map(|(i, &y)| Vec2::new(i as f32, y))
        .collect();
    let s = Spline::natural(&points).expect("valid points");
    let n = s.segments().len();
    // x(t) is linear (equally spaced x), so F″ = y″(t) / x′² with x′ = 1.
    for seg in 0..n {
        let t0 = seg as f32;
        assert!(
            (s.derivative(t0 + 0.3).x - 1.0).abs() < 1e-5,
            "x(t) is linear"
        );
        let f2 = |x: f32| s.second_derivative(t0 + x).y;
        for &x in &[0.1f32, 0.25, 0.5, 0.75, 0.9] {
            let linear = f2(0.0) + (f2(1.0 - 1e-6) - f2(0.0)) * x;
            assert!(
                (f2(x) - linear).abs() < 1e-3,
                "segment {seg}: F'' not linear at {x}"
            );
        }
    }
    for j in 1..n {
        let before = s.second_derivative(j as f32 - 1e-4).y;
        let after = s.second_derivative(j as f32 + 1e-4).y;
        assert!(
            (before - after).abs() < 1e-2,
            "F'' jumps at joint {j}: {before} vs {after}"
        );
    }
    assert!(s.second_derivative(0.0).y.abs() < 1e-4);
    assert!(s.second_derivative(n as f32).y.abs() < 1e-4);
    // And F″ really bends: the test is not vacuous.
    assert!((1..n).any(|j| s.second_derivative(j as f32).y.abs() > 1.0));
}

#[test]
fn bad_input_is_a_typed_error() {
    let p = [Vec2::ZERO, Vec2::new(1.0, 0.0), Vec2::new(1.0, 1.0)];
    let nan = [Vec2::ZERO, Vec2::new(f32::NAN, 0.0), Vec2::ONE];
    let inf = [Vec2::ZERO, Vec2::new(0.0, f32::INFINITY)];
    assert_eq!(Spline::natural(&nan).err(), Some(SplineError::NonFinite));
    assert_eq!(Spline::closed(&inf).err(), Some(SplineError::NonFinite));
    assert_eq!(
        Spline::<Vec2>::natural(&[]).err(),
        Some(SplineError::TooFewPoints)
    );
    assert_eq!(
        Spline::natural(&p[..1]).err(),
        Some(SplineError::TooFewPoints)
    );
    // Coincident points merge; one distinct point is too few.
    assert_eq!(
        Spline::natural(&[p[1]; 5]).err(),
        Some(SplineError::TooFewPoints)
    );
    assert_eq!(
        Spline::closed(&p[..2]).err(),
        Some(SplineError::TooFewPoints)
    );
    assert_eq!(
        Spline::hermite(&p, &p[..2], Closure::Open).err(),
        Some(SplineError::LengthMismatch)
    );
    assert_eq!(
        Spline::clamped(&p, Vec2::NAN, Vec2::ONE).err(),
        Some(SplineError::NonFinite)
    );
    let huge = [
        Vec2::splat(-3e38),
        Vec2::splat(3e38),
        Vec2::new(3e38, -3e38),
    ];
    assert_eq!(Spline::natural(&huge).err(), Some(SplineError::OutOfRange));
    let gap = vec![
        CubicBezier::new(Vec2::ZERO, Vec2::X, Vec2::X, Vec2::ONE),
        CubicBezier::new(Vec2::splat(2.0), Vec2::X, Vec2::X, Vec2::ONE),
    ];
    assert_eq!(
        Spline::from_segments(gap).err(),
        Some(SplineError::Disconnected)
    );
    assert!(Spline::<Vec2>::from_segments(vec![]).is_err());
    for e in [
        SplineError::NonFinite,
        SplineError::TooFewPoints,
        SplineError::OutOfRange,
    ] {
        assert!(!e.to_string().is_empty());
    }
}

/// Coincident points, zero tangents and zero-length curves give finite
/// answers everywhere.
#[test]
fn degenerate_input_never_gives_nan() {
    let p = [
        Vec2::ZERO,
        Vec2::ZERO,
        Vec2::new(3.0, 0.0),
        Vec2::new(3.0, 0.0),
        Vec2::new(3.0, 4.0),
    ];
    let zero = [Vec2::ZERO; 5];
    let splines = [
        Spline::natural(&p).expect("merged"),
        Spline::catmull_rom(&p, CatmullRom::Centripetal, Closure::Open).expect("merged"),
        Spline::hermite(&p, &zero, Closure::Open).expect("zero tangents allowed"),
        Spline::hermite(&zero, &zero, Closure::Closed).expect("a point"),
        Spline::bezier_path(&zero.map(BezierKnot::auto), Closure::Open).expect("a point"),
        Spline::clamped(&p, Vec2::ZERO, Vec2::ZERO).expect("rest at ends"),
    ];
    for s in &splines {
        let len = s.length();
        assert!(len.is_finite());
        for k in -2..=42 {
            let f = k as f32 / 40.0;
            let t = f * s.param_end();
            let d = f * len;
            for v in [
                s.position(t),
                s.tangent(t),
                s.position_at_distance(d),
                s.tangent_at_distance(d),
                s.normal_at_distance(d),
                s.nearest(Vec2::new(f * 7.0, 1.0)).point,
            ] {
                assert!(v.is_finite(), "{v} at {f}");
            }
            assert!((s.tangent_at_distance(d).length() - 1.0).abs() < 1e-5);
            assert!(s.curvature(t).is_finite() && s.curvature_at_distance(d).is_finite());
            assert!(s.param_at_distance(d).is_finite() && s.distance_at_param(t).is_finite());
        }
    }
}

/// NaN and infinite query arguments follow the documented rules.
#[test]
fn nan_queries_follow_the_rules() {
    let open =
        Spline::natural(&[Vec2::ZERO, Vec2::new(10.0, 0.0), Vec2::new(10.0, 10.0)]).expect("valid");
    let closed =
        Spline::closed(&[Vec2::ZERO, Vec2::new(10.0, 0.0), Vec2::new(10.0, 10.0)]).expect("valid");
    for s in [&open, &closed] {
        assert_eq!(s.position(f32::NAN), s.position(0.0));
        assert_eq!(s.param_at_distance(f32::NAN), 0.0);
        assert_eq!(s.position_at_distance(f32::NAN), s.position(0.0));
        let n = s.nearest(Vec2::NAN);
        assert_eq!((n.t, n.distance), (0.0, f32::INFINITY));
    }
    assert_eq!(open.position(f32::INFINITY), open.position(2.0));
    assert_eq!(open.position(f32::NEG_INFINITY), open.position(0.0));
    assert_eq!(open.param_at_distance(1e30), 2.0);
    assert_eq!(closed.position(f32::INFINITY), closed.position(0.0));
    // Closed curves wrap.
    let l = closed.length();
    assert!(
        (closed.position_at_distance(l + 3.0) - closed.position_at_distance(3.0)).length() < 1e-3
    );
    assert!((closed.position(3.5) - closed.position(0.5)).length() < 1e-5);
}

/// On a short segment between long ones the uniform Catmull-Rom curve
/// doubles back on itself; the centripetal one does not.
#[test]
fn centripetal_catmull_rom_does_not_double_back_on_uneven_spacing() {
    let p = [
        Vec2::new(2.0, 0.0),
        Vec2::new(0.0, 5.0),
        Vec2::new(1.0, 5.0),
        Vec2::new(-1.0, 0.0),
    ];
    let uni = Spline::catmull_rom(&p, CatmullRom::Uniform, Closure::Open).expect("valid");
    let cen = Spline::catmull_rom(&p, CatmullRom::Centripetal, Closure::Open).expect("valid");
    // Along the short middle segment the x coordinate must keep increasing;
    // the uniform curve doubles back (a loop), the centripetal one does not.
    let backwards =
        |s: &Spline<Vec2>| (0..=100).any(|k| s.derivative(1.0 + k as f32 / 100.0).x < 0.0);
    assert!(backwards(&uni));
    assert!(!backwards(&cen));
}

#[test]
fn bezier_path_modes_set_the_handles() {
    let knot = |mode| BezierKnot {
        position: Vec3::new(5.0, 0.0, 0.0),
        in_handle: Vec3::new(0.0, 4.0, 0.0),
        out_handle: Vec3::new(2.0, 0.0, 0.0),
        mode,
    };
    let ends = |k| {
        [
            BezierKnot::auto(Vec3::ZERO),
            k,
            BezierKnot::auto(Vec3::new(10.0, 3.0, 1.0)),
        ]
    };
    let get = |mode| {
        let s = Spline::bezier_path(&ends(knot(mode)), Closure::Open).expect("valid");
        let segs = s.segments();
        (segs[0].p2 - segs[0].p3, segs[1].p1 - segs[1].p0)
    };
    assert_eq!(
        get(TangentMode::Broken),
        (Vec3::new(0.0, 4.0, 0.0), Vec3::new(2.0, 0.0, 0.0))
    );
    assert_eq!(
        get(TangentMode::Aligned),
        (Vec3::new(-4.0, 0.0, 0.0), Vec3::new(2.0, 0.0, 0.0))
    );
    assert_eq!(
        get(TangentMode::Mirrored),
        (Vec3::new(-2.0, 0.0, 0.0), Vec3::new(2.0, 0.0, 0.0))
    );
    let (i, o) = get(TangentMode::Auto);
    assert!(i.normalize().dot(o.normalize()) < -0.99999);
}

/// On a circle the curvature is 1 / radius, positive counter-clockwise (in
/// y-up maths), negative clockwise; the normal points at the centre when
/// turning toward it, and tangent and normal are unit and perpendicular.
#[test]
fn curvature_and_normal_on_a_circle() {
    let r = 50.0f32;
    let ccw: Vec<Vec2> = (0..32)
        .map(|i| Vec2::from_angle(i as f32 / 32.0 * std::f32::consts::TAU) * r)
        .collect();
    let cw: Vec<Vec2> = ccw.iter().rev().copied().collect();
    for (points, sign) in [(ccw, 1.0f32), (cw, -1.0)] {
        let s = Spline::closed(&points).expect("valid");
        let len = s.length();
        assert!((len - std::f32::consts::TAU * r).abs() < 1e-3 * len);
        for k in 0..50 {
            let d = len * k as f32 / 50.0;
            let kappa = s.curvature_at_distance(d);
            assert!((kappa - sign / r).abs() < 1e-3 / r * 10.0, "{kappa} at {d}");
            let p = s.position_at_distance(d);
            let t = s.tangent_at_distance(d);
            let n = s.normal_at_distance(d);
            assert!((t.length() - 1.0).abs() < 1e-5 && (n.length() - 1.0).abs() < 1e-5);
            assert!(t.dot(n).abs() < 1e-5);
            // Turning toward the normal (positive) means the normal points inward.
            let inward = (-p).normalize();
            assert!((n * sign).dot(inward) > 0.999, "normal {n} at {p}");
        }
    }
    // Straight: zero curvature, never NaN.
    let line =
        Spline::natural(&[Vec2::ZERO, Vec2::new(5.0, 5.0), Vec2::new(10.0, 10.0)]).expect("valid");
    for k in 0..=10 {
        assert!(line.curvature(k as f32 / 5.0).abs() < 1e-6);
    }
}
