//! Slider through the harness: click-to-jump, drag with capture (also
//! outside the canvas), two pointers at once, step snapping, range clamping,
//! keys, vertical sliders, disabled.

#![allow(clippy::unwrap_used, reason = "tests fail loudly on purpose")]

use diegetic::glam::Vec2;
use diegetic::testing::Harness;
use diegetic::{
    Action, Insets, Key, NavDirection, PointerButton, PointerId, PointerInput, Size, WidgetId,
};
use diegetic_widgets::{Button, Column, Row, Slider};

const EPS: f32 = 1e-4;

fn approx(a: f32, b: f32) -> bool {
    (a - b).abs() < EPS
}

/// A column of sliders (and whatever else) in a 300×300 canvas.
fn harness(col: Column) -> (Harness, Vec<WidgetId>) {
    let h = Harness::new(
        Size::new(300.0, 300.0),
        col.gap(10.0).padding(Insets::uniform(20.0)),
    );
    let root = h.root().unwrap();
    let ids = h.ui().children(root).to_vec();
    (h, ids)
}

fn value(h: &Harness, id: WidgetId) -> f32 {
    h.ui().widget::<Slider>(id).unwrap().value()
}

/// The canvas point where the thumb centre sits at fraction `t` of the range.
fn at(h: &Harness, id: WidgetId, t: f32) -> Vec2 {
    let s = h.ui().widget::<Slider>(id).unwrap();
    let (a, b) = s.thumb_travel(h.ui().rect(id).unwrap());
    a.lerp(b, t)
}

fn values(h: &mut Harness) -> Vec<(WidgetId, f32)> {
    h.take_actions()
        .into_iter()
        .map(|a| match a.action {
            Action::ValueChanged(v) => (a.widget, v),
            other => panic!("unexpected action {other:?}"),
        })
        .collect()
}

fn one(slider: Slider) -> (Harness, WidgetId) {
    let (h, ids) = harness(Column::new().with_child(slider));
    (h, ids[0])
}

#[test]
fn click_jumps_to_the_pointer() {
    let (mut h, s) = one(Slider::new(0.0..=100.0));
    assert_eq!(h.ui().rect(s).unwrap().width(), 260.0, "fills the column");
    h.click_at(at(&h, s, 0.25));
    assert!(approx(value(&h, s), 25.0), "{}", value(&h, s));
    let got = values(&mut h);
    assert_eq!(got.len(), 1);
    assert!(approx(got[0].1, 25.0) && got[0].0 == s);
    // Clicking near the ends (inside the widget, outside the travel) clamps.
    let r = h.ui().rect(s).unwrap();
    h.click_at(Vec2::new(r.min.x + 1.0, r.center().y));
    assert_eq!(value(&h, s), 0.0);
    h.click_at(Vec2::new(r.max.x - 1.0, r.center().y));
    assert_eq!(value(&h, s), 100.0);
}

#[test]
fn drag_follows_the_pointer_outside_the_slider_and_the_canvas() {
    let (mut h, s) = one(Slider::new(0.0..=1.0));
    let p = PointerId::MOUSE;
    h.pointer_down(p, at(&h, s, 0.5));
    assert!(approx(value(&h, s), 0.5));
    assert!(h.ui().widget::<Slider>(s).unwrap().is_dragging());
    h.pointer_move(p, at(&h, s, 0.8));
    assert!(approx(value(&h, s), 0.8));
    // Far below the slider: still tracking x.
    h.pointer_move(p, at(&h, s, 0.3) + Vec2::new(0.0, 200.0));
    assert!(approx(value(&h, s), 0.3));
    // Outside the canvas on both sides.
    h.pointer_move(p, Vec2::new(-500.0, -80.0));
    assert_eq!(value(&h, s), 0.0);
    h.pointer_move(p, Vec2::new(900.0, 400.0));
    assert_eq!(value(&h, s), 1.0);
    // The pointer leaves the surface and comes back: the capture holds.
    h.pointer_leave(p);
    h.pointer_move(p, at(&h, s, 0.6));
    assert!(approx(value(&h, s), 0.6));
    h.pointer_up(p, at(&h, s, 0.6));
    assert!(!h.ui().widget::<Slider>(s).unwrap().is_dragging());
    // After release, moving does nothing.
    h.pointer_move(p, at(&h, s, 0.1));
    assert!(approx(value(&h, s), 0.6));
    // One action per distinct value, in order.
    let v: Vec<f32> = values(&mut h).into_iter().map(|(_, v)| v).collect();
    let want = [0.5, 0.8, 0.3, 0.0, 1.0, 0.6];
    assert_eq!(v.len(), want.len(), "{v:?}");
    assert!(v.iter().zip(want).all(|(a, b)| approx(*a, b)), "{v:?}");
}

