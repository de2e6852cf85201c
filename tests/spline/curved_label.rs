//! `CurvedLabel` (diegetic-widgets) end to end: it is hit only on its text
//! band along the path, a click there emits `Clicked`, it describes itself
//! to assistive technology, and every step repaints exactly like a full
//! repaint.

use crate::a11y_support;

use std::f32::consts::PI;

use a11y_support::Screen;
use accesskit::Role;
use diegetic::glam::Vec2;
use diegetic::render::{ArcPath, Canvas, PathTextOptions, StartOffset, TextAnchor};
use diegetic::testing::Harness;
use diegetic::{Action, PointerId, Rect, Size, Ui};
use diegetic_widgets::{Column, CurvedLabel};

const CENTER: Vec2 = Vec2::new(100.0, 100.0);
const R: f32 = 70.0;

/// "ENGINE" across the top of a dial of radius 70 (glyphs upright, outside).
fn dial_label() -> CurvedLabel {
    CurvedLabel::new("ENGINE POWER", ArcPath::new(CENTER, R, -PI, PI))
        .with_options(
            PathTextOptions::default()
                .with_anchor(TextAnchor::Middle)
                .with_start_offset(StartOffset::Fraction(0.5)),
        )
        .with_font_size(16.0)
        .with_size(Size::new(200.0, 120.0))
        .clickable()
}

fn assert_exact(h: &mut Harness, step: &str) {
    h.render();
    let mut full = Canvas::new(1, 1).expect("canvas");
    h.ui_mut().render_full_into(&mut full);
    assert!(
        h.canvas().pixels() == full.pixels(),
        "{step}: differs from a full repaint"
    );
}

#[test]
fn hits_follow_the_text_band_not_the_rect() {
    let mut h = Harness::new(Size::new(200.0, 120.0), dial_label());
    let id = h.root().expect("root");
    let layout = h
        .ui()
        .widget::<CurvedLabel>(id)
        .and_then(|c| c.path_layout())
        .expect("laid out")
        .clone();
    // On every glyph, just above the baseline: a hit.
    for g in layout.glyphs() {
        let p = g.position + g.up() * 5.0;
        assert_eq!(h.ui().hit_test(p), Some(id), "glyph at {:?}", g.position);
    }
    // The dial's centre, a point inside the arc below the band, a point far
    // outside it and the rect's corners beside the text: no hit.
    for p in [
        CENTER,
        CENTER - Vec2::new(0.0, R - 12.0),
        CENTER - Vec2::new(0.0, R + 28.0),
        Vec2::new(2.0, 2.0),
        Vec2::new(198.0, 2.0),
    ] {
        assert_eq!(h.ui().hit_test(p), None, "{p:?}");
    }
    // A click on the band clicks; one on the dial's centre does not.
    h.click_at(CENTER - Vec2::new(0.0, R + 6.0));
    assert_eq!(h.pop_action().map(|a| a.action), Some(Action::Clicked));
    h.click_at(CENTER);
    assert!(h.pop_action().is_none());
}

#[test]
fn not_clickable_by_default() {
    let label = CurvedLabel::new("quiet", ArcPath::new(CENTER, R, -PI, PI))
        .with_size(Size::new(200.0, 120.0));
    let h = Harness::new(Size::new(200.0, 120.0), label);
    assert_eq!(h.ui().hit_test(CENTER - Vec2::new(0.0, R + 5.0)), None);
}

#[test]
fn a_clickable_one_is_a_button_named_by_its_text() {
    let mut ui = Ui::new(Size::new(240.0, 300.0));
    let col = ui.set_root(Column::new());
    let id = ui.add_child(col, dial_label()).expect("live");
    let mut screen = Screen::new(&mut ui);
    {
        let n = screen.node(id).expect("node");
        assert_eq!(n.role(), Role::Button);
        assert_eq!(n.label().as_deref(), Some("ENGINE POWER"));
        assert_eq!(n.value(), None, "the name is read once, not twice");
        let b = n.data().bounds().expect("bounds");
        let r = ui.rect(id).expect("rect");
        assert_eq!(
            (b.x0, b.y0, b.x1, b.y1),
            (
                r.min.x as f64,
                r.min.y as f64,
                r.max.x as f64,
                r.max.y as f64
            )
        );
    }
    ui.widget_mut(id)
        .expect("live")
        .downcast_mut::<CurvedLabel>()
        .expect("a curved label")
        .set_text("RPM");
    ui.update();
    screen.sync(&mut ui);
    assert_eq!(
        screen.node(id).expect("node").label().as_deref(),
        Some("RPM")
    );
    screen.check(&mut ui);
}

