//! Dropdown through the harness: real pointer and keyboard input, the popup
//! on the same `Ui`, edge placement, click-through safety, keyboard-only use,
//! long lists, disabled state, accessibility roles and a golden image.

#![allow(clippy::unwrap_used, reason = "tests fail loudly on purpose")]

use crate::common;

use common::{ClickTarget, Place, canvas_rect, check_golden, inside};
use diegetic::glam::Vec2;
use diegetic::testing::Harness;
use diegetic::{Action, Key, PopupInfo, Rect, Size, WidgetId, accesskit};
use diegetic_widgets::Dropdown;

const RES: [&str; 5] = ["640×480", "1280×720", "1920×1080", "2560×1440", "3840×2160"];

fn setup(canvas: Size, field: Rect, dd: Dropdown) -> (Harness, WidgetId) {
    let h = Harness::new(canvas, Place::new().at(field, dd));
    let id = h.ui().children(h.root().unwrap())[0];
    (h, id)
}

fn dd(h: &Harness, id: WidgetId) -> &Dropdown {
    h.ui().widget::<Dropdown>(id).unwrap()
}

fn popup(h: &Harness) -> Option<PopupInfo> {
    h.ui().popups().last()
}

#[test]
fn click_opens_list_below_and_choosing_emits_selected_from_the_dropdown() {
    let field = Rect::new(20.0, 20.0, 160.0, 36.0);
    let (mut h, id) = setup(
        Size::new(400.0, 400.0),
        field,
        Dropdown::new(RES).with_selected(1),
    );
    assert_eq!(dd(&h, id).selected_text(), Some("1280×720"));
    h.click_widget(id).unwrap();
    let p = popup(&h).expect("list opened");
    assert_eq!(p.owner, Some(id));
    assert_eq!(p.layer, 1, "a popup layer of the same Ui");
    assert_eq!(p.rect.min.y, field.max.y, "directly below the field");
    assert!(
        p.rect.width() >= field.width(),
        "at least as wide as the field"
    );
    assert_eq!(dd(&h, id).highlighted(), Some(1), "opens on the selection");
    let items = dd(&h, id).list_items();
    assert_eq!(items.len(), RES.len());
    h.click_widget(items[3]).unwrap();
    assert_eq!(
        h.take_actions()
            .iter()
            .map(|a| (a.widget, a.action.clone()))
            .collect::<Vec<_>>(),
        vec![(id, Action::Selected(3))]
    );
    assert!(popup(&h).is_none(), "choosing closes the list");
    assert_eq!(dd(&h, id).selected(), Some(3));
    assert_eq!(dd(&h, id).selected_text(), Some("2560×1440"));
    assert_eq!(h.focused(), Some(id), "focus returns to the field");
    // A second click on the field opens it again; a click on the field while
    // open closes it (an outside press) without choosing.
    h.click_widget(id).unwrap();
    assert!(popup(&h).is_some());
    h.click_widget(id).unwrap();
    assert!(popup(&h).is_none());
    assert!(h.take_actions().is_empty());
}

#[test]
fn list_stays_inside_the_canvas_near_every_edge() {
    let canvas = Size::new(360.0, 300.0);
    let many: Vec<String> = (0..12).map(|i| format!("Option number {i}")).collect();
    let cases = [
        ("top", Rect::new(100.0, 0.0, 120.0, 36.0)),
        ("bottom", Rect::new(100.0, 264.0, 120.0, 36.0)),
        ("left", Rect::new(0.0, 120.0, 80.0, 36.0)),
        ("right", Rect::new(300.0, 120.0, 60.0, 36.0)),
        ("bottom-right", Rect::new(310.0, 270.0, 50.0, 30.0)),
    ];
    for (name, field) in cases {
        let (mut h, id) = setup(
            canvas,
            field,
            Dropdown::new(many.clone()).with_max_visible(6),
        );
        h.click_widget(id).unwrap();
        let p = popup(&h).unwrap_or_else(|| panic!("{name}: opened"));
        let c = canvas_rect(&h);
        assert!(
            inside(p.rect, c),
            "{name}: popup {:?} inside canvas",
            p.rect
        );
        for item in dd(&h, id).list_items() {
            let visible = h
                .ui()
                .rect(item)
                .unwrap()
                .intersect(&h.ui().clip_rect(item).unwrap());
            assert!(
                visible.is_empty() || inside(visible, c),
                "{name}: item inside"
            );
        }
        assert!(
            !p.rect.intersects(&field),
            "{name}: the list does not cover the field"
        );
        match name {
            "top" => assert!(p.rect.min.y >= field.max.y, "top: below"),
            "bottom" => assert!(p.rect.max.y <= field.min.y, "bottom: flipped above"),
            "right" => assert!(p.rect.max.x <= canvas.width, "right: shifted left"),
            _ => {}
        }
    }
}

