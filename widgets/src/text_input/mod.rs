//! `TextInput`: a single-line text field with caret, selection, clipboard
//! hooks, placeholder, length limit and horizontal scrolling.
//!
//! The editing rules live in [`TextEditor`] (byte offsets on char
//! boundaries, so multi-byte UTF-8 is safe everywhere); this module adds
//! input handling, layout and painting.

use std::sync::Arc;

mod caret;
mod clipboard;
mod editor;

pub use caret::{byte_at_x, caret_x, selection_spans};
pub use clipboard::{Clipboard, MemoryClipboard};
pub use editor::TextEditor;

use diegetic::accesskit;
use diegetic::glam::Vec2;
use diegetic::render::TextWrap;
use diegetic::{
    AccessCtx, Action, AnimCtx, BoxConstraints, CachedText, EventCtx, ImeEvent, Key, KeyEvent,
    LayoutCtx, PaintCtx, PointerButton, PointerEvent, PointerEventKind, PointerId, Rect, Size,
    StatusChange, TextStyle, Widget,
};

use crate::Theme;

/// Width of the caret bar, texels.
const CARET_WIDTH: f32 = 2.0;
/// How long the blinking caret stays shown, then hidden, seconds.
pub const CARET_BLINK: f32 = 0.53;
/// Width the field asks for when its parent leaves it unbounded, texels.
const DEFAULT_WIDTH: f32 = 240.0;

/// A single-line text field (see the module docs).
///
/// Keys: Left / Right (Ctrl: by word; Shift: extend the selection), Home /
/// End, Backspace / Delete (Ctrl: by word), Ctrl+A select all, Ctrl+C / X / V
/// through the [`Clipboard`] hook (without one, Ctrl+X cuts nothing; Ctrl+Alt,
/// which is AltGr on Windows, types instead), Enter submits. Typed text arrives through
/// text events. A pointer press places the caret; dragging selects; a
/// double-click selects a word, a triple-click the whole line.
///
/// Actions: [`Action::TextChanged`] after every edit that changed the text,
/// [`Action::Submitted`] on Enter.
///
/// Input methods ([`ImeEvent`], fed with `Ui::ime_event`): the composition
/// is shown underlined at the caret, with its own cursor, replacing the
/// selection on screen; a commit inserts it (one `TextChanged`), an empty
/// composition or `Disabled` cancels it and leaves the text as it was, and
/// so does losing focus (the IME goes on with the next field). The caret
/// rect for the candidate window is `Ui::ime_cursor_area`.
pub struct TextInput {
    editor: TextEditor,
    theme: Arc<Theme>,
    placeholder: String,
    label: Option<String>,
    clipboard: Option<Box<dyn Clipboard>>,
    width: f32,
    text: CachedText,
    placeholder_text: CachedText,
    /// How far the text is scrolled left, texels.
    scroll_x: f32,
    drag: Option<PointerId>,
    /// Seconds into the current blink cycle (`0..2 * CARET_BLINK`), while
    /// the caret blinks (focused, [`Motion::Animated`]); `None`: steady.
    blink: Option<f32>,
    /// An input-method composition in progress.
    preedit: Option<Preedit>,
}

/// The text an input method is composing: shown at the caret (in place of
/// the selection), not yet part of the field.
#[derive(Clone, Debug, PartialEq, Eq)]
struct Preedit {
    text: String,
    /// Cursor inside `text` (byte offset of its end), `None`: hidden.
    cursor: Option<usize>,
}

/// Every field but the clipboard hook, which is any `Clipboard`.
impl std::fmt::Debug for TextInput {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("TextInput")
            .field("editor", &self.editor)
            .field("theme", &self.theme)
            .field("placeholder", &self.placeholder)
            .field("label", &self.label)
            .field("has_clipboard", &self.clipboard.is_some())
            .field("width", &self.width)
            .field("scroll_x", &self.scroll_x)
            .field("drag", &self.drag)
            .field("blink", &self.blink)
            .finish_non_exhaustive()
    }
}

