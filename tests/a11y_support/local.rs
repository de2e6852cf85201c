//! Test-local widgets that describe themselves to AccessKit.

use accesskit::{Action as AkAction, Node, Role};
use diegetic::glam::Vec2;
use diegetic::{
    AccessAction, AccessCtx, Action, BoxConstraints, EventCtx, LayoutCtx, PointerEvent,
    PointerEventKind, PopupOptions, Size, StatusChange, Widget, WidgetId,
};

/// Stacks children vertically, each `child_h` texels tall, full width.
pub struct Column {
    pub child_h: f32,
}

impl Widget for Column {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        let w = bc.max.width;
        let mut y = 0.0;
        for c in cx.children() {
            cx.layout_child(c, BoxConstraints::tight(Size::new(w, self.child_h)));
            cx.place_child(c, Vec2::new(0.0, y));
            y += self.child_h;
        }
        bc.constrain(Size::new(w, y))
    }

    fn accepts_pointer(&self) -> bool {
        false
    }
}

/// A text label.
pub struct Text(pub String);

impl Widget for Text {
    fn layout(&mut self, _: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        bc.constrain(Size::new(8.0 * self.0.len() as f32, 10.0))
    }
    fn accessibility_role(&self) -> Role {
        Role::Label
    }
    fn accessibility(&mut self, _: &mut AccessCtx<'_>, node: &mut Node) {
        node.set_value(self.0.as_str());
    }

    fn accepts_pointer(&self) -> bool {
        false
    }
}

/// A push button emitting `Clicked` on click and on activation.
pub struct Btn(pub &'static str);

impl Widget for Btn {
    fn layout(&mut self, _: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        bc.constrain(Size::new(60.0, 20.0))
    }
    fn on_pointer(&mut self, cx: &mut EventCtx<'_>, e: &PointerEvent) {
        if let PointerEventKind::Click(_) = e.kind {
            cx.emit(Action::Clicked);
            cx.set_handled();
        }
    }
    fn on_activate(&mut self, cx: &mut EventCtx<'_>) {
        cx.emit(Action::Clicked);
        cx.set_handled();
    }
    fn accepts_pointer(&self) -> bool {
        true
    }
    fn accepts_focus(&self) -> bool {
        true
    }
    fn accessibility_role(&self) -> Role {
        Role::Button
    }
    fn accessibility(&mut self, _: &mut AccessCtx<'_>, node: &mut Node) {
        node.set_label(self.0);
        node.add_action(AkAction::Click);
    }
}

/// A combo box whose list (a `Column` of `Btn`s) opens as an owned popup:
/// clicking or `Expand` opens, clicking again or `Collapse` closes.
pub struct Combo {
    pub items: Vec<&'static str>,
    pub open: Option<WidgetId>,
}

impl Combo {
    fn toggle(&mut self, cx: &mut EventCtx<'_>, open: bool) -> bool {
        match (self.open, open) {
            (None, true) => {
                let list =
                    cx.open_popup(Column { child_h: 20.0 }, PopupOptions::anchored(cx.rect()));
                for it in &self.items {
                    if let Ok(mut l) = cx.widget_mut(list) {
                        l.add_child(Btn(it));
                    }
                }
                self.open = Some(list);
            }
            (Some(list), false) => cx.close_popup(list),
            _ => return false,
        }
        cx.request_accessibility();
        true
    }
}

impl Widget for Combo {
    fn layout(&mut self, _: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        bc.constrain(Size::new(80.0, 20.0))
    }
    fn on_pointer(&mut self, cx: &mut EventCtx<'_>, e: &PointerEvent) {
        if let PointerEventKind::Click(_) = e.kind {
            let open = self.open.is_none();
            self.toggle(cx, open);
            cx.set_handled();
        }
    }
    fn on_status(&mut self, cx: &mut EventCtx<'_>, s: &StatusChange) {
        if let StatusChange::PopupClosed(root) = s
            && self.open == Some(*root)
        {
            self.open = None;
            cx.request_accessibility();
        }
    }
    fn on_access_action(&mut self, cx: &mut EventCtx<'_>, a: &AccessAction) {
        let done = match a {
            AccessAction::Expand => self.toggle(cx, true),
            AccessAction::Collapse => self.toggle(cx, false),
            _ => false,
        };
        if done {
            cx.set_handled();
        }
    }
    fn accepts_pointer(&self) -> bool {
        true
    }
    fn accepts_focus(&self) -> bool {
        true
    }
    fn accessibility_role(&self) -> Role {
        Role::ComboBox
    }
    fn accessibility(&mut self, _: &mut AccessCtx<'_>, node: &mut Node) {
        node.set_expanded(self.open.is_some());
        node.add_action(if self.open.is_some() {
            AkAction::Collapse
        } else {
            AkAction::Expand
        });
    }
}

/// A number field taking `SetValue`, `Increment` and `Decrement`, emitting
/// `ValueChanged` like a slider.
pub struct Num(pub f32);

impl Widget for Num {
    fn layout(&mut self, _: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        bc.constrain(Size::new(60.0, 20.0))
    }
    fn on_access_action(&mut self, cx: &mut EventCtx<'_>, a: &AccessAction) {
        let v = match a {
            AccessAction::SetNumericValue(v) => *v as f32,
            AccessAction::SetValue(s) => match s.trim().parse() {
                Ok(v) => v,
                Err(_) => return,
            },
            AccessAction::Increment => self.0 + 1.0,
            AccessAction::Decrement => self.0 - 1.0,
            _ => return,
        };
        self.0 = v;
        cx.emit(Action::ValueChanged(v));
        cx.request_accessibility();
        cx.set_handled();
    }
    fn accepts_focus(&self) -> bool {
        true
    }
    fn accessibility_role(&self) -> Role {
        Role::SpinButton
    }
    fn accessibility(&mut self, _: &mut AccessCtx<'_>, node: &mut Node) {
        node.set_numeric_value(f64::from(self.0));
        node.add_action(AkAction::SetValue);
    }

    fn accepts_pointer(&self) -> bool {
        false
    }
}

/// A clipping viewport that scrolls vertically to reveal `ScrollIntoView` rects.
pub struct Scroller {
    pub height: f32,
}

impl Widget for Scroller {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        cx.set_clip(true);
        for c in cx.children() {
            cx.layout_child(
                c,
                BoxConstraints::new(Size::ZERO, Size::new(bc.max.width, f32::INFINITY)),
            );
            cx.place_child(c, Vec2::ZERO);
        }
        bc.constrain(Size::new(bc.max.width, self.height))
    }
    fn on_access_action(&mut self, cx: &mut EventCtx<'_>, a: &AccessAction) {
        if let AccessAction::ScrollIntoView { rect } = a {
            let view = cx.rect();
            let off = cx.scroll_offset();
            let dy = if rect.max.y > view.max.y {
                rect.max.y - view.max.y
            } else if rect.min.y < view.min.y {
                rect.min.y - view.min.y
            } else {
                0.0
            };
            if dy != 0.0 {
                cx.set_scroll_offset(off + Vec2::new(0.0, dy));
                cx.set_handled();
            }
        }
    }
    fn accessibility_role(&self) -> Role {
        Role::ScrollView
    }

    fn accepts_pointer(&self) -> bool {
        false
    }
}
