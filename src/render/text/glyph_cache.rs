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
#[derive(Clone, Debug)]
pub(crate) struct RasterGlyph {
    /// Bitmap left edge relative to the pen origin, texels.
    pub left: i32,
    /// Bitmap top edge relative to the baseline (negative above), texels.
    pub top: i32,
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

impl GlyphCache {
    pub(super) fn get_or_rasterize(&mut self, key: GlyphKey, font: &fontdue::Font) -> &RasterGlyph {
        let rasterizations = &mut self.rasterizations;
        self.cache.get_or_insert_with(key, || {
            *rasterizations += 1;
            let (m, coverage) = font.rasterize_indexed(key.glyph, f32::from_bits(key.px_bits));
            // A size that does not fit fails the length check below.
            let (width, height) = (
                u32::try_from(m.width).unwrap_or(u32::MAX),
                u32::try_from(m.height).unwrap_or(u32::MAX),
            );
            let ok = coverage.len() == width as usize * height as usize;
            let glyph = RasterGlyph {
                left: m.xmin,
                top: -(m
                    .ymin
                    .saturating_add(i32::try_from(height).unwrap_or(i32::MAX))),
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