impl TextInput {
    /// An empty field in the default theme.
    pub fn new() -> Self {
        Self::with_text("")
    }

    /// A field holding `text` (control characters dropped), caret at the end.
    pub fn with_text(text: &str) -> Self {
        let theme = Theme::shared_default();
        let style = style_for(&theme);
        let editor = TextEditor::new(text);
        Self {
            text: CachedText::new(editor.text(), style),
            placeholder_text: CachedText::new("", style),
            editor,
            theme,
            placeholder: String::new(),
            label: None,
            clipboard: None,
            width: DEFAULT_WIDTH,
            scroll_x: 0.0,
            drag: None,
            blink: None,
            preedit: None,
        }
    }

    /// Builder: the theme.
    /// A [`Theme`], or an `Arc<Theme>` shared with other widgets.
    pub fn with_theme(mut self, theme: impl Into<Arc<Theme>>) -> Self {
        let theme = theme.into();
        let style = style_for(&theme);
        self.text.set_style(style);
        self.placeholder_text.set_style(style);
        self.theme = theme;
        self
    }

    /// Builder: text shown dimmed while the field is empty.
    pub fn with_placeholder(mut self, placeholder: &str) -> Self {
        self.placeholder = placeholder.to_owned();
        self.placeholder_text.set_text(placeholder);
        self
    }

    /// Builder: at most `max` chars (not bytes); longer text is cut.
    pub fn with_max_chars(mut self, max: usize) -> Self {
        self.editor.set_max_chars(Some(max));
        self.text.set_text(self.editor.text());
        self
    }

    /// Builder: the clipboard used for copy / cut / paste.
    pub fn with_clipboard(mut self, clipboard: impl Clipboard + 'static) -> Self {
        self.clipboard = Some(Box::new(clipboard));
        self
    }

    /// Builder: the accessible name (what a screen reader announces).
    pub fn with_label(mut self, label: &str) -> Self {
        self.label = Some(label.to_owned());
        self
    }

    /// Builder: preferred width when the parent does not fix it, texels.
    pub fn with_width(mut self, width: f32) -> Self {
        if width.is_finite() && width > 0.0 {
            self.width = width;
        }
        self
    }

    /// The text.
    pub fn text(&self) -> &str {
        self.editor.text()
    }

    /// The editing state (caret, selection, limit).
    pub fn editor(&self) -> &TextEditor {
        &self.editor
    }

    /// Replaces the text (no action is emitted; use through
    /// `WidgetMut::downcast_mut`, which relays out).
    pub fn set_text(&mut self, text: &str) {
        self.preedit = None;
        self.editor.set_text(text);
        self.text.set_text(self.editor.text());
    }

    /// Moves the caret / selection (byte offsets, snapped to char boundaries).
    pub fn set_selection(&mut self, anchor: usize, caret: usize) {
        self.editor.set_caret(anchor, false);
        self.editor.set_caret(caret, true);
    }

    /// How far the text is scrolled left to keep the caret visible, texels.
    pub fn scroll_x(&self) -> f32 {
        self.scroll_x
    }

    /// The caret's rect in canvas texels for a field at `field` (as of the
    /// last layout); useful for IME placement and tests.
    pub fn caret_rect(&self, field: Rect) -> Rect {
        let x = self.text_origin(field).x + self.caret_offset();
        let h = self.theme.font_size * 1.2;
        Rect::new(x, field.center().y - h / 2.0, CARET_WIDTH, h)
    }

    /// Where the caret's pixels are for a field at `field`, canvas texels:
    /// [`TextInput::caret_rect`] snapped to whole columns and cut to the
    /// text area. A blink repaints exactly this.
    pub fn caret_paint_rect(&self, field: Rect) -> Rect {
        let c = self.caret_rect(field);
        Rect::new(c.min.x.round(), c.min.y, CARET_WIDTH, c.height()).intersect(&self.inner(field))
    }

