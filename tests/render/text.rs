//! Text behaviour users notice: kerning, wrapping, alignment, ellipsis,
//! caching (no re-rasterization, no re-layout), and robustness on odd input.

use diegetic::glam::Vec2;
use diegetic::render::{
    CachedText, Canvas, Color, FontError, PaintScratch, TextAlign, TextOverflow, TextStyle,
    TextSystem, TextWrap,
};

fn ts() -> TextSystem {
    TextSystem::new()
}

#[test]
fn kerning_tightens_av() {
    let t = ts();
    let s = TextStyle::sized(32.0);
    let av = t.measure("AV", &s, f32::INFINITY).width;
    let a = t.measure("A", &s, f32::INFINITY).width;
    let v = t.measure("V", &s, f32::INFINITY).width;
    // "A" + "V" advances (ink widths here equal advances for these glyphs).
    assert!(av < a + v - 1.0, "AV {av} vs A {a} + V {v}");
}

#[test]
fn wraps_at_spaces_and_hard_breaks_long_words() {
    let t = ts();
    let s = TextStyle::sized(14.0);
    let one = t.layout("hello world", &s, f32::INFINITY);
    assert_eq!(one.lines().len(), 1);
    let w_hello = t
        .measure("hello", &s, f32::INFINITY)
        .width
        .max(t.measure("world", &s, f32::INFINITY).width);
    let two = t.layout("hello world", &s, w_hello + 2.0);
    assert_eq!(two.lines().len(), 2);
    assert_eq!(two.lines()[0].bytes, 0..6);
    assert!(two.size().width <= w_hello + 2.0);
    let long = t.layout("abcdefghijklmnopqrstuvwxyz", &s, 40.0);
    assert!(long.lines().len() > 3);
    for l in long.lines() {
        assert!(l.width <= 40.0 + 0.01, "{l:?}");
    }
    // Hard newline.
    assert_eq!(t.layout("a\nb\n", &s, f32::INFINITY).lines().len(), 3);
}

#[test]
fn alignment_offsets_lines() {
    let t = ts();
    let s = TextStyle::sized(14.0);
    let start = t.layout("Hi", &s, 200.0);
    let center = t.layout("Hi", &s.with_align(TextAlign::Center), 200.0);
    let end = t.layout("Hi", &s.with_align(TextAlign::End), 200.0);
    let w = start.lines()[0].width;
    assert_eq!(start.lines()[0].x, 0.0);
    assert!((center.lines()[0].x - ((200.0 - w) / 2.0).round()).abs() < 0.01);
    assert!((end.lines()[0].x - (200.0 - w).round()).abs() < 0.01);
    assert_eq!(center.size(), start.size());
}

#[test]
fn ellipsis_fits_width_and_max_lines() {
    let t = ts();
    let s = TextStyle::sized(14.0)
        .with_wrap(TextWrap::None)
        .with_overflow(TextOverflow::Ellipsis);
    let l = t.layout("A sentence that is much too long", &s, 100.0);
    assert!(l.is_truncated());
    assert!(l.size().width <= 100.0 + 0.01);
    assert_eq!(l.lines().len(), 1);
    let ell = t.layout("…", &TextStyle::sized(14.0), f32::INFINITY);
    assert_eq!(
        l.glyphs().last().map(|g| g.glyph),
        ell.glyphs().first().map(|g| g.glyph)
    );

    let wrapped = TextStyle::sized(14.0)
        .with_max_lines(Some(2))
        .with_overflow(TextOverflow::Ellipsis);
    let l = t.layout(
        "one two three four five six seven eight nine ten",
        &wrapped,
        80.0,
    );
    assert_eq!(l.lines().len(), 2);
    assert!(l.is_truncated());
    assert!(l.size().width <= 80.0 + 0.01);
    // Fits: no ellipsis.
    assert!(!t.layout("short", &s, 100.0).is_truncated());
}

#[test]
fn line_height_scales_layout_height() {
    let t = ts();
    let s = TextStyle::sized(16.0);
    let h1 = t.measure("a\nb", &s, f32::INFINITY).height;
    let h2 = t
        .measure("a\nb", &s.with_line_height(1.5), f32::INFINITY)
        .height;
    assert!((h2 - h1 * 1.5).abs() < 0.01);
    assert!((t.line_height(&s) * 2.0 - h1).abs() < 0.01);
}

#[test]
fn redraw_of_unchanged_text_rasterizes_nothing() {
    let mut t = ts();
    let layout = t.layout(
        "Score: 12345 — AVATAR",
        &TextStyle::sized(18.0),
        f32::INFINITY,
    );
    let mut canvas = Canvas::new(300, 40).expect("canvas");
    let mut scratch = PaintScratch::new();
    canvas.painter(&mut t, &mut scratch.masks).draw_text(
        &layout,
        Vec2::new(4.0, 4.0),
        Color::WHITE,
    );
    let first = t.rasterizations();
    assert!(first > 0);
    let before = canvas.pixels().to_vec();
    for _ in 0..3 {
        canvas.clear(Color::TRANSPARENT);
        canvas.painter(&mut t, &mut scratch.masks).draw_text(
            &layout,
            Vec2::new(4.0, 4.0),
            Color::WHITE,
        );
    }
    assert_eq!(t.rasterizations(), first);
    assert_eq!(canvas.pixels(), &before[..]);
}

