//! Writes the paper's Figure 1 steps of the CRT effect over a menu-like
//! canvas: curvature, pixelation, noise, stripes, displacement/freeze and the
//! combined picture, as PNGs under `target/crt_steps/`.
//!
//! `cargo run --release --example crt_steps`

use std::path::PathBuf;
use std::process::ExitCode;

use diegetic::Size;
use diegetic::effects::{CanvasRef, Crt, render_cpu};
use tiny_skia::{Color, FillRule, Paint, PathBuilder, Pixmap, Rect, Transform};

const W: u32 = 640;
const H: u32 = 480;
/// Effect time (seconds) of every still; chosen outside a freeze so the
/// displacement step shows shifted bands.
const TIME: f32 = 1.3;

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("crt_steps: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let canvas = menu_canvas().ok_or("could not draw the menu canvas")?;
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/crt_steps");
    std::fs::create_dir_all(&dir)?;
    let src = CanvasRef::new(canvas.data(), W, H)?;
    let size = Size::new(W as f32, H as f32);
    for (i, (name, crt)) in Crt::paper_steps().iter().enumerate() {
        let frame = crt.frame(TIME, size);
        let mut out = Pixmap::new(W, H).ok_or("could not allocate output")?;
        render_cpu(&frame, src, out.data_mut(), W, H)?;
        let path = dir.join(format!("{}_{name}.png", i + 1));
        out.save_png(&path)?;
        println!("{}", path.display());
    }
    Ok(())
}

