//! Time as a pass through the standard widgets, on a scripted clock: the
//! caret blinks with caret-sized damage and stops (for free) when focus
//! goes, Button fades to exactly the instant look, an indeterminate bar
//! sweeps, `scroll_to` glides, and the same `dt` script gives the same pixels
//! with partial repaint equal to a full one at every step.

#![allow(clippy::unwrap_used, reason = "tests fail loudly on purpose")]

use crate::alloc_counter::allocations;
use crate::common::Place;
use diegetic::glam::Vec2;
use diegetic::render::{Canvas, PixelRect};
use diegetic::testing::Harness;
use diegetic::{Motion, PointerId, Rect, Size, WidgetId};
use diegetic_widgets::controls::FADE_SECONDS;
use diegetic_widgets::text_input::CARET_BLINK;
use diegetic_widgets::{Button, Column, Label, ProgressBar, ScrollView, TextInput};

const FIELD: Rect = Rect {
    min: Vec2::new(10.0, 10.0),
    max: Vec2::new(250.0, 46.0),
};

/// Renders and checks the incremental canvas against a full repaint.
fn render_exact(h: &mut Harness, step: &str) -> Vec<PixelRect> {
    let damage = h.render();
    let mut full = Canvas::new(1, 1).unwrap();
    h.ui_mut().render_full_into(&mut full);
    assert!(
        full.pixels() == h.canvas().pixels(),
        "partial repaint differs from a full repaint after {step}"
    );
    damage
}

fn child(h: &Harness, i: usize) -> WidgetId {
    h.ui().children(h.root().unwrap())[i]
}

/// A focused text field with text, motion on.
fn focused_field() -> (Harness, WidgetId) {
    let mut h = Harness::new(
        Size::new(260.0, 60.0),
        Place::new().at(FIELD, TextInput::with_text("blink")),
    );
    h.ui_mut().set_motion(Motion::Animated);
    let id = child(&h, 0);
    h.click_widget(id).unwrap();
    render_exact(&mut h, "focus");
    (h, id)
}

fn caret_damage(h: &Harness, id: WidgetId) -> Vec<PixelRect> {
    let field = h.ui().rect(id).unwrap();
    let caret = h
        .ui()
        .widget::<TextInput>(id)
        .unwrap()
        .caret_paint_rect(field);
    let c = h.canvas();
    vec![PixelRect::from_rect_clamped(caret, c.width(), c.height())]
}

fn caret_shown(h: &Harness, id: WidgetId) -> bool {
    h.ui().widget::<TextInput>(id).unwrap().caret_shown()
}

#[test]
fn caret_blink_repaints_only_the_caret_frame_after_frame() {
    let (mut h, id) = focused_field();
    assert!(h.ui().is_animating(), "a focused caret blinks");
    let expected = caret_damage(&h, id);
    let field = h.ui().rect(id).unwrap();
    let c = h.canvas();
    let whole_field = PixelRect::from_rect_clamped(field, c.width(), c.height());
    assert!(expected[0].area() * 10 < whole_field.area());
    for i in 0..8 {
        let shown = caret_shown(&h, id);
        h.advance(CARET_BLINK);
        assert_ne!(caret_shown(&h, id), shown, "blink {i} toggles");
        let damage = render_exact(&mut h, "a blink");
        assert_eq!(
            damage, expected,
            "blink {i}: the caret's rect, not the field's"
        );
        assert!(h.ui().is_animating());
    }
    // At 60 Hz most frames change nothing; the toggle frame damages the caret.
    assert!(caret_shown(&h, id));
    let mut toggles = 0;
    for _ in 0..64 {
        h.advance(1.0 / 60.0);
        let damage = render_exact(&mut h, "a 60 Hz frame");
        if damage.is_empty() {
            continue;
        }
        assert_eq!(damage, expected);
        toggles += 1;
    }
    assert_eq!(toggles, 2, "64 frames of 1/60 s cross two half-periods");
}

#[test]
fn typing_shows_the_caret_again_and_restarts_the_cycle() {
    let (mut h, id) = focused_field();
    h.advance(CARET_BLINK + 0.01);
    assert!(!caret_shown(&h, id));
    h.type_text("!");
    assert!(caret_shown(&h, id), "typing shows the caret");
    render_exact(&mut h, "typing");
    h.advance(CARET_BLINK - 0.05);
    assert!(caret_shown(&h, id), "the cycle restarted at the keystroke");
    h.key(diegetic::Key::ArrowLeft);
    h.advance(CARET_BLINK - 0.05);
    assert!(caret_shown(&h, id), "moving the caret restarts it too");
    h.advance(0.1);
    assert!(!caret_shown(&h, id));
}

