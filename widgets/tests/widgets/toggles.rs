//! Checkbox and Toggle through the harness.

#![allow(clippy::unwrap_used, reason = "tests fail loudly on purpose")]

use diegetic::glam::Vec2;
use diegetic::testing::Harness;
use diegetic::{Action, Insets, Key, NavDirection, Size, Widget, WidgetId};
use diegetic_widgets::{Checkbox, Column, Toggle};

/// A harness around `col`; returns it and the column's children.
fn column(col: Column) -> (Harness, Vec<WidgetId>) {
    let h = Harness::new(
        Size::new(300.0, 200.0),
        col.gap(8.0).padding(Insets::uniform(8.0)),
    );
    let root = h.root().unwrap();
    let ids = h.ui().children(root).to_vec();
    (h, ids)
}

fn actions(h: &mut Harness) -> Vec<(WidgetId, Action)> {
    h.take_actions()
        .into_iter()
        .map(|a| (a.widget, a.action))
        .collect()
}

fn checked(h: &Harness, id: WidgetId) -> bool {
    h.ui()
        .widget::<Checkbox>(id)
        .map(|c| c.is_checked())
        .or_else(|| h.ui().widget::<Toggle>(id).map(|t| t.is_checked()))
        .unwrap()
}

fn pair() -> (Harness, WidgetId, WidgetId) {
    let (h, ids) = column(
        Column::new()
            .with_child(Checkbox::new("Subtitles"))
            .with_child(Toggle::new("Vibration")),
    );
    (h, ids[0], ids[1])
}

#[test]
fn clicking_flips_and_reports_the_new_state() {
    let (mut h, cb, tg) = pair();
    for id in [cb, tg] {
        assert!(!checked(&h, id));
        h.click_widget(id).unwrap();
        assert!(checked(&h, id));
        h.click_widget(id).unwrap();
        assert!(!checked(&h, id));
        assert_eq!(
            actions(&mut h),
            vec![(id, Action::Toggled(true)), (id, Action::Toggled(false))]
        );
    }
}

#[test]
fn clicking_the_label_part_counts() {
    let (mut h, cb, _) = pair();
    let r = h.ui().rect(cb).unwrap();
    h.click_at(Vec2::new(r.max.x - 6.0, r.center().y));
    assert_eq!(actions(&mut h), vec![(cb, Action::Toggled(true))]);
}

/// Hidden and shown again while pressed: the press ended with the hiding,
/// so the release flips nothing.
#[test]
fn a_press_interrupted_by_hiding_does_not_flip() {
    let (mut h, cb, tg) = pair();
    for id in [cb, tg] {
        let c = h.center_of(id).unwrap();
        h.mouse_down(c);
        h.ui_mut().widget_mut(id).unwrap().set_visible(false);
        h.update();
        h.ui_mut().widget_mut(id).unwrap().set_visible(true);
        h.update();
        h.mouse_up(c);
        assert!(!checked(&h, id));
    }
    assert_eq!(actions(&mut h), vec![]);
}

#[test]
fn release_outside_does_not_flip() {
    let (mut h, cb, tg) = pair();
    for id in [cb, tg] {
        let c = h.center_of(id).unwrap();
        h.mouse_down(c);
        h.mouse_up(Vec2::new(c.x, 195.0));
        assert!(!checked(&h, id));
    }
    assert_eq!(actions(&mut h), vec![]);
}

#[test]
fn space_enter_and_gamepad_flip_the_focused_one() {
    let (mut h, cb, tg) = pair();
    h.tab();
    assert_eq!(h.focused(), Some(cb));
    h.key(Key::Space);
    h.key(Key::Enter);
    h.navigate(NavDirection::Down);
    assert_eq!(h.focused(), Some(tg));
    h.ui_mut().activate_focused();
    assert_eq!(
        actions(&mut h),
        vec![
            (cb, Action::Toggled(true)),
            (cb, Action::Toggled(false)),
            (tg, Action::Toggled(true))
        ]
    );
}

#[test]
fn disabled_ones_get_no_activation_from_any_input() {
    let (mut h, ids) = column(
        Column::new()
            .with_child(Checkbox::new("Locked").enabled(false).checked(true))
            .with_child(Toggle::new("Locked too").enabled(false)),
    );
    let (cb, tg) = (ids[0], ids[1]);
    for id in [cb, tg] {
        h.click_widget(id).unwrap();
    }
    assert!(!h.tab(), "nothing to focus");
    assert!(!h.navigate(NavDirection::Down));
    h.key(Key::Space);
    h.key(Key::Enter);
    assert!(!h.ui_mut().activate_focused());
    assert_eq!(actions(&mut h), vec![]);
    assert!(checked(&h, cb) && !checked(&h, tg), "state unchanged");

    // Forcing focus onto it from the app is refused, since it does not accept focus.
    let _ = h.ui_mut().set_focus(Some(cb));
    h.key(Key::Space);
    h.ui_mut().activate_focused();
    assert_eq!(actions(&mut h), vec![]);
}

#[test]
fn set_checked_from_the_app_emits_nothing() {
    let (mut h, cb, _) = pair();
    h.ui_mut()
        .widget_mut(cb)
        .unwrap()
        .downcast_mut::<Checkbox>()
        .unwrap()
        .set_checked(true);
    h.update();
    assert!(checked(&h, cb));
    assert_eq!(actions(&mut h), vec![]);
}

#[test]
fn accessibility_roles() {
    assert_eq!(
        Checkbox::new("a").accessibility_role(),
        diegetic::accesskit::Role::CheckBox
    );
    assert_eq!(
        Toggle::new("a").accessibility_role(),
        diegetic::accesskit::Role::Switch
    );
}