/// A menu-like source canvas drawn with tiny-skia directly (the widget toolkit
/// is not on this branch): a title bar, three buttons, a slider, a checkbox and
/// stripes of colour. Replace with a real widget UI once it exists.
fn menu_canvas() -> Option<Pixmap> {
    let mut pm = Pixmap::new(W, H)?;
    pm.fill(Color::from_rgba8(24, 30, 48, 255));
    let id = Transform::identity();
    let fill = |pm: &mut Pixmap, r: Rect, c: (u8, u8, u8)| {
        let mut p = Paint::default();
        p.set_color_rgba8(c.0, c.1, c.2, 255);
        p.anti_alias = true;
        pm.fill_rect(r, &p, id, None);
    };
    let rounded = |pm: &mut Pixmap, r: Rect, radius: f32, c: (u8, u8, u8)| {
        let mut p = Paint::default();
        p.set_color_rgba8(c.0, c.1, c.2, 255);
        p.anti_alias = true;
        if let Some(path) = rounded_rect(r, radius) {
            pm.fill_path(&path, &p, FillRule::Winding, id, None);
        }
    };
    // "Text": rows of small blocks, like glyphs of a pixel font.
    let text = |pm: &mut Pixmap, x: f32, y: f32, chars: usize, c: (u8, u8, u8)| {
        for i in 0..chars {
            let gx = x + i as f32 * 9.0;
            if let Some(r) = Rect::from_xywh(gx, y, 6.0, 10.0) {
                fill(pm, r, c);
            }
            if let Some(r) = Rect::from_xywh(gx + 2.0, y + 3.0, 2.0, 4.0) {
                fill(pm, r, (40, 44, 70));
            }
        }
    };

    // Colour stripes along the bottom (hard edges, saturated colours).
    let colours = [
        (230, 60, 60),
        (240, 160, 40),
        (240, 230, 60),
        (70, 200, 90),
        (60, 140, 240),
        (150, 80, 220),
        (250, 250, 250),
        (10, 10, 10),
    ];
    for (i, c) in colours.iter().enumerate() {
        let sw = W as f32 / colours.len() as f32;
        if let Some(r) = Rect::from_xywh(i as f32 * sw, 420.0, sw, 60.0) {
            fill(&mut pm, r, *c);
        }
    }
    // Title bar with a title.
    fill(
        &mut pm,
        Rect::from_xywh(0.0, 0.0, W as f32, 56.0)?,
        (200, 60, 40),
    );
    text(&mut pm, 24.0, 22.0, 14, (255, 240, 220));
    // Three buttons.
    for (i, label) in [8usize, 11, 6].iter().enumerate() {
        let y = 90.0 + i as f32 * 72.0;
        let r = Rect::from_xywh(170.0, y, 300.0, 54.0)?;
        rounded(&mut pm, r, 12.0, (70, 110, 200));
        let inner = Rect::from_xywh(173.0, y + 3.0, 294.0, 24.0)?;
        rounded(&mut pm, inner, 10.0, (100, 140, 230));
        let tx = 320.0 - *label as f32 * 4.5;
        text(&mut pm, tx, y + 22.0, *label, (250, 250, 255));
    }
    // Slider: track, filled part, knob.
    fill(
        &mut pm,
        Rect::from_xywh(170.0, 330.0, 300.0, 8.0)?,
        (90, 90, 110),
    );
    fill(
        &mut pm,
        Rect::from_xywh(170.0, 330.0, 190.0, 8.0)?,
        (90, 220, 140),
    );
    rounded(
        &mut pm,
        Rect::from_xywh(350.0, 320.0, 20.0, 28.0)?,
        6.0,
        (240, 240, 240),
    );
    // Checkbox with a tick and a label.
    rounded(
        &mut pm,
        Rect::from_xywh(170.0, 366.0, 30.0, 30.0)?,
        5.0,
        (230, 230, 240),
    );
    let mut tick = PathBuilder::new();
    tick.move_to(177.0, 381.0);
    tick.line_to(184.0, 389.0);
    tick.line_to(195.0, 372.0);
    let mut p = Paint::default();
    p.set_color_rgba8(30, 150, 60, 255);
    p.anti_alias = true;
    let stroke = tiny_skia::Stroke {
        width: 4.0,
        ..Default::default()
    };
    pm.stroke_path(&tick.finish()?, &p, &stroke, id, None);
    text(&mut pm, 214.0, 376.0, 12, (220, 220, 230));
    // A gradient panel on the left, fine 1-texel lines on the right.
    let grad = tiny_skia::LinearGradient::new(
        tiny_skia::Point::from_xy(20.0, 90.0),
        tiny_skia::Point::from_xy(20.0, 390.0),
        vec![
            tiny_skia::GradientStop::new(0.0, Color::from_rgba8(255, 200, 80, 255)),
            tiny_skia::GradientStop::new(1.0, Color::from_rgba8(40, 20, 120, 255)),
        ],
        tiny_skia::SpreadMode::Pad,
        id,
    )?;
    let gp = Paint {
        shader: grad,
        ..Paint::default()
    };
    pm.fill_rect(Rect::from_xywh(20.0, 90.0, 120.0, 300.0)?, &gp, id, None);
    for i in 0..20 {
        let x = 500.0 + i as f32 * 6.0;
        fill(
            &mut pm,
            Rect::from_xywh(x, 90.0, 1.0, 300.0)?,
            (200, 220, 255),
        );
    }
    Some(pm)
}

fn rounded_rect(r: Rect, radius: f32) -> Option<tiny_skia::Path> {
    let (x, y, w, h) = (r.x(), r.y(), r.width(), r.height());
    let k = radius.min(w / 2.0).min(h / 2.0);
    // Cubic approximation of a quarter circle.
    let c = k * 0.552_284_8;
    let mut pb = PathBuilder::new();
    pb.move_to(x + k, y);
    pb.line_to(x + w - k, y);
    pb.cubic_to(x + w - k + c, y, x + w, y + k - c, x + w, y + k);
    pb.line_to(x + w, y + h - k);
    pb.cubic_to(x + w, y + h - k + c, x + w - k + c, y + h, x + w - k, y + h);
    pb.line_to(x + k, y + h);
    pb.cubic_to(x + k - c, y + h, x, y + h - k + c, x, y + h - k);
    pb.line_to(x, y + k);
    pb.cubic_to(x, y + k - c, x + k - c, y, x + k, y);
    pb.close();
    pb.finish()
}
