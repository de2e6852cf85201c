//! The dropdown's popup: a [`DropdownList`] root (frame, ListBox role) over a
//! [`ScrollView`] of [`DropdownItem`]s, all on a popup layer of the same `Ui`.
//!
//! The dropdown and its list share a small state block (highlight, choice,
//! widget ids). The list never emits actions itself: a choice is recorded,
//! the popup closes, and the dropdown emits `Selected` from its own id when
//! it is told the popup closed.

use std::cell::{Cell, RefCell};
use std::rc::Rc;

use diegetic::accesskit;
use diegetic::glam::Vec2;
use diegetic::render::TextWrap;
use diegetic::{
    AccessCtx, BoxConstraints, CachedText, EventCtx, InsertCtx, LayoutCtx, PaintCtx, PointerButton,
    PointerEvent, PointerEventKind, Rect, Size, StatusChange, TextStyle, Widget, WidgetId,
};

use crate::Theme;
use crate::containers::{Column, CrossAxisAlignment};
use crate::scroll_view::{SCROLLBAR_GUTTER, ScrollView};

/// State shared by an open dropdown and its list.
#[derive(Debug, Default)]
pub(crate) struct ListShared {
    /// The highlighted item (keyboard or hover).
    pub highlight: Cell<Option<usize>>,
    /// The item the user chose; taken by the dropdown when the popup closes.
    pub chosen: Cell<Option<usize>>,
    /// The popup root.
    pub root: Cell<Option<WidgetId>>,
    /// The scroll view inside the popup.
    pub scroll: Cell<Option<WidgetId>>,
    /// Item widget ids by index.
    pub items: RefCell<Vec<WidgetId>>,
    /// The dropdown's selection when the list opened.
    pub selected: Option<usize>,
}

impl ListShared {
    pub fn item(&self, index: usize) -> Option<WidgetId> {
        self.items.borrow().get(index).copied()
    }
}

/// Inset between the popup frame and its items, texels.
pub(crate) fn frame_inset(theme: &Theme) -> f32 {
    theme.border_width.ceil()
}

/// The popup root: frame, size, ListBox semantics.
pub(crate) struct DropdownList {
    theme: Theme,
    labels: Vec<String>,
    max_visible: usize,
    max_height: f32,
    shared: Rc<ListShared>,
    reveal: Option<usize>,
    text_width: Option<f32>,
    scroll: Option<WidgetId>,
}

impl DropdownList {
    pub fn new(
        theme: Theme,
        labels: Vec<String>,
        max_visible: usize,
        max_height: f32,
        shared: Rc<ListShared>,
        reveal: Option<usize>,
    ) -> DropdownList {
        DropdownList {
            theme,
            labels,
            max_visible,
            max_height,
            shared,
            reveal,
            text_width: None,
            scroll: None,
        }
    }
}

impl Widget for DropdownList {
    fn on_insert(&mut self, cx: &mut InsertCtx<'_>) {
        let h = self.theme.control_height;
        let mut col = Column::new().cross_alignment(CrossAxisAlignment::Stretch);
        for (i, label) in self.labels.iter().enumerate() {
            col = col.with_child(DropdownItem::new(
                self.theme.clone(),
                i,
                label,
                self.shared.clone(),
            ));
        }
        let mut sv = ScrollView::new(col).with_theme(self.theme.clone());
        if let Some(i) = self.reveal {
            sv = sv.with_reveal(Rect::new(0.0, i as f32 * h, 1.0, h));
        }
        let id = cx.add_child(sv);
        self.scroll = Some(id);
        self.shared.scroll.set(Some(id));
    }

    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        let t = &self.theme;
        let inset = frame_inset(t);
        let text_w = *self.text_width.get_or_insert_with(|| {
            let style = TextStyle::sized(t.font_size).with_wrap(TextWrap::None);
            self.labels
                .iter()
                .map(|l| cx.text().measure(l, &style, f32::INFINITY).width)
                .fold(0.0, f32::max)
        });
        let n = self.labels.len();
        let visible = n.min(self.max_visible.max(1));
        let h = t.control_height;
        let natural_h = visible as f32 * h + 2.0 * inset;
        let height = natural_h.min(self.max_height).min(bc.max.height);
        let scrolls = (n as f32 * h + 2.0 * inset) > height + 0.5;
        let gutter = if scrolls { SCROLLBAR_GUTTER } else { 0.0 };
        let width = text_w + 2.0 * t.padding + ItemLook::MARK_ROOM + gutter + 2.0 * inset;
        let size = bc.constrain(Size::new(width, height));
        if let Some(sv) = self.scroll {
            let inner = Size::new(
                (size.width - 2.0 * inset).max(0.0),
                (size.height - 2.0 * inset).max(0.0),
            );
            cx.layout_child(sv, BoxConstraints::tight(inner));
            cx.place_child(sv, Vec2::splat(inset));
        }
        size
    }

    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let t = &self.theme;
        let r = cx.rect();
        let p = cx.painter();
        // A soft drop shadow inside the popup's own rect reads as "above".
        p.fill_rounded_rect(r, t.radius.min(4.0), t.popup);
        p.stroke_rounded_rect(
            r.inflate(-t.border_width / 2.0),
            t.radius.min(4.0),
            t.border_width,
            t.accent.with_opacity(0.8),
        );
    }

    fn accepts_pointer(&self) -> bool {
        // Presses on the frame stay inside the popup.
        true
    }

    fn accessibility_role(&self) -> accesskit::Role {
        accesskit::Role::ListBox
    }
}

