//! The custom-raycaster helpers against the built-in mesh they were factored
//! out of: `triangle_hit` / `triangle_barycentric` agree with
//! `MeshSurface::hit_from_triangle` on random (non-unit, skewed) triangles,
//! `UvIndex::locate` with `MeshSurface::locate` on a bumpy mesh, and bad
//! input gives `None` or a typed error, never a panic.

use diegetic::glam::{Vec2, Vec3};
use diegetic::surface::{UvIndex, triangle_barycentric, triangle_hit, triangle_point};
use diegetic::{MeshError, MeshSurface, Ray, SurfaceHit, SurfaceRaycaster};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

fn vec3(range: f32) -> impl Strategy<Value = Vec3> {
    (-range..range, -range..range, -range..range).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

fn vec2() -> impl Strategy<Value = Vec2> {
    (-2.0f32..2.0, -2.0f32..2.0).prop_map(|(x, y)| Vec2::new(x, y))
}

fn close(a: Vec3, b: Vec3, tol: f32) -> bool {
    (a - b).length() <= tol * (1.0 + a.length().max(b.length()))
}

fn assert_same(a: &SurfaceHit, b: &SurfaceHit) -> Result<(), TestCaseError> {
    prop_assert!(close(a.position, b.position, 1e-5), "{a:?} vs {b:?}");
    prop_assert!(close(a.normal, b.normal, 1e-5), "{a:?} vs {b:?}");
    prop_assert!(close(a.dpdu, b.dpdu, 1e-4), "{a:?} vs {b:?}");
    prop_assert!(close(a.dpdv, b.dpdv, 1e-4), "{a:?} vs {b:?}");
    prop_assert!((a.uv - b.uv).length() <= 1e-5, "{a:?} vs {b:?}");
    prop_assert!((a.distance - b.distance).abs() <= 1e-4 * (1.0 + a.distance.abs()));
    prop_assert_eq!(a.front_face, b.front_face);
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 400,
        // Past failures are kept next to this file; by default proptest
        // would keep them in tests/proptest-regressions/, apart from it.
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::default()
    })]

    #[test]
    fn triangle_hit_agrees_with_mesh_surface(
        corners in [vec3(5.0), vec3(5.0), vec3(5.0)],
        uvs in [vec2(), vec2(), vec2()],
        (w1, w2) in (0.0f32..1.0, 0.0f32..1.0),
        eye in vec3(20.0),
    ) {
        let w = Vec3::new((1.0 - w1 - w2).abs(), w1, w2);
        let mesh = MeshSurface::new(&corners, &uvs, &[0, 1, 2]).expect("valid buffers");
        let target = triangle_point(corners, uvs, w).map(|p| p.position);
        let reference = target.and_then(|t| {
            let ray = Ray::new(eye, t - eye);
            Some((ray, mesh.hit_from_triangle(0, w, &ray)?))
        });
        let ours = target.and_then(|t| triangle_hit(corners, uvs, w, &Ray::new(eye, t - eye)));
        match (reference, ours) {
            (Some((ray, r)), Some(o)) => {
                assert_same(&r, &o)?;
                // The ray was aimed at the point: distance is world units to it.
                prop_assert!((ray.at(o.distance) - o.position).length() <= 1e-4 * (1.0 + o.distance));
                // A hit point reported instead of weights gives the same hit.
                // Recovering weights from a point is ill-conditioned on thin
                // triangles: the f32 error grows with longest edge² / (2 × area).
                let weights = triangle_barycentric(corners, o.position).expect("non-degenerate");
                let again = triangle_hit(corners, uvs, weights, &ray).expect("same point");
                let [a, b, c] = corners;
                let longest = (b - a).length().max((c - b).length()).max((a - c).length());
                let condition = longest * longest / (b - a).cross(c - a).length();
                prop_assert!(close(again.position, o.position, 1e-5 * condition.max(10.0)));
            }
            // Degenerate triangles (and eyes on the point) give nothing.
            (None, None) => {}
            (r, o) => prop_assert!(false, "mesh {r:?} vs helper {o:?}"),
        }
    }

    #[test]
    fn uv_index_locates_like_mesh_surface(uv in (-0.1f32..1.1, -0.1f32..1.1)) {
        let (positions, uvs, indices) = bumpy();
        let mesh = MeshSurface::new(&positions, &uvs, &indices).expect("valid");
        let index = UvIndex::new(&uvs, &indices).expect("valid");
        let uv = Vec2::new(uv.0, uv.1);
        let a = mesh.locate(uv);
        let b = index.locate(uv, &positions);
        match (a, b) {
            (Some(a), Some(b)) => {
                prop_assert_eq!(a.triangle, b.triangle);
                prop_assert!(close(a.position, b.position, 1e-6));
                prop_assert!(close(a.dpdu, b.dpdu, 1e-5));
                prop_assert!(close(a.dpdv, b.dpdv, 1e-5));
                prop_assert_eq!(a.uv, uv);
                prop_assert_eq!(b.uv, uv);
                let found = index.find(uv).expect("found");
                prop_assert_eq!(Some(found.triangle), b.triangle);
                prop_assert!((found.barycentric.element_sum() - 1.0).abs() < 1e-5);
            }
            (None, None) => prop_assert!(uv.x < 0.0 || uv.y < 0.0 || uv.x > 1.0 || uv.y > 1.0),
            (a, b) => prop_assert!(false, "mesh {a:?} vs index {b:?}"),
        }
    }
}

