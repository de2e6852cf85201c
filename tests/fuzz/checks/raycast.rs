//! Checker `raycast`: random meshes (NaN, infinite, huge and tiny
//! coordinates, repeated / collinear vertices, out-of-range indices) and rays
//! (invalid, axis-aligned, grazing, aimed exactly at vertices and edges).
//!
//! 1. `MeshSurface::new` returns exactly the documented error for bad buffers
//!    and never panics; invalid rays never hit.
//! 2. **Mirror oracle** (no transform): a brute-force loop over every triangle
//!    with a bit-for-bit copy of the library's f32 Möller–Trumbore must find
//!    the same closest distance as the BVH traversal — any difference is the
//!    BVH culling a triangle it must not cull.
//! 3. **Exact oracle**: the same brute force in f64. Where the f32 answer is
//!    well-conditioned (barycentric error bound small, see [`Bounds`]) the
//!    hit/miss decision and the distance must agree within that bound.
//!    Near edges and near-ties either answer is right.

// NaN-rejecting negated comparisons, as in the library code mirrored here.
#![allow(
    clippy::neg_cmp_op_on_partial_ord,
    reason = "a negated comparison also rejects NaN"
)]

use arbitrary::{Result, Unstructured};
use diegetic::glam::{DMat4, DVec3, Mat4, Quat, Vec2, Vec3, Vec3A};
use diegetic::{MeshError, MeshSurface, Ray, SurfaceRaycaster};

use super::common::{half, wild_f32};

#[path = "../../support/point_triangle.rs"]
mod point_triangle;
use point_triangle::point_triangle_distance;

#[derive(Debug)]
struct Input {
    positions: Vec<Vec3>,
    uvs: Vec<Vec2>,
    indices: Vec<u32>,
    model: Option<Mat4>,
    two_sided: bool,
    rays: Vec<Ray>,
}

fn vec3(u: &mut Unstructured<'_>, mode: u8, scale: f32, center: Vec3) -> Result<Vec3> {
    let mut c = [0.0; 3];
    for x in &mut c {
        let grid = half(u, -4, 4)?;
        *x = match mode {
            0 => grid,
            1 => grid * scale,
            _ => wild_f32(u, grid * scale)?,
        };
    }
    Ok(Vec3::from(c) + center)
}

