//! The UI texture's mip chain on a real Vulkan device (lavapipe in CI):
//! after a sequence of partial updates (each regenerating only inside its
//! damage) every level is byte-identical to a full regeneration of the
//! final canvas on the GPU, and after every update each level is the CPU
//! reference's downsample (`diegetic::render::mips`) of the level above it
//! within 1/255.
//!
//! Without a Vulkan adapter the test prints a loud SKIP and passes, unless
//! `DIEGETIC_REQUIRE_GPU=1` (set by `.ci/run`), where it fails instead.

mod support;

use diegetic::render::mips::{MipChain, mip_size};
use diegetic::{Canvas, PixelRect};
use diegetic_wgpu_host::{GpuMipTexture, MipUpdate};

use diegetic::glam::Vec2;
use diegetic::{Color, PointerId, PointerInput, ScrollCopy, Size, Ui};
use diegetic_widgets::{Column, Label, ScrollView};

/// Largest allowed difference per channel, in 1/255 steps (the sRGB
/// encoder of the target may round a mean that falls between two bytes
/// either way).
const TOLERANCE: u8 = 1;

/// Odd sizes on purpose: levels drop their last row or column.
const W: u32 = 203;
const H: u32 = 131;

fn fill(canvas: &mut Canvas, rect: PixelRect, texel: impl Fn(u32, u32) -> [u8; 4]) {
    let stride = canvas.stride();
    let r = rect.intersect(&PixelRect::new(0, 0, canvas.width(), canvas.height()));
    for y in r.y..r.bottom() {
        for x in r.x..r.right() {
            let at = y as usize * stride + x as usize * 4;
            canvas.pixels_mut()[at..at + 4].copy_from_slice(&texel(x, y));
        }
    }
}

/// Premultiplied: gradients, a hard checker, translucent and clear patches.
fn picture(x: u32, y: u32) -> [u8; 4] {
    let a: u32 = match (x / 9 + y / 7) % 4 {
        0 => 0,
        1 => 130,
        _ => 255,
    };
    let r = x * 255 / W;
    let g = y * 255 / H;
    let b = if (x + y).is_multiple_of(2) { 240 } else { 10 };
    [r * a / 255, g * a / 255, b * a / 255, a].map(|c| c as u8)
}

/// A canvas holding `bytes` (`w × h` premultiplied RGBA8).
fn canvas_of(bytes: &[u8], w: u32, h: u32) -> Canvas {
    let mut c = Canvas::new(w, h).expect("canvas");
    c.pixels_mut().copy_from_slice(bytes);
    c
}

fn level(gpu: &GpuMipTexture, level: u32) -> Vec<u8> {
    gpu.read_level(level)
        .unwrap_or_else(|e| panic!("read level {level}: {e}"))
        .expect("a level of the chain")
}

/// Each GPU level against the CPU reference's downsample of the level above
/// it (the canvas for level 1): the same inputs, so only the sRGB encoder's
/// rounding may differ. (Against a whole CPU chain the differences would
/// add up level after level.)
fn assert_levels_match(gpu: &GpuMipTexture, canvas: &Canvas, step: &str) {
    assert_eq!(gpu.level_count(), MipChain::new(canvas).level_count());
    let mut above = canvas_of(canvas.pixels(), W, H);
    for l in 1..gpu.level_count() {
        let want = MipChain::new(&above);
        let want = want.level(1).expect("cpu level");
        let got = level(gpu, l);
        let (w, h) = mip_size(W, H, l);
        let worst = want
            .iter()
            .zip(&got)
            .enumerate()
            .max_by_key(|(_, (a, b))| a.abs_diff(**b))
            .map(|(i, (a, b))| (i, a.abs_diff(*b)));
        if let Some((i, d)) = worst {
            let texel = i / 4;
            assert!(
                d <= TOLERANCE,
                "{step}: level {l} texel ({}, {}) channel {} differs by {d}",
                texel % w as usize,
                texel / w as usize,
                i % 4
            );
        }
        above = canvas_of(&got, w, h);
    }
}

