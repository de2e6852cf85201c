//! `render` section: full redraw vs one fill, partial repaint of one hover,
//! idle frame, text re-render rasterizations. Standalone render layer (no
//! widget tree yet): ~500 widgets are a flat list of primitives with bounds.

use std::time::Instant;

use diegetic::Rect;
use diegetic::glam::Vec2;
use diegetic::render::{
    Canvas, Color, DirtyRegion, PaintScratch, Painter, PixelRect, TextAlign, TextLayout, TextStyle,
    TextSystem,
};

use crate::alloc_counter::allocations;

const SIDE: u32 = 1024;
const BG: Color = Color::rgb(20, 22, 28);

struct Widget {
    bounds: Rect,
    kind: Kind,
    hovered: bool,
}

enum Kind {
    Panel,
    Button(TextLayout),
    Label(TextLayout),
}

fn build(text: &TextSystem) -> Vec<Widget> {
    let mut w = Vec::new();
    let btn = TextStyle::sized(14.0).with_align(TextAlign::Center);
    let lbl = TextStyle::sized(12.0);
    // 16 panels, each with 15 buttons and 16 labels: 16 * 32 = 512 widgets.
    for p in 0..16 {
        let (px, py) = ((p % 4) as f32 * 256.0 + 4.0, (p / 4) as f32 * 256.0 + 4.0);
        w.push(Widget {
            bounds: Rect::new(px, py, 248.0, 248.0),
            kind: Kind::Panel,
            hovered: false,
        });
        for i in 0..15 {
            let r = Rect::new(px + 8.0, py + 8.0 + i as f32 * 16.0, 110.0, 14.0);
            let l = text.layout(&format!("Button {i}"), &btn, r.width());
            w.push(Widget {
                bounds: r,
                kind: Kind::Button(l),
                hovered: false,
            });
        }
        for i in 0..16 {
            let r = Rect::new(px + 126.0, py + 8.0 + i as f32 * 15.0, 116.0, 14.0);
            let l = text.layout(&format!("Label {p}.{i} value"), &lbl, r.width());
            w.push(Widget {
                bounds: r,
                kind: Kind::Label(l),
                hovered: false,
            });
        }
    }
    w
}

fn paint(p: &mut Painter<'_>, widgets: &[Widget]) {
    for w in widgets {
        if !p.is_visible(w.bounds) {
            continue;
        }
        match &w.kind {
            Kind::Panel => {
                p.fill_rounded_rect(w.bounds, 8.0, Color::from_rgb_u32(0x1f2430));
                p.stroke_rounded_rect(w.bounds, 8.0, 1.0, Color::from_rgb_u32(0x3a4256));
            }
            Kind::Button(l) => {
                let bg = if w.hovered { 0x3d63dd } else { 0x2b3142 };
                p.fill_rounded_rect(w.bounds, 4.0, Color::from_rgb_u32(bg));
                p.draw_text(
                    l,
                    w.bounds.min + Vec2::new(0.0, -1.0),
                    Color::from_rgb_u32(0xf0f2f8),
                );
            }
            Kind::Label(l) => p.draw_text(l, w.bounds.min, Color::from_rgb_u32(0xa0a8b8)),
        }
    }
}

fn median_ns(mut f: impl FnMut(), runs: usize) -> f64 {
    let mut t: Vec<f64> = (0..runs)
        .map(|_| {
            let s = Instant::now();
            f();
            s.elapsed().as_nanos() as f64
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[runs / 2]
}

pub fn run() {
    let mut text = TextSystem::new();
    let mut widgets = build(&text);
    let mut canvas = Canvas::new(SIDE, SIDE).expect("canvas");
    let mut scratch = PaintScratch::new();
    let full = PixelRect::new(0, 0, SIDE, SIDE);

    let mut pixmap = tiny_skia::Pixmap::new(SIDE, SIDE).expect("pixmap");
    let fill = median_ns(
        || pixmap.fill(tiny_skia::Color::from_rgba8(20, 22, 28, 255)),
        31,
    );

    let mut redraw = || {
        canvas.repaint_rect_in_place(full, BG, &mut text, &mut scratch.masks, |p| {
            paint(p, &widgets)
        });
    };
    redraw(); // warm the glyph cache
    let full_ns = median_ns(&mut redraw, 15);
    let raster_before = text.rasterizations();
    canvas.repaint_rect_in_place(full, BG, &mut text, &mut scratch.masks, |p| {
        paint(p, &widgets)
    });
    let rerender_raster = text.rasterizations() - raster_before;

    // Hover one button: its bounds become damage; repaint through scratch.
    let mut region = DirtyRegion::new(SIDE, SIDE);
    let hover_ns = median_ns(
        || {
            widgets[1].hovered = !widgets[1].hovered;
            region.add(widgets[1].bounds);
            for r in region.rects() {
                canvas.repaint_rect(*r, BG, &mut text, &mut scratch, |p| paint(p, &widgets));
            }
            region.clear();
        },
        51,
    );
    region.add(widgets[1].bounds);
    let hover_px = region.area() as f64 / f64::from(SIDE * SIDE);
    region.clear();

    // Idle frame: empty damage.
    let a0 = allocations();
    for r in region.rects() {
        canvas.repaint_rect(*r, BG, &mut text, &mut scratch, |p| paint(p, &widgets));
    }
    let idle_allocs = allocations() - a0;
    let idle_ns = median_ns(
        || {
            for r in region.rects() {
                canvas.repaint_rect(*r, BG, &mut text, &mut scratch, |p| paint(p, &widgets));
            }
        },
        101,
    );

    println!("full_redraw_ms: {:.3}", full_ns / 1e6);
    println!("full_redraw_vs_fill: {:.2}", full_ns / fill);
    println!("hover_repaint_ratio: {:.4}", hover_ns / full_ns);
    println!("hover_repaint_pixel_fraction: {:.5}", hover_px);
    println!("idle_frame_ns: {idle_ns:.0}");
    println!("idle_frame_allocs: {idle_allocs}");
    println!("text_rerender_rasterizations: {rerender_raster}");
    println!("widgets: {}", widgets.len());
}
