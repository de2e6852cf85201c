//! ScrollView through the harness: wheel, content drag with a click-safe
//! threshold, scrollbar drag with capture, focus kept in view, clipping,
//! and a golden of a scrolled list.

#![allow(clippy::unwrap_used, reason = "tests fail loudly on purpose")]

use crate::common;

use common::{ClickTarget, Place, Row, check_golden, inside};
use diegetic::glam::Vec2;
use diegetic::testing::Harness;
use diegetic::{Action, PointerId, Rect, Size, WidgetId, accesskit};
use diegetic_widgets::{Button, Checkbox, Column, CrossAxisAlignment, ScrollView};

const VIEW: Rect = Rect {
    min: Vec2::new(20.0, 20.0),
    max: Vec2::new(260.0, 200.0),
};
const ROW_H: f32 = 30.0;

fn list(n: usize, focusable: bool) -> Column {
    let mut col = Column::new().cross_alignment(CrossAxisAlignment::Stretch);
    for i in 0..n {
        let r = Row::new(i, ROW_H);
        col = col.with_child(if focusable { r.focusable() } else { r });
    }
    col
}

fn setup(n: usize, focusable: bool) -> (Harness, WidgetId, Vec<WidgetId>) {
    let h = Harness::new(
        Size::new(300.0, 240.0),
        Place::new().at(VIEW, ScrollView::new(list(n, focusable))),
    );
    let sv = h.ui().children(h.root().unwrap())[0];
    let col = h.ui().children(sv)[0];
    let rows = h.ui().children(col).to_vec();
    (h, sv, rows)
}

fn offset(h: &Harness, sv: WidgetId) -> Vec2 {
    h.ui().scroll_offset(sv).unwrap()
}

#[test]
fn wheel_scrolls_and_clamps() {
    let (mut h, sv, rows) = setup(20, false);
    let max = h.ui().widget::<ScrollView>(sv).unwrap().max_offset();
    assert_eq!(max.y, 20.0 * ROW_H - VIEW.height());
    assert!(h.scroll_at(VIEW.center(), Vec2::new(0.0, 45.0)), "handled");
    assert_eq!(offset(&h, sv).y, 45.0);
    assert_eq!(h.ui().rect(rows[0]).unwrap().min.y, VIEW.min.y - 45.0);
    h.scroll_at(VIEW.center(), Vec2::new(0.0, 10_000.0));
    assert_eq!(offset(&h, sv).y, max.y);
    assert!(
        !h.scroll_at(VIEW.center(), Vec2::new(0.0, 10.0)),
        "at the end the wheel is left to outer scrollers"
    );
    h.scroll_at(VIEW.center(), Vec2::new(0.0, -10_000.0));
    assert_eq!(offset(&h, sv), Vec2::ZERO);
    // Hits follow the scroll and respect the clip.
    h.scroll_at(VIEW.center(), Vec2::new(0.0, 60.0));
    assert_eq!(
        h.ui().hit_test(Vec2::new(100.0, VIEW.min.y + 1.0)),
        Some(rows[2])
    );
    assert_ne!(
        h.ui().hit_test(Vec2::new(100.0, VIEW.min.y - 1.0)),
        Some(rows[1]),
        "clipped"
    );
}

#[test]
fn content_drag_scrolls_but_clicks_still_reach_children() {
    let (mut h, sv, rows) = setup(20, false);
    h.click_widget(rows[2]).unwrap();
    assert_eq!(h.pop_action().map(|a| a.action), Some(Action::Selected(2)));
    // A small wobble below the threshold is still a click.
    let c = h.center_of(rows[3]).unwrap();
    h.drag(PointerId::MOUSE, c, c + Vec2::new(0.0, -3.0), 3);
    assert_eq!(h.pop_action().map(|a| a.action), Some(Action::Selected(3)));
    assert_eq!(offset(&h, sv), Vec2::ZERO);
    // A real drag scrolls and clicks nothing.
    h.drag(PointerId::MOUSE, c, c - Vec2::new(0.0, 90.0), 15);
    let o = offset(&h, sv).y;
    assert!((70.0..=90.0).contains(&o), "followed the pointer: {o}");
    assert!(h.take_actions().is_empty());
}