/// Colours and spacing of items.
struct ItemLook;

impl ItemLook {
    /// Room on the left for the "selected" mark, texels.
    const MARK_ROOM: f32 = 10.0;
}

/// One choice in the list.
pub(crate) struct DropdownItem {
    theme: Theme,
    index: usize,
    text: CachedText,
    shared: Rc<ListShared>,
}

impl DropdownItem {
    fn choose(&mut self, cx: &mut EventCtx<'_>) {
        self.shared.chosen.set(Some(self.index));
        if let Some(root) = self.shared.root.get() {
            cx.close_popup(root);
        }
        cx.set_handled();
    }

    fn new(theme: Theme, index: usize, label: &str, shared: Rc<ListShared>) -> DropdownItem {
        let style = TextStyle::sized(theme.font_size).with_wrap(TextWrap::None);
        DropdownItem {
            theme,
            index,
            text: CachedText::new(label, style),
            shared,
        }
    }

    fn highlight(&self, cx: &mut EventCtx<'_>) {
        let old = self.shared.highlight.replace(Some(self.index));
        if old != Some(self.index) {
            if let Some(id) = old.and_then(|o| self.shared.item(o))
                && let Ok(mut w) = cx.widget_mut(id)
            {
                w.request_paint();
            }
            cx.request_paint();
        }
    }
}

impl Widget for DropdownItem {
    fn on_insert(&mut self, cx: &mut InsertCtx<'_>) {
        let mut items = self.shared.items.borrow_mut();
        if items.len() <= self.index {
            items.resize(self.index + 1, cx.id());
        }
        if let Some(slot) = items.get_mut(self.index) {
            *slot = cx.id();
        }
    }

    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        let w = self.text.layout(cx.text(), f32::INFINITY).size().width;
        bc.constrain(Size::new(
            w + 2.0 * self.theme.padding + ItemLook::MARK_ROOM,
            self.theme.control_height,
        ))
    }

    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let t = &self.theme;
        let r = cx.rect();
        let highlighted = self.shared.highlight.get() == Some(self.index);
        let selected = self.shared.selected == Some(self.index);
        self.text.layout(cx.text(), f32::INFINITY);
        let p = cx.painter();
        if highlighted {
            p.fill_rect(r, t.accent);
        } else if selected {
            p.fill_rect(r, t.surface_hover);
        }
        if selected {
            let mark = Rect::new(
                r.min.x + 4.0,
                r.min.y + r.height() * 0.3,
                3.0,
                r.height() * 0.4,
            );
            p.fill_rect(mark, if highlighted { t.on_accent } else { t.accent });
        }
        let color = if highlighted { t.on_accent } else { t.text };
        if let Some(text) = self.text.current_layout() {
            let y = (r.center().y - text.size().height / 2.0).round();
            let x = r.min.x + t.padding + ItemLook::MARK_ROOM;
            p.draw_text(text, Vec2::new(x, y), color);
        }
    }

    fn on_pointer(&mut self, cx: &mut EventCtx<'_>, event: &PointerEvent) {
        match event.kind {
            PointerEventKind::Move => self.highlight(cx),
            PointerEventKind::Click(PointerButton::Primary) => self.choose(cx),
            _ => {}
        }
    }

    // An assistive-technology click chooses the option exactly like a
    // pointer click (the dropdown emits `Selected` when the list closes).
    fn on_access_action(&mut self, cx: &mut EventCtx<'_>, action: &diegetic::AccessAction) {
        if let diegetic::AccessAction::Click = action {
            self.choose(cx);
        }
    }

    fn on_status(&mut self, cx: &mut EventCtx<'_>, status: &StatusChange) {
        if let StatusChange::Hovered { hovered: true, .. } = status {
            self.highlight(cx);
        }
    }

    fn accepts_pointer(&self) -> bool {
        true
    }

    fn accessibility_role(&self) -> accesskit::Role {
        accesskit::Role::ListBoxOption
    }

    fn accessibility(&mut self, _cx: &mut AccessCtx<'_>, node: &mut accesskit::Node) {
        node.add_action(accesskit::Action::Click);
        node.set_label(self.text.text());
        node.set_selected(self.shared.selected == Some(self.index));
        node.set_position_in_set(self.index + 1);
        node.set_size_of_set(self.shared.items.borrow().len());
    }
}
