//! Idle is free, through a real `Ui`: a frame in which nothing changed returns
//! no damage, paints nothing, leaves every texel alone and makes no heap
//! allocation; re-rendering unchanged text rasterizes no glyph.

use crate::alloc_counter;
use crate::common::Counter;
use alloc_counter::allocations;

use diegetic::glam::Vec2;
use diegetic::{
    BoxConstraints, CachedText, Color, LayoutCtx, PaintCtx, PointerId, PointerInput, Rect, Size,
    TextStyle, Ui, Widget,
};

/// A column of children at fixed rects; paints a panel.
struct Column {
    kids: Vec<Rect>,
    paints: Counter,
}

impl Widget for Column {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        for (i, c) in cx.children().into_iter().enumerate() {
            let r = self.kids.get(i).copied().unwrap_or(Rect::ZERO);
            cx.layout_child(c, BoxConstraints::tight(r.size()));
            cx.place_child(c, r.min);
        }
        bc.max
    }
    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        self.paints.set(self.paints.get() + 1);
        let r = cx.rect();
        cx.painter()
            .fill_rounded_rect(r, 6.0, Color::from_rgb_u32(0x1f2430));
    }

    fn accepts_pointer(&self) -> bool {
        false
    }
}

/// A hoverable button with a text label.
struct Button {
    label: CachedText,
    paints: Counter,
}

impl Widget for Button {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        let _ = self.label.measure(cx.text(), bc.max.width);
        bc.max
    }
    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        self.paints.set(self.paints.get() + 1);
        let r = cx.rect();
        let bg = if cx.is_hovered() { 0x3d63dd } else { 0x2b3142 };
        let layout = self.label.layout(cx.text(), r.width());
        let p = cx.painter();
        p.fill_rounded_rect(r, 4.0, Color::from_rgb_u32(bg));
        p.draw_text(layout, r.min + Vec2::new(4.0, 2.0), Color::WHITE);
    }
    fn accepts_pointer(&self) -> bool {
        true
    }
}

fn ui(paints: &Counter) -> Ui {
    let mut ui = Ui::new(Size::new(160.0, 100.0));
    ui.set_background(Color::rgb(8, 10, 14));
    let kids: Vec<Rect> = (0..4)
        .map(|i| Rect::new(10.0, 8.0 + i as f32 * 22.0, 140.0, 18.0))
        .collect();
    let root = ui.set_root(Column {
        kids,
        paints: paints.clone(),
    });
    for i in 0..4 {
        let label = CachedText::new(
            format!("Button {i} — AV"),
            TextStyle::sized(12.0 + i as f32),
        );
        ui.add_child(
            root,
            Button {
                label,
                paints: paints.clone(),
            },
        )
        .expect("child");
    }
    ui
}

#[test]
fn idle_frame_is_free() {
    let paints = Counter::new(0);
    let mut ui = ui(&paints);
    let a0 = allocations();
    assert!(!ui.render().is_empty(), "first frame paints");
    assert!(allocations() > a0, "the counter sees the canvas allocation");
    // Warm up hover once so every buffer has grown to its steady size.
    let on = Vec2::new(20.0, 15.0);
    ui.pointer_event(PointerId::MOUSE, PointerInput::Move, on);
    ui.render();
    ui.pointer_event(PointerId::MOUSE, PointerInput::Leave, Vec2::ZERO);
    ui.render();
    let before = ui.canvas().pixels().to_vec();
    let painted = paints.get();
    let a0 = allocations();
    let damage = ui.render().len();
    let a1 = allocations();
    assert_eq!(damage, 0, "nothing changed: no damage");
    assert_eq!(a1 - a0, 0, "idle frame allocated");
    assert_eq!(paints.get(), painted, "idle frame painted a widget");
    assert_eq!(
        ui.canvas().pixels(),
        &before[..],
        "idle frame changed texels"
    );
    // Many idle frames in a row stay free.
    let a0 = allocations();
    for _ in 0..100 {
        assert!(ui.render().is_empty());
    }
    assert_eq!(allocations() - a0, 0);
}

#[test]
fn needs_paint_says_when_the_next_render_repaints() {
    // A host that renders only when asked must hear of every repaint that
    // is pending, whole-canvas ones included.
    let paints = Counter::new(0);
    let mut ui = ui(&paints);
    assert!(ui.needs_paint(), "first frame");
    ui.render();
    assert!(!ui.needs_paint(), "idle");
    ui.request_full_repaint();
    assert!(
        ui.needs_paint(),
        "after a full-repaint request (a lost texture)"
    );
    assert!(!ui.render().is_empty());
    assert!(!ui.needs_paint());
    ui.set_background(Color::rgb(30, 0, 0));
    assert!(ui.needs_paint(), "after a background change");
    assert!(!ui.render().is_empty());
    ui.set_canvas_size(Size::new(170.0, 100.0));
    assert!(ui.needs_paint(), "after a resize");
    assert!(!ui.render().is_empty());
    assert!(!ui.needs_paint());
}

#[test]
fn steady_hover_repaint_allocates_nothing() {
    let paints = Counter::new(0);
    let mut ui = ui(&paints);
    ui.render();
    let (on, off) = (Vec2::new(20.0, 15.0), Vec2::new(20.0, 37.0));
    for p in [on, off, on, off] {
        ui.pointer_event(PointerId::MOUSE, PointerInput::Move, p);
        ui.render();
    }
    let a0 = allocations();
    for p in [on, off, on, off] {
        ui.pointer_event(PointerId::MOUSE, PointerInput::Move, p);
        assert!(!ui.render().is_empty());
    }
    assert_eq!(allocations() - a0, 0, "hover frames allocated once warm");
}

#[test]
fn unchanged_text_is_never_rasterized_again() {
    let paints = Counter::new(0);
    let mut ui = ui(&paints);
    ui.render();
    let glyphs = ui.text().rasterizations();
    assert!(glyphs > 0, "the first frame rasterized the labels");
    // Hover repaints one button's label; a full repaint redraws all of them.
    ui.pointer_event(PointerId::MOUSE, PointerInput::Move, Vec2::new(20.0, 15.0));
    ui.render();
    ui.request_full_repaint();
    let before = paints.get();
    assert_eq!(ui.render().len(), 1);
    assert_eq!(paints.get() - before, 5, "every widget repainted");
    assert_eq!(
        ui.text().rasterizations(),
        glyphs,
        "re-rendering unchanged text rasterized glyphs"
    );
    // A canvas resize repaints everything at the same text sizes: still cached.
    ui.set_canvas_size(Size::new(170.0, 110.0));
    ui.render();
    assert_eq!(ui.text().rasterizations(), glyphs);
}