#[test]
fn item_over_a_button_gets_the_click_and_the_button_does_not() {
    let field = Rect::new(20.0, 20.0, 160.0, 36.0);
    // The button sits right where the list opens.
    let button = Rect::new(20.0, 60.0, 160.0, 60.0);
    let mut h = Harness::new(
        Size::new(300.0, 400.0),
        Place::new()
            .at(button, ClickTarget)
            .at(field, Dropdown::new(RES)),
    );
    let kids = h.ui().children(h.root().unwrap()).to_vec();
    let (btn, id) = (kids[0], kids[1]);
    h.click_widget(id).unwrap();
    let items = dd(&h, id).list_items();
    let over = items
        .iter()
        .position(|i| h.ui().rect(*i).unwrap().intersects(&button))
        .expect("an item overlaps the button");
    let at = h.center_of(items[over]).unwrap();
    assert!(button.contains(at));
    assert_eq!(
        h.ui().hit_test(at),
        Some(items[over]),
        "the popup is in front"
    );
    h.click_at(at);
    let actions = h.take_actions();
    assert_eq!(actions.len(), 1);
    assert_eq!(
        (actions[0].widget, &actions[0].action),
        (id, &Action::Selected(over))
    );
    assert!(
        !actions.iter().any(|a| a.widget == btn),
        "button not clicked"
    );
}

#[test]
fn outside_press_closes_without_clicking_through() {
    let field = Rect::new(20.0, 20.0, 160.0, 36.0);
    let button = Rect::new(200.0, 200.0, 80.0, 40.0);
    let mut h = Harness::new(
        Size::new(300.0, 400.0),
        Place::new()
            .at(button, ClickTarget)
            .at(field, Dropdown::new(RES).with_selected(0)),
    );
    let kids = h.ui().children(h.root().unwrap()).to_vec();
    let (btn, id) = (kids[0], kids[1]);
    h.click_widget(id).unwrap();
    assert!(popup(&h).is_some());
    assert!(!popup(&h).unwrap().rect.contains(button.center()));
    h.click_at(button.center());
    assert!(popup(&h).is_none(), "closed");
    assert!(h.take_actions().is_empty(), "neither Clicked nor Selected");
    assert!(!dd(&h, id).is_open());
    assert_eq!(dd(&h, id).selected(), Some(0));
    // The next click reaches the button normally.
    h.click_at(button.center());
    let a = h.take_actions();
    assert_eq!(a.len(), 1);
    assert_eq!((a[0].widget, &a[0].action), (btn, &Action::Clicked));
}

