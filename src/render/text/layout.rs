//! Line breaking, truncation and alignment of shaped text into a
//! [`TextLayout`]: glyphs at whole-texel origins, ready to draw.

use std::ops::Range;
use std::sync::atomic::{AtomicU32, AtomicU64, Ordering};

use smallvec::SmallVec;

use crate::geom::{Rect, Size};
use crate::render::irect::to_i32;

use super::FontId;
use super::shape::{Ellipsis, GlyphKind, ShapedGlyph, ShapedText};
use super::style::{TextAlign, TextOverflow, TextStyle, TextWrap};

/// Slack when comparing a line against the max width, so text laid out at
/// exactly its measured width does not wrap because of float summation noise.
const WIDTH_EPSILON: f32 = 1e-3;

/// A glyph placed in a layout. Coordinates are **texels relative to the
/// layout's top-left corner**, y down. Origins are whole texels so the glyph
/// cache can reuse one rasterization per (font, glyph, size).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PositionedGlyph {
    /// Glyph index in the font.
    pub glyph: u16,
    /// The font the glyph is from (the style's, or a fallback font).
    pub font: FontId,
    /// The glyph is in a right-to-left run (odd bidi level): the text
    /// before it is on its right, a caret before it sits at its right edge.
    pub rtl: bool,
    /// Byte offset of the source character (the text length for ellipsis glyphs).
    pub byte: u32,
    /// Pen origin on the baseline, whole texels.
    pub x: i32,
    /// Baseline, whole texels from the layout top.
    pub baseline: i32,
    /// Unsnapped pen position, texels (for carets and hit testing).
    pub pen_x: f32,
    /// Advance width, texels.
    pub advance: f32,
    /// Bitmap left edge relative to `x`.
    pub left: i32,
    /// Bitmap top edge relative to `baseline` (negative above it).
    pub top: i32,
    /// Bitmap width, texels (0 for spaces).
    pub width: u32,
    /// Bitmap height, texels.
    pub height: u32,
}

/// One laid-out line. Texels relative to the layout's top-left.
#[derive(Clone, Debug, PartialEq)]
pub struct LineLayout {
    /// Range into [`TextLayout::glyphs`].
    pub glyphs: Range<usize>,
    /// Byte range of the source text shown on this line (before truncation).
    pub bytes: Range<usize>,
    /// Top of the line box.
    pub top: f32,
    /// Height of the line box.
    pub height: f32,
    /// Baseline, whole texels.
    pub baseline: i32,
    /// Left edge after alignment.
    pub x: f32,
    /// Width without trailing spaces.
    pub width: f32,
    /// Vertical extent of the glyph bitmaps `(top, bottom)`, whole texels.
    pub ink_y: (i32, i32),
    /// The paragraph's base direction is right-to-left (its text starts at
    /// the right).
    pub rtl: bool,
}

/// Text laid out for one font, size, style and maximum width.
///
/// Built by [`TextSystem::layout`](super::TextSystem::layout) (or kept up to
/// date by [`CachedText`](super::CachedText)); drawn with
/// [`Painter::draw_text`](crate::render::Painter::draw_text).
#[derive(Debug)]
pub struct TextLayout {
    pub(crate) font: FontId,
    pub(crate) px: f32,
    pub(crate) glyphs: Vec<PositionedGlyph>,
    /// Most text is one line, kept inline.
    pub(crate) lines: smallvec::SmallVec<[LineLayout; 1]>,
    pub(crate) size: Size,
    pub(crate) truncated: bool,
    /// The ink rect `[x0, y0, x1, y1]` (all 0 when nothing is inked; no
    /// `Option`, whose tag would not fit beside [`Self::id`]).
    pub(crate) ink: [i32; 4],
    /// The whole-text mask key at this layout's own size (see
    /// `mask_cache::content_hash`), taken at the first draw and kept (0:
    /// not yet): the glyphs do not change after layout, so later draws hash
    /// nothing, and a layout that is never drawn never pays for it.
    pub(crate) mask_key: AtomicU64,
    /// Names the layout this one was made as (clones share it: their glyphs
    /// are the same, and no layout changes after it is made), so a mask that
    /// matched it once need not compare its glyphs again. 32 bits: it fits
    /// in the struct's padding (a wrapped id can only be taken for another
    /// layout's by a mask whose content hash that layout also has).
    pub(crate) id: u32,
}

