//! Capture past the edge: a drag that starts on a slider-like widget and
//! leaves the surface sideways keeps following the ray (its value keeps
//! changing monotonically) until release.

use crate::panel_support;

use diegetic::glam::{Vec2, Vec3};
use diegetic::panel::{Contact, Panel};
use diegetic::{
    CylinderFacing, CylinderSurface, PointerButton, PointerId, PointerInput, QuadSurface, Ray,
    Rect, Size, SphereCapSurface, SurfaceRaycaster, Ui,
};
use panel_support::{Board, DragBar, locate_texel, rotate, values};

const CANVAS: Size = Size::new(400.0, 100.0);
const DOWN: PointerInput = PointerInput::Down(PointerButton::Primary);
const UP: PointerInput = PointerInput::Up(PointerButton::Primary);

fn slider_panel(surface: Box<dyn SurfaceRaycaster + Send>) -> Panel {
    let mut ui = Ui::new(CANVAS);
    let root = ui.set_root(Board {
        rects: vec![Rect::new(0.0, 30.0, 400.0, 40.0)],
    });
    ui.add_child(root, DragBar).expect("live root");
    Panel::from_boxed(ui, surface)
}

/// Presses at texel (100, 50) with a ray from `eye`, then turns the ray about
/// `axis` in `steps` equal steps of `step` radians (in the direction that
/// moves the hit towards +u), releasing at the end. Returns the values seen
/// after the press and the contacts of every move.
fn drag_off_the_side(
    panel: &mut Panel,
    eye: Vec3,
    axis: Vec3,
    step: f32,
    steps: usize,
) -> (Vec<f32>, Vec<Contact>) {
    let p = PointerId::RIGHT_HAND;
    let start = locate_texel(panel.surface(), CANVAS, Vec2::new(100.0, 50.0));
    let dir0 = start.position - eye;
    let pressed = panel.pointer_ray(p, &Ray::new(eye, dir0), DOWN);
    assert_eq!(pressed.contact, Contact::Canvas);
    assert!(panel.ui().captured(p).is_some(), "the press captures");
    assert_eq!(values(panel), vec![pressed.texel.expect("texel").x]);

    // Which way of turning moves the hit to +u.
    let probe = panel
        .cast(&Ray::new(eye, rotate(dir0, axis, 0.01)))
        .expect("still on the surface");
    let sign = if probe.uv.x > start.uv.x { 1.0 } else { -1.0 };

    let mut seen = Vec::new();
    let mut contacts = Vec::new();
    for i in 1..=steps {
        let ray = Ray::new(eye, rotate(dir0, axis, sign * step * i as f32));
        let out = panel.pointer_ray(p, &ray, PointerInput::Move);
        contacts.push(out.contact);
        assert!(panel.ui().captured(p).is_some(), "step {i}: capture kept");
        let v = values(panel);
        assert_eq!(
            v.len(),
            1,
            "step {i} ({:?}): one value per move",
            out.contact
        );
        seen.extend(v);
    }
    let last = Ray::new(eye, rotate(dir0, axis, sign * step * steps as f32));
    let released = panel.pointer_ray(p, &last, UP);
    assert_ne!(released.contact, Contact::Held);
    assert_eq!(panel.ui().captured(p), None, "release ends the capture");
    assert_eq!(panel.ui().pressed(p), None);
    // After release, moving off the surface sends nothing to the slider.
    let again = panel.pointer_ray(p, &last, PointerInput::Move);
    assert_eq!(values(panel), Vec::<f32>::new());
    assert!(matches!(again.contact, Contact::Miss | Contact::OffCanvas));
    (seen, contacts)
}

fn assert_follows(name: &str, values: &[f32], contacts: &[Contact]) {
    let off = contacts.iter().filter(|c| **c == Contact::PastEdge).count();
    assert!(
        off >= 10,
        "{name}: {off} moves past the edge ({contacts:?})"
    );
    assert_eq!(contacts.last(), Some(&Contact::PastEdge), "{name}");
    for w in values.windows(2) {
        assert!(w[1] > w[0], "{name}: value went from {} to {}", w[0], w[1]);
    }
    // Leaving the surface is seamless: no jump bigger than a few steps.
    let steps: Vec<f32> = values.windows(2).map(|w| w[1] - w[0]).collect();
    let typical = steps.iter().copied().fold(f32::INFINITY, f32::min);
    let biggest = steps.iter().copied().fold(0.0, f32::max);
    assert!(
        biggest < typical * 4.0,
        "{name}: steps from {typical} to {biggest}"
    );
    let last = *values.last().expect("values");
    assert!(
        last > CANVAS.width + 50.0,
        "{name}: followed to x = {last} only"
    );
}

