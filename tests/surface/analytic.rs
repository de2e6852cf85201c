//! Analytic surfaces: exact casts agree with their own tessellations (within
//! the chord error), `locate(hit.uv)` returns the hit, tangent frames match
//! finite differences of `locate`, and facing/normals are consistent.

use diegetic::glam::{Mat4, Quat, Vec2, Vec3};
use diegetic::{
    CylinderFacing, CylinderSurface, MeshSurface, QuadSurface, Ray, SphereCapSurface,
    SurfaceRaycaster,
};

struct Rng(u64);
impl Rng {
    fn f(&mut self) -> f32 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 40) as f32 / (1u64 << 24) as f32
    }
}

fn placement() -> Mat4 {
    Mat4::from_scale_rotation_translation(
        Vec3::new(1.0, 1.0, 1.0),
        Quat::from_euler(diegetic::glam::EulerRot::YXZ, 0.4, -0.2, 0.1),
        Vec3::new(0.5, 1.5, -2.0),
    )
}

/// Casts rays from in front of the surface at points of the surface, towards
/// `locate(uv)` for random UVs; compares exact vs tessellated and checks
/// `locate(hit.uv)`.
fn check(name: &str, s: &dyn SurfaceRaycaster, mesh: &MeshSurface, eye_offset: f32, uv_tol: f32) {
    let mut rng = Rng(99);
    let mut checked = 0;
    for _ in 0..2000 {
        let uv = Vec2::new(rng.f() * 0.98 + 0.01, rng.f() * 0.98 + 0.01);
        let target = s.locate(uv).expect("uv inside");
        // From the front, somewhat oblique.
        let jitter = (target.dpdu.normalize() * (rng.f() - 0.5)
            + target.dpdv.normalize() * (rng.f() - 0.5))
            * 0.6;
        let eye = target.position + (target.normal + jitter) * eye_offset;
        let ray = Ray::new(eye, target.position - eye);
        let hit = s
            .cast(&ray)
            .unwrap_or_else(|| panic!("{name}: ray at {uv} missed"));
        assert!(hit.front_face, "{name}: front ray reported back face");
        assert!(hit.normal.dot(ray.direction()) < 0.0);
        // The closest hit may be another part only if it is nearer.
        assert!(hit.distance <= (target.position - eye).length() * (1.0 + 1e-4) + 1e-5);
        if (hit.uv - uv).length() < 1e-3 {
            checked += 1;
        }
        // locate(hit.uv) returns the hit position.
        let back = s.locate(hit.uv).expect("hit uv locatable");
        assert!(
            back.position.distance(hit.position) < 1e-4 * (1.0 + hit.distance),
            "{name}: locate({}) = {} but hit at {}",
            hit.uv,
            back.position,
            hit.position
        );
        assert!((back.normal - hit.normal).length() < 1e-4);
        // Tessellated mesh agrees within the chord error.
        let mh = mesh.cast(&ray).unwrap_or_else(|| {
            panic!("{name}: tessellation missed at {uv}: {ray:?} exact {hit:?}")
        });
        assert!(
            (mh.uv - hit.uv).abs().max_element() < uv_tol,
            "{name}: exact uv {} vs tessellated {} (tol {uv_tol})",
            hit.uv,
            mh.uv
        );
        // The mesh surface's own locate round-trips too.
        let mb = mesh.locate(mh.uv).expect("mesh uv locatable");
        assert!(mb.position.distance(mh.position) < 1e-4 * (1.0 + mh.distance));
    }
    assert!(
        checked > 1500,
        "{name}: only {checked} rays reached their target uv"
    );
}

/// ∂P/∂u and ∂P/∂v against central differences of `locate`.
fn check_frame(name: &str, s: &dyn SurfaceRaycaster) {
    let h = 1e-3;
    for &(u, v) in &[(0.5, 0.5), (0.1, 0.2), (0.9, 0.7), (0.3, 0.95)] {
        let p = s.locate(Vec2::new(u, v)).expect("inside");
        let du = (s.locate(Vec2::new(u + h, v)).expect("in").position
            - s.locate(Vec2::new(u - h, v)).expect("in").position)
            / (2.0 * h);
        let dv = (s.locate(Vec2::new(u, v + h)).expect("in").position
            - s.locate(Vec2::new(u, v - h)).expect("in").position)
            / (2.0 * h);
        assert!(
            (du - p.dpdu).length() < 2e-3 * p.dpdu.length(),
            "{name}: dpdu {} vs {du}",
            p.dpdu
        );
        assert!(
            (dv - p.dpdv).length() < 2e-3 * p.dpdv.length(),
            "{name}: dpdv {} vs {dv}",
            p.dpdv
        );
        let n = p.dpdv.cross(p.dpdu).normalize();
        assert!(
            n.dot(p.normal) > 0.999,
            "{name}: normal {} vs dpdv×dpdu {n}",
            p.normal
        );
    }
}

