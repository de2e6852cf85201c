//! The WGSL shader on a real Vulkan device (lavapipe in CI) matches the CPU
//! reference, and damage-rect uploads update exactly what they cover.
//!
//! Without a Vulkan adapter the tests print a loud SKIP and pass, unless
//! `DIEGETIC_REQUIRE_GPU=1` (set by `.ci/run`), where they fail instead.

mod support;

use diegetic::effects::{CanvasRef, Crt, render_cpu};
use diegetic::{PixelRect, Size};
use diegetic_wgpu_host::{GpuCrt, HostError};
use tiny_skia::{
    Color, GradientStop, LinearGradient, Paint, Pixmap, Point, Rect, SpreadMode, Transform,
};

/// Largest allowed difference per channel, in 1/255 steps: the two sides run
/// the same f32 operations, but the GPU may convert unorm texels and round the
/// output by up to one step each (Vulkan allows either neighbour when
/// converting float to unorm) and may contract multiply-adds.
const TOLERANCE: u8 = 2;

fn gpu(width: u32, height: u32) -> Option<GpuCrt> {
    support::gpu_or_skip(GpuCrt::new(width, height), "GPU-vs-CPU comparison", |g| {
        format!("{:?}", g.adapter_info())
    })
}

/// Gradients, hard edges, 1-texel lines and tiny "glyphs", partly translucent.
fn test_canvas(w: u32, h: u32) -> Pixmap {
    let mut pm = Pixmap::new(w, h).expect("canvas size");
    let id = Transform::identity();
    let grad = LinearGradient::new(
        Point::from_xy(0.0, 0.0),
        Point::from_xy(w as f32, h as f32),
        vec![
            GradientStop::new(0.0, Color::from_rgba8(255, 40, 0, 255)),
            GradientStop::new(0.5, Color::from_rgba8(20, 200, 90, 255)),
            GradientStop::new(1.0, Color::from_rgba8(30, 40, 250, 255)),
        ],
        SpreadMode::Pad,
        id,
    )
    .expect("gradient");
    let paint = Paint {
        shader: grad,
        ..Paint::default()
    };
    pm.fill_rect(
        Rect::from_xywh(0.0, 0.0, w as f32, h as f32).expect("rect"),
        &paint,
        id,
        None,
    );
    let mut solid = Paint::default();
    for i in 0..12u32 {
        solid.set_color_rgba8((i * 20) as u8, 255 - (i * 20) as u8, 128, 255);
        let r = Rect::from_xywh(10.0 + i as f32 * 23.0, 20.0, 11.0, 60.0).expect("rect");
        pm.fill_rect(r, &solid, id, None);
    }
    solid.set_color_rgba8(255, 255, 255, 255);
    for i in 0..40u32 {
        let r = Rect::from_xywh(8.0 + i as f32 * 3.0, 100.0, 1.0, 40.0).expect("rect");
        pm.fill_rect(r, &solid, id, None);
        let g = Rect::from_xywh(
            150.0 + (i % 20) as f32 * 7.0,
            110.0 + (i / 20) as f32 * 12.0,
            5.0,
            8.0,
        )
        .expect("rect");
        pm.fill_rect(g, &solid, id, None);
    }
    solid.set_color_rgba8(0, 0, 0, 120);
    let r = Rect::from_xywh(40.0, 150.0, 200.0, 50.0).expect("rect");
    pm.fill_rect(r, &solid, id, None);
    pm
}

struct Diff {
    max: u8,
    over: usize,
}

fn compare(cpu: &[u8], gpu: &[u8]) -> Diff {
    assert_eq!(cpu.len(), gpu.len());
    let mut d = Diff { max: 0, over: 0 };
    for (a, b) in cpu.chunks_exact(4).zip(gpu.chunks_exact(4)) {
        let m = (0..4).map(|i| a[i].abs_diff(b[i])).max().unwrap_or(0);
        d.max = d.max.max(m);
        if m > TOLERANCE {
            d.over += 1;
        }
    }
    d
}

fn cpu_render(crt: &Crt, t: f32, canvas: &Pixmap, ow: u32, oh: u32) -> Vec<u8> {
    let (w, h) = (canvas.width(), canvas.height());
    let frame = crt.frame(t, Size::new(w as f32, h as f32));
    let mut out = vec![0; (ow * oh * 4) as usize];
    render_cpu(
        &frame,
        CanvasRef::new(canvas.data(), w, h).expect("canvas"),
        &mut out,
        ow,
        oh,
    )
    .expect("cpu render");
    out
}

