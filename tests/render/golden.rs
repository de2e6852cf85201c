//! Golden images for the painter and text.
//!
//! Bless (re-write the reference PNGs in `tests/golden/`) with:
//!
//! ```sh
//! DIEGETIC_BLESS=1 cargo test --workspace
//! ```
//!
//! A mismatch fails and writes `<name>.actual.png` and `<name>.diff.png`
//! (differing texels in red) under `target/golden/` (see
//! `diegetic::testing::golden`).

use diegetic::Rect;
use diegetic::glam::Vec2;
use diegetic::render::{
    Canvas, Color, CornerRadii, FillRule, ImageData, ImageQuality, LineCap, LineJoin, PaintScratch,
    Painter, PathBuilder, Stroke, TextAlign, TextOverflow, TextStyle, TextSystem, TextWrap,
};

use diegetic::testing::golden::assert_golden;

/// The committed reference PNG `tests/golden/<name>.png`.
fn golden(name: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("tests/golden/{name}.png"))
}

fn render(w: u32, h: u32, text: &mut TextSystem, f: impl FnOnce(&mut Painter<'_>)) -> Canvas {
    let mut canvas = Canvas::new(w, h).expect("canvas");
    let mut scratch = PaintScratch::new();
    canvas.clear(Color::from_rgb_u32(0x14161c));
    let mut p = canvas.painter(text, &mut scratch.masks);
    f(&mut p);
    drop(p);
    canvas
}

fn checker() -> ImageData {
    let mut px = Vec::new();
    for y in 0..8u32 {
        for x in 0..8u32 {
            let on = (x + y) % 2 == 0;
            let c = if on {
                [240, 200, 60, 255]
            } else {
                [40, 120, 220, 255]
            };
            px.extend_from_slice(&c);
        }
    }
    ImageData::from_straight_rgba(8, 8, &px).expect("image")
}

#[test]
fn golden_shapes() {
    let mut text = TextSystem::without_fonts();
    let canvas = render(256, 160, &mut text, |p| {
        p.fill_rounded_rect(
            Rect::new(8.0, 8.0, 112.0, 64.0),
            12.0,
            Color::from_rgb_u32(0x2b3040),
        );
        p.stroke_rounded_rect(
            Rect::new(8.0, 8.0, 112.0, 64.0),
            12.0,
            2.0,
            Color::from_rgb_u32(0x5b8cff),
        );
        p.fill_rounded_rect(
            Rect::new(128.5, 8.25, 120.0, 40.0),
            CornerRadii {
                top_left: 20.0,
                top_right: 4.0,
                bottom_right: 20.0,
                bottom_left: 0.0,
            },
            Color::from_rgba_u32(0xff6b6bcc),
        );
        p.fill_circle(Vec2::new(40.0, 110.0), 28.0, Color::from_rgb_u32(0x47d18c));
        p.stroke_circle(
            Vec2::new(40.0, 110.0),
            34.0,
            3.0,
            Color::WHITE.with_opacity(0.7),
        );
        p.fill_rect(
            Rect::new(84.3, 84.6, 30.0, 30.0),
            Color::from_rgba_u32(0xffd16680),
        );
        p.stroke_rect(
            Rect::new(80.0, 80.0, 38.0, 38.0),
            1.0,
            Color::from_rgb_u32(0xffd166),
        );

        // A star path, filled and stroked.
        let mut pb = PathBuilder::new();
        for i in 0..10 {
            let a = std::f32::consts::PI * i as f32 / 5.0 - std::f32::consts::FRAC_PI_2;
            let r = if i % 2 == 0 { 30.0 } else { 13.0 };
            let (x, y) = (190.0 + r * a.cos(), 100.0 + r * a.sin());
            if i == 0 {
                pb.move_to(x, y)
            } else {
                pb.line_to(x, y)
            }
        }
        pb.close();
        let star = pb.finish().expect("star");
        p.fill_path(&star, FillRule::Winding, Color::from_rgb_u32(0xf4a261));
        let stroke = Stroke {
            width: 2.0,
            line_join: LineJoin::Round,
            line_cap: LineCap::Round,
            ..Stroke::default()
        };
        p.stroke_path(&star, &stroke, Color::from_rgb_u32(0x264653));

        // Images: nearest and bilinear, inside nested clips.
        let img = checker();
        p.push_clip(Rect::new(128.0, 56.0, 60.0, 40.0));
        p.draw_image(
            &img,
            Rect::new(130.0, 58.0, 32.0, 32.0),
            ImageQuality::Nearest,
        );
        p.push_clip(Rect::new(150.0, 50.0, 100.0, 100.0));
        p.draw_image(
            &img,
            Rect::new(164.0, 58.0, 32.0, 32.0),
            ImageQuality::Bilinear,
        );
        p.pop_clip();
        p.pop_clip();
        p.draw_image_with_opacity(
            &img,
            Rect::new(222.0, 132.0, 24.0, 18.0),
            ImageQuality::Bilinear,
            0.5,
        );
    });
    assert_golden(&canvas, golden("shapes"));
}

#[test]
fn golden_text() {
    let mut text = TextSystem::new();
    let bold = text.default_bold().expect("bold");
    let white = Color::from_rgb_u32(0xe8eaf0);
    let style = TextStyle::sized(14.0);
    let kerned = text.layout(
        "AVATAR Wave Toy 1.5",
        &TextStyle::sized(22.0),
        f32::INFINITY,
    );
    let small = text.layout(
        "Small 11px: the quick brown fox jumps",
        &TextStyle::sized(11.0),
        f32::INFINITY,
    );
    let para = text.layout(
        "Word wrapping breaks at spaces; a longwordthatcannotfit gets broken.",
        &style,
        150.0,
    );
    let center = text.layout(
        "Centered\nlines of text",
        &style.with_align(TextAlign::Center),
        150.0,
    );
    let end = text.layout("End aligned", &style.with_align(TextAlign::End), 150.0);
    let ell = text.layout(
        "This sentence is far too long for its box",
        &style
            .with_wrap(TextWrap::None)
            .with_overflow(TextOverflow::Ellipsis),
        150.0,
    );
    let title = text.layout(
        "INVENTORY",
        &TextStyle::sized(18.0).with_font(bold),
        f32::INFINITY,
    );
    let canvas = render(320, 240, &mut text, |p| {
        p.draw_text(&kerned, Vec2::new(8.0, 6.0), white);
        p.draw_text(&small, Vec2::new(8.0, 36.0), Color::from_rgb_u32(0xa0a8b8));
        p.fill_rect(
            Rect::new(8.0, 56.0, 150.0, 64.0),
            Color::from_rgb_u32(0x222632),
        );
        p.draw_text(&para, Vec2::new(8.0, 56.0), white);
        p.fill_rect(
            Rect::new(164.0, 56.0, 150.0, 40.0),
            Color::from_rgb_u32(0x222632),
        );
        p.draw_text(
            &center,
            Vec2::new(164.0, 56.0),
            Color::from_rgb_u32(0x9ad0ff),
        );
        p.fill_rect(
            Rect::new(164.0, 100.0, 150.0, 20.0),
            Color::from_rgb_u32(0x222632),
        );
        p.draw_text(&end, Vec2::new(164.0, 100.0), white);
        p.fill_rect(
            Rect::new(8.0, 128.0, 150.0, 20.0),
            Color::from_rgb_u32(0x222632),
        );
        p.draw_text(&ell, Vec2::new(8.0, 128.0), Color::from_rgb_u32(0xffd166));
        p.draw_text(&title, Vec2::new(8.0, 160.0), Color::from_rgb_u32(0xf4a261));
        // Dark text on a light button.
        p.fill_rounded_rect(
            Rect::new(164.0, 150.0, 120.0, 32.0),
            6.0,
            Color::from_rgb_u32(0xe8eaf0),
        );
        let lbl = p.text_system().layout(
            "Continue",
            &TextStyle::sized(15.0).with_align(TextAlign::Center),
            120.0,
        );
        let y = 150.0 + ((32.0 - lbl.size().height) * 0.5).round();
        p.draw_text(&lbl, Vec2::new(164.0, y), Color::from_rgb_u32(0x14161c));
        // Clipped text.
        p.push_clip(Rect::new(8.0, 200.0, 90.0, 14.0));
        let clipped = p
            .text_system()
            .layout("Clipped by a rect", &style, f32::INFINITY);
        p.draw_text(&clipped, Vec2::new(8.0, 198.0), white);
        p.pop_clip();
    });
    assert_golden(&canvas, golden("text"));
}

#[test]
fn golden_menu() {
    let mut text = TextSystem::new();
    let bold = text.default_bold().expect("bold");
    let canvas = render(240, 200, &mut text, |p| {
        let panel = Rect::new(12.0, 12.0, 216.0, 176.0);
        p.fill_rounded_rect(
            panel.translate(Vec2::new(0.0, 3.0)),
            10.0,
            Color::rgba(0, 0, 0, 90),
        );
        p.fill_rounded_rect(panel, 10.0, Color::from_rgb_u32(0x1f2430));
        p.stroke_rounded_rect(panel, 10.0, 1.0, Color::from_rgb_u32(0x3a4256));
        let title = p.text_system().layout(
            "SETTINGS",
            &TextStyle::sized(16.0).with_font(bold),
            f32::INFINITY,
        );
        p.draw_text(&title, Vec2::new(28.0, 24.0), Color::from_rgb_u32(0xf0f2f8));
        p.fill_rect(
            Rect::new(28.0, 48.0, 184.0, 1.0),
            Color::from_rgb_u32(0x3a4256),
        );
        let rows = ["Resume", "Video", "Audio"];
        for (i, label) in rows.iter().enumerate() {
            let r = Rect::new(28.0, 58.0 + i as f32 * 36.0, 184.0, 28.0);
            let hovered = i == 1;
            let bg = if hovered { 0x3d63dd } else { 0x2b3142 };
            p.fill_rounded_rect(r, 6.0, Color::from_rgb_u32(bg));
            let l = p.text_system().layout(
                label,
                &TextStyle::sized(14.0).with_align(TextAlign::Center),
                r.width(),
            );
            let y = r.min.y + ((r.height() - l.size().height) * 0.5).round();
            p.draw_text(&l, Vec2::new(r.min.x, y), Color::from_rgb_u32(0xf0f2f8));
        }
        // Slider and checkbox.
        let track = Rect::new(28.0, 170.0, 120.0, 4.0);
        p.fill_rounded_rect(track, 2.0, Color::from_rgb_u32(0x3a4256));
        p.fill_rounded_rect(
            Rect::new(28.0, 170.0, 78.0, 4.0),
            2.0,
            Color::from_rgb_u32(0x5b8cff),
        );
        p.fill_circle(Vec2::new(106.0, 172.0), 7.0, Color::from_rgb_u32(0xf0f2f8));
        let cb = Rect::new(170.0, 162.0, 20.0, 20.0);
        p.fill_rounded_rect(cb, 4.0, Color::from_rgb_u32(0x5b8cff));
        let mut pb = PathBuilder::new();
        pb.move_to(174.5, 172.0);
        pb.line_to(178.5, 176.0);
        pb.line_to(185.5, 167.0);
        if let Some(check) = pb.finish() {
            let s = Stroke {
                width: 2.2,
                line_cap: LineCap::Round,
                line_join: LineJoin::Round,
                ..Stroke::default()
            };
            p.stroke_path(&check, &s, Color::WHITE);
        }
    });
    assert_golden(&canvas, golden("menu"));
}
