//! The seed paper's Figure 8: a cubic C2 spline F(x) through points, with F′(x)
//! and F″(x) on the same axes. F″ is piecewise linear and continuous (C2),
//! F′ piecewise quadratic, F piecewise cubic.
//!
//! The spline is `Spline::natural` through `(xᵢ, yᵢ)` with equally spaced
//! `xᵢ`, so its x coordinate is linear in the parameter and F's derivatives
//! follow from the curve's: `F′ = y′/x′`, `F″ = (y″x′ − x″y′)/x′³`.

use std::path::Path;

use diegetic::Rect;
use diegetic::glam::Vec2;
use diegetic::render::{
    Canvas, Color, LineCap, LineJoin, PaintScratch, Painter, PathBuilder, Stroke, TextStyle,
    TextSystem,
};
use diegetic::spline::Spline;

const W: u32 = 760;
const H: u32 = 470;
/// Plot area in texels: left, top, right, bottom.
const PLOT: [f32; 4] = [70.0, 52.0, 730.0, 420.0];

const XS: [f32; 7] = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
const YS: [f32; 7] = [1.0, 2.4, 1.7, 3.0, 1.1, 0.6, 2.0];

const INK: Color = Color::rgb(0x22, 0x26, 0x30);
const GRID: Color = Color::rgb(0xe3, 0xe6, 0xec);
const F_COLOR: Color = Color::rgb(0x1f, 0x5f, 0xd1);
const F1_COLOR: Color = Color::rgb(0xe0, 0x7a, 0x10);
const F2_COLOR: Color = Color::rgb(0x1f, 0x9d, 0x55);

/// Maps plot coordinates to texels (y up on the plot, down on the canvas).
struct Axes {
    x: (f32, f32),
    y: (f32, f32),
}

impl Axes {
    fn map(&self, p: Vec2) -> Vec2 {
        let [l, t, r, b] = PLOT;
        Vec2::new(
            l + (p.x - self.x.0) / (self.x.1 - self.x.0) * (r - l),
            b - (p.y - self.y.0) / (self.y.1 - self.y.0) * (b - t),
        )
    }
}

fn stroke(width: f32) -> Stroke {
    Stroke {
        width,
        line_join: LineJoin::Round,
        line_cap: LineCap::Round,
        ..Stroke::default()
    }
}

fn line(p: &mut Painter<'_>, a: Vec2, b: Vec2, width: f32, color: Color) {
    let mut pb = PathBuilder::new();
    pb.move_to(a.x, a.y);
    pb.line_to(b.x, b.y);
    if let Some(path) = pb.finish() {
        p.stroke_path(&path, &stroke(width), color);
    }
}

fn polyline(p: &mut Painter<'_>, pts: &[Vec2], width: f32, color: Color) {
    let mut pb = PathBuilder::new();
    for (i, q) in pts.iter().enumerate() {
        if i == 0 {
            pb.move_to(q.x, q.y);
        } else {
            pb.line_to(q.x, q.y);
        }
    }
    if let Some(path) = pb.finish() {
        p.stroke_path(&path, &stroke(width), color);
    }
}

/// Text with its anchor at `at`; `align` 0 = left, 0.5 = centre, 1 = right,
/// vertically centred.
fn label(p: &mut Painter<'_>, text: &str, size: f32, at: Vec2, align: f32, color: Color) {
    let layout = p
        .text_system()
        .layout(text, &TextStyle::sized(size), f32::INFINITY);
    let s = layout.size();
    let origin = Vec2::new(at.x - s.width * align, at.y - s.height * 0.5);
    p.draw_text(&layout, origin, color);
}

