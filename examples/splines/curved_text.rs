//! Curved text samples, `target/splines/curved_text.png`: text laid along
//! splines with `diegetic::render`'s text-on-path layout (SVG `textPath`
//! semantics) and drawn from glyph outlines. One panel per feature: align,
//! stretch, both sides of one path, a tight bend (auto spacing against
//! exact), and a closed circle.

use std::f32::consts::TAU;
use std::path::Path;

use diegetic::glam::Vec2;
use diegetic::render::{
    Canvas, Color, PaintScratch, Painter, PathBuilder, PathMethod, PathSide, PathSpacing,
    PathTextOptions, StartOffset, Stroke, TextAnchor, TextStyle, TextSystem,
};
use diegetic::spline::Spline;

const W: u32 = 960;
const H: u32 = 640;
const BACKGROUND: Color = Color::rgb(20, 22, 28);
const GUIDE: Color = Color::rgb(70, 78, 96);
const TEXT: Color = Color::rgb(236, 238, 244);
const ACCENT: Color = Color::rgb(255, 196, 84);
const TITLE: Color = Color::rgb(150, 160, 180);

/// Strokes the spline as a thin guide line.
fn guide(p: &mut Painter<'_>, s: &Spline<Vec2>) {
    let mut pts = Vec::new();
    s.flatten(0.2, &mut pts);
    let mut pb = PathBuilder::new();
    for (i, q) in pts.iter().enumerate() {
        if i == 0 {
            pb.move_to(q.x, q.y);
        } else {
            pb.line_to(q.x, q.y);
        }
    }
    if s.is_closed() {
        pb.close();
    }
    if let Some(path) = pb.finish() {
        let stroke = Stroke {
            width: 1.0,
            ..Stroke::default()
        };
        p.stroke_path(&path, &stroke, GUIDE);
    }
}

fn title(p: &mut Painter<'_>, text: &str, at: Vec2) {
    let l = p
        .text_system()
        .layout(text, &TextStyle::sized(13.0), f32::INFINITY);
    p.draw_text(&l, at, TITLE);
}

fn spline(points: &[(f32, f32)]) -> Result<Spline<Vec2>, String> {
    let pts: Vec<Vec2> = points.iter().map(|&(x, y)| Vec2::new(x, y)).collect();
    Spline::natural(&pts).map_err(|e| e.to_string())
}

fn render() -> Result<Canvas, String> {
    let mut ts = TextSystem::new();
    let mut scratch = PaintScratch::new();
    let mut canvas = Canvas::new(W, H).map_err(|e| e.to_string())?;
    canvas.clear(BACKGROUND);
    let body = TextStyle::sized(20.0);

    let wave = |dx: f32, dy: f32| {
        spline(&[
            (dx + 20.0, dy + 70.0),
            (dx + 120.0, dy + 20.0),
            (dx + 240.0, dy + 80.0),
            (dx + 350.0, dy + 30.0),
            (dx + 420.0, dy + 50.0),
        ])
    };
    let align_path = wave(10.0, 40.0)?;
    let stretch_path = wave(490.0, 40.0)?;
    let sides_path = wave(10.0, 210.0)?;
    let hairpin = |dx: f32| {
        spline(&[
            (dx + 20.0, 410.0),
            (dx + 85.0, 510.0),
            (dx + 120.0, 532.0),
            (dx + 155.0, 510.0),
            (dx + 220.0, 410.0),
        ])
    };
    let bend_auto = hairpin(490.0)?;
    let bend_exact = hairpin(720.0)?;
    let circle_points: Vec<Vec2> = (0..16)
        .map(|i| Vec2::new(700.0, 270.0) + 95.0 * Vec2::from_angle(i as f32 / 16.0 * TAU))
        .collect();
    let circle = Spline::closed(&circle_points).map_err(|e| e.to_string())?;
    let arch = spline(&[
        (30.0, 600.0),
        (110.0, 470.0),
        (230.0, 440.0),
        (350.0, 470.0),
        (430.0, 600.0),
    ])?;

    let lay = |text: &str, style: &TextStyle, path: &Spline<Vec2>, o: PathTextOptions| {
        ts.layout_on_path(text, style, path, &o)
    };
    let align = lay(
        "align: glyphs ride the wave, kerned AVAWAY",
        &body,
        &align_path,
        PathTextOptions::default(),
    );
    let stretch = lay(
        "stretch: the text fills the path",
        &body,
        &stretch_path,
        PathTextOptions::default().with_method(PathMethod::Stretch),
    );
    let left = lay(
        "left side, along",
        &body,
        &sides_path,
        PathTextOptions::default()
            .with_anchor(TextAnchor::Middle)
            .with_start_offset(StartOffset::Fraction(0.3)),
    );
    let right = lay(
        "right side, reversed",
        &body,
        &sides_path,
        PathTextOptions::default()
            .with_side(PathSide::Right)
            .with_anchor(TextAnchor::Middle)
            .with_start_offset(StartOffset::Fraction(0.3)),
    );
    let tight = TextStyle::sized(22.0);
    let bend = |path: &Spline<Vec2>, spacing: PathSpacing| {
        ts.layout_on_path(
            "inside",
            &tight,
            path,
            &PathTextOptions::default()
                .with_spacing(spacing)
                .with_anchor(TextAnchor::Middle)
                .with_start_offset(StartOffset::Fraction(0.5)),
        )
    };
    let auto = bend(&bend_auto, PathSpacing::Auto);
    let exact = bend(&bend_exact, PathSpacing::Exact);
    let round = lay(
        "a closed circle wraps: the text runs on past the seam · ",
        &TextStyle::sized(17.0),
        &circle,
        PathTextOptions::default().with_start_offset(StartOffset::Fraction(0.6)),
    );
    let clipped = lay(
        "an open path hides what passes its end: the rest of this sentence runs off the end and is not drawn",
        &TextStyle::sized(18.0),
        &arch,
        PathTextOptions::default(),
    );

    let mut p = canvas.painter(&mut ts, &mut scratch.masks);
    for path in [
        &align_path,
        &stretch_path,
        &sides_path,
        &bend_auto,
        &bend_exact,
        &circle,
        &arch,
    ] {
        guide(&mut p, path);
    }
    title(&mut p, "method: align", Vec2::new(20.0, 12.0));
    title(&mut p, "method: stretch", Vec2::new(500.0, 12.0));
    title(&mut p, "side: left and right", Vec2::new(20.0, 182.0));
    title(&mut p, "tight bend, spacing: auto", Vec2::new(510.0, 580.0));
    title(&mut p, "spacing: exact (crowds)", Vec2::new(750.0, 580.0));
    title(&mut p, "closed path", Vec2::new(660.0, 150.0));
    title(&mut p, "open path, overflow hidden", Vec2::new(20.0, 396.0));
    for l in [&align, &left, &exact, &round, &clipped] {
        p.draw_text_on_path(l, Vec2::ZERO, TEXT);
    }
    for l in [&stretch, &right, &auto] {
        p.draw_text_on_path(l, Vec2::ZERO, ACCENT);
    }
    drop(p);
    Ok(canvas)
}

/// Renders the samples and writes them to `path`.
pub fn write(path: &Path) -> Result<(), String> {
    render()?.save_png(path).map_err(|e| e.to_string())
}
