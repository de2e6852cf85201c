//! Bad input is harmless: invalid rays, every MeshError / ShapeError variant,
//! empty and degenerate meshes, the physics-hit path, object safety, and the
//! canvas mapping.

use diegetic::glam::{Mat4, Vec2, Vec3};
use diegetic::surface::MeshData;
use diegetic::{
    CanvasMapping, CylinderFacing, CylinderSurface, MeshError, MeshSurface, QuadSurface, Ray,
    ShapeError, SphereCapSurface, SurfaceRaycaster,
};

fn quad_mesh() -> MeshSurface {
    let p = [
        Vec3::new(-1.0, 1.0, 0.0),
        Vec3::new(1.0, 1.0, 0.0),
        Vec3::new(-1.0, -1.0, 0.0),
        Vec3::new(1.0, -1.0, 0.0),
    ];
    let uv = [
        Vec2::new(0.0, 0.0),
        Vec2::new(1.0, 0.0),
        Vec2::new(0.0, 1.0),
        Vec2::new(1.0, 1.0),
    ];
    MeshSurface::new(&p, &uv, &[0, 2, 1, 1, 2, 3]).expect("valid")
}

fn surfaces() -> Vec<Box<dyn SurfaceRaycaster>> {
    vec![
        Box::new(quad_mesh()),
        Box::new(QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::Y, 2.0, 2.0).expect("q")),
        Box::new(CylinderSurface::new(1.0, 2.0, 1.0, CylinderFacing::Outward).expect("c")),
        Box::new(SphereCapSurface::new(1.0, 1.0, 1.0).expect("s")),
    ]
}

#[test]
fn invalid_rays_miss_everything_without_panicking() {
    let bad = [
        Ray::new(Vec3::new(f32::NAN, 0.0, 2.0), -Vec3::Z),
        Ray::new(Vec3::new(0.0, f32::INFINITY, 2.0), -Vec3::Z),
        Ray::new(Vec3::new(0.0, 0.0, 2.0), Vec3::ZERO),
        Ray::new(Vec3::new(0.0, 0.0, 2.0), Vec3::new(0.0, f32::NAN, -1.0)),
        Ray::new(
            Vec3::new(0.0, 0.0, 2.0),
            Vec3::new(0.0, 0.0, f32::NEG_INFINITY),
        ),
        Ray::new(Vec3::new(0.0, 0.0, 2.0), Vec3::splat(1e-45)),
        Ray::new(Vec3::new(0.0, 0.0, 2.0), Vec3::splat(f32::MAX)),
    ];
    for s in surfaces() {
        // Sanity: a good ray hits (so the misses below mean something).
        assert!(
            s.cast(&Ray::new(Vec3::new(0.0, 0.0, 2.0), -Vec3::Z))
                .is_some()
        );
        for r in &bad {
            let valid = r.is_valid();
            let hit = s.cast(r);
            if !valid {
                assert!(hit.is_none(), "invalid {r:?} hit");
            }
        }
        assert!(s.locate(Vec2::NAN).is_none());
    }
    assert!(
        !bad[0].is_valid()
            && !bad[1].is_valid()
            && !bad[2].is_valid()
            && !bad[3].is_valid()
            && !bad[4].is_valid()
    );
    // Subnormal-length directions are still a direction.
    assert!(bad[5].is_valid());
    // Huge-but-finite directions normalise fine.
    assert!(bad[6].is_valid());
    // A huge transform pushing the origin to infinity is a miss, not a panic.
    let m = quad_mesh()
        .with_transform(Mat4::from_scale(Vec3::splat(1e-10)))
        .expect("invertible");
    assert!(m.cast(&Ray::new(Vec3::splat(1e30), -Vec3::ONE)).is_none());
}