#[test]
fn every_step_repaints_exactly() {
    let mut h = Harness::new(
        Size::new(240.0, 200.0),
        Column::new().with_child(dial_label()).with_child(
            CurvedLabel::new(
                "under the dial",
                ArcPath::new(Vec2::new(120.0, 0.0), 60.0, 0.3, 2.5),
            )
            .with_size(Size::new(240.0, 70.0)),
        ),
    );
    assert_exact(&mut h, "first frame");
    let id = h.ui().children(h.root().expect("root"))[0];
    let on_band = Vec2::new(100.0, 100.0 - R - 6.0);
    h.pointer_move(PointerId::MOUSE, on_band);
    assert_exact(&mut h, "hover");
    h.pointer_move(PointerId::MOUSE, Vec2::new(100.0, 100.0));
    assert_exact(&mut h, "unhover");
    h.tab();
    assert_exact(&mut h, "focus");
    h.ui_mut()
        .widget_mut(id)
        .expect("live")
        .downcast_mut::<CurvedLabel>()
        .expect("a curved label")
        .set_text("ENGINE POWER 110%");
    assert_exact(&mut h, "longer text");
    h.ui_mut().widget_mut(id).expect("live").set_enabled(false);
    assert_exact(&mut h, "disabled");
    let r = h.ui().rect(id).expect("rect");
    assert!(r.intersects(&Rect::new(0.0, 0.0, 200.0, 120.0)));
}

#[test]
fn a_clickable_caption_is_focusable_and_activates_with_the_keyboard() {
    let mut h = Harness::new(Size::new(200.0, 120.0), dial_label());
    let id = h.root().expect("root");
    h.tab();
    assert_eq!(h.focused(), Some(id));
    h.key(diegetic::Key::Enter);
    assert_eq!(h.pop_action().map(|a| a.action), Some(Action::Clicked));
    // Disabled: no hits, no focus, no clicks.
    h.ui_mut()
        .widget_mut(id)
        .expect("live")
        .downcast_mut::<CurvedLabel>()
        .expect("curved")
        .set_enabled(false);
    h.update();
    assert_eq!(h.ui().hit_test(CENTER - Vec2::new(0.0, R + 6.0)), None);
    h.click_at(CENTER - Vec2::new(0.0, R + 6.0));
    assert!(h.pop_action().is_none());
}

#[test]
fn a_plain_one_is_a_label_whose_text_is_its_value() {
    let mut ui = Ui::new(Size::new(240.0, 300.0));
    let col = ui.set_root(Column::new());
    let plain = CurvedLabel::new("ENGINE POWER", ArcPath::new(CENTER, R, -PI, PI))
        .with_size(Size::new(200.0, 120.0));
    let id = ui.add_child(col, plain).expect("live");
    let screen = Screen::new(&mut ui);
    let n = screen.node(id).expect("node");
    // The same convention as a straight `Label`: AccessKit reads a label's
    // text from its value.
    assert_eq!(n.role(), Role::Label);
    assert_eq!(n.value().as_deref(), Some("ENGINE POWER"));
    assert!(!n.data().supports_action(accesskit::Action::Focus));
}

#[test]
fn a_clickable_one_without_text_takes_no_focus() {
    let empty = CurvedLabel::new("", ArcPath::new(CENTER, R, -PI, PI))
        .with_size(Size::new(200.0, 120.0))
        .clickable();
    let mut h = Harness::new(Size::new(200.0, 120.0), empty);
    assert!(!h.ui_mut().focus_next(), "nothing to focus");
    assert!(!h.ui_mut().activate_focused());
    assert_eq!(h.pop_action(), None);
}
