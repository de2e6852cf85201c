//! Checker `spline`: arbitrary points, tangents, handles and queries (NaN,
//! infinite, huge, tiny, coincident, collinear) through every construction
//! of `diegetic::spline`, in 2D and 3D.
//!
//! 1. Construction never panics; it fails with `NonFinite` exactly when an
//!    input coordinate is NaN or infinite, and otherwise only with the
//!    documented errors for too few points or overflow.
//! 2. On a built spline no query panics, and finite queries return no NaN:
//!    positions, derivatives, unit tangents and normals, curvature,
//!    parameters and distances (inside their ranges), nearest point (not
//!    farther than the start point), flattening, winding number, samples,
//!    rotation-minimising frames (orthonormal), closest approach to a ray.

use arbitrary::{Result, Unstructured};
use diegetic::glam::{Vec2, Vec3};
use diegetic::spline::{
    BezierKnot, CatmullRom, Closure, CubicBezier, MAX_CHORDS_PER_SEGMENT, Spline, SplineError,
    SplinePoint, TangentMode,
};

use super::common::{half, wild_f32};

/// Most points per spline.
const MAX_POINTS: usize = 24;

fn coord(u: &mut Unstructured<'_>, mode: u8, scale: f32) -> Result<f32> {
    let grid = half(u, -8, 8)?;
    Ok(match mode {
        0 => grid,
        1 => grid * scale,
        _ => wild_f32(u, grid * scale)?,
    })
}

fn vec3(u: &mut Unstructured<'_>, mode: u8, scale: f32) -> Result<Vec3> {
    Ok(Vec3::new(
        coord(u, mode, scale)?,
        coord(u, mode, scale)?,
        coord(u, mode, scale)?,
    ))
}

/// Builds one construction from decoded points; also says whether what
/// it passed to the library was all finite.
fn build<P: SplinePoint>(
    u: &mut Unstructured<'_>,
    points: &[P],
    extra: &[P],
) -> Result<(std::result::Result<Spline<P>, SplineError>, bool)> {
    let points_finite = points.iter().all(|p| p.is_finite_point());
    let mut finite = points_finite && extra.iter().all(|p| p.is_finite_point());
    let closure = if u.arbitrary()? {
        Closure::Closed
    } else {
        Closure::Open
    };
    let first = extra.first().copied().unwrap_or(
        points
            .first()
            .copied()
            .unwrap_or(P::from_dvec3(Default::default())),
    );
    let last = extra.last().copied().unwrap_or(first);
    let kind = u.int_in_range(0u8..=8)?;
    if matches!(kind, 0 | 2 | 3 | 4) {
        finite = points_finite;
    } else if kind == 1 {
        finite = points_finite && first.is_finite_point() && last.is_finite_point();
    }
    let r = match kind {
        0 => Spline::natural(points),
        1 => Spline::clamped(points, first, last),
        2 => Spline::closed(points),
        3 => Spline::catmull_rom(points, CatmullRom::Uniform, closure),
        4 => Spline::catmull_rom(points, CatmullRom::Centripetal, closure),
        5 => Spline::hermite(points, extra, closure),
        6 => {
            let modes = [
                TangentMode::Broken,
                TangentMode::Aligned,
                TangentMode::Mirrored,
                TangentMode::Auto,
            ];
            let mut knots = Vec::with_capacity(points.len());
            for (i, &p) in points.iter().enumerate() {
                knots.push(BezierKnot {
                    position: p,
                    in_handle: extra[(i + 1) % extra.len().max(1)],
                    out_handle: extra[i],
                    mode: *u.choose(&modes)?,
                });
            }
            Spline::bezier_path(&knots, closure)
        }
        7 => {
            let segs: Vec<_> = points
                .windows(2)
                .enumerate()
                .map(|(i, w)| CubicBezier::new(w[0], w[0] + extra[i], w[1] - extra[i + 1], w[1]))
                .collect();
            // The sums can overflow: the segments are what the library sees.
            finite = segs.iter().all(CubicBezier::is_finite);
            Spline::from_segments(segs)
        }
        _ => {
            // Disconnected or closed-by-segments input.
            let segs: Vec<_> = points
                .windows(2)
                .enumerate()
                .map(|(i, w)| CubicBezier::new(w[0], extra[i], extra[i + 1], w[1]))
                .collect();
            finite = segs.iter().all(CubicBezier::is_finite);
            Spline::closed_from_segments(segs)
        }
    };
    Ok((r, finite))
}

