//! Button through the harness: pointer, keyboard and gamepad activation,
//! release outside, disabled.

#![allow(clippy::unwrap_used, reason = "tests fail loudly on purpose")]

use diegetic::glam::Vec2;
use diegetic::testing::Harness;
use diegetic::{Action, Insets, Key, NavDirection, PointerId, Size, WidgetId};
use diegetic_widgets::{Button, Column};

/// A column of buttons; returns the harness and the button ids.
fn buttons(list: Vec<Button>) -> (Harness, Vec<WidgetId>) {
    let mut col = Column::new().gap(10.0).padding(Insets::uniform(10.0));
    for b in list {
        col = col.with_child(b);
    }
    let h = Harness::new(Size::new(300.0, 240.0), col);
    let root = h.root().unwrap();
    let ids = h.ui().children(root).to_vec();
    (h, ids)
}

fn clicks(h: &mut Harness) -> Vec<(WidgetId, Action)> {
    h.take_actions()
        .into_iter()
        .map(|a| (a.widget, a.action))
        .collect()
}

#[test]
fn click_emits_clicked_once() {
    let (mut h, ids) = buttons(vec![Button::new("Start"), Button::new("Quit")]);
    h.click_widget(ids[1]).unwrap();
    assert_eq!(clicks(&mut h), vec![(ids[1], Action::Clicked)]);
    h.click_widget(ids[0]).unwrap();
    assert_eq!(clicks(&mut h), vec![(ids[0], Action::Clicked)]);
}

#[test]
fn two_hands_on_one_button_the_first_keeps_it() {
    let (mut h, ids) = buttons(vec![Button::new("Fire")]);
    let at = h.center_of(ids[0]).unwrap();
    let (left, right) = (PointerId::LEFT_HAND, PointerId::RIGHT_HAND);
    h.pointer_down(left, at);
    // The right hand's press is ignored and not captured.
    h.pointer_down(right, at);
    assert_eq!(h.ui().captured(right), None);
    h.pointer_up(right, at);
    assert!(clicks(&mut h).is_empty(), "the second hand clicks nothing");
    // The first hand's release clicks, once.
    h.pointer_up(left, at);
    assert_eq!(clicks(&mut h), vec![(ids[0], Action::Clicked)]);
    // With the first hand gone, the other presses it as usual.
    h.pointer_down(right, at);
    h.pointer_up(right, at);
    assert_eq!(clicks(&mut h), vec![(ids[0], Action::Clicked)]);
}

#[test]
fn button_is_sized_to_its_text_and_theme() {
    let (h, ids) = buttons(vec![Button::new("OK"), Button::new("A much longer label")]);
    let short = h.ui().rect(ids[0]).unwrap();
    let long = h.ui().rect(ids[1]).unwrap();
    assert!(long.width() > short.width() + 50.0, "{short:?} vs {long:?}");
    assert!(
        short.height() >= 36.0,
        "at least the theme's control height"
    );
    assert_eq!(short.height(), long.height());
}

#[test]
fn release_outside_does_not_click_but_coming_back_does() {
    let (mut h, ids) = buttons(vec![Button::new("Start")]);
    let r = h.ui().rect(ids[0]).unwrap();
    h.mouse_down(r.center());
    assert_eq!(h.ui().pressed(PointerId::MOUSE), Some(ids[0]));
    h.mouse_move(Vec2::new(r.center().x, r.max.y + 60.0));
    h.mouse_up(Vec2::new(r.center().x, r.max.y + 60.0));
    assert_eq!(clicks(&mut h), vec![], "released outside");

    // Off and back on while held still clicks (shaky lasers), once.
    h.mouse_down(r.center());
    h.mouse_move(Vec2::new(-40.0, -40.0));
    h.mouse_move(r.center() + Vec2::new(5.0, 2.0));
    h.mouse_up(r.center() + Vec2::new(5.0, 2.0));
    assert_eq!(clicks(&mut h), vec![(ids[0], Action::Clicked)]);
}

#[test]
fn press_elsewhere_and_release_over_button_does_not_click() {
    let (mut h, ids) = buttons(vec![Button::new("Start")]);
    let r = h.ui().rect(ids[0]).unwrap();
    h.mouse_down(Vec2::new(290.0, 230.0));
    h.mouse_up(r.center());
    assert_eq!(clicks(&mut h), vec![]);
}

#[test]
fn enter_and_space_activate_the_focused_button() {
    let (mut h, ids) = buttons(vec![Button::new("Start"), Button::new("Options")]);
    h.tab();
    h.tab();
    assert_eq!(h.focused(), Some(ids[1]));
    assert!(h.key(Key::Enter));
    assert!(h.key(Key::Space));
    assert_eq!(
        clicks(&mut h),
        vec![(ids[1], Action::Clicked), (ids[1], Action::Clicked)]
    );
}

#[test]
fn gamepad_navigation_and_confirm() {
    let (mut h, ids) = buttons(vec![Button::new("Start"), Button::new("Options")]);
    h.navigate(NavDirection::Down);
    assert_eq!(h.focused(), Some(ids[0]), "first focusable");
    h.navigate(NavDirection::Down);
    assert_eq!(h.focused(), Some(ids[1]));
    assert!(h.ui_mut().activate_focused());
    assert_eq!(clicks(&mut h), vec![(ids[1], Action::Clicked)]);
}

