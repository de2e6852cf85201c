//! Every bounded cache driven past its bound (see the crate docs, "Memory
//! bounds"): what it holds stays under the bound, and what is drawn is the
//! same as with a cache large enough never to evict — and the incremental
//! canvas still equals a full repaint.

#![allow(clippy::unwrap_used, reason = "tests fail loudly on purpose")]

use std::f32::consts::PI;

use diegetic::glam::Vec2;
use diegetic::render::{ArcPath, CacheLimits, PaintScratch};
use diegetic::{
    AnimCtx, BoxConstraints, CachedText, Canvas, Color, LayoutCtx, PaintCtx, PixelRect, Rect, Size,
    TextStyle, TextSystem, Ui, Widget, WidgetId,
};
use diegetic_widgets::{Column, CurvedLabel, Label};

use crate::heap_counter;

/// Text in several scripts the default font covers, so every character is
/// a distinct glyph.
const MIXED: &str = "Grüße ΑΒΓΔ ЖЗИЙ אבגד ابتث ĀĂĄĆ 0123 {}[]~ ßøæ";

fn tiny_limits() -> CacheLimits {
    CacheLimits {
        glyph_bytes: 24 * 1024,
        outline_bytes: 8 * 1024,
        paint_scratch_bytes: 16 * 1024,
        damage_rects: 4,
        paint_parts: 3,
    }
}

/// Asserts the UI's incremental canvas equals a full repaint of its state.
fn assert_partial_equals_full(ui: &mut Ui) {
    let mut full = Canvas::default();
    ui.render_full_into(&mut full);
    assert!(
        ui.canvas().pixels() == full.pixels(),
        "incremental canvas differs from a full repaint"
    );
}

fn label_ui(limits: Option<CacheLimits>) -> (Ui, WidgetId) {
    let mut ui = Ui::new(Size::new(400.0, 300.0));
    ui.set_background(Color::from_rgb_u32(0x101418));
    if let Some(l) = limits {
        ui.set_cache_limits(l);
    }
    let root = ui.set_root(Column::new());
    let label = ui.add_child(root, Label::new(MIXED)).unwrap();
    (ui, label)
}

fn set_label(ui: &mut Ui, id: WidgetId, text: &str, size: f32) {
    let mut w = ui.widget_mut(id).unwrap();
    let l = w.downcast_mut::<Label>().unwrap();
    l.set_text(text);
    l.set_size(size);
}

#[test]
fn glyph_cache_stays_within_its_budget_and_draws_the_same() {
    let limits = tiny_limits();
    let (mut small, a) = label_ui(Some(limits));
    let (mut big, b) = label_ui(None);
    for step in 0..60 {
        // A size that animates: every frame new (glyph, size) keys.
        let size = 9.0 + step as f32 * 0.7;
        let text = &MIXED[..MIXED.char_indices().nth(10 + step % 30).unwrap().0];
        set_label(&mut small, a, text, size);
        set_label(&mut big, b, text, size);
        small.render();
        big.render();
        assert!(
            small.canvas().pixels() == big.canvas().pixels(),
            "step {step}"
        );
        let u = small.cache_usage();
        // The budget, plus the one glyph kept while it is drawn (at most
        // ~70 texels square here).
        assert!(u.glyph_bytes <= limits.glyph_bytes + 8 * 1024, "{u:?}");
        // The text masks: their own budget of the same size, plus the one
        // being drawn (at most 64 KiB and its key).
        assert!(u.text_mask_bytes <= limits.glyph_bytes + 66 * 1024, "{u:?}");
        if step % 10 == 0 {
            assert_partial_equals_full(&mut small);
        }
    }
    let u = small.cache_usage();
    assert!(u.glyph_evictions > 0, "the budget was exceeded: {u:?}");
    assert!(big.cache_usage().glyph_evictions == 0);
    assert!(big.cache_usage().glyph_bytes > 4 * limits.glyph_bytes);
    assert!(
        big.cache_usage().text_mask_bytes > 2 * limits.glyph_bytes,
        "every size drawn kept its mask: {:?}",
        big.cache_usage()
    );
    // Lowering the budget later evicts down to it at once.
    let mut lower = big.cache_limits();
    lower.glyph_bytes = 4096;
    big.set_cache_limits(lower);
    assert!(big.cache_usage().glyph_bytes <= 4096 + 8 * 1024);
    big.request_full_repaint();
    big.render();
    assert!(small.canvas().pixels() == big.canvas().pixels());
}

