//! Rotation-minimising frames on 3D splines: orthonormal, no twist about the
//! tangent, defined on straight stretches, seams closed on loops, roll per
//! knot.

use crate::support::points3;
use diegetic::glam::Vec3;
use diegetic::spline::{CatmullRom, Closure, Frame, Spline};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

fn check_basis(f: &Frame) {
    for v in [f.tangent, f.normal, f.binormal] {
        assert!(v.is_finite() && (v.length() - 1.0).abs() < 1e-4, "{f:?}");
    }
    assert!(f.tangent.dot(f.normal).abs() < 1e-4, "{f:?}");
    assert!(
        (f.tangent.cross(f.normal) - f.binormal).length() < 1e-4,
        "{f:?}"
    );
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
    fn frames_are_orthonormal_and_do_not_twist(points in points3(7)) {
        let s = Spline::catmull_rom(&points, CatmullRom::Centripetal, Closure::Open)
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        let spacing = s.length() / 200.0;
        let frames = s.frames_by_distance(spacing, None);
        prop_assert_eq!(frames.len(), s.samples_by_distance(spacing).count());
        for f in &frames {
            check_basis(f);
            prop_assert!((f.position - s.position_at_distance(f.distance)).length() < 1e-3 * s.length());
            prop_assert!((f.tangent - s.tangent_at_distance(f.distance)).length() < 1e-3);
        }
        // Rotation-minimising: the normal does not turn about the tangent.
        // (A Frenet frame would spin by the torsion here.)
        // Over a step turning the tangent by θ the minimal rotation moves the
        // normal off the old normal–tangent plane only to second order.
        for w in frames.windows(2) {
            let turn = w[0].tangent.angle_between(w[1].tangent);
            let off = w[1].normal.dot(w[0].binormal).abs();
            prop_assert!(off < 1e-4 + turn * turn, "twist {} over a step turning {}", off, turn);
        }
    }
}

#[test]
fn straight_and_vertical_lines_have_frames() {
    for dir in [
        Vec3::X,
        Vec3::Y,
        Vec3::new(0.0, -1.0, 0.0),
        Vec3::new(1.0, 2.0, 3.0),
    ] {
        let s = Spline::natural(&[Vec3::ZERO, dir * 5.0, dir * 10.0]).expect("valid");
        let frames = s.frames_by_distance(0.5, None);
        for f in &frames {
            check_basis(f);
            assert!((f.normal - frames[0].normal).length() < 1e-5);
        }
        if dir == Vec3::X {
            assert!((frames[0].normal - Vec3::Y).length() < 1e-6);
        }
    }
}

#[test]
fn closed_loop_frames_meet_at_the_seam_with_the_twist_spread_evenly() {
    // A non-planar, non-symmetric loop, whose transported normal comes back twisted.
    let points: Vec<Vec3> = (0..12)
        .map(|i| {
            let a = i as f32 / 12.0 * std::f32::consts::TAU;
            Vec3::new(
                10.0 * a.cos(),
                4.0 * (2.0 * a).sin() + 3.0 * a.sin(),
                10.0 * a.sin() + 2.0 * (3.0 * a).cos(),
            )
        })
        .collect();
    let s = Spline::closed(&points).expect("valid");
    let frames = s.frames_by_distance(s.length() / 300.0, None);
    let (first, last) = (frames[0], frames[frames.len() - 1]);
    assert!((first.position - last.position).length() < 1e-4);
    assert!(
        (first.normal - last.normal).length() < 1e-3,
        "{first:?} vs {last:?}"
    );
    for f in &frames {
        check_basis(f);
    }
    // The same geometry as an open curve gets plain transported frames;
    // the closed one differs from them by a rotation growing linearly with
    // the distance, up to the whole twist at the end.
    let open = Spline::from_segments(s.segments().to_vec()).expect("same segments");
    let plain = open.frames_by_distance(s.length() / 300.0, None);
    assert_eq!(plain.len(), frames.len());
    let angle = |p: &Frame, c: &Frame| {
        p.normal
            .cross(c.normal)
            .dot(p.tangent)
            .atan2(p.normal.dot(c.normal))
    };
    let total = angle(&plain[plain.len() - 1], &last);
    assert!(total.abs() > 0.05, "test loop has no twist: {total}");
    for (p, c) in plain.iter().zip(&frames) {
        let expected = total * p.distance / s.length();
        assert!(
            (angle(p, c) - expected).abs() < 1e-3,
            "at {}: {} vs {expected}",
            p.distance,
            angle(p, c)
        );
    }
}

#[test]
fn roll_rotates_about_the_tangent_at_the_knots() {
    let points = [
        Vec3::ZERO,
        Vec3::new(10.0, 0.0, 0.0),
        Vec3::new(20.0, 0.0, 5.0),
    ];
    let s = Spline::natural(&points).expect("valid");
    let spacing = 0.05;
    let plain = s.frames_by_distance(spacing, None);
    let quarter = std::f32::consts::FRAC_PI_2;
    let rolled = s.frames_by_distance(spacing, Some(&[0.0, quarter]));
    assert_eq!(plain.len(), rolled.len());
    let at_knot = |frames: &[Frame]| {
        let d = s.distance_at_param(1.0);
        *frames
            .iter()
            .min_by(|a, b| (a.distance - d).abs().total_cmp(&(b.distance - d).abs()))
            .expect("frames")
    };
    let (p, r) = (at_knot(&plain), at_knot(&rolled));
    check_basis(&r);
    // Rolled by +90° about the tangent: the normal becomes the binormal.
    assert!((r.normal - p.binormal).length() < 2e-2, "{r:?} vs {p:?}");
    assert!((rolled[0].normal - plain[0].normal).length() < 1e-6);
    // The missing third entry is 0: back to unrolled at the end.
    let (pe, re) = (plain[plain.len() - 1], rolled[rolled.len() - 1]);
    assert!((pe.normal - re.normal).length() < 1e-5);
    // Non-finite roll counts as 0.
    let nan = s.frames_by_distance(spacing, Some(&[f32::NAN, f32::INFINITY, 0.0]));
    assert!(
        nan.iter()
            .zip(&plain)
            .all(|(a, b)| (a.normal - b.normal).length() < 1e-6)
    );
}

#[test]
fn bad_frame_arguments_are_harmless() {
    let s = Spline::natural(&[Vec3::ZERO, Vec3::Y * 3.0, Vec3::new(1.0, 5.0, 0.0)]).expect("valid");
    for spacing in [f32::NAN, 0.0, -2.0, f32::INFINITY] {
        let frames = s.frames_by_distance(spacing, None);
        assert_eq!(frames.len(), 2);
        frames.iter().for_each(check_basis);
    }
    for up in [Vec3::NAN, Vec3::ZERO, Vec3::Y, Vec3::INFINITY] {
        s.frames_by_distance_from(1.0, up, None)
            .iter()
            .for_each(check_basis);
    }
    let point = Spline::hermite(&[Vec3::ONE; 2], &[Vec3::ZERO; 2], Closure::Open).expect("a point");
    point
        .frames_by_distance(1.0, None)
        .iter()
        .for_each(check_basis);
}
