//! Idle is free: painting nothing, and steady-state repaints of cached content,
//! make no heap allocation (counted with a global allocator).

use crate::alloc_counter;
use alloc_counter::allocations;

use diegetic::Rect;
use diegetic::glam::Vec2;
use diegetic::render::{
    Canvas, Color, DirtyRegion, ImageData, ImageQuality, PaintScratch, Painter, PixelRect,
    TextLayout, TextStyle, TextSystem,
};

fn scene(p: &mut Painter<'_>, label: &TextLayout, image: &ImageData) {
    p.fill_rect(
        Rect::new(0.0, 0.0, 200.0, 100.0),
        Color::from_rgb_u32(0x202430),
    );
    p.push_clip(Rect::new(10.0, 10.0, 150.0, 80.0));
    p.fill_rounded_rect(
        Rect::new(12.0, 12.0, 120.0, 30.0),
        6.0,
        Color::from_rgb_u32(0x3d63dd),
    );
    p.stroke_rounded_rect(Rect::new(12.0, 12.0, 120.0, 30.0), 6.0, 1.5, Color::WHITE);
    p.fill_circle(
        Vec2::new(150.0, 60.0),
        12.0,
        Color::from_rgba_u32(0x47d18cc0),
    );
    p.draw_text(label, Vec2::new(20.0, 18.0), Color::WHITE);
    p.draw_image(
        image,
        Rect::new(20.0, 50.0, 40.0, 30.0),
        ImageQuality::Bilinear,
    );
    p.pop_clip();
}

#[test]
fn idle_and_cached_repaints_allocate_nothing() {
    let mut text = TextSystem::new();
    let label = text.layout("Start game", &TextStyle::sized(14.0), f32::INFINITY);
    let image = ImageData::from_straight_rgba(2, 2, &[255; 16]).expect("image");
    let mut canvas = Canvas::new(200, 100).expect("canvas");
    let mut scratch = PaintScratch::new();
    let damage = PixelRect::new(5, 5, 150, 60);
    // Warm-up: glyph cache, scratch buffer.
    canvas.repaint_rect(damage, Color::BLACK, &mut text, &mut scratch, |p| {
        scene(p, &label, &image)
    });
    let warm = canvas.pixels().to_vec();

    // An idle frame: no damage, so no repaint and no upload.
    let region = DirtyRegion::new(200, 100);
    let before = allocations();
    for r in region.rects() {
        canvas.repaint_rect(*r, Color::BLACK, &mut text, &mut scratch, |p| {
            scene(p, &label, &image)
        });
    }
    {
        let _idle = canvas.painter(&mut text, &mut scratch.masks);
    }
    assert_eq!(allocations() - before, 0, "idle frame allocated");
    assert_eq!(canvas.pixels(), &warm[..], "idle frame wrote pixels");

    // Steady-state repaint of cached content (text, shapes, image, clips).
    let before = allocations();
    canvas.repaint_rect(damage, Color::BLACK, &mut text, &mut scratch, |p| {
        scene(p, &label, &image)
    });
    canvas.repaint_rect_in_place(damage, Color::BLACK, &mut text, &mut scratch.masks, |p| {
        scene(p, &label, &image)
    });
    assert_eq!(allocations() - before, 0, "cached repaint allocated");
    assert_eq!(canvas.pixels(), &warm[..]);
}
