//! Keyboard focus: Tab order, directional navigation, activation, key and
//! text bubbling, Escape.

#![allow(clippy::unwrap_used, reason = "tests fail loudly on purpose")]

use crate::common;

use common::{Ev, Probe, events_of, log, r};
use diegetic::testing::Harness;
use diegetic::{Action, Key, Modifiers, NavDirection, PopupOptions, Rect, Size, WidgetId};

/// A 3×2 grid of buttons 20×10 at x = 10, 40, 70 and y = 10, 40.
fn grid(log: &common::Log) -> (Harness, Vec<WidgetId>) {
    let mut rects = Vec::new();
    for y in [10.0, 40.0] {
        for x in [10.0, 40.0, 70.0] {
            rects.push(r(x, y, 20.0, 10.0));
        }
    }
    let mut h = Harness::new(
        Size::new(100.0, 60.0),
        Probe::new("root", 100.0, 60.0).children(&rects),
    );
    let root = h.root().unwrap();
    let names = ["b0", "b1", "b2", "b3", "b4", "b5"];
    let ids = names
        .iter()
        .map(|n| {
            h.ui_mut()
                .add_child(root, Probe::button(n, 20.0, 10.0).logged(log))
                .unwrap()
        })
        .collect();
    h.update();
    (h, ids)
}

#[test]
fn tab_order_skips_hidden_disabled_and_non_focusable() {
    let lg = log();
    let (mut h, b) = grid(&lg);
    h.ui_mut().widget_mut(b[1]).unwrap().set_visible(false);
    h.ui_mut().widget_mut(b[3]).unwrap().set_enabled(false);
    h.ui_mut()
        .widget_mut(b[4])
        .unwrap()
        .downcast_mut::<Probe>()
        .unwrap()
        .focus = false;
    let mut seen = Vec::new();
    for _ in 0..4 {
        assert!(h.tab());
        seen.push(h.focused().unwrap());
    }
    assert_eq!(seen, vec![b[0], b[2], b[5], b[0]], "wraps around");
    h.shift_tab();
    assert_eq!(h.focused(), Some(b[5]));
    h.shift_tab();
    assert_eq!(h.focused(), Some(b[2]));
    // Focus status changes were delivered.
    assert!(events_of(&lg, "b2").contains(&Ev::Status(diegetic::StatusChange::Focused(true))));
    assert!(events_of(&lg, "b2").contains(&Ev::Status(diegetic::StatusChange::Focused(false))));
}

#[test]
fn directional_navigation_goes_to_the_nearest_in_that_direction() {
    let lg = log();
    let (mut h, b) = grid(&lg);
    assert!(h.navigate(NavDirection::Right), "no focus: first focusable");
    assert_eq!(h.focused(), Some(b[0]));
    h.navigate(NavDirection::Right);
    assert_eq!(h.focused(), Some(b[1]));
    h.navigate(NavDirection::Down);
    assert_eq!(h.focused(), Some(b[4]));
    h.navigate(NavDirection::Right);
    assert_eq!(h.focused(), Some(b[5]));
    assert!(!h.navigate(NavDirection::Right), "nothing further right");
    assert_eq!(h.focused(), Some(b[5]));
    h.navigate(NavDirection::Up);
    assert_eq!(h.focused(), Some(b[2]));
    // Arrow keys do the same when the focused widget does not use them.
    h.key(Key::ArrowLeft);
    assert_eq!(h.focused(), Some(b[1]));
    // Disabled widgets are skipped: the nearest focusable beyond is chosen.
    h.ui_mut().widget_mut(b[0]).unwrap().set_enabled(false);
    h.key(Key::ArrowDown);
    assert_eq!(h.focused(), Some(b[4]));
    h.key(Key::ArrowLeft);
    assert_eq!(h.focused(), Some(b[3]));
    h.key(Key::ArrowUp);
    assert_eq!(
        h.focused(),
        Some(b[1]),
        "b0 is disabled; b1 is the nearest above"
    );
}