#[test]
fn text_system_budget_applies_to_direct_drawing() {
    let mut ts = TextSystem::new();
    let limits = CacheLimits {
        glyph_bytes: 8 * 1024,
        ..CacheLimits::default()
    };
    ts.set_cache_limits(&limits);
    let mut reference = TextSystem::new();
    let mut a = Canvas::new(300, 120).unwrap();
    let mut b = Canvas::new(300, 120).unwrap();
    let mut scratch = PaintScratch::new();
    for size in [11.0, 17.5, 23.0, 31.0, 11.0] {
        let style = TextStyle::sized(size);
        let la = ts.layout(MIXED, &style, 290.0);
        let lb = reference.layout(MIXED, &style, 290.0);
        let all = PixelRect::new(0, 0, 300, 120);
        a.repaint_rect(all, Color::BLACK, &mut ts, &mut scratch, |p| {
            p.draw_text(&la, Vec2::new(4.0, 4.0), Color::WHITE)
        });
        b.repaint_rect(all, Color::BLACK, &mut reference, &mut scratch, |p| {
            p.draw_text(&lb, Vec2::new(4.0, 4.0), Color::WHITE)
        });
        assert!(a.pixels() == b.pixels(), "size {size}");
        assert!(ts.cached_glyph_bytes() <= 8 * 1024 + 4096);
    }
    assert!(ts.glyph_evictions() > 0);
    // Drawn again after eviction, the glyphs were rasterized again.
    assert!(ts.rasterizations() > reference.rasterizations());
}

#[test]
fn outline_cache_stays_within_its_budget_and_draws_the_same() {
    let limits = tiny_limits();
    let build = |limits: Option<CacheLimits>| {
        let mut ui = Ui::new(Size::new(300.0, 300.0));
        if let Some(l) = limits {
            ui.set_cache_limits(l);
        }
        let root = ui.set_root(Column::new());
        let id = ui
            .add_child(
                root,
                CurvedLabel::new(MIXED, ArcPath::new(Vec2::new(150.0, 150.0), 120.0, -PI, PI))
                    .with_font_size(18.0)
                    .with_size(Size::new(300.0, 300.0)),
            )
            .unwrap();
        (ui, id)
    };
    let (mut small, _) = build(Some(limits));
    let (mut big, _) = build(None);
    small.render();
    big.render();
    assert!(small.canvas().pixels() == big.canvas().pixels());
    let (n_small, bytes_small) = small.text().cached_outlines();
    let (n_big, bytes_big) = big.text().cached_outlines();
    assert!(
        bytes_big > limits.outline_bytes,
        "the text needs more: {bytes_big}"
    );
    assert!(n_small < n_big);
    // One outline of this font is well under 2 KiB.
    assert!(bytes_small <= limits.outline_bytes + 2048, "{bytes_small}");
    small.request_full_repaint();
    small.render();
    assert!(small.canvas().pixels() == big.canvas().pixels());
    assert_partial_equals_full(&mut small);
}

/// Paints a full-size gradient of stripes whose phase moves each frame.
struct Stripes {
    phase: u32,
}

impl Widget for Stripes {
    fn layout(&mut self, _cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        bc.constrain(Size::new(f32::INFINITY, f32::INFINITY))
    }
    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let r = cx.rect();
        let p = cx.painter();
        for i in 0..40u32 {
            let y = r.min.y + i as f32 * 19.0 + (self.phase % 19) as f32;
            let c = Color::from_rgb_u32(0x203040 + (i * 0x0b0705 + self.phase * 0x010203));
            p.fill_rect(
                Rect::new(r.min.x + i as f32 * 3.5, y, r.width() * 0.8, 9.5),
                c,
            );
        }
    }
}

#[test]
fn paint_scratch_stays_within_its_limit_and_paints_the_same() {
    let limits = CacheLimits {
        paint_scratch_bytes: 32 * 1024,
        ..CacheLimits::default()
    };
    let build = |limits: Option<CacheLimits>| {
        let mut ui = Ui::new(Size::new(700.0, 600.0));
        if let Some(l) = limits {
            ui.set_cache_limits(l);
        }
        let root = ui.set_root(Column::new());
        // Damage a large part of the canvas but not all of it (the whole
        // canvas is painted in place, without the scratch target).
        let boxed = diegetic_widgets::SizedBox::new(600.0, 500.0).with_child(Stripes { phase: 0 });
        let inner = ui.add_child(root, boxed).unwrap();
        let id = ui.children(inner)[0];
        ui.render();
        (ui, id)
    };
    let (mut small, a) = build(Some(limits));
    let (mut big, b) = build(None);
    for phase in 1..6 {
        for (ui, id) in [(&mut small, a), (&mut big, b)] {
            let mut w = ui.widget_mut(id).unwrap();
            w.downcast_mut::<Stripes>().unwrap().phase = phase;
            w.request_paint();
            let rects = ui.render().to_vec();
            assert!(rects.iter().any(|r| r.area() * 4 > 32 * 1024), "{rects:?}");
        }
        assert!(
            small.canvas().pixels() == big.canvas().pixels(),
            "phase {phase}"
        );
        let u = small.cache_usage();
        assert!(u.paint_scratch_bytes <= 32 * 1024, "{u:?}");
        assert!(big.cache_usage().paint_scratch_bytes > 32 * 1024);
        assert_partial_equals_full(&mut small);
    }
    // The painter's scratch is bounded by construction: path masks, the
    // edges of 8 rounded shapes, 4 flat-background tables, the 2 MiB arena
    // of texts blended over a flat background and its index.
    assert!(small.cache_usage().mask_bytes <= (256 + 16 + 8 * 64 + 4 + 2048 + 128) * 1024);
}