    /// Whether the caret is drawn when focused: always, unless it blinks and
    /// is in the hidden half of its cycle.
    pub fn caret_shown(&self) -> bool {
        self.blink.is_none_or(|t| t < CARET_BLINK)
    }

    /// The text area (text, selection and caret are clipped to it).
    fn inner(&self, r: Rect) -> Rect {
        let t = &self.theme;
        Rect::from_min_max(
            Vec2::new(r.min.x + t.padding * 0.5, r.min.y + t.border_width),
            Vec2::new(r.max.x - t.padding * 0.5, r.max.y - t.border_width),
        )
    }

    /// Starts the blink cycle over, caret shown (focus gained, typing, caret
    /// moved); steady unless motion is on.
    fn restart_blink(&mut self, cx: &mut EventCtx<'_>) {
        if cx.motion().is_animated() && cx.is_focused() {
            if self.blink.is_none() {
                cx.request_anim_frame();
            }
            self.blink = Some(0.0);
        } else {
            self.stop_blink(cx);
        }
    }

    fn stop_blink(&mut self, cx: &mut EventCtx<'_>) {
        if self.blink.take().is_some() {
            cx.cancel_anim_frame();
        }
    }

    fn caret_offset(&self) -> f32 {
        self.text
            .current_layout()
            .map_or(0.0, |l| caret_x(l, self.display_caret()))
    }

    /// The text shown: the field's, with a composition in progress shown at
    /// the start of the selection (which it will replace).
    fn display_text(&self) -> String {
        let text = self.editor.text();
        match &self.preedit {
            Some(p) => {
                let at = self.editor.selection().start;
                let end = self.editor.selection().end;
                format!("{}{}{}", &text[..at], p.text, &text[end..])
            }
            None => text.to_owned(),
        }
    }

    /// The caret's byte offset in [`display_text`](Self::display_text).
    fn display_caret(&self) -> usize {
        match &self.preedit {
            Some(p) => self.editor.selection().start + p.cursor.unwrap_or(p.text.len()),
            None => self.editor.caret(),
        }
    }

    /// Whether an input-method composition is in progress.
    pub fn is_composing(&self) -> bool {
        self.preedit.is_some()
    }

    /// The composition in progress (not yet part of [`text`](Self::text)).
    pub fn composition(&self) -> Option<&str> {
        self.preedit.as_ref().map(|p| p.text.as_str())
    }

    /// Ends a composition without inserting it; `true` when there was one.
    fn cancel_composition(&mut self) -> bool {
        self.preedit.take().is_some()
    }

    /// Canvas position of the text layout's top-left for a field at `field`.
    fn text_origin(&self, field: Rect) -> Vec2 {
        let h = self.text.current_layout().map_or(0.0, |l| l.size().height);
        Vec2::new(
            field.min.x + self.theme.padding - self.scroll_x,
            (field.center().y - h / 2.0).round(),
        )
    }

    /// The caret byte under canvas x `x`.
    fn byte_at(&mut self, cx: &EventCtx<'_>, x: f32) -> usize {
        let origin = self.text_origin(cx.rect());
        let len = self.editor.text().len();
        let layout = self.text.layout(cx.text(), f32::INFINITY);
        byte_at_x(layout, len, x - origin.x)
    }

    /// After an edit: sync the shaped text, relayout (scroll), tell the app.
    fn changed(&mut self, cx: &mut EventCtx<'_>, text_changed: bool) {
        let shown = self.display_text();
        self.text.set_text(&shown);
        if text_changed {
            cx.emit(Action::TextChanged(self.editor.text().to_owned()));
            cx.request_accessibility();
        }
        // The whole field repaints (layout), so a hidden caret shows again.
        self.restart_blink(cx);
        cx.request_layout();
    }

    /// Copies the selection; `false` when there is no clipboard to hold it.
    fn copy(&mut self) -> bool {
        let sel = self.editor.selected_text();
        let Some(c) = &mut self.clipboard else {
            return false;
        };
        if !sel.is_empty() {
            c.set(sel);
        }
        true
    }