fn mesh_of(t: (Vec<Vec3>, Vec<Vec2>, Vec<u32>)) -> MeshSurface {
    MeshSurface::new(&t.0, &t.1, &t.2).expect("tessellation is a valid mesh")
}

#[test]
fn quad_exact_vs_tessellated() {
    let q = QuadSurface::from_center(Vec3::new(0.0, 1.0, -2.0), Vec3::X, Vec3::Y, 1.6, 0.9)
        .and_then(|q| q.with_transform(placement()))
        .expect("quad");
    let mesh = mesh_of(q.tessellate(128));
    check("quad", &q, &mesh, 1.5, 1e-4);
    check_frame("quad", &q);
    // Skewed parallelogram, no transform.
    let p = QuadSurface::new(
        Vec3::ZERO,
        Vec3::new(2.0, 0.0, 0.3),
        Vec3::new(0.4, -1.0, 0.0),
    )
    .expect("quad");
    check("parallelogram", &p, &mesh_of(p.tessellate(128)), 2.0, 1e-4);
    check_frame("parallelogram", &p);
}

#[test]
fn cylinder_exact_vs_tessellated() {
    for facing in [CylinderFacing::Inward, CylinderFacing::Outward] {
        let (r, arc) = (2.0, 2.2);
        let c = CylinderSurface::new(r, arc, 1.2, facing)
            .and_then(|c| c.with_transform(placement()))
            .expect("cylinder");
        let segments = 128;
        let chord = r * (1.0 - (arc / (2.0 * segments as f32)).cos());
        // A chord error of `chord` world units shifts the hit along the
        // surface by at most ~chord·tan(incidence) (< 2·chord here); in u that
        // is divided by the arc length.
        let tol = 4.0 * chord / (r * arc) + 1e-4;
        let mesh = mesh_of(c.tessellate(segments));
        let offset = if facing == CylinderFacing::Inward {
            0.8
        } else {
            2.0
        };
        check(&format!("cylinder {facing:?}"), &c, &mesh, offset, tol);
        check_frame(&format!("cylinder {facing:?}"), &c);
    }
}

#[test]
fn sphere_cap_exact_vs_tessellated() {
    let s = SphereCapSurface::from_bulge(1.6, 1.2, 0.25)
        .and_then(|s| s.with_transform(placement()))
        .expect("cap");
    let segments = 128;
    let r = s.radius();
    // Chord error of one cell (its diagonal spans at most ~1/segments of the
    // larger side).
    let cell = 1.6_f32.hypot(1.2) / segments as f32;
    let chord = cell * cell / (8.0 * r);
    let tol = 4.0 * chord / 1.2 + 1e-4;
    let mesh = mesh_of(s.tessellate(segments));
    check("sphere cap", &s, &mesh, 2.0, tol);
    check_frame("sphere cap", &s);
    // The apex bulges `bulge` in front of the corners.
    let apex = s.locate(Vec2::splat(0.5)).expect("apex");
    let corner = s.locate(Vec2::ZERO).expect("corner");
    let local = placement().inverse();
    let dz = local.transform_point3(apex.position).z - local.transform_point3(corner.position).z;
    assert!((dz - 0.25).abs() < 1e-5, "bulge {dz}");
}