#[test]
fn grabbing_the_thumb_off_centre_does_not_jump() {
    let (mut h, s) = one(Slider::new(0.0..=1.0).with_value(0.5));
    let c = at(&h, s, 0.5);
    h.mouse_down(c + Vec2::new(6.0, 0.0));
    assert_eq!(value(&h, s), 0.5);
    h.mouse_move(at(&h, s, 0.7) + Vec2::new(6.0, 0.0));
    assert!(approx(value(&h, s), 0.7), "{}", value(&h, s));
    h.mouse_up(at(&h, s, 0.7) + Vec2::new(6.0, 0.0));
}

#[test]
fn cancel_ends_the_drag() {
    let (mut h, s) = one(Slider::new(0.0..=1.0));
    h.mouse_down(at(&h, s, 0.5));
    h.pointer_cancel(PointerId::MOUSE);
    assert!(!h.ui().widget::<Slider>(s).unwrap().is_dragging());
    h.mouse_move(at(&h, s, 0.9));
    assert!(approx(value(&h, s), 0.5));
}

#[test]
fn two_pointers_drag_two_sliders_at_once() {
    let (mut h, ids) = harness(
        Column::new()
            .with_child(Slider::new(0.0..=100.0))
            .with_child(Slider::new(0.0..=100.0).with_value(100.0)),
    );
    let (a, b) = (ids[0], ids[1]);
    let (l, r) = (PointerId::LEFT_HAND, PointerId::RIGHT_HAND);
    h.pointer_down(l, at(&h, a, 0.5));
    h.pointer_down(r, at(&h, b, 0.5));
    assert_eq!(h.ui().captured(l), Some(a));
    assert_eq!(h.ui().captured(r), Some(b));
    assert!(approx(value(&h, a), 50.0) && approx(value(&h, b), 50.0));
    // Interleaved moves, each slider follows its own hand only.
    h.pointer_move(l, at(&h, a, 0.2));
    assert!(approx(value(&h, a), 20.0) && approx(value(&h, b), 50.0));
    h.pointer_move(r, at(&h, b, 0.9));
    assert!(approx(value(&h, a), 20.0) && approx(value(&h, b), 90.0));
    // Both hands leave the canvas, in opposite directions; the left hand's
    // path crosses slider b and the right hand's crosses slider a.
    h.pointer_move(l, Vec2::new(-40.0, at(&h, b, 0.0).y));
    h.pointer_move(r, Vec2::new(340.0, -25.0));
    assert_eq!(value(&h, a), 0.0);
    assert_eq!(value(&h, b), 100.0);
    h.pointer_move(r, Vec2::new(at(&h, b, 0.4).x, 1000.0));
    h.pointer_move(l, Vec2::new(at(&h, a, 0.75).x, -1000.0));
    assert!(approx(value(&h, a), 75.0) && approx(value(&h, b), 40.0));
    // Releasing one hand (outside the canvas) leaves the other dragging.
    h.pointer_up(l, Vec2::new(at(&h, a, 0.75).x, -10.0));
    h.pointer_move(r, at(&h, b, 0.6));
    h.pointer_move(l, at(&h, a, 0.1));
    assert!(
        approx(value(&h, a), 75.0) && approx(value(&h, b), 60.0),
        "{} {}",
        value(&h, a),
        value(&h, b)
    );
    h.pointer_up(r, at(&h, b, 0.6));
    let acts = values(&mut h);
    assert!(acts.iter().all(|(w, _)| *w == a || *w == b));
    assert_eq!(acts.last().map(|x| x.0), Some(b));
}

