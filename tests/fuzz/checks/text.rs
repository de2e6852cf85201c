//! Checker `text`: arbitrary strings (control characters, combining marks,
//! bidi and emoji the font lacks, noncharacters, up to 100k characters) in
//! arbitrary styles (zero, negative, NaN and huge font sizes and line
//! heights, `max_lines` 0, ellipsis) at arbitrary widths (0, negative, NaN,
//! infinite). Layout must not panic and must be finite and self-consistent
//! (byte ranges on char boundaries, glyph ranges inside the glyph list);
//! the cached path must equal the direct one; drawing must not panic. The
//! same text laid along an arc with wild geometry and options must place
//! only finite glyphs, and draw without panicking.

use arbitrary::{Result, Unstructured};
use diegetic::glam::{IVec2, Vec2};
use diegetic::render::MaskScratch;
use diegetic::render::{
    ArcPath, PathMethod, PathSide, PathSpacing, PathTextOptions, StartOffset, TextAnchor,
    TextOverflow, TextWrap,
};
use diegetic::{
    CachedText, Canvas, Color, FontId, Painter, TextAlign, TextDirection, TextStyle, TextSystem,
};

use super::common::{SPECIAL_F32, any_f32};

/// Longest text built, in chars (the "100k characters").
const MAX_CHARS: usize = 100_000;
/// Characters of the text laid out and drawn along a path (see `check_on_path`).
const ON_PATH_CHARS: usize = 2_048;

const PIECES: &[&str] = &[
    "word",
    " ",
    "  ",
    "\n",
    "\r\n",
    "\t",
    "\u{0}",
    "\u{7}",
    "\u{1b}[31m",
    "\u{7f}",
    "\u{85}",
    "e\u{301}",
    "\u{301}\u{302}\u{303}\u{304}",
    "\u{200b}",
    "\u{200d}",
    "\u{feff}",
    "\u{2028}",
    "\u{202e}abc",
    "שלום",
    "مرحبا",
    "日本語",
    "👩\u{200d}👩\u{200d}👧",
    "\u{fffd}",
    "\u{ffff}",
    "\u{10ffff}",
    "…",
    "supercalifragilisticexpialidocious",
    "fi ffl AV To",
];

#[derive(Debug)]
struct Input {
    text: String,
    style: TextStyle,
    widths: Vec<f32>,
    origin: Vec2,
    restyle: TextStyle,
}

fn float(u: &mut Unstructured<'_>, regular: &[f32]) -> Result<f32> {
    Ok(match u.int_in_range(0u8..=9)? {
        0 => *u.choose(&SPECIAL_F32)?,
        1 => any_f32(u)?,
        _ => *u.choose(regular)?,
    })
}

fn text_style(u: &mut Unstructured<'_>) -> Result<TextStyle> {
    Ok(TextStyle {
        font: if u.ratio(1, 8)? {
            FontId(u.arbitrary()?)
        } else {
            FontId::DEFAULT
        },
        size: float(
            u,
            &[0.0, 0.5, 1.0, 7.0, 12.0, 16.0, 33.3, 511.0, 512.0, 1e6],
        )?,
        line_height: float(u, &[1.0, 0.0, 0.5, 1.5, 10.0, 11.0, -1.0])?,
        align: *u.choose(&[TextAlign::Start, TextAlign::Center, TextAlign::End])?,
        wrap: if u.arbitrary()? {
            TextWrap::Word
        } else {
            TextWrap::None
        },
        max_lines: match u.int_in_range(0u8..=4)? {
            0 => Some(0),
            1 => Some(u.int_in_range(1..=3)?),
            2 => Some(u32::MAX),
            _ => None,
        },
        overflow: if u.arbitrary()? {
            TextOverflow::Clip
        } else {
            TextOverflow::Ellipsis
        },
        // Not decoded (old corpus inputs keep their meaning): `check` lays
        // the text out in every direction, and a right-to-left twin of it.
        direction: TextDirection::Auto,
    })
}

fn decode(data: &[u8]) -> Result<Input> {
    let mut u = Unstructured::new(data);
    let style = text_style(&mut u)?;
    let restyle = text_style(&mut u)?;
    let widths = (0..u.int_in_range(1..=3)?)
        .map(|_| float(&mut u, &[0.0, 1.0, 5.0, 37.5, 80.0, 300.0, 1e30]))
        .collect::<Result<_>>()?;
    let origin = Vec2::new(
        float(&mut u, &[0.0, -3.0, 10.0, 60.0])?,
        float(&mut u, &[0.0, -8.0, 12.0, 30.0])?,
    );
    let mut text = String::new();
    let mut chars = 0;
    while !u.is_empty() && chars < MAX_CHARS {
        let piece: String = match u.int_in_range(0u8..=7)? {
            0 => char::from_u32(u.arbitrary::<u32>()? % 0x11_0000)
                .unwrap_or('\u{fffd}')
                .to_string(),
            1 => {
                // A long run: the 100k-character case without 100k input bytes.
                let p = *u.choose(PIECES)?;
                let n = if u.ratio(1, 16)? {
                    u.int_in_range(1..=MAX_CHARS)?
                } else {
                    u.int_in_range(1..=64)?
                };
                p.repeat(n / p.chars().count().max(1) + 1)
            }
            2 => {
                let len = u.int_in_range(0..=16)?;
                let bytes = u.bytes(len)?;
                String::from_utf8_lossy(bytes).into_owned()
            }
            _ => (*u.choose(PIECES)?).to_string(),
        };
        for c in piece.chars() {
            if chars >= MAX_CHARS {
                break;
            }
            text.push(c);
            chars += 1;
        }
    }
    Ok(Input {
        text,
        style,
        widths,
        origin,
        restyle,
    })
}