#[test]
fn content_drag_works_even_when_the_child_handles_down() {
    let mut col = Column::new().cross_alignment(CrossAxisAlignment::Stretch);
    for i in 0..20 {
        col = col.with_child(Row::new(i, ROW_H).eating_down());
    }
    let mut h = Harness::new(
        Size::new(300.0, 240.0),
        Place::new().at(VIEW, ScrollView::new(col)),
    );
    let sv = h.ui().children(h.root().unwrap())[0];
    let rows = h.ui().children(h.ui().children(sv)[0]).to_vec();
    let c = h.center_of(rows[4]).unwrap();
    h.drag(PointerId::MOUSE, c, c - Vec2::new(0.0, 60.0), 10);
    assert!(offset(&h, sv).y > 40.0, "scrolled: {:?}", offset(&h, sv));
    assert!(h.take_actions().is_empty(), "the drag clicked nothing");
    h.click_widget(rows[6]).unwrap();
    assert_eq!(h.pop_action().map(|a| a.action), Some(Action::Selected(6)));
}

/// Buttons and checkboxes activate on a release inside them, however far
/// the pointer travelled (for jittery XR lasers). In a list, a drag that
/// scrolls the list must still activate nothing: once it passes the
/// threshold the view takes the press over and the child hears `Cancel`.
#[test]
fn content_drag_over_buttons_and_checkboxes_activates_none_of_them() {
    let mut col = Column::new().cross_alignment(CrossAxisAlignment::Stretch);
    for i in 0..12 {
        col = col
            .with_child(Button::new(format!("Button {i}")))
            .with_child(Checkbox::new(format!("Option {i}")));
    }
    let mut h = Harness::new(
        Size::new(300.0, 240.0),
        Place::new().at(VIEW, ScrollView::new(col)),
    );
    let sv = h.ui().children(h.root().unwrap())[0];
    let items = h.ui().children(h.ui().children(sv)[0]).to_vec();
    let hand = PointerId::RIGHT_HAND;
    for item in [items[2], items[3]] {
        h.scroll_at(VIEW.center(), Vec2::new(0.0, -10_000.0));
        let c = h.center_of(item).unwrap();
        h.pointer_down(hand, c);
        assert_eq!(h.ui().pressed(hand), Some(item));
        for k in 1..=10 {
            h.pointer_move(hand, c - Vec2::new(0.0, 8.0 * k as f32));
        }
        assert!(offset(&h, sv).y > 50.0, "scrolled");
        // The finger moved with the content: it is still over the item.
        let now = h.ui().hit_test(c - Vec2::new(0.0, 80.0));
        assert_eq!(now, Some(item), "released over the item it pressed");
        let ui = h.ui();
        let held = (ui.captured(hand), ui.pressed(hand), ui.hovered(hand));
        h.pointer_up(hand, c - Vec2::new(0.0, 80.0));
        assert!(h.take_actions().is_empty(), "the drag activated {item:?}");
        // The view took the press over; the item shows neither press nor hover.
        assert_eq!(held, (Some(sv), Some(sv), None));
        assert_eq!(h.ui().captured(hand), None);
    }
    assert!(!h.ui().widget::<Checkbox>(items[3]).unwrap().is_checked());
    // A tap without travel still activates, on the scrolled list.
    let tapped = h.ui().hit_test(VIEW.center()).unwrap();
    h.drag(hand, VIEW.center(), VIEW.center() + Vec2::new(0.0, -3.0), 2);
    let acts: Vec<_> = h.take_actions().into_iter().map(|a| a.widget).collect();
    assert_eq!(acts, vec![tapped]);
}

