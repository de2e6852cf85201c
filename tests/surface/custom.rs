//! A custom `SurfaceRaycaster` the way a host writes one over its own physics:
//! the engine finds a triangle and barycentrics (here a plain Möller–Trumbore
//! loop stands in for it), `surface::triangle_hit` fills the hit, and a
//! `surface::UvIndex` built from the mesh buffers answers `locate`.
//!
//! The conformance kit passes it, and catches each classic bug injected into
//! it; through a `Panel` it drags past the edge (also with `dpdu`/`dpdv` left
//! at zero, through the locate-derived frame) and anchors widgets in 3D.

use crate::panel_support;

use diegetic::glam::{Mat4, Vec2, Vec3};
use diegetic::panel::{Contact, Panel};
use diegetic::surface::{UvIndex, triangle_hit};
use diegetic::testing::{CheckOptions, Property, Report, check_raycaster};
use diegetic::{
    CylinderFacing, CylinderSurface, PointerButton, PointerId, PointerInput, QuadSurface, Ray,
    Rect, Size, SurfaceHit, SurfacePoint, SurfaceRaycaster, Ui,
};
use panel_support::{Board, ClickBox, DragBar, values};

/// A bug a hand-written raycaster might have.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Bug {
    None,
    /// Weights passed in the engine's order (u, v, w) instead of the
    /// vertices' (w, u, v): the Bevy mesh-picking bug.
    WrongBarycentrics,
    /// The engine's UVs are bottom-left (OpenGL), reported unconverted.
    FlippedV,
    /// The hit's tangent frame left at zero.
    ZeroDpdu,
    /// A normal that was never normalised.
    NonUnitNormal,
    /// The distance in the units of a scaled physics world (×2).
    DistanceUnits,
    /// `expect` on a finite origin.
    PanicOnNan,
    /// `locate` not implemented.
    NoLocate,
    /// A collider a little smaller than the render mesh: rays near the
    /// border slip past.
    ShrunkCollider,
    /// `project` answers with the query point itself (distance 0) instead
    /// of the nearest surface point.
    ProjectIsQuery,
}

/// An indexed triangle mesh, ray cast by brute force.
struct HostMesh {
    positions: Vec<Vec3>,
    uvs: Vec<Vec2>,
    triangles: Vec<[u32; 3]>,
    index: UvIndex,
    bug: Bug,
}

impl HostMesh {
    fn new((positions, uvs, indices): (Vec<Vec3>, Vec<Vec2>, Vec<u32>), bug: Bug) -> Self {
        let index = UvIndex::new(&uvs, &indices).expect("valid buffers");
        let triangles = indices
            .chunks_exact(3)
            .map(|c| [c[0], c[1], c[2]])
            .collect();
        Self {
            positions,
            uvs,
            triangles,
            index,
            bug,
        }
    }

    /// Closest Möller–Trumbore hit: `(triangle, t, u, v)`.
    fn engine_raycast(&self, origin: Vec3, dir: Vec3) -> Option<(usize, f32, f32, f32)> {
        let mut best: Option<(usize, f32, f32, f32)> = None;
        for (i, tri) in self.triangles.iter().enumerate() {
            let [a, b, c] = tri.map(|k| self.positions[k as usize]);
            let (e1, e2) = (b - a, c - a);
            let p = dir.cross(e2);
            let det = e1.dot(p);
            if det.abs() < 1e-12 {
                continue;
            }
            let s = origin - a;
            let u = s.dot(p) / det;
            let q = s.cross(e1);
            let v = dir.dot(q) / det;
            let t = e2.dot(q) / det;
            let inside = u >= -1e-6 && v >= -1e-6 && u + v <= 1.0 + 1e-6;
            if inside && t >= 0.0 && best.is_none_or(|b| t < b.1) {
                best = Some((i, t, u, v));
            }
        }
        best
    }
}