fn decode(data: &[u8]) -> Result<Input> {
    let mut u = Unstructured::new(data);
    // 0: small grid (exact ties, shared edges), 1: one scale from 1e-30 to
    // 1e30, 2: scaled grid with specials and raw bits sprinkled in.
    let mode = u.int_in_range(0u8..=2)?;
    let scale = 10f32.powi(u.int_in_range(-30..=30)?);
    let center = if u.ratio(1, 4)? {
        vec3(&mut u, 1, scale * 10.0, Vec3::ZERO)?
    } else {
        Vec3::ZERO
    };
    let n = u.int_in_range(0..=40)?;
    let mut positions = Vec::with_capacity(n);
    let mut uvs = Vec::with_capacity(n);
    for _ in 0..n {
        positions.push(vec3(&mut u, mode, scale, center)?);
        let uv = Vec2::new(half(&mut u, -2, 4)? / 2.0, half(&mut u, -2, 4)? / 2.0);
        uvs.push(if mode == 2 && u.ratio(1, 16)? {
            Vec2::new(wild_f32(&mut u, uv.x)?, uv.y)
        } else {
            uv
        });
    }
    if u.ratio(1, 32)? {
        uvs.pop();
    }
    let tris = u.int_in_range(0..=48)?;
    let mut indices = Vec::with_capacity(tris * 3);
    let bound = (n as u32).max(1) + u32::from(u.ratio(1, 16)?);
    for _ in 0..tris * 3 {
        indices.push(u32::from(u.arbitrary::<u8>()?) % bound);
    }
    if u.ratio(1, 32)? {
        indices.pop();
    }
    let model = if u.ratio(1, 4)? {
        // Well-conditioned placements only: the exact oracle's error bound
        // assumes the inverse is accurate to a few ulps.
        let s = *u.choose(&[0.5f32, 1.0, 2.0, -1.0, 3.0])?;
        let s2 = *u.choose(&[1.0f32, 2.0, -0.5])?;
        let angle = half(&mut u, -3, 3)?;
        let t = vec3(&mut u, 1, scale, Vec3::ZERO)?;
        Some(Mat4::from_scale_rotation_translation(
            Vec3::new(s, s * s2, s),
            Quat::from_rotation_y(angle),
            t,
        ))
    } else {
        None
    };
    let two_sided = !u.ratio(1, 4)?;
    let nrays = u.int_in_range(1..=8)?;
    let mut rays = Vec::with_capacity(nrays);
    for _ in 0..nrays {
        let origin = vec3(&mut u, mode.max(1), scale * 3.0, center)?;
        let dir = match u.int_in_range(0u8..=3)? {
            // Aimed at a point of a triangle given by grid barycentrics
            // (vertices and edges exactly, interior points, just outside).
            0 | 1 if !positions.is_empty() => {
                let k = u.int_in_range(0..=2)?;
                let w = [
                    f32::from(u.int_in_range(-1i8..=5)?) / 4.0,
                    f32::from(u.int_in_range(-1i8..=5)?) / 4.0,
                ];
                let pick = |u: &mut Unstructured<'_>| -> Result<Vec3> {
                    let i = u.choose_index(positions.len())?;
                    Ok(positions[i])
                };
                let (a, b, c) = (pick(&mut u)?, pick(&mut u)?, pick(&mut u)?);
                let target = a + (b - a) * w[0] + (c - a) * w[1] * (k as f32 / 2.0);
                let target = model.map_or(target, |m| m.transform_point3(target));
                target - origin
            }
            2 => {
                // Axis-aligned and near-axis directions.
                let mut d = Vec3::ZERO;
                d[u.int_in_range(0..=2)?] = if u.arbitrary()? { 1.0 } else { -1.0 };
                let tilt = *u.choose(&[0.0f32, 1e-9, 1e-4])?;
                d + vec3(&mut u, 1, tilt, Vec3::ZERO)?
            }
            _ => vec3(&mut u, mode.max(1), 1.0, Vec3::ZERO)?,
        };
        rays.push(Ray::new(origin, dir));
    }
    Ok(Input {
        positions,
        uvs,
        indices,
        model,
        two_sided,
        rays,
    })
}

/// The error `MeshSurface::new` documents for these buffers, in its order of checks.
fn expected_error(input: &Input) -> Option<&'static str> {
    let n = input.positions.len();
    if input.uvs.len() != n {
        Some("UvCountMismatch")
    } else if !input.indices.len().is_multiple_of(3) {
        Some("IndexCountNotMultipleOf3")
    } else if input.positions.iter().any(|p| !p.is_finite())
        || input.uvs.iter().any(|p| !p.is_finite())
    {
        Some("NonFinite")
    } else if input.indices.iter().any(|&i| i as usize >= n) {
        Some("IndexOutOfRange")
    } else {
        None
    }
}

fn error_name(e: &MeshError) -> &'static str {
    match e {
        MeshError::UvCountMismatch { .. } => "UvCountMismatch",
        MeshError::IndexCountNotMultipleOf3 { .. } => "IndexCountNotMultipleOf3",
        MeshError::NonFinite { .. } => "NonFinite",
        MeshError::IndexOutOfRange { .. } => "IndexOutOfRange",
        _ => "other",
    }
}