#[test]
fn scrollbar_thumb_drags_with_capture() {
    let (mut h, sv, _) = setup(40, false);
    let thumb = h
        .ui()
        .widget::<ScrollView>(sv)
        .unwrap()
        .vertical_thumb()
        .unwrap();
    let tr = h.ui().rect(thumb).unwrap();
    assert!(tr.height() > 0.0 && tr.max.x <= VIEW.max.x && tr.min.x > VIEW.max.x - 12.0);
    let max = h.ui().widget::<ScrollView>(sv).unwrap().max_offset().y;
    let c = tr.center();
    h.pointer_down(PointerId::MOUSE, c);
    h.pointer_move(PointerId::MOUSE, c + Vec2::new(0.0, 40.0));
    let o = offset(&h, sv).y;
    let track_room = VIEW.height() - 4.0 - tr.height();
    assert!(
        (o - 40.0 / track_room * max).abs() < 1.0,
        "proportional: {o}"
    );
    let tr2 = h.ui().rect(thumb).unwrap();
    assert!(
        (tr2.min.y - tr.min.y - 40.0).abs() < 1.0,
        "thumb follows: {tr2:?}"
    );
    // Far outside the canvas the capture keeps tracking: pinned at the end.
    h.pointer_move(PointerId::MOUSE, Vec2::new(900.0, 900.0));
    assert_eq!(offset(&h, sv).y, max);
    h.pointer_up(PointerId::MOUSE, Vec2::new(900.0, 900.0));
    assert!(h.take_actions().is_empty());
    // A press on the track above the thumb pages up.
    let tr3 = h.ui().rect(thumb).unwrap();
    h.click_at(Vec2::new(tr3.center().x, VIEW.min.y + 5.0));
    assert!(offset(&h, sv).y < max);
}

#[test]
fn focus_moving_by_tab_keeps_the_focused_child_visible() {
    let (mut h, sv, rows) = setup(25, true);
    for (i, row) in rows.iter().enumerate() {
        h.tab();
        assert_eq!(h.focused(), Some(*row));
        let r = h.ui().rect(*row).unwrap();
        assert!(inside(r, VIEW), "row {i} {r:?} visible");
    }
    h.tab(); // wraps to the first
    assert_eq!(h.focused(), Some(rows[0]));
    assert!(inside(h.ui().rect(rows[0]).unwrap(), VIEW));
    assert_eq!(offset(&h, sv), Vec2::ZERO);
    h.shift_tab();
    assert!(inside(h.ui().rect(rows[24]).unwrap(), VIEW));
}

#[test]
fn short_content_does_not_scroll_or_show_a_bar() {
    let (mut h, sv, rows) = setup(3, false);
    h.scroll_at(VIEW.center(), Vec2::new(0.0, 50.0));
    assert_eq!(offset(&h, sv), Vec2::ZERO);
    let thumb = h
        .ui()
        .widget::<ScrollView>(sv)
        .unwrap()
        .vertical_thumb()
        .unwrap();
    assert!(h.ui().rect(thumb).unwrap().is_empty());
    assert_eq!(
        h.ui().rect(rows[0]).unwrap().width(),
        VIEW.width(),
        "no gutter"
    );
}

#[test]
fn horizontal_scrolling() {
    let mut h = Harness::new(
        Size::new(300.0, 240.0),
        Place::new().at(
            VIEW,
            ScrollView::new(diegetic_widgets::SizedBox::new(900.0, 400.0).with_child(ClickTarget))
                .with_axes(diegetic_widgets::ScrollAxes::Both),
        ),
    );
    let sv = h.ui().children(h.root().unwrap())[0];
    h.scroll_at(VIEW.center(), Vec2::new(120.0, 30.0));
    assert_eq!(offset(&h, sv), Vec2::new(120.0, 30.0));
    let v = h.ui().widget::<ScrollView>(sv).unwrap();
    assert!(v.horizontal_thumb().is_some());
    assert_eq!(
        v.max_offset(),
        Vec2::new(
            900.0 - (VIEW.width() - 10.0),
            400.0 - (VIEW.height() - 10.0)
        )
    );
    assert_eq!(
        h.ui().widget_dyn(sv).unwrap().accessibility_role(),
        accesskit::Role::ScrollView
    );
}

#[test]
fn golden_scrolled_list_with_scrollbar() {
    let (mut h, sv, rows) = setup(30, true);
    // Focus a row, then scroll by wheel with the pointer resting on a row.
    h.tab();
    h.tab();
    h.scroll_at(VIEW.center(), Vec2::new(0.0, 215.0));
    assert_eq!(offset(&h, sv).y, 215.0);
    let c = h.center_of(rows[10]).unwrap();
    h.mouse_move(c);
    check_golden("scroll_view", &mut h);
}
