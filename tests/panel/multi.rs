//! Several panels (nearest hit wins, leave/enter between them, capture stays
//! with its panel) and several pointers on one panel (independent hover,
//! press and capture).

use crate::panel_support;

use diegetic::glam::{Vec2, Vec3};
use diegetic::panel::{Contact, Panel, route_pointer_ray};
use diegetic::{PointerButton, PointerId, PointerInput, QuadSurface, Ray, Rect, Size, Ui};
use panel_support::{Board, ClickBox, DragBar, HoverLog, hover_log, values};

const CANVAS: Size = Size::new(200.0, 200.0);
const DOWN: PointerInput = PointerInput::Down(PointerButton::Primary);
const UP: PointerInput = PointerInput::Up(PointerButton::Primary);
const EYE: Vec3 = Vec3::new(0.0, 0.0, 5.0);

/// A panel on a `size`-wide square quad at `center` facing +z, with one
/// full-canvas box named `name` logging hovers. Returns the box id too.
fn one_box_panel(
    name: &'static str,
    center: Vec3,
    size: f32,
    log: &HoverLog,
) -> (Panel, diegetic::WidgetId) {
    let mut ui = Ui::new(CANVAS);
    let root = ui.set_root(Board {
        rects: vec![Rect::new(0.0, 0.0, 200.0, 200.0)],
    });
    let id = ui
        .add_child(
            root,
            ClickBox {
                name,
                log: Some(log.clone()),
            },
        )
        .expect("live root");
    let quad = QuadSurface::from_center(center, Vec3::X, Vec3::Y, size, size).expect("quad");
    (Panel::new(ui, quad), id)
}

fn toward(p: Vec3) -> Ray {
    Ray::new(EYE, p - EYE)
}

/// Back: 4×4 at z = 0. Front: 1×1 at z = 2, centred on x = −1.
fn front_and_back(log: &HoverLog) -> ([Panel; 2], diegetic::WidgetId, diegetic::WidgetId) {
    let (front, f) = one_box_panel("front", Vec3::new(-1.0, 0.0, 2.0), 1.0, log);
    let (back, b) = one_box_panel("back", Vec3::ZERO, 4.0, log);
    ([front, back], f, b)
}

#[test]
fn the_nearer_panel_receives_the_pointer_and_leave_enter_follow_the_ray() {
    let log = hover_log();
    let (mut panels, f, b) = front_and_back(&log);
    let p = PointerId::RIGHT_HAND;

    // Aimed at the front panel's centre: both panels are on the ray, the front wins.
    let r = route_pointer_ray(
        &mut panels,
        p,
        &toward(Vec3::new(-1.0, 0.0, 2.0)),
        PointerInput::Move,
    );
    assert_eq!(r.panel, Some(0));
    assert!(
        panels[1].cast(&toward(Vec3::new(-1.0, 0.0, 2.0))).is_some(),
        "the back panel is behind it"
    );
    assert_eq!(r.outcome.hovered, Some(f));
    assert_eq!(panels[1].ui().hovered(p), None);
    assert_eq!(*log.borrow(), vec![("front", p, true)]);

    // Where only the back panel is hit: leave the front, enter the back.
    log.borrow_mut().clear();
    let r = route_pointer_ray(
        &mut panels,
        p,
        &toward(Vec3::new(1.0, 0.0, 0.0)),
        PointerInput::Move,
    );
    assert_eq!(r.panel, Some(1));
    assert_eq!(panels[0].ui().hovered(p), None);
    assert_eq!(panels[1].ui().hovered(p), Some(b));
    assert_eq!(*log.borrow(), vec![("front", p, false), ("back", p, true)]);

    // And back again.
    log.borrow_mut().clear();
    route_pointer_ray(
        &mut panels,
        p,
        &toward(Vec3::new(-1.0, 0.2, 2.0)),
        PointerInput::Move,
    );
    assert_eq!(*log.borrow(), vec![("back", p, false), ("front", p, true)]);

    // Into the void: leave only.
    log.borrow_mut().clear();
    let r = route_pointer_ray(
        &mut panels,
        p,
        &toward(Vec3::new(9.0, 0.0, 0.0)),
        PointerInput::Move,
    );
    assert_eq!((r.panel, r.outcome.contact), (None, Contact::Miss));
    assert_eq!(*log.borrow(), vec![("front", p, false)]);

    // A click goes to the nearer panel only.
    let ray = toward(Vec3::new(-1.0, 0.0, 2.0));
    route_pointer_ray(&mut panels, p, &ray, DOWN);
    route_pointer_ray(&mut panels, p, &ray, UP);
    assert_eq!(panels[0].ui_mut().drain_actions().count(), 1);
    assert_eq!(panels[1].ui_mut().drain_actions().count(), 0);
}