impl SurfaceRaycaster for HostMesh {
    fn cast(&self, ray: &Ray) -> Option<SurfaceHit> {
        if self.bug == Bug::PanicOnNan {
            assert!(ray.origin().is_finite(), "the engine rejects NaN rays");
        } else if !ray.is_valid() {
            return None;
        }
        let (tri, _t, u, v) = self.engine_raycast(ray.origin(), ray.direction())?;
        let ids = self.triangles[tri];
        let corners = ids.map(|k| self.positions[k as usize]);
        let uvs = ids.map(|k| self.uvs[k as usize]);
        let weights = match self.bug {
            Bug::WrongBarycentrics => Vec3::new(u, v, 1.0 - u - v),
            _ => Vec3::new(1.0 - u - v, u, v),
        };
        let mut hit = triangle_hit(corners, uvs, weights, ray)?;
        hit.triangle = Some(tri as u32);
        let near_border = hit.uv.min_element() < 0.005 || hit.uv.max_element() > 0.995;
        if self.bug == Bug::ShrunkCollider && near_border {
            return None;
        }
        match self.bug {
            Bug::FlippedV => hit.uv.y = 1.0 - hit.uv.y,
            Bug::ZeroDpdu => {
                hit.dpdu = Vec3::ZERO;
                hit.dpdv = Vec3::ZERO;
            }
            Bug::NonUnitNormal => hit.normal *= 2.0,
            Bug::DistanceUnits => hit.distance *= 2.0,
            _ => {}
        }
        Some(hit)
    }

    fn locate(&self, uv: Vec2) -> Option<SurfacePoint> {
        if self.bug == Bug::NoLocate {
            return None;
        }
        self.index.locate(uv, &self.positions)
    }

    fn project(&self, point: Vec3, max_distance: f32) -> Option<SurfaceHit> {
        if self.bug != Bug::ProjectIsQuery
            || !point.is_finite()
            || max_distance.is_nan()
            || max_distance < 0.0
        {
            return None;
        }
        let down = self.cast(&Ray::new(point + Vec3::Z * 10.0, -Vec3::Z))?;
        Some(SurfaceHit {
            position: point,
            distance: 0.0,
            ..down
        })
    }
}

fn cylinder_mesh() -> (Vec<Vec3>, Vec<Vec2>, Vec<u32>) {
    CylinderSurface::new(2.0, 1.5, 1.0, CylinderFacing::Outward)
        .expect("cylinder")
        .tessellate(12)
}

fn check(bug: Bug) -> Report {
    let mesh = HostMesh::new(cylinder_mesh(), bug);
    check_raycaster(&mesh, &CheckOptions::default())
}

/// The kit flags `property` for `bug` and explains it in its Display.
fn assert_caught(bug: Bug, property: Property) {
    let report = check(bug);
    assert!(!report.is_ok(), "{bug:?} passed: {report}");
    assert!(
        report.failed(property),
        "{bug:?} not caught as {property}: {report}"
    );
    let text = report.to_string();
    assert!(text.contains(property.name()), "{text}");
    let example = &report.failure(property).expect("failed").example;
    assert!(!example.is_empty());
}

#[test]
fn the_helper_built_raycaster_passes_the_kit() {
    let report = check(Bug::None);
    assert!(report.is_ok(), "{report}");
    assert!(report.to_string().contains("ok"), "{report}");
}

#[test]
fn wrong_barycentrics_are_caught() {
    assert_caught(Bug::WrongBarycentrics, Property::RoundTrip);
}

#[test]
fn flipped_v_is_caught() {
    assert_caught(Bug::FlippedV, Property::RoundTrip);
}

#[test]
fn zero_dpdu_is_caught() {
    assert_caught(Bug::ZeroDpdu, Property::Dpdu);
    assert!(check(Bug::ZeroDpdu).failed(Property::Dpdv));
}

#[test]
fn a_non_unit_normal_is_caught() {
    assert_caught(Bug::NonUnitNormal, Property::NormalUnit);
}

#[test]
fn distances_in_the_wrong_units_are_caught() {
    assert_caught(Bug::DistanceUnits, Property::Distance);
}

#[test]
fn a_panic_on_a_nan_ray_is_reported_not_propagated() {
    assert_caught(Bug::PanicOnNan, Property::Panic);
    let report = check(Bug::PanicOnNan);
    let example = &report.failure(Property::Panic).expect("panicked").example;
    assert!(example.contains("NaN rays"), "{example}");
    // Everything else about the surface is still checked.
    assert_eq!(report.failures().len(), 1, "{report}");
}