#[test]
fn pointer_press_focuses_and_shows_hover() {
    let (mut h, ids) = buttons(vec![Button::new("Start")]);
    h.hover_widget(PointerId::MOUSE, ids[0]).unwrap();
    assert_eq!(h.ui().hovered(PointerId::MOUSE), Some(ids[0]));
    h.click_widget(ids[0]).unwrap();
    assert_eq!(h.focused(), Some(ids[0]));
}

#[test]
fn disabled_button_gets_no_activation_from_any_input() {
    let (mut h, ids) = buttons(vec![
        Button::new("Start").enabled(false),
        Button::new("Quit"),
    ]);
    let b = ids[0];
    h.click_widget(b).unwrap();
    assert_eq!(h.ui().hovered(PointerId::MOUSE), None, "not hit");
    assert_eq!(h.focused(), None, "a press does not focus it");
    // Keyboard: Tab skips it; Enter and Space go nowhere near it.
    h.tab();
    assert_eq!(h.focused(), Some(ids[1]));
    h.shift_tab();
    assert_eq!(h.focused(), Some(ids[1]), "the only focusable one");
    h.ui_mut().set_focus(None).unwrap();
    h.key(Key::Enter);
    h.key(Key::Space);
    // Gamepad: navigation lands on the enabled one only, confirm clicks it.
    h.navigate(NavDirection::Down);
    h.navigate(NavDirection::Up);
    assert_eq!(h.focused(), Some(ids[1]));
    assert!(h.ui_mut().activate_focused());
    assert_eq!(clicks(&mut h), vec![(ids[1], Action::Clicked)]);
}

#[test]
fn disabling_from_the_app_stops_a_press_and_activation() {
    let (mut h, ids) = buttons(vec![Button::new("Start")]);
    let b = ids[0];
    // Focus it, press it, then the app disables it before the release.
    h.mouse_down(h.center_of(b).unwrap());
    assert_eq!(h.focused(), Some(b));
    h.ui_mut()
        .widget_mut(b)
        .unwrap()
        .downcast_mut::<Button>()
        .unwrap()
        .set_enabled(false);
    h.mouse_up(h.center_of(b).unwrap());
    h.key(Key::Enter);
    h.ui_mut().activate_focused();
    assert_eq!(clicks(&mut h), vec![]);
    assert!(!h.ui().widget::<Button>(b).unwrap().is_enabled());

    // Re-enabled by the app it works again; disabled through the tree it does not.
    h.ui_mut()
        .widget_mut(b)
        .unwrap()
        .downcast_mut::<Button>()
        .unwrap()
        .set_enabled(true);
    h.click_widget(b).unwrap();
    assert_eq!(clicks(&mut h), vec![(b, Action::Clicked)]);
    h.ui_mut().widget_mut(b).unwrap().set_enabled(false);
    h.update();
    h.click_widget(b).unwrap();
    h.ui_mut().activate_focused();
    assert_eq!(clicks(&mut h), vec![]);
}

/// Disabled and enabled again through the tree between press and
/// release: the press ended with the disabling, so the release is not a
/// click.
#[test]
fn a_press_interrupted_by_disabling_does_not_click() {
    let (mut h, ids) = buttons(vec![Button::new("Fire")]);
    let b = ids[0];
    let c = h.center_of(b).unwrap();
    h.mouse_down(c);
    h.ui_mut().widget_mut(b).unwrap().set_enabled(false);
    h.update();
    h.ui_mut().widget_mut(b).unwrap().set_enabled(true);
    h.update();
    assert_eq!(h.ui().pressed(PointerId::MOUSE), None);
    h.mouse_up(c);
    assert_eq!(clicks(&mut h), vec![]);
    // A fresh press clicks as usual.
    h.click_widget(b).unwrap();
    assert_eq!(clicks(&mut h), vec![(b, Action::Clicked)]);
}

#[test]
fn set_text_relayouts() {
    let (mut h, ids) = buttons(vec![Button::new("Go")]);
    let before = h.ui().rect(ids[0]).unwrap();
    h.ui_mut()
        .widget_mut(ids[0])
        .unwrap()
        .downcast_mut::<Button>()
        .unwrap()
        .set_text("Go to the hangar");
    h.update();
    let after = h.ui().rect(ids[0]).unwrap();
    assert!(after.width() > before.width() + 40.0);
    assert_eq!(
        h.ui().widget::<Button>(ids[0]).unwrap().text(),
        "Go to the hangar"
    );
}

#[test]
fn rounded_corners_are_not_hits() {
    let (h, ids) = buttons(vec![Button::new("Start")]);
    let r = h.ui().rect(ids[0]).unwrap();
    assert_eq!(h.ui().hit_test(r.min + Vec2::splat(0.5)), None);
    assert_eq!(h.ui().hit_test(r.center()), Some(ids[0]));
}

#[test]
fn accessibility_role() {
    use diegetic::Widget;
    assert_eq!(
        Button::new("x").accessibility_role(),
        diegetic::accesskit::Role::Button
    );
}
