//! Glyph outlines as tiny-skia paths, for glyphs drawn at any angle.
//!
//! Upright text reuses one coverage bitmap per (font, glyph, size) because
//! its origins are whole texels. A glyph rotated along a curve has a
//! different sub-texel placement and angle at every occurrence, so rotating
//! a cached bitmap would resample it and blur it. Filling the outline with
//! the glyph's full transform instead gives the same exact-area coverage
//! at every angle. fontdue keeps no outlines after loading, so they come from
//! the font bytes through `ttf-parser` (the parser fontdue itself uses).
//!
//! Outlines are cached in **font units** (y up, as the font stores them), so
//! one entry serves every size, angle and position.

use tiny_skia::{Path, PathBuilder};

use super::FontId;
use super::clock::ClockCache;
use crate::render::CacheLimits;

/// Most outlines kept whatever their size (outlines are cheap to rebuild,
/// and a bound keeps text with every glyph of a CJK font from growing
/// memory without limit); the least recently used go first.
pub(crate) const MAX_OUTLINES: usize = 4096;

/// Collects ttf-parser's outline callbacks into a tiny-skia path.
struct Collect(PathBuilder);

impl ttf_parser::OutlineBuilder for Collect {
    fn move_to(&mut self, x: f32, y: f32) {
        self.0.move_to(x, y);
    }
    fn line_to(&mut self, x: f32, y: f32) {
        self.0.line_to(x, y);
    }
    fn quad_to(&mut self, x1: f32, y1: f32, x: f32, y: f32) {
        self.0.quad_to(x1, y1, x, y);
    }
    fn curve_to(&mut self, x1: f32, y1: f32, x2: f32, y2: f32, x: f32, y: f32) {
        self.0.cubic_to(x1, y1, x2, y2, x, y);
    }
    fn close(&mut self) {
        self.0.close();
    }
}

/// The outline of `glyph` in font units (y up), or `None` for glyphs without
/// one (spaces, bitmap-only glyphs, malformed data).
pub(crate) fn build_outline(font_data: &[u8], glyph: u16) -> Option<Path> {
    let face = ttf_parser::Face::parse(font_data, 0).ok()?;
    let mut collect = Collect(PathBuilder::new());
    face.outline_glyph(ttf_parser::GlyphId(glyph), &mut collect)?;
    collect.0.finish()
}

/// Outlines per (font, glyph), within a byte budget
/// ([`CacheLimits::outline_bytes`](crate::render::CacheLimits::outline_bytes))
/// and at most [`MAX_OUTLINES`] entries, evicted by clock.
pub(crate) struct OutlineCache {
    cache: ClockCache<(FontId, u16), Option<Path>>,
    builds: u64,
}

impl Default for OutlineCache {
    fn default() -> Self {
        Self {
            cache: ClockCache::new(CacheLimits::default().outline_bytes, MAX_OUTLINES),
            builds: 0,
        }
    }
}

/// Heap bytes of a path's point and verb storage.
fn path_bytes(path: &Option<Path>) -> usize {
    path.as_ref().map_or(0, |p| {
        std::mem::size_of_val(p.points()) + std::mem::size_of_val(p.verbs())
    })
}

impl OutlineCache {
    /// The cached outline, built from `font_data` on first request.
    pub(super) fn get_or_build(
        &mut self,
        font: FontId,
        glyph: u16,
        font_data: &[u8],
    ) -> Option<&Path> {
        let builds = &mut self.builds;
        self.cache
            .get_or_insert_with((font, glyph), || {
                *builds += 1;
                let path = build_outline(font_data, glyph);
                let bytes = path_bytes(&path);
                (path, bytes)
            })
            .as_ref()
    }

    /// Outlines built since creation.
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
        self.cache.set_limits(bytes, MAX_OUTLINES);
    }

    pub(super) fn clear(&mut self) {
        self.cache.clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[cfg(feature = "default-font")]
    #[test]
    fn letters_have_outlines_and_spaces_do_not() {
        let data = dejavu::sans::regular();
        let font = fontdue::Font::from_bytes(data, fontdue::FontSettings::default())
            .expect("embedded font");
        let a = build_outline(data, font.lookup_glyph_index('A')).expect("outline of A");
        let b = a.bounds();
        // DejaVu Sans: 2048 units per em, capital A about 1490 units tall.
        assert!(b.top() >= -1.0 && b.bottom() > 1200.0 && b.bottom() < 1700.0);
        assert!(build_outline(data, font.lookup_glyph_index(' ')).is_none());
        assert!(build_outline(b"not a font", 3).is_none());
    }

    #[test]
    #[expect(
        clippy::cast_possible_truncation,
        reason = "MAX_OUTLINES + 10 is far below u16::MAX"
    )]
    fn the_cache_is_bounded() {
        let mut c = OutlineCache::default();
        for g in 0..(MAX_OUTLINES as u16 + 10) {
            c.get_or_build(FontId(0), g, b"");
            assert!(c.len() <= MAX_OUTLINES);
        }
        assert_eq!(c.builds(), MAX_OUTLINES as u64 + 10);
    }
}
