//! The dropdown's popup: a [`DropdownList`] root (frame, ListBox role) over a
//! [`ScrollView`] of [`DropdownItem`]s, all on a popup layer of the same `Ui`.
//!
//! The dropdown and its list talk through messages (see `messages`). The list
//! never emits actions itself: an item tells the dropdown it was chosen, the
//! dropdown closes the popup and emits `Selected` from its own id when it is
//! told the popup closed.

use std::sync::Arc;

use std::any::Any;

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

use super::messages::{ToDropdown, ToItem, ToList};

/// Inset between the popup frame and its items, texels.
pub(crate) fn frame_inset(theme: &Theme) -> f32 {
    theme.border_width.ceil()
}

/// The popup root: frame, size, ListBox semantics.
pub(crate) struct DropdownList {
    theme: Arc<Theme>,
    labels: Vec<String>,
    max_visible: usize,
    max_height: f32,
    /// The dropdown that opened the list (receives the items' messages).
    owner: WidgetId,
    /// The dropdown's selection when the list opened.
    selected: Option<usize>,
    /// The item highlighted (and scrolled into view) when the list opens.
    highlight: usize,
    text_width: Option<f32>,
    scroll: Option<WidgetId>,
}

/// What the dropdown passes to a new list.
pub(crate) struct ListSpec {
    pub theme: Arc<Theme>,
    pub labels: Vec<String>,
    pub max_visible: usize,
    /// Tallest the list may be, texels.
    pub max_height: f32,
    pub owner: WidgetId,
    pub selected: Option<usize>,
    pub highlight: usize,
}

impl DropdownList {
    pub(super) fn new(spec: ListSpec) -> Self {
        Self {
            theme: spec.theme,
            labels: spec.labels,
            max_visible: spec.max_visible,
            max_height: spec.max_height,
            owner: spec.owner,
            selected: spec.selected,
            highlight: spec.highlight,
            text_width: None,
            scroll: None,
        }
    }

    /// Scrolls item `index` into view unless its rect already is inside
    /// the scroll view's: a reveal relayouts (and repaints) the whole list,
    /// a plain highlight move repaints two items.
    fn reveal(&self, cx: &mut EventCtx<'_>, index: usize, item: Option<WidgetId>) {
        let Some(sv) = self.scroll else {
            return;
        };
        let shown = match (item.and_then(|i| cx.widget_rect(i)), cx.widget_rect(sv)) {
            (Some(item), Some(v)) => item.min.y >= v.min.y - 0.01 && item.max.y <= v.max.y + 0.01,
            _ => false,
        };
        if shown {
            return;
        }
        let h = self.theme.control_height;
        if let Ok(mut w) = cx.widget_mut(sv)
            && let Some(sv) = w.downcast_mut::<ScrollView>()
        {
            sv.reveal(Rect::new(0.0, index as f32 * h, 1.0, h));
        }
    }
}

impl Widget for DropdownList {
    fn on_insert(&mut self, cx: &mut InsertCtx<'_>) {
        let h = self.theme.control_height;
        let mut col = Column::new().cross_alignment(CrossAxisAlignment::Stretch);
        let count = self.labels.len();
        for (i, label) in self.labels.iter().enumerate() {
            col = col.with_child(DropdownItem {
                theme: self.theme.clone(),
                index: i,
                count,
                text: CachedText::new(
                    label,
                    TextStyle::sized(self.theme.font_size).with_wrap(TextWrap::None),
                ),
                list: cx.id(),
                owner: self.owner,
                selected: self.selected == Some(i),
                highlighted: self.highlight == i,
            });
        }
        let i = self.highlight;
        let sv = ScrollView::new(col)
            .with_theme(self.theme.clone())
            .with_reveal(Rect::new(0.0, i as f32 * h, 1.0, h));
        self.scroll = Some(cx.add_child(sv));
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

    fn on_message(&mut self, cx: &mut EventCtx<'_>, message: &dyn Any) {
        if let Some(ToList::Reveal { index, item }) = message.downcast_ref::<ToList>() {
            self.reveal(cx, *index, *item);
        }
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
    theme: Arc<Theme>,
    index: usize,
    /// Items in the list (the accessible set size).
    count: usize,
    text: CachedText,
    /// The popup root this item belongs to.
    list: WidgetId,
    owner: WidgetId,
    /// It is the dropdown's selection (drawn with a mark).
    selected: bool,
    highlighted: bool,
}

impl DropdownItem {
    fn choose(&mut self, cx: &mut EventCtx<'_>) {
        let (list, index) = (self.list, self.index);
        cx.send_message(self.owner, ToDropdown::Chosen { list, index });
        cx.set_handled();
    }

    /// Asks the dropdown to highlight this item (it un-highlights the old one).
    fn hover(&self, cx: &mut EventCtx<'_>) {
        if !self.highlighted {
            let (list, index) = (self.list, self.index);
            cx.send_message(self.owner, ToDropdown::Hovered { list, index });
        }
    }
}

impl Widget for DropdownItem {
    fn on_insert(&mut self, cx: &mut InsertCtx<'_>) {
        let msg = ToDropdown::ItemInserted {
            list: self.list,
            index: self.index,
            id: cx.id(),
        };
        cx.send_message(self.owner, msg);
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
        let (highlighted, selected) = (self.highlighted, self.selected);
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
            PointerEventKind::Move => self.hover(cx),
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
            self.hover(cx);
        }
    }

    fn on_message(&mut self, cx: &mut EventCtx<'_>, message: &dyn Any) {
        if let Some(ToItem::Highlighted(on)) = message.downcast_ref::<ToItem>()
            && self.highlighted != *on
        {
            self.highlighted = *on;
            cx.request_paint();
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
        node.set_selected(self.selected);
        node.set_position_in_set(self.index + 1);
        node.set_size_of_set(self.count);
    }
}
