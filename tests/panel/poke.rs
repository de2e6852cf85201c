//! Touch input: fingertips poking a panel (`Panel::pointer_poke`). A finger
//! that approaches, touches and withdraws clicks once; one that slides while
//! touching drags, also when it went through the surface; a finger coming
//! from behind never presses; jitter at the touch threshold clicks once;
//! two fingers are independent; dwell works for a hovering finger.

use crate::panel_support;

use diegetic::glam::{Vec2, Vec3};
use diegetic::panel::{DwellOptions, Panel, PokeOptions, PokePhase};
use diegetic::{PointerId, QuadSurface, Rect, Size, SurfacePoint, Ui};
use panel_support::{Board, DragBar, button_grid, clicked, locate_texel, values};

/// 400 × 100 texels on a 0.4 m × 0.1 m quad facing +z: 1 mm per texel.
const CANVAS: Size = Size::new(400.0, 100.0);

fn quad() -> QuadSurface {
    QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::Y, 0.4, 0.1).expect("quad")
}

fn at(panel: &Panel, texel: Vec2) -> SurfacePoint {
    locate_texel(panel.surface(), CANVAS, texel)
}

/// The fingertip `d` metres in front of (negative: behind) texel `texel`.
fn finger(panel: &Panel, texel: Vec2, d: f32) -> Vec3 {
    let p = at(panel, texel);
    p.position + p.normal.normalize() * d
}

fn grid_panel() -> (Panel, Vec<diegetic::WidgetId>) {
    let (ui, ids, _) = button_grid(CANVAS, 4, 1, None);
    (Panel::new(ui, quad()), ids)
}

#[test]
fn a_finger_that_approaches_touches_and_leaves_clicks_the_button_once() {
    let (mut panel, ids) = grid_panel();
    let p = PointerId::LEFT_HAND;
    let t = Vec2::new(150.0, 50.0); // the second box
    let mut phases = Vec::new();
    for d in [
        0.3, 0.08, 0.04, 0.02, 0.008, 0.004, 0.001, 0.004, 0.01, 0.02, 0.06, 0.3,
    ] {
        let out = panel.pointer_poke(p, finger(&panel, t, d));
        phases.push(out.phase);
        if out.phase == PokePhase::Hover {
            assert_eq!(out.pointer.hovered, Some(ids[1]), "hover at {d}");
        }
    }
    use PokePhase::*;
    assert_eq!(
        phases,
        [
            Away, Away, Hover, Hover, Hover, Pressed, Pressed, Pressed, Pressed, Hover, Away, Away
        ]
    );
    assert_eq!(clicked(&mut panel), vec![ids[1]]);
    assert_eq!(panel.ui().hovered(p), None, "gone after withdrawing");
}

#[test]
fn a_finger_sliding_while_touching_drags_and_stays_on_the_surface() {
    let mut ui = Ui::new(CANVAS);
    let root = ui.set_root(Board {
        rects: vec![Rect::new(0.0, 30.0, 400.0, 40.0)],
    });
    ui.add_child(root, DragBar).expect("live root");
    let mut panel = Panel::new(ui, quad());
    let p = PointerId::RIGHT_HAND;
    panel.pointer_poke(p, finger(&panel, Vec2::new(50.0, 50.0), 0.03));
    let down = panel.pointer_poke(p, finger(&panel, Vec2::new(50.0, 50.0), 0.002));
    assert_eq!(down.phase, PokePhase::Pressed);
    let v = values(&mut panel);
    assert!(
        v.len() == 1 && (v[0] - 50.0).abs() < 1e-3,
        "pressed at 50: {v:?}"
    );
    let mut last = 50.0;
    for k in 1..=10 {
        let x = 50.0 + 20.0 * k as f32;
        // Pushed 2 cm through the panel: the surface point, not one behind it.
        let out = panel.pointer_poke(p, finger(&panel, Vec2::new(x, 50.0), -0.02));
        assert_eq!(out.phase, PokePhase::Pressed, "still pressed at {x}");
        let hit = out.pointer.hit.expect("surface point");
        assert!(
            hit.position.z.abs() < 1e-6,
            "touch limited to the surface: {hit:?}"
        );
        assert!((out.distance.expect("in reach") + 0.02).abs() < 1e-5);
        let v = values(&mut panel);
        assert_eq!(v.len(), 1, "one drag move per sample");
        assert!((v[0] - x).abs() < 1e-3, "dragged to {x}: {v:?}");
        assert!(v[0] > last);
        last = v[0];
    }
    let up = panel.pointer_poke(p, finger(&panel, Vec2::new(250.0, 50.0), 0.05));
    assert_eq!(up.phase, PokePhase::Hover);
    assert!(panel.ui().captured(p).is_none(), "released");
}

#[test]
fn a_finger_from_behind_never_presses() {
    let (mut panel, ids) = grid_panel();
    let p = PointerId::LEFT_HAND;
    let t = Vec2::new(50.0, 50.0);
    for d in [-0.08, -0.03, -0.01, -0.002, 0.0, 0.002, 0.004] {
        let out = panel.pointer_poke(p, finger(&panel, t, d));
        assert_ne!(out.phase, PokePhase::Pressed, "no press at {d}");
        assert!(panel.ui().pressed(p).is_none());
    }
    assert!(clicked(&mut panel).is_empty());
    // Back out to hover, then a real touch from the front presses.
    for d in [0.03, 0.003, 0.03] {
        panel.pointer_poke(p, finger(&panel, t, d));
    }
    assert_eq!(clicked(&mut panel), vec![ids[0]]);
}