/// Decodes `data`, builds the mesh and casts every ray; panics on any
/// disagreement with the oracles.
pub fn check(data: &[u8]) {
    let Ok(input) = decode(data) else {
        return;
    };
    super::common::debug_input(&input);
    let built = MeshSurface::new(&input.positions, &input.uvs, &input.indices);
    let mesh = match (built, expected_error(&input)) {
        (Ok(m), None) => m,
        (Err(e), Some(want)) => {
            assert_eq!(error_name(&e), want, "wrong error {e}");
            // The error must render (Display) without panicking.
            let _ = e.to_string();
            return;
        }
        (Ok(_), Some(want)) => panic!("bad mesh accepted, expected {want}"),
        (Err(e), None) => panic!("valid mesh rejected: {e}"),
    };
    let faces = if input.two_sided {
        diegetic::HitFaces::Both
    } else {
        diegetic::HitFaces::FrontOnly
    };
    let mesh = mesh.with_hit_faces(faces);
    let mesh = match input.model {
        Some(m) => match mesh.with_transform(m) {
            Ok(mesh) => mesh,
            Err(e) => panic!("well-conditioned transform rejected: {e}"),
        },
        None => mesh,
    };
    let tris: Vec<[Vec3; 3]> = input
        .indices
        .chunks_exact(3)
        .map(|c| [c[0], c[1], c[2]].map(|i| input.positions[i as usize]))
        .collect();
    for ray in &input.rays {
        let ours = mesh.cast(ray);
        if !ray.is_valid() {
            assert!(ours.is_none(), "invalid ray {ray:?} hit");
            continue;
        }
        if let Some(h) = &ours {
            assert!(
                h.distance >= 0.0 && h.distance.is_finite(),
                "distance {} for {ray:?}",
                h.distance
            );
            assert!(h.barycentric.is_finite(), "barycentric {h:?}");
            let tri = h.triangle.expect("mesh hits name their triangle") as usize;
            assert!(tri < tris.len(), "triangle {tri} out of range");
        }
        if input.model.is_none() {
            mirror_check(&tris, input.two_sided, ray, ours.as_ref());
        }
        exact_check(&tris, &input, ray, ours.as_ref());
        project_check(&mesh, &tris, &input, ray.origin());
    }
    poke_check(mesh, &input);
}

/// Fingertips poking a panel on the mesh along each ray (approach, touch,
/// push through, withdraw): no panic, finite distances, and every press
/// ends once the hands leave.
fn poke_check(mesh: MeshSurface, input: &Input) {
    use diegetic::{Panel, Size, Ui};
    let mut ui = Ui::new(Size::new(64.0, 64.0));
    ui.set_root(diegetic_widgets::Button::new("poke"));
    let mut panel = Panel::new(ui, mesh);
    for (i, ray) in input.rays.iter().enumerate().take(8) {
        let finger = diegetic::PointerId(10 + (i % 3) as u32);
        let d = panel.cast(ray).map_or(1.0, |h| h.distance);
        for t in [
            0.0,
            d - 0.05,
            d - 0.004,
            d + 0.01,
            d - 0.002,
            d - 0.03,
            d + 0.5,
        ] {
            let out = panel.pointer_poke(finger, ray.at(t));
            if let Some(dist) = out.distance {
                assert!(dist.is_finite(), "poke distance {dist}");
            }
        }
    }
    for k in 0..3 {
        let finger = diegetic::PointerId(10 + k);
        panel.pointer_poke(finger, Vec3::NAN);
        assert!(
            panel.ui().pressed(finger).is_none(),
            "a lost finger still presses"
        );
    }
}

