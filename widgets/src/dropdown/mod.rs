//! `Dropdown`: a field showing the selected item; its list opens as a popup
//! layer of the **same** `Ui` (so on a curved in-world surface it is hit by
//! the same ray as everything else), placed below the field, flipped above
//! or shifted to stay inside the canvas, and scrolling when long.
//!
//! Keyboard focus stays on the dropdown while the list is open; the
//! highlighted item is its state, and its accessibility node is the
//! field's active descendant (what a screen reader announces).

use std::sync::Arc;

mod list;
mod messages;

use std::any::Any;

use diegetic::accesskit;
use diegetic::glam::Vec2;
use diegetic::render::TextWrap;
use diegetic::render::{LineCap, LineJoin, PathBuilder, Stroke};
use diegetic::{
    AccessCtx, Action, BoxConstraints, CachedText, EventCtx, Key, KeyEvent, LayoutCtx, PaintCtx,
    PointerButton, PointerEvent, PointerEventKind, PopupClose, PopupOptions, Rect, Size,
    StatusChange, TextStyle, Widget, WidgetId,
};

use crate::Theme;
use list::{DropdownList, ListSpec};
use messages::{ToDropdown, ToItem, ToList};

/// Items shown at once before the list scrolls (unless the canvas is smaller).
pub const DEFAULT_MAX_VISIBLE: usize = 8;
/// Room for the chevron at the field's right end, texels.
const CHEVRON_ROOM: f32 = 28.0;

/// The dropdown's side of an open list.
#[derive(Debug)]
struct OpenList {
    /// The popup root.
    root: WidgetId,
    /// Item widget ids by index, as the items report them.
    items: Vec<WidgetId>,
    highlight: usize,
    /// The item chosen; acted on when the popup has closed.
    chosen: Option<usize>,
}

impl OpenList {
    fn item(&self, index: usize) -> Option<WidgetId> {
        self.items.get(index).copied()
    }
}

/// A drop-down selector (see the module docs).
///
/// Pointer: a click opens / closes the list; a click on an item chooses it;
/// a press outside closes it and is consumed. Keys on the focused field:
/// Enter / Space / Up / Down open it (as does gamepad activate); while open,
/// Up / Down / Home / End / PageUp / PageDown move the highlight, Enter or
/// Space choose, Escape closes, Tab closes and moves on; typing a letter
/// jumps to the next item starting with it (when closed it selects it).
///
/// Action: [`Action::Selected`] with the item index, from the dropdown's id,
/// whenever the user chooses an item.
#[derive(Debug)]
pub struct Dropdown {
    items: Vec<String>,
    selected: Option<usize>,
    theme: Arc<Theme>,
    max_visible: usize,
    placeholder: String,
    label: Option<String>,
    field_text: CachedText,
    widest: Option<f32>,
    open: Option<OpenList>,
}

impl Dropdown {
    /// A dropdown over `items`, nothing selected, default theme.
    pub fn new<I, S>(items: I) -> Self
    where
        I: IntoIterator<Item = S>,
        S: Into<String>,
    {
        let theme = Theme::shared_default();
        let style = TextStyle::sized(theme.font_size).with_wrap(TextWrap::None);
        let mut d = Self {
            items: items.into_iter().map(Into::into).collect(),
            selected: None,
            theme,
            max_visible: DEFAULT_MAX_VISIBLE,
            placeholder: "Select…".to_owned(),
            label: None,
            field_text: CachedText::new("", style),
            widest: None,
            open: None,
        };
        d.sync_field();
        d
    }

    /// Builder: the selected item (ignored when out of range).
    pub fn with_selected(mut self, index: usize) -> Self {
        self.set_selected(Some(index));
        self
    }

    /// Builder: the theme.
    /// A [`Theme`], or an `Arc<Theme>` shared with other widgets.
    pub fn with_theme(mut self, theme: impl Into<Arc<Theme>>) -> Self {
        let theme = theme.into();
        let style = TextStyle::sized(theme.font_size).with_wrap(TextWrap::None);
        self.field_text.set_style(style);
        self.theme = theme;
        self.widest = None;
        self
    }

    /// Builder: how many items show before the list scrolls (at least 1).
    pub fn with_max_visible(mut self, count: usize) -> Self {
        self.max_visible = count.max(1);
        self
    }

    /// Builder: text shown while nothing is selected.
    pub fn with_placeholder(mut self, text: &str) -> Self {
        self.placeholder = text.to_owned();
        self.sync_field();
        self
    }

    /// Builder: the accessible name (what a screen reader announces).
    pub fn with_label(mut self, label: &str) -> Self {
        self.label = Some(label.to_owned());
        self
    }

