//! Bad input is harmless: NaN / infinite / zero-length rays,
//! rays that miss, zero-sized canvases, NaN hits and UVs, the captured widget
//! removed mid-drag, and random sequences of all of it.

use crate::panel_support;

use diegetic::effects::Crt;
use diegetic::glam::{Vec2, Vec3};
use diegetic::panel::{Contact, DwellOptions, Panel, route_pointer_ray};
use diegetic::{
    PointerButton, PointerId, PointerInput, QuadSurface, Ray, Rect, Size, SurfaceHit, Ui,
};
use panel_support::{Board, DragBar, boxes_at, values};
use proptest::prelude::*;

const DOWN: PointerInput = PointerInput::Down(PointerButton::Primary);
const UP: PointerInput = PointerInput::Up(PointerButton::Primary);

fn quad() -> QuadSurface {
    QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::Y, 2.0, 2.0).expect("quad")
}

fn slider_ui() -> (Ui, diegetic::WidgetId) {
    let mut ui = Ui::new(Size::new(100.0, 100.0));
    let root = ui.set_root(Board {
        rects: vec![Rect::new(0.0, 0.0, 100.0, 100.0)],
    });
    let bar = ui.add_child(root, DragBar).expect("root");
    (ui, bar)
}

fn slider_panel() -> (Panel, diegetic::WidgetId) {
    let (ui, bar) = slider_ui();
    (Panel::new(ui, quad()), bar)
}

fn centre_ray() -> Ray {
    Ray::new(Vec3::new(0.0, 0.0, 2.0), -Vec3::Z)
}

fn bad_rays() -> Vec<Ray> {
    let n = f32::NAN;
    let i = f32::INFINITY;
    vec![
        Ray::new(Vec3::new(n, 0.0, 2.0), -Vec3::Z),
        Ray::new(Vec3::new(0.0, 0.0, 2.0), Vec3::new(0.0, n, -1.0)),
        Ray::new(Vec3::new(0.0, 0.0, i), -Vec3::Z),
        Ray::new(Vec3::new(0.0, 0.0, 2.0), Vec3::ZERO),
        Ray::new(Vec3::new(0.0, 0.0, 2.0), Vec3::new(i, 0.0, -1.0)),
        Ray::new(Vec3::new(0.0, 0.0, 2.0), Vec3::Z),
        Ray::new(Vec3::new(50.0, 0.0, 2.0), -Vec3::Z),
        Ray::new(Vec3::new(0.0, 0.0, 2.0), Vec3::X),
    ]
}

#[test]
fn invalid_and_missing_rays_are_misses() {
    let (ui, _, _) = boxes_at(
        Size::new(100.0, 100.0),
        &[Rect::new(0.0, 0.0, 100.0, 100.0)],
        None,
    );
    let mut panel = Panel::new(ui, quad());
    for ray in bad_rays() {
        for input in [PointerInput::Move, DOWN, UP, PointerInput::Scroll(Vec2::Y)] {
            let out = panel.pointer_ray(PointerId::MOUSE, &ray, input);
            assert_eq!(out.contact, Contact::Miss, "{ray:?} {input:?}");
            assert_eq!((out.texel, out.hovered), (None, None));
        }
    }
    assert_eq!(panel.ui_mut().drain_actions().count(), 0);
    assert_eq!(panel.ui().focused(), None);
}

#[test]
fn invalid_rays_during_a_drag_hold_and_a_release_still_ends_it() {
    let (mut panel, bar) = slider_panel();
    let p = PointerId::RIGHT_HAND;
    panel.pointer_ray(p, &centre_ray(), DOWN);
    values(&mut panel);
    for ray in bad_rays().into_iter().take(5) {
        let out = panel.pointer_ray(p, &ray, PointerInput::Move);
        assert_eq!(out.contact, Contact::Held, "{ray:?}");
        assert_eq!(panel.ui().captured(p), Some(bar));
    }
    assert!(values(&mut panel).is_empty(), "no made-up positions");
    let out = panel.pointer_ray(p, &bad_rays()[0], UP);
    assert_eq!(out.contact, Contact::Held);
    assert_eq!(
        out.texel,
        Some(Vec2::new(50.0, 50.0)),
        "released at the last position"
    );
    assert_eq!(panel.ui().captured(p), None);
    assert_eq!(panel.ui().pressed(p), None);
}