#[test]
fn order_of_the_slice_does_not_decide_occlusion() {
    let log = hover_log();
    let (front, f) = one_box_panel("front", Vec3::new(-1.0, 0.0, 2.0), 1.0, &log);
    let (back, _) = one_box_panel("back", Vec3::ZERO, 4.0, &log);
    // Back first in the slice this time, and as `&mut [&mut Panel]`.
    let (mut back, mut front) = (back, front);
    let mut panels = [&mut back, &mut front];
    let r = route_pointer_ray(
        &mut panels,
        PointerId::MOUSE,
        &toward(Vec3::new(-1.0, 0.0, 2.0)),
        PointerInput::Move,
    );
    assert_eq!(r.panel, Some(1));
    assert_eq!(r.outcome.hovered, Some(f));
}

#[test]
fn a_nearer_surface_occludes_even_where_it_shows_no_canvas() {
    let log = hover_log();
    let (front, _) = one_box_panel("front", Vec3::new(-1.0, 0.0, 2.0), 1.0, &log);
    let (back, _) = one_box_panel("back", Vec3::ZERO, 4.0, &log);
    // The front canvas only uses the left half of its quad.
    let mut panels = [front.with_uv_rect(Vec2::ZERO, Vec2::new(0.5, 1.0)), back];
    let r = route_pointer_ray(
        &mut panels,
        PointerId::MOUSE,
        &toward(Vec3::new(-0.75, 0.0, 2.0)),
        PointerInput::Move,
    );
    assert_eq!((r.panel, r.outcome.contact), (Some(0), Contact::OffCanvas));
    assert_eq!(r.outcome.hovered, None);
    assert_eq!(panels[1].ui().hovered(PointerId::MOUSE), None, "occluded");
}

#[test]
fn a_pointer_captured_by_one_panel_keeps_going_to_it() {
    let log = hover_log();
    let (mut front, _) = one_box_panel("front", Vec3::new(-1.0, 0.0, 2.0), 1.0, &log);
    // Replace the front's content by a drag bar.
    let mut ui = Ui::new(CANVAS);
    let root = ui.set_root(Board {
        rects: vec![Rect::new(0.0, 0.0, 200.0, 200.0)],
    });
    ui.add_child(root, DragBar).expect("root");
    *front.ui_mut() = ui;
    let (back, _) = one_box_panel("back", Vec3::ZERO, 4.0, &log);
    let mut panels = [front, back];
    let p = PointerId::LEFT_HAND;

    route_pointer_ray(&mut panels, p, &toward(Vec3::new(-1.0, 0.0, 2.0)), DOWN);
    values(&mut panels[0]);
    let mut last = f32::NEG_INFINITY;
    for i in 1..=20 {
        // Sweeps right, across the back panel (which is hit, but not routed to).
        let ray = toward(Vec3::new(-1.0 + 0.1 * i as f32, 0.0, 2.0));
        let r = route_pointer_ray(&mut panels, p, &ray, PointerInput::Move);
        assert_eq!(r.panel, Some(0), "step {i}");
        let v = values(&mut panels[0]);
        assert_eq!(v.len(), 1);
        assert!(v[0] > last);
        last = v[0];
    }
    assert!(last > CANVAS.width);
    assert_eq!(
        panels[1].ui().hovered(p),
        None,
        "the back panel never saw the drag"
    );
    assert!(log.borrow().iter().all(|(n, _, _)| *n != "back"));

    let ray = toward(Vec3::new(1.0, 0.0, 0.0));
    let r = route_pointer_ray(&mut panels, p, &ray, UP);
    assert_eq!(r.panel, Some(0), "the release goes to the capturing panel");
    let r = route_pointer_ray(&mut panels, p, &ray, PointerInput::Move);
    assert_eq!(r.panel, Some(1), "free again: the back panel gets it");
}

#[test]
fn two_pointers_on_two_panels_and_cancel_reaches_every_panel() {
    let log = hover_log();
    let (mut panels, f, b) = front_and_back(&log);
    let (l, r) = (PointerId::LEFT_HAND, PointerId::RIGHT_HAND);
    route_pointer_ray(&mut panels, l, &toward(Vec3::new(-1.0, 0.0, 2.0)), DOWN);
    route_pointer_ray(&mut panels, r, &toward(Vec3::new(1.0, 0.0, 0.0)), DOWN);
    assert_eq!(panels[0].ui().pressed(l), Some(f));
    assert_eq!(panels[1].ui().pressed(r), Some(b));
    assert_eq!(panels[0].ui().pressed(r), None);
    assert_eq!(panels[1].ui().pressed(l), None);
    route_pointer_ray(&mut panels, l, &toward(Vec3::ZERO), PointerInput::Cancel);
    assert_eq!(panels[0].ui().pressed(l), None, "cancelled");
    assert_eq!(
        panels[1].ui().pressed(r),
        Some(b),
        "the other pointer is untouched"
    );
}