#[test]
fn unfocused_field_stops_animating_and_its_idle_frames_are_free() {
    let (mut h, id) = focused_field();
    // Leave the caret hidden, then take focus away.
    h.advance(CARET_BLINK);
    render_exact(&mut h, "hidden caret");
    h.ui_mut().set_focus(None).unwrap();
    assert!(!h.ui().is_animating(), "no focus, no blink: at once");
    render_exact(&mut h, "unfocus");
    assert!(
        caret_shown(&h, id),
        "the steady caret is back for next time"
    );
    // Warm frame, then measured frames: nothing walks, paints or allocates.
    h.ui_mut().advance(0.016);
    assert!(h.ui_mut().render().is_empty());
    let before = h.canvas().pixels().to_vec();
    let a0 = allocations();
    for _ in 0..100 {
        h.ui_mut().advance(0.016);
        assert!(
            h.ui_mut().render().is_empty(),
            "an idle frame has no damage"
        );
    }
    assert_eq!(allocations() - a0, 0, "idle animated frames allocated");
    assert!(h.canvas().pixels() == &before[..]);
}

#[test]
fn without_motion_nothing_animates_and_the_caret_stays() {
    let mut h = Harness::new(
        Size::new(260.0, 60.0),
        Place::new().at(FIELD, TextInput::with_text("steady")),
    );
    let id = child(&h, 0);
    h.click_widget(id).unwrap();
    h.render();
    assert_eq!(h.ui().motion(), Motion::Instant, "the default");
    assert!(!h.ui().is_animating());
    h.advance(CARET_BLINK);
    assert!(h.render().is_empty());
    assert!(caret_shown(&h, id));
    // Turning motion on starts the focused caret; off again settles it.
    h.ui_mut().set_motion(Motion::Animated);
    assert!(h.ui().is_animating());
    h.advance(CARET_BLINK);
    assert!(!caret_shown(&h, id));
    render_exact(&mut h, "blink after motion on");
    h.ui_mut().set_motion(Motion::Instant);
    assert!(!h.ui().is_animating());
    assert!(caret_shown(&h, id));
    render_exact(&mut h, "motion off");
}

fn button_ui(motion: Motion) -> (Harness, WidgetId) {
    let mut h = Harness::new(
        Size::new(200.0, 80.0),
        Place::new().at(Rect::new(20.0, 20.0, 120.0, 40.0), Button::new("Fade")),
    );
    h.ui_mut().set_motion(motion);
    h.render();
    let id = child(&h, 0);
    (h, id)
}

fn fading(h: &Harness, id: WidgetId) -> bool {
    h.ui().widget::<Button>(id).unwrap().is_fading()
}

#[test]
fn hover_and_press_fades_settle_on_exactly_the_instant_look_then_stop() {
    let (mut instant, b) = button_ui(Motion::Instant);
    let (mut h, _) = button_ui(Motion::Animated);
    let at = h.center_of(b).unwrap() + Vec2::new(-40.0, -10.0);
    let probe = |h: &Harness| h.canvas().pixel(at.x as u32, at.y as u32).unwrap();
    let rest_px = probe(&h);

    instant.pointer_move(PointerId::MOUSE, h.center_of(b).unwrap());
    instant.render();
    let hover_px = probe(&instant);
    assert_ne!(hover_px, rest_px, "hover changes the body colour");

    h.pointer_move(PointerId::MOUSE, h.center_of(b).unwrap());
    assert!(h.ui().is_animating() && fading(&h, b));
    render_exact(&mut h, "hover start");
    assert_eq!(probe(&h), rest_px, "the fade starts from the old colour");
    h.advance(FADE_SECONDS / 2.0);
    render_exact(&mut h, "mid fade");
    let mid = probe(&h);
    assert!(
        mid != rest_px && mid != hover_px,
        "half-way is in between: {mid:?}"
    );
    h.advance(FADE_SECONDS / 2.0);
    assert!(!fading(&h, b), "done after FADE_SECONDS");
    render_exact(&mut h, "settled");
    assert!(
        h.canvas().pixels() == instant.canvas().pixels(),
        "settled = instant"
    );
    assert!(!h.ui().is_animating(), "a settled fade stops animating");
    h.advance(0.1);
    assert!(h.render().is_empty());

    // Press, release and leave fade too, and settle like the instant UI.
    for step in ["down", "up", "leave"] {
        let c = h.center_of(b).unwrap();
        for ui in [&mut h, &mut instant] {
            match step {
                "down" => ui.pointer_down(PointerId::MOUSE, c),
                "up" => ui.pointer_up(PointerId::MOUSE, c),
                _ => ui.pointer_leave(PointerId::MOUSE),
            };
        }
        instant.render();
        assert!(h.ui().is_animating(), "{step} fades");
        for _ in 0..10 {
            h.advance(FADE_SECONDS / 8.0);
            render_exact(&mut h, step);
        }
        assert!(!h.ui().is_animating(), "{step} settled");
        assert!(h.canvas().pixels() == instant.canvas().pixels(), "{step}");
    }
    assert_eq!(probe(&h), rest_px, "back to the rest colour");
}