    /// The items.
    pub fn items(&self) -> &[String] {
        &self.items
    }

    /// The selected index.
    pub fn selected(&self) -> Option<usize> {
        self.selected
    }

    /// The selected item's text.
    pub fn selected_text(&self) -> Option<&str> {
        self.selected
            .and_then(|i| self.items.get(i))
            .map(String::as_str)
    }

    /// Selects an item without emitting an action (`None` or an out-of-range
    /// index clears the selection). Use through `WidgetMut::downcast_mut`.
    pub fn set_selected(&mut self, index: Option<usize>) {
        self.selected = index.filter(|i| *i < self.items.len());
        self.sync_field();
    }

    /// Whether the list is open.
    pub fn is_open(&self) -> bool {
        self.open.is_some()
    }

    /// The open list's popup root (identifies the popup in `Ui::popups`).
    pub fn popup(&self) -> Option<WidgetId> {
        self.open.as_ref().map(|o| o.root)
    }

    /// The open list's item widgets, by index (empty when closed).
    pub fn list_items(&self) -> Vec<WidgetId> {
        self.open
            .as_ref()
            .map(|o| o.items.clone())
            .unwrap_or_default()
    }

    /// The highlighted item of the open list.
    pub fn highlighted(&self) -> Option<usize> {
        self.open.as_ref().map(|o| o.highlight)
    }

    fn sync_field(&mut self) {
        let text = match self.selected.and_then(|i| self.items.get(i)) {
            Some(s) => s.as_str(),
            None => self.placeholder.as_str(),
        };
        self.field_text.set_text(text);
    }

    fn open_list(&mut self, cx: &mut EventCtx<'_>) {
        if self.open.is_some() || self.items.is_empty() {
            return;
        }
        let highlight = self.selected.unwrap_or(0);
        // Prefer a shorter, scrolling list on one side of the field over one
        // that covers the field; overlap only when neither side fits 3 items.
        let field = cx.rect();
        let canvas_h = cx.canvas_size().height;
        let room = (canvas_h - field.max.y).max(field.min.y);
        let min_room = 3.0 * self.theme.control_height + 2.0 * list::frame_inset(&self.theme);
        let max_height = if room >= min_room { room } else { canvas_h };
        let list = DropdownList::new(ListSpec {
            theme: self.theme.clone(),
            labels: self.items.clone(),
            max_visible: self.max_visible,
            max_height,
            owner: cx.id(),
            selected: self.selected,
            highlight,
        });
        let options = PopupOptions::anchored(field)
            .with_close(PopupClose::OnOutsidePress)
            .matching_anchor_width();
        let root = cx.open_popup(list, options);
        self.open = Some(OpenList {
            root,
            items: Vec::with_capacity(self.items.len()),
            highlight,
            chosen: None,
        });
        cx.set_active(true);
        cx.request_accessibility();
    }

    fn close_list(&mut self, cx: &mut EventCtx<'_>) {
        if let Some(o) = &self.open {
            cx.close_popup(o.root);
        }
    }

    /// Moves the highlight of the open list and scrolls it into view.
    fn move_highlight(&mut self, cx: &mut EventCtx<'_>, to: usize) {
        let to = to.min(self.items.len().saturating_sub(1));
        self.set_highlight(cx, to);
        if let Some(o) = &self.open {
            let item = o.item(to);
            cx.send_message(o.root, ToList::Reveal { index: to, item });
        }
    }

    /// Highlights item `to` of the open list (no scrolling).
    fn set_highlight(&mut self, cx: &mut EventCtx<'_>, to: usize) {
        let Some(o) = &mut self.open else {
            return;
        };
        let old = std::mem::replace(&mut o.highlight, to);
        if old != to {
            // The field's node names the highlighted item (active descendant).
            cx.request_accessibility();
            if let Some(id) = o.item(old) {
                cx.send_message(id, ToItem::Highlighted(false));
            }
        }
        if let Some(id) = o.item(to) {
            cx.send_message(id, ToItem::Highlighted(true));
        }
    }

    fn choose(&mut self, cx: &mut EventCtx<'_>, index: usize) {
        if let Some(o) = &mut self.open {
            o.chosen = Some(index);
        }
        self.close_list(cx);
    }