/// A 12 × 8 grid, bumped in z, with a few degenerate triangles appended.
fn bumpy() -> (Vec<Vec3>, Vec<Vec2>, Vec<u32>) {
    let (nx, ny) = (12u32, 8u32);
    let mut positions = Vec::new();
    let mut uvs = Vec::new();
    for j in 0..=ny {
        for i in 0..=nx {
            let uv = Vec2::new(i as f32 / nx as f32, j as f32 / ny as f32);
            let z = 0.3 * (uv.x * 7.0).sin() * (uv.y * 5.0).cos();
            positions.push(Vec3::new(uv.x * 3.0, -uv.y * 2.0, z));
            uvs.push(uv);
        }
    }
    let mut indices = Vec::new();
    for j in 0..ny {
        for i in 0..nx {
            let a = j * (nx + 1) + i;
            let (b, c, d) = (a + 1, a + nx + 1, a + nx + 2);
            indices.extend([a, c, b, b, c, d]);
        }
    }
    // Repeated vertex and collinear ones: never hit, never located.
    indices.extend([0, 0, 1, 0, 1, 2]);
    (positions, uvs, indices)
}

#[test]
fn bad_buffers_are_typed_errors() {
    let uvs = [Vec2::ZERO, Vec2::X, Vec2::Y];
    assert!(matches!(
        UvIndex::new(&uvs, &[0, 1]),
        Err(MeshError::IndexCountNotMultipleOf3 { count: 2 })
    ));
    assert!(matches!(
        UvIndex::new(&uvs, &[0, 1, 3]),
        Err(MeshError::IndexOutOfRange { index: 3, .. })
    ));
    assert!(matches!(
        UvIndex::new(&[Vec2::ZERO, Vec2::NAN, Vec2::Y], &[0, 1, 2]),
        Err(MeshError::NonFinite { vertex: 1, .. })
    ));
    let empty = UvIndex::new(&[], &[]).expect("an empty mesh is valid");
    assert_eq!(empty.find(Vec2::splat(0.5)), None);
    assert_eq!(empty.triangle_count(), 0);
    // Positions that do not cover the indices: skipped, not a panic.
    let index = UvIndex::new(&uvs, &[0, 1, 2]).expect("valid");
    assert!(index.find(Vec2::splat(0.25)).is_some());
    assert_eq!(index.locate(Vec2::splat(0.25), &[Vec3::ZERO]), None);
    assert_eq!(index.locate(Vec2::NAN, &[]), None);
}

#[test]
fn degenerate_input_to_the_triangle_helpers_is_none() {
    let c = [Vec3::ZERO, Vec3::X, Vec3::Y];
    let uv = [Vec2::ZERO, Vec2::X, Vec2::Y];
    let ray = Ray::new(Vec3::new(0.25, 0.25, 1.0), -Vec3::Z);
    let w = Vec3::new(0.5, 0.25, 0.25);
    assert!(triangle_hit(c, uv, w, &ray).is_some());
    // Collinear corners, NaN weights, zero-sum weights, an invalid ray, a
    // point behind the ray.
    assert_eq!(
        triangle_hit([Vec3::ZERO, Vec3::X, Vec3::X * 2.0], uv, w, &ray),
        None
    );
    assert_eq!(triangle_hit(c, uv, Vec3::NAN, &ray), None);
    assert_eq!(triangle_hit(c, uv, Vec3::ZERO, &ray), None);
    assert_eq!(triangle_hit(c, uv, w, &Ray::new(Vec3::NAN, Vec3::Z)), None);
    assert_eq!(
        triangle_hit(c, uv, w, &Ray::new(Vec3::new(0.25, 0.25, 1.0), Vec3::Z)),
        None
    );
    assert_eq!(triangle_barycentric([Vec3::ZERO; 3], Vec3::ONE), None);
    // UVs without area: a hit with a zero frame (the panel then derives one).
    let flat_uv = [Vec2::ZERO, Vec2::X, Vec2::X * 2.0];
    let h = triangle_hit(c, flat_uv, w, &ray).expect("still a hit");
    assert_eq!((h.dpdu, h.dpdv), (Vec3::ZERO, Vec3::ZERO));
}