#[test]
fn shader_on_gpu_matches_the_cpu_reference() {
    let (w, h) = (320, 240);
    let Some(mut gpu) = gpu(w, h) else { return };
    let canvas = test_canvas(w, h);
    gpu.upload(canvas.data(), &[PixelRect::new(0, 0, w, h)])
        .expect("upload");

    let mut cases: Vec<(&str, Crt)> = Crt::paper_steps().to_vec();
    cases.push(("subtle", Crt::subtle()));
    cases.push(("off", Crt::off()));
    let mut worst = 0;
    // Output sizes: the canvas size, and a larger non-multiple one.
    for (ow, oh) in [(w, h), (403, 297)] {
        for (name, crt) in &cases {
            for t in [0.0f32, 0.37, 1.3, 2.9, 3.7] {
                let frame = crt.frame(t, Size::new(w as f32, h as f32));
                let got = gpu.render(&frame, ow, oh).expect("gpu render");
                let want = cpu_render(crt, t, &canvas, ow, oh);
                let d = compare(&want, &got);
                worst = worst.max(d.max);
                assert_eq!(
                    d.over, 0,
                    "{name} t={t} {ow}x{oh}: {} pixels differ by more than {TOLERANCE}/255 (max {})",
                    d.over, d.max
                );
            }
        }
    }
    eprintln!("max GPU-vs-CPU channel difference: {worst}/255");
}

#[test]
fn damage_rect_uploads_update_only_what_they_cover() {
    let (w, h) = (200, 150);
    let Some(mut gpu) = gpu(w, h) else { return };
    let mut canvas = test_canvas(w, h);
    let full = gpu
        .upload(canvas.data(), &[PixelRect::new(0, 0, w, h)])
        .expect("upload");
    assert_eq!(full, u64::from(w * h * 4));

    // Change two small areas; upload one damage rect per area, clipped at the edge.
    let mut paint = Paint::default();
    paint.set_color_rgba8(250, 250, 0, 255);
    let id = Transform::identity();
    canvas.fill_rect(
        Rect::from_xywh(30.0, 40.0, 25.0, 12.0).expect("rect"),
        &paint,
        id,
        None,
    );
    canvas.fill_rect(
        Rect::from_xywh(190.0, 140.0, 10.0, 10.0).expect("rect"),
        &paint,
        id,
        None,
    );
    let damage = [
        PixelRect::new(30, 40, 25, 12),
        PixelRect::new(190, 140, 50, 50),
    ];
    let sent = gpu.upload(canvas.data(), &damage).expect("upload");
    assert_eq!(
        sent,
        (25 * 12 + 10 * 10) * 4,
        "only the damaged texels are sent"
    );
    assert!(sent * 20 < full);

    let crt = Crt::off();
    let frame = crt.frame(0.0, Size::new(w as f32, h as f32));
    let got = gpu.render(&frame, w, h).expect("render");
    let want = cpu_render(&crt, 0.0, &canvas, w, h);
    let d = compare(&want, &got);
    assert_eq!(
        d.over, 0,
        "partial upload shows the new canvas (max diff {})",
        d.max
    );

    // A change outside any damage rect is not uploaded, so it must not show.
    canvas.fill_rect(
        Rect::from_xywh(100.0, 70.0, 8.0, 8.0).expect("rect"),
        &paint,
        id,
        None,
    );
    gpu.upload(canvas.data(), &[]).expect("empty upload");
    let stale = gpu.render(&frame, w, h).expect("render");
    assert_eq!(stale, got, "undamaged change stayed off the GPU");
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    let Some(mut gpu) = gpu(16, 16) else { return };
    assert!(matches!(
        gpu.upload(&[0; 10], &[PixelRect::new(0, 0, 16, 16)]),
        Err(HostError::CanvasSize { .. })
    ));
    let frame = Crt::off().frame(0.0, Size::new(16.0, 16.0));
    assert!(matches!(
        gpu.render(&frame, 0, 4),
        Err(HostError::BadSize { .. })
    ));
    assert_eq!(
        gpu.upload(&[0; 16 * 16 * 4], &[PixelRect::new(99, 99, 4, 4)]),
        Ok(0)
    );
}
