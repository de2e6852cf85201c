//! Dwell clicks for gaze pointers: once per dwell, not again while resting,
//! reset when moving to another widget; progress for a ring.

use crate::panel_support;

use diegetic::glam::Vec3;
use diegetic::panel::{DwellOptions, Panel};
use diegetic::{PointerButton, PointerId, PointerInput, QuadSurface, Ray, Rect, Size};
use panel_support::{boxes_at, clicked};

const G: PointerId = PointerId::GAZE;

/// Two buttons on a 300×100 canvas over a 3×1 quad: A at texels 0..100,
/// B at 200..300, empty background between.
fn panel() -> (Panel, diegetic::WidgetId, diegetic::WidgetId) {
    let (ui, ids, _) = boxes_at(
        Size::new(300.0, 100.0),
        &[
            Rect::new(0.0, 0.0, 100.0, 100.0),
            Rect::new(200.0, 0.0, 100.0, 100.0),
        ],
        None,
    );
    let quad = QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::Y, 3.0, 1.0).expect("quad");
    (Panel::new(ui, quad), ids[0], ids[1])
}

/// A gaze ray at canvas texel x (y = 50).
fn gaze(x: f32) -> Ray {
    Ray::new(Vec3::new(x / 100.0 - 1.5, 0.0, 2.0), -Vec3::Z)
}

fn close(a: f32, b: f32) -> bool {
    (a - b).abs() < 1e-5
}

#[test]
fn dwell_fires_once_per_dwell_and_resets_on_another_widget() {
    let (mut panel, a, b) = panel();
    panel.set_dwell(G, Some(DwellOptions::new(0.5)));
    panel.pointer_ray(G, &gaze(50.0), PointerInput::Move);
    let s = panel.dwell_status(G).expect("resting on A");
    assert_eq!((s.target, s.progress, s.fired), (a, 0.0, false));

    assert!(panel.advance(0.2).is_empty());
    assert!(close(panel.dwell_status(G).expect("dwell").progress, 0.4));
    // Jitter within A does not restart the dwell.
    panel.pointer_ray(G, &gaze(55.0), PointerInput::Move);
    assert!(panel.advance(0.2).is_empty());
    assert!(close(panel.dwell_status(G).expect("dwell").progress, 0.8));
    assert!(
        clicked(&mut panel).is_empty(),
        "no click before the time is up"
    );

    let fired = panel.advance(0.2);
    assert_eq!(fired.len(), 1);
    assert_eq!((fired[0].pointer, fired[0].widget), (G, a));
    assert_eq!(clicked(&mut panel), vec![a]);
    let s = panel.dwell_status(G).expect("still on A");
    assert!(s.fired && s.progress == 1.0);

    // Resting on: no second click, however long.
    for _ in 0..20 {
        assert!(panel.advance(0.25).is_empty());
        panel.pointer_ray(G, &gaze(52.0), PointerInput::Move);
    }
    assert!(clicked(&mut panel).is_empty());

    // To B: a fresh dwell.
    panel.pointer_ray(G, &gaze(250.0), PointerInput::Move);
    let s = panel.dwell_status(G).expect("resting on B");
    assert_eq!((s.target, s.progress, s.fired), (b, 0.0, false));
    assert!(panel.advance(0.3).is_empty());
    assert_eq!(panel.advance(0.3).len(), 1);
    assert_eq!(clicked(&mut panel), vec![b]);

    // Back to A, briefly over the background (nothing interactive) on the way.
    panel.pointer_ray(G, &gaze(150.0), PointerInput::Move);
    assert_eq!(panel.dwell_status(G), None, "background: no dwell");
    assert!(panel.advance(1.0).is_empty());
    panel.pointer_ray(G, &gaze(50.0), PointerInput::Move);
    assert!(panel.advance(0.4).is_empty());
    assert_eq!(panel.advance(0.1).len(), 1);
    assert_eq!(clicked(&mut panel), vec![a]);
}

#[test]
fn leaving_the_panel_restarts_the_dwell() {
    let (mut panel, a, _) = panel();
    panel.set_dwell(G, Some(DwellOptions::new(0.5)));
    panel.pointer_ray(G, &gaze(50.0), PointerInput::Move);
    assert!(panel.advance(0.4).is_empty());
    panel.pointer_ray(
        G,
        &Ray::new(Vec3::new(9.0, 0.0, 2.0), -Vec3::Z),
        PointerInput::Move,
    );
    assert_eq!(panel.dwell_status(G), None);
    panel.pointer_ray(G, &gaze(50.0), PointerInput::Move);
    assert!(
        panel.advance(0.4).is_empty(),
        "the time before leaving does not count"
    );
    assert_eq!(panel.advance(0.1)[0].widget, a);
}

#[test]
fn only_pointers_with_dwell_dwell_and_held_buttons_pause_it() {
    let (mut panel, a, _) = panel();
    panel.set_dwell(G, Some(DwellOptions::new(0.5)));
    // The mouse rests on A forever: no dwell for it.
    panel.pointer_ray(PointerId::MOUSE, &gaze(50.0), PointerInput::Move);
    assert!(panel.advance(5.0).is_empty());
    assert_eq!(panel.dwell_status(PointerId::MOUSE), None);
    assert!(clicked(&mut panel).is_empty());

    // Gaze with a held button (a pinch) does not dwell-click meanwhile.
    let down = PointerInput::Down(PointerButton::Primary);
    panel.pointer_ray(G, &gaze(50.0), down);
    assert!(panel.advance(5.0).is_empty());
    panel.pointer_ray(G, &gaze(50.0), PointerInput::Up(PointerButton::Primary));
    assert_eq!(clicked(&mut panel), vec![a], "the pinch's own click");
    assert!(
        panel.advance(5.0).is_empty(),
        "the pinch was this dwell's click"
    );
    assert!(panel.dwell_status(G).expect("on A").fired);

    // Turning dwell off stops it; bad durations and times never fire.
    panel.set_dwell(G, None);
    panel.pointer_ray(G, &gaze(250.0), PointerInput::Move);
    assert!(panel.advance(5.0).is_empty());
    panel.set_dwell(G, Some(DwellOptions::new(f32::NAN)));
    assert!(panel.advance(5.0).is_empty());
    assert_eq!(panel.dwell_status(G), None);
    panel.set_dwell(G, Some(DwellOptions::new(-1.0)));
    assert!(panel.advance(5.0).is_empty());
    panel.set_dwell(G, Some(DwellOptions::new(0.5)));
    assert!(panel.advance(f32::NAN).is_empty());
    assert!(panel.advance(f32::INFINITY).is_empty());
    assert!(panel.advance(-3.0).is_empty());
    assert!(close(panel.dwell_status(G).expect("on B").progress, 0.0));
    assert_eq!(panel.advance(0.5).len(), 1);
}
