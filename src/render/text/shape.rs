//! Shaping: text → glyph ids, advances and kerning for one font and size.
//!
//! This is the seam where a real shaper (rustybuzz, swash) would plug in: the
//! rest of the text stack (wrapping, alignment, drawing) only consumes
//! [`ShapedText`]. The built-in shaper maps one `char` to one glyph through the
//! font's cmap and applies the font's `kern` table pairwise, which fontdue's own
//! `Layout` does not do.

use std::ops::Range;

use super::FontId;

/// What a shaped glyph is, for line breaking and drawing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum GlyphKind {
    /// Visible (or potentially visible) glyph.
    Ink,
    /// A break opportunity: space or tab.
    Space,
}

/// One glyph of shaped text. Units are texels at the shaped size.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ShapedGlyph {
    /// Byte offset of the source character in the text.
    pub byte: u32,
    pub glyph: u16,
    pub advance: f32,
    /// Kerning against the previous glyph of the paragraph (added before this glyph).
    pub kern: f32,
    pub kind: GlyphKind,
    /// Bitmap placement relative to the pen origin on the baseline, y down.
    pub left: i32,
    pub top: i32,
    pub width: u32,
    pub height: u32,
}

/// A glyph's exact outline box `(left, top, width, height)` relative to the
/// pen origin, y down, texels (the bitmap box of its [`ShapedGlyph`] is this
/// rounded out). Only text along a path needs it, so it is collected beside
/// the shaping on request rather than kept in every [`ShapedGlyph`].
pub(crate) type OutlineBox = (f32, f32, f32, f32);

/// Text shaped with one font at one size, split into paragraphs at `'\n'`.
#[derive(Clone, Debug)]
pub(crate) struct ShapedText {
    pub font: FontId,
    pub px: f32,
    pub glyphs: Vec<ShapedGlyph>,
    /// Glyph ranges of the paragraphs; at least one (possibly empty). Most
    /// text is one paragraph, kept inline.
    pub paragraphs: smallvec::SmallVec<[Range<usize>; 1]>,
    /// Font ascent above the baseline, texels (positive).
    pub ascent: f32,
    /// Font descent below the baseline, texels (negative).
    pub descent: f32,
    pub line_gap: f32,
    /// Length of the source text in bytes.
    pub text_len: u32,
}

/// The ellipsis of one font at one size: "…", or "..." when the font lacks
/// it. Looked up when a layout ellipsizes rather than kept with every
/// shaping; the three dots are one glyph repeated, stored once.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Ellipsis {
    glyph: ShapedGlyph,
    count: u8,
}

impl Ellipsis {
    /// Its glyphs, in order.
    pub(crate) fn glyphs(&self) -> impl Iterator<Item = &ShapedGlyph> + Clone {
        std::iter::repeat_n(&self.glyph, usize::from(self.count))
    }

    /// How many glyphs [`Ellipsis::glyphs`] yields.
    pub(crate) fn len(&self) -> usize {
        usize::from(self.count)
    }
}

/// The ellipsis ending text of `text_len` bytes shaped with `font` at `px`
/// texels (its glyphs' source byte is `text_len`).
pub(crate) fn ellipsis(font: &fontdue::Font, px: f32, text_len: u32) -> Ellipsis {
    let ell = font.lookup_glyph_index('…');
    if ell != 0 {
        Ellipsis {
            glyph: glyph_for(font, ell, px, text_len, GlyphKind::Ink).0,
            count: 1,
        }
    } else {
        let dot = font.lookup_glyph_index('.');
        Ellipsis {
            glyph: glyph_for(font, dot, px, text_len, GlyphKind::Ink).0,
            count: 3,
        }
    }
}

fn glyph_for(
    font: &fontdue::Font,
    index: u16,
    px: f32,
    byte: u32,
    kind: GlyphKind,
) -> (ShapedGlyph, OutlineBox) {
    let m = font.metrics_indexed(index, px);
    let height = u32::try_from(m.height).unwrap_or(u32::MAX);
    let glyph = ShapedGlyph {
        byte,
        glyph: index,
        advance: if m.advance_width.is_finite() {
            m.advance_width
        } else {
            0.0
        },
        kern: 0.0,
        kind,
        left: m.xmin,
        top: -(m
            .ymin
            .saturating_add(i32::try_from(height).unwrap_or(i32::MAX))),
        width: u32::try_from(m.width).unwrap_or(u32::MAX),
        height,
    };
    let b = m.bounds;
    let v = (b.xmin, -(b.ymin + b.height), b.width, b.height);
    let outline = if v.0.is_finite() && v.1.is_finite() && v.2.is_finite() && v.3.is_finite() {
        v
    } else {
        (0.0, 0.0, 0.0, 0.0)
    };
    (glyph, outline)
}

/// Shapes `text` with `font` at `px` texels (already sanitised, `0..=MAX_FONT_PX`).
/// With `outlines`, also pushes each glyph's [`OutlineBox`] there, one per
/// glyph of the result, in order.
pub(crate) fn shape(
    font_id: FontId,
    font: &fontdue::Font,
    text: &str,
    px: f32,
    mut outlines: Option<&mut Vec<OutlineBox>>,
) -> ShapedText {
    // One glyph per byte at most; kept to fit below, since widgets keep
    // their shaping for as long as they show the text.
    let mut glyphs = Vec::with_capacity(text.len());
    let mut paragraphs = smallvec::SmallVec::new();
    let mut para_start = 0;
    let mut prev: Option<u16> = None;
    let space = font.lookup_glyph_index(' ');
    for (byte, ch) in text.char_indices() {
        // Offsets past 4 GiB saturate, like `text_len`.
        let byte = u32::try_from(byte).unwrap_or(u32::MAX);
        if ch == '\n' {
            paragraphs.push(para_start..glyphs.len());
            para_start = glyphs.len();
            prev = None;
            continue;
        }
        let (index, kind) = match ch {
            ' ' | '\t' | '\u{a0}' => (space, GlyphKind::Space),
            // Other control characters have no glyph and no advance.
            c if c.is_control() => continue,
            c => (font.lookup_glyph_index(c), GlyphKind::Ink),
        };
        let (mut g, outline) = glyph_for(font, index, px, byte, kind);
        if let Some(o) = outlines.as_deref_mut() {
            o.push(outline);
        }
        if ch == '\u{a0}' {
            g.kind = GlyphKind::Ink; // no-break space: never a break opportunity
        }
        if let Some(p) = prev {
            g.kern = font
                .horizontal_kern_indexed(p, index, px)
                .filter(|k| k.is_finite())
                .unwrap_or(0.0);
        }
        prev = Some(index);
        glyphs.push(g);
    }
    paragraphs.push(para_start..glyphs.len());
    glyphs.shrink_to_fit();

    let text_len = u32::try_from(text.len()).unwrap_or(u32::MAX);
    let lm = font.horizontal_line_metrics(px);
    let finite = |v: f32| if v.is_finite() { v } else { 0.0 };
    ShapedText {
        font: font_id,
        px,
        glyphs,
        paragraphs,
        ascent: lm.map_or(px * 0.8, |m| finite(m.ascent)),
        descent: lm.map_or(-px * 0.2, |m| finite(m.descent)),
        line_gap: lm.map_or(0.0, |m| finite(m.line_gap)),
        text_len,
    }
}
