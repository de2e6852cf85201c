//! Popups: outside presses, modal / ignore behaviour, opening from a handler,
//! placement at all four canvas edges.

#![allow(clippy::unwrap_used, reason = "tests fail loudly on purpose")]

use crate::common;

use common::{Ev, Probe, clicks_of, log, r, v};
use diegetic::input::place_popup;
use diegetic::testing::Harness;
use diegetic::{PointerEventKind, PopupClose, PopupOptions, Rect, Size, StatusChange};

const CANVAS: Size = Size::new(200.0, 100.0);

#[test]
fn placement_below_flipped_shifted_and_shrunk() {
    let s = Size::new(50.0, 30.0);
    // Room below: directly under the anchor, left edges aligned.
    assert_eq!(
        place_popup(Rect::new(20.0, 10.0, 40.0, 10.0), s, CANVAS),
        Rect::new(20.0, 20.0, 50.0, 30.0)
    );
    // Bottom edge: flipped above.
    assert_eq!(
        place_popup(Rect::new(20.0, 85.0, 40.0, 10.0), s, CANVAS),
        Rect::new(20.0, 55.0, 50.0, 30.0)
    );
    // Top edge: stays below.
    assert_eq!(
        place_popup(Rect::new(20.0, 0.0, 40.0, 5.0), s, CANVAS),
        Rect::new(20.0, 5.0, 50.0, 30.0)
    );
    // Right edge: shifted left to stay inside.
    assert_eq!(
        place_popup(Rect::new(180.0, 10.0, 20.0, 10.0), s, CANVAS),
        Rect::new(150.0, 20.0, 50.0, 30.0)
    );
    // Left edge (anchor partly outside): shifted right.
    assert_eq!(
        place_popup(Rect::new(-30.0, 10.0, 40.0, 10.0), s, CANVAS),
        Rect::new(0.0, 20.0, 50.0, 30.0)
    );
    // Bottom-right corner: flipped and shifted.
    assert_eq!(
        place_popup(Rect::new(190.0, 90.0, 10.0, 10.0), s, CANVAS),
        Rect::new(150.0, 60.0, 50.0, 30.0)
    );
    // Too tall for the canvas: limited to its height, and inside it.
    let tall = place_popup(
        Rect::new(20.0, 40.0, 40.0, 10.0),
        Size::new(50.0, 500.0),
        CANVAS,
    );
    assert_eq!(tall, Rect::new(20.0, 0.0, 50.0, 100.0));
    // Fits neither below nor above: shifted up to end at the bottom edge.
    let mid = place_popup(
        Rect::new(20.0, 40.0, 40.0, 10.0),
        Size::new(50.0, 60.0),
        CANVAS,
    );
    assert_eq!(mid, Rect::new(20.0, 40.0, 50.0, 60.0));
    // Too wide: limited to the canvas width.
    assert_eq!(
        place_popup(
            Rect::new(50.0, 0.0, 1.0, 1.0),
            Size::new(900.0, 10.0),
            CANVAS
        )
        .width(),
        200.0
    );
    // Garbage in, inside the canvas out.
    let g = place_popup(
        Rect::new(f32::NAN, 0.0, 1.0, 1.0),
        Size::new(f32::INFINITY, f32::NAN),
        CANVAS,
    );
    assert!(g.min.is_finite() && g.max.x <= 200.0 && g.max.y <= 100.0);
    assert_eq!(
        place_popup(Rect::new(5.0, 5.0, 1.0, 1.0), s, Size::ZERO).area(),
        0.0
    );
}

#[test]
fn a_tall_popup_gets_a_canvas_high_viewport_in_the_ui() {
    let mut h = Harness::new(CANVAS, Probe::new("root", 200.0, 100.0));
    let root = h
        .ui_mut()
        .open_popup(
            None,
            Probe::new("list", 60.0, 400.0),
            PopupOptions::anchored(Rect::new(10.0, 40.0, 30.0, 10.0)).matching_anchor_width(),
        )
        .unwrap();
    h.update();
    let info = h.ui().popups().next().unwrap();
    assert_eq!(info.rect, Rect::new(10.0, 0.0, 60.0, 100.0));
    assert_eq!(h.ui().rect(root), Some(info.rect));
    assert_eq!(info.layer, 1);
    // Matching the anchor width: a narrow list is widened to the anchor.
    let root2 = h
        .ui_mut()
        .open_popup(
            None,
            Probe::new("narrow", 5.0, 10.0),
            PopupOptions::anchored(Rect::new(100.0, 10.0, 40.0, 10.0)).matching_anchor_width(),
        )
        .unwrap();
    h.update();
    assert_eq!(h.ui().rect(root2).unwrap().width(), 40.0);
    assert_eq!(h.ui().layer(root2), Some(2));
}

