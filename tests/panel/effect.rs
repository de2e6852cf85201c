//! Interaction through the CRT effect (issue 8): a ray aimed at the
//! *displayed* centre of each button clicks that button, on a strongly
//! curved tube and with displaced bands at several times; the same rays miss
//! or hit neighbours when the warp is left out of the input path.
//!
//! Aim: button centre (canvas UV) → `CrtFrame::unwarp` → displayed UV →
//! `SurfaceRaycaster::locate` on the tube → a camera in front of that point.

use crate::panel_support;

use diegetic::effects::{Crt, Displacement};
use diegetic::glam::{Mat4, Quat, Vec2, Vec3};
use diegetic::panel::{Contact, Panel};
use diegetic::{
    PointerButton, PointerId, PointerInput, Ray, Rect, Size, SphereCapSurface, WidgetId,
};
use panel_support::{boxes_at, click, ray_to};

const CANVAS: Size = Size::new(640.0, 480.0);
const P: PointerId = PointerId::RIGHT_HAND;

/// A 5×4 grid of 48×40-texel buttons spread over the canvas.
fn button_rects() -> Vec<Rect> {
    let mut out = Vec::new();
    for row in 0..4 {
        for col in 0..5 {
            out.push(Rect::new(
                40.0 + col as f32 * 124.0,
                40.0 + row as f32 * 112.0,
                48.0,
                40.0,
            ));
        }
    }
    out
}

/// A strongly bulged tube face (sagitta 0.3 over a 1.6 × 1.2 screen), placed
/// in the world with a rotation and translation.
fn tube() -> SphereCapSurface {
    let model =
        Mat4::from_rotation_translation(Quat::from_rotation_y(-0.5), Vec3::new(0.5, 1.2, -1.5));
    SphereCapSurface::from_bulge(1.6, 1.2, 0.3)
        .and_then(|s| s.with_transform(model))
        .expect("tube")
}

fn crt_panel(crt: Crt) -> (Panel, Vec<WidgetId>, Vec<Rect>) {
    let (ui, ids, rects) = boxes_at(CANVAS, &button_rects(), None);
    (Panel::new(ui, tube()).with_effect(crt), ids, rects)
}

/// Rays at the displayed centre of every button the tube shows at the
/// panel's current effect time: `(button index, ray)`.
fn rays_at_displayed_centres(panel: &Panel, rects: &[Rect]) -> Vec<(usize, Ray)> {
    let frame = panel.effect_frame().expect("an effect");
    rects
        .iter()
        .enumerate()
        .filter_map(|(i, r)| {
            let displayed = frame.unwarp(r.center() / CANVAS.to_vec2())?;
            let point = panel.surface().locate(displayed).expect("on the tube");
            Some((i, ray_to(&point, 2.0, 0.25)))
        })
        .collect()
}

struct Score {
    visible: usize,
    wrong_without_warp: Vec<usize>,
}

/// Clicks every visible button through the warp (each must click exactly
/// itself), then again with the warp removed from input.
fn click_every_button(panel: &mut Panel, ids: &[WidgetId], rects: &[Rect]) -> Score {
    let rays = rays_at_displayed_centres(panel, rects);
    panel.set_input_warp(diegetic::InputWarp::ThroughEffect);
    for (i, ray) in &rays {
        assert_eq!(
            click(panel, P, ray),
            vec![ids[*i]],
            "button {i} through the warp"
        );
    }
    panel.set_input_warp(diegetic::InputWarp::Undistorted);
    let mut wrong = Vec::new();
    for (i, ray) in &rays {
        if click(panel, P, ray) != vec![ids[*i]] {
            wrong.push(*i);
        }
    }
    panel.set_input_warp(diegetic::InputWarp::ThroughEffect);
    Score {
        visible: rays.len(),
        wrong_without_warp: wrong,
    }
}