/// `project` never panics, answers within its limit, and (for moderate
/// coordinates) agrees with the nearest of all non-degenerate triangles.
fn project_check(mesh: &MeshSurface, tris: &[[Vec3; 3]], input: &Input, q: Vec3) {
    let Some(hit) = mesh.project(q, f32::INFINITY) else {
        return;
    };
    assert!(hit.distance >= 0.0, "negative distance {hit:?}");
    let model = input.model.unwrap_or(diegetic::glam::Mat4::IDENTITY);
    let moderate = |p: Vec3| p.is_finite() && p.abs().max_element() < 1e4;
    if !moderate(q)
        || tris.iter().flatten().any(|p| !moderate(*p))
        || input
            .model
            .is_some_and(|m| !m.is_finite() || m.abs_diff_eq(diegetic::glam::Mat4::ZERO, 1e-3))
    {
        return;
    }
    let brute = tris
        .iter()
        .filter(|t| !is_degenerate(t[0], t[1], t[2]))
        .map(|t| {
            // In f64, as the library measures: rounding a far corner to
            // f32 tilts a needle's plane by more than the tolerance.
            let [a, b, c] = t.map(|p| model.as_dmat4().transform_point3(p.as_dvec3()));
            point_triangle_distance(q.as_dvec3(), a, b, c)
        })
        .fold(f64::INFINITY, f64::min);
    if brute.is_finite() && brute < 1e4 {
        let tol = 1e-3 * (1.0 + brute);
        assert!(
            (f64::from(hit.distance) - brute).abs() <= tol,
            "project {} vs nearest triangle {brute} at {q}",
            hit.distance
        );
    }
}

// ----- mirror oracle: the library's f32 arithmetic, no BVH -------------------

const MAX_SLACK: f32 = 1e-3;

/// Bit-for-bit copy of the library's degenerate-triangle rule.
fn is_degenerate(a: Vec3, b: Vec3, c: Vec3) -> bool {
    let e1 = b - a;
    let e2 = c - a;
    let cross = e1.cross(e2).length();
    let scale = e1.length() * e2.length();
    !(cross > 1e-6 * scale) || !cross.is_finite() || !scale.is_finite()
}

/// Bit-for-bit copy of the library's triangle test (returns `t`).
fn intersect32(
    tri: &[Vec3; 3],
    origin: Vec3A,
    dir: Vec3A,
    t_max: f32,
    two_sided: bool,
) -> Option<f32> {
    let v0 = Vec3A::from(tri[0]);
    let e1 = Vec3A::from(tri[1] - tri[0]);
    let e2 = Vec3A::from(tri[2] - tri[0]);
    let pvec = dir.cross(e2);
    let det = e1.dot(pvec);
    let front = det > 0.0;
    if det == 0.0 || (!two_sided && !front) {
        return None;
    }
    let inv_det = 1.0 / det;
    let tvec = origin - v0;
    let u = tvec.dot(pvec) * inv_det;
    if !(-MAX_SLACK..=1.0 + MAX_SLACK).contains(&u) {
        return None;
    }
    let qvec = tvec.cross(e1);
    let v = dir.dot(qvec) * inv_det;
    if !(u >= 0.0 && v >= 0.0 && u + v <= 1.0) {
        let l1 = |a: Vec3A| a.abs().element_sum();
        let slack =
            (f32::EPSILON * l1(tvec) * (l1(pvec) + l1(qvec)) * inv_det.abs()).min(MAX_SLACK);
        if !(u >= -slack && v >= -slack && u + v <= 1.0 + slack) {
            return None;
        }
    }
    let t = e2.dot(qvec) * inv_det;
    (t >= 0.0 && t < t_max).then_some(t)
}

/// Whether the BVH may legitimately miss the point `o + t·d` of `tri`: its box
/// tests round (min − o)·(1/d) with an error of a few ulps of `|o| + t`, so a
/// hit point closer than that to the triangle's bounding box faces (or,
/// for rays from far away, a "hit" that is rounding noise outside the box)
/// is not the BVH's to find. Everything deeper inside must be found.
fn box_ambiguous(tri: &[Vec3; 3], o: Vec3, d: Vec3, t: f32) -> bool {
    let (o, d, t) = (o.as_dvec3(), d.as_dvec3(), f64::from(t));
    let q = o + d * t;
    let margin = 16.0 * f64::from(f32::EPSILON) * (o.abs().max_element() + t.abs());
    let lo = tri[0].min(tri[1]).min(tri[2]).as_dvec3() + margin;
    let hi = tri[0].max(tri[1]).max(tri[2]).as_dvec3() - margin;
    !(q.cmpge(lo).all() && q.cmple(hi).all())
}