/// A root with a button under where the popup will not be, and an opener that
/// opens a menu popup (with one item) from its click handler.
fn with_opener(close: PopupClose) -> (Harness, common::Log) {
    let lg = log();
    let root = Probe::new("root", 200.0, 100.0)
        .children(&[r(10.0, 10.0, 40.0, 20.0), r(100.0, 60.0, 40.0, 20.0)]);
    let mut h = Harness::new(CANVAS, root);
    let root = h.root().unwrap();
    let lg2 = lg.clone();
    let opener = Probe::button("opener", 40.0, 20.0)
        .logged(&lg)
        .hook(move |cx, ev| {
            if let Ev::Pointer(p) = ev
                && matches!(p.kind, PointerEventKind::Click(_))
                && cx.own_popups().is_empty()
            {
                let menu = Probe::new("menu", 60.0, 30.0).children(&[r(0.0, 0.0, 60.0, 15.0)]);
                let anchor = cx.rect();
                let root = cx.open_popup(menu, PopupOptions::anchored(anchor).with_close(close));
                let item = Probe::button("item", 60.0, 15.0).logged(&lg2);
                cx.widget_mut(root).unwrap().add_child(item);
                cx.set_active(true);
            }
            if let Ev::Status(StatusChange::PopupClosed(_)) = ev {
                cx.set_active(false);
            }
        });
    h.ui_mut().add_child(root, opener).unwrap();
    h.ui_mut()
        .add_child(root, Probe::button("under", 40.0, 20.0).logged(&lg))
        .unwrap();
    h.update();
    (h, lg)
}

#[test]
fn a_widget_opens_a_popup_from_its_handler_and_items_are_clickable() {
    let (mut h, lg) = with_opener(PopupClose::OnOutsidePress);
    h.click_at(v(20.0, 20.0));
    let info = h.ui().popups().next().expect("popup open");
    assert_eq!(
        info.rect,
        Rect::new(10.0, 30.0, 60.0, 30.0),
        "below the opener"
    );
    let opener = info.owner.unwrap();
    assert!(
        h.ui()
            .paint_order()
            .iter()
            .any(|i| i.id() == opener && i.active())
    );
    h.click_at(v(30.0, 35.0));
    assert_eq!(clicks_of(&lg, "item"), 1);
}

#[test]
fn an_outside_press_closes_the_popup_without_clicking_underneath() {
    let (mut h, lg) = with_opener(PopupClose::OnOutsidePress);
    h.click_at(v(20.0, 20.0));
    assert_eq!(h.ui().popups().count(), 1);
    h.take_actions();
    // "under" is at (100,60)-(140,80), outside the popup.
    assert!(h.click_at(v(110.0, 70.0)));
    assert_eq!(h.ui().popups().count(), 0);
    assert_eq!(clicks_of(&lg, "under"), 0, "the press was consumed");
    assert!(h.take_actions().is_empty());
    assert!(
        common::events_of(&lg, "opener")
            .iter()
            .any(|e| matches!(e, Ev::Status(StatusChange::PopupClosed(_))))
    );
    // Once closed, the same click goes through.
    h.click_at(v(110.0, 70.0));
    assert_eq!(clicks_of(&lg, "under"), 1);
    // Pressing the opener while open closes (and does not re-open) it.
    h.click_at(v(20.0, 20.0));
    assert_eq!(h.ui().popups().count(), 1);
    h.click_at(v(20.0, 20.0));
    assert_eq!(h.ui().popups().count(), 0);
}

#[test]
fn modal_popups_block_and_ignore_popups_let_presses_through() {
    let (mut h, lg) = with_opener(PopupClose::Modal);
    h.click_at(v(20.0, 20.0));
    h.click_at(v(110.0, 70.0));
    assert_eq!(h.ui().popups().count(), 1, "modal stays open");
    assert_eq!(clicks_of(&lg, "under"), 0);
    h.mouse_move(v(110.0, 70.0));
    assert_eq!(
        h.ui().hovered(diegetic::PointerId::MOUSE),
        None,
        "nothing below a modal is hovered"
    );

    let (mut h, lg) = with_opener(PopupClose::Ignore);
    h.click_at(v(20.0, 20.0));
    h.click_at(v(110.0, 70.0));
    assert_eq!(h.ui().popups().count(), 1, "ignore stays open");
    assert_eq!(clicks_of(&lg, "under"), 1, "and the press goes through");
}

#[test]
fn removing_the_owner_closes_its_popup() {
    let (mut h, _) = with_opener(PopupClose::OnOutsidePress);
    h.click_at(v(20.0, 20.0));
    let info = h.ui().popups().next().unwrap();
    h.mouse_move(v(30.0, 35.0));
    assert!(h.ui().hovered(diegetic::PointerId::MOUSE).is_some());
    h.ui_mut().remove(info.owner.unwrap()).unwrap();
    assert_eq!(h.ui().popups().count(), 0);
    assert!(!h.ui().contains(info.root));
    assert_eq!(h.ui().hovered(diegetic::PointerId::MOUSE), None);
    h.click_at(v(30.0, 35.0));
}