#[test]
fn a_collider_smaller_than_the_canvas_is_caught_at_the_edges() {
    assert_caught(Bug::ShrunkCollider, Property::Edge);
}

#[test]
fn a_project_that_answers_the_query_point_is_caught() {
    assert_caught(Bug::ProjectIsQuery, Property::Project);
}

#[test]
fn a_missing_locate_is_reported() {
    assert_caught(Bug::NoLocate, Property::LocateMissing);
}

#[test]
fn the_kit_is_deterministic_and_follows_its_seed() {
    let a = check(Bug::WrongBarycentrics);
    let b = check(Bug::WrongBarycentrics);
    assert_eq!(a, b);
    let mesh = HostMesh::new(cylinder_mesh(), Bug::WrongBarycentrics);
    let other = check_raycaster(
        &mesh,
        &CheckOptions {
            seed: 7,
            ..CheckOptions::default()
        },
    );
    assert_ne!(
        a.failure(Property::RoundTrip).map(|f| &f.example),
        other.failure(Property::RoundTrip).map(|f| &f.example)
    );
}

// ----- through a panel ------------------------------------------------------------

const CANVAS: Size = Size::new(400.0, 100.0);
const DOWN: PointerInput = PointerInput::Down(PointerButton::Primary);
const UP: PointerInput = PointerInput::Up(PointerButton::Primary);

/// A 4 × 1 world-unit flat mesh facing +z, u along +x, v down.
fn flat_mesh() -> (Vec<Vec3>, Vec<Vec2>, Vec<u32>) {
    QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::Y, 4.0, 1.0)
        .expect("quad")
        .tessellate(6)
}

fn drag_panel(bug: Bug) -> Panel {
    let mut ui = Ui::new(CANVAS);
    let root = ui.set_root(Board {
        rects: vec![Rect::new(0.0, 30.0, 400.0, 40.0)],
    });
    ui.add_child(root, DragBar).expect("live root");
    Panel::new(ui, HostMesh::new(flat_mesh(), bug))
}

/// Presses at x = −1 (texel 100) and moves the ray sideways in 0.25 steps
/// to x = 4, well past the right edge at x = 2. Returns the slider values
/// and contacts of the moves.
fn drag_right(panel: &mut Panel) -> (Vec<f32>, Vec<Contact>) {
    let p = PointerId::RIGHT_HAND;
    let ray = |x: f32| Ray::new(Vec3::new(x, 0.0, 2.0), Vec3::new(0.0, 0.0, -3.0));
    let down = panel.pointer_ray(p, &ray(-1.0), DOWN);
    assert_eq!(down.contact, Contact::Canvas);
    values(panel);
    let mut seen = Vec::new();
    let mut contacts = Vec::new();
    for i in 1..=20 {
        let out = panel.pointer_ray(p, &ray(-1.0 + 0.25 * i as f32), PointerInput::Move);
        contacts.push(out.contact);
        seen.extend(values(panel));
    }
    panel.pointer_ray(p, &ray(4.0), UP);
    assert_eq!(panel.ui().captured(p), None);
    (seen, contacts)
}

fn assert_follows_exactly(seen: &[f32], contacts: &[Contact]) {
    assert_eq!(seen.len(), 20, "one value per move: {seen:?} {contacts:?}");
    // 0.25 world units = 25 texels, on and past the surface alike.
    for (i, v) in seen.iter().enumerate() {
        let want = 100.0 + 25.0 * (i + 1) as f32;
        assert!((v - want).abs() < 0.05, "move {}: {v} vs {want}", i + 1);
    }
    assert_eq!(
        contacts.iter().filter(|c| **c == Contact::PastEdge).count(),
        8
    );
}

#[test]
fn a_helper_built_raycaster_drags_past_the_edge() {
    let mut panel = drag_panel(Bug::None);
    let (seen, contacts) = drag_right(&mut panel);
    assert_follows_exactly(&seen, &contacts);
}

#[test]
fn missing_dpdu_dpdv_fall_back_to_a_frame_from_locate() {
    let mut panel = drag_panel(Bug::ZeroDpdu);
    let (seen, contacts) = drag_right(&mut panel);
    assert_follows_exactly(&seen, &contacts);
}

