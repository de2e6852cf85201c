//! Rasterized glyph coverage, cached per (font, glyph, size) so unchanged text
//! is never rasterized twice.

use super::FontId;
use super::clock::ClockCache;
use crate::render::CacheLimits;

/// Cache key: glyph origins are snapped to whole texels, so no subpixel bucket.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) struct GlyphKey {
    pub font: FontId,
    pub glyph: u16,
    pub px_bits: u32,
}

/// Coverage bitmap of one glyph (0 = empty, 255 = covered), row-major.
/// Where it goes is the layout's ([`PositionedGlyph`](super::PositionedGlyph)
/// `left` and `top`, which carry the shaper's offset of a mark).
#[derive(Clone, Debug)]
pub(crate) struct RasterGlyph {
    pub width: u32,
    pub height: u32,
    pub coverage: Vec<u8>,
}

/// Glyph bitmaps within a byte budget (see [`CacheLimits::glyph_bytes`]),
/// evicted by clock. Rasterization is deterministic, so an evicted glyph
/// drawn again comes back with the same coverage.
///
/// [`CacheLimits::glyph_bytes`]: crate::render::CacheLimits::glyph_bytes
pub(crate) struct GlyphCache {
    cache: ClockCache<GlyphKey, RasterGlyph>,
    rasterizations: u64,
}

impl Default for GlyphCache {
    fn default() -> Self {
        let limits = CacheLimits::default();
        Self {
            cache: ClockCache::new(limits.glyph_bytes, usize::MAX),
            rasterizations: 0,
        }
    }
}

/// Glyphs smaller than this (texels per em) have no bitmap. Below a texel
/// an em is a speck at best; and fontdue 0.9's rasterizer writes outside
/// its buffer at such scales (DejaVu Sans glyph 5260 at 1e-6 px: a 1 × 1
/// bitmap whose outline spans negative offsets; a debug build aborts, a
/// release build would corrupt memory), found by the text fuzz target once
/// shaping reached glyphs the cmap alone never did.
pub(crate) const MIN_RASTER_PX: f32 = 1.0;

impl GlyphCache {
    pub(super) fn get_or_rasterize(&mut self, key: GlyphKey, font: &fontdue::Font) -> &RasterGlyph {
        let rasterizations = &mut self.rasterizations;
        self.cache.get_or_insert_with(key, || {
            *rasterizations += 1;
            let px = f32::from_bits(key.px_bits);
            // NaN too.
            if px.is_nan() || px < MIN_RASTER_PX {
                let empty = RasterGlyph {
                    width: 0,
                    height: 0,
                    coverage: Vec::new(),
                };
                return (empty, 0);
            }
            let (m, coverage) = font.rasterize_indexed(key.glyph, px);
            // A size that does not fit fails the length check below.
            let (width, height) = (
                u32::try_from(m.width).unwrap_or(u32::MAX),
                u32::try_from(m.height).unwrap_or(u32::MAX),
            );
            let ok = coverage.len() == width as usize * height as usize;
            let glyph = RasterGlyph {
                width: if ok { width } else { 0 },
                height: if ok { height } else { 0 },
                coverage: if ok { coverage } else { Vec::new() },
            };
            let payload = glyph.coverage.capacity();
            (glyph, payload)
        })
    }

    pub(super) fn rasterizations(&self) -> u64 {
        self.rasterizations
    }

    pub(super) fn len(&self) -> usize {
        self.cache.len()
    }

    pub(super) fn bytes(&self) -> usize {
        self.cache.bytes()
    }

    pub(super) fn evictions(&self) -> u64 {
        self.cache.evictions()
    }

    pub(super) fn set_budget(&mut self, bytes: usize) {
        self.cache.set_limits(bytes, usize::MAX);
    }

    pub(super) fn clear(&mut self) {
        self.cache.clear();
    }
}

#[cfg(all(test, feature = "default-font"))]
mod tests {
    use super::*;

    /// Rasterizing every glyph of the default font at sub-texel sizes must
    /// not touch fontdue's rasterizer (it writes out of bounds there; a
    /// debug build aborts on glyph 5260 at 1e-6 px without the guard).
    #[test]
    fn sub_texel_sizes_have_no_bitmap_and_do_not_reach_the_rasterizer() {
        let font =
            fontdue::Font::from_bytes(dejavu::sans::regular(), fontdue::FontSettings::default())
                .expect("the default font parses");
        let mut cache = GlyphCache::default();
        for px in [1e-7f32, 1e-6, 0.3, 0.999] {
            for glyph in [0, 5260, font.glyph_count() - 1] {
                let key = GlyphKey {
                    font: super::super::FontId::DEFAULT,
                    glyph,
                    px_bits: px.to_bits(),
                };
                let g = cache.get_or_rasterize(key, &font);
                assert_eq!((g.width, g.height), (0, 0));
            }
        }
        let key = GlyphKey {
            font: super::super::FontId::DEFAULT,
            glyph: font.lookup_glyph_index('A'),
            px_bits: 1.0f32.to_bits(),
        };
        assert!(
            cache.get_or_rasterize(key, &font).width > 0,
            "one texel per em still draws"
        );
    }
}
