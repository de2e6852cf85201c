//! Paint iteration and damage as the render pass drives them.

use glam::Vec2;

use super::Ui;
use crate::geom::{Rect, Size};
use crate::input::{PointerButton, PointerId, PointerInput};
use crate::layout::BoxConstraints;
use crate::render::PixelRect;
use crate::tree::WidgetId;
use crate::widget::{LayoutCtx, PaintCtx, Widget};

type Seen = (WidgetId, Rect, bool, bool, bool);

thread_local! {
    static PAINTED: std::cell::RefCell<Vec<Seen>> = const { std::cell::RefCell::new(Vec::new()) };
}

struct Boxy {
    size: Size,
    kids: Vec<Rect>,
}

impl Widget for Boxy {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        for (i, c) in cx.children().into_iter().enumerate() {
            let r = self.kids.get(i).copied().unwrap_or(Rect::ZERO);
            cx.layout_child(c, BoxConstraints::tight(r.size()));
            cx.place_child(c, r.min);
        }
        bc.constrain(self.size)
    }
    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let seen = (
            cx.id(),
            cx.rect(),
            cx.is_hovered(),
            cx.is_pressed(),
            cx.is_focused(),
        );
        PAINTED.with(|p| p.borrow_mut().push(seen));
    }
    fn accepts_pointer(&self) -> bool {
        self.kids.is_empty()
    }
    fn accepts_focus(&self) -> bool {
        self.kids.is_empty()
    }
}

fn leaf(w: f32, h: f32) -> Boxy {
    Boxy {
        size: Size::new(w, h),
        kids: vec![],
    }
}

#[test]
fn paint_iteration_is_back_to_front_with_interaction_state() {
    let mut ui = Ui::new(Size::new(50.0, 50.0));
    let root = ui.set_root(Boxy {
        size: Size::new(50.0, 50.0),
        kids: vec![
            Rect::new(0.0, 0.0, 20.0, 20.0),
            Rect::new(10.0, 10.0, 20.0, 20.0),
        ],
    });
    let a = ui.add_child(root, leaf(20.0, 20.0)).unwrap_or(root);
    let b = ui.add_child(root, leaf(20.0, 20.0)).unwrap_or(root);
    ui.widget_mut(a).map(|mut h| h.set_z_index(1)).ok();
    ui.update();
    ui.pointer_event(PointerId::MOUSE, PointerInput::Move, Vec2::new(15.0, 15.0));
    ui.pointer_event(
        PointerId::MOUSE,
        PointerInput::Down(PointerButton::Primary),
        Vec2::new(15.0, 15.0),
    );
    PAINTED.with(|p| p.borrow_mut().clear());
    assert!(ui.needs_paint());
    let damage = ui.render().to_vec();
    assert_eq!(damage, vec![PixelRect::new(0, 0, 50, 50)], "first frame");
    let seen = PAINTED.with(|p| p.borrow_mut().split_off(0));
    // `a` has the higher z-index: painted last, hit first.
    assert_eq!(ui.hit_test(Vec2::new(15.0, 15.0)), Some(a));
    let ids: Vec<_> = seen.iter().map(|s| s.0).collect();
    assert_eq!(ids, vec![root, b, a]);
    assert_eq!(
        seen[2],
        (a, Rect::new(0.0, 0.0, 20.0, 20.0), true, true, true)
    );
    assert!(!ui.needs_paint());
    assert!(ui.render().is_empty(), "idle frame");
    assert!(
        PAINTED.with(|p| p.borrow().is_empty()),
        "nothing painted when idle"
    );
}

#[test]
fn moved_removed_and_closed_rects_are_damaged() {
    let mut ui = Ui::new(Size::new(50.0, 50.0));
    let root = ui.set_root(Boxy {
        size: Size::new(50.0, 50.0),
        kids: vec![Rect::new(0.0, 0.0, 10.0, 10.0)],
    });
    let a = ui.add_child(root, leaf(10.0, 10.0)).unwrap_or(root);
    ui.update();
    let _ = ui.drain_damage().count();
    if let Ok(mut h) = ui.widget_mut(root)
        && let Some(r) = h.downcast_mut::<Boxy>()
    {
        r.kids[0] = Rect::new(30.0, 30.0, 10.0, 10.0);
    }
    ui.update();
    let d: Vec<Rect> = ui.drain_damage().collect();
    assert!(d.contains(&Rect::new(0.0, 0.0, 10.0, 10.0)), "old rect");
    assert!(d.contains(&Rect::new(30.0, 30.0, 10.0, 10.0)), "new rect");
    ui.remove(a).ok();
    assert_eq!(
        ui.drain_damage().collect::<Vec<_>>(),
        vec![Rect::new(30.0, 30.0, 10.0, 10.0)]
    );
    let p = ui
        .open_popup(
            None,
            leaf(5.0, 5.0),
            crate::input::PopupOptions::anchored(Rect::new(1.0, 1.0, 2.0, 2.0)),
        )
        .unwrap_or(root);
    ui.update();
    assert!(
        ui.drain_damage()
            .any(|r| r == Rect::new(1.0, 3.0, 5.0, 5.0)),
        "opened"
    );
    ui.close_popup(p);
    assert!(
        ui.drain_damage()
            .any(|r| r == Rect::new(1.0, 3.0, 5.0, 5.0)),
        "closed"
    );
    // An idle update damages nothing.
    ui.update();
    assert_eq!(ui.drain_damage().count(), 0);
}