#[test]
fn mesh_locate_round_trips_and_frame_matches_finite_differences() {
    // A bumpy grid with unique UVs under a non-uniform transform.
    let n = 24;
    let (mut p, mut uv, mut idx) = (vec![], vec![], vec![]);
    for j in 0..=n {
        for i in 0..=n {
            let (u, v) = (i as f32 / n as f32, j as f32 / n as f32);
            p.push(Vec3::new(
                u * 2.0,
                (1.0 - v) * 1.5,
                0.2 * (u * 6.0).sin() * (v * 4.0).cos(),
            ));
            uv.push(Vec2::new(u, v));
        }
    }
    for j in 0..n {
        for i in 0..n {
            let a = j * (n + 1) + i;
            idx.extend_from_slice(&[a, a + n + 1, a + 1, a + 1, a + n + 1, a + n + 2]);
        }
    }
    let model = Mat4::from_scale(Vec3::new(2.0, 0.5, 1.0)) * placement();
    let m = MeshSurface::new(&p, &uv, &idx)
        .and_then(|m| m.with_transform(model))
        .expect("mesh");
    let mut rng = Rng(5);
    for _ in 0..2000 {
        let uv = Vec2::new(rng.f(), rng.f());
        let t = m.locate(uv).expect("inside");
        let eye = t.position + t.normal * 3.0;
        let hit = m.cast(&Ray::new(eye, t.position - eye)).expect("hit");
        let back = m.locate(hit.uv).expect("locatable");
        assert!(back.position.distance(hit.position) < 1e-4 * (1.0 + hit.distance));
        // Within one triangle position is linear in uv: dpdu/dpdv are exact
        // there, so a small step stays on the tangent plane.
        let h = 1e-4;
        let step = m.locate(hit.uv + Vec2::new(h, 0.0));
        if let Some(s) = step.filter(|s| s.triangle == hit.triangle) {
            assert!((s.position - (hit.position + hit.dpdu * h)).length() < 1e-5);
        }
        let step = m.locate(hit.uv + Vec2::new(0.0, h));
        if let Some(s) = step.filter(|s| s.triangle == hit.triangle) {
            assert!((s.position - (hit.position + hit.dpdv * h)).length() < 1e-5);
        }
    }
}

#[test]
fn tangent_plane_extrapolates_past_the_edge() {
    let q = QuadSurface::new(
        Vec3::new(0.0, 1.0, 0.0),
        Vec3::new(2.0, 0.0, 0.0),
        Vec3::new(0.0, -1.0, 0.0),
    )
    .expect("quad");
    let hit = q
        .cast(&Ray::new(Vec3::new(1.9, 0.5, 1.0), -Vec3::Z))
        .expect("hit");
    // The pointer moves off the right edge: the quad misses, the plane does not.
    let outside = Ray::new(Vec3::new(3.0, 0.25, 1.0), -Vec3::Z);
    assert!(q.cast(&outside).is_none());
    let uv = hit
        .point()
        .tangent_plane_uv(&outside)
        .expect("extrapolated");
    assert!((uv - Vec2::new(1.5, 0.75)).length() < 1e-5, "{uv}");
}

#[test]
fn facing_and_max_distance_options() {
    let c = CylinderSurface::new(1.0, 3.0, 1.0, CylinderFacing::Inward).expect("cyl");
    // From outside the cylinder, looking at the panel's back.
    let ray = Ray::new(Vec3::new(0.0, 0.0, -3.0), Vec3::Z);
    let h = c.cast(&ray).expect("two-sided hit");
    assert!(!h.front_face);
    assert!((h.distance - 2.0).abs() < 1e-5);
    assert!(
        c.with_hit_faces(diegetic::HitFaces::FrontOnly)
            .cast(&ray)
            .is_none(),
        "arc spans < π: no front part on the ray"
    );
    let ray_in = Ray::new(Vec3::ZERO, -Vec3::Z);
    assert!(
        c.with_hit_faces(diegetic::HitFaces::FrontOnly)
            .cast(&ray_in)
            .expect("front")
            .front_face
    );
    assert!(
        c.with_max_distance(0.5)
            .expect("ok")
            .cast(&ray_in)
            .is_none()
    );
    let s = SphereCapSurface::new(1.0, 1.0, 2.0)
        .expect("cap")
        .with_hit_faces(diegetic::HitFaces::FrontOnly);
    assert!(
        s.cast(&Ray::new(Vec3::new(0.0, 0.0, -5.0), Vec3::Z))
            .is_none()
    );
    assert!(
        s.cast(&Ray::new(Vec3::new(0.0, 0.0, 5.0), -Vec3::Z))
            .is_some()
    );
    let q = QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::Y, 1.0, 1.0)
        .expect("q")
        .with_hit_faces(diegetic::HitFaces::FrontOnly);
    assert!(
        q.cast(&Ray::new(Vec3::new(0.0, 0.0, -1.0), Vec3::Z))
            .is_none()
    );
    let hq = q
        .cast(&Ray::new(Vec3::new(-0.25, 0.25, 1.0), -Vec3::Z))
        .expect("front");
    assert!(
        (hq.uv - Vec2::new(0.25, 0.25)).length() < 1e-6,
        "uv (0,0) is top-left: {}",
        hq.uv
    );
}