/// Renders the figure into a canvas.
pub fn render() -> Result<Canvas, String> {
    let points: Vec<Vec2> = XS.iter().zip(YS).map(|(&x, y)| Vec2::new(x, y)).collect();
    let spline = Spline::natural(&points).map_err(|e| e.to_string())?;

    // F, F′, F″ sampled along the parameter (x is linear in it).
    let n = 600;
    let end = spline.param_end();
    let samples: Vec<[Vec2; 3]> = (0..=n)
        .map(|k| {
            let t = end * k as f32 / n as f32;
            let (p, d1, d2) = (
                spline.position(t),
                spline.derivative(t),
                spline.second_derivative(t),
            );
            let f1 = d1.y / d1.x;
            let f2 = (d2.y * d1.x - d2.x * d1.y) / (d1.x * d1.x * d1.x);
            [p, Vec2::new(p.x, f1), Vec2::new(p.x, f2)]
        })
        .collect();
    let (lo, hi) = samples
        .iter()
        .flatten()
        .fold((0.0f32, 0.0f32), |(lo, hi), p| (lo.min(p.y), hi.max(p.y)));
    // Whole ticks, every 2 when the range is tall; the range ends on ticks.
    let step: f32 = if hi - lo > 11.0 { 2.0 } else { 1.0 };
    let y0 = ((lo - 0.3) / step).floor() * step;
    let y1 = ((hi + 0.3) / step).ceil() * step;
    let axes = Axes {
        x: (XS[0] - 0.25, XS[XS.len() - 1] + 0.25),
        y: (y0, y1),
    };

    let mut text = TextSystem::new();
    let mut scratch = PaintScratch::new();
    let mut canvas = Canvas::new(W, H).map_err(|e| e.to_string())?;
    canvas.clear(Color::WHITE);
    let mut p = canvas.painter(&mut text, &mut scratch.masks);
    let [l, t, r, b] = PLOT;

    // Grid, ticks and tick labels.
    let mut y = y0;
    while y <= y1 + 1e-3 {
        let a = axes.map(Vec2::new(axes.x.0, y));
        line(&mut p, Vec2::new(l, a.y), Vec2::new(r, a.y), 1.0, GRID);
        line(&mut p, Vec2::new(l - 5.0, a.y), Vec2::new(l, a.y), 1.0, INK);
        label(
            &mut p,
            &format!("{y:.0}"),
            13.0,
            Vec2::new(l - 9.0, a.y),
            1.0,
            INK,
        );
        y += step;
    }
    for &x in &XS {
        let a = axes.map(Vec2::new(x, y0));
        line(&mut p, Vec2::new(a.x, t), Vec2::new(a.x, b), 1.0, GRID);
        line(&mut p, Vec2::new(a.x, b), Vec2::new(a.x, b + 5.0), 1.0, INK);
        label(
            &mut p,
            &format!("{x:.0}"),
            13.0,
            Vec2::new(a.x, b + 16.0),
            0.5,
            INK,
        );
    }
    // The zero line, then the frame.
    let zero = axes.map(Vec2::ZERO).y;
    if zero > t && zero < b {
        line(
            &mut p,
            Vec2::new(l, zero),
            Vec2::new(r, zero),
            1.0,
            Color::rgb(0x9a, 0xa1, 0xad),
        );
    }
    p.stroke_rect(Rect::new(l, t, r - l, b - t), 1.0, INK);

    // Curves: F″ under F′ under F.
    for (k, color, width) in [(2, F2_COLOR, 2.0), (1, F1_COLOR, 2.0), (0, F_COLOR, 2.6)] {
        let pts: Vec<Vec2> = samples.iter().map(|s| axes.map(s[k])).collect();
        polyline(&mut p, &pts, width, color);
    }
    for &q in &points {
        let c = axes.map(q);
        p.fill_circle(c, 4.5, Color::WHITE);
        p.stroke_circle(c, 4.5, 2.0, F_COLOR);
    }

    // Titles.
    label(
        &mut p,
        "Cubic C2 spline F(x) through the points, with F\u{2032}(x) and F\u{2033}(x)",
        16.0,
        Vec2::new((l + r) * 0.5, 24.0),
        0.5,
        INK,
    );
    label(
        &mut p,
        "x",
        14.0,
        Vec2::new((l + r) * 0.5, b + 38.0),
        0.5,
        INK,
    );

    // Legend, bottom right inside the plot (where the curves leave room).
    let entries = [
        ("F(x)", F_COLOR),
        ("F\u{2032}(x)", F1_COLOR),
        ("F\u{2033}(x)  (linear per segment)", F2_COLOR),
    ];
    let (lw, lh) = (236.0, 20.0 * entries.len() as f32 + 12.0);
    let box_ = Rect::new(r - lw - 10.0, b - lh - 10.0, lw, lh);
    p.fill_rect(box_, Color::WHITE.with_opacity(0.92));
    p.stroke_rect(box_, 1.0, Color::rgb(0xb8, 0xbe, 0xc8));
    for (i, (name, color)) in entries.iter().enumerate() {
        let y = box_.min.y + 16.0 + 20.0 * i as f32;
        let x = box_.min.x + 12.0;
        line(&mut p, Vec2::new(x, y), Vec2::new(x + 28.0, y), 2.6, *color);
        label(&mut p, name, 13.0, Vec2::new(x + 38.0, y), 0.0, INK);
    }
    drop(p);
    Ok(canvas)
}

/// Renders the figure and writes it as a PNG.
pub fn write(path: &Path) -> Result<(), String> {
    render()?.save_png(path).map_err(|e| e.to_string())
}
