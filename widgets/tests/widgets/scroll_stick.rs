//! A held thumbstick scrolls a ScrollView smoothly through `Panel::advance`:
//! evenly per frame, faster the longer it is held, not inside the dead
//! zone, stopping when released, and at the focused widget when the pointer
//! is not on the canvas.

#![allow(clippy::unwrap_used, reason = "tests fail loudly on purpose")]

use crate::common;

use common::{Place, Row};
use diegetic::glam::{Vec2, Vec3};
use diegetic::panel::{Panel, ScrollStickOptions};
use diegetic::{PointerId, PointerInput, QuadSurface, Rect, Size, Ui, WidgetId};
use diegetic_widgets::{Column, CrossAxisAlignment, ScrollView};

const CANVAS: Size = Size::new(300.0, 240.0);
const VIEW: Rect = Rect {
    min: Vec2::new(20.0, 20.0),
    max: Vec2::new(260.0, 200.0),
};

fn setup(focusable: bool) -> (Panel, WidgetId, Vec<WidgetId>) {
    let mut col = Column::new().cross_alignment(CrossAxisAlignment::Stretch);
    for i in 0..200 {
        let r = Row::new(i, 30.0);
        col = col.with_child(if focusable { r.focusable() } else { r });
    }
    let mut ui = Ui::new(CANVAS);
    let root = ui.set_root(Place::new().at(VIEW, ScrollView::new(col)));
    ui.update();
    let sv = ui.children(root)[0];
    let rows = ui.children(ui.children(sv)[0]).to_vec();
    let quad = QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::Y, 3.0, 2.4).unwrap();
    (Panel::new(ui, quad), sv, rows)
}

fn offset(p: &Panel, sv: WidgetId) -> f32 {
    p.ui().scroll_offset(sv).unwrap().y
}

#[test]
fn a_held_stick_scrolls_every_frame_and_speeds_up() {
    let (mut panel, sv, _) = setup(false);
    let p = PointerId::RIGHT_HAND;
    panel.pointer_uv(p, VIEW.center() / CANVAS.to_vec2(), PointerInput::Move);
    // Pushed down: the list moves on towards its end.
    panel.set_scroll_stick(p, Vec2::new(0.0, -1.0));
    assert!(panel.is_stick_scrolling());
    let mut steps = Vec::new();
    let mut last = offset(&panel, sv);
    for _ in 0..20 {
        panel.advance(1.0 / 60.0);
        let now = offset(&panel, sv);
        steps.push(now - last);
        last = now;
    }
    assert!(
        steps.iter().all(|&s| s > 0.0),
        "every frame scrolls: {steps:?}"
    );
    assert!(steps[19] > steps[0] * 1.3, "held longer, faster: {steps:?}");
    let speed = ScrollStickOptions::default().speed;
    assert!(
        (steps[0] - speed / 60.0).abs() < 1.0,
        "first frame at the base speed"
    );
    // Released: nothing more.
    panel.set_scroll_stick(p, Vec2::ZERO);
    assert!(!panel.is_stick_scrolling());
    panel.advance(0.1);
    assert_eq!(offset(&panel, sv), last);
    // Pushed up: back towards the top.
    panel.set_scroll_stick(p, Vec2::new(0.0, 0.8));
    panel.advance(0.1);
    assert!(offset(&panel, sv) < last);
}

#[test]
fn the_dead_zone_and_bad_input_do_nothing() {
    let (mut panel, sv, _) = setup(false);
    let p = PointerId::RIGHT_HAND;
    panel.pointer_uv(p, VIEW.center() / CANVAS.to_vec2(), PointerInput::Move);
    panel.set_scroll_stick(p, Vec2::new(0.05, -0.1));
    panel.advance(0.5);
    assert_eq!(offset(&panel, sv), 0.0);
    panel.set_scroll_stick(p, Vec2::new(f32::NAN, f32::INFINITY));
    panel.advance(0.5);
    assert!(offset(&panel, sv).is_finite());
}

#[test]
fn without_a_pointer_the_stick_scrolls_at_the_focused_widget() {
    let (mut panel, sv, rows) = setup(true);
    let pad = PointerId(7);
    panel.ui_mut().set_focus(Some(rows[2])).unwrap();
    panel.set_scroll_stick(pad, Vec2::new(0.0, -1.0));
    for _ in 0..10 {
        panel.advance(1.0 / 30.0);
    }
    assert!(offset(&panel, sv) > 50.0, "{}", offset(&panel, sv));
}

#[test]
fn a_hand_scrolls_an_open_dropdown_with_its_stick_and_picks_what_it_sees() {
    use diegetic::{Action, PointerButton};
    use diegetic_widgets::Dropdown;

    let items: Vec<String> = (0..60).map(|i| format!("Item {i:02}")).collect();
    let field = Rect::new(20.0, 10.0, 160.0, 30.0);
    let mut ui = Ui::new(CANVAS);
    let root = ui.set_root(Place::new().at(field, Dropdown::new(items).with_max_visible(5)));
    ui.update();
    let dd = ui.children(root)[0];
    let quad = QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::Y, 3.0, 2.4).unwrap();
    let mut panel = Panel::new(ui, quad);
    let hand = PointerId::RIGHT_HAND;
    let uv = |t: Vec2| t / CANVAS.to_vec2();
    let press = |panel: &mut Panel, at: Vec2| {
        panel.pointer_uv(hand, uv(at), PointerInput::Move);
        panel.pointer_uv(hand, uv(at), PointerInput::Down(PointerButton::Primary));
        panel.pointer_uv(hand, uv(at), PointerInput::Up(PointerButton::Primary));
    };
    press(&mut panel, field.center());
    let list = panel
        .ui()
        .popups()
        .last()
        .expect("the hand's click opens the list");
    let list_items = panel.ui().widget::<Dropdown>(dd).unwrap().list_items();
    let first_y = |p: &Panel| p.ui().rect(list_items[0]).unwrap().min.y;
    let top = first_y(&panel);
    // The hand points into the list and pushes its stick down for half a second.
    let aim = list.rect.center();
    panel.pointer_uv(hand, uv(aim), PointerInput::Move);
    panel.set_scroll_stick(hand, Vec2::new(0.0, -1.0));
    for _ in 0..30 {
        panel.advance(1.0 / 60.0);
    }
    panel.set_scroll_stick(hand, Vec2::ZERO);
    let scrolled = top - first_y(&panel);
    assert!(scrolled > 100.0, "the list scrolled by {scrolled} texels");
    assert!(
        panel.ui().popups().last().is_some(),
        "scrolling keeps it open"
    );
    // The item now under the hand is the one a click picks.
    let under = panel.ui().hit_test(aim).expect("an item under the hand");
    let index = list_items
        .iter()
        .position(|i| *i == under)
        .expect("a list item");
    assert!(index >= 5, "an item that was out of view before: {index}");
    panel.ui_mut().drain_actions().for_each(drop);
    press(&mut panel, aim);
    let chosen: Vec<_> = panel.ui_mut().drain_actions().map(|a| a.action).collect();
    assert_eq!(chosen, vec![Action::Selected(index)]);
    assert!(
        panel.ui().popups().last().is_none(),
        "choosing closes the list"
    );
}