fn finite_vec<P: SplinePoint>(p: P) -> bool {
    p.is_finite_point()
}

fn unit<P: SplinePoint>(p: P, what: &str) {
    let v = p.to_dvec3();
    assert!(
        v.is_finite() && (v.length() - 1.0).abs() < 1e-3,
        "{what} {v} not unit"
    );
}

/// Queries every generic method with `queries` (raw f32s reused as
/// parameters, distances and point coordinates).
fn query<P: SplinePoint>(s: &Spline<P>, queries: &[f32], points: &[P]) {
    let n = s.segments().len() as f32;
    let len = s.length();
    assert!(len.is_finite() && len >= 0.0, "length {len}");
    let start = s.segments()[0].p0;
    for &q in queries {
        let finite = q.is_finite();
        let p = s.position(q);
        assert!(finite_vec(p), "position({q}) = {p:?}");
        let d = s.derivative(q).to_dvec3();
        let dd = s.second_derivative(q).to_dvec3();
        assert!(!d.is_nan() && !dd.is_nan(), "derivatives at {q}");
        unit(s.tangent(q), "tangent");
        let t = s.param_at_distance(q);
        assert!(
            (0.0..=n).contains(&t),
            "param_at_distance({q}) = {t} outside [0, {n}]"
        );
        let dist = s.distance_at_param(q);
        assert!(
            (0.0..=len * 1.0001 + 1e-30).contains(&dist) || (dist - len).abs() <= len * 1e-5,
            "distance_at_param({q}) = {dist}, length {len}"
        );
        assert!(finite_vec(s.position_at_distance(q)));
        unit(s.tangent_at_distance(q), "tangent_at_distance");
        if finite {
            // Round trip stays on the curve.
            let back = s.position(s.param_at_distance(q));
            assert!(finite_vec(back));
        }
    }
    for (i, w) in queries.chunks(P::DIM).enumerate() {
        if w.len() < P::DIM {
            break;
        }
        let q = P::from_dvec3(diegetic::glam::DVec3::new(
            w[0] as f64,
            w[1] as f64,
            w.get(2).copied().unwrap_or(0.0) as f64,
        ));
        // Also query exactly at the input points (exact ties, zero distance).
        let q = if i % 3 == 2 && !points.is_empty() {
            points[i % points.len()]
        } else {
            q
        };
        let near = s.nearest(q);
        if q.is_finite_point() {
            assert!(
                !near.distance.is_nan() && near.distance >= 0.0,
                "nearest {near:?}"
            );
            assert!(
                finite_vec(near.point) && near.t.is_finite() && near.distance_along.is_finite()
            );
            let to_start = (q.to_dvec3() - start.to_dvec3()).length();
            assert!(
                near.distance as f64 <= to_start * (1.0 + 1e-5) + 1e-30
                    || near.distance == f32::MAX,
                "nearest {} farther than the start {to_start}",
                near.distance
            );
        } else {
            assert_eq!(near.distance, f32::INFINITY);
        }
    }
    let mut out = Vec::new();
    for &tol in queries.iter().take(2) {
        s.flatten(tol, &mut out);
        assert!(out.len() <= s.segments().len() * MAX_CHORDS_PER_SEGMENT + 1);
        assert!(out.iter().all(|&p| finite_vec(p)), "flatten({tol})");
    }
    if let Some(&spacing) = queries.first() {
        for (sd, p) in s.samples_by_distance(spacing).take(64) {
            assert!(sd.is_finite() && finite_vec(p));
        }
    }
}

fn check_2d(s: &Spline<Vec2>, queries: &[f32]) {
    for &q in queries {
        let k = s.curvature(q);
        let kd = s.curvature_at_distance(q);
        assert!(
            k.is_finite() && kd.is_finite(),
            "curvature at {q}: {k}, {kd}"
        );
        unit(s.normal_at_distance(q), "normal_at_distance");
        unit(s.normal(q), "normal");
    }
    for w in queries.chunks(2) {
        if let [x, y] = *w {
            let p = Vec2::new(x, y);
            let wn = s.winding_number(p);
            assert_eq!(s.contains(p), wn != 0);
            if !p.is_finite() {
                assert_eq!(wn, 0);
            }
        }
    }
}

