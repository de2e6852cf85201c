//! Whole-text coverage masks: the glyph bitmaps of one laid-out text merged
//! into a single coverage image, cached per distinct text, so a label is
//! blended as a few long rows instead of one short row per glyph row (a
//! 12-texel glyph row is mostly per-row overhead).
//!
//! A mask is only made when no two glyphs put coverage on the same texel.
//! Then blending the mask is byte-identical to blending the glyphs one by
//! one, because a glyph's zero coverage leaves a texel's bytes exactly as
//! they were: every texel is changed by at most one glyph, with that
//! glyph's coverage. Text whose glyphs touch (tight kerning, combining
//! marks, script joins) keeps the glyph-by-glyph path.
//!
//! The key is the text's content (size, and font, glyph and whole-texel
//! position of each drawn glyph), hashed and then compared in full, so
//! identical texts in different widgets ("OK" on every dialog) share one
//! mask, and a hash collision only costs the fast path.

use std::hash::Hasher;
use std::sync::atomic::{AtomicU32, AtomicU64, Ordering};

use super::clock::{ClockCache, FxHasher};
use super::glyph_cache::{GlyphCache, GlyphKey};
use super::layout::{PositionedGlyph, TextLayout};
use crate::render::CacheLimits;

/// Masks larger than this (bytes = texels) are not made: a paragraph's
/// mask would be mostly the empty space between its lines.
const MAX_MASK_TEXELS: usize = 64 * 1024;

/// The next [`TextMask::id`] (from 1).
static NEXT_MASK_ID: AtomicU64 = AtomicU64::new(1);

/// What identifies one drawn glyph of a text.
#[derive(Clone, Copy, PartialEq, Eq)]
struct MaskGlyph {
    font: u32,
    glyph: u16,
    x: i32,
    baseline: i32,
    /// The bitmap's corner relative to `x` and `baseline`: the raster's,
    /// moved by the shaper's offset (marks).
    left: i32,
    top: i32,
}

impl MaskGlyph {
    fn of(g: &PositionedGlyph) -> Self {
        Self {
            font: g.font.0,
            glyph: g.glyph,
            x: g.x,
            baseline: g.baseline,
            left: g.left,
            top: g.top,
        }
    }
}

/// The merged coverage of one text, placed relative to the layout's
/// top-left corner (whole texels, y down).
pub(crate) struct TextMask {
    /// The [`TextLayout::id`] this mask last matched (0: none yet).
    verified: AtomicU32,
    /// Unique to this build of the mask in the process (a mask evicted and
    /// made again gets a new one), so what is derived from it can be keyed by it.
    pub id: u64,
    px_bits: u32,
    glyphs: Vec<MaskGlyph>,
    /// Left edge of the mask relative to the layout origin, texels.
    pub x: i32,
    /// Top edge of the mask relative to the layout origin, texels.
    pub y: i32,
    /// Width, texels (0: no mask, draw the glyphs one by one).
    pub width: usize,
    /// Coverage, row-major, `width` bytes a row; empty when there is no mask.
    pub coverage: Vec<u8>,
    /// Per row, the columns from its first to past its last nonzero texel
    /// (what a draw needs to blend).
    pub spans: Vec<[u32; 2]>,
}

impl TextMask {
    /// Rows, or 0 when the text has no mask.
    pub(crate) fn height(&self) -> usize {
        self.coverage.len().checked_div(self.width).unwrap_or(0)
    }

    fn matches(&self, px_bits: u32, layout: &TextLayout) -> bool {
        // A layout never changes once made, so one that matched at its own
        // size matches again.
        let own = px_bits == layout.px.to_bits();
        if own && self.verified.load(Ordering::Relaxed) == layout.id {
            return true;
        }
        let same = self.px_bits == px_bits
            && self
                .glyphs
                .iter()
                .copied()
                .eq(drawn(layout).map(MaskGlyph::of));
        if same && own {
            self.verified.store(layout.id, Ordering::Relaxed);
        }
        same
    }
}

/// The glyphs of `layout` that have a bitmap, in drawing order (what
/// [`Painter::draw_text`](crate::render::Painter::draw_text) visits).
pub(crate) fn drawn(layout: &TextLayout) -> impl Iterator<Item = &PositionedGlyph> {
    layout.lines().iter().flat_map(|line| {
        layout
            .glyphs()
            .get(line.glyphs.clone())
            .unwrap_or(&[])
            .iter()
            .filter(|g| g.width != 0 && g.height != 0)
    })
}