fn finite_nonneg(v: f32) -> bool {
    v.is_finite() && v >= 0.0
}

fn check_layout(text: &str, layout: &diegetic::TextLayout, what: &str) {
    let size = layout.size();
    assert!(
        finite_nonneg(size.width) && finite_nonneg(size.height),
        "{what}: size {size:?}"
    );
    assert!(layout.font_size().is_finite(), "{what}: font size");
    let ink = layout.ink_bounds();
    assert!(
        ink.min.is_finite() && ink.max.is_finite(),
        "{what}: ink {ink:?}"
    );
    let glyphs = layout.glyphs();
    for g in glyphs {
        assert!(
            g.pen_x.is_finite() && g.advance.is_finite(),
            "{what}: glyph {g:?}"
        );
        let b = g.byte as usize;
        assert!(
            b <= text.len() && text.is_char_boundary(b),
            "{what}: glyph byte {b} of {}",
            text.len()
        );
    }
    let mut last_glyph_end = 0;
    for line in layout.lines() {
        assert!(
            line.top.is_finite()
                && finite_nonneg(line.height)
                && line.x.is_finite()
                && finite_nonneg(line.width),
            "{what}: line {line:?}"
        );
        let (g, b) = (&line.glyphs, &line.bytes);
        assert!(
            g.start <= g.end && g.end <= glyphs.len() && g.start >= last_glyph_end,
            "{what}: line glyphs {g:?} of {}",
            glyphs.len()
        );
        last_glyph_end = g.end;
        assert!(
            b.start <= b.end
                && b.end <= text.len()
                && text.is_char_boundary(b.start)
                && text.is_char_boundary(b.end),
            "{what}: line bytes {b:?} of {}",
            text.len()
        );
        assert!(
            line.ink_y.0 <= line.ink_y.1 || g.is_empty(),
            "{what}: ink_y"
        );
    }
}

/// Decodes `data`, lays the text out every way and draws it; panics on a
/// non-finite or inconsistent layout.
pub fn check(data: &[u8]) {
    let Ok(input) = decode(data) else {
        return;
    };
    super::common::debug_input(&(&input.style, &input.widths, input.text.len()));
    // Parsing the embedded font costs far more than a layout: keep one per
    // thread (its glyph cache bounded).
    thread_local! {
        static TEXT: std::cell::RefCell<TextSystem> = std::cell::RefCell::new(TextSystem::new());
    }
    TEXT.with(|ts| {
        let mut ts = ts.borrow_mut();
        if ts.cached_glyphs() > 4096 {
            ts.clear_glyph_cache();
        }
        check_input(&input, &mut ts);
    });
    // The same text in both forced directions, and through a fallback chain
    // (Arabic, Devanagari, CJK subsets after the default font): bidi
    // reordering, run itemization by font and script, every shaper path.
    thread_local! {
        static FALLBACK: std::cell::RefCell<TextSystem> = std::cell::RefCell::new({
            let mut ts = TextSystem::new();
            for font in [
                &include_bytes!("../../fonts/NotoSansArabic-subset.ttf")[..],
                &include_bytes!("../../fonts/NotoSansDevanagari-subset.ttf")[..],
                &include_bytes!("../../fonts/DroidSansFallback-subset.ttf")[..],
            ] {
                // The committed fonts load; a failure would show as boxes.
                let _ = ts.add_fallback_font(font);
            }
            ts
        });
    }
    FALLBACK.with(|ts| {
        let mut ts = ts.borrow_mut();
        if ts.cached_glyphs() > 4096 {
            ts.clear_glyph_cache();
        }
        check_directions(&input, &mut ts);
    });
}