#[test]
fn nan_hits_and_uvs_are_harmless() {
    let (mut panel, _) = slider_panel();
    let n = f32::NAN;
    let hit = SurfaceHit {
        distance: n,
        position: Vec3::splat(n),
        normal: Vec3::splat(n),
        uv: Vec2::splat(n),
        dpdu: Vec3::splat(n),
        dpdv: Vec3::ZERO,
        front_face: true,
        triangle: Some(u32::MAX),
        barycentric: Vec3::splat(n),
    };
    let p = PointerId::MOUSE;
    for input in [PointerInput::Move, DOWN, UP] {
        assert_eq!(panel.pointer_hit(p, &hit, input).texel, None);
        assert_eq!(panel.pointer_uv(p, Vec2::new(n, 0.5), input).texel, None);
        assert_eq!(
            panel.pointer_uv(p, Vec2::splat(f32::INFINITY), input).texel,
            None
        );
    }
    // Captured, then a NaN hit and a NaN-frame point to extrapolate from.
    panel.pointer_ray(p, &centre_ray(), DOWN);
    let out = panel.pointer_hit(p, &hit, PointerInput::Move);
    assert_eq!(out.contact, Contact::Held);
    let out = panel.pointer_ray(
        p,
        &Ray::new(Vec3::new(9.0, 0.0, 2.0), -Vec3::Z),
        PointerInput::Move,
    );
    assert_eq!(
        out.contact,
        Contact::Held,
        "the last surface point was garbage"
    );
    panel.pointer_uv(p, Vec2::new(n, n), UP);
    assert_eq!(panel.ui().captured(p), None);
    assert_eq!(panel.texel_to_world(Vec2::splat(n)), None);
    assert_eq!(panel.texel_to_world(Vec2::splat(f32::INFINITY)), None);
}

#[test]
fn zero_sized_canvas_maps_nothing() {
    for effect in [None, Some(Crt::broken_tv())] {
        let mut ui = Ui::new(Size::ZERO);
        let root = ui.set_root(Board {
            rects: vec![Rect::new(0.0, 0.0, 10.0, 10.0)],
        });
        ui.add_child(root, DragBar).expect("root");
        let mut panel = Panel::new(ui, quad());
        panel.set_effect(effect);
        assert_eq!(panel.texture_size(), (0, 0));
        panel.set_dwell(PointerId::GAZE, Some(DwellOptions::new(0.0)));
        for input in [
            PointerInput::Move,
            DOWN,
            UP,
            PointerInput::Leave,
            PointerInput::Cancel,
        ] {
            let out = panel.pointer_ray(PointerId::GAZE, &centre_ray(), input);
            assert!(
                matches!(out.contact, Contact::OffCanvas | Contact::Miss),
                "{out:?}"
            );
            assert_eq!(out.hovered, None);
        }
        assert!(
            panel
                .pointer_uv(PointerId::GAZE, Vec2::splat(0.5), DOWN)
                .texel
                .is_none()
        );
        assert!(panel.advance(1.0).is_empty());
        assert_eq!(panel.texel_to_world(Vec2::ZERO), None);
        assert_eq!(panel.ui_mut().drain_actions().count(), 0);
    }
}

#[test]
fn empty_uv_rect_maps_nothing() {
    let (ui, _) = slider_ui();
    let mut panel = Panel::new(ui, quad()).with_uv_rect(Vec2::splat(0.5), Vec2::splat(0.5));
    let out = panel.pointer_ray(PointerId::MOUSE, &centre_ray(), DOWN);
    assert_eq!(out.contact, Contact::OffCanvas);
    assert_eq!(panel.ui().captured(PointerId::MOUSE), None);
}

