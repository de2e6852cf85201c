//! The raycaster conformance kit (`diegetic::testing::check_raycaster`): every
//! built-in surface passes it, and it names the property a deliberately
//! broken implementation gets wrong.

use std::f32::consts::FRAC_PI_3;

use diegetic::glam::{Mat4, Quat, Vec2, Vec3};
use diegetic::testing::{CheckOptions, Property, Report, check_raycaster};
use diegetic::{
    CylinderFacing, CylinderSurface, MeshSurface, QuadSurface, SphereCapSurface, SurfaceRaycaster,
};

fn check(surface: &dyn SurfaceRaycaster) -> Report {
    check_raycaster(surface, &CheckOptions::default())
}

fn assert_passes(name: &str, surface: &dyn SurfaceRaycaster) {
    let report = check(surface);
    assert!(report.is_ok(), "{name}: {report}");
    assert!(report.located() >= 60, "{name}: {report}");
    assert!(report.casts() >= 150, "{name}: {report}");
}

fn placement() -> Mat4 {
    Mat4::from_scale_rotation_translation(
        Vec3::new(1.5, 0.5, 2.0),
        Quat::from_euler(diegetic::glam::EulerRot::XYZ, 0.3, -0.7, 0.2),
        Vec3::new(3.0, -1.0, 4.0),
    )
}

#[test]
fn analytic_surfaces_pass() {
    let quad = QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::Y, 2.0, 1.0).expect("quad");
    assert_passes("quad", &quad);
    let skew = QuadSurface::new(
        Vec3::ZERO,
        Vec3::new(2.0, 0.3, 0.0),
        Vec3::new(0.4, -1.0, 0.2),
    )
    .expect("quad");
    assert_passes("skewed quad", &skew);
    assert_passes(
        "placed quad",
        &quad.with_transform(placement()).expect("invertible"),
    );
    for facing in [CylinderFacing::Inward, CylinderFacing::Outward] {
        let cyl = CylinderSurface::new(2.0, 1.2, 0.5, facing).expect("cylinder");
        assert_passes(&format!("cylinder {facing:?}"), &cyl);
        let placed = cyl.with_transform(placement()).expect("invertible");
        assert_passes(&format!("placed cylinder {facing:?}"), &placed);
    }
    for facing in [CylinderFacing::Inward, CylinderFacing::Outward] {
        let ring = CylinderSurface::new(2.0, std::f32::consts::TAU, 0.5, facing).expect("ring");
        assert_passes(&format!("full ring {facing:?}"), &ring);
    }
    // Tolerances are relative to the surface's size.
    for size in [1e-3, 1e3] {
        let q = QuadSurface::from_center(Vec3::splat(size), Vec3::X, Vec3::Y, size, size * 0.5)
            .expect("quad");
        assert_passes(&format!("quad of size {size}"), &q);
    }
    let cap = SphereCapSurface::from_bulge(2.0, 1.5, 0.3).expect("cap");
    assert_passes("sphere cap", &cap);
    assert_passes(
        "placed sphere cap",
        &cap.with_transform(placement()).expect("invertible"),
    );
    let one_sided = SphereCapSurface::from_bulge(2.0, 1.5, 0.3)
        .expect("cap")
        .with_hit_faces(diegetic::HitFaces::FrontOnly);
    assert_passes("one-sided sphere cap", &one_sided);
}

#[test]
fn meshes_pass() {
    let cyl =
        CylinderSurface::new(2.0, FRAC_PI_3 * 2.0, 1.0, CylinderFacing::Outward).expect("cylinder");
    let (p, uv, idx) = cyl.tessellate(24);
    let mesh = MeshSurface::new(&p, &uv, &idx).expect("mesh");
    assert_passes("tessellated cylinder", &mesh);
    let placed = MeshSurface::new(&p, &uv, &idx)
        .expect("mesh")
        .with_transform(placement())
        .expect("invertible");
    assert_passes("placed tessellated cylinder", &placed);
    // A closed ring: a UV seam where u = 0 meets u = 1.
    let ring = CylinderSurface::new(1.0, std::f32::consts::TAU, 0.5, CylinderFacing::Outward)
        .expect("ring");
    let (p, uv, idx) = ring.tessellate(48);
    assert_passes(
        "tessellated ring",
        &MeshSurface::new(&p, &uv, &idx).expect("mesh"),
    );
    let cap = SphereCapSurface::from_bulge(2.0, 1.5, 0.4).expect("cap");
    let (p, uv, idx) = cap.tessellate(40);
    let mesh = MeshSurface::new(&p, &uv, &idx)
        .expect("mesh")
        .with_hit_faces(diegetic::HitFaces::FrontOnly);
    assert_passes("tessellated one-sided cap", &mesh);
}