#[test]
fn drag_off_a_sphere_cap_keeps_following() {
    let cap = SphereCapSurface::from_bulge(2.0, 0.5, 0.2).expect("cap");
    let mut panel = slider_panel(Box::new(cap));
    let (v, c) = drag_off_the_side(&mut panel, Vec3::new(0.0, 0.0, 3.0), Vec3::Y, 0.01, 60);
    assert_follows("sphere cap", &v, &c);
}

#[test]
fn drag_off_an_inward_cylinder_keeps_following() {
    let cyl = CylinderSurface::new(2.0, 1.2, 0.5, CylinderFacing::Inward).expect("cylinder");
    let mut panel = slider_panel(Box::new(cyl));
    // From the axis, turning the ray sweeps the arc linearly, then leaves it.
    let (v, c) = drag_off_the_side(&mut panel, Vec3::ZERO, Vec3::Y, 0.02, 60);
    assert_follows("cylinder", &v, &c);
}

#[test]
fn drag_off_the_canvas_rect_of_a_larger_surface_keeps_following() {
    // The canvas uses the left half of the quad's UVs; the right half is
    // surface without canvas, so the ray stays on the surface the whole time.
    let quad = QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::Y, 4.0, 0.5).expect("quad");
    let mut panel = slider_panel(Box::new(quad)).with_uv_rect(Vec2::ZERO, Vec2::new(0.5, 1.0));
    let p = PointerId::MOUSE;
    let eye_ray = |x: f32| Ray::new(Vec3::new(x, 0.0, 2.0), -Vec3::Z);
    // Texel 100 of 400 over u in [0, 0.5]: x = -2 + 4 * 0.125 = -1.5.
    let down = panel.pointer_ray(p, &eye_ray(-1.5), DOWN);
    assert_eq!(down.texel, Some(Vec2::new(100.0, 50.0)));
    values(&mut panel);
    let mut last = 100.0;
    for i in 1..=30 {
        let out = panel.pointer_ray(p, &eye_ray(-1.5 + 0.1 * i as f32), PointerInput::Move);
        let v = values(&mut panel);
        assert_eq!(v.len(), 1);
        assert!(v[0] > last);
        // Exact, since the surface is still hit: 0.1 world units = 20 texels.
        assert!((v[0] - (100.0 + 20.0 * i as f32)).abs() < 1e-2, "{v:?}");
        if v[0] > CANVAS.width {
            assert_eq!(out.contact, Contact::PastEdge);
            assert!(out.hit.is_some(), "the surface is still hit");
        }
        last = v[0];
    }
    // A free pointer on that part of the surface hovers nothing.
    panel.pointer_ray(p, &eye_ray(1.5), UP);
    let out = panel.pointer_ray(p, &eye_ray(1.5), PointerInput::Move);
    assert_eq!(out.contact, Contact::OffCanvas);
    assert_eq!(out.hovered, None);
}

#[test]
fn coming_back_onto_the_surface_lands_exactly_again() {
    let cap = SphereCapSurface::from_bulge(2.0, 0.5, 0.2).expect("cap");
    let mut panel = slider_panel(Box::new(cap));
    let p = PointerId::LEFT_HAND;
    let eye = Vec3::new(0.0, 0.0, 3.0);
    let target = |texel: Vec2| locate_texel(&cap, CANVAS, texel).position;
    panel.pointer_ray(
        p,
        &Ray::new(eye, target(Vec2::new(200.0, 50.0)) - eye),
        DOWN,
    );
    // Far off to the right, then back to a known texel.
    let off = panel.pointer_ray(
        p,
        &Ray::new(eye, Vec3::new(3.0, 0.0, -3.0)),
        PointerInput::Move,
    );
    assert_eq!(off.contact, Contact::PastEdge);
    assert!(off.texel.expect("extrapolated").x > CANVAS.width);
    let back = panel.pointer_ray(
        p,
        &Ray::new(eye, target(Vec2::new(300.0, 50.0)) - eye),
        PointerInput::Move,
    );
    assert_eq!(back.contact, Contact::Canvas);
    assert!(back.texel.expect("texel").distance(Vec2::new(300.0, 50.0)) < 0.01);
}
