//! `render` section: a real `Ui` on a 1024×1024 canvas with ~500 widgets
//! (16 panels of 15 buttons with labels and 16 text labels): full redraw vs
//! one `Pixmap::fill` (the panels say where they are opaque, so the
//! repaint does not clear under them), the frame after one button's hover change, an idle
//! frame, and glyph rasterizations when unchanged text is drawn again.

use std::cell::RefCell;

use diegetic::glam::Vec2;
use diegetic::{
    BoxConstraints, CachedText, Color, LayoutCtx, PaintCtx, PointerId, PointerInput, Rect, Size,
    TextAlign, TextStyle, Ui, Widget,
};

use crate::alloc_counter::allocations;
use diegetic_benches::{interleaved, median, time};

const SIDE: u32 = 1024;
const BG: Color = Color::rgb(20, 22, 28);
/// Interleaved timing rounds.
const ROUNDS: usize = 41;
/// Fills of the baseline a round (one is short next to a redraw).
const FILLS: usize = 4;
/// Hover frames a round (even: the round ends where it began).
const HOVER_FRAMES: usize = 10;

/// Places children at fixed local rects; paints a rounded, outlined panel
/// (the root paints nothing: the background clear is its backdrop).
struct Panel {
    kids: Vec<Rect>,
    visible: bool,
}

impl Widget for Panel {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        for (i, c) in cx.children().into_iter().enumerate() {
            let r = self.kids.get(i).copied().unwrap_or(Rect::ZERO);
            cx.layout_child(c, BoxConstraints::tight(r.size()));
            cx.place_child(c, r.min);
        }
        bc.max
    }
    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        if self.visible {
            let r = cx.rect();
            let p = cx.painter();
            p.fill_rounded_rect(r, 8.0, Color::from_rgb_u32(0x1f2430));
            p.stroke_rounded_rect(r, 8.0, 1.0, Color::from_rgb_u32(0x3a4256));
        }
    }

    /// The opaque fill inside its 8-texel corners: no clear needed there.
    fn opaque_rect(&self, rect: Rect) -> Option<Rect> {
        self.visible.then(|| rect.inflate(-8.0))
    }

    fn accepts_pointer(&self) -> bool {
        false
    }
}

/// A hoverable button with a centred label.
struct Button {
    label: CachedText,
}

impl Widget for Button {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        let _ = self.label.measure(cx.text(), bc.max.width);
        bc.max
    }
    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let r = cx.rect();
        let bg = if cx.is_hovered() { 0x3d63dd } else { 0x2b3142 };
        let layout = self.label.layout(cx.text(), r.width());
        let p = cx.painter();
        p.fill_rounded_rect(r, 4.0, Color::from_rgb_u32(bg));
        p.draw_text(
            layout,
            r.min + Vec2::new(0.0, -1.0),
            Color::from_rgb_u32(0xf0f2f8),
        );
    }
    fn accepts_pointer(&self) -> bool {
        true
    }
}

/// A text label.
struct Label {
    text: CachedText,
}

impl Widget for Label {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        let _ = self.text.measure(cx.text(), bc.max.width);
        bc.max
    }
    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let r = cx.rect();
        let layout = self.text.layout(cx.text(), r.width());
        cx.painter()
            .draw_text(layout, r.min, Color::from_rgb_u32(0xa0a8b8));
    }

    fn accepts_pointer(&self) -> bool {
        false
    }
}