fn mirror_check(
    tris: &[[Vec3; 3]],
    two_sided: bool,
    ray: &Ray,
    ours: Option<&diegetic::SurfaceHit>,
) {
    let o = ray.origin();
    let d = ray.direction();
    let len = d.length();
    if !o.is_finite() || !(len > 0.0) || !len.is_finite() {
        assert!(ours.is_none());
        return;
    }
    let dir = d / len;
    let mut best = f32::INFINITY;
    let mut best_tri = None;
    for (i, tri) in tris.iter().enumerate() {
        if is_degenerate(tri[0], tri[1], tri[2]) {
            continue;
        }
        if let Some(t) = intersect32(tri, o.into(), dir.into(), best, two_sided) {
            best = t;
            best_tri = Some(i);
        }
    }
    // The BVH runs the same triangle test, so it can only miss triangles.
    let ours_t = ours.map_or(f32::INFINITY, |h| h.distance);
    if let Some(h) = ours {
        assert!(
            best_tri.is_some() && h.distance >= best / len,
            "BVH hit at {} where brute force has {best} for {ray:?}",
            h.distance
        );
    }
    if let Some(i) = best_tri
        && ours_t != best / len
    {
        assert!(
            box_ambiguous(&tris[i], o, dir, best),
            "BVH missed triangle {i} at t = {best} (BVH: {ours_t}) for {ray:?}"
        );
    }
}

// ----- exact oracle: f64 Möller–Trumbore with error bounds ---------------------

/// The f32 computation's error bounds for one ray–triangle pair, derived from
/// the magnitudes that enter Möller–Trumbore: `k · ε₃₂ · (|o| + |v₀| + …)`
/// times the condition number `|e₁||e₂| / |det|` (grazing rays and thin
/// triangles make it large).
struct Bounds {
    /// Absolute error of each barycentric weight.
    bary: f64,
    /// Absolute error of the ray parameter, world units.
    t: f64,
}

/// Conservative factor over the number of rounded operations (transforms,
/// normalisation, cross and dot products).
const K: f64 = 64.0;

struct Exact {
    t: f64,
    /// Smallest barycentric weight (negative: outside).
    min_bary: f64,
    bounds: Bounds,
}

fn exact_tri(tri: &[Vec3; 3], o: DVec3, d: DVec3, o32_mag: f64) -> Option<Exact> {
    let v0 = tri[0].as_dvec3();
    let e1 = tri[1].as_dvec3() - v0;
    let e2 = tri[2].as_dvec3() - v0;
    let pvec = d.cross(e2);
    let det = e1.dot(pvec);
    if det == 0.0 {
        return None;
    }
    let tvec = o - v0;
    let u = tvec.dot(pvec) / det;
    let qvec = tvec.cross(e1);
    let v = d.dot(qvec) / det;
    let t = e2.dot(qvec) / det;
    let eps = f32::EPSILON as f64;
    // Rounding of o - v0 is relative to |o| + |v0|, not to |tvec|.
    let mag = o32_mag + v0.length() + tvec.length();
    let cond = e1.length() * e2.length() / det.abs();
    // Two sources: rounding of tvec (|o| + |v0|), and the direction's own
    // rounding (normalisation, transform), which moves det — and so every
    // weight — by a relative eps·cond (rays grazing the plane).
    let bary = K
        * eps
        * (mag * (e1.length() + e2.length()) / det.abs() + cond * (1.0 + u.abs() + v.abs()));
    let t_err = K * eps * cond * (mag + t.abs() + e1.length() + e2.length());
    Some(Exact {
        t,
        min_bary: u.min(v).min(1.0 - u - v),
        bounds: Bounds { bary, t: t_err },
    })
}

