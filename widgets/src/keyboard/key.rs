//! One key of the [`VirtualKeyboard`](super::VirtualKeyboard): a button that
//! types (or sends a key) on press, repeats while held (and the pointer
//! holding it stays on it), and tells the
//! keyboard so it can release a one-shot Shift or switch pages.

use std::sync::Arc;

use diegetic::{
    AccessCtx, AnimCtx, BoxConstraints, CachedText, EventCtx, Key, KeyEvent, LayoutCtx, PaintCtx,
    PointerButton, PointerEvent, PointerEventKind, PointerId, Size, StatusChange, TextStyle,
    Widget, WidgetId,
};

use super::layout::KeyKind;
use crate::Theme;
use crate::controls::visual::{self, Look};

/// Seconds a key is held before it repeats.
pub(crate) const REPEAT_DELAY: f32 = 0.5;
/// Seconds between repeats.
pub(crate) const REPEAT_INTERVAL: f32 = 0.08;

/// Sent to the keyboard when a key was pressed (index of its slot).
pub(crate) struct KeyPressed(pub usize);

pub(crate) struct KeyCap {
    pub owner: WidgetId,
    pub slot: usize,
    pub kind: KeyKind,
    /// What the key types now (the character with Shift applied).
    pub output: Option<String>,
    pub label: CachedText,
    pub spoken: String,
    /// Highlighted (a locked Shift).
    pub lit: bool,
    pub theme: Arc<Theme>,
    /// The pointer holding the key and the seconds it has been held.
    held: Option<(PointerId, f32, f32)>,
}

impl KeyCap {
    pub(super) fn new(owner: WidgetId, slot: usize, theme: Arc<Theme>) -> Self {
        let style = TextStyle::sized(theme.font_size);
        Self {
            owner,
            slot,
            kind: KeyKind::Space,
            output: None,
            label: CachedText::new("", style),
            spoken: String::new(),
            lit: false,
            theme,
            held: None,
        }
    }

    fn repeats(&self) -> bool {
        matches!(
            self.kind,
            KeyKind::Char(_)
                | KeyKind::Space
                | KeyKind::Key(Key::Backspace | Key::ArrowLeft | Key::ArrowRight)
        )
    }

    /// What the key sends, through the same path as a physical keyboard:
    /// text for characters and Space, a press and a release for keys.
    fn outputs(&self, repeat: bool) -> Vec<Output> {
        match self.kind {
            KeyKind::Key(k) => vec![
                Output::Key(KeyEvent {
                    repeat,
                    ..KeyEvent::press(k)
                }),
                Output::Key(KeyEvent {
                    repeat,
                    ..KeyEvent::release(k)
                }),
            ],
            KeyKind::Char(_) | KeyKind::Space => {
                self.output.iter().cloned().map(Output::Text).collect()
            }
            KeyKind::Shift | KeyKind::Page(_) => Vec::new(),
        }
    }

    fn press(&mut self, cx: &mut EventCtx<'_>) {
        for out in self.outputs(false) {
            match out {
                Output::Text(t) => cx.send_text(&t),
                Output::Key(k) => cx.send_key(k),
            }
        }
        cx.send_message(self.owner, KeyPressed(self.slot));
    }
}

/// One thing a key sends.
enum Output {
    Text(String),
    Key(KeyEvent),
}

impl Widget for KeyCap {
    fn layout(&mut self, _cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        bc.max
    }

    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let mut look = Look::of(cx, true);
        // Held by a press (also when dwell or a finger pressed it).
        look.pressed |= self.held.is_some();
        let rect = visual::inset(cx.rect(), 1.0);
        let theme = &self.theme;
        let fill = if self.lit {
            visual::mix(look.fill(theme), theme.accent, 0.45)
        } else {
            look.fill(theme)
        };
        let p = cx.painter();
        visual::body(p, rect, (fill, look.border(theme)), theme);
        let sink = if look.pressed { 1.0 } else { 0.0 };
        let text_rect = rect.translate(diegetic::glam::Vec2::new(0.0, sink));
        visual::text_centered(p, &mut self.label, text_rect, look.text(theme));
    }

    fn on_pointer(&mut self, cx: &mut EventCtx<'_>, event: &PointerEvent) {
        match event.kind {
            PointerEventKind::Down(PointerButton::Primary) => {
                let Some(pointer) = cx.pointer() else { return };
                self.press(cx);
                if self.repeats() {
                    self.held = Some((pointer, 0.0, REPEAT_DELAY));
                    cx.request_anim_frame();
                } else {
                    self.held = Some((pointer, 0.0, f32::INFINITY));
                }
                cx.request_paint();
                cx.set_handled();
            }
            PointerEventKind::Up(PointerButton::Primary) | PointerEventKind::Cancel => {
                if self.held.is_some_and(|(p, _, _)| Some(p) == cx.pointer()) {
                    self.held = None;
                    cx.request_paint();
                }
                cx.set_handled();
            }
            _ => {}
        }
    }

    fn on_activate(&mut self, cx: &mut EventCtx<'_>) {
        self.press(cx);
        cx.set_handled();
    }

    // A ray that drifts off a held key (or leaves the panel) lets it go:
    // the key repeats only while the pointer holding it is on it.
    fn on_status(&mut self, cx: &mut EventCtx<'_>, status: &StatusChange) {
        if let StatusChange::Hovered {
            pointer,
            hovered: false,
        } = *status
            && self.held.is_some_and(|(p, _, _)| p == pointer)
        {
            self.held = None;
            cx.request_paint();
        }
    }

    fn on_anim_frame(&mut self, cx: &mut AnimCtx<'_>, dt: f32) {
        let Some((pointer, elapsed, next)) = self.held else {
            return;
        };
        let elapsed = elapsed + dt;
        let mut next = next;
        // Catch up at most a few repeats per frame (a long frame types a
        // few characters, not hundreds).
        let mut fired = 0;
        while elapsed >= next && fired < 4 {
            for out in self.outputs(true) {
                match out {
                    Output::Text(t) => cx.send_text(&t),
                    Output::Key(k) => cx.send_key(k),
                }
            }
            next += REPEAT_INTERVAL;
            fired += 1;
        }
        if elapsed >= next {
            next = elapsed + REPEAT_INTERVAL;
        }
        self.held = Some((pointer, elapsed, next));
        cx.request_anim_frame();
    }

    fn keeps_focus_on_press(&self) -> bool {
        true
    }

    fn accessibility_role(&self) -> diegetic::accesskit::Role {
        diegetic::accesskit::Role::Button
    }

    fn accessibility(&mut self, _cx: &mut AccessCtx<'_>, node: &mut diegetic::accesskit::Node) {
        node.set_label(self.spoken.as_str());
        node.add_action(diegetic::accesskit::Action::Click);
        if self.lit {
            node.set_toggled(diegetic::accesskit::Toggled::True);
        }
    }
}