#[test]
fn strong_curvature_rays_click_the_displayed_button() {
    let crt = Crt {
        curvature: 0.45,
        pixel_size: 4.0,
        ..Crt::off()
    };
    let (mut panel, ids, rects) = crt_panel(crt);
    let s = click_every_button(&mut panel, &ids, &rects);
    assert_eq!(s.visible, 20, "every button is on the tube");
    // Without the warp the side columns, where curvature moves the picture
    // most, all miss; most of the others too.
    assert!(
        s.wrong_without_warp.len() >= 12,
        "{:?}",
        s.wrong_without_warp
    );
    for ring in [0, 5, 10, 15, 4, 9, 14, 19] {
        assert!(
            s.wrong_without_warp.contains(&ring),
            "button {ring}: {:?}",
            s.wrong_without_warp
        );
    }
}

#[test]
fn displaced_bands_rays_click_the_displayed_button_at_every_time() {
    let crt = Crt {
        seed: 3,
        curvature: 0.15,
        displacement: Displacement {
            amplitude: 0.12,
            rate: 4.0,
            band_height: 1.0 / 16.0,
            probability: 0.6,
        },
        ..Crt::off()
    };
    let (mut panel, ids, rects) = crt_panel(crt);
    let (mut visible, mut wrong) = (0, 0);
    for t in [0.1f32, 0.35, 0.6, 0.85, 1.1, 2.4, 5.0] {
        panel.set_effect_time(t);
        let s = click_every_button(&mut panel, &ids, &rects);
        assert!(s.visible >= 14, "t={t}: only {} buttons visible", s.visible);
        visible += s.visible;
        wrong += s.wrong_without_warp.len();
    }
    assert!(
        wrong * 3 >= visible,
        "{wrong} of {visible} wrong without warp"
    );
}

#[test]
fn during_a_freeze_input_follows_the_held_picture() {
    let (mut panel, ids, rects) = crt_panel(Crt::broken_tv());
    // broken_tv freezes for the last 15% of every 4 s cycle: [3.4, 4.0).
    panel.set_effect_time(3.4);
    let rays = rays_at_displayed_centres(&panel, &rects);
    assert!(!rays.is_empty());
    let at_start: Vec<_> = rays
        .iter()
        .map(|(_, r)| panel.pointer_ray(P, r, PointerInput::Move).texel)
        .collect();
    panel.set_effect_time(3.9);
    assert!(panel.effect_frame().expect("effect").is_frozen());
    for ((i, r), before) in rays.iter().zip(at_start) {
        assert_eq!(panel.pointer_ray(P, r, PointerInput::Move).texel, before);
        assert_eq!(
            click(&mut panel, P, r),
            vec![ids[*i]],
            "held picture, button {i}"
        );
    }
}

#[test]
fn widget_anchors_follow_the_effect() {
    let crt = Crt {
        curvature: 0.45,
        ..Crt::off()
    };
    let (mut panel, ids, _) = crt_panel(crt);
    for id in ids {
        // Where the user sees the widget (e.g. to put a tooltip there) is where
        // pointing clicks it.
        let anchor = panel.widget_to_world(id).expect("visible");
        assert_eq!(click(&mut panel, P, &ray_to(&anchor, 2.0, 0.0)), vec![id]);
    }
}

#[test]
fn the_black_border_is_a_miss_for_hover_and_extrapolates_for_a_drag() {
    let crt = Crt {
        curvature: 0.45,
        ..Crt::off()
    };
    let (mut panel, ids, rects) = crt_panel(crt);
    let frame = panel.effect_frame().expect("effect");
    let corner = Vec2::new(0.01, 0.01);
    assert_eq!(
        frame.warp(corner),
        None,
        "the tube's corner shows the border"
    );
    let border_ray = ray_to(
        &panel.surface().locate(corner).expect("on the tube"),
        2.0,
        0.0,
    );

    // A free pointer there hovers nothing (but the tube was hit).
    let first = rays_at_displayed_centres(&panel, &rects)[0].1;
    panel.pointer_ray(P, &first, PointerInput::Move);
    assert_eq!(panel.ui().hovered(P), Some(ids[0]));
    let out = panel.pointer_ray(P, &border_ray, PointerInput::Move);
    assert_eq!(out.contact, Contact::OffCanvas);
    assert!(out.hit.is_some());
    assert_eq!(out.hovered, None);

    // A captured pointer dragged into the border keeps moving, from where it was.
    panel.pointer_ray(P, &first, PointerInput::Down(PointerButton::Primary));
    let start = panel.ui().pointer_position(P).expect("pressed");
    let out = panel.pointer_ray(P, &border_ray, PointerInput::Move);
    assert_eq!(out.contact, Contact::PastEdge);
    let texel = out.texel.expect("extrapolated");
    assert!(
        texel.x < start.x && texel.y < start.y,
        "towards the corner: {start} → {texel}"
    );
    assert!(
        texel.x < 0.0 && texel.y < 0.0,
        "past the canvas corner: {texel}"
    );
    assert_eq!(panel.ui().captured(P), Some(ids[0]));
    panel.pointer_ray(P, &border_ray, PointerInput::Up(PointerButton::Primary));
    assert_eq!(panel.ui().captured(P), None);
    assert!(
        panel.ui_mut().drain_actions().next().is_none(),
        "released off the button: no click"
    );
}