#[test]
fn keyboard_only_selection() {
    let field = Rect::new(20.0, 80.0, 160.0, 36.0);
    let mut h = Harness::new(
        Size::new(300.0, 400.0),
        Place::new()
            .at(Rect::new(20.0, 20.0, 80.0, 30.0), ClickTarget)
            .at(field, Dropdown::new(RES).with_selected(0)),
    );
    let id = h.ui().children(h.root().unwrap())[1];
    h.tab();
    h.tab();
    assert_eq!(h.focused(), Some(id), "Tab reaches the dropdown");
    for opener in [Key::Enter, Key::Space, Key::ArrowDown] {
        assert!(h.key(opener), "{opener:?} opens");
        assert!(dd(&h, id).is_open(), "{opener:?} opens");
        assert!(h.key(Key::Escape));
        assert!(!dd(&h, id).is_open(), "Escape closes");
        assert!(h.take_actions().is_empty(), "no choice made");
        assert_eq!(h.focused(), Some(id));
    }
    h.key(Key::Enter);
    h.key(Key::ArrowDown);
    h.key(Key::ArrowDown);
    h.key(Key::ArrowUp);
    h.key(Key::ArrowDown);
    assert_eq!(dd(&h, id).highlighted(), Some(2));
    h.key(Key::End);
    assert_eq!(dd(&h, id).highlighted(), Some(4));
    h.key(Key::ArrowDown);
    assert_eq!(dd(&h, id).highlighted(), Some(4), "stops at the end");
    h.key(Key::Home);
    h.key(Key::ArrowDown);
    h.key(Key::Enter);
    let a = h.take_actions();
    assert_eq!(a.len(), 1);
    assert_eq!((a[0].widget, &a[0].action), (id, &Action::Selected(1)));
    assert!(!dd(&h, id).is_open());
    assert_eq!(h.focused(), Some(id));
    // Tab while open closes the list and moves focus on.
    h.key(Key::Enter);
    h.tab();
    assert!(!dd(&h, id).is_open());
    assert_ne!(h.focused(), Some(id));
    // Gamepad navigation moving focus away closes the list too.
    h.ui_mut().set_focus(Some(id)).unwrap();
    h.key(Key::Enter);
    assert!(dd(&h, id).is_open());
    assert!(h.navigate(diegetic::NavDirection::Up));
    assert!(!dd(&h, id).is_open());
    assert!(h.take_actions().is_empty());
    // Gamepad "A" (activate) opens and chooses too.
    h.ui_mut().set_focus(Some(id)).unwrap();
    assert!(h.ui_mut().activate_focused());
    assert!(dd(&h, id).is_open());
    h.key(Key::ArrowDown);
    assert!(h.ui_mut().activate_focused());
    assert_eq!(h.pop_action().unwrap().action, Action::Selected(2));
}

#[test]
fn typing_a_letter_jumps_to_the_next_matching_item() {
    let items = ["Alpha", "beta", "Bravo", "Charlie", "Delta"];
    let (mut h, id) = setup(
        Size::new(300.0, 400.0),
        Rect::new(20.0, 20.0, 160.0, 36.0),
        Dropdown::new(items),
    );
    h.ui_mut().set_focus(Some(id)).unwrap();
    h.key(Key::Enter);
    assert_eq!(dd(&h, id).highlighted(), Some(0));
    h.type_text("b");
    assert_eq!(dd(&h, id).highlighted(), Some(1), "case-insensitive");
    h.type_text("B");
    assert_eq!(dd(&h, id).highlighted(), Some(2));
    h.type_text("b");
    assert_eq!(dd(&h, id).highlighted(), Some(1), "wraps around");
    h.type_text("z");
    assert_eq!(dd(&h, id).highlighted(), Some(1), "no match: stays");
    h.key(Key::Escape);
    // Closed: a letter selects directly.
    h.type_text("d");
    assert_eq!(h.pop_action().unwrap().action, Action::Selected(4));
    assert_eq!(dd(&h, id).selected_text(), Some("Delta"));
}

#[test]
fn hover_highlights_the_item_under_the_pointer() {
    let (mut h, id) = setup(
        Size::new(300.0, 400.0),
        Rect::new(20.0, 20.0, 160.0, 36.0),
        Dropdown::new(RES),
    );
    h.click_widget(id).unwrap();
    let items = dd(&h, id).list_items();
    h.hover_widget(diegetic::PointerId::MOUSE, items[3])
        .unwrap();
    assert_eq!(dd(&h, id).highlighted(), Some(3));
    h.hover_widget(diegetic::PointerId::MOUSE, items[2])
        .unwrap();
    assert_eq!(dd(&h, id).highlighted(), Some(2));
    assert_eq!(h.focused(), Some(id), "the press focused the field");
    h.key(Key::Enter);
    assert_eq!(h.take_actions().last().unwrap().action, Action::Selected(2));
}