/// The cache key of `layout` drawn at `px_bits` (an `f32`'s bits).
pub(super) fn content_hash(px_bits: u32, layout: &TextLayout) -> u64 {
    let mut h = FxHasher::default();
    h.write_u32(px_bits);
    for g in drawn(layout) {
        h.write_u64(u64::from(g.font.0) << 16 | u64::from(g.glyph));
        h.write_u64(u64::from(g.x.cast_unsigned()) << 32 | u64::from(g.baseline.cast_unsigned()));
        h.write_u64(u64::from(g.left.cast_unsigned()) << 32 | u64::from(g.top.cast_unsigned()));
    }
    h.finish()
}

/// Text masks within a byte budget (the same figure as
/// [`CacheLimits::glyph_bytes`], a budget of its own), evicted by clock.
pub(crate) struct MaskCache {
    cache: ClockCache<u64, TextMask>,
    builds: u64,
}

impl Default for MaskCache {
    fn default() -> Self {
        Self {
            cache: ClockCache::new(CacheLimits::default().glyph_bytes, usize::MAX),
            builds: 0,
        }
    }
}

impl MaskCache {
    /// The mask of `layout` at `px` texels per em, made on first request
    /// from the glyph bitmaps in `glyphs` (rasterized there if missing);
    /// `None` when the text is drawn glyph by glyph (touching glyphs, too
    /// large, a hash collision).
    pub(super) fn get_or_build(
        &mut self,
        layout: &TextLayout,
        px: f32,
        glyphs: &mut GlyphCache,
        fonts: &[std::sync::Arc<fontdue::Font>],
    ) -> Option<&TextMask> {
        let px_bits = px.to_bits();
        let key = if px_bits == layout.px.to_bits() {
            layout.mask_key()
        } else {
            content_hash(px_bits, layout)
        };
        let builds = &mut self.builds;
        let mask = self.cache.get_or_insert_with(key, || {
            *builds += 1;
            let mut mask = build(layout, px_bits, glyphs, fonts);
            // Unique across text systems: a `MaskScratch` may be shared by
            // painters of several, and keys what it keeps by this id.
            mask.id = NEXT_MASK_ID.fetch_add(1, Ordering::Relaxed);
            let payload = mask.coverage.capacity()
                + mask.spans.capacity() * std::mem::size_of::<[u32; 2]>()
                + mask.glyphs.capacity() * std::mem::size_of::<MaskGlyph>();
            (mask, payload)
        });
        (mask.width != 0 && mask.matches(px_bits, layout)).then_some(mask)
    }

    /// Masks made since creation.
    pub(super) fn builds(&self) -> u64 {
        self.builds
    }

    pub(super) fn len(&self) -> usize {
        self.cache.len()
    }

    pub(super) fn bytes(&self) -> usize {
        self.cache.bytes()
    }

    pub(super) fn set_budget(&mut self, bytes: usize) {
        self.cache.set_limits(bytes, usize::MAX);
    }

    pub(super) fn clear(&mut self) {
        self.cache.clear();
    }
}

/// Merges the glyph bitmaps of `layout`; a mask of width 0 when they touch
/// or the result would be too large.
fn build(
    layout: &TextLayout,
    px_bits: u32,
    glyphs: &mut GlyphCache,
    fonts: &[std::sync::Arc<fontdue::Font>],
) -> TextMask {
    let keys: Vec<MaskGlyph> = drawn(layout).map(MaskGlyph::of).collect();
    let none = |keys: Vec<MaskGlyph>| TextMask {
        verified: AtomicU32::new(0),
        id: 0,
        px_bits,
        glyphs: keys,
        x: 0,
        y: 0,
        width: 0,
        coverage: Vec::new(),
        spans: Vec::new(),
    };
    // Each glyph's bitmap rect (i64: positions are user-influenced i32s).
    let mut bbox: Option<[i64; 4]> = None;
    let mut placed = Vec::with_capacity(keys.len());
    for k in &keys {
        let key = GlyphKey {
            font: super::FontId(k.font),
            glyph: k.glyph,
            px_bits,
        };
        // As `TextSystem::raster`: an unknown font or glyph draws nothing.
        let Some(font) = fonts.get(k.font as usize) else {
            continue;
        };
        if k.glyph >= font.glyph_count() {
            continue;
        }
        let r = glyphs.get_or_rasterize(key, font);
        if r.width == 0 || r.height == 0 {
            continue;
        }
        let x = i64::from(k.x) + i64::from(k.left);
        let y = i64::from(k.baseline) + i64::from(k.top);
        let rect = [x, y, x + i64::from(r.width), y + i64::from(r.height)];
        bbox = Some(match bbox {
            None => rect,
            Some(b) => [
                b[0].min(rect[0]),
                b[1].min(rect[1]),
                b[2].max(rect[2]),
                b[3].max(rect[3]),
            ],
        });
        placed.push((key, rect));
    }
    let Some(b) = bbox else {
        return none(keys);
    };
    let (Ok(w), Ok(h), Ok(x0), Ok(y0)) = (
        usize::try_from(b[2] - b[0]),
        usize::try_from(b[3] - b[1]),
        i32::try_from(b[0]),
        i32::try_from(b[1]),
    ) else {
        return none(keys);
    };
    if w.checked_mul(h).is_none_or(|n| n > MAX_MASK_TEXELS) {
        return none(keys);
    }
    let mut coverage = vec![0u8; w * h];
    for (key, rect) in placed {
        let Some(font) = fonts.get(key.font.0 as usize) else {
            continue;
        };
        let r = glyphs.get_or_rasterize(key, font);
        let gw = r.width as usize;
        // Offsets inside the box, which contains `rect`.
        let (Ok(dx), Ok(dy)) = (
            usize::try_from(rect[0] - b[0]),
            usize::try_from(rect[1] - b[1]),
        ) else {
            return none(keys);
        };
        for (row, src) in r.coverage.chunks_exact(gw).enumerate() {
            let at = (dy + row) * w + dx;
            let Some(dst) = coverage.get_mut(at..at + gw) else {
                return none(keys);
            };
            for (d, &s) in dst.iter_mut().zip(src) {
                if s != 0 {
                    if *d != 0 {
                        // Two glyphs on one texel: blending them in turn is
                        // not blending their sum.
                        return none(keys);
                    }
                    *d = s;
                }
            }
        }
    }
    let spans = coverage
        .chunks_exact(w)
        .map(|row| {
            let first = row.iter().position(|&c| c != 0).unwrap_or(0);
            let end = row.iter().rposition(|&c| c != 0).map_or(first, |l| l + 1);
            [first, end].map(|v| u32::try_from(v).unwrap_or(u32::MAX))
        })
        .collect();
    TextMask {
        verified: AtomicU32::new(0),
        id: 0,
        px_bits,
        glyphs: keys,
        x: x0,
        y: y0,
        width: w,
        coverage,
        spans,
    }
}