#[test]
fn every_mesh_error_variant() {
    let p = [Vec3::ZERO, Vec3::X, Vec3::Y];
    let uv = [Vec2::ZERO, Vec2::X, Vec2::Y];
    let e = |r: Result<MeshSurface, MeshError>| r.expect_err("must fail");
    assert_eq!(
        e(MeshSurface::new(&p, &uv[..2], &[0, 1, 2])),
        MeshError::UvCountMismatch {
            positions: 3,
            uvs: 2
        }
    );
    assert_eq!(
        e(MeshSurface::new(&p, &uv, &[0, 1])),
        MeshError::IndexCountNotMultipleOf3 { count: 2 }
    );
    assert_eq!(
        e(MeshSurface::new(&p, &uv, &[0, 1, 3])),
        MeshError::IndexOutOfRange {
            at: 2,
            index: 3,
            vertex_count: 3
        }
    );
    assert_eq!(
        e(MeshSurface::new(
            &[Vec3::ZERO, Vec3::X, Vec3::NAN],
            &uv,
            &[0, 1, 2]
        )),
        MeshError::NonFinite {
            data: MeshData::Positions,
            vertex: 2
        }
    );
    assert_eq!(
        e(MeshSurface::new(
            &p,
            &[Vec2::ZERO, Vec2::INFINITY, Vec2::Y],
            &[0, 1, 2]
        )),
        MeshError::NonFinite {
            data: MeshData::Uvs,
            vertex: 1
        }
    );
    let ok = || MeshSurface::new(&p, &uv, &[0, 1, 2]).expect("valid");
    assert_eq!(
        e(ok().with_normals(&[Vec3::Z; 2])),
        MeshError::NormalCountMismatch {
            positions: 3,
            normals: 2
        }
    );
    assert_eq!(
        e(ok().with_normals(&[Vec3::Z, Vec3::NAN, Vec3::Z])),
        MeshError::NonFinite {
            data: MeshData::Normals,
            vertex: 1
        }
    );
    assert_eq!(
        e(ok().with_transform(Mat4::ZERO)),
        MeshError::InvalidTransform
    );
    assert_eq!(
        e(ok().with_transform(Mat4::from_scale(Vec3::splat(f32::NAN)))),
        MeshError::InvalidTransform
    );
    assert_eq!(
        e(ok().with_max_distance(f32::NAN)),
        MeshError::InvalidMaxDistance
    );
    assert_eq!(
        e(ok().with_max_distance(-1.0)),
        MeshError::InvalidMaxDistance
    );
    // Display + Error.
    let err: Box<dyn std::error::Error> =
        Box::new(MeshError::IndexCountNotMultipleOf3 { count: 2 });
    assert!(err.to_string().contains("multiple of 3"));
    assert!(
        MeshError::NonFinite {
            data: MeshData::Uvs,
            vertex: 4
        }
        .to_string()
        .contains("uv of vertex 4")
    );
}

#[test]
fn every_shape_error_variant() {
    assert_eq!(
        QuadSurface::new(Vec3::NAN, Vec3::X, Vec3::Y).err(),
        Some(ShapeError::NonFinite)
    );
    assert_eq!(
        QuadSurface::new(Vec3::ZERO, Vec3::X, Vec3::X * 2.0).err(),
        Some(ShapeError::Degenerate)
    );
    assert_eq!(
        CylinderSurface::new(1.0, 7.0, 1.0, CylinderFacing::Inward).err(),
        Some(ShapeError::ArcOutOfRange)
    );
    assert_eq!(
        CylinderSurface::new(0.0, 1.0, 1.0, CylinderFacing::Inward).err(),
        Some(ShapeError::Degenerate)
    );
    assert_eq!(
        SphereCapSurface::new(2.0, 2.0, 1.0).err(),
        Some(ShapeError::RadiusTooSmall)
    );
    assert_eq!(
        SphereCapSurface::from_bulge(2.0, 2.0, 5.0).err(),
        Some(ShapeError::RadiusTooSmall)
    );
    // The documented limit itself, a hemisphere (√2 squared is below 2 in f32).
    let hemi = SphereCapSurface::from_bulge(2.0, 2.0, 2f32.sqrt()).expect("bulge = half diagonal");
    assert!((hemi.radius() - 2f32.sqrt()).abs() < 1e-6);
    assert!(SphereCapSurface::new(2.0, 2.0, 2f32.sqrt()).is_ok());
    assert_eq!(
        SphereCapSurface::new(2.0, 2.0, 1.41).err(),
        Some(ShapeError::RadiusTooSmall)
    );
    assert_eq!(
        SphereCapSurface::new(1.0, 1.0, 1.0)
            .and_then(|s| s.with_transform(Mat4::ZERO))
            .err(),
        Some(ShapeError::InvalidTransform)
    );
    assert!(!ShapeError::RadiusTooSmall.to_string().is_empty());
}