#[test]
fn long_list_scrolls_and_keeps_the_highlight_visible() {
    let items: Vec<String> = (0..100).map(|i| format!("Item {i:03}")).collect();
    let (mut h, id) = setup(
        Size::new(300.0, 400.0),
        Rect::new(20.0, 20.0, 160.0, 36.0),
        Dropdown::new(items).with_selected(50),
    );
    h.ui_mut().set_focus(Some(id)).unwrap();
    h.key(Key::Enter);
    let p = popup(&h).unwrap();
    assert!(
        p.rect.height() < 100.0 * 36.0,
        "the list does not show everything"
    );
    let visible = |h: &Harness, i: usize| {
        let item = dd(h, id).list_items()[i];
        let r = h.ui().rect(item).unwrap();
        let pr = popup(h).unwrap().rect;
        inside(r, pr) && inside(r, h.ui().clip_rect(item).unwrap())
    };
    assert!(visible(&h, 50), "opens scrolled to the selection");
    assert!(!visible(&h, 0));
    h.key(Key::End);
    assert!(visible(&h, 99), "End");
    h.key(Key::Home);
    assert!(visible(&h, 0), "Home");
    for i in 1..=20 {
        h.key(Key::ArrowDown);
        assert!(visible(&h, i), "Down to {i}");
    }
    h.key(Key::PageDown);
    let hl = dd(&h, id).highlighted().unwrap();
    assert!(hl > 20 && visible(&h, hl), "PageDown");
    for _ in 0..5 {
        h.key(Key::ArrowUp);
        let hl = dd(&h, id).highlighted().unwrap();
        assert!(visible(&h, hl), "Up to {hl}");
    }
    // The wheel scrolls the list inside the popup, not the page.
    let before = h.ui().rect(dd(&h, id).list_items()[0]).unwrap();
    h.scroll_at(p.rect.center(), Vec2::new(0.0, 72.0));
    let after = h.ui().rect(dd(&h, id).list_items()[0]).unwrap();
    assert_eq!(after.min.y, before.min.y - 72.0);
    // Dragging the list scrolls it and chooses nothing.
    let c = p.rect.center();
    h.drag(diegetic::PointerId::MOUSE, c, c - Vec2::new(0.0, 80.0), 8);
    let dragged = h.ui().rect(dd(&h, id).list_items()[0]).unwrap();
    assert!(dragged.min.y < after.min.y - 40.0);
    assert!(h.take_actions().is_empty());
    assert!(dd(&h, id).is_open());
    assert_eq!(
        h.focused(),
        Some(id),
        "pressing in the list keeps focus on the field"
    );
    // The pointer highlighted the item it pressed; keys continue from there.
    let hl = dd(&h, id).highlighted().unwrap();
    h.key(Key::ArrowDown);
    assert!(visible(&h, hl + 1));
    h.key(Key::Enter);
    assert_eq!(h.pop_action().unwrap().action, Action::Selected(hl + 1));
}

#[test]
fn list_taller_than_the_canvas_is_limited_to_it_and_scrolls() {
    let items: Vec<String> = (0..40).map(|i| format!("Row {i}")).collect();
    let (mut h, id) = setup(
        Size::new(240.0, 200.0),
        Rect::new(10.0, 80.0, 120.0, 36.0),
        Dropdown::new(items).with_max_visible(100),
    );
    h.click_widget(id).unwrap();
    let p = popup(&h).unwrap();
    assert!(inside(p.rect, canvas_rect(&h)));
    assert!(p.rect.height() <= 200.0);
    h.ui_mut().set_focus(Some(id)).unwrap();
    h.key(Key::End);
    let last = *dd(&h, id).list_items().last().unwrap();
    assert!(inside(h.ui().rect(last).unwrap(), p.rect));
}