#[cfg(all(test, feature = "default-font"))]
mod tests {
    use glam::{IVec2, Vec2};

    use crate::geom::Rect;
    use crate::render::blend::blend_solid;
    use crate::render::irect::{IRect, to_i32};
    use crate::render::{Canvas, Color, MaskScratch, Painter, TextLayout, TextStyle, TextSystem};

    const W: u32 = 150;
    const H: u32 = 90;

    /// Backgrounds: 0 one whose bytes all differ from their neighbours;
    /// 1..=5 flat colours (a panel; five, so the flat tables are replaced);
    /// 6 flat above a pattern below (rows of both kinds in one text);
    /// 7 a vertical gradient (each row flat, in a colour of its own).
    #[expect(
        clippy::cast_possible_truncation,
        reason = "a pattern wrapping to a byte"
    )]
    fn canvas(bg: usize) -> Canvas {
        let mut c = Canvas::new(W, H).expect("canvas");
        let flat = [
            [31, 36, 48, 255],
            [61, 99, 221, 255],
            [0, 0, 0, 0],
            [40, 20, 10, 128],
            [255; 4],
        ];
        for (i, b) in c.pixels_mut().iter_mut().enumerate() {
            let pattern = (i * 37 + i / 600) as u8;
            *b = match bg {
                1..=5 => flat[bg - 1][i % 4],
                6 if i < (W * 20 * 4) as usize => flat[0][i % 4],
                7 => {
                    let row = i / (W as usize * 4);
                    [(row * 3) as u8, 40, (200 - row) as u8, 255][i % 4]
                }
                _ => pattern,
            };
        }
        c
    }

    /// Glyph by glyph, each texel blended on its own: what `draw_text` did
    /// before masks, written out plainly.
    #[expect(
        clippy::cast_possible_wrap,
        clippy::cast_sign_loss,
        reason = "test glyphs and canvases are small; indices are inside the clip"
    )]
    fn reference(
        c: &mut Canvas,
        ts: &mut TextSystem,
        layout: &TextLayout,
        origin: Vec2,
        clip: IRect,
        color: Color,
    ) {
        let (ox, oy) = (to_i32(origin.x.round()), to_i32(origin.y.round()));
        let src = color.premultiplied();
        let px = layout.font_size();
        for g in super::drawn(layout) {
            let Some(r) = ts.raster(g.font, g.glyph, px) else {
                continue;
            };
            let (rx, ry) = (ox + g.x + g.left, oy + g.baseline + g.top);
            let (w, h) = (r.width as i32, r.height as i32);
            let coverage = r.coverage.clone();
            for y in ry.max(clip.y0)..(ry + h).min(clip.y1) {
                for x in rx.max(clip.x0)..(rx + w).min(clip.x1) {
                    let cov = coverage[((y - ry) * w + (x - rx)) as usize];
                    let i = ((y as u32 * W + x as u32) * 4) as usize;
                    blend_solid(&mut c.pixels_mut()[i..i + 4], src, u32::from(cov));
                }
            }
        }
    }

    /// Drawing through a mask gives the bytes of drawing glyph by glyph,
    /// for texts with and without a mask, under clips that cut them on
    /// every side, and drawn a second time from the cache.
    #[test]
    fn one_scratch_shared_by_two_text_systems_keeps_their_texts_apart() {
        // Each system's first mask: the same build count in both, so only
        // an id unique across systems keeps the flat texts apart.
        let mut masks = MaskScratch::default();
        for text in ["Left label", "Other words"] {
            let mut ts = TextSystem::new();
            let layout = ts.layout(text, &TextStyle::sized(16.0), f32::INFINITY);
            assert!(ts.text_mask(&layout, 16.0).is_some());
            let origin = Vec2::new(5.0, 20.0);
            let color = Color::rgb(240, 242, 248);
            let mut got = canvas(1);
            Painter::new(got.as_pixels_mut(), IVec2::ZERO, &mut ts, &mut masks)
                .draw_text(&layout, origin, color);
            let mut want = canvas(1);
            let all = IRect::new(0, 0, W.cast_signed(), H.cast_signed());
            reference(&mut want, &mut ts, &layout, origin, all, color);
            assert!(got.pixels() == want.pixels(), "{text:?}");
        }
    }

    #[test]
    #[expect(clippy::cast_possible_wrap, reason = "test coordinates are small")]
    fn masked_text_equals_glyph_by_glyph() {
        let mut ts = TextSystem::new();
        let texts = [
            ("Label 3.14 value", 12.0, f32::INFINITY),
            ("Hello, AVATAR fi ffl", 14.0, f32::INFINITY),
            // Decomposed accents: the mark's bitmap meets its base's.
            ("Cafe\u{301} nai\u{308}ve", 16.0, f32::INFINITY),
            ("नमस्ते दुनिया", 15.0, f32::INFINITY),
            ("مرحبا بالعالم", 15.0, f32::INFINITY),
            // Marks the font places by offset (GPOS), clear of their bases.
            ("بَتَ كَتَبَ", 30.0, f32::INFINITY),
            ("wrapped words in a narrow box of text", 10.5, 60.0),
            ("Big", 70.0, f32::INFINITY),
        ];
        let clips = [
            IRect::new(0, 0, W as i32, H as i32),
            IRect::new(13, 7, 61, 40),
            IRect::new(30, 0, 150, 22),
            IRect::new(0, 15, 17, 90),
        ];
        let mut masks = MaskScratch::default();
        let mut with_mask = 0;
        for (text, size, width) in texts {
            let layout = ts.layout(text, &TextStyle::sized(size), width);
            if ts.text_mask(&layout, layout.font_size()).is_some() {
                with_mask += 1;
            }
            for (k, clip) in clips.iter().enumerate() {
                for (pass, bg) in [
                    (0, 0),
                    (1, 0),
                    (0, 1),
                    (1, 2),
                    (0, 3),
                    (1, 4),
                    (0, 5),
                    (1, 6),
                    (0, 7),
                ] {
                    let origin = Vec2::new(-4.0 + 9.0 * k as f32, 3.0 + 5.0 * pass as f32);
                    let color = [Color::rgb(240, 242, 248), Color::rgba(90, 200, 30, 140)][pass];
                    let mut got = canvas(bg);
                    {
                        let mut p =
                            Painter::new(got.as_pixels_mut(), IVec2::ZERO, &mut ts, &mut masks);
                        let r = Rect::from_min_max(
                            Vec2::new(clip.x0 as f32, clip.y0 as f32),
                            Vec2::new(clip.x1 as f32, clip.y1 as f32),
                        );
                        p.push_clip(r);
                        p.draw_text(&layout, origin, color);
                    }
                    let mut want = canvas(bg);
                    reference(&mut want, &mut ts, &layout, origin, *clip, color);
                    assert!(
                        got.pixels() == want.pixels(),
                        "{text:?} clip {clip:?} pass {pass} background {bg}: first difference at byte {:?}",
                        got.pixels()
                            .iter()
                            .zip(want.pixels())
                            .position(|(a, b)| a != b)
                    );
                }
            }
        }
        // Both paths were compared above: joined Arabic and the Latin
        // lines' neighbours aside, most texts have a mask.
        assert!(with_mask >= 4, "only {with_mask} of the texts had a mask");
        for (text, masked) in [
            ("Label 3.14 value", true),
            ("AVATAR", true),
            // Joined letters, and marks stacked on one base, meet.
            ("مرحبا", false),
            ("e\u{301}\u{301}\u{301}", false),
        ] {
            let l = ts.layout(text, &TextStyle::sized(16.0), f32::INFINITY);
            assert_eq!(ts.text_mask(&l, 16.0).is_some(), masked, "{text:?}");
        }
    }
}