    /// A message from the open list; messages of a list that closed are ignored.
    fn list_message(&mut self, cx: &mut EventCtx<'_>, message: ToDropdown) {
        let (ToDropdown::ItemInserted { list, .. }
        | ToDropdown::Hovered { list, .. }
        | ToDropdown::Chosen { list, .. }) = message;
        let Some(o) = &mut self.open else {
            return;
        };
        if o.root != list {
            return;
        }
        match message {
            ToDropdown::ItemInserted { index, id, .. } => {
                if o.items.len() <= index {
                    o.items.resize(index + 1, id);
                }
                if let Some(slot) = o.items.get_mut(index) {
                    *slot = id;
                }
                if index == o.highlight {
                    cx.request_accessibility();
                }
            }
            ToDropdown::Hovered { index, .. } => self.set_highlight(cx, index),
            ToDropdown::Chosen { index, .. } => self.choose(cx, index),
        }
    }

    /// The next item after `from` (wrapping) whose text starts with `c`,
    /// ignoring case.
    fn next_starting_with(&self, c: char, from: Option<usize>) -> Option<usize> {
        let n = self.items.len();
        let start = from.map_or(0, |f| f + 1);
        let lower: String = c.to_lowercase().collect();
        (0..n).map(|k| (start + k) % n).find(|&i| {
            self.items
                .get(i)
                .is_some_and(|s| s.to_lowercase().starts_with(&lower))
        })
    }

    fn finish_choice(&mut self, cx: &mut EventCtx<'_>, index: usize) {
        self.set_selected(Some(index));
        cx.emit(Action::Selected(index));
        cx.request_layout();
        cx.request_accessibility();
    }
}