/// Two hands on one slider: the left grabs the thumb and drags, the right
/// presses elsewhere on it and lets go, then the left moves on. The left
/// keeps the drag (the value follows it), the right's press moved nothing
/// and holds no capture, and once the left lets go the right can drag.
#[test]
fn a_second_hand_on_a_dragged_slider_is_ignored() {
    let (mut h, s) = one(Slider::new(0.0..=1.0));
    let (l, r) = (PointerId::LEFT_HAND, PointerId::RIGHT_HAND);
    h.pointer_down(l, at(&h, s, 0.0));
    h.pointer_move(l, at(&h, s, 0.2));
    assert!(approx(value(&h, s), 0.2));
    h.pointer_down(r, at(&h, s, 0.8));
    assert!(approx(value(&h, s), 0.2), "the press did not jump it");
    assert_eq!(h.ui().captured(r), None);
    assert_eq!(h.ui().pressed(r), None);
    h.pointer_move(r, at(&h, s, 0.9));
    h.pointer_up(r, at(&h, s, 0.9));
    assert!(approx(value(&h, s), 0.2), "{}", value(&h, s));
    h.pointer_move(l, at(&h, s, 0.3));
    assert_eq!(h.ui().captured(l), Some(s));
    assert!(approx(value(&h, s), 0.3), "{}", value(&h, s));
    h.pointer_up(l, at(&h, s, 0.3));
    assert!(!h.ui().widget::<Slider>(s).unwrap().is_dragging());
    let moved: Vec<f32> = values(&mut h).into_iter().map(|(_, v)| v).collect();
    assert_eq!(moved.len(), 2);
    assert!(approx(moved[0], 0.2) && approx(moved[1], 0.3), "{moved:?}");
    // Not locked out: the right hand drags it alone now.
    h.pointer_down(r, at(&h, s, 0.3));
    assert_eq!(h.ui().captured(r), Some(s));
    h.pointer_move(r, at(&h, s, 0.7));
    h.pointer_up(r, at(&h, s, 0.7));
    assert!(approx(value(&h, s), 0.7), "{}", value(&h, s));
}

/// A drag whose press the core ended without telling the slider (the
/// secondary button that began the press was released while the primary
/// still dragged) does not follow a hovering pointer afterwards.
#[test]
fn a_drag_without_its_capture_does_not_follow_a_hover() {
    let (mut h, s) = one(Slider::new(0.0..=1.0));
    let m = PointerId::MOUSE;
    let start = at(&h, s, 0.0);
    let ui = h.ui_mut();
    ui.pointer_event(m, PointerInput::Down(PointerButton::Secondary), start);
    ui.pointer_event(m, PointerInput::Down(PointerButton::Primary), start);
    ui.pointer_event(m, PointerInput::Up(PointerButton::Secondary), start);
    assert_eq!(h.ui().captured(m), None);
    h.mouse_move(at(&h, s, 0.6));
    assert_eq!(value(&h, s), 0.0);
    assert!(!h.ui().widget::<Slider>(s).unwrap().is_dragging());
}

#[test]
fn a_range_wider_than_f32_spans_gives_finite_values() {
    // -3e38..=3e38 is 6e38 long, past f32::MAX: every value a user can
    // reach stays a number, and the ends are the narrowed range's.
    let (mut h, s) = one(Slider::new(-3e38..=3e38).with_step(1e36));
    let r = h.ui().rect(s).unwrap();
    for x in [r.min.x + 1.0, r.center().x, r.max.x - 1.0, at(&h, s, 0.3).x] {
        h.click_at(Vec2::new(x, r.center().y));
        assert!(value(&h, s).is_finite(), "at x {x}: {}", value(&h, s));
    }
    h.click_at(Vec2::new(r.min.x + 1.0, r.center().y));
    assert_eq!(value(&h, s), -f32::MAX / 2.0);
    for (_, v) in values(&mut h) {
        assert!(v.is_finite(), "emitted {v}");
    }
    let (a, b) = h.ui().widget::<Slider>(s).unwrap().thumb_travel(r);
    assert!(a.is_finite() && b.is_finite());
}

#[test]
fn steps_snap_and_the_range_clamps() {
    let (mut h, s) = one(Slider::new(0.0..=1.0).with_step(0.25));
    h.click_at(at(&h, s, 0.3));
    assert_eq!(value(&h, s), 0.25);
    h.click_at(at(&h, s, 0.4));
    assert_eq!(value(&h, s), 0.5);
    // Dragging within one step emits nothing.
    h.drag(PointerId::MOUSE, at(&h, s, 0.5), at(&h, s, 0.55), 4);
    assert_eq!(value(&h, s), 0.5);
    assert_eq!(values(&mut h).len(), 2);

    // A range whose end is not on the grid still reaches the end.
    let mut odd = Slider::new(0.0..=1.0).with_step(0.3).with_value(0.97);
    assert_eq!(odd.value(), 1.0);
    odd.set_value(0.8);
    assert!(approx(odd.value(), 0.9));
    // Clamping, reversed and broken ranges, bad steps and values.
    assert_eq!(Slider::new(0.0..=1.0).with_value(5.0).value(), 1.0);
    assert_eq!(Slider::new(0.0..=1.0).with_value(-5.0).value(), 0.0);
    assert_eq!(Slider::new(10.0..=-10.0).range(), -10.0..=10.0);
    assert_eq!(Slider::new(f32::NAN..=3.0).range(), 0.0..=1.0);
    assert_eq!(Slider::new(0.0..=1.0).with_step(0.0).step(), None);
    assert_eq!(Slider::new(0.0..=1.0).with_step(f32::NAN).step(), None);
    assert_eq!(
        Slider::new(0.0..=1.0)
            .with_value(0.4)
            .with_value(f32::NAN)
            .value(),
        0.4
    );
    let mut r = Slider::new(0.0..=100.0).with_value(80.0);
    r.set_range(0.0..=50.0);
    assert_eq!(r.value(), 50.0);
}