#[test]
fn two_pointers_on_one_panel_keep_independent_hover_press_and_capture() {
    // Two drag bars (top, bottom) and a button between them.
    let canvas = Size::new(200.0, 300.0);
    let mut ui = Ui::new(canvas);
    let root = ui.set_root(Board {
        rects: vec![
            Rect::new(0.0, 0.0, 200.0, 100.0),
            Rect::new(0.0, 200.0, 200.0, 100.0),
            Rect::new(0.0, 100.0, 200.0, 100.0),
        ],
    });
    let top = ui.add_child(root, DragBar).expect("root");
    let bottom = ui.add_child(root, DragBar).expect("root");
    let button = ui
        .add_child(
            root,
            ClickBox {
                name: "b",
                log: None,
            },
        )
        .expect("root");
    // 2 × 3 world units, facing +z: texel (x, y) ↔ world (x/100 − 1, 1.5 − y/100).
    let quad = QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::Y, 2.0, 3.0).expect("quad");
    let mut panel = Panel::new(ui, quad);
    let at = |x: f32, y: f32| Ray::new(Vec3::new(x / 100.0 - 1.0, 1.5 - y / 100.0, 2.0), -Vec3::Z);
    let (l, r) = (PointerId::LEFT_HAND, PointerId::RIGHT_HAND);

    // Hover is per pointer.
    panel.pointer_ray(l, &at(50.0, 50.0), PointerInput::Move);
    panel.pointer_ray(r, &at(50.0, 150.0), PointerInput::Move);
    assert_eq!(panel.ui().hovered(l), Some(top));
    assert_eq!(panel.ui().hovered(r), Some(button));

    // Each hand grabs a bar.
    panel.pointer_ray(l, &at(50.0, 50.0), DOWN);
    panel.pointer_ray(r, &at(60.0, 250.0), DOWN);
    assert_eq!(panel.ui().captured(l), Some(top));
    assert_eq!(panel.ui().captured(r), Some(bottom));
    panel.ui_mut().drain_actions().count();

    // Interleaved moves: each bar follows its own hand only, even when the
    // hands cross over each other's bar and one leaves the surface.
    for i in 1..=10 {
        let x = i as f32 * 25.0;
        panel.pointer_ray(l, &at(50.0 + x, 240.0), PointerInput::Move);
        panel.pointer_ray(r, &at(60.0 + 2.0 * x, 20.0), PointerInput::Move);
        let acts: Vec<_> = panel.ui_mut().drain_actions().collect();
        assert_eq!(acts.len(), 2);
        assert_eq!(acts[0].widget, top);
        assert_eq!(acts[0].action, diegetic::Action::ValueChanged(50.0 + x));
        assert_eq!(acts[1].widget, bottom);
        let rx = match acts[1].action {
            diegetic::Action::ValueChanged(v) => v,
            ref other => panic!("{other:?}"),
        };
        assert!((rx - (60.0 + 2.0 * x)).abs() < 1e-3, "right hand at {rx}");
    }
    assert_eq!(panel.ui().captured(l), Some(top));
    assert_eq!(panel.ui().captured(r), Some(bottom));

    // The left hand releases; the right keeps its capture.
    panel.pointer_ray(l, &at(100.0, 150.0), UP);
    assert_eq!(panel.ui().captured(l), None);
    assert_eq!(panel.ui().hovered(l), Some(button));
    assert_eq!(panel.ui().captured(r), Some(bottom));

    // The right hand's ray misses: only its own state changes.
    let miss = Ray::new(Vec3::new(0.0, 0.0, 2.0), Vec3::Z);
    let out = panel.pointer_ray(r, &miss, PointerInput::Move);
    assert_eq!(
        out.contact,
        Contact::Held,
        "pointing away from the tangent plane"
    );
    assert_eq!(panel.ui().captured(r), Some(bottom));
    assert_eq!(
        panel.ui().hovered(l),
        Some(button),
        "the left hand's hover is untouched"
    );
    panel.pointer_ray(r, &miss, UP);
    assert_eq!(
        panel.ui().captured(r),
        None,
        "a release off the surface still ends the drag"
    );
    assert_eq!(panel.ui().hovered(l), Some(button));
}
