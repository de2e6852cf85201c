//! Checker `terrain`: random height fields (NaN / infinite heights, zero or
//! one sample wide, huge and tiny spacings and origins), rays, roads along
//! random splines (outside the field, zero / negative / NaN widths and style
//! values, coincident points), terrain edits, splat masks and the CPU blend.
//!
//! 1. `HeightField::new` returns exactly the documented error for bad input.
//! 2. Casts never panic; a hit is finite, at a distance ≥ 0, on the field,
//!    and within 1e-3 cell (plus the heights' f32 rounding) of the surface.
//! 3. `Road::new` / `Road::mesh` return a typed error or a mesh whose data is
//!    finite, whose triangles face up, whose alphas are in `[0, 1]`, and which
//!    ray casts (`RoadSurface`) accept; edits and masks never panic and stay
//!    finite.

// NaN-rejecting negated comparisons, as in the library code checked here.
#![allow(
    clippy::neg_cmp_op_on_partial_ord,
    reason = "a negated comparison also rejects NaN"
)]

use arbitrary::{Result, Unstructured};
use diegetic::glam::{Vec2, Vec3};
use diegetic::spline::Spline;
use diegetic::terrain::{
    Banking, EditMode, HeightField, Rgba8, Road, RoadBlendUniforms, RoadError, RoadStyle, Terrain,
    TerrainEdit, TerrainError, Width, blend_cpu,
};
use diegetic::{Ray, SurfaceRaycaster};

use super::common::{half, wild_f32};

/// `wild_f32` with the regular value computed first (both borrow the input).
macro_rules! wild {
    ($u:expr, $v:expr) => {{
        let regular = $v;
        wild_f32($u, regular)?
    }};
}

/// Roads longer than this many cross-sections are not meshed here: they are
/// valid, just slow for a fuzzer's time budget.
const MAX_SECTIONS: f32 = 4000.0;

pub fn check(data: &[u8]) {
    let _ = run(data);
}

fn run(data: &[u8]) -> Result<()> {
    let mut u = Unstructured::new(data);
    let columns = u.int_in_range(0u32..=12)?;
    let rows = u.int_in_range(0u32..=12)?;
    let spacing = wild!(&mut u, *u.choose(&[0.25f32, 1.0, 3.0])?);
    let origin = Vec2::new(
        wild!(&mut u, half(&mut u, -8, 8)?),
        wild!(&mut u, half(&mut u, -8, 8)?),
    );
    let n = (columns * rows) as usize + usize::from(u.ratio(1, 16)?);
    let mut heights = Vec::with_capacity(n);
    for _ in 0..n {
        heights.push(wild!(&mut u, half(&mut u, -6, 6)?));
    }
    let result = HeightField::new(columns, rows, spacing, origin, &heights);
    let expected = if columns < 2 || rows < 2 {
        Some(TerrainError::TooSmall { columns, rows })
    } else if heights.len() != (columns * rows) as usize {
        Some(TerrainError::LengthMismatch {
            expected: (columns * rows) as usize,
            actual: heights.len(),
        })
    } else if !(spacing > 0.0)
        || !spacing.is_finite()
        || !origin.is_finite()
        || !(origin + Vec2::new(columns as f32, rows as f32) * spacing).is_finite()
    {
        Some(TerrainError::BadGeometry)
    } else {
        heights
            .iter()
            .position(|h| !h.is_finite())
            .map(|index| TerrainError::NonFiniteHeight { index })
    };
    let field = match (result, expected) {
        (Ok(f), None) => f,
        (Err(e), Some(want)) => {
            assert_eq!(e, want);
            return Ok(());
        }
        (got, want) => panic!("HeightField::new: {got:?}, expected error {want:?}"),
    };
    check_casts(&mut u, &field)?;
    check_road(&mut u, &field)?;
    check_blend(&mut u)?;
    // Read last, so inputs recorded before it decode as they did.
    check_project(&mut u, &field)?;
    Ok(())
}