#[test]
fn removing_the_effect_removes_the_warp_from_input() {
    let crt = Crt {
        curvature: 0.45,
        ..Crt::off()
    };
    let (mut panel, _, _) = crt_panel(crt);
    let point = panel
        .surface()
        .locate(Vec2::new(0.2, 0.3))
        .expect("on the tube");
    let ray = ray_to(&point, 2.0, 0.0);
    let warped = panel
        .pointer_ray(P, &ray, PointerInput::Move)
        .texel
        .expect("texel");
    let expected = panel
        .effect_frame()
        .and_then(|f| f.warp(Vec2::new(0.2, 0.3)))
        .expect("on the picture");
    assert!(warped.distance(expected * CANVAS.to_vec2()) < 0.05);
    panel.set_effect(None);
    let plain = panel
        .pointer_ray(P, &ray, PointerInput::Move)
        .texel
        .expect("texel");
    assert!(plain.distance(Vec2::new(0.2, 0.3) * CANVAS.to_vec2()) < 0.05);
    assert!(plain.distance(warped) > 10.0);
}

#[test]
fn a_fractional_canvas_renders_through_its_effect_frame() {
    use diegetic::effects::{CanvasRef, render_cpu};
    // `Ui::new` rounds a fractional size up to whole texels; the effect
    // frame is for that canvas, so the CPU reference renders it.
    let (ui, _, _) = boxes_at(
        Size::new(400.5, 299.5),
        &[Rect::new(40.0, 40.0, 80.0, 40.0)],
        None,
    );
    let mut panel = Panel::new(ui, tube()).with_effect(Crt::subtle());
    panel.update();
    let _ = panel.render();
    let frame = panel.effect_frame().expect("an effect");
    assert_eq!(frame.canvas_size(), Size::new(401.0, 300.0));
    let canvas = panel.canvas();
    let source = CanvasRef::new(canvas.pixels(), canvas.width(), canvas.height()).expect("canvas");
    let mut out = vec![0u8; 200 * 150 * 4];
    render_cpu(&frame, source, &mut out, 200, 150).expect("the frame fits the canvas");
    // The same frame as a host building it from the Ui's own size.
    let by_hand = Crt::subtle().frame(panel.effect_time(), panel.ui().canvas_size());
    assert_eq!(by_hand, frame);
}

#[test]
fn crt_off_is_the_identity_up_to_the_picture_edges() {
    let frame = Crt::off().frame(0.0, CANVAS);
    for uv in [
        Vec2::ZERO,
        Vec2::new(0.0, 0.5),
        Vec2::new(1.0, 0.25),
        Vec2::ONE,
    ] {
        assert_eq!(frame.warp(uv), Some(uv), "{uv}");
    }
    // A pointer at the left edge lands on the first column, as without an effect.
    let (ui, _, _) = boxes_at(CANVAS, &button_rects(), None);
    let mut plain = Panel::new(ui, tube());
    let (mut off, _, _) = crt_panel(Crt::off());
    let edge = Vec2::new(0.0, 0.5);
    let want = plain.pointer_uv(P, edge, PointerInput::Move).texel;
    assert_eq!(want, Some(Vec2::new(0.0, 240.0)));
    assert_eq!(off.pointer_uv(P, edge, PointerInput::Move).texel, want);
}