/// Layouts of `input` with each base direction: finite, byte-valid, equal
/// to the cached block's, drawable.
fn check_directions(input: &Input, ts: &mut TextSystem) {
    let mut canvas = Canvas::new(64, 32).expect("small canvas");
    let mut masks = MaskScratch::default();
    let w = input.widths[0];
    // The first 2,000 characters: the 100,000-character case is the main
    // check's; here it would only repeat the same runs.
    let end = input
        .text
        .char_indices()
        .nth(2000)
        .map_or(input.text.len(), |(i, _)| i);
    let text = &input.text[..end];
    for dir in [TextDirection::Auto, TextDirection::Rtl, TextDirection::Ltr] {
        let style = input.style.with_direction(dir);
        let layout = ts.layout(text, &style, w);
        check_layout(text, &layout, "direction");
        let mut cached = CachedText::new(text, style);
        assert_eq!(cached.layout(ts, w).size(), layout.size(), "cached {dir:?}");
        let mut painter = Painter::new(canvas.as_pixels_mut(), IVec2::ZERO, ts, &mut masks);
        painter.draw_text(&layout, input.origin, Color::WHITE);
    }
}

fn check_input(input: &Input, ts: &mut TextSystem) {
    let mut cached = CachedText::new(input.text.clone(), input.style);
    let mut canvas = Canvas::new(64, 32).expect("small canvas");
    let mut masks = MaskScratch::default();
    for &w in &input.widths {
        let layout = ts.layout(&input.text, &input.style, w);
        check_layout(&input.text, &layout, "layout");
        assert_eq!(ts.measure(&input.text, &input.style, w), layout.size());
        let c = cached.layout(ts, w);
        assert_eq!(c.size(), layout.size(), "cached vs direct at width {w}");
        assert_eq!(c.glyphs().len(), layout.glyphs().len());
        let mut painter = Painter::new(canvas.as_pixels_mut(), IVec2::ZERO, ts, &mut masks);
        painter.draw_text(&layout, input.origin, Color::WHITE);
    }
    assert!(ts.line_height(&input.style).is_finite());
    // Restyling the cached block must equal a fresh layout in the new style.
    cached.set_style(input.restyle);
    let w = input.widths[0];
    let fresh = ts.layout(&input.text, &input.restyle, w);
    check_layout(&input.text, &fresh, "restyled");
    assert_eq!(cached.layout(ts, w).size(), fresh.size(), "restyled cache");
    check_on_path(input, ts, &mut canvas, &mut masks);
}

/// Text along an arc whose centre, radius, angles and options all come from
/// the decoded (possibly wild) values, so the same bytes decode as before.
/// The layout must not panic or hang, and what it places must be finite.
fn check_on_path(input: &Input, ts: &mut TextSystem, canvas: &mut Canvas, masks: &mut MaskScratch) {
    let w = &input.widths;
    let pick = input.text.len();
    let arc = ArcPath::new(
        input.origin,
        w[0],
        input.style.line_height,
        *w.last().unwrap_or(&1.0) * if pick.is_multiple_of(2) { 1.0 } else { -0.01 },
    );
    let options = PathTextOptions {
        start_offset: if pick.is_multiple_of(3) {
            StartOffset::Fraction(input.restyle.line_height)
        } else {
            StartOffset::Texels(input.origin.y)
        },
        anchor: [TextAnchor::Start, TextAnchor::Middle, TextAnchor::End][pick % 3],
        method: [PathMethod::Align, PathMethod::Stretch][(pick / 3) % 2],
        side: [PathSide::Left, PathSide::Right][(pick / 2) % 2],
        spacing: [PathSpacing::Auto, PathSpacing::Exact][(pick / 5) % 2],
        letter_spacing: input.restyle.size,
        baseline_shift: input.origin.x,
    };
    // The first ON_PATH_CHARS characters only: drawing costs a few mask
    // tiles a glyph at the largest font size, so tens of thousands of
    // glyphs (the text may hold 100,000 characters) take seconds under the
    // fuzzer's instrumentation without reaching any code a shorter text
    // does not.
    let end = input
        .text
        .char_indices()
        .nth(ON_PATH_CHARS)
        .map_or(input.text.len(), |(i, _)| i);
    let text = &input.text[..end];
    let l = ts.layout_on_path(text, &input.style, &arc, &options);
    assert!(l.glyphs().len() + l.hidden_glyphs() <= text.chars().count());
    for g in l.glyphs() {
        assert!(
            g.position.is_finite() && g.distance.is_finite() && g.advance.is_finite(),
            "on path: glyph {g:?}"
        );
        assert!(
            (g.tangent.length() - 1.0).abs() < 1e-3,
            "on path: tangent {g:?}"
        );
        let b = g.byte as usize;
        assert!(b <= text.len() && text.is_char_boundary(b));
    }
    let ink = l.ink_bounds();
    assert!(
        ink.min.is_finite() && ink.max.is_finite(),
        "on path: ink {ink:?}"
    );
    l.band_contains(input.origin, 2.0);
    let mut painter = Painter::new(canvas.as_pixels_mut(), IVec2::ZERO, ts, masks);
    painter.draw_text_on_path(&l, input.origin, Color::WHITE);
}
