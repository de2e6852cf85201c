//! Memory bounds of the caches and scratch buffers a UI keeps between
//! frames, settable by the host ([`Ui::set_cache_limits`](crate::Ui::set_cache_limits),
//! [`TextSystem::set_cache_limits`](super::TextSystem::set_cache_limits)).
//! The crate docs list every cache with its bound.

/// Bounds on what a UI keeps between frames. Every field has a default
/// suited to a game UI of a few hundred widgets; a host showing player
/// content (chat in every script, text whose size animates) can lower them
/// to cap memory, or raise them to trade memory for fewer re-rasterizations.
///
/// Evicting never changes what is drawn: an evicted glyph or outline is
/// rebuilt from the font with the same bytes, and painting through a smaller
/// scratch buffer gives the same texels (partial repaint stays equal to a
/// full repaint).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CacheLimits {
    /// Glyph coverage bitmaps (one per font, glyph and size in texels),
    /// bytes: bitmaps plus a fixed per-entry overhead. Least recently used
    /// glyphs are evicted (clock) when a new one would exceed it; the glyph
    /// being drawn is always kept, so the cache holds at most this plus one
    /// glyph (a glyph at the 512-texel size limit is a few hundred KiB).
    /// The cache of shaped words (Latin text shaped once per word) has a
    /// budget of its own of the same size, and starts over when full; so
    /// has the cache of whole-text coverage masks (each text's glyphs
    /// merged once, so it is blended as a few long rows), evicted by clock.
    /// Texts kept blended over a flat background take at most half of it
    /// (and at most 2 MiB). Default 4 MiB.
    pub glyph_bytes: usize,
    /// Glyph outlines (for text drawn along a path), bytes of path storage
    /// plus a fixed per-entry overhead, and never more than 4096 outlines;
    /// evicted like glyphs. Default 1 MiB.
    pub outline_bytes: usize,
    /// The scratch target a partial repaint renders into, bytes (4 per
    /// texel). A damage rect larger than this is repainted in horizontal
    /// bands that fit (at least one row each), so the buffer never grows
    /// past `max(this, 4 × canvas width)`. Default 4 MiB (a 1024 × 1024 rect
    /// in one piece).
    pub paint_scratch_bytes: usize,
    /// Geometric damage rects (moved, resized, removed widgets, closed
    /// popups) kept between renders. A UI driven for a long time without
    /// [`Ui::render`](crate::Ui::render) or
    /// [`Ui::drain_damage`](crate::Ui::drain_damage) merges them into their
    /// bounding rect when there are more: the repaint covers more texels,
    /// never fewer. Default 256.
    pub damage_rects: usize,
    /// Widgets with a pending partial repaint (`request_paint_rect`, e.g. a
    /// blinking caret) kept between renders; past it, those widgets are
    /// repainted whole instead. Default 64.
    pub paint_parts: usize,
}

impl CacheLimits {
    /// The defaults listed on each field.
    pub const DEFAULT: Self = Self {
        glyph_bytes: 4 << 20,
        outline_bytes: 1 << 20,
        paint_scratch_bytes: 4 << 20,
        damage_rects: 256,
        paint_parts: 64,
    };
}

impl Default for CacheLimits {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// What the bounded caches of a UI hold right now (see [`CacheLimits`]),
/// from [`Ui::cache_usage`](crate::Ui::cache_usage).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[non_exhaustive]
pub struct CacheUsage {
    /// Glyph bitmaps cached.
    pub glyphs: usize,
    /// Bytes accounted to them (compare with [`CacheLimits::glyph_bytes`]).
    pub glyph_bytes: usize,
    /// Glyph bitmaps evicted since the text system was created.
    pub glyph_evictions: u64,
    /// Glyph outlines cached.
    pub outlines: usize,
    /// Bytes accounted to them (compare with [`CacheLimits::outline_bytes`]).
    pub outline_bytes: usize,
    /// Bytes reserved by the partial-repaint scratch target.
    pub paint_scratch_bytes: usize,
    /// Bytes held by the painter's scratch: path coverage masks (at most
    /// 272 KiB), the edges of the last rounded boxes (at most 512 KiB) and
    /// text-over-flat-background tables (at most 4 KiB), and the arena of
    /// texts blended over a flat background with its index (64 KiB growing
    /// to at most 2 MiB, plus at most 128 KiB).
    pub mask_bytes: usize,
    /// Whole-text coverage masks cached (one per distinct text and size).
    pub text_masks: usize,
    /// Bytes accounted to them (compare with [`CacheLimits::glyph_bytes`]).
    pub text_mask_bytes: usize,
    /// Geometric damage rects waiting for the next render.
    pub damage_rects: usize,
    /// Widgets with a partial repaint waiting for the next render.
    pub paint_parts: usize,
}