#[test]
fn arrow_keys_page_home_end() {
    let (mut h, ids) = harness(
        Column::new()
            .with_child(Slider::new(0.0..=10.0).with_step(1.0).with_value(5.0))
            .with_child(Button::new("below")),
    );
    let (s, below) = (ids[0], ids[1]);
    h.tab();
    assert_eq!(h.focused(), Some(s));
    h.key(Key::ArrowRight);
    assert_eq!(value(&h, s), 6.0);
    h.key(Key::ArrowLeft);
    h.key(Key::ArrowLeft);
    assert_eq!(value(&h, s), 4.0);
    h.key(Key::End);
    assert_eq!(value(&h, s), 10.0);
    assert!(h.key(Key::ArrowRight), "consumed at the end too");
    assert_eq!(h.focused(), Some(s));
    h.key(Key::PageDown);
    assert_eq!(value(&h, s), 0.0);
    h.key(Key::PageUp);
    assert_eq!(value(&h, s), 10.0);
    h.key(Key::Home);
    assert_eq!(value(&h, s), 0.0);
    let got: Vec<f32> = values(&mut h).into_iter().map(|(_, v)| v).collect();
    assert_eq!(got, vec![6.0, 5.0, 4.0, 10.0, 0.0, 10.0, 0.0]);
    // Arrows across a horizontal track move focus (d-pad leaves the slider).
    h.key(Key::ArrowDown);
    assert_eq!(h.focused(), Some(below));
    assert_eq!(value(&h, s), 0.0);
}

#[test]
fn continuous_slider_keys_move_a_hundredth() {
    let (mut h, s) = one(Slider::new(0.0..=2.0).with_value(1.0));
    h.tab();
    h.key(Key::ArrowRight);
    assert!(approx(value(&h, s), 1.02));
}

#[test]
fn vertical_slider_has_minimum_at_the_bottom() {
    let (mut h, ids) = harness(
        Column::new().with_child(
            Row::new()
                .gap(10.0)
                .with_child(Slider::new(0.0..=100.0).vertical().with_length(200.0))
                .with_child(Button::new("right")),
        ),
    );
    let row = ids[0];
    let s = h.ui().children(row)[0];
    let right = h.ui().children(row)[1];
    let rect = h.ui().rect(s).unwrap();
    assert_eq!(rect.height(), 200.0);
    assert!(rect.width() < 60.0, "thin: {rect:?}");
    let (lo, hi) = h.ui().widget::<Slider>(s).unwrap().thumb_travel(rect);
    assert!(lo.y > hi.y, "min at the bottom");
    h.click_at(at(&h, s, 0.25));
    assert!(approx(value(&h, s), 25.0));
    // Drag upward beyond the canvas top: max.
    h.drag(
        PointerId::MOUSE,
        at(&h, s, 0.25),
        Vec2::new(rect.center().x + 300.0, -50.0),
        5,
    );
    assert_eq!(value(&h, s), 100.0);
    h.drag(
        PointerId::MOUSE,
        at(&h, s, 1.0),
        Vec2::new(rect.center().x, 900.0),
        5,
    );
    assert_eq!(value(&h, s), 0.0);
    // Up / Down along the track, Left / Right navigate.
    h.ui_mut().set_focus(Some(s)).unwrap();
    h.key(Key::ArrowUp);
    assert!(approx(value(&h, s), 1.0));
    h.key(Key::ArrowDown);
    assert!(approx(value(&h, s), 0.0));
    h.key(Key::ArrowRight);
    assert_eq!(h.focused(), Some(right));
    assert!(approx(value(&h, s), 0.0));
}