#[test]
fn disabled_dropdown_ignores_pointer_keyboard_and_gamepad() {
    let (mut h, id) = setup(
        Size::new(300.0, 300.0),
        Rect::new(20.0, 20.0, 160.0, 36.0),
        Dropdown::new(RES).with_selected(0),
    );
    h.ui_mut().widget_mut(id).unwrap().set_enabled(false);
    h.update();
    h.click_widget(id).unwrap();
    assert!(h.ui().popups().next().is_none(), "pointer");
    assert!(h.ui_mut().set_focus(Some(id)).is_err(), "not focusable");
    h.tab();
    assert_ne!(h.focused(), Some(id), "Tab skips it");
    for k in [Key::Enter, Key::Space, Key::ArrowDown] {
        h.key(k);
    }
    h.type_text("1");
    assert!(!h.ui_mut().activate_focused(), "gamepad");
    h.navigate(diegetic::NavDirection::Down);
    assert!(h.ui().popups().next().is_none());
    assert!(h.take_actions().is_empty());
    assert_eq!(dd(&h, id).selected(), Some(0));
    // Enabled again, it works.
    h.ui_mut().widget_mut(id).unwrap().set_enabled(true);
    h.click_widget(id).unwrap();
    assert!(dd(&h, id).is_open());
}

#[test]
fn accessibility_roles() {
    let (mut h, id) = setup(
        Size::new(300.0, 300.0),
        Rect::new(20.0, 20.0, 160.0, 36.0),
        Dropdown::new(RES).with_label("Resolution"),
    );
    assert_eq!(
        h.ui().widget_dyn(id).unwrap().accessibility_role(),
        accesskit::Role::ComboBox
    );
    h.click_widget(id).unwrap();
    let root = popup(&h).unwrap().root;
    assert_eq!(
        h.ui().widget_dyn(root).unwrap().accessibility_role(),
        accesskit::Role::ListBox
    );
    for item in dd(&h, id).list_items() {
        assert_eq!(
            h.ui().widget_dyn(item).unwrap().accessibility_role(),
            accesskit::Role::ListBoxOption
        );
    }
}

#[test]
fn the_highlighted_item_is_the_fields_active_descendant() {
    use diegetic::a11y::node_id;
    let (mut h, id) = setup(
        Size::new(300.0, 300.0),
        Rect::new(20.0, 20.0, 160.0, 36.0),
        Dropdown::new(RES).with_label("Resolution").with_selected(1),
    );
    // What the field's node says in an update, if the update has it.
    let field = |update: &accesskit::TreeUpdate| {
        update
            .nodes
            .iter()
            .find(|(n, _)| *n == node_id(id))
            .map(|(_, node)| node.active_descendant())
    };
    h.ui_mut().set_focus(Some(id)).unwrap();
    let _ = h.ui_mut().accessibility_full_update();
    h.key(Key::Enter);
    let items = dd(&h, id).list_items();
    let update = h.ui_mut().accessibility_update().unwrap();
    assert_eq!(
        field(&update),
        Some(Some(node_id(items[1]))),
        "opens on the selected item"
    );
    // Arrowing: focus stays on the field, each update names the new item.
    for (key, want) in [(Key::ArrowDown, 2), (Key::ArrowDown, 3), (Key::Home, 0)] {
        h.key(key);
        let update = h.ui_mut().accessibility_update().unwrap();
        assert_eq!(update.focus, node_id(id));
        assert_eq!(field(&update), Some(Some(node_id(items[want]))), "{key:?}");
    }
    h.key(Key::Escape);
    let update = h.ui_mut().accessibility_update().unwrap();
    assert_eq!(field(&update), Some(None), "closed: no active descendant");
}