#[test]
fn without_dpdu_dpdv_and_locate_a_drag_past_the_edge_is_held() {
    // The documented last resort: nothing to extrapolate with.
    let mut ui = Ui::new(CANVAS);
    let root = ui.set_root(Board {
        rects: vec![Rect::new(0.0, 30.0, 400.0, 40.0)],
    });
    ui.add_child(root, DragBar).expect("live root");
    struct Bare(HostMesh);
    impl SurfaceRaycaster for Bare {
        fn cast(&self, ray: &Ray) -> Option<SurfaceHit> {
            self.0.cast(ray)
        }
    }
    let mut panel = Panel::new(ui, Bare(HostMesh::new(flat_mesh(), Bug::ZeroDpdu)));
    let (seen, contacts) = drag_right(&mut panel);
    assert_eq!(seen.len(), 12, "moves on the surface only: {seen:?}");
    assert_eq!(contacts.iter().filter(|c| **c == Contact::Held).count(), 8);
    assert!(
        panel
            .widget_to_world(panel.ui().root().expect("root"))
            .is_none()
    );
}

#[test]
fn widget_to_world_and_window_bounds_work_through_the_uv_index() {
    let mut ui = Ui::new(CANVAS);
    let root = ui.set_root(Board {
        rects: vec![Rect::new(300.0, 20.0, 40.0, 60.0)],
    });
    let button = ui
        .add_child(
            root,
            ClickBox {
                name: "b",
                log: None,
            },
        )
        .expect("live root");
    ui.update();
    let mut panel = Panel::new(ui, HostMesh::new(flat_mesh(), Bug::None));
    panel.update();
    // Texel (320, 50) of 400 × 100 on the 4 × 1 quad: x = −2 + 3.2, y = 0.
    let anchor = panel.widget_to_world(button).expect("located");
    assert!(
        (anchor.position - Vec3::new(1.2, 0.0, 0.0)).length() < 1e-5,
        "{anchor:?}"
    );
    assert_eq!(anchor.normal, Vec3::Z);
    assert!(anchor.triangle.is_some());
    // Moved with the panel's transform, too.
    panel
        .set_transform(Mat4::from_translation(Vec3::new(0.0, 0.0, -5.0)))
        .expect("invertible");
    let moved = panel.widget_to_world(button).expect("located");
    assert!((moved.position - Vec3::new(1.2, 0.0, -5.0)).length() < 1e-5);

    // An orthographic view: world x in [-4, 4], y in [-2, 2] fill 800 × 400 pixels.
    let view_proj = Mat4::from_scale(Vec3::new(0.25, 0.5, 1.0));
    let bounds = panel
        .accessibility_window_bounds(button, view_proj, Vec2::new(800.0, 400.0))
        .expect("visible");
    // World x 1.0..1.4, y 0.3..-0.3.
    let want = Rect::from_min_max(Vec2::new(500.0, 170.0), Vec2::new(540.0, 230.0));
    assert!(
        bounds.min.distance(want.min) < 0.5 && bounds.max.distance(want.max) < 0.5,
        "{bounds:?}"
    );

    // And the clicks land on it.
    let ray = Ray::new(Vec3::new(1.2, 0.0, 0.0), -Vec3::Z);
    panel.ui_mut().drain_actions().for_each(drop);
    let clicked = panel_support::click(&mut panel, PointerId::MOUSE, &ray);
    assert_eq!(clicked, vec![button]);
}

#[test]
fn a_raycaster_that_always_panics_is_reported_and_the_check_stops() {
    struct Broken;
    impl SurfaceRaycaster for Broken {
        fn cast(&self, _ray: &Ray) -> Option<SurfaceHit> {
            panic!("cast is broken");
        }
        fn locate(&self, _uv: Vec2) -> Option<SurfacePoint> {
            panic!("locate is broken");
        }
    }
    let report = check_raycaster(&Broken, &CheckOptions::default());
    assert!(report.failed(Property::Panic), "{report}");
    assert!(report.stopped(), "{report}");
    assert_eq!(report.failures().len(), 1, "{report}");
    assert!(report.failure(Property::Panic).expect("panic").count <= 8);
    assert!(report.to_string().contains("stopped early"), "{report}");
}