impl Clone for TextLayout {
    fn clone(&self) -> Self {
        Self {
            font: self.font,
            px: self.px,
            glyphs: self.glyphs.clone(),
            lines: self.lines.clone(),
            size: self.size,
            truncated: self.truncated,
            ink: self.ink,
            mask_key: AtomicU64::new(self.mask_key.load(Ordering::Relaxed)),
            id: self.id,
        }
    }
}

/// The next [`TextLayout::id`].
static NEXT_LAYOUT_ID: AtomicU32 = AtomicU32::new(1);

/// Equal when they lay out the same glyphs the same way (the id, which only
/// says where a layout came from, is left out).
impl PartialEq for TextLayout {
    fn eq(&self, other: &Self) -> bool {
        self.font == other.font
            && self.px == other.px
            && self.glyphs == other.glyphs
            && self.lines == other.lines
            && self.size == other.size
            && self.truncated == other.truncated
            && self.ink == other.ink
    }
}

impl TextLayout {
    /// An empty layout (no lines, zero size).
    pub fn empty() -> Self {
        Self {
            font: FontId::DEFAULT,
            px: 0.0,
            glyphs: Vec::new(),
            lines: smallvec::SmallVec::new(),
            size: Size::ZERO,
            truncated: false,
            ink: [0; 4],
            mask_key: AtomicU64::new(0),
            id: 0,
        }
        .with_id()
    }

    /// `self` with a new [`Self::id`] (never 0, which masks take as none).
    fn with_id(mut self) -> Self {
        self.id = NEXT_LAYOUT_ID.fetch_add(1, Ordering::Relaxed).max(1);
        self
    }

    /// [`Self::mask_key`], worked out on first use.
    pub(crate) fn mask_key(&self) -> u64 {
        let kept = self.mask_key.load(Ordering::Relaxed);
        if kept != 0 {
            return kept;
        }
        let key = super::mask_cache::content_hash(self.px.to_bits(), self);
        self.mask_key.store(key, Ordering::Relaxed);
        key
    }

    /// Measured size in texels: widest line (without trailing spaces) × total
    /// line height. This is what layout should reserve.
    pub fn size(&self) -> Size {
        self.size
    }

    /// The font the glyphs belong to (after fallback).
    pub fn font(&self) -> FontId {
        self.font
    }

    /// The font size in texels the glyphs were shaped at.
    pub fn font_size(&self) -> f32 {
        self.px
    }

    /// All glyphs, line by line.
    pub fn glyphs(&self) -> &[PositionedGlyph] {
        &self.glyphs
    }

    /// The lines, top to bottom.
    pub fn lines(&self) -> &[LineLayout] {
        &self.lines
    }

    /// True when text was cut by `max_lines` or ellipsized.
    pub fn is_truncated(&self) -> bool {
        self.truncated
    }

    /// The rect covered by glyph bitmaps, texels relative to the layout origin
    /// (may extend past [`TextLayout::size`], e.g. centred lines or accents).
    /// Use it, translated to the draw origin, as the text's paint bounds.
    pub fn ink_bounds(&self) -> Rect {
        let [x0, y0, x1, y1] = self.ink;
        Rect::from_min_max(
            glam::Vec2::new(x0 as f32, y0 as f32),
            glam::Vec2::new(x1 as f32, y1 as f32),
        )
    }
}

struct LineSpan {
    glyphs: Range<usize>,
    width: f32,
    ellipsis: bool,
    /// The paragraph's base direction is right-to-left.
    rtl: bool,
}

/// Width of `g` as one line, without trailing spaces.
fn ink_width<'a>(g: impl IntoIterator<Item = &'a ShapedGlyph>) -> f32 {
    let mut w = 0.0;
    let mut ink = 0.0;
    for gl in g {
        w += gl.advance;
        if gl.kind == GlyphKind::Ink {
            ink = w;
        }
    }
    ink
}