/// The UI and the rect of its first button.
fn build() -> (Ui, Rect) {
    let mut ui = Ui::new(Size::new(SIDE as f32, SIDE as f32));
    ui.set_background(BG);
    let panels: Vec<Rect> = (0..16)
        .map(|p| {
            let (px, py) = ((p % 4) as f32 * 256.0 + 4.0, (p / 4) as f32 * 256.0 + 4.0);
            Rect::new(px, py, 248.0, 248.0)
        })
        .collect();
    let root = ui.set_root(Panel {
        kids: panels,
        visible: false,
    });
    let btn = TextStyle::sized(14.0).with_align(TextAlign::Center);
    let lbl = TextStyle::sized(12.0);
    let mut kids = Vec::new();
    for i in 0..15 {
        kids.push(Rect::new(8.0, 8.0 + i as f32 * 16.0, 110.0, 14.0));
    }
    for i in 0..16 {
        kids.push(Rect::new(126.0, 8.0 + i as f32 * 15.0, 116.0, 14.0));
    }
    for p in 0..16 {
        let Ok(panel) = ui.add_child(
            root,
            Panel {
                kids: kids.clone(),
                visible: true,
            },
        ) else {
            continue;
        };
        for i in 0..15 {
            let label = CachedText::new(format!("Button {i}"), btn);
            let _ = ui.add_child(panel, Button { label });
        }
        for i in 0..16 {
            let text = CachedText::new(format!("Label {p}.{i} value"), lbl);
            let _ = ui.add_child(panel, Label { text });
        }
    }
    ui.update();
    let first = ui
        .children(root)
        .first()
        .and_then(|p| ui.children(*p).first())
        .and_then(|b| ui.rect(*b))
        .unwrap_or(Rect::ZERO);
    (ui, first)
}

pub fn run() {
    let (mut ui, button) = build();
    ui.render(); // first frame: allocates the canvas, warms the glyph cache
    let raster_before = ui.text().rasterizations();
    ui.request_full_repaint();
    ui.render();
    let rerender_raster = ui.text().rasterizations() - raster_before;

    let mut pixmap = tiny_skia::Pixmap::new(SIDE, SIDE).expect("pixmap");
    // Hover one button, then move off it onto the panel: each frame repaints
    // exactly one button's hover change.
    let on = button.center();
    let off = Vec2::new(button.max.x + 4.0, button.center().y);
    let mut hovered = false;
    let mut hover_px = 0u64;
    let mut hover_allocs = 0u64;
    let mut frames = 0u64;
    // Both the full redraw and the hover frames drive the one `Ui`.
    let ui = RefCell::new(ui);
    let rounds = interleaved(
        ROUNDS,
        &mut [
            &mut |_| {
                time(|| {
                    for _ in 0..FILLS {
                        pixmap.fill(tiny_skia::Color::from_rgba8(20, 22, 28, 255));
                    }
                }) / FILLS as f64
            },
            &mut |_| {
                let mut ui = ui.borrow_mut();
                time(|| {
                    ui.request_full_repaint();
                    ui.render();
                })
            },
            &mut |_| {
                let mut ui = ui.borrow_mut();
                time(|| {
                    for _ in 0..HOVER_FRAMES {
                        hovered = !hovered;
                        let at = if hovered { on } else { off };
                        ui.pointer_event(PointerId::MOUSE, PointerInput::Move, at);
                        let a0 = allocations();
                        let damage = ui.render();
                        hover_allocs += allocations() - a0;
                        hover_px = hover_px.max(damage.iter().map(|r| r.area()).sum());
                        frames += 1;
                    }
                }) / HOVER_FRAMES as f64
            },
        ],
    );
    let mut ui = ui.into_inner();
    let hover_px = hover_px as f64 / f64::from(SIDE * SIDE);

    // Idle frame: nothing changed.
    ui.render();
    let a0 = allocations();
    let idle_damage = ui.render().len();
    let idle_allocs = allocations() - a0;
    let idle_ns = median(
        (0..101)
            .map(|_| {
                time(|| {
                    ui.render();
                })
            })
            .collect(),
    ) * 1e9;
    let (fill, full_ns) = (rounds.median(0) * 1e9, rounds.median(1) * 1e9);

    println!("full_redraw_ms: {:.3}", full_ns / 1e6);
    rounds.ratio(1, 0).print("full_redraw_vs_fill", 2);
    rounds.ratio(2, 1).print("hover_repaint_ratio", 4);
    println!("hover_repaint_pixel_fraction: {:.5}", hover_px);
    println!("idle_frame_ns: {idle_ns:.0}");
    println!("idle_frame_allocs: {idle_allocs}");
    println!("idle_frame_damage_rects: {idle_damage}");
    println!("text_rerender_rasterizations: {rerender_raster}");
    println!(
        "hover_frame_allocs_per_frame: {:.2}",
        hover_allocs as f64 / frames.max(1) as f64
    );
    println!("fill_ms: {:.3}", fill / 1e6);
    println!("widgets: {}", ui.len());
    crate::text_shape::run();
}
