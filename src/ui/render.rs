//! The paint entry points of a [`Ui`]; the work is the paint pass
//! (`passes::paint`, whose docs list every source of damage).

use super::Ui;
use crate::passes::paint::DEFAULT_BACKGROUND;
use crate::render::{
    CacheLimits, CacheUsage, Canvas, Color, Damage, PixelRect, ScrollCopy, TextSystem,
};

impl Ui {
    /// The background every repaint starts from, until
    /// [`Ui::set_background`]: fully transparent, so the texture shows only
    /// what widgets paint (a root panel usually paints the backdrop) and hosts
    /// can blend the UI over a surface.
    pub const DEFAULT_BACKGROUND: Color = DEFAULT_BACKGROUND;

    /// The UI's canvas: premultiplied sRGB RGBA8 texels as of the last
    /// [`Ui::render`] (empty before the first one). Its size is
    /// [`Ui::canvas_size`] rounded up to whole texels. Under
    /// [`ScrollCopy::Host`] only the rects repainted since a scroll's move
    /// are current inside that move's texels (the host's texture holds the
    /// rest).
    pub fn canvas(&self) -> &Canvas {
        &self.core.gfx.canvas
    }

    /// The UI's fonts and glyph cache (for measuring outside a widget).
    pub fn text(&self) -> &TextSystem {
        &self.core.text
    }

    /// The UI's fonts and glyph cache, mutably (to add fonts from bytes).
    pub fn text_mut(&mut self) -> &mut TextSystem {
        &mut self.core.text
    }

    /// The memory bounds of this UI's caches (see [`CacheLimits`]).
    pub fn cache_limits(&self) -> CacheLimits {
        self.core.gfx.limits
    }

    /// Sets the memory bounds of this UI's caches (glyphs, outlines, paint
    /// scratch, pending damage; see [`CacheLimits`] and the crate docs),
    /// evicting down to them now. What is drawn does not change.
    pub fn set_cache_limits(&mut self, limits: CacheLimits) {
        let core = &mut self.core;
        core.gfx.limits = limits;
        core.text.set_cache_limits(&limits);
        core.gfx.scratch.set_limit(limits.paint_scratch_bytes);
        core.gfx
            .scratch
            .masks
            .flat_texts
            .set_limit(limits.glyph_bytes);
        core.tree.damage.set_limit(limits.damage_rects);
        core.tree.paint_parts_limit = limits.paint_parts.max(1);
    }

    /// What the bounded caches hold right now, to compare with
    /// [`Ui::cache_limits`].
    pub fn cache_usage(&self) -> CacheUsage {
        let core = &self.core;
        let text = &core.text;
        let (outlines, outline_bytes) = text.cached_outlines();
        let (text_masks, text_mask_bytes) = text.cached_text_masks();
        CacheUsage {
            glyphs: text.cached_glyphs(),
            glyph_bytes: text.cached_glyph_bytes(),
            glyph_evictions: text.glyph_evictions(),
            outlines,
            outline_bytes,
            paint_scratch_bytes: core.gfx.scratch.target_capacity(),
            mask_bytes: core.gfx.scratch.masks.bytes(),
            text_masks,
            text_mask_bytes,
            damage_rects: core.tree.damage.len(),
            paint_parts: core.tree.paint_parts.len(),
        }
    }

    /// The colour each repaint clears to (straight-alpha sRGB).
    pub fn background(&self) -> Color {
        self.core.gfx.background
    }

    /// Sets the colour each repaint clears to; the next render repaints the
    /// whole canvas when it changed. Default: [`Ui::DEFAULT_BACKGROUND`].
    pub fn set_background(&mut self, color: Color) {
        if self.core.gfx.background != color {
            self.core.gfx.background = color;
            self.core.gfx.full = true;
        }
    }

    /// Who makes the move of a scroll by copy (default
    /// [`ScrollCopy::Canvas`]).
    pub fn scroll_copy(&self) -> ScrollCopy {
        self.core.gfx.scroll_copy
    }

    /// Sets who makes the move of a scroll by copy: a host that copies
    /// [`Damage::moved`] in its GPU texture itself sets [`ScrollCopy::Host`]
    /// and the canvas skips moving its texels (see there for what the canvas
    /// then holds). Switching back to [`ScrollCopy::Canvas`] repaints the
    /// whole canvas at the next render, so it is whole again.
    pub fn set_scroll_copy(&mut self, copy: ScrollCopy) {
        let gfx = &mut self.core.gfx;
        if gfx.scroll_copy == ScrollCopy::Host && copy == ScrollCopy::Canvas {
            gfx.full = true;
        }
        gfx.scroll_copy = copy;
    }

    /// Makes the next [`Ui::render`] repaint (and report) the whole canvas,
    /// e.g. after the host lost the texture.
    pub fn request_full_repaint(&mut self) {
        self.core.gfx.full = true;
    }

    /// Brings the canvas up to date and returns the texel rects that changed
    /// (disjoint, inside the canvas, at most a few) for a partial upload.
    ///
    /// Runs [`Ui::update`], collects the damage (see the module docs of
    /// `passes::paint`: geometry changes, paint requests, removals, popups; the
    /// whole canvas on the first frame, after a resize or a background
    /// change), and repaints each dirty rect: clear to the background, then
    /// every visible widget whose paint bounds meet the rect, in paint order
    /// ([`Ui::paint_order`]), each with its painter clipped to its paint
    /// bounds. Clears all paint flags.
    ///
    /// A frame in which nothing changed returns an empty slice, writes no
    /// texel and allocates nothing. Takes the geometric damage that
    /// [`Ui::drain_damage`] would return.
    ///
    /// After a scroll by whole texels of a widget that
    /// [scrolls by copy](crate::Widget::scrolls_by_copy) the pixels already
    /// drawn are moved inside the canvas and only the strip that came into
    /// view (and what did not move with the content) is repainted; the rects
    /// returned then also cover the moved texels, which the host must upload
    /// (with [`ScrollCopy::Host`] they do not: the host makes the move).
    pub fn render(&mut self) -> &[PixelRect] {
        self.core.render()
    }

    /// Texels the last [`Ui::render`] repainted (rects that overlap count
    /// twice), not counting those a scroll by copy moved. 0 after an idle
    /// frame.
    pub fn repainted_texels(&self) -> u64 {
        self.core.gfx.repainted
    }

    /// [`Ui::render`], returning the repainted rects together with the
    /// canvas, for a host that uploads them (see [`Damage`]).
    pub fn render_damage(&mut self) -> Damage<'_> {
        self.render();
        let gfx = &self.core.gfx;
        let repainted = if gfx.last_move.is_some() {
            &gfx.repaint[..]
        } else {
            gfx.dirty.rects()
        };
        Damage::new(&gfx.canvas, gfx.output_rects(), gfx.last_move, repainted)
    }

    /// Paints the current state from scratch into `target` (resized to the
    /// UI's canvas), leaving the UI's own canvas, damage and flags untouched
    /// (it runs [`Ui::update`] first). The reference that partial repaint is
    /// tested against; also handy for screenshots.
    pub fn render_full_into(&mut self, target: &mut Canvas) {
        self.core.render_full_into(target)
    }
}