#[test]
fn cached_text_relayouts_only_on_change() {
    let t = ts();
    let mut c = CachedText::new("Hello world", TextStyle::sized(14.0));
    let w = c.measure(&t, 200.0).width;
    c.layout(&t, 200.0);
    c.layout(&t, 200.0);
    assert_eq!((c.shape_count(), c.layout_count()), (1, 1));
    c.layout(&t, 50.0); // width change: re-wrap, no re-shape
    assert_eq!((c.shape_count(), c.layout_count()), (1, 2));
    assert!(!c.set_text("Hello world"));
    assert!(c.set_text("Hello there"));
    c.layout(&t, 50.0);
    assert_eq!((c.shape_count(), c.layout_count()), (2, 3));
    assert!(c.set_style(TextStyle::sized(14.0).with_align(TextAlign::End)));
    c.layout(&t, 50.0);
    assert_eq!((c.shape_count(), c.layout_count()), (2, 4));
    assert!(c.set_style(TextStyle::sized(20.0).with_align(TextAlign::End)));
    assert!(c.measure(&t, f32::INFINITY).width > w);
    assert_eq!(c.shape_count(), 3);
}

/// A `CachedText` kept across width and style changes lays out exactly what
/// a fresh layout of the same text gives, whichever widths and styles came
/// before (kerned pairs, spaces, hard breaks, cut lines and ellipses).
#[test]
fn cached_text_matches_fresh_layouts_through_changes() {
    let t = ts();
    let texts = [
        "AVATAR WAVE To",
        "L00042",
        "hello world, wrapped\nand broken  twice",
        "",
        "\n",
    ];
    let widths = [f32::INFINITY, 200.0, 40.0, 1.0, 75.5, f32::INFINITY, 0.0];
    let base = TextStyle::sized(18.0);
    let styles = [
        base,
        base.with_align(TextAlign::Center),
        base.with_overflow(TextOverflow::Ellipsis)
            .with_wrap(TextWrap::None),
        base.with_max_lines(Some(1))
            .with_overflow(TextOverflow::Ellipsis),
        base.with_align(TextAlign::End).with_line_height(1.5),
    ];
    for text in texts {
        let mut c = CachedText::new(text, base);
        for (i, style) in styles.iter().enumerate() {
            c.set_style(*style);
            for (j, w) in widths.iter().enumerate() {
                let w = *w;
                let fresh = t.layout(text, style, w);
                assert_eq!(c.layout(&t, w), &fresh, "{text:?} style {i} width {w}");
                // Again, after a different width, from the cache's state.
                let other = widths[(j + 3) % widths.len()];
                c.layout(&t, other);
                assert_eq!(c.layout(&t, w), &fresh, "{text:?} style {i} back to {w}");
            }
        }
        assert_eq!(
            c.shape_count(),
            1,
            "{text:?}: no style changed the font size"
        );
    }
}

#[test]
fn odd_input_gives_finite_layouts() {
    let mut t = ts();
    let huge: String = "word ".repeat(20_000);
    let marks = "e\u{301}\u{302}\u{303} a\u{0}\u{7}\u{1b}[31m\r\n\t\u{200b}\u{feff}x\u{10ffff}";
    let texts: [&str; 5] = [&huge, marks, "", "\n\n\n", "∑∫≈ 漢字 🙂"];
    let sizes = [0.0, -5.0, f32::NAN, f32::INFINITY, 1e9, 0.001, 14.0];
    let widths = [0.0, -1.0, f32::NAN, f32::INFINITY, 1e-6, 1e30, 37.5];
    let mut canvas = Canvas::new(64, 64).expect("canvas");
    let mut scratch = PaintScratch::new();
    for text in texts {
        for &size in &sizes {
            for &w in &widths {
                let style = TextStyle {
                    size,
                    max_lines: if w == 37.5 { Some(3) } else { None },
                    overflow: TextOverflow::Ellipsis,
                    ..TextStyle::default()
                };
                let l = t.layout(text, &style, w);
                let s = l.size();
                assert!(
                    s.width.is_finite() && s.height.is_finite(),
                    "{size} {w} {s:?}"
                );
                let ink = l.ink_bounds();
                assert!(ink.min.is_finite() && ink.max.is_finite());
                if text.len() < 1000 {
                    canvas.painter(&mut t, &mut scratch.masks).draw_text(
                        &l,
                        Vec2::new(2.0, 2.0),
                        Color::WHITE,
                    );
                }
            }
        }
    }
}