impl Widget for Dropdown {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        let t = &self.theme;
        let widest = *self.widest.get_or_insert_with(|| {
            let style = TextStyle::sized(t.font_size).with_wrap(TextWrap::None);
            self.items
                .iter()
                .chain(std::iter::once(&self.placeholder))
                .map(|s| cx.text().measure(s, &style, f32::INFINITY).width)
                .fold(0.0, f32::max)
        });
        self.field_text.layout(cx.text(), f32::INFINITY);
        bc.constrain(Size::new(
            widest + 2.0 * t.padding + CHEVRON_ROOM,
            t.control_height,
        ))
    }

    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let t = &self.theme;
        let r = cx.rect();
        let disabled = cx.is_disabled();
        let open = cx.is_active();
        let fill = if disabled {
            t.surface.with_opacity(0.5)
        } else if cx.is_pressed() {
            t.surface_pressed
        } else if cx.is_hovered() || open {
            t.surface_hover
        } else {
            t.surface
        };
        let border = if disabled {
            t.disabled
        } else if open {
            t.accent
        } else {
            t.border
        };
        let focused = cx.is_focused();
        let p = cx.painter();
        p.fill_rounded_rect(r, t.radius, fill);
        p.stroke_rounded_rect(
            r.inflate(-t.border_width / 2.0),
            t.radius,
            t.border_width,
            border,
        );
        let text_room = Rect::from_min_max(
            r.min,
            Vec2::new((r.max.x - CHEVRON_ROOM).max(r.min.x), r.max.y),
        );
        if let Some(l) = self.field_text.current_layout() {
            let color = if disabled {
                t.disabled
            } else if self.selected.is_some() {
                t.text
            } else {
                t.text_dim
            };
            let y = (r.center().y - l.size().height / 2.0).round();
            p.push_clip(text_room);
            p.draw_text(l, Vec2::new(r.min.x + t.padding, y), color);
            p.pop_clip();
        }
        // Chevron: down when closed, up while open.
        let c = Vec2::new(r.max.x - CHEVRON_ROOM / 2.0 - 2.0, r.center().y);
        let (dx, dy) = (5.0, if open { -3.0 } else { 3.0 });
        let mut pb = PathBuilder::new();
        pb.move_to(c.x - dx, c.y - dy);
        pb.line_to(c.x, c.y + dy);
        pb.line_to(c.x + dx, c.y - dy);
        if let Some(path) = pb.finish() {
            let stroke = Stroke {
                width: 2.0,
                line_cap: LineCap::Round,
                line_join: LineJoin::Round,
                ..Stroke::default()
            };
            let color = if disabled { t.disabled } else { t.accent };
            p.stroke_path(&path, &stroke, color);
        }
        if focused && !disabled {
            let inset = t.border_width + t.focus_width / 2.0 + 1.0;
            p.stroke_rounded_rect(
                r.inflate(-inset),
                (t.radius - inset).max(1.0),
                t.focus_width,
                t.focus_ring,
            );
        }
    }

    fn on_pointer(&mut self, cx: &mut EventCtx<'_>, event: &PointerEvent) {
        if let PointerEventKind::Click(PointerButton::Primary) = event.kind {
            if self.open.is_some() {
                self.close_list(cx);
            } else {
                self.open_list(cx);
            }
            cx.set_handled();
        }
    }

    fn on_key(&mut self, cx: &mut EventCtx<'_>, event: &KeyEvent) {
        if !event.is_press() {
            return;
        }
        let n = self.items.len();
        let Some(o) = &self.open else {
            if matches!(
                event.key,
                Key::Enter | Key::Space | Key::ArrowDown | Key::ArrowUp
            ) && !event.modifiers.ctrl
            {
                self.open_list(cx);
                cx.set_handled();
            }
            return;
        };
        let cur = o.highlight;
        let page = self.max_visible.max(1);
        match event.key {
            Key::ArrowDown => self.move_highlight(cx, (cur + 1).min(n.saturating_sub(1))),
            Key::ArrowUp => self.move_highlight(cx, cur.saturating_sub(1)),
            Key::Home => self.move_highlight(cx, 0),
            Key::End => self.move_highlight(cx, n.saturating_sub(1)),
            Key::PageDown => self.move_highlight(cx, cur + page),
            Key::PageUp => self.move_highlight(cx, cur.saturating_sub(page)),
            Key::Enter | Key::Space => self.choose(cx, cur),
            Key::Escape => self.close_list(cx),
            Key::Tab => {
                // Close, and let Tab move focus as usual.
                self.close_list(cx);
                return;
            }
            _ => return,
        }
        cx.set_handled();
    }

    fn on_text(&mut self, cx: &mut EventCtx<'_>, text: &str) {
        let Some(c) = text.chars().find(|c| !c.is_whitespace()) else {
            return;
        };
        match &self.open {
            Some(o) => {
                let cur = Some(o.highlight);
                if let Some(i) = self.next_starting_with(c, cur) {
                    self.move_highlight(cx, i);
                }
            }
            None => {
                if let Some(i) = self.next_starting_with(c, self.selected) {
                    self.finish_choice(cx, i);
                }
            }
        }
        cx.set_handled();
    }

    fn on_activate(&mut self, cx: &mut EventCtx<'_>) {
        if let Some(o) = &self.open {
            let cur = o.highlight;
            self.choose(cx, cur);
        } else {
            self.open_list(cx);
        }
        cx.set_handled();
    }

    fn on_status(&mut self, cx: &mut EventCtx<'_>, status: &StatusChange) {
        // Focus moving elsewhere (Tab, gamepad navigation, the app) closes
        // the list; presses inside the list keep focus here.
        if let StatusChange::Focused(false) = *status {
            self.close_list(cx);
        }
        if let StatusChange::PopupClosed(root) = *status
            && self.open.as_ref().is_some_and(|o| o.root == root)
        {
            let chosen = self.open.take().and_then(|o| o.chosen);
            cx.set_active(false);
            cx.request_accessibility();
            if let Some(i) = chosen {
                self.finish_choice(cx, i);
                cx.request_focus();
            }
        }
    }

    fn on_message(&mut self, cx: &mut EventCtx<'_>, message: &dyn Any) {
        if let Some(m) = message.downcast_ref::<ToDropdown>() {
            self.list_message(cx, *m);
        }
    }

    fn accepts_pointer(&self) -> bool {
        true
    }

    fn accepts_focus(&self) -> bool {
        true
    }

    fn accessibility_role(&self) -> accesskit::Role {
        accesskit::Role::ComboBox
    }

    fn accessibility(&mut self, _cx: &mut AccessCtx<'_>, node: &mut accesskit::Node) {
        if let Some(l) = &self.label {
            node.set_label(l.as_str());
        }
        if let Some(s) = self.selected_text() {
            node.set_value(s);
        }
        node.set_expanded(self.open.is_some());
        // Focus stays on the field while the list is open: the highlighted
        // item is what a screen reader announces as the user arrows.
        if let Some(item) = self.open.as_ref().and_then(|o| o.item(o.highlight)) {
            node.set_active_descendant(diegetic::a11y::node_id(item));
        }
        node.add_action(accesskit::Action::Click);
        node.add_action(if self.open.is_some() {
            accesskit::Action::Collapse
        } else {
            accesskit::Action::Expand
        });
    }

    // Click is Enter / Space (open, or choose the highlighted item); Expand
    // opens like a click on the closed field; Collapse closes like Escape.
    fn on_access_action(&mut self, cx: &mut EventCtx<'_>, action: &diegetic::AccessAction) {
        use diegetic::AccessAction as A;
        match action {
            A::Click => self.on_activate(cx),
            A::Expand if self.open.is_none() => {
                self.open_list(cx);
                cx.set_handled();
            }
            A::Collapse if self.open.is_some() => {
                self.close_list(cx);
                cx.set_handled();
            }
            A::Focus => {
                cx.request_focus();
                cx.set_handled();
            }
            _ => {}
        }
    }
}