#[test]
fn disabled_slider_gets_no_input_at_all() {
    let (mut h, ids) = harness(
        Column::new()
            .with_child(Slider::new(0.0..=1.0).with_value(0.5).enabled(false))
            .with_child(Slider::new(0.0..=1.0).with_value(0.5)),
    );
    let (off, on) = (ids[0], ids[1]);
    h.click_at(at(&h, off, 0.9));
    h.drag(PointerId::LEFT_HAND, at(&h, off, 0.5), at(&h, off, 0.1), 3);
    assert_eq!(h.focused(), None);
    h.tab();
    assert_eq!(h.focused(), Some(on), "Tab skips the disabled one");
    h.navigate(NavDirection::Up);
    assert_eq!(h.focused(), Some(on), "navigation cannot reach it");
    h.ui_mut().set_focus(None).unwrap();
    assert!(h.ui_mut().set_focus(Some(off)).is_err());
    h.ui_mut().activate_focused();
    assert_eq!(value(&h, off), 0.5);
    assert_eq!(values(&mut h), vec![]);
    // Keys: with focus on the enabled neighbour, they only ever reach it.
    h.key(Key::ArrowRight);
    h.key(Key::End);
    assert_eq!(h.focused(), Some(on));
    assert_eq!(value(&h, off), 0.5);
    assert!(values(&mut h).iter().all(|(w, _)| *w == on));
    let before = value(&h, on);

    // Disabled mid-drag by the app: the drag stops taking effect.
    h.mouse_down(at(&h, on, 1.0));
    h.ui_mut()
        .widget_mut(on)
        .unwrap()
        .downcast_mut::<Slider>()
        .unwrap()
        .set_enabled(false);
    h.mouse_move(at(&h, on, 0.9));
    h.mouse_up(at(&h, on, 0.9));
    assert_eq!(value(&h, on), before);
    // Through the tree: same.
    let (mut h, s) = one(Slider::new(0.0..=1.0));
    h.ui_mut().widget_mut(s).unwrap().set_enabled(false);
    h.update();
    h.click_at(at(&h, s, 0.7));
    h.ui_mut().set_focus(None).unwrap();
    h.tab();
    h.key(Key::End);
    assert_eq!(value(&h, s), 0.0);
    assert_eq!(values(&mut h), vec![]);
}

/// Hidden mid-drag (a menu closed by the game), released while hidden,
/// shown again: the drag is over. A hovering pointer must not move it.
#[test]
fn hiding_mid_drag_ends_the_drag() {
    let (mut h, s) = one(Slider::new(0.0..=1.0));
    let (start, end) = (at(&h, s, 0.0), at(&h, s, 0.9));
    h.mouse_down(start);
    assert_eq!(h.ui().captured(PointerId::MOUSE), Some(s));
    h.ui_mut().widget_mut(s).unwrap().set_visible(false);
    h.update();
    assert!(!h.ui().widget::<Slider>(s).unwrap().is_dragging());
    h.mouse_up(start);
    h.ui_mut().widget_mut(s).unwrap().set_visible(true);
    h.update();
    assert_eq!(h.ui().captured(PointerId::MOUSE), None);
    h.mouse_move(end);
    assert_eq!(value(&h, s), 0.0);
    assert_eq!(values(&mut h), vec![]);
}

/// Disabled through the tree mid-drag, moved, released, enabled again: no
/// value change at any point, and no drag left behind.
#[test]
fn disabling_through_the_tree_mid_drag_ends_the_drag() {
    let (mut h, s) = one(Slider::new(0.0..=1.0));
    h.mouse_down(at(&h, s, 0.0));
    h.ui_mut().widget_mut(s).unwrap().set_enabled(false);
    h.mouse_move(at(&h, s, 0.9));
    h.mouse_up(at(&h, s, 0.9));
    h.ui_mut().widget_mut(s).unwrap().set_enabled(true);
    h.update();
    assert!(!h.ui().widget::<Slider>(s).unwrap().is_dragging());
    h.mouse_move(at(&h, s, 0.5));
    assert_eq!(value(&h, s), 0.0);
    assert_eq!(values(&mut h), vec![]);
}

#[test]
fn set_value_from_the_app_repaints_and_emits_nothing() {
    let (mut h, s) = one(Slider::new(0.0..=1.0).with_step(0.1));
    h.ui_mut()
        .widget_mut(s)
        .unwrap()
        .downcast_mut::<Slider>()
        .unwrap()
        .set_value(0.42);
    assert!(h.ui().flags(s).unwrap().request_paint());
    h.update();
    assert!(approx(value(&h, s), 0.4));
    assert_eq!(values(&mut h), vec![]);
}

#[test]
fn accessibility_role() {
    use diegetic::Widget;
    assert_eq!(
        Slider::new(0.0..=1.0).accessibility_role(),
        diegetic::accesskit::Role::Slider
    );
}