#[test]
fn bad_font_bytes_are_an_error() {
    let mut t = TextSystem::without_fonts();
    assert!(matches!(
        t.add_font(b"not a font"),
        Err(FontError::Invalid(_))
    ));
    assert!(t.add_font(&[]).is_err());
    let good = dejavu::sans::regular();
    for cut in [12, 100, 1000, good.len() / 2] {
        let _ = t.add_font(&good[..cut]); // must not panic
    }
    // Without fonts, layout is empty rather than a panic.
    let l = TextSystem::without_fonts().layout("hi", &TextStyle::default(), 100.0);
    assert_eq!(l.glyphs().len(), 0);
    let id = t.add_font(good).expect("valid font");
    assert!(t.font_name(id).is_some());
}

/// Opaque-ish texels of `canvas` inside `[x0, x1) × [y0, y1)`.
fn inked(canvas: &Canvas, (x0, y0, x1, y1): (i32, i32, i32, i32)) -> usize {
    (y0.max(0)..y1)
        .flat_map(|y| (x0.max(0)..x1).map(move |x| (x, y)))
        .filter(|&(x, y)| {
            canvas
                .pixel(x.unsigned_abs(), y.unsigned_abs())
                .is_some_and(|p| p[3] > 100)
        })
        .count()
}

#[test]
fn marks_are_drawn_where_the_shaper_puts_them() {
    // Beh with a fatha, and a q with a combining acute (no precomposed
    // form exists, so the mark stays a glyph of its own): the font places
    // each mark over its base with an offset (GPOS); the layout's boxes
    // carry it, and so must the pixels.
    let mut t = ts();
    let mut scratch = PaintScratch::new();
    for text in ["بَ", "بَتَ", "q\u{301}"] {
        let layout = t.layout(text, &TextStyle::sized(48.0), f32::INFINITY);
        let origin = (40, 30);
        let boxes: Vec<_> = layout
            .glyphs()
            .iter()
            .filter(|g| g.width > 0 && g.height > 0)
            .map(|g| {
                let x0 = origin.0 + g.x + g.left;
                let y0 = origin.1 + g.baseline + g.top;
                let (w, h) = (g.width.cast_signed(), g.height.cast_signed());
                (g.advance == 0.0, (x0, y0, x0 + w, y0 + h))
            })
            .collect();
        assert!(boxes.iter().any(|&(mark, _)| mark), "{text}: a mark");
        let mut canvas = Canvas::new(200, 120).expect("canvas");
        canvas.painter(&mut t, &mut scratch.masks).draw_text(
            &layout,
            Vec2::new(origin.0 as f32, origin.1 as f32),
            Color::WHITE,
        );
        for &(mark, b) in &boxes {
            let n = inked(&canvas, b);
            assert!(
                n > 5,
                "{text}: glyph box {b:?} (mark: {mark}) has {n} inked texels"
            );
        }
        // And no ink outside the boxes: each glyph lands where its box is.
        let all = inked(&canvas, (0, 0, 200, 120));
        let inside = (0..120)
            .flat_map(|y| (0..200).map(move |x| (x, y)))
            .filter(|&(x, y)| {
                boxes
                    .iter()
                    .any(|&(_, (x0, y0, x1, y1))| (x0..x1).contains(&x) && (y0..y1).contains(&y))
                    && inked(&canvas, (x, y, x + 1, y + 1)) == 1
            })
            .count();
        assert_eq!(inside, all, "{text}: ink outside the glyph boxes");
    }
}

#[test]
fn marks_on_a_path_are_drawn_where_the_shaper_puts_them() {
    use diegetic::render::{PathSpacing, PathTextOptions};
    use diegetic::spline::Spline;
    let mut t = ts();
    let mut scratch = PaintScratch::new();
    let path = Spline::natural(&[Vec2::new(20.0, 100.0), Vec2::new(380.0, 100.0)]).expect("path");
    let options = PathTextOptions::default().with_spacing(PathSpacing::Exact);
    let layout = t.layout_on_path("بَ", &TextStyle::sized(48.0), &path, &options);
    let mark = *layout
        .glyphs()
        .iter()
        .find(|g| g.advance == 0.0)
        .expect("the fatha");
    assert_ne!(mark.offset, Vec2::ZERO, "DejaVu places the fatha by offset");
    let mut canvas = Canvas::new(400, 160).expect("canvas");
    canvas
        .painter(&mut t, &mut scratch.masks)
        .draw_text_on_path(&layout, Vec2::ZERO, Color::WHITE);
    let q = mark.corners();
    let (lo, hi) = (q[0].min(q[2]).floor(), q[0].max(q[2]).ceil());
    #[expect(clippy::cast_possible_truncation, reason = "small test coordinates")]
    let b = (lo.x as i32, lo.y as i32, hi.x as i32, hi.y as i32);
    let n = inked(&canvas, b);
    assert!(n > 5, "the fatha's ink box {b:?} has {n} inked texels");
}