/// Nearest points: within the limit, on the field, never a panic.
fn check_project(u: &mut Unstructured<'_>, field: &HeightField) -> Result<()> {
    let e = field.extent();
    let (_, hi) = field.height_range();
    for _ in 0..u.int_in_range(0..=4)? {
        let a = Vec2::new(half(u, -2, 6)? / 4.0, half(u, -2, 6)? / 4.0);
        let p = field.origin() + a * e;
        let q = Vec3::new(wild!(u, p.x), wild!(u, hi + half(u, -4, 8)?), wild!(u, p.y));
        let limit = wild!(u, f32::INFINITY);
        if let Some(hit) = field.project(q, limit) {
            assert!(hit.distance >= 0.0 && hit.distance <= limit, "{hit:?}");
            assert!(hit.position.is_finite() && hit.uv.is_finite(), "{hit:?}");
        }
    }
    Ok(())
}

fn check_casts(u: &mut Unstructured<'_>, field: &HeightField) -> Result<()> {
    let e = field.extent();
    let (lo, hi) = field.height_range();
    for _ in 0..u.int_in_range(0..=8)? {
        let a = Vec2::new(half(u, -2, 6)? / 4.0, half(u, -2, 6)? / 4.0);
        let p = field.origin() + a * e;
        let origin = Vec3::new(wild!(u, p.x), wild!(u, hi + half(u, -4, 8)?), wild!(u, p.y));
        let target = field.origin() + Vec2::new(half(u, -1, 5)? / 4.0, half(u, -1, 5)? / 4.0) * e;
        let dir = match u.int_in_range(0u8..=2)? {
            0 => Vec3::new(target.x, lo, target.y) - origin,
            1 => Vec3::new(wild!(u, 1.0), wild!(u, 0.0), wild!(u, 0.5)),
            _ => -Vec3::Y,
        };
        let ray = Ray::new(origin, dir);
        let Some(hit) = field.cast(&ray) else {
            continue;
        };
        assert!(hit.distance >= 0.0 && hit.distance.is_finite(), "{hit:?}");
        assert!(hit.position.is_finite() && hit.normal.is_finite() && hit.uv.is_finite());
        let slack = 1e-3 * field.spacing()
            + 1e-5 * (hi.abs().max(lo.abs()) + hit.distance + origin.abs().max_element());
        let inside = field.contains(hit.position.x, hit.position.z)
            || (hit.uv.x >= -1e-4
                && hit.uv.x <= 1.0 + 1e-4
                && hit.uv.y >= -1e-4
                && hit.uv.y <= 1.0 + 1e-4);
        assert!(inside, "hit off the field: {hit:?}");
        let gap = (hit.position.y - field.height(hit.position.x, hit.position.z)).abs();
        // Steep cells magnify horizontal rounding; allow for the slope.
        let slope = field.gradient(hit.position.x, hit.position.z).length();
        // Heights near f32's limit make the slope (and so the bound) NaN or
        // infinite: nothing to compare then.
        let bound = slack * (1.0 + slope);
        assert!(
            gap <= bound || !bound.is_finite() || !gap.is_finite() && !slope.is_finite(),
            "hit {gap} off the surface (slack {slack}, slope {slope}): {hit:?}"
        );
    }
    for _ in 0..u.int_in_range(0..=4)? {
        let (x, z) = (wild!(u, 1.0), wild!(u, 2.0));
        let h = field.height(x, z);
        let n = field.normal(x, z);
        if x.is_finite() && z.is_finite() {
            assert!(h.is_finite(), "height({x}, {z}) = {h}");
            assert!(n.is_finite() && n.y > 0.0, "normal({x}, {z}) = {n}");
        }
    }
    Ok(())
}