#[test]
fn partial_mip_updates_match_a_full_cpu_regeneration() {
    let Some(mut gpu) = support::gpu_or_skip(
        GpuMipTexture::new(W, H),
        "mip-chain GPU-vs-CPU comparison",
        |g| format!("{} levels", g.level_count()),
    ) else {
        return;
    };
    let mut canvas = Canvas::new(W, H).expect("canvas");
    fill(&mut canvas, PixelRect::new(0, 0, W, H), picture);
    let whole = PixelRect::new(0, 0, W, H);
    let mut cpu = MipChain::new(&canvas);
    let first = gpu.update(canvas.pixels(), &[whole]).expect("update");
    assert_eq!(first.uploaded_bytes, u64::from(W * H * 4));
    assert_levels_match(&gpu, &canvas, "full upload");

    let changes = [
        (PixelRect::new(10, 12, 30, 9), [200, 30, 30, 255]),
        (PixelRect::new(0, 0, 1, 1), [255, 255, 255, 255]),
        (PixelRect::new(190, 120, 40, 40), [0, 0, 0, 0]),
        (PixelRect::new(101, 64, 3, 3), [60, 60, 20, 128]),
        (PixelRect::new(202, 0, 1, 131), [10, 250, 10, 255]),
        (PixelRect::new(57, 33, 77, 51), [12, 34, 56, 78]),
    ];
    for (n, (rect, colour)) in changes.into_iter().enumerate() {
        fill(&mut canvas, rect, |_, _| colour);
        let done = gpu.update(canvas.pixels(), &[rect]).expect("update");
        let cpu_texels = cpu.update(&canvas, &[rect]);
        let inside = rect.intersect(&whole);
        assert_eq!(
            done,
            MipUpdate {
                uploaded_bytes: inside.area() * 4,
                regenerated_texels: cpu_texels,
                moved_texels: 0,
            },
            "step {n}: only the damage is uploaded and regenerated"
        );
        assert_levels_match(&gpu, &canvas, &format!("after partial update {n}"));
    }

    // An idle frame costs nothing.
    assert_eq!(
        gpu.update(canvas.pixels(), &[]).expect("idle"),
        MipUpdate::default()
    );
}

/// A list scrolled by whole and fractional steps, larger than the view and
/// back: `update_damage` moves level 0 on the GPU and uploads only what was
/// repainted, and level 0 is then the canvas byte for byte, every level the
/// downsample of the one above.
#[test]
fn a_scrolled_list_moves_on_the_gpu_and_uploads_only_its_strip() {
    scroll_on_the_gpu(ScrollCopy::Canvas);
}

/// The same under `ScrollCopy::Host`, where the CPU canvas skips the move:
/// the GPU texture alone is the picture, equal to a full repaint.
#[test]
fn under_host_scroll_copy_the_gpu_texture_alone_is_the_picture() {
    scroll_on_the_gpu(ScrollCopy::Host);
}

fn scroll_on_the_gpu(copy: ScrollCopy) {
    let Some(mut gpu) =
        support::gpu_or_skip(GpuMipTexture::new(W, H), "scroll moves on the GPU", |g| {
            format!("{} levels", g.level_count())
        })
    else {
        return;
    };
    let mut ui = Ui::new(Size::new(W as f32, H as f32));
    let mut column = Column::new().gap(2.0);
    for i in 0..80 {
        column = column.with_child(Label::new(format!("Row {i} of a list that scrolls")));
    }
    ui.set_root(ScrollView::new(column).with_background(Color::rgb(20, 24, 32)));
    ui.set_scroll_copy(copy);
    let first = gpu
        .update_damage(&ui.render_damage())
        .expect("first upload");
    assert_eq!(first.uploaded_bytes, u64::from(W * H * 4));
    let mut moves = 0;
    for (n, dy) in [10.0, 10.0, -7.0, 3.5, 3.5, 250.0, -40.0, 1.0]
        .into_iter()
        .enumerate()
    {
        ui.pointer_event(
            PointerId::MOUSE,
            PointerInput::Scroll(Vec2::new(0.0, dy)),
            Vec2::new(W as f32 / 2.0, H as f32 / 2.0),
        );
        let damage = ui.render_damage();
        let done = gpu.update_damage(&damage).expect("update");
        let moved = damage.moved();
        let repainted: u64 = damage.repainted().iter().map(|r| r.area() * 4).sum();
        // The picture: the canvas itself, or (when the canvas skipped the
        // move) a full repaint.
        let canvas = match copy {
            ScrollCopy::Canvas => canvas_of(ui.canvas().pixels(), W, H),
            _ => {
                let mut full = Canvas::default();
                ui.render_full_into(&mut full);
                full
            }
        };
        if let Some(m) = moved {
            moves += 1;
            assert_eq!(
                done.moved_texels,
                m.dst.area(),
                "step {n}: the move is made on the GPU"
            );
            assert_eq!(
                done.uploaded_bytes, repainted,
                "step {n}: only the repainted rects go up"
            );
            // The rows that came into view and the scrollbar's column.
            let rows = u64::from(dy.abs().ceil() as u32 + 1);
            let bound = (rows * u64::from(W) + 10 * u64::from(H)) * 4;
            assert!(
                done.uploaded_bytes <= bound,
                "step {n}: {} bytes uploaded for a scroll of {dy} (at most {bound})",
                done.uploaded_bytes
            );
        }
        assert!(
            level(&gpu, 0) == canvas.pixels(),
            "step {n} (dy {dy}): level 0 is the canvas"
        );
        assert_levels_match(&gpu, &canvas, &format!("scroll step {n}"));
    }
    assert!(
        moves >= 4,
        "whole-texel steps scroll by copy ({moves} moves)"
    );
}