fn check_3d(s: &Spline<Vec3>, queries: &[f32]) {
    let len = s.length();
    let spacing = queries.first().copied().unwrap_or(1.0);
    // Keep the frame count small for fuzzing speed; tiny spacings are
    // exercised through samples_by_distance above.
    let spacing = if spacing.is_finite() && spacing > 0.0 && len / spacing > 300.0 {
        len / 300.0
    } else {
        spacing
    };
    for w in queries.chunks(6) {
        if let [a, b, c, d, e, f] = *w {
            let (o, dir) = (Vec3::new(a, b, c), Vec3::new(d, e, f));
            let valid = o.is_finite() && dir.as_dvec3().try_normalize().is_some();
            match s.closest_to_ray(o, dir) {
                Some(r) => {
                    assert!(valid, "closest_to_ray accepted an invalid ray");
                    assert!(r.point.is_finite() && r.t.is_finite(), "{r:?}");
                    assert!(!r.distance.is_nan() && !r.ray_distance.is_nan(), "{r:?}");
                    assert!(r.distance >= 0.0 && r.ray_distance >= 0.0, "{r:?}");
                }
                None => assert!(!valid, "closest_to_ray rejected a valid ray"),
            }
            let _ = s.ray_tube(o, dir, a);
        }
    }
    let roll: Vec<f32> = queries.iter().skip(1).copied().collect();
    let up = if queries.len() >= 4 {
        Vec3::new(queries[1], queries[2], queries[3])
    } else {
        Vec3::Y
    };
    for frames in [
        s.frames_by_distance(spacing, Some(&roll)),
        s.frames_by_distance_from(spacing, up, None),
    ] {
        assert!(frames.len() >= 2);
        for f in &frames {
            assert!(f.distance.is_finite() && f.position.is_finite(), "{f:?}");
            for v in [f.tangent, f.normal, f.binormal] {
                assert!(v.is_finite() && (v.length() - 1.0).abs() < 1e-3, "{f:?}");
            }
            assert!(f.tangent.dot(f.normal).abs() < 1e-3, "{f:?}");
        }
    }
}

pub fn check(data: &[u8]) {
    let _ = run(data);
}

fn run(data: &[u8]) -> Result<()> {
    let mut u = Unstructured::new(data);
    let three_d: bool = u.arbitrary()?;
    let mode = u.int_in_range(0u8..=2)?;
    let scale = 10f32.powi(u.int_in_range(-30..=30)?);
    let n = u.int_in_range(0..=MAX_POINTS)?;
    let mut pts = Vec::with_capacity(n);
    let mut extra = Vec::with_capacity(n);
    for _ in 0..n {
        // Repeats and collinear runs matter: sometimes copy the previous point.
        let p = if !pts.is_empty() && u.ratio(1, 6)? {
            pts[pts.len() - 1]
        } else {
            vec3(&mut u, mode, scale)?
        };
        pts.push(p);
        extra.push(if u.ratio(1, 5)? {
            Vec3::ZERO
        } else {
            vec3(&mut u, mode, scale)?
        });
    }
    let nq = u.int_in_range(0..=24)?;
    let mut queries = Vec::with_capacity(nq);
    for _ in 0..nq {
        let regular = half(&mut u, -40, 40)? * scale;
        queries.push(wild_f32(&mut u, regular)?);
    }
    if three_d {
        let (r, all_finite) = build(&mut u, &pts, &extra)?;
        check_result(&r, all_finite);
        if let Ok(s) = r {
            query(&s, &queries, &pts);
            check_3d(&s, &queries);
        }
    } else {
        let pts2: Vec<Vec2> = pts.iter().map(|p| p.truncate()).collect();
        let extra2: Vec<Vec2> = extra.iter().map(|p| p.truncate()).collect();
        let (r, finite2) = build(&mut u, &pts2, &extra2)?;
        check_result(&r, finite2);
        if let Ok(s) = r {
            query(&s, &queries, &pts2);
            check_2d(&s, &queries);
        }
    }
    Ok(())
}

fn check_result<P>(r: &std::result::Result<Spline<P>, SplineError>, all_finite: bool) {
    match r {
        Ok(_) => assert!(all_finite, "built from non-finite input"),
        Err(SplineError::NonFinite) => assert!(!all_finite, "NonFinite for finite input"),
        Err(e) => {
            // Too few points, overflow, disconnected segments: finite-input
            // errors only (finiteness is checked first).
            assert!(all_finite, "{e} for non-finite input");
            assert!(!e.to_string().is_empty());
        }
    }
}