#[test]
fn empty_and_degenerate_meshes_never_hit() {
    let empty = MeshSurface::new(&[], &[], &[]).expect("empty is valid");
    assert!(empty.cast(&Ray::new(Vec3::ZERO, Vec3::X)).is_none());
    assert!(empty.locate(Vec2::splat(0.5)).is_none());
    // Repeated vertex, collinear vertices.
    let p = [Vec3::ZERO, Vec3::X, Vec3::X * 2.0, Vec3::Y];
    let uv = [Vec2::ZERO, Vec2::X, Vec2::Y, Vec2::ONE];
    let m = MeshSurface::new(&p, &uv, &[0, 1, 2, 0, 0, 3]).expect("valid");
    for dir in [Vec3::Z, -Vec3::Z, Vec3::X, -Vec3::Y] {
        assert!(
            m.cast(&Ray::new(Vec3::new(0.5, 0.0, 0.5) - dir, dir))
                .is_none()
        );
    }
    assert!(m.locate(Vec2::splat(0.3)).is_none());
    assert!(m.point_from_triangle(0, Vec3::splat(1.0 / 3.0)).is_none());
}

#[test]
fn physics_hit_path_matches_cast() {
    let m = quad_mesh()
        .with_transform(Mat4::from_translation(Vec3::new(0.0, 0.0, -3.0)))
        .expect("t");
    let ray = Ray::new(Vec3::new(0.2, -0.3, 1.0), Vec3::new(0.1, 0.05, -1.0));
    let hit = m.cast(&ray).expect("hit");
    let tri = hit.triangle.expect("triangle");
    let p = m
        .hit_from_triangle(tri, hit.barycentric, &ray)
        .expect("same triangle");
    assert!((p.uv - hit.uv).length() < 1e-6);
    assert!((p.distance - hit.distance).abs() < 1e-5);
    assert_eq!(p.front_face, hit.front_face);
    let q = m
        .hit_from_triangle_point(tri, hit.position, &ray)
        .expect("from point");
    assert!((q.uv - hit.uv).length() < 1e-5);
    assert!(
        m.hit_from_triangle(2, hit.barycentric, &ray).is_none(),
        "out-of-range triangle"
    );
    assert!(
        m.hit_from_triangle(u32::MAX, hit.barycentric, &ray)
            .is_none()
    );
    assert!(m.point_from_triangle(0, Vec3::NAN).is_none());
    assert!(m.point_from_triangle(0, Vec3::ZERO).is_none());
    // The same triangle behind the ray's origin is no hit along it.
    let away = Ray::new(ray.origin(), -ray.direction());
    assert!(m.hit_from_triangle(tri, hit.barycentric, &away).is_none());
}

#[test]
fn front_face_only_max_distance_and_normals() {
    let m = quad_mesh().with_hit_faces(diegetic::HitFaces::FrontOnly);
    assert!(
        m.cast(&Ray::new(Vec3::new(0.0, 0.0, 2.0), -Vec3::Z))
            .is_some()
    );
    assert!(
        m.cast(&Ray::new(Vec3::new(0.0, 0.0, -2.0), Vec3::Z))
            .is_none()
    );
    let two = quad_mesh();
    let back = two
        .cast(&Ray::new(Vec3::new(0.0, 0.0, -2.0), Vec3::Z))
        .expect("two-sided");
    assert!(!back.front_face);
    assert!(
        (back.normal - Vec3::Z).length() < 1e-6,
        "normal is not flipped"
    );
    let near = quad_mesh().with_max_distance(1.5).expect("ok");
    assert!(
        near.cast(&Ray::new(Vec3::new(0.0, 0.0, 2.0), -Vec3::Z))
            .is_none()
    );
    let n = quad_mesh()
        .with_normals(&[
            Vec3::new(-1.0, 0.0, 1.0),
            Vec3::new(1.0, 0.0, 1.0),
            Vec3::new(-1.0, 0.0, 1.0),
            Vec3::new(1.0, 0.0, 1.0),
        ])
        .expect("normals");
    let h = n
        .cast(&Ray::new(Vec3::new(0.5, 0.0, 2.0), -Vec3::Z))
        .expect("hit");
    let expected = Vec3::new(0.5, 0.0, 1.0).normalize();
    assert!((h.normal - expected).length() < 1e-5, "{}", h.normal);
}