#[test]
fn indeterminate_progress_sweeps_with_exact_partial_repaint() {
    let mut h = Harness::new(
        Size::new(240.0, 40.0),
        Place::new().at(
            Rect::new(10.0, 10.0, 200.0, 20.0),
            ProgressBar::indeterminate(),
        ),
    );
    let id = child(&h, 0);
    let still = render_exact(&mut h, "still");
    assert!(!still.is_empty());
    assert!(!h.ui().is_animating(), "no motion: a still segment");
    h.ui_mut().set_motion(Motion::Animated);
    assert!(h.ui().is_animating());
    let mut frames = Vec::new();
    for _ in 0..24 {
        h.advance(1.0 / 15.0);
        let damage = render_exact(&mut h, "sweep");
        assert!(!damage.is_empty(), "the segment moves every frame");
        frames.push(h.canvas().pixels().to_vec());
        assert!(h.ui().is_animating());
    }
    frames.dedup();
    assert!(frames.len() > 20, "distinct frames: {}", frames.len());
    // A known amount stops the sweep after one more frame.
    h.ui_mut()
        .widget_mut(id)
        .unwrap()
        .downcast_mut::<ProgressBar>()
        .unwrap()
        .set_progress(0.5);
    render_exact(&mut h, "determinate");
    h.advance(0.1);
    assert!(!h.ui().is_animating());
    assert!(h.render().is_empty());
}

fn scroll_ui(motion: Motion) -> (Harness, WidgetId) {
    let mut col = Column::new();
    for i in 0..30 {
        col = col.with_child(Label::new(format!("Row {i}")));
    }
    let mut h = Harness::new(
        Size::new(200.0, 120.0),
        Place::new().at(Rect::new(0.0, 0.0, 200.0, 120.0), ScrollView::new(col)),
    );
    h.ui_mut().set_motion(motion);
    h.render();
    let id = child(&h, 0);
    (h, id)
}

fn scroll_to(h: &mut Harness, id: WidgetId, y: f32) {
    h.ui_mut()
        .widget_mut(id)
        .unwrap()
        .downcast_mut::<ScrollView>()
        .unwrap()
        .scroll_to(Vec2::new(0.0, y));
}

fn offset(h: &Harness, id: WidgetId) -> f32 {
    h.ui().scroll_offset(id).unwrap().y
}

#[test]
fn scroll_to_glides_with_motion_and_jumps_without() {
    let (mut jump, j) = scroll_ui(Motion::Instant);
    scroll_to(&mut jump, j, 100.0);
    jump.render();
    assert_eq!(offset(&jump, j), 100.0);
    assert!(!jump.ui().is_animating());

    let (mut h, id) = scroll_ui(Motion::Animated);
    scroll_to(&mut h, id, 100.0);
    render_exact(&mut h, "glide start");
    assert_eq!(offset(&h, id), 0.0, "a glide starts where the view is");
    let mut last = 0.0;
    for _ in 0..4 {
        h.advance(0.04);
        render_exact(&mut h, "gliding");
        let o = offset(&h, id);
        assert!(o > last && o < 100.0, "moving on: {o}");
        last = o;
    }
    // Past GLIDE_SECONDS (four steps of 0.04 s sum to a little under 0.16).
    h.advance(0.05);
    render_exact(&mut h, "landed");
    assert_eq!(offset(&h, id), 100.0);
    assert!(!h.ui().is_animating());
    assert!(
        h.canvas().pixels() == jump.canvas().pixels(),
        "lands where a jump lands"
    );
}

/// Every animated standard widget in one UI.
fn busy_ui() -> Harness {
    let mut col = Column::new();
    for i in 0..20 {
        col = col.with_child(Label::new(format!("Item {i}")));
    }
    let mut h = Harness::new(
        Size::new(300.0, 200.0),
        Place::new()
            .at(FIELD, TextInput::with_text("script"))
            .at(Rect::new(10.0, 60.0, 120.0, 36.0), Button::new("Go"))
            .at(
                Rect::new(10.0, 110.0, 200.0, 16.0),
                ProgressBar::indeterminate(),
            )
            .at(Rect::new(220.0, 60.0, 70.0, 130.0), ScrollView::new(col)),
    );
    h.ui_mut().set_motion(Motion::Animated);
    let field = child(&h, 0);
    h.click_widget(field).unwrap();
    let b = child(&h, 1);
    h.pointer_move(PointerId(7), h.center_of(b).unwrap());
    let view = child(&h, 3);
    scroll_to(&mut h, view, 80.0);
    h
}

#[test]
fn the_same_dt_script_gives_the_same_pixels_and_odd_steps_are_harmless() {
    let script = [
        0.016,
        0.0,
        f32::NAN,
        -1.0,
        0.05,
        f32::INFINITY,
        1e30,
        0.3,
        f32::MIN_POSITIVE,
        0.53,
        0.016,
        f32::NEG_INFINITY,
        0.2,
    ];
    let mut a = busy_ui();
    let mut b = busy_ui();
    for (i, dt) in script.into_iter().enumerate() {
        a.advance(dt);
        b.advance(dt);
        let da = render_exact(&mut a, "script");
        let db = b.render();
        assert_eq!(da, db, "step {i} (dt {dt})");
        assert!(
            a.canvas().pixels() == b.canvas().pixels(),
            "step {i} (dt {dt})"
        );
    }
    assert!(a.ui().is_animating(), "the caret and the bar go on");
}