/// The visual order (left to right) of one line's glyphs `g` (logical
/// order) in a paragraph of base direction `rtl`: UAX #9 L1 (trailing
/// spaces take the paragraph's level) and L2 (from the highest level down
/// to the lowest odd one, every run at that level or above is reversed).
/// `None` when the line is all left-to-right (the order is the identity).
pub(crate) fn visual_order(g: &[ShapedGlyph], rtl: bool) -> Option<Vec<usize>> {
    let base = u8::from(rtl);
    if g.iter().all(|gl| gl.level == 0) && !rtl {
        return None;
    }
    let mut levels: Vec<u8> = g.iter().map(|gl| gl.level).collect();
    for (l, gl) in levels.iter_mut().zip(g).rev() {
        if gl.kind != GlyphKind::Space {
            break;
        }
        *l = base;
    }
    let mut order: Vec<usize> = (0..g.len()).collect();
    let max = levels.iter().copied().max().unwrap_or(0);
    // The lowest odd level at or above the line's lowest (L2 counts levels
    // that do not occur too).
    let min_odd = levels.iter().copied().min().unwrap_or(0) | 1;
    let mut level = max;
    while level >= min_odd && level > 0 {
        let mut i = 0;
        while i < order.len() {
            if levels[order[i]] >= level {
                let start = i;
                while i < order.len() && levels[order[i]] >= level {
                    i += 1;
                }
                order[start..i].reverse();
            } else {
                i += 1;
            }
        }
        level -= 1;
    }
    Some(order)
}

/// Breaks one paragraph (`g`, absolute glyph indices from `base`) into lines.
/// Calls `emit(range, width)`; stops early when `emit` returns false.
fn wrap_paragraph(
    g: &[ShapedGlyph],
    base: usize,
    max_w: f32,
    wrap: bool,
    emit: &mut dyn FnMut(Range<usize>, f32) -> bool,
) -> bool {
    let n = g.len();
    if n == 0 {
        return emit(base..base, 0.0);
    }
    let mut start = 0;
    while start < n {
        let mut w = 0.0f32;
        let mut ink_w = 0.0f32;
        let mut brk: Option<(usize, f32)> = None;
        let mut end = n;
        let mut line_w = None;
        let mut j = start;
        while j < n {
            let gl = &g[j];
            let add = gl.advance;
            if gl.kind == GlyphKind::Space {
                w += add;
                brk = Some((j + 1, ink_w));
                j += 1;
                continue;
            }
            if gl.break_before && j > start {
                brk = Some((j, ink_w));
            }
            if wrap && j > start && w + add > max_w + WIDTH_EPSILON {
                match brk {
                    Some((b, bw)) => {
                        end = b;
                        line_w = Some(bw);
                    }
                    None => {
                        // No break opportunity: cut, but never inside a
                        // cluster (a base and its marks, a ligature).
                        let mut cut = j;
                        while cut > start + 1 && g[cut].byte == g[cut - 1].byte {
                            cut -= 1;
                        }
                        end = cut;
                        line_w = Some(ink_width(&g[start..cut]));
                    }
                }
                break;
            }
            w += add;
            ink_w = w;
            j += 1;
        }
        let width = line_w.unwrap_or(ink_w);
        if !emit(base + start..base + end, width) {
            return false;
        }
        start = end;
    }
    true
}