#[test]
fn pending_damage_is_bounded_when_the_ui_is_not_rendered() {
    let limits = tiny_limits();
    let mut ui = Ui::new(Size::new(500.0, 400.0));
    ui.set_cache_limits(limits);
    let root = ui.set_root(Column::new());
    let labels: Vec<WidgetId> = (0..20)
        .map(|i| ui.add_child(root, Label::new(format!("line {i}"))).unwrap())
        .collect();
    ui.render();
    // Hours of updates (text changes move everything below) with nobody
    // rendering: the pending damage keeps at most `damage_rects` rects.
    for round in 0..200 {
        let id = labels[round % labels.len()];
        let text = "x".repeat(round % 7 + 1) + "\nmore";
        ui.widget_mut(id)
            .unwrap()
            .downcast_mut::<Label>()
            .unwrap()
            .set_text(if round % 2 == 0 { &text } else { "short" });
        ui.update();
        assert!(ui.cache_usage().damage_rects <= limits.damage_rects);
    }
    ui.render();
    assert_partial_equals_full(&mut ui);
}

/// Blinks a small part of itself each animation frame
/// (`request_paint_rect`), like a caret.
struct Blinker {
    frames: u32,
}

impl Widget for Blinker {
    fn layout(&mut self, _cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        bc.constrain(Size::new(40.0, 20.0))
    }
    fn on_anim_frame(&mut self, cx: &mut AnimCtx<'_>, _dt: f32) {
        self.frames += 1;
        cx.request_paint_rect(Rect::new(4.0, 4.0, 6.0, 12.0));
        cx.request_anim_frame();
    }
    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let r = cx.rect();
        let p = cx.painter();
        p.fill_rect(r, Color::from_rgb_u32(0x334455));
        let on = Color::from_rgb_u32(0x10_00_00 * (self.frames % 15 + 1));
        p.fill_rect(Rect::new(r.min.x + 4.0, r.min.y + 4.0, 6.0, 12.0), on);
    }
}

#[test]
fn pending_partial_repaints_are_bounded_and_stay_exact() {
    let limits = tiny_limits();
    let mut ui = Ui::new(Size::new(300.0, 300.0));
    ui.set_cache_limits(limits);
    let root = ui.set_root(Column::new());
    let blinkers: Vec<WidgetId> = (0..10)
        .map(|_| ui.add_child(root, Blinker { frames: 0 }).unwrap())
        .collect();
    for &b in &blinkers {
        ui.widget_mut(b).unwrap().request_anim_frame();
    }
    ui.render();
    for frame in 0..30 {
        ui.advance(0.016);
        assert!(ui.cache_usage().paint_parts <= limits.paint_parts);
        if frame % 3 == 0 {
            ui.render();
            assert_partial_equals_full(&mut ui);
            assert_eq!(ui.cache_usage().paint_parts, 0);
        }
    }
}

#[test]
fn a_text_block_keeps_one_layout_whatever_it_showed() {
    let ts = TextSystem::new();
    let mut text = CachedText::new("", TextStyle::sized(16.0));
    let long: String = MIXED.repeat(3);
    let churn = |text: &mut CachedText| {
        for i in 0..500 {
            let n = long
                .char_indices()
                .nth(i % 140)
                .map_or(long.len(), |(b, _)| b);
            text.set_text(&long[..n]);
            text.layout(&ts, 60.0 + (i % 9) as f32 * 20.0);
        }
        text.set_text(&long);
        text.layout(&ts, 120.0);
    };
    // Warm up with the longest text and widest layout it will show, and
    // once through every prefix: the shaper's per-font plan cache (one plan
    // per script and direction met, shared by all text) fills then.
    text.set_text(&long);
    text.layout(&ts, 120.0);
    churn(&mut text);
    let before = heap_counter::live_bytes();
    churn(&mut text);
    let grown = heap_counter::live_bytes() - before;
    // One shaping and one layout, whatever came before.
    assert!(grown <= 0, "the text block grew by {grown} bytes");
    assert_eq!(text.layout_count(), 1003);
}

#[test]
fn widget_churn_keeps_memory_at_the_peak_tree() {
    // Arena slots, paint order, hit index and accessibility buffers are
    // proportional to the widgets alive at the busiest moment: a second
    // cycle of the same size allocates nothing that stays.
    let mut ui = Ui::new(Size::new(800.0, 600.0));
    let root = ui.set_root(Column::new());
    let cycle = |ui: &mut Ui| {
        let ids: Vec<WidgetId> = (0..3000)
            .map(|i| ui.add_child(root, Label::new(format!("{i}"))).unwrap())
            .collect();
        ui.render();
        let _ = ui.accessibility_update();
        for id in ids {
            ui.remove(id).unwrap();
        }
        ui.render();
        let _ = ui.accessibility_update();
    };
    cycle(&mut ui);
    let after_one = heap_counter::live_bytes();
    for _ in 0..3 {
        cycle(&mut ui);
    }
    let grown = heap_counter::live_bytes() - after_one;
    assert!(grown < 64 * 1024, "churn grew the heap by {grown} bytes");
}
