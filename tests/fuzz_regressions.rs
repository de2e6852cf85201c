//! Regression tests for bugs the fuzz targets found (see `fuzz/README.md`);
//! each also has its input committed under `fuzz/corpus/<target>/regress-*`.

use diegetic::glam::{Vec2, Vec3};
use diegetic::{MeshSurface, Ray, SurfaceRaycaster};

fn quad(z: f32, half: f32) -> MeshSurface {
    let p = [
        Vec3::new(-half, half, z),
        Vec3::new(half, half, z),
        Vec3::new(-half, -half, z),
        Vec3::new(half, -half, z),
    ];
    let uv = [Vec2::ZERO, Vec2::X, Vec2::Y, Vec2::ONE];
    MeshSurface::new(&p, &uv, &[0, 2, 1, 1, 2, 3]).expect("valid quad")
}

/// `raycast`: obvhs's CWBVH child test raises box entry distances to 1e-4,
/// so hits nearer than that were culled — a laser touching a panel, or any
/// mesh modelled in small units, was missed.
#[test]
fn hits_closer_than_1e_minus_4_are_found() {
    for (half, gap) in [(1.0, 5e-5), (1.0, 1e-7), (1e-6, 1e-7), (1e-10, 1e-11)] {
        let mesh = quad(0.0, half);
        let hit = mesh
            .cast(&Ray::new(Vec3::new(0.0, 0.0, gap), -Vec3::Z))
            .unwrap_or_else(|| panic!("missed a quad of half size {half} at {gap}"));
        assert!((hit.distance - gap).abs() <= gap * 1e-5, "{}", hit.distance);
    }
}

/// `raycast`: obvhs's `Ray::new` clamps `1/dir` at `1/f32::EPSILON`, which
/// shrank the slab interval of near-axis-aligned rays and culled boxes they
/// enter: a ray almost along +z, crossing the plane x = 1e-3 one million
/// units away, missed the triangle there.
#[test]
fn near_axis_ray_far_away_is_found() {
    let p = [
        Vec3::new(1e-3, -1.0, 1e6 - 1.0),
        Vec3::new(1e-3, 1.0, 1e6 - 1.0),
        Vec3::new(1e-3, 0.0, 1e6 + 1.0),
    ];
    let mesh = MeshSurface::new(&p, &[Vec2::ZERO, Vec2::X, Vec2::Y], &[0, 1, 2]).expect("mesh");
    let hit = mesh
        .cast(&Ray::new(Vec3::ZERO, Vec3::new(1e-9, 0.0, 1.0)))
        .expect("the ray crosses the triangle at z = 1e6");
    assert!((hit.distance - 1e6).abs() < 10.0, "{}", hit.distance);
}

/// `raycast`: a ray from near `f32::MAX` through a scaling transform hit
/// with `distance == inf`; such hits are now misses (documented).
#[test]
fn hits_beyond_f32_range_are_misses() {
    let mesh = quad(0.0, 1.0)
        .with_transform(diegetic::glam::Mat4::from_scale(Vec3::splat(3.0)))
        .expect("invertible");
    let ray = Ray::new(Vec3::new(0.0, 0.0, -f32::MAX), Vec3::Z);
    if let Some(hit) = mesh.cast(&ray) {
        assert!(
            hit.distance.is_finite() && hit.position.is_finite(),
            "{hit:?}"
        );
    }
    assert!(
        mesh.cast(&Ray::new(Vec3::new(0.0, 0.0, 5.0), -Vec3::Z))
            .is_some()
    );
}