#[test]
fn overlapping_uvs_locate_lowest_triangle_and_all() {
    // Two stacked copies of a triangle sharing UVs (mirrored geometry).
    let p = [
        Vec3::ZERO,
        Vec3::X,
        Vec3::Y,
        Vec3::new(0.0, 0.0, 1.0),
        Vec3::new(1.0, 0.0, 1.0),
        Vec3::new(0.0, 1.0, 1.0),
    ];
    let uv = [Vec2::ZERO, Vec2::X, Vec2::Y, Vec2::ZERO, Vec2::X, Vec2::Y];
    let m = MeshSurface::new(&p, &uv, &[3, 4, 5, 0, 1, 2]).expect("valid");
    let q = Vec2::new(0.25, 0.25);
    assert_eq!(m.locate(q).and_then(|s| s.triangle), Some(0));
    let all: Vec<_> = m.locate_all(q).collect();
    assert_eq!(all.len(), 2);
    assert!((all[0].position.z - 1.0).abs() < 1e-6 && all[1].position.z.abs() < 1e-6);
    assert!(m.locate(Vec2::new(0.9, 0.9)).is_none());
}

#[test]
fn canvas_mapping_round_trips_and_rejects_outside() {
    let c = CanvasMapping::new(200, 100);
    assert_eq!(
        c.uv_to_texel(Vec2::new(0.5, 0.25)),
        Some(Vec2::new(100.0, 25.0))
    );
    assert_eq!(c.uv_to_texel(Vec2::new(1.1, 0.5)), None);
    assert_eq!(
        c.uv_to_texel_extrapolated(Vec2::new(1.1, 0.5)),
        Some(Vec2::new(220.0, 50.0))
    );
    // Atlas sub-rect with OpenGL-style v.
    let a = CanvasMapping::new(64, 32)
        .with_uv_rect(Vec2::new(0.5, 0.0), Vec2::new(1.0, 0.5))
        .with_uv_origin(diegetic::UvOrigin::BottomLeft);
    assert_eq!(
        a.uv_to_texel(Vec2::new(0.5, 0.5)),
        Some(Vec2::new(0.0, 0.0)),
        "top-left"
    );
    assert_eq!(
        a.uv_to_texel(Vec2::new(1.0, 0.0)),
        Some(Vec2::new(64.0, 32.0)),
        "bottom-right"
    );
    assert_eq!(a.uv_to_texel(Vec2::new(0.25, 0.25)), None);
    for texel in [Vec2::new(3.5, 7.25), Vec2::new(-10.0, 40.0)] {
        let uv = a.texel_to_uv(texel).expect("uv");
        let back = a.uv_to_texel_extrapolated(uv).expect("texel");
        assert!((back - texel).length() < 1e-4);
    }
    // Zero-sized canvas and empty rects map nothing, without panicking.
    let z = CanvasMapping::new(0, 10);
    assert_eq!(z.uv_to_texel(Vec2::splat(0.5)), None);
    assert_eq!(z.texel_to_uv(Vec2::ZERO), None);
    let e = CanvasMapping::new(10, 10).with_uv_rect(Vec2::ONE, Vec2::ONE);
    assert_eq!(e.uv_to_texel_extrapolated(Vec2::ONE), None);
    assert_eq!(c.uv_to_texel(Vec2::NAN), None);
}

#[test]
fn ray_normalises_direction() {
    let r = Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, -5.0));
    assert_eq!(r.direction(), -Vec3::Z);
    assert_eq!(r.at(2.0), Vec3::new(0.0, 0.0, -2.0));
    let h = quad_mesh()
        .cast(&Ray::new(
            Vec3::new(0.0, 0.0, 3.0),
            Vec3::new(0.0, 0.0, -0.001),
        ))
        .expect("hit");
    assert!(
        (h.distance - 3.0).abs() < 1e-5,
        "world units along the normalised direction"
    );
}