#[test]
fn removing_the_captured_widget_mid_drag_is_harmless() {
    let (mut panel, bar) = slider_panel();
    let p = PointerId::LEFT_HAND;
    panel.set_dwell(p, Some(DwellOptions::new(0.1)));
    panel.pointer_ray(p, &centre_ray(), DOWN);
    panel.pointer_ray(
        p,
        &Ray::new(Vec3::new(1.5, 0.0, 2.0), -Vec3::Z),
        PointerInput::Move,
    );
    assert_eq!(panel.ui().captured(p), Some(bar));
    panel.ui_mut().remove(bar).expect("live");
    for ray in [
        Ray::new(Vec3::new(3.0, 0.0, 2.0), -Vec3::Z),
        centre_ray(),
        Ray::new(Vec3::new(3.0, 0.0, 2.0), -Vec3::Z),
    ] {
        for input in [PointerInput::Move, UP, DOWN, UP] {
            panel.pointer_ray(p, &ray, input);
        }
    }
    assert!(panel.advance(1.0).is_empty(), "nothing left to dwell on");
    assert_eq!(panel.ui().captured(p), None);
    assert_eq!(panel.widget_to_world(bar), None, "stale id");
}

#[test]
fn nan_effect_time_and_odd_panels_in_the_router() {
    let (mut a, _) = slider_panel();
    a.set_effect(Some(Crt::broken_tv()));
    a.set_effect_time(f32::NAN);
    let out = a.pointer_ray(PointerId::MOUSE, &centre_ray(), PointerInput::Move);
    assert_eq!(out.contact, Contact::Canvas);
    let mut none: [Panel; 0] = [];
    let r = route_pointer_ray(&mut none, PointerId::MOUSE, &centre_ray(), DOWN);
    assert_eq!(r.panel, None);
    let mut one = [a];
    for ray in bad_rays() {
        route_pointer_ray(&mut one, PointerId::MOUSE, &ray, DOWN);
        route_pointer_ray(&mut one, PointerId::MOUSE, &ray, UP);
    }
}

fn any_f32() -> impl Strategy<Value = f32> {
    prop_oneof![
        4 => -3.0f32..3.0,
        1 => Just(f32::NAN),
        1 => Just(f32::INFINITY),
        1 => Just(0.0f32),
        1 => any::<f32>(),
    ]
}

fn any_input() -> impl Strategy<Value = PointerInput> {
    prop_oneof![
        4 => Just(PointerInput::Move),
        2 => Just(DOWN),
        2 => Just(UP),
        1 => Just(PointerInput::Leave),
        1 => Just(PointerInput::Cancel),
        1 => (any_f32(), any_f32()).prop_map(|(x, y)| PointerInput::Scroll(Vec2::new(x, y))),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Random rays (sane, degenerate and NaN), inputs, pointers, dwell
    /// ticks and widget removal never panic, and the Ui never holds a
    /// pointer state on a dead widget.
    #[test]
    fn random_sequences_never_panic(
        steps in proptest::collection::vec(
            (0u32..3, any_input(), [any_f32(), any_f32(), any_f32()], [any_f32(), any_f32(), any_f32()], any_f32(), 0u8..20),
            1..60,
        ),
        effect in any::<bool>(),
    ) {
        let (mut panel, bar) = slider_panel();
        if effect {
            panel.set_effect(Some(Crt::broken_tv()));
        }
        panel.set_dwell(PointerId(1), Some(DwellOptions::new(0.2)));
        for (pointer, input, o, d, t, extra) in steps {
            let pointer = PointerId(pointer);
            let ray = Ray::new(Vec3::from(o) + Vec3::Z * 2.0, Vec3::from(d) - Vec3::Z);
            panel.set_effect_time(t * 10.0);
            let out = match extra {
                0 => panel.pointer_uv(pointer, Vec2::new(o[0], o[1]), input),
                1 => {
                    let _ = panel.ui_mut().remove(bar);
                    panel.pointer_ray(pointer, &ray, input)
                }
                2 => {
                    panel.advance(t);
                    panel.pointer_ray(pointer, &ray, input)
                }
                _ => panel.pointer_ray(pointer, &ray, input),
            };
            if let Some(texel) = out.texel {
                prop_assert!(texel.is_finite());
            }
            for p in 0..3 {
                let p = PointerId(p);
                for w in [panel.ui().hovered(p), panel.ui().captured(p), panel.ui().pressed(p)].into_iter().flatten() {
                    prop_assert!(panel.ui().contains(w));
                }
            }
            let _ = panel.texel_to_world(Vec2::new(o[0], o[1]) * 50.0);
        }
    }
}