#[test]
fn an_open_list_follows_its_field_when_the_enclosing_list_scrolls() {
    use diegetic_widgets::{Column, CrossAxisAlignment, Label, ScrollView};
    let mut col = Column::new()
        .gap(4.0)
        .cross_alignment(CrossAxisAlignment::Stretch)
        .with_child(Label::new("Video"))
        .with_child(Dropdown::new(RES));
    for i in 0..20 {
        col = col.with_child(Label::new(format!("Setting {i}")));
    }
    let mut h = Harness::new(Size::new(300.0, 300.0), ScrollView::new(col));
    h.render();
    let sv = h.root().unwrap();
    let content = h.ui().children(sv)[0];
    let id = h.ui().children(content)[1];
    h.click_widget(id).unwrap();
    assert!(dd(&h, id).is_open());
    let (field0, list0) = (h.ui().rect(id).unwrap(), popup(&h).unwrap().rect);
    // A wheel over the list, away from the popup: the view scrolls, the
    // popup goes with the field.
    assert!(h.scroll_at(Vec2::new(290.0, 290.0), Vec2::new(0.0, 30.0)));
    h.render();
    let (field1, list1) = (h.ui().rect(id).unwrap(), popup(&h).unwrap().rect);
    let moved = field1.min.y - field0.min.y;
    assert!(moved.abs() > 10.0, "the view scrolled ({moved})");
    assert_eq!(
        list1.min.y - list0.min.y,
        moved,
        "the list keeps to its field"
    );
    // The list is where it is drawn and hit: its first item is there.
    let first = dd(&h, id).list_items()[0];
    assert!(list1.contains(h.ui().rect(first).unwrap().center()));
    // Scrolled out of sight, the field takes its list with it.
    h.scroll_at(Vec2::new(290.0, 290.0), Vec2::new(0.0, 400.0));
    h.render();
    assert!(!dd(&h, id).is_open(), "closed with its field out of view");
    assert!(h.take_actions().is_empty(), "nothing chosen");
}

#[test]
fn golden_dropdown_closed_and_open_with_hover() {
    let mut h = Harness::new(
        Size::new(380.0, 300.0),
        Place::new()
            .at(
                Rect::new(16.0, 16.0, 165.0, 36.0),
                Dropdown::new(RES).with_selected(1),
            )
            .at(
                Rect::new(199.0, 16.0, 165.0, 36.0),
                Dropdown::new(RES).with_selected(2),
            )
            .at(
                Rect::new(16.0, 70.0, 165.0, 36.0),
                Dropdown::new(RES).with_placeholder("Resolution…"),
            )
            .at(
                Rect::new(16.0, 124.0, 165.0, 36.0),
                Dropdown::new(RES).with_selected(0),
            ),
    );
    let kids = h.ui().children(h.root().unwrap()).to_vec();
    // Focused closed field, a disabled one, and an open list with hover.
    h.ui_mut().widget_mut(kids[3]).unwrap().set_enabled(false);
    h.ui_mut().set_focus(Some(kids[0])).unwrap();
    check_golden("dropdown_closed", &mut h);
    h.click_widget(kids[1]).unwrap();
    let items = dd(&h, kids[1]).list_items();
    h.hover_widget(diegetic::PointerId::MOUSE, items[3])
        .unwrap();
    check_golden("dropdown_open", &mut h);
}

#[test]
fn disabling_the_dropdown_while_its_list_is_open_closes_the_list() {
    let (mut h, id) = setup(
        Size::new(300.0, 300.0),
        Rect::new(20.0, 20.0, 160.0, 36.0),
        Dropdown::new(RES).with_selected(0),
    );
    // Opened by assistive technology: the dropdown does not take focus, so
    // no focus loss closes the list when it is disabled.
    let expand = accesskit::ActionRequest {
        action: accesskit::Action::Expand,
        target_tree: h.ui().accessibility_tree_id(),
        target_node: diegetic::a11y::node_id(id),
        data: None,
    };
    assert!(h.ui_mut().accessibility_action(expand));
    let items = dd(&h, id).list_items();
    assert!(popup(&h).is_some(), "open");
    assert_ne!(h.focused(), Some(id));
    let item_center = h.center_of(items[2]).unwrap();
    h.ui_mut().widget_mut(id).unwrap().set_enabled(false);
    h.update();
    assert!(
        popup(&h).is_none(),
        "the list closed with its owner disabled"
    );
    h.click_at(item_center);
    assert!(
        h.take_actions().is_empty(),
        "no choice through a stale list"
    );
    assert_eq!(dd(&h, id).selected(), Some(0));
}
