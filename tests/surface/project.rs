//! `SurfaceRaycaster::project` on the analytic surfaces: no point of the
//! surface (sampled densely through `locate`) is nearer than the answer, and
//! an answer inside the UV square is a true foot point (the offset is along
//! the normal), to 1e-5 — under no placement, a rigid one with uniform
//! scale, and (refined numerically) a non-uniform scale.

use diegetic::glam::{EulerRot, Mat4, Quat, Vec2, Vec3};
use diegetic::{CylinderFacing, CylinderSurface, QuadSurface, SphereCapSurface, SurfaceRaycaster};

struct Rng(u64);
impl Rng {
    fn f(&mut self) -> f32 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 40) as f32 / (1u64 << 24) as f32
    }
    fn v(&mut self, r: f32) -> Vec3 {
        Vec3::new(self.f() - 0.5, self.f() - 0.5, self.f() - 0.5) * 2.0 * r
    }
}

fn placements() -> [(&'static str, Mat4, f32); 3] {
    [
        ("identity", Mat4::IDENTITY, 1e-5),
        (
            "rotated, scaled 1.7, moved",
            Mat4::from_scale_rotation_translation(
                Vec3::splat(1.7),
                Quat::from_euler(EulerRot::XYZ, 0.4, -0.9, 0.2),
                Vec3::new(2.0, -1.0, 3.0),
            ),
            1e-5,
        ),
        (
            "non-uniform scale",
            Mat4::from_scale_rotation_translation(
                Vec3::new(1.6, 0.7, 1.2),
                Quat::from_euler(EulerRot::XYZ, -0.3, 0.5, 0.1),
                Vec3::new(-1.0, 0.5, 0.0),
            ),
            1e-4,
        ),
    ]
}

/// Checks `surface.project` at 600 points around `center`.
fn check(name: &str, surface: &dyn SurfaceRaycaster, center: Vec3, radius: f32, tol: f32) {
    let n = 160;
    let samples: Vec<Vec3> = (0..=n)
        .flat_map(|j| (0..=n).map(move |i| Vec2::new(i as f32 / n as f32, j as f32 / n as f32)))
        .filter_map(|uv| surface.locate(uv).map(|p| p.position))
        .collect();
    assert!(samples.len() > 1000, "{name}: locate works");
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for _ in 0..600 {
        let q = center + rng.v(radius * 1.5);
        let hit = surface
            .project(q, f32::INFINITY)
            .unwrap_or_else(|| panic!("{name}: no answer at {q}"));
        let sampled = samples
            .iter()
            .map(|p| p.distance(q))
            .fold(f32::INFINITY, f32::min);
        let scale = 1.0 + radius + q.length();
        assert!(
            hit.distance <= sampled + tol * scale,
            "{name}: at {q} project {} but a sample is at {sampled}",
            hit.distance
        );
        assert!((hit.position.distance(q) - hit.distance).abs() <= tol * scale);
        let back = surface.locate(hit.uv).expect("the answer's uv locates");
        assert!(
            back.position.distance(hit.position) <= tol * scale,
            "{name}: uv matches position"
        );
        let inside = hit.uv.min_element() > 1e-3 && hit.uv.max_element() < 1.0 - 1e-3;
        if inside && hit.distance > 1e-3 {
            let off = (q - hit.position) / hit.distance;
            let along = off.cross(hit.normal.normalize()).length();
            assert!(
                along <= 10.0 * tol * scale / hit.distance.min(1.0),
                "{name}: at {q} offset not along the normal ({along})"
            );
        }
        let side = (q - hit.position).dot(hit.normal) >= 0.0;
        assert_eq!(hit.front_face, side, "{name}: front_face");
    }
    assert!(surface.project(Vec3::NAN, 1.0).is_none());
    assert!(surface.project(center, -1.0).is_none());
}

#[test]
fn quad_projects_exactly() {
    for (label, model, tol) in placements() {
        let quad = QuadSurface::new(
            Vec3::new(-1.0, 0.8, 0.0),
            Vec3::new(2.0, 0.0, 0.3),
            Vec3::new(0.2, -1.6, 0.0),
        )
        .expect("quad")
        .with_transform(model)
        .expect("placed");
        let c = model.transform_point3(Vec3::ZERO);
        check(&format!("quad {label}"), &quad, c, 2.0, tol.min(1e-5));
    }
}

#[test]
fn cylinder_projects_exactly() {
    for facing in [CylinderFacing::Inward, CylinderFacing::Outward] {
        for (label, model, tol) in placements() {
            let cyl = CylinderSurface::new(2.0, 2.2, 1.5, facing)
                .expect("cylinder")
                .with_transform(model)
                .expect("placed");
            let c = model.transform_point3(Vec3::ZERO);
            check(&format!("cylinder {facing:?} {label}"), &cyl, c, 3.0, tol);
        }
    }
}

#[test]
fn sphere_cap_projects_exactly() {
    for (label, model, tol) in placements() {
        let cap = SphereCapSurface::new(1.6, 1.2, 1.5)
            .expect("cap")
            .with_transform(model)
            .expect("placed");
        let c = model.transform_point3(Vec3::ZERO);
        check(&format!("sphere cap {label}"), &cap, c, 1.5, tol);
    }
}

#[test]
fn max_distance_limits_the_answer() {
    let quad = QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::Y, 2.0, 1.0).expect("quad");
    let q = Vec3::new(0.2, 0.1, 0.5);
    assert!(quad.project(q, 0.49).is_none());
    let hit = quad.project(q, 0.51).expect("within");
    assert!((hit.distance - 0.5).abs() < 1e-6);
    assert!(hit.front_face, "the front faces +z");
    assert!(!quad.project(-q, 1.0).expect("behind").front_face);
}
