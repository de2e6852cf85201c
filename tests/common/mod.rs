//! Shared test widgets: `Probe` logs everything it receives and places its
//! children at fixed local rects.
#![allow(
    dead_code,
    reason = "shared by several test binaries; each uses a subset"
)]

#[path = "../support/shared.rs"]
mod shared;
pub use shared::{Counter, Shared};

use diegetic::glam::Vec2;
use diegetic::{
    Action, BoxConstraints, EventCtx, KeyEvent, LayoutCtx, PointerEvent, PointerEventKind, Rect,
    Size, StatusChange, Widget,
};

/// What a probe saw.
#[derive(Clone, Debug, PartialEq)]
pub enum Ev {
    Pointer(PointerEvent),
    Status(StatusChange),
    Key(KeyEvent),
    Text(String),
    Activate,
}

pub type Log = Shared<Vec<(&'static str, Ev)>>;
pub type Hook = Box<dyn FnMut(&mut EventCtx<'_>, &Ev) + Send>;

pub fn log() -> Log {
    Shared::new(Vec::new())
}

pub struct Probe {
    pub name: &'static str,
    pub size: Size,
    /// Local rects of children by index; children beyond get an empty rect.
    pub child_rects: Vec<Rect>,
    pub pointer: bool,
    pub focus: bool,
    /// Set handled on pointer events of these kinds (by discriminant check).
    pub handle_down: bool,
    pub handle_scroll: bool,
    pub handle_keys: bool,
    pub log: Option<Log>,
    pub layouts: Counter,
    pub hook: Option<Hook>,
    /// Emit `Action::Clicked` on clicks and activation.
    pub clicks: bool,
}

impl Probe {
    pub fn new(name: &'static str, w: f32, h: f32) -> Self {
        Self {
            name,
            size: Size::new(w, h),
            child_rects: Vec::new(),
            pointer: false,
            focus: false,
            handle_down: false,
            handle_scroll: false,
            handle_keys: false,
            log: None,
            layouts: Counter::new(0),
            hook: None,
            clicks: false,
        }
    }

    /// A clickable, focusable button-like probe.
    pub fn button(name: &'static str, w: f32, h: f32) -> Self {
        let mut p = Self::new(name, w, h);
        p.pointer = true;
        p.focus = true;
        p.handle_down = true;
        p.clicks = true;
        p
    }

    pub fn logged(mut self, log: &Log) -> Self {
        self.log = Some(log.clone());
        self
    }

    pub fn children(mut self, rects: &[Rect]) -> Self {
        self.child_rects = rects.to_vec();
        self
    }

    pub fn hook(mut self, hook: impl FnMut(&mut EventCtx<'_>, &Ev) + Send + 'static) -> Self {
        self.hook = Some(Box::new(hook));
        self
    }

    fn record(&mut self, cx: &mut EventCtx<'_>, ev: Ev) {
        if let Some(l) = &self.log {
            l.borrow_mut().push((self.name, ev.clone()));
        }
        if let Some(h) = &mut self.hook {
            h(cx, &ev);
        }
    }
}

impl Widget for Probe {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        self.layouts.set(self.layouts.get() + 1);
        for (i, c) in cx.children().into_iter().enumerate() {
            let r = self.child_rects.get(i).copied().unwrap_or(Rect::ZERO);
            cx.layout_child(c, BoxConstraints::tight(r.size()));
            cx.place_child(c, r.min);
        }
        bc.constrain(self.size)
    }

    fn on_pointer(&mut self, cx: &mut EventCtx<'_>, event: &PointerEvent) {
        self.record(cx, Ev::Pointer(*event));
        match event.kind {
            PointerEventKind::Down(_) if self.handle_down => cx.set_handled(),
            PointerEventKind::Click(_) if self.clicks => {
                cx.emit(Action::Clicked);
                cx.set_handled();
            }
            PointerEventKind::Scroll(_) if self.handle_scroll => cx.set_handled(),
            _ => {}
        }
    }

    fn on_key(&mut self, cx: &mut EventCtx<'_>, event: &KeyEvent) {
        self.record(cx, Ev::Key(*event));
        if self.handle_keys {
            cx.set_handled();
        }
    }

    fn on_text(&mut self, cx: &mut EventCtx<'_>, text: &str) {
        self.record(cx, Ev::Text(text.to_string()));
        if self.handle_keys {
            cx.set_handled();
        }
    }

    fn on_activate(&mut self, cx: &mut EventCtx<'_>) {
        self.record(cx, Ev::Activate);
        if self.clicks {
            cx.emit(Action::Clicked);
            cx.set_handled();
        }
    }

    fn on_status(&mut self, cx: &mut EventCtx<'_>, status: &StatusChange) {
        self.record(cx, Ev::Status(*status));
    }

    fn accepts_pointer(&self) -> bool {
        self.pointer
    }

    fn accepts_focus(&self) -> bool {
        self.focus
    }
}

pub fn r(x: f32, y: f32, w: f32, h: f32) -> Rect {
    Rect::new(x, y, w, h)
}

pub fn v(x: f32, y: f32) -> Vec2 {
    Vec2::new(x, y)
}

/// Events of one probe, in order.
pub fn events_of(log: &Log, name: &str) -> Vec<Ev> {
    log.borrow()
        .iter()
        .filter(|(n, _)| *n == name)
        .map(|(_, e)| e.clone())
        .collect()
}

pub fn clicks_of(log: &Log, name: &str) -> usize {
    events_of(log, name)
        .iter()
        .filter(|e| matches!(e, Ev::Pointer(p) if matches!(p.kind, PointerEventKind::Click(_))))
        .count()
}
