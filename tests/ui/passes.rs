//! The pass pipeline as a user sees it: bounded loops say when they ran out
//! of rounds, and an event handler edits only what it owns directly — edits
//! of other widgets and removals beyond its subtree are applied by the
//! mutate pass, before the input call returns.

use std::sync::{Arc, Mutex};

use diegetic::glam::Vec2;
use diegetic::{
    BoxConstraints, EventCtx, LayoutCtx, PointerButton, PointerEvent, PointerEventKind, PointerId,
    PointerInput, Size, TreeError, Ui, Widget, WidgetId,
};

type Log = Arc<Mutex<Vec<String>>>;

fn log() -> Log {
    Arc::new(Mutex::new(Vec::new()))
}

fn entries(log: &Log) -> Vec<String> {
    log.lock().map(|l| l.clone()).unwrap_or_default()
}

type Hook = Box<dyn FnMut(&mut EventCtx<'_>, &str) + Send>;

/// Lays its children out side by side in 20×20 cells; logs every click and
/// message it hears; runs `hook` on a click.
struct Cell {
    name: &'static str,
    log: Log,
    hook: Option<Hook>,
}

impl Cell {
    fn new(name: &'static str, log: &Log) -> Self {
        Self {
            name,
            log: log.clone(),
            hook: None,
        }
    }
    fn on_click(mut self, hook: impl FnMut(&mut EventCtx<'_>, &str) + Send + 'static) -> Self {
        self.hook = Some(Box::new(hook));
        self
    }
    fn note(&self, what: &str) {
        if let Ok(mut l) = self.log.lock() {
            l.push(format!("{} {what}", self.name));
        }
    }
}

impl Widget for Cell {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        for (i, c) in cx.children().into_iter().enumerate() {
            cx.layout_child(c, BoxConstraints::tight(Size::new(20.0, 20.0)));
            cx.place_child(c, Vec2::new(i as f32 * 20.0, 0.0));
        }
        bc.constrain(Size::new(20.0, 20.0))
    }
    fn on_pointer(&mut self, cx: &mut EventCtx<'_>, event: &PointerEvent) {
        if let PointerEventKind::Click(_) = event.kind {
            self.note("click");
            if let Some(h) = &mut self.hook {
                h(cx, self.name);
            }
        }
    }
    fn on_message(&mut self, cx: &mut EventCtx<'_>, message: &dyn std::any::Any) {
        if let Some(&to) = message.downcast_ref::<WidgetId>() {
            // A ping-pong: answer the sender's id with our own, forever.
            self.note("message");
            cx.send_message(to, cx.id());
        }
    }
}

fn click(ui: &mut Ui, at: Vec2) {
    let p = PointerId::MOUSE;
    ui.pointer_event(p, PointerInput::Down(PointerButton::Primary), at);
    ui.pointer_event(p, PointerInput::Up(PointerButton::Primary), at);
}

/// A root with two 20×20 children, `a` at x 0 and `b` at x 20.
fn two(log: &Log, a: Cell) -> (Ui, WidgetId, WidgetId, WidgetId) {
    let mut ui = Ui::new(Size::new(40.0, 20.0));
    let root = ui.set_root(Cell::new("root", log));
    let a = ui.add_child(root, a).expect("live root");
    let b = ui.add_child(root, Cell::new("b", log)).expect("live root");
    ui.update();
    (ui, root, a, b)
}

#[test]
fn a_well_behaved_ui_never_hits_a_round_limit() {
    let lg = log();
    let (mut ui, _, _, _) = two(&lg, Cell::new("a", &lg));
    click(&mut ui, Vec2::new(5.0, 5.0));
    ui.render();
    assert_eq!(ui.limit_hits(), diegetic::ui::LimitHits::default());
}

/// Sets `a`'s click hook once `b`'s id is known.
fn hook_a(ui: &mut Ui, a: WidgetId, hook: impl FnMut(&mut EventCtx<'_>, &str) + Send + 'static) {
    ui.widget_mut(a)
        .expect("live")
        .downcast_mut::<Cell>()
        .expect("a cell")
        .hook = Some(Box::new(hook));
}

#[test]
fn widgets_messaging_each_other_forever_stop_at_the_round_limit_and_say_so() {
    let lg = log();
    let (mut ui, _, a, b) = two(&lg, Cell::new("a", &lg));
    // A click on `a` starts a ping-pong: `b` and `a` answer each other.
    hook_a(&mut ui, a, move |cx, _| cx.send_message(b, cx.id()));
    click(&mut ui, Vec2::new(5.0, 5.0));
    let messages = entries(&lg)
        .iter()
        .filter(|e| e.ends_with("message"))
        .count();
    assert!(
        (2..=64).contains(&messages),
        "the ping-pong ran a bounded number of rounds: {messages}"
    );
    assert!(ui.limit_hits().messages >= 1, "{:?}", ui.limit_hits());
    // The UI still answers input.
    click(&mut ui, Vec2::new(25.0, 5.0));
    assert!(entries(&lg).iter().any(|e| e == "b click"));
}

#[test]
fn a_handler_edits_other_widgets_later_and_its_own_subtree_now() {
    let lg = log();
    let (mut ui, _, a, b) = two(&lg, Cell::new("a", &lg));
    let seen: Arc<Mutex<Vec<Result<(), TreeError>>>> = Arc::new(Mutex::new(Vec::new()));
    let seen2 = seen.clone();
    let quiet = log();
    hook_a(&mut ui, a, move |cx, _| {
        let child = cx.add_child(Cell::new("child", &quiet));
        let results = vec![
            // Its own new child: directly.
            cx.widget_mut(child).map(|mut h| h.set_visible(false)),
            // Its sibling: not directly…
            cx.widget_mut(b).map(|_| ()),
        ];
        // …but through the deferred queue.
        cx.mutate_later(b, |mut h| h.set_enabled(false));
        if let Ok(mut s) = seen2.lock() {
            s.extend(results);
        }
    });
    assert!(ui.is_enabled(b));
    click(&mut ui, Vec2::new(5.0, 5.0));
    let seen = seen.lock().map(|s| s.clone()).unwrap_or_default();
    assert_eq!(seen, vec![Ok(()), Err(TreeError::NotOwned(b))]);
    // Applied before the click returned: no update() in between.
    assert!(!ui.is_enabled(b), "the deferred edit is applied");
    assert_ne!(
        ui.hit_test(Vec2::new(25.0, 5.0)),
        Some(b),
        "b no longer takes input"
    );
    let child = ui.children(a)[0];
    assert!(!ui.is_visible(child), "the direct edit took effect");
}

#[test]
fn removing_an_ancestor_is_deferred_and_silences_it_for_the_rest_of_the_event() {
    let lg = log();
    let (mut ui, root, a, _) = two(&lg, Cell::new("a", &lg));
    let inner = ui
        .add_child(
            a,
            Cell::new("inner", &lg).on_click(move |cx, _| {
                // Its parent `a` would hear the click next (it bubbles).
                cx.remove(a).expect("live");
                assert!(
                    cx.widget_rect(a).is_some(),
                    "still there during the handler"
                );
            }),
        )
        .expect("live");
    ui.update();
    assert_eq!(ui.hit_test(Vec2::new(5.0, 5.0)), Some(inner));
    click(&mut ui, Vec2::new(5.0, 5.0));
    assert!(
        !ui.contains(a) && !ui.contains(inner),
        "removed when the call returned"
    );
    assert_eq!(ui.children(root).len(), 1);
    let clicks: Vec<String> = entries(&lg)
        .into_iter()
        .filter(|e| e.ends_with("click"))
        .collect();
    assert_eq!(
        clicks,
        vec!["inner click".to_owned()],
        "a heard nothing more"
    );
    assert_eq!(ui.captured(PointerId::MOUSE), None);
}
