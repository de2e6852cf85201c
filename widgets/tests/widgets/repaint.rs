//! Partial repaint stays exact with the widget-a controls: after every input
//! step the incrementally repainted canvas equals a full repaint, and an idle
//! frame repaints nothing.

#![allow(clippy::unwrap_used, reason = "tests fail loudly on purpose")]

use diegetic::glam::Vec2;
use diegetic::testing::Harness;
use diegetic::{Canvas, Color, Insets, Key, PointerId, Size, WidgetId};
use diegetic_widgets::{Button, Checkbox, Column, Label, ProgressBar, Row, Slider, Theme, Toggle};

fn assert_exact(h: &mut Harness, step: &str) {
    h.render();
    let mut full = Canvas::new(1, 1).unwrap();
    h.ui_mut().render_full_into(&mut full);
    let same = full.pixels() == h.canvas().pixels();
    assert!(
        same,
        "partial repaint differs from a full repaint after: {step}"
    );
    assert!(h.render().is_empty(), "idle frame after {step} repainted");
}

#[test]
fn every_interaction_repaints_exactly() {
    let mut h = Harness::new(
        Size::new(320.0, 360.0),
        Column::new()
            .gap(6.0)
            .padding(Insets::uniform(10.0))
            .with_child(Label::new("Settings").with_size(26.0))
            .with_child(
                Row::new()
                    .gap(6.0)
                    .with_child(Button::new("Apply"))
                    .with_child(Button::new("Cancel")),
            )
            .with_child(Checkbox::new("Subtitles"))
            .with_child(Toggle::new("Vibration"))
            .with_child(Slider::new(0.0..=1.0).with_step(0.05))
            .with_child(
                ProgressBar::new(0.3).caption(diegetic_widgets::ProgressCaption::Percentage),
            ),
    );
    h.ui_mut().set_background(Theme::dark().background);
    let ids: Vec<WidgetId> = h.ui().children(h.root().unwrap()).to_vec();
    let (row, cb, tg, slider, bar) = (ids[1], ids[2], ids[3], ids[4], ids[5]);
    let apply = h.ui().children(row)[0];
    assert_exact(&mut h, "first frame");

    h.hover_widget(PointerId::MOUSE, apply).unwrap();
    assert_exact(&mut h, "hover");
    h.mouse_down(h.center_of(apply).unwrap());
    assert_exact(&mut h, "press");
    h.mouse_up(h.center_of(apply).unwrap());
    assert_exact(&mut h, "release");
    h.tab();
    assert_exact(&mut h, "tab");
    h.click_widget(cb).unwrap();
    assert_exact(&mut h, "checkbox click");
    h.ui_mut().set_focus(Some(tg)).unwrap();
    h.key(Key::Space);
    assert_exact(&mut h, "toggle by key");
    let r = h.ui().rect(slider).unwrap();
    h.pointer_down(
        PointerId::LEFT_HAND,
        Vec2::new(r.min.x + 40.0, r.center().y),
    );
    assert_exact(&mut h, "slider press");
    for x in [80.0, 200.0, -50.0, 500.0, 150.0] {
        h.pointer_move(PointerId::LEFT_HAND, Vec2::new(x, r.center().y + 70.0));
        assert_exact(&mut h, "slider drag");
    }
    h.pointer_up(PointerId::LEFT_HAND, Vec2::new(150.0, 0.0));
    assert_exact(&mut h, "slider release");
    h.key(Key::ArrowRight);
    assert_exact(&mut h, "slider key");
    h.ui_mut()
        .widget_mut(bar)
        .unwrap()
        .downcast_mut::<ProgressBar>()
        .unwrap()
        .set_progress(0.85);
    assert_exact(&mut h, "progress from the app");
    h.ui_mut()
        .widget_mut(apply)
        .unwrap()
        .downcast_mut::<Button>()
        .unwrap()
        .set_enabled(false);
    assert_exact(&mut h, "button disabled from the app");
    h.ui_mut().widget_mut(row).unwrap().set_enabled(false);
    assert_exact(&mut h, "row disabled through the tree");
    h.ui_mut().set_background(Color::BLACK);
    assert_exact(&mut h, "background");
}
