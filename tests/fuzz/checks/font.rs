//! Checker `font`: malformed font bytes through `TextSystem::add_font` —
//! arbitrary bytes, and the embedded DejaVu Sans with bytes overwritten,
//! truncated or spliced (which reaches far deeper into the table parsers
//! than random bytes). A font that loads is then used for everything text
//! does: metrics, layout with wrapping, upright drawing (glyph bitmaps),
//! text along an arc (glyph outlines), and drawing after its glyphs were
//! evicted from a tiny cache.
//!
//! Invariants: no panic (a parser failure is `FontError`); layouts of a
//! loaded font are finite; drawing the same layout twice, the second time
//! from a cache that evicted everything, gives the same texels.

use arbitrary::{Result, Unstructured};
use diegetic::glam::{IVec2, Vec2};
use diegetic::render::{ArcPath, CacheLimits, MaskScratch, PathTextOptions};
use diegetic::{Canvas, Color, FontId, Painter, TextStyle, TextSystem};

#[derive(Debug)]
enum Bytes {
    Raw(Vec<u8>),
    /// DejaVu Sans with `(offset, bytes)` overwritten, then cut to `len`.
    Mutated {
        edits: Vec<(u32, Vec<u8>)>,
        len: Option<u32>,
    },
}

#[derive(Debug)]
struct Input {
    bytes: Bytes,
    text: String,
    size: f32,
    width: f32,
}

const SAMPLE: &[&str] = &[
    "Hamburgefonstiv",
    "AVAW Tof",
    "ÅçÑ ΩЖ",
    "fi fl\n12",
    "",
    " ",
];

fn decode(data: &[u8]) -> Result<Input> {
    let mut u = Unstructured::new(data);
    let bytes = if u.ratio(1, 4)? {
        let n = u.int_in_range(0..=2048)?;
        Bytes::Raw((0..n).map(|_| u.arbitrary()).collect::<Result<_>>()?)
    } else {
        let n = u.int_in_range(1..=8)?;
        let mut edits = Vec::with_capacity(n);
        for _ in 0..n {
            // Most edits land in the table directory and the first tables,
            // where the parsers look first.
            let offset = if u.ratio(1, 2)? {
                u.int_in_range(0..=1024)?
            } else {
                u.arbitrary()?
            };
            let k = u.int_in_range(1..=8)?;
            edits.push((
                offset,
                (0..k).map(|_| u.arbitrary()).collect::<Result<_>>()?,
            ));
        }
        let len = if u.ratio(1, 4)? {
            Some(u.arbitrary()?)
        } else {
            None
        };
        Bytes::Mutated { edits, len }
    };
    let text = (*u.choose(SAMPLE)?).to_string();
    let size = *u.choose(&[0.0, 1.0, 7.5, 13.0, 24.0, 61.0, 511.0, f32::NAN])?;
    let width = *u.choose(&[f32::INFINITY, 0.0, 40.0, 120.0])?;
    Ok(Input {
        bytes,
        text,
        size,
        width,
    })
}

fn font_bytes(b: &Bytes) -> Vec<u8> {
    match b {
        Bytes::Raw(v) => v.clone(),
        Bytes::Mutated { edits, len } => {
            let mut v = dejavu::sans::regular().to_vec();
            for (off, bytes) in edits {
                let at = *off as usize % v.len();
                for (i, b) in bytes.iter().enumerate() {
                    if let Some(slot) = v.get_mut(at + i) {
                        *slot = *b;
                    }
                }
            }
            if let Some(l) = len {
                v.truncate(*l as usize % (v.len() + 1));
            }
            v
        }
    }
}

fn draw(ts: &mut TextSystem, input: &Input, font: FontId) -> Vec<u8> {
    let style = TextStyle::sized(input.size).with_font(font);
    let layout = ts.layout(&input.text, &style, input.width);
    let size = layout.size();
    assert!(
        size.width.is_finite() && size.height.is_finite(),
        "layout size {size:?}"
    );
    for g in layout.glyphs() {
        assert!(g.pen_x.is_finite() && g.advance.is_finite(), "glyph {g:?}");
    }
    let path = ArcPath::new(Vec2::new(60.0, 60.0), 40.0, -3.0, 3.0);
    let on_path = ts.layout_on_path(&input.text, &style, &path, &PathTextOptions::default());
    let mut canvas = Canvas::new(120, 120).expect("small canvas");
    let mut masks = MaskScratch::new();
    {
        let mut p = Painter::new(canvas.as_pixels_mut(), IVec2::ZERO, ts, &mut masks);
        p.clear(Color::BLACK);
        p.draw_text(&layout, Vec2::new(2.0, 2.0), Color::WHITE);
        p.draw_text_on_path(&on_path, Vec2::ZERO, Color::WHITE);
    }
    canvas.pixels().to_vec()
}

pub fn check(data: &[u8]) {
    let Ok(input) = decode(data) else {
        return;
    };
    super::common::debug_input(&input);
    let bytes = font_bytes(&input.bytes);
    let mut ts = TextSystem::without_fonts();
    let Ok(font) = ts.add_font(&bytes) else {
        return;
    };
    let _ = ts.font_name(font);
    let style = TextStyle::sized(input.size).with_font(font);
    assert!(ts.line_height(&style).is_finite());
    assert!(ts.x_height(&style).is_finite());
    let first = draw(&mut ts, &input, font);
    // Evict everything, then draw again: the same texels.
    ts.set_cache_limits(&CacheLimits {
        glyph_bytes: 0,
        outline_bytes: 0,
        ..CacheLimits::default()
    });
    let again = draw(&mut ts, &input, font);
    assert!(first == again, "drawing after eviction changed the texels");
}
