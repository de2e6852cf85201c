//! Click counting: presses of one pointer at one spot within
//! `MULTI_CLICK_SECONDS` of UI time form a series (`PointerEvent::clicks`
//! 1, 2, 3, …); a pause, a move beyond the drag threshold, another button or
//! a host that never advances time start over (presses before its first
//! advance count from the clock's origin).

use std::sync::{Arc, Mutex};

use diegetic::glam::Vec2;
use diegetic::{
    BoxConstraints, EventCtx, LayoutCtx, MULTI_CLICK_SECONDS, PointerButton, PointerEvent,
    PointerEventKind, PointerId, PointerInput, Size, Ui, Widget,
};

struct Recorder(Arc<Mutex<Vec<u32>>>);

impl Widget for Recorder {
    fn layout(&mut self, _cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        bc.max
    }
    fn on_pointer(&mut self, cx: &mut EventCtx<'_>, event: &PointerEvent) {
        if let PointerEventKind::Down(_) = event.kind {
            self.0.lock().expect("lock").push(event.clicks);
            cx.set_handled();
        }
    }
}

fn setup() -> (Ui, Arc<Mutex<Vec<u32>>>) {
    let seen = Arc::new(Mutex::new(Vec::new()));
    let mut ui = Ui::new(Size::new(100.0, 100.0));
    ui.set_root(Recorder(seen.clone()));
    ui.update();
    (ui, seen)
}

fn press(ui: &mut Ui, at: Vec2, button: PointerButton) {
    ui.pointer_event(PointerId::MOUSE, PointerInput::Down(button), at);
    ui.pointer_event(PointerId::MOUSE, PointerInput::Up(button), at);
}

#[test]
fn presses_in_quick_succession_count_up() {
    let (mut ui, seen) = setup();
    let p = Vec2::new(50.0, 50.0);
    let step = (MULTI_CLICK_SECONDS * 0.5) as f32;
    for _ in 0..4 {
        ui.advance(step);
        press(&mut ui, p, PointerButton::Primary);
    }
    // A pause ends the series.
    ui.advance(2.0 * MULTI_CLICK_SECONDS as f32);
    press(&mut ui, p, PointerButton::Primary);
    // Moving away ends it too, and so does another button.
    ui.advance(step);
    press(&mut ui, p + Vec2::new(20.0, 0.0), PointerButton::Primary);
    ui.advance(step);
    press(&mut ui, p + Vec2::new(20.0, 0.0), PointerButton::Secondary);
    assert_eq!(*seen.lock().expect("lock"), vec![1, 2, 3, 4, 1, 1, 1]);
}

#[test]
fn without_ui_time_every_press_is_single() {
    let (mut ui, seen) = setup();
    for _ in 0..3 {
        press(&mut ui, Vec2::new(10.0, 10.0), PointerButton::Primary);
    }
    assert_eq!(*seen.lock().expect("lock"), vec![1, 1, 1]);
}

#[test]
fn the_first_double_click_counts_before_the_first_advance() {
    // A host that starts advancing time on its first frame, after the
    // press that began the series: the second press still doubles it.
    let (mut ui, seen) = setup();
    let p = Vec2::new(50.0, 50.0);
    press(&mut ui, p, PointerButton::Primary);
    ui.advance((MULTI_CLICK_SECONDS * 0.3) as f32);
    press(&mut ui, p, PointerButton::Primary);
    // Long after: a new series.
    ui.advance(2.0 * MULTI_CLICK_SECONDS as f32);
    press(&mut ui, p, PointerButton::Primary);
    assert_eq!(*seen.lock().expect("lock"), vec![1, 2, 1]);
}