    fn paste(&mut self) -> bool {
        match self.clipboard.as_mut().and_then(|c| c.get()) {
            // Pasted lines run on as words (a name copied over two lines);
            // typed control characters (a host's "\r" for Enter) are dropped
            // by the editor as before.
            Some(t) => self
                .editor
                .insert(&t.replace("\r\n", " ").replace(['\n', '\r'], " ")),
            None => false,
        }
    }
}

impl Default for TextInput {
    fn default() -> Self {
        Self::new()
    }
}

fn style_for(theme: &Theme) -> TextStyle {
    TextStyle::sized(theme.font_size).with_wrap(TextWrap::None)
}

impl Widget for TextInput {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        let w = if bc.max.width.is_finite() {
            bc.max.width
        } else {
            self.width
        };
        let size = bc.constrain(Size::new(w, self.theme.control_height));
        let inner = (size.width - 2.0 * self.theme.padding).max(0.0);
        self.placeholder_text.layout(cx.text(), f32::INFINITY);
        let caret_byte = self.display_caret();
        let layout = self.text.layout(cx.text(), f32::INFINITY);
        let caret = caret_x(layout, caret_byte);
        let text_w = layout.size().width;
        if caret - self.scroll_x < 0.0 {
            self.scroll_x = caret;
        }
        if caret + CARET_WIDTH - self.scroll_x > inner {
            self.scroll_x = caret + CARET_WIDTH - inner;
        }
        let max_scroll = (text_w + CARET_WIDTH - inner).max(0.0);
        self.scroll_x = self.scroll_x.clamp(0.0, max_scroll);
        size
    }

    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let t = &self.theme;
        let r = cx.rect();
        let disabled = cx.is_disabled();
        let focused = cx.is_focused();
        let border = if disabled {
            t.disabled
        } else if focused {
            t.accent
        } else if cx.is_hovered() {
            t.text_dim
        } else {
            t.border
        };
        let half = t.border_width / 2.0;
        let p = cx.painter();
        p.fill_rounded_rect(r, t.radius, t.popup);
        p.stroke_rounded_rect(r.inflate(-half), t.radius, t.border_width, border);
        let inner = self.inner(r);
        let origin = self.text_origin(r);
        p.push_clip(inner);
        if self.editor.text().is_empty() && self.preedit.is_none() {
            if let Some(l) = self.placeholder_text.current_layout() {
                let color = if disabled { t.disabled } else { t.text_dim };
                p.draw_text(l, Vec2::new(r.min.x + t.padding, origin.y), color);
            }
        } else if let Some(l) = self.text.current_layout() {
            let sel = self.editor.selection();
            if let Some(pre) = &self.preedit {
                // The composition, underlined where it sits.
                let y = origin.y + l.size().height - 2.0;
                for (x0, x1) in selection_spans(l, sel.start..sel.start + pre.text.len()) {
                    p.fill_rect(Rect::new(origin.x + x0, y, (x1 - x0).max(1.0), 2.0), t.text);
                }
            } else if !sel.is_empty() {
                let h = l.size().height;
                let color = if focused {
                    t.accent.with_opacity(0.35)
                } else {
                    t.text_dim.with_opacity(0.3)
                };
                // One box per visual run: a selection across English and
                // Hebrew shows where its letters are.
                for (x0, x1) in selection_spans(l, sel.clone()) {
                    p.fill_rect(Rect::new(origin.x + x0, origin.y, x1 - x0, h), color);
                }
            }
            let color = if disabled { t.disabled } else { t.text };
            p.draw_text(l, origin, color);
        }
        let cursor_hidden = self.preedit.as_ref().is_some_and(|p| p.cursor.is_none());
        if focused && !disabled && self.caret_shown() && !cursor_hidden {
            let caret = self.caret_rect(r);
            p.fill_rect(
                Rect::new(
                    caret.min.x.round(),
                    caret.min.y,
                    CARET_WIDTH,
                    caret.height(),
                ),
                t.accent,
            );
        }
        p.pop_clip();
        if focused && !disabled {
            let inset = t.border_width + t.focus_width / 2.0 + 1.0;
            p.stroke_rounded_rect(
                r.inflate(-inset),
                (t.radius - inset).max(1.0),
                t.focus_width * 0.5,
                t.focus_ring.with_opacity(0.6),
            );
        }
    }

    fn on_pointer(&mut self, cx: &mut EventCtx<'_>, event: &PointerEvent) {
        match event.kind {
            PointerEventKind::Down(PointerButton::Primary) => {
                // A press ends a composition (the input method resets too).
                if self.cancel_composition() {
                    self.changed(cx, false);
                }
                let b = self.byte_at(cx, event.position.x);
                match event.clicks {
                    // Double-click: the word; triple-click: the line (the
                    // whole text of a single-line field).
                    2 => self.editor.select_word_at(b),
                    n if n >= 3 => self.editor.select_all(),
                    _ => self.editor.set_caret(b, false),
                }
                self.drag = (event.clicks <= 1).then_some(event.pointer);
                cx.request_focus();
                self.changed(cx, false);
                cx.set_handled();
            }
            PointerEventKind::Move if self.drag == Some(event.pointer) => {
                if cx.has_capture() {
                    let b = self.byte_at(cx, event.position.x);
                    self.editor.set_caret(b, true);
                    self.changed(cx, false);
                } else {
                    self.drag = None;
                }
                cx.set_handled();
            }
            PointerEventKind::Up(_) | PointerEventKind::Cancel
                if self.drag == Some(event.pointer) =>
            {
                self.drag = None;
                cx.set_handled();
            }
            _ => {}
        }
    }

    fn on_key(&mut self, cx: &mut EventCtx<'_>, event: &KeyEvent) {
        if !event.is_press() {
            return;
        }
        let m = event.modifiers;
        let (word, extend) = (m.ctrl, m.shift);
        let e = &mut self.editor;
        // Arrows move through the text in reading order: in a
        // right-to-left field, Left goes on to the next character.
        let rtl = self
            .text
            .current_layout()
            .and_then(|l| l.lines().first())
            .is_some_and(|l| l.rtl);
        let text_changed = match event.key {
            Key::ArrowLeft | Key::ArrowRight if (event.key == Key::ArrowRight) != rtl => {
                e.move_right(word, extend);
                false
            }
            Key::ArrowLeft | Key::ArrowRight => {
                e.move_left(word, extend);
                false
            }
            Key::Home => {
                e.move_home(extend);
                false
            }
            Key::End => {
                e.move_end(extend);
                false
            }
            Key::Backspace => e.backspace(word),
            Key::Delete => e.delete_forward(word),
            Key::Enter => {
                cx.emit(Action::Submitted(e.text().to_owned()));
                cx.set_handled();
                return;
            }
            // The character arrives as a text event; keep the key from
            // activating anything.
            Key::Space => false,
            // Ctrl+Alt is AltGr on Windows layouts: a character to type
            // (Polish ą, German @), which arrives as a text event.
            Key::Character(c) if m.ctrl && !m.alt => match c.to_ascii_lowercase() {
                'a' => {
                    e.select_all();
                    false
                }
                'c' => {
                    self.copy();
                    false
                }
                // Without a clipboard a cut would only delete.
                'x' => self.copy() && self.editor.delete_selection(),
                'v' => self.paste(),
                _ => return,
            },
            _ => return,
        };
        self.changed(cx, text_changed);
        cx.set_handled();
    }

    fn on_text(&mut self, cx: &mut EventCtx<'_>, text: &str) {
        self.cancel_composition();
        let changed = self.editor.insert(text);
        self.changed(cx, changed);
        cx.set_handled();
    }

    fn on_ime(&mut self, cx: &mut EventCtx<'_>, event: &ImeEvent) {
        match event {
            ImeEvent::Preedit { text, cursor } if !text.is_empty() => {
                // Only cursor offsets on char boundaries inside the text.
                let cursor = cursor
                    .map(|(_, end)| end)
                    .filter(|&e| e <= text.len() && text.is_char_boundary(e));
                let clean: String = text.chars().filter(|c| !c.is_control()).collect();
                let cursor = if clean.len() == text.len() {
                    cursor
                } else {
                    None
                };
                self.preedit = Some(Preedit {
                    text: clean,
                    cursor,
                });
                self.changed(cx, false);
            }
            ImeEvent::Preedit { .. } | ImeEvent::Disabled => {
                if self.cancel_composition() {
                    self.changed(cx, false);
                }
            }
            ImeEvent::Commit(text) => {
                self.cancel_composition();
                let changed = self.editor.insert(text);
                self.changed(cx, changed);
            }
        }
        cx.set_handled();
    }

    fn ime_cursor_area(&self, rect: Rect) -> Option<Rect> {
        Some(self.caret_rect(rect))
    }

    fn on_status(&mut self, cx: &mut EventCtx<'_>, status: &StatusChange) {
        if let StatusChange::Focused(focused) = *status {
            if focused {
                self.restart_blink(cx);
            } else {
                self.stop_blink(cx);
                // A composition belongs to the focused field: the IME goes
                // on with the next one, so this one drops what it showed.
                self.cancel_composition();
            }
            cx.request_paint();
        }
    }

    fn on_anim_frame(&mut self, cx: &mut AnimCtx<'_>, dt: f32) {
        let animate = cx.is_focused() && cx.motion().is_animated();
        let Some(t) = self.blink else {
            // Motion was just turned on while focused (`Ui::set_motion`).
            if animate {
                self.blink = Some(0.0);
                cx.request_anim_frame();
            }
            return;
        };
        if !animate {
            // Focus went without a status change reaching us, or motion was
            // turned off: settle on the steady caret.
            self.blink = None;
            if t >= CARET_BLINK {
                cx.request_paint();
            }
            return;
        }
        let shown = self.caret_shown();
        let next = (t + dt) % (2.0 * CARET_BLINK);
        self.blink = Some(if next.is_finite() { next } else { 0.0 });
        if self.caret_shown() != shown {
            let field = cx.rect();
            cx.request_paint_rect(self.caret_paint_rect(field).translate(-field.min));
        }
        cx.request_anim_frame();
    }

    fn accepts_pointer(&self) -> bool {
        true
    }

    fn accepts_focus(&self) -> bool {
        true
    }

    fn accessibility_role(&self) -> accesskit::Role {
        accesskit::Role::TextInput
    }

    // SetValue replaces the whole text, ReplaceSelectedText types over the
    // selection — the same edits (and `TextChanged`) as the keyboard.
    fn on_access_action(&mut self, cx: &mut EventCtx<'_>, action: &diegetic::AccessAction) {
        use diegetic::AccessAction as A;
        let before = self.editor.text().to_owned();
        match action {
            A::SetValue(text) => {
                self.editor.set_text(text);
            }
            A::ReplaceSelectedText(text) => {
                self.editor.insert(text);
            }
            A::Focus => {
                cx.request_focus();
                cx.set_handled();
                return;
            }
            _ => return,
        }
        let changed = self.editor.text() != before;
        self.changed(cx, changed);
        cx.request_paint();
        cx.set_handled();
    }

    fn accessibility(&mut self, cx: &mut AccessCtx<'_>, node: &mut accesskit::Node) {
        if let Some(l) = &self.label {
            node.set_label(l.as_str());
        }
        node.set_value(self.editor.text());
        // A disabled field refuses edits: it does not offer them either.
        if !cx.is_disabled() {
            node.add_action(accesskit::Action::SetValue);
            node.add_action(accesskit::Action::ReplaceSelectedText);
        }
        if !self.placeholder.is_empty() {
            node.set_placeholder(self.placeholder.as_str());
        }
    }
}