#[test]
fn enter_and_space_activate_the_focused_widget() {
    let lg = log();
    let (mut h, b) = grid(&lg);
    h.ui_mut().set_focus(Some(b[2])).unwrap();
    assert!(h.key(Key::Enter));
    assert!(h.key(Key::Space));
    assert!(
        !h.key_with(Key::Enter, Modifiers::CTRL),
        "Ctrl+Enter is not activation"
    );
    let acts = h.take_actions();
    assert_eq!(acts.len(), 2);
    assert!(
        acts.iter()
            .all(|a| a.widget == b[2] && a.action == Action::Clicked)
    );
    assert!(h.ui_mut().activate_focused());
    assert_eq!(h.take_actions().len(), 1);
    let root = h.root().unwrap();
    assert_eq!(
        h.ui_mut().set_focus(Some(root)),
        Err(diegetic::TreeError::NotFocusable(root))
    );
}

#[test]
fn keys_and_text_go_to_the_focused_widget_and_bubble() {
    let lg = log();
    let mut parent = Probe::new("parent", 100.0, 60.0)
        .children(&[r(10.0, 10.0, 20.0, 10.0)])
        .logged(&lg);
    parent.handle_keys = true;
    let mut h = Harness::new(Size::new(100.0, 60.0), parent);
    let root = h.root().unwrap();
    let field = h
        .ui_mut()
        .add_child(root, Probe::button("field", 20.0, 10.0).logged(&lg))
        .unwrap();
    h.update();
    assert!(!h.type_text("ignored: nothing focused"));
    h.click_widget(field).unwrap();
    assert_eq!(
        h.focused(),
        Some(field),
        "a press focuses the focusable target"
    );
    assert!(h.type_text("héllo"));
    assert!(h.key(Key::Character('a')));
    assert_eq!(
        events_of(&lg, "field")
            .iter()
            .filter(|e| matches!(e, Ev::Text(_) | Ev::Key(_)))
            .count(),
        3
    );
    assert!(
        events_of(&lg, "parent").contains(&Ev::Text("héllo".into())),
        "bubbled to the parent"
    );
    // A press on nothing focusable clears focus.
    h.click_at(diegetic::glam::Vec2::new(90.0, 50.0));
    assert_eq!(h.focused(), None);
}

#[test]
fn escape_closes_the_topmost_popup() {
    let lg = log();
    let (mut h, b) = grid(&lg);
    let anchor = h.ui().rect(b[0]).unwrap();
    let p1 = h
        .ui_mut()
        .open_popup(
            Some(b[0]),
            Probe::new("menu", 30.0, 20.0),
            PopupOptions::anchored(anchor),
        )
        .unwrap();
    let p2 = h
        .ui_mut()
        .open_popup(
            Some(b[0]),
            Probe::new("sub", 30.0, 20.0),
            PopupOptions::anchored(Rect::new(40.0, 10.0, 10.0, 10.0)),
        )
        .unwrap();
    h.update();
    assert_eq!(h.ui().popups().count(), 2);
    assert!(h.key(Key::Escape));
    assert!(!h.ui().contains(p2) && h.ui().contains(p1));
    assert!(h.key(Key::Escape));
    assert_eq!(h.ui().popups().count(), 0);
    assert!(!h.key(Key::Escape), "nothing left to close");
    let closed: Vec<_> = events_of(&lg, "b0")
        .into_iter()
        .filter(|e| matches!(e, Ev::Status(diegetic::StatusChange::PopupClosed(_))))
        .collect();
    assert_eq!(closed.len(), 2, "the owner is told");
}

#[test]
fn focus_is_scoped_to_an_open_popup_and_returns_to_the_owner() {
    let lg = log();
    let (mut h, b) = grid(&lg);
    h.ui_mut().set_focus(Some(b[0])).unwrap();
    let anchor = h.ui().rect(b[0]).unwrap();
    let menu = Probe::new("menu", 30.0, 30.0)
        .children(&[r(0.0, 0.0, 30.0, 10.0), r(0.0, 10.0, 30.0, 10.0)]);
    let root = h
        .ui_mut()
        .open_popup(Some(b[0]), menu, PopupOptions::anchored(anchor))
        .unwrap();
    let i0 = h
        .ui_mut()
        .add_child(root, Probe::button("i0", 30.0, 10.0))
        .unwrap();
    let i1 = h
        .ui_mut()
        .add_child(root, Probe::button("i1", 30.0, 10.0))
        .unwrap();
    h.update();
    h.tab();
    assert_eq!(h.focused(), Some(i0));
    h.tab();
    assert_eq!(h.focused(), Some(i1));
    h.tab();
    assert_eq!(h.focused(), Some(i0), "Tab cycles inside the popup");
    h.key(Key::Escape);
    assert_eq!(h.focused(), Some(b[0]), "focus returns to the opener");
}