#[test]
fn a_mesh_with_shading_normals_passes_with_the_option() {
    let cap = SphereCapSurface::from_bulge(2.0, 1.5, 0.4).expect("cap");
    let (p, uv, idx) = cap.tessellate(16);
    // Normals of the sphere itself: smooth, not perpendicular to the facets.
    let centre = Vec3::new(0.0, 0.0, -cap.radius());
    let normals: Vec<Vec3> = p.iter().map(|q| *q - centre).collect();
    let mesh = MeshSurface::new(&p, &uv, &idx)
        .expect("mesh")
        .with_normals(&normals)
        .expect("normals");
    let strict = check(&mesh);
    assert!(strict.failed(Property::NormalPerpendicular), "{strict}");
    let options = CheckOptions {
        shading_normals: true,
        ..CheckOptions::default()
    };
    let report = check_raycaster(&mesh, &options);
    assert!(report.is_ok(), "{report}");
}

#[test]
fn a_mirroring_transform_fails_orientation_unless_allowed() {
    let quad = QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::Y, 2.0, 1.0)
        .expect("quad")
        .with_transform(Mat4::from_scale(Vec3::new(-1.0, 1.0, 1.0)))
        .expect("invertible");
    let report = check(&quad);
    assert!(report.failed(Property::Orientation), "{report}");
    assert_eq!(report.failures().len(), 1, "{report}");
    let options = CheckOptions {
        unmirrored: false,
        ..CheckOptions::default()
    };
    assert!(check_raycaster(&quad, &options).is_ok());
}

#[test]
fn a_mesh_in_an_atlas_region_passes_with_its_uv_region() {
    let quad = QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::Y, 2.0, 1.0).expect("quad");
    let (p, uv, idx) = quad.tessellate(4);
    let (lo, hi) = (Vec2::new(0.5, 0.0), Vec2::new(1.0, 0.25));
    let atlas: Vec<Vec2> = uv.iter().map(|t| lo + *t * (hi - lo)).collect();
    let mesh = MeshSurface::new(&p, &atlas, &idx).expect("mesh");
    // Most of the UV square is not on this mesh: those samples are skipped.
    let whole = check(&mesh);
    assert!(whole.is_ok() && whole.located() < 20, "{whole}");
    let options = CheckOptions {
        uv_min: lo,
        uv_max: hi,
        ..CheckOptions::default()
    };
    let report = check_raycaster(&mesh, &options);
    assert!(report.is_ok(), "{report}");
    assert_eq!(report.located(), 64);
}

/// A closed UV sphere (poles, a seam, the far side behind every point):
/// `(positions, uvs, indices)`, counter-clockwise seen from outside.
fn uv_sphere(rings: u32, segments: u32) -> (Vec<Vec3>, Vec<Vec2>, Vec<u32>) {
    let (mut p, mut uv, mut idx) = (vec![], vec![], vec![]);
    for j in 0..=rings {
        for i in 0..=segments {
            let t = Vec2::new(i as f32 / segments as f32, j as f32 / rings as f32);
            let (theta, phi) = (t.x * std::f32::consts::TAU, t.y * std::f32::consts::PI);
            // u runs east seen from outside, v runs from the north pole down.
            p.push(Vec3::new(
                phi.sin() * theta.sin(),
                phi.cos(),
                phi.sin() * theta.cos(),
            ));
            uv.push(t);
        }
    }
    let row = segments + 1;
    for j in 0..rings {
        for i in 0..segments {
            let a = j * row + i;
            idx.extend([a, a + row, a + 1, a + 1, a + row, a + row + 1]);
        }
    }
    (p, uv, idx)
}

#[test]
fn a_closed_sphere_mesh_passes() {
    let (p, uv, idx) = uv_sphere(24, 48);
    let mesh = MeshSurface::new(&p, &uv, &idx).expect("mesh");
    let options = CheckOptions {
        samples: 200,
        ..CheckOptions::default()
    };
    let report = check_raycaster(&mesh, &options);
    assert!(report.is_ok(), "{report}");
}

#[test]
fn height_field_passes() {
    use diegetic::terrain::HeightField;
    // Rolling hills over 64 × 48 samples, 0.5 world units apart, off the origin.
    let field = HeightField::from_fn(64, 48, 0.5, Vec2::new(-10.0, 4.0), |x, z| {
        1.5 * (0.21 * x).sin() * (0.17 * z).cos() + 0.05 * x
    })
    .expect("field");
    // Its normals are central differences of the samples (smooth shading), not
    // the exact bilinear patch's: the kit checks them as shading normals.
    let options = CheckOptions {
        shading_normals: true,
        ..CheckOptions::default()
    };
    let report = check_raycaster(&field, &options);
    assert!(report.is_ok(), "height field: {report}");
    assert!(report.located() >= 60, "height field: {report}");
    assert!(report.casts() >= 150, "height field: {report}");
    // A flat field's normals are exact, so it passes the strict check too.
    let flat = HeightField::from_fn(8, 8, 2.0, Vec2::ZERO, |_, _| 3.0).expect("flat");
    assert_passes("flat height field", &flat);
}
