//! After every interaction step, the incrementally repainted canvas equals a
//! full repaint of the same state: the dropdown, text input and scroll view
//! request paint for everything they change (hover and keyboard highlight,
//! caret, selection, scrolling, popups opening and closing).

#![allow(clippy::unwrap_used, reason = "tests fail loudly on purpose")]

use crate::common;

use common::{ClickTarget, Place, Row};
use diegetic::glam::Vec2;
use diegetic::render::Canvas;
use diegetic::testing::Harness;
use diegetic::{Key, Modifiers, PointerId, Rect, Size};
use diegetic_widgets::{Column, CrossAxisAlignment, Dropdown, ScrollView, TextInput};

fn assert_exact(h: &mut Harness, step: &str) {
    h.render();
    let mut full = Canvas::new(1, 1).unwrap();
    h.ui_mut().render_full_into(&mut full);
    let diff = h
        .canvas()
        .pixels()
        .chunks_exact(4)
        .zip(full.pixels().chunks_exact(4))
        .filter(|(a, b)| a != b)
        .count();
    assert_eq!(diff, 0, "{step}: {diff} texels differ from a full repaint");
}

#[test]
fn every_step_repaints_exactly() {
    let mut col = Column::new().cross_alignment(CrossAxisAlignment::Stretch);
    for i in 0..30 {
        col = col.with_child(Row::new(i, 28.0).focusable());
    }
    let items: Vec<String> = (0..40).map(|i| format!("Mode {i}")).collect();
    let mut h = Harness::new(
        Size::new(420.0, 320.0),
        Place::new()
            .at(
                Rect::new(10.0, 10.0, 150.0, 36.0),
                Dropdown::new(items).with_selected(3),
            )
            .at(
                Rect::new(10.0, 60.0, 150.0, 36.0),
                TextInput::new().with_placeholder("Name"),
            )
            .at(Rect::new(180.0, 10.0, 230.0, 200.0), ScrollView::new(col))
            .at(Rect::new(10.0, 250.0, 80.0, 30.0), ClickTarget),
    );
    let kids = h.ui().children(h.root().unwrap()).to_vec();
    let (dd, ti, sv) = (kids[0], kids[1], kids[2]);
    assert_exact(&mut h, "first frame");
    h.click_widget(dd).unwrap();
    assert_exact(&mut h, "open");
    let list = h.ui().widget::<Dropdown>(dd).unwrap().list_items();
    for i in [3, 4, 5, 6] {
        h.hover_widget(PointerId::MOUSE, list[i]).unwrap();
        assert_exact(&mut h, "hover");
    }
    for k in [
        Key::ArrowDown,
        Key::End,
        Key::ArrowUp,
        Key::Home,
        Key::PageDown,
    ] {
        h.key(k);
        assert_exact(&mut h, &format!("{k:?}"));
    }
    let popup = h.ui().popups().last().unwrap().rect;
    h.scroll_at(popup.center(), Vec2::new(0.0, 50.0));
    assert_exact(&mut h, "list wheel");
    h.type_text("m");
    assert_exact(&mut h, "letter");
    h.key(Key::Enter);
    assert_exact(&mut h, "chosen");
    h.click_widget(ti).unwrap();
    assert_exact(&mut h, "focus text");
    h.type_text("Ripley, Ellen — 日本 🚀 and a long tail of text");
    assert_exact(&mut h, "typed");
    h.key_with(Key::ArrowLeft, Modifiers::CTRL);
    h.key_with(Key::Home, Modifiers::SHIFT);
    assert_exact(&mut h, "selection");
    let r = h.ui().rect(ti).unwrap();
    h.drag(
        PointerId::MOUSE,
        r.center(),
        Vec2::new(r.max.x + 40.0, r.center().y),
        5,
    );
    assert_exact(&mut h, "drag select");
    h.scroll_at(Vec2::new(300.0, 100.0), Vec2::new(0.0, 120.0));
    assert_exact(&mut h, "wheel");
    let thumb = h
        .ui()
        .widget::<ScrollView>(sv)
        .unwrap()
        .vertical_thumb()
        .unwrap();
    let c = h.ui().rect(thumb).unwrap().center();
    h.drag(PointerId::MOUSE, c, c + Vec2::new(0.0, 60.0), 4);
    assert_exact(&mut h, "thumb drag");
    for _ in 0..4 {
        h.tab();
        assert_exact(&mut h, "tab");
    }
    h.click_widget(dd).unwrap();
    h.click_at(Vec2::new(50.0, 300.0));
    assert_exact(&mut h, "outside press");
}