/// Lays out `shaped` for `style` within `max_width` texels (NaN or infinite:
/// no limit; negative: zero). `ellipsis` is the font's at the shaped size,
/// needed only when `style` ellipsizes (without it nothing is ellipsized).
pub(crate) fn layout(
    shaped: &ShapedText,
    style: &TextStyle,
    max_width: f32,
    ellipsis: Option<&Ellipsis>,
) -> TextLayout {
    let max_w = if max_width.is_nan() {
        f32::INFINITY
    } else {
        max_width.max(0.0)
    };
    let wrap = style.wrap == TextWrap::Word && max_w.is_finite();
    let max_lines = style.max_lines.map_or(usize::MAX, |m| m as usize);
    let ellipsis = ellipsis.filter(|_| style.overflow == TextOverflow::Ellipsis);

    let mut spans: Vec<LineSpan> = Vec::new();
    let mut cut_by_max_lines = false;
    for para in &shaped.paragraphs {
        let g = shaped.glyphs.get(para.glyphs.clone()).unwrap_or(&[]);
        let rtl = para.rtl;
        let cont = wrap_paragraph(g, para.glyphs.start, max_w, wrap, &mut |r, w| {
            if spans.len() >= max_lines {
                cut_by_max_lines = true;
                return false;
            }
            spans.push(LineSpan {
                glyphs: r,
                width: w,
                ellipsis: false,
                rtl,
            });
            true
        });
        if !cont {
            break;
        }
    }

    if let Some(ellipsis) = ellipsis {
        let ell_w = ink_width(ellipsis.glyphs());
        let last = spans.len().saturating_sub(1);
        for (i, span) in spans.iter_mut().enumerate() {
            let too_wide = span.width > max_w + WIDTH_EPSILON;
            let cut_here = cut_by_max_lines && i == last;
            if !(too_wide || cut_here) {
                continue;
            }
            // Keep the longest prefix that leaves room for the ellipsis.
            let g = shaped.glyphs.get(span.glyphs.clone()).unwrap_or(&[]);
            let budget = max_w - ell_w;
            let mut w = 0.0f32;
            let mut keep = 0;
            let mut keep_w = 0.0f32;
            for (k, gl) in g.iter().enumerate() {
                w += gl.advance;
                if w > budget + WIDTH_EPSILON {
                    break;
                }
                if gl.kind == GlyphKind::Ink {
                    keep = k + 1;
                    keep_w = w;
                }
            }
            span.glyphs.end = span.glyphs.start + keep;
            if ell_w <= max_w + WIDTH_EPSILON {
                span.ellipsis = true;
                span.width = keep_w + ell_w;
            } else {
                span.width = keep_w;
            }
        }
    }

    let px = shaped.px;
    let natural = shaped.ascent - shaped.descent + shaped.line_gap;
    let line_h = (natural * style.effective_line_height()).max(0.0);
    let content_w = spans.iter().fold(0.0f32, |m, s| m.max(s.width));
    let align_w = if max_w.is_finite() { max_w } else { content_w };
    let half_leading = (line_h - (shaped.ascent - shaped.descent)) * 0.5;

    let ell_len = ellipsis.map_or(0, Ellipsis::len);
    // Exactly the glyphs pushed below: the layout is kept as long as the text
    // is shown.
    let placed: usize = spans
        .iter()
        .map(|s| s.glyphs.len() + if s.ellipsis { ell_len } else { 0 })
        .sum();
    let mut glyphs = Vec::with_capacity(placed.min(1 << 20));
    let mut lines = smallvec::SmallVec::with_capacity(spans.len());
    let mut ink: Option<[i32; 4]> = None;
    for (i, span) in spans.iter().enumerate() {
        let top = i as f32 * line_h;
        let baseline = to_i32((top + half_leading + shaped.ascent).round());
        // Start and End follow the paragraph's direction.
        let x = match (style.align, span.rtl) {
            (TextAlign::Start, false) | (TextAlign::End, true) => 0.0,
            (TextAlign::Center, _) => ((align_w - span.width) * 0.5).round(),
            (TextAlign::End, false) | (TextAlign::Start, true) => (align_w - span.width).round(),
        };
        let first = glyphs.len();
        let mut ink_y = (i32::MAX, i32::MIN);
        let src = shaped.glyphs.get(span.glyphs.clone()).unwrap_or(&[]);
        let order = visual_order(src, span.rtl);
        let visual = |k: usize| match &order {
            Some(o) => o.get(k).and_then(|&i| src.get(i)),
            None => src.get(k),
        };
        let ell: SmallVec<[&ShapedGlyph; 3]> = ellipsis
            .filter(|_| span.ellipsis)
            .into_iter()
            .flat_map(Ellipsis::glyphs)
            .collect();
        let line_glyphs = (0..src.len()).filter_map(visual);
        // A right-to-left line ends on the left: its ellipsis comes first,
        // and the trailing spaces (visually first too) hang left of `x`.
        let mut pen = x;
        let seq: SmallVec<[&ShapedGlyph; 64]> = if span.rtl {
            let full: f32 = src.iter().map(|g| g.advance).sum::<f32>()
                + ell.iter().map(|g| g.advance).sum::<f32>();
            let hang = full - span.width;
            if hang.is_finite() && hang > 0.0 {
                pen -= hang;
            }
            ell.iter().copied().chain(line_glyphs).collect()
        } else {
            line_glyphs.chain(ell.iter().copied()).collect()
        };
        for gl in seq {
            let gx = to_i32(pen.round());
            let pg = PositionedGlyph {
                glyph: gl.glyph,
                font: gl.font,
                rtl: gl.level % 2 == 1,
                byte: gl.byte,
                x: gx,
                baseline,
                pen_x: pen,
                advance: gl.advance,
                left: gl.left,
                top: gl.top,
                width: gl.width,
                height: gl.height,
            };
            pen += gl.advance;
            if pg.width > 0 && pg.height > 0 {
                let bx0 = gx.saturating_add(gl.left);
                let by0 = baseline.saturating_add(gl.top);
                let bx1 = bx0.saturating_add(i32::try_from(gl.width).unwrap_or(i32::MAX));
                let by1 = by0.saturating_add(i32::try_from(gl.height).unwrap_or(i32::MAX));
                ink_y = (ink_y.0.min(by0), ink_y.1.max(by1));
                ink = Some(match ink {
                    None => [bx0, by0, bx1, by1],
                    Some([a, b, c, d]) => [a.min(bx0), b.min(by0), c.max(bx1), d.max(by1)],
                });
            }
            glyphs.push(pg);
        }
        let src_bytes = |r: &Range<usize>| -> Range<usize> {
            let s = shaped
                .glyphs
                .get(r.start)
                .map_or(shaped.text_len, |g| g.byte) as usize;
            let e = if r.end > r.start {
                shaped.glyphs.get(r.end).map_or(shaped.text_len, |g| g.byte) as usize
            } else {
                s
            };
            s..e.max(s)
        };
        if ink_y.0 > ink_y.1 {
            ink_y = (baseline, baseline);
        }
        lines.push(LineLayout {
            glyphs: first..glyphs.len(),
            bytes: src_bytes(&span.glyphs),
            top,
            height: line_h,
            baseline,
            x,
            width: span.width,
            ink_y,
            rtl: span.rtl,
        });
    }
    let truncated = cut_by_max_lines || spans.iter().any(|s| s.ellipsis);
    let height = spans.len() as f32 * line_h;
    TextLayout {
        font: shaped.font,
        px,
        glyphs,
        lines,
        size: Size::new(
            if content_w.is_finite() {
                content_w
            } else {
                0.0
            },
            if height.is_finite() { height } else { 0.0 },
        ),
        truncated,
        ink: ink.unwrap_or([0; 4]),
        mask_key: AtomicU64::new(0),
        id: 0,
    }
    .with_id()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// [`visual_order`] against unicode-bidi's own L2 reordering over
    /// random level sequences (no trailing spaces, so L1 does not apply).
    #[test]
    fn visual_order_matches_unicode_bidi() {
        let glyph = |level: u8| ShapedGlyph {
            byte: 0,
            glyph: 0,
            font: FontId::DEFAULT,
            advance: 1.0,
            kind: GlyphKind::Ink,
            level,
            break_before: false,
            left: 0,
            top: 0,
            width: 0,
            height: 0,
        };
        let mut seed = 0x9e37_79b9_u32;
        let mut next = |n: u32| {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            seed % n
        };
        for _ in 0..3000 {
            let len = next(24) as usize;
            let rtl = next(2) == 1;
            let levels: Vec<u8> = (0..len)
                .map(|_| u8::try_from(next(6)).unwrap_or(0))
                .collect();
            let g: Vec<ShapedGlyph> = levels.iter().map(|&l| glyph(l)).collect();
            let want = unicode_bidi::BidiInfo::reorder_visual(
                &levels
                    .iter()
                    .map(|&l| unicode_bidi::Level::new(l).expect("level"))
                    .collect::<Vec<_>>(),
            );
            let got = visual_order(&g, rtl).unwrap_or_else(|| (0..len).collect());
            assert_eq!(got, want, "levels {levels:?}");
        }
    }
}
