//! Shared helpers for the widget tests: a backdrop that places children
//! at fixed rects, a click-counting button, and golden PNG comparison.
//!
//! Bless goldens with `DIEGETIC_BLESS=1 cargo test -p diegetic-widgets`; a
//! mismatch writes `<name>.actual.png` / `<name>.diff.png` under the
//! workspace `target/golden/`.

#![allow(
    dead_code,
    reason = "shared by several test binaries; each uses a subset"
)]

use diegetic::glam::Vec2;
use diegetic::testing::Harness;
use diegetic::testing::golden::assert_golden;
use diegetic::{
    Action, BoxConstraints, Color, EventCtx, InsertCtx, LayoutCtx, PaintCtx, PointerButton,
    PointerEvent, PointerEventKind, Rect, Size, Widget,
};

/// Fills the canvas with the theme background and places each child at a
/// fixed rect (texels).
pub struct Place {
    background: Color,
    slots: Vec<Rect>,
    pending: Vec<Box<dyn Widget>>,
}

impl Place {
    pub fn new() -> Self {
        Self {
            background: diegetic_widgets::Theme::dark().background,
            slots: Vec::new(),
            pending: Vec::new(),
        }
    }

    pub fn at(mut self, rect: Rect, w: impl Widget) -> Self {
        self.slots.push(rect);
        self.pending.push(Box::new(w));
        self
    }
}

impl Widget for Place {
    fn on_insert(&mut self, cx: &mut InsertCtx<'_>) {
        for w in self.pending.drain(..) {
            cx.add_child_boxed(w);
        }
    }

    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        for (c, r) in cx.children().iter().zip(self.slots.clone()) {
            cx.layout_child(*c, BoxConstraints::tight(r.size()));
            cx.place_child(*c, r.min);
        }
        bc.max
    }

    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let r = cx.rect();
        cx.painter().fill_rect(r, self.background);
    }

    fn accepts_pointer(&self) -> bool {
        false
    }
}

/// A button that emits `Clicked` on a click (stand-in for the real Button,
/// which lives on another branch).
pub struct ClickTarget;

impl Widget for ClickTarget {
    fn layout(&mut self, _cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        bc.constrain(Size::new(80.0, 30.0))
    }

    fn on_pointer(&mut self, cx: &mut EventCtx<'_>, event: &PointerEvent) {
        if let PointerEventKind::Click(PointerButton::Primary) = event.kind {
            cx.emit(Action::Clicked);
            cx.set_handled();
        }
    }

    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let r = cx.rect();
        cx.painter()
            .fill_rounded_rect(r, 4.0, Color::from_rgb_u32(0x30506a));
    }

    fn accepts_pointer(&self) -> bool {
        true
    }

    fn accepts_focus(&self) -> bool {
        true
    }
}

/// A fixed-size row that paints a label-like bar (content for scroll tests).
pub struct Row {
    pub height: f32,
    pub index: usize,
    pub focusable: bool,
    /// Handles `Down` itself (like a button that shows its pressed state).
    pub eats_down: bool,
    text: Option<diegetic::CachedText>,
}

impl Row {
    pub fn new(index: usize, height: f32) -> Self {
        Self {
            height,
            index,
            focusable: false,
            eats_down: false,
            text: Some(diegetic::CachedText::new(
                format!("Log entry {index:02}  ·  sector {}", index * 7 % 13),
                diegetic::TextStyle::sized(16.0).with_wrap(diegetic::render::TextWrap::None),
            )),
        }
    }

    pub fn focusable(mut self) -> Self {
        self.focusable = true;
        self
    }

    pub fn eating_down(mut self) -> Self {
        self.eats_down = true;
        self
    }
}

impl Widget for Row {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        if let Some(t) = &mut self.text {
            t.layout(cx.text(), f32::INFINITY);
        }
        bc.constrain(Size::new(bc.min.width.max(100.0), self.height))
    }

    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let theme = diegetic_widgets::Theme::dark();
        let r = cx.rect();
        let focused = cx.is_focused();
        let hovered = cx.is_hovered();
        let p = cx.painter();
        let fill = if focused || hovered {
            theme.surface_hover
        } else if self.index.is_multiple_of(2) {
            theme.surface
        } else {
            theme.popup
        };
        p.fill_rect(r.inflate(-1.0), fill);
        if let Some(l) = self.text.as_ref().and_then(|t| t.current_layout()) {
            let y = (r.center().y - l.size().height / 2.0).round();
            p.draw_text(l, Vec2::new(r.min.x + 10.0, y), theme.text);
        }
        if focused {
            p.stroke_rect(r.inflate(-2.0), 2.0, theme.focus_ring);
        }
    }

    fn on_pointer(&mut self, cx: &mut EventCtx<'_>, event: &PointerEvent) {
        match event.kind {
            PointerEventKind::Click(PointerButton::Primary) => {
                cx.emit(Action::Selected(self.index));
                cx.set_handled();
            }
            PointerEventKind::Down(_) if self.eats_down => cx.set_handled(),
            _ => {}
        }
    }

    fn accepts_pointer(&self) -> bool {
        true
    }

    fn accepts_focus(&self) -> bool {
        self.focusable
    }
}

/// Renders the harness and compares with `tests/golden/<name>.png` (see
/// `diegetic::testing::golden`).
#[track_caller]
pub fn check_golden(name: &str, h: &mut Harness) {
    h.render();
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("tests/golden/{name}.png"));
    assert_golden(h.canvas(), path);
}

/// Whether `inner` lies inside `outer` (with a small float slack).
pub fn inside(inner: Rect, outer: Rect) -> bool {
    inner.min.x >= outer.min.x - 0.01
        && inner.min.y >= outer.min.y - 0.01
        && inner.max.x <= outer.max.x + 0.01
        && inner.max.y <= outer.max.y + 0.01
}

pub fn canvas_rect(h: &Harness) -> Rect {
    Rect::from_origin_size(Vec2::ZERO, h.ui().canvas_size())
}
