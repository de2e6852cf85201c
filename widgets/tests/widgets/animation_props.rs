//! Partial repaint stays exact while animating: random scripts interleave
//! `advance(dt)` (odd values included) with input, edits and motion
//! switches over every animated standard widget. After every step the
//! incremental canvas equals a full repaint byte for byte, and every texel
//! that changed lies inside the damage the render returned.

#![allow(clippy::unwrap_used, reason = "tests fail loudly on purpose")]

use crate::common::Place;
use diegetic::glam::Vec2;
use diegetic::render::Canvas;
use diegetic::testing::Harness;
use diegetic::{Motion, PointerId, Rect, Size, WidgetId};
use diegetic_widgets::{Button, Column, Label, ProgressBar, ScrollView, TextInput};
use proptest::prelude::*;

#[derive(Clone, Debug)]
enum Op {
    Advance(f32),
    Hover(usize),
    Leave,
    Down,
    Up,
    Type(char),
    Caret,
    Tab,
    Unfocus,
    Progress(Option<f32>),
    ScrollTo(f32),
    Wheel(f32),
    Motion(bool),
}

fn dt() -> impl Strategy<Value = f32> {
    prop_oneof![
        8 => 0.0f32..0.7,
        1 => Just(f32::NAN),
        1 => Just(-0.5f32),
        1 => Just(f32::INFINITY),
        1 => Just(3.0f32),
    ]
}

fn op() -> impl Strategy<Value = Op> {
    prop_oneof![
        10 => dt().prop_map(Op::Advance),
        3 => (0usize..5).prop_map(Op::Hover),
        1 => Just(Op::Leave),
        1 => Just(Op::Down),
        1 => Just(Op::Up),
        2 => prop::sample::select(vec!['a', 'W', ' ', 'é']).prop_map(Op::Type),
        1 => Just(Op::Caret),
        2 => Just(Op::Tab),
        1 => Just(Op::Unfocus),
        1 => prop::option::of(0.0f32..1.0).prop_map(Op::Progress),
        1 => (-20.0f32..300.0).prop_map(Op::ScrollTo),
        1 => (-40.0f32..40.0).prop_map(Op::Wheel),
        1 => any::<bool>().prop_map(Op::Motion),
    ]
}

fn ui() -> Harness {
    let mut col = Column::new();
    for i in 0..16 {
        col = col.with_child(Label::new(format!("Line {i}")));
    }
    let mut h = Harness::new(
        Size::new(300.0, 170.0),
        Place::new()
            .at(
                Rect::new(8.0, 8.0, 200.0, 34.0),
                TextInput::with_text("edit me"),
            )
            .at(Rect::new(8.0, 50.0, 90.0, 34.0), Button::new("One"))
            // Overlaps the first button: a fade under a neighbour.
            .at(Rect::new(80.0, 60.0, 90.0, 34.0), Button::new("Two"))
            .at(
                Rect::new(8.0, 100.0, 190.0, 14.0),
                ProgressBar::indeterminate(),
            )
            .at(Rect::new(210.0, 8.0, 80.0, 150.0), ScrollView::new(col)),
    );
    h.ui_mut().set_motion(Motion::Animated);
    h
}

fn child(h: &Harness, i: usize) -> WidgetId {
    h.ui().children(h.root().unwrap())[i]
}

fn apply(h: &mut Harness, op: &Op, at: &mut Vec2) {
    match *op {
        Op::Advance(dt) => h.advance(dt),
        Op::Hover(i) => {
            *at = h.center_of(child(h, i)).unwrap();
            h.pointer_move(PointerId::MOUSE, *at);
        }
        Op::Leave => {
            h.pointer_leave(PointerId::MOUSE);
        }
        Op::Down => {
            h.pointer_down(PointerId::MOUSE, *at);
        }
        Op::Up => {
            h.pointer_up(PointerId::MOUSE, *at);
        }
        Op::Type(c) => {
            h.type_text(&c.to_string());
        }
        Op::Caret => {
            h.key(diegetic::Key::ArrowLeft);
        }
        Op::Tab => {
            h.tab();
        }
        Op::Unfocus => {
            let _ = h.ui_mut().set_focus(None);
        }
        Op::Progress(p) => {
            let id = child(h, 3);
            let mut w = h.ui_mut().widget_mut(id).unwrap();
            let bar = w.downcast_mut::<ProgressBar>().unwrap();
            match p {
                Some(p) => bar.set_progress(p),
                None => bar.set_indeterminate(),
            }
        }
        Op::ScrollTo(y) => {
            let id = child(h, 4);
            let mut w = h.ui_mut().widget_mut(id).unwrap();
            w.downcast_mut::<ScrollView>()
                .unwrap()
                .scroll_to(Vec2::new(0.0, y));
        }
        Op::Wheel(dy) => {
            let c = h.center_of(child(h, 4)).unwrap();
            h.scroll_at(c, Vec2::new(0.0, dy));
        }
        Op::Motion(on) => h.ui_mut().set_motion(if on {
            Motion::Animated
        } else {
            Motion::Instant
        }),
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn partial_repaint_is_exact_while_animating(
        ops in proptest::collection::vec(op(), 1..60),
    ) {
        let mut h = ui();
        h.render();
        let mut at = Vec2::ZERO;
        let mut full = Canvas::new(1, 1).unwrap();
        for (i, op) in ops.iter().enumerate() {
            apply(&mut h, op, &mut at);
            let before = h.canvas().pixels().to_vec();
            let damage = h.render();
            h.ui_mut().render_full_into(&mut full);
            prop_assert!(
                full.pixels() == h.canvas().pixels(),
                "step {} ({:?}): partial differs from full", i, op
            );
            let c = h.canvas();
            let w = c.width() as usize;
            for (k, (a, b)) in before.chunks(4).zip(c.pixels().chunks(4)).enumerate() {
                if a != b {
                    let (x, y) = ((k % w) as u32, (k / w) as u32);
                    prop_assert!(
                        damage.iter().any(|r| r.contains(x, y)),
                        "step {} ({:?}): texel {},{} changed outside the damage", i, op, x, y
                    );
                }
            }
        }
    }
}