fn exact_check(tris: &[[Vec3; 3]], input: &Input, ray: &Ray, ours: Option<&diegetic::SurfaceHit>) {
    let model = input.model.map_or(DMat4::IDENTITY, |m| m.as_dmat4());
    let inv = model.inverse();
    let wo = ray.origin().as_dvec3();
    let wd = ray.direction().as_dvec3();
    let o = inv.transform_point3(wo);
    let d0 = inv.transform_vector3(wd);
    let len = d0.length();
    if !(len > 0.0) || !o.is_finite() {
        return;
    }
    let d = d0 / len;
    let o32_mag = o.length() + wo.length();
    // Products in f32 over- or underflow outside roughly 1e±18 (squares of
    // coordinates) — there the f32 answer is not comparable to the exact one;
    // the mirror oracle still covers the BVH.
    let in_range = |x: f64| x == 0.0 || (1e-15..=1e15).contains(&x.abs());
    if !in_range(o32_mag) {
        return;
    }
    let mut robust_best: Option<(usize, f64, f64)> = None; // (tri, t, t_err)
    let mut info: Vec<Option<Exact>> = Vec::with_capacity(tris.len());
    for (i, tri) in tris.iter().enumerate() {
        if is_degenerate(tri[0], tri[1], tri[2])
            || tri
                .iter()
                .any(|p| !p.is_finite() || p.abs().max_element() > 1e15)
        {
            info.push(None);
            continue;
        }
        let Some(ex) = exact_tri(tri, o, d, o32_mag) else {
            info.push(None);
            continue;
        };
        let (e1, e2) = (tri[1] - tri[0], tri[2] - tri[0]);
        let tiny = |e: Vec3| e != Vec3::ZERO && e.abs().max_element() < 1e-15;
        let comparable = ex.bounds.bary < 1e-4 && !tiny(e1) && !tiny(e2);
        let facing = input.two_sided || {
            let det = (tri[1] - tri[0])
                .as_dvec3()
                .dot(d.cross((tri[2] - tri[0]).as_dvec3()));
            det > 0.0
        };
        if comparable
            && facing
            && ex.min_bary > ex.bounds.bary + f64::from(MAX_SLACK)
            && ex.t > ex.bounds.t
            && robust_best.is_none_or(|(_, t, _)| ex.t < t)
        {
            robust_best = Some((i, ex.t, ex.bounds.t));
        }
        info.push(Some(ex));
    }
    match ours {
        None => {
            if let Some((tri, _, _)) = robust_best {
                let f32_says = intersect32(
                    &tris[tri],
                    o.as_vec3().into(),
                    d.as_vec3().into(),
                    f32::INFINITY,
                    input.two_sided,
                );
                let ex = info[tri].as_ref().map(|e| (e.t, e.min_bary, e.bounds.bary));
                panic!(
                    "missed triangle {tri} {:?} (exact t, min barycentric, bound: {ex:?}; \
                     f32 test on the mesh-space ray: {f32_says:?}) for {ray:?}",
                    tris[tri]
                );
            }
        }
        Some(h) => {
            let tri = h.triangle.unwrap_or(u32::MAX) as usize;
            let Some(Some(ex)) = info.get(tri) else {
                return;
            };
            if ex.bounds.bary >= 1e-4 {
                return; // Ill-conditioned: any answer on this triangle is fine.
            }
            assert!(
                ex.min_bary >= -(ex.bounds.bary + f64::from(MAX_SLACK)),
                "hit triangle {tri} outside it (min barycentric {}, bound {}, exact t {}) for {ray:?}: {h:?}",
                ex.min_bary,
                ex.bounds.bary,
                ex.t
            );
            let ours_t = f64::from(h.distance) * len;
            assert!(
                (ours_t - ex.t).abs() <= ex.bounds.t + 1e-30,
                "triangle {tri}: t {ours_t} vs exact {} (bound {}) for {ray:?}",
                ex.t,
                ex.bounds.t
            );
            if let Some((best, t, err)) = robust_best {
                assert!(
                    ours_t <= t + err + ex.bounds.t,
                    "hit triangle {tri} at t {ours_t}, but triangle {best} is nearer at {t}"
                );
            }
        }
    }
}