#[test]
fn jitter_at_the_touch_threshold_clicks_exactly_once() {
    let (mut panel, ids) = grid_panel();
    let p = PointerId::LEFT_HAND;
    let t = Vec2::new(350.0, 50.0);
    panel.pointer_poke(p, finger(&panel, t, 0.03));
    let o = PokeOptions::default();
    for k in 0..60 {
        // ±2 mm around the touch distance, never past the release distance.
        let d = o.touch_distance + if k % 2 == 0 { -0.002 } else { 0.002 };
        panel.pointer_poke(p, finger(&panel, t, d));
    }
    panel.pointer_poke(p, finger(&panel, t, 0.04));
    assert_eq!(clicked(&mut panel), vec![ids[3]]);
}

#[test]
fn two_fingers_press_two_buttons_at_once() {
    let (mut panel, ids) = grid_panel();
    let (a, b) = (PointerId::LEFT_HAND, PointerId::RIGHT_HAND);
    let (ta, tb) = (Vec2::new(50.0, 50.0), Vec2::new(250.0, 50.0));
    for d in [0.03, 0.002] {
        panel.pointer_poke(a, finger(&panel, ta, d));
        panel.pointer_poke(b, finger(&panel, tb, d));
    }
    assert_eq!(panel.ui().pressed(a), Some(ids[0]));
    assert_eq!(panel.ui().pressed(b), Some(ids[2]));
    panel.pointer_poke(b, finger(&panel, tb, 0.03));
    assert_eq!(clicked(&mut panel), vec![ids[2]]);
    assert_eq!(
        panel.ui().pressed(a),
        Some(ids[0]),
        "the other finger still holds"
    );
    panel.pointer_poke(a, finger(&panel, ta, 0.03));
    assert_eq!(clicked(&mut panel), vec![ids[0]]);
}

#[test]
fn a_hovering_finger_dwells_like_a_ray() {
    let (mut panel, ids) = grid_panel();
    let p = PointerId::LEFT_HAND;
    panel.set_dwell(p, Some(DwellOptions::new(0.5)));
    let t = Vec2::new(150.0, 50.0);
    panel.pointer_poke(p, finger(&panel, t, 0.03));
    let mut clicks = Vec::new();
    for _ in 0..8 {
        panel.pointer_poke(p, finger(&panel, t, 0.03));
        clicks.extend(panel.advance(0.1).into_iter().map(|c| c.widget));
    }
    assert_eq!(clicks, vec![ids[1]]);
}

#[test]
fn bad_fingertips_and_options_are_harmless() {
    let (mut panel, ids) = grid_panel();
    let p = PointerId::LEFT_HAND;
    let t = Vec2::new(50.0, 50.0);
    panel.pointer_poke(p, finger(&panel, t, 0.03));
    panel.pointer_poke(p, finger(&panel, t, 0.002));
    // A lost hand (NaN) while pressed releases at the last point.
    let out = panel.pointer_poke(p, Vec3::NAN);
    assert_eq!(out.phase, PokePhase::Away);
    assert!(panel.ui().pressed(p).is_none());
    assert_eq!(clicked(&mut panel), vec![ids[0]]);
    panel.set_poke_options(
        p,
        PokeOptions {
            hover_distance: f32::NAN,
            touch_distance: 0.02,
            release_distance: 0.01,
            max_depth: -1.0,
        },
    );
    let o = panel.poke_options(p);
    assert!(o.touch_distance <= o.release_distance && o.release_distance <= o.hover_distance);
    panel.pointer_poke(p, Vec3::splat(f32::INFINITY));
    // An infinite hover distance means "hover at any distance", not 0.
    panel.set_poke_options(
        p,
        PokeOptions {
            hover_distance: f32::INFINITY,
            ..PokeOptions::default()
        },
    );
    assert_eq!(panel.poke_options(p).hover_distance, f32::INFINITY);
    let out = panel.pointer_poke(p, finger(&panel, t, 3.0));
    assert_eq!(out.phase, PokePhase::Hover, "3 m away, still hovering");
    assert_eq!(panel.ui().hovered(p), Some(ids[0]));
}

#[test]
fn a_finger_on_a_stretched_panel_measures_world_depth_and_keeps_its_texel() {
    use diegetic::glam::Mat4;
    // A panel placed with a non-uniform scale (3 × wider) and a turn: the
    // fingertip's depth is in world units and pushing straight in stays on
    // the texel it approached.
    let (ui, _, _) = button_grid(CANVAS, 4, 1, None);
    let mut panel = Panel::new(ui, quad());
    panel
        .set_transform(Mat4::from_scale(Vec3::new(3.0, 1.0, 1.0)) * Mat4::from_rotation_y(0.8))
        .expect("invertible");
    let target = panel
        .texel_to_world(Vec2::new(83.0, 19.5))
        .expect("on the panel");
    let n = target.normal.normalize();
    let p = PointerId::RIGHT_HAND;
    for d in [0.04f32, 0.02, 0.003, 0.0] {
        let out = panel.pointer_poke(p, target.position + n * d);
        let depth = out.distance.expect("within reach");
        assert!(
            (depth - d).abs() < 1e-4,
            "depth {depth} for a finger {d} away"
        );
        let texel = out.pointer.texel.expect("on the canvas");
        assert!(
            texel.distance(Vec2::new(83.0, 19.5)) < 0.05,
            "{texel} at {d}"
        );
        if d == 0.04 {
            assert_eq!(out.phase, PokePhase::Hover);
        }
    }
}