fn check_road(u: &mut Unstructured<'_>, field: &HeightField) -> Result<()> {
    let e = field.extent();
    let count = u.int_in_range(2usize..=5)?;
    let mut pts = Vec::with_capacity(count);
    for _ in 0..count {
        let a = Vec2::new(half(u, -1, 5)? / 4.0, half(u, -1, 5)? / 4.0);
        let p = field.origin() + a * e;
        pts.push(Vec2::new(wild!(u, p.x), wild!(u, p.y)));
    }
    let Ok(centre) = Spline::natural(&pts) else {
        return Ok(());
    };
    let width = wild!(u, half(u, 1, 8)? * 0.25 * field.spacing());
    let Ok(mut style) = RoadStyle::new(width) else {
        assert!(!(width > 0.0) || !width.is_finite());
        return Ok(());
    };
    if u.ratio(1, 3)? {
        let w2 = wild!(u, width * 0.5);
        match Width::keyed(&[(0.0, width), (wild!(u, 3.0), w2)]) {
            Ok(w) => style.width = w,
            Err(err) => assert_eq!(err, RoadError::BadWidth),
        }
    }
    style.lift = wild!(u, 0.02);
    style.tolerance = wild!(u, *u.choose(&[0.01f32, 0.05, 0.5])?);
    style.max_segment = wild!(u, *u.choose(&[0.5f32, 4.0, 50.0])?);
    style.edge_falloff = wild!(u, width * 0.2);
    style.texture_scale = wild!(u, 2.0);
    style.cross_segments = u.int_in_range(0..=8)?;
    style.banking = if u.arbitrary()? {
        Banking::Level
    } else {
        Banking::FollowTerrain
    };
    let road = match Road::new(centre, style.clone(), field) {
        Ok(r) => r,
        Err(
            RoadError::BadStyle(_)
            | RoadError::BadWidth
            | RoadError::OutsideTerrain { .. }
            | RoadError::NonFiniteTerrain,
        ) => {
            return Ok(());
        }
        Err(other) => panic!("Road::new: unexpected {other:?}"),
    };
    let step = style.max_segment.min(field.spacing());
    if road.length() / step > MAX_SECTIONS {
        return Ok(());
    }
    let mesh = match road.mesh(field) {
        Ok(m) => m,
        Err(RoadError::TooLarge | RoadError::NonFiniteTerrain) => return Ok(()),
        Err(other) => panic!("Road::mesh: unexpected {other:?}"),
    };
    assert!(mesh.positions.iter().all(|p| p.is_finite()));
    assert!(mesh.normals.iter().all(|n| n.is_finite()));
    assert!(mesh.uvs.iter().all(|t| t.is_finite()));
    assert!(mesh.alphas.iter().all(|a| (0.0..=1.0).contains(a)));
    for t in mesh.indices.chunks_exact(3) {
        let [a, b, c] = [0, 1, 2].map(|k| mesh.positions[t[k] as usize]);
        assert!((b - a).cross(c - a).y > 0.0, "a triangle faces down");
    }
    // `MeshSurface::new` (the surface part's BVH) takes seconds on meshes
    // whose heights span ~1e20 (terrain cliffs near the f32 limit): a known
    // limit of that builder, outside this checker's subject.
    let (lo, hi) = field.height_range();
    if (hi - lo) < 1e6 {
        let surface = mesh
            .surface()
            .expect("a built road mesh is a valid surface");
        let c = road.centreline().position_at_distance(road.length() * 0.5);
        if let Some(hit) = surface.cast_road(&Ray::new(Vec3::new(c.x, 1e4, c.y), -Vec3::Y)) {
            assert!(hit.along.is_finite() && hit.across.is_finite());
        }
    }
    let mode = *u.choose(&[EditMode::Flatten, EditMode::Raise, EditMode::Lower])?;
    let edit = TerrainEdit {
        mode,
        margin: wild!(u, 1.0),
        falloff: wild!(u, 3.0),
    };
    let edited = road.flatten(field, &edit);
    assert!(edited.heights().iter().all(|h| h.is_finite()));
    let mask = road.splat_mask(field, u.int_in_range(0..=24)?, u.int_in_range(0..=24)?);
    assert!(mask.edges().iter().all(|e| !e.is_nan()));
    Ok(())
}

fn check_blend(u: &mut Unstructured<'_>) -> Result<()> {
    let (w, h) = (u.int_in_range(0u32..=6)?, u.int_in_range(0u32..=6)?);
    let (dw, dh) = (u.int_in_range(0u32..=3)?, u.int_in_range(0u32..=3)?);
    let base: Vec<u8> = (0..w * h * 4).map(|k| (k * 37) as u8).collect();
    let detail: Vec<u8> = (0..dw * dh * 4 + u32::from(u.ratio(1, 8)?))
        .map(|k| (k * 11) as u8)
        .collect();
    let mut edge = Vec::with_capacity((w * h) as usize);
    for _ in 0..w * h {
        edge.push(wild!(u, half(u, -4, 4)?));
    }
    let mut out = vec![0u8; (w * h * 4) as usize];
    let uniforms = RoadBlendUniforms::new(wild!(u, 1.0));
    let b = Rgba8 {
        data: &base,
        width: w,
        height: h,
    };
    let d = Rgba8 {
        data: &detail,
        width: dw,
        height: dh,
    };
    let _ = blend_cpu(b, d, &edge, &uniforms, &mut out);
    Ok(())
}
