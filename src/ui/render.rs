//! The render pass of a [`Ui`]: collect damage, repaint only the dirty rects
//! of the UI's canvas, report them for partial upload.
//!
//! Damage sources (Slint's model — each widget remembers its last paint
//! bounds, see [`PaintItem::paint_bounds`]):
//! - the geometry pass: a widget whose paint bounds or rect changed (moved,
//!   resized, shown, hidden, re-clipped, scrolled) damages its old and new
//!   bounds; removed widgets and closed popups damage their last bounds;
//! - paint requests: a widget that requested paint damages its remembered
//!   bounds and its freshly computed ones (they differ when
//!   [`Widget::paint_bounds`] depends on state, e.g. a focus ring);
//! - partial paint requests (`request_paint_rect`, e.g. a blinking caret):
//!   that part of the widget, within its paint bounds;
//! - the first frame, a canvas resize, a background change or
//!   [`Ui::request_full_repaint`]: the whole canvas.
//!
//! Every painter is clipped to its widget's paint bounds, so nothing a widget
//! draws can land outside the damage its changes produce: the incremental
//! canvas equals a full repaint byte for byte (property-tested in
//! `tests/render/partial.rs`, fuzzed by the `damage` target).

use super::Ui;
use super::geometry::{PaintItem, paint_bounds_of};
use super::state::UiState;
use crate::geom::Size;
use crate::render::{
    CacheLimits, CacheUsage, Canvas, Color, Damage, DirtyRegion, MAX_CANVAS_SIDE, PaintScratch,
    Painter, PixelRect, TextSystem,
};
use crate::tree::Tree;
use crate::widget::{PaintCtx, Widget};

/// Pixels and paint resources owned by a [`Ui`].
pub(super) struct Gfx {
    pub canvas: Canvas,
    pub text: TextSystem,
    pub scratch: PaintScratch,
    pub dirty: DirtyRegion,
    pub background: Color,
    /// The next render repaints the whole canvas.
    pub full: bool,
    pub limits: CacheLimits,
}

impl Gfx {
    pub fn new() -> Gfx {
        Gfx {
            // Allocated at the first render, so UIs used only for input or
            // layout (and tests building thousands of them) cost no pixels.
            canvas: Canvas::default(),
            text: TextSystem::new(),
            scratch: PaintScratch::new(),
            dirty: DirtyRegion::new(0, 0),
            background: Ui::DEFAULT_BACKGROUND,
            full: true,
            limits: CacheLimits::DEFAULT,
        }
    }
}

/// The canvas size in whole texels for a UI canvas of `size` texels: rounded
/// up, at most [`MAX_CANVAS_SIDE`].
pub(super) fn pixel_size(size: Size) -> (u32, u32) {
    let f = |v: f32| {
        if v.is_finite() && v > 0.0 {
            (v.ceil() as u32).min(MAX_CANVAS_SIDE)
        } else {
            0
        }
    };
    (f(size.width), f(size.height))
}

impl Ui {
    /// The background every repaint starts from, until
    /// [`Ui::set_background`]: fully transparent, so the texture shows only
    /// what widgets paint (a root panel usually paints the backdrop) and hosts
    /// can blend the UI over a surface.
    pub const DEFAULT_BACKGROUND: Color = Color::TRANSPARENT;

    /// The UI's canvas: premultiplied sRGB RGBA8 texels as of the last
    /// [`Ui::render`] (empty before the first one). Its size is
    /// [`Ui::canvas_size`] rounded up to whole texels.
    pub fn canvas(&self) -> &Canvas {
        &self.gfx.canvas
    }

    /// The UI's fonts and glyph cache (for measuring outside a widget).
    pub fn text(&self) -> &TextSystem {
        &self.gfx.text
    }

    /// The UI's fonts and glyph cache, mutably (to add fonts from bytes).
    pub fn text_mut(&mut self) -> &mut TextSystem {
        &mut self.gfx.text
    }

    /// The memory bounds of this UI's caches (see [`CacheLimits`]).
    pub fn cache_limits(&self) -> CacheLimits {
        self.gfx.limits
    }

    /// Sets the memory bounds of this UI's caches (glyphs, outlines, paint
    /// scratch, pending damage; see [`CacheLimits`] and the crate docs),
    /// evicting down to them now. What is drawn does not change.
    pub fn set_cache_limits(&mut self, limits: CacheLimits) {
        self.gfx.limits = limits;
        self.gfx.text.set_cache_limits(&limits);
        self.gfx.scratch.set_limit(limits.paint_scratch_bytes);
        self.tree.damage.set_limit(limits.damage_rects);
        self.tree.paint_parts_limit = limits.paint_parts.max(1);
    }

    /// What the bounded caches hold right now, to compare with
    /// [`Ui::cache_limits`].
    pub fn cache_usage(&self) -> CacheUsage {
        let text = &self.gfx.text;
        let (outlines, outline_bytes) = text.cached_outlines();
        CacheUsage {
            glyphs: text.cached_glyphs(),
            glyph_bytes: text.cached_glyph_bytes(),
            glyph_evictions: text.glyph_evictions(),
            outlines,
            outline_bytes,
            paint_scratch_bytes: self.gfx.scratch.target_capacity(),
            mask_bytes: self.gfx.scratch.masks.bytes(),
            damage_rects: self.tree.damage.len(),
            paint_parts: self.tree.paint_parts.len(),
        }
    }

    /// The colour each repaint clears to (straight-alpha sRGB).
    pub fn background(&self) -> Color {
        self.gfx.background
    }

    /// Sets the colour each repaint clears to; the next render repaints the
    /// whole canvas when it changed. Default: [`Ui::DEFAULT_BACKGROUND`].
    pub fn set_background(&mut self, color: Color) {
        if self.gfx.background != color {
            self.gfx.background = color;
            self.gfx.full = true;
        }
    }

    /// Makes the next [`Ui::render`] repaint (and report) the whole canvas,
    /// e.g. after the host lost the texture.
    pub fn request_full_repaint(&mut self) {
        self.gfx.full = true;
    }

    /// Brings the canvas up to date and returns the texel rects that changed
    /// (disjoint, inside the canvas, at most a few) for a partial upload.
    ///
    /// Runs [`Ui::update`], collects the damage (see the module docs of
    /// `ui::render`: geometry changes, paint requests, removals, popups; the
    /// whole canvas on the first frame, after a resize or a background
    /// change), and repaints each dirty rect: clear to the background, then
    /// every visible widget whose paint bounds meet the rect, in paint order
    /// ([`Ui::paint_order`]), each with its painter clipped to its paint
    /// bounds. Clears all paint flags.
    ///
    /// A frame in which nothing changed returns an empty slice, writes no
    /// texel and allocates nothing. Takes the geometric damage that
    /// [`Ui::drain_damage`] would return.
    pub fn render(&mut self) -> &[PixelRect] {
        self.update();
        self.gfx.dirty.clear();
        let (w, h) = pixel_size(self.st.canvas);
        if (w, h) != (self.gfx.canvas.width(), self.gfx.canvas.height()) {
            // `pixel_size` never exceeds the limit, so this cannot fail; on a
            // zero-sized canvas it empties it.
            let _ = self.gfx.canvas.resize(w, h);
            self.gfx.full = true;
        }
        self.gfx.dirty.set_canvas_size(w, h);
        let needs_paint = self.needs_paint();
        if needs_paint {
            self.collect_paint_requests();
        }
        if self.gfx.full {
            self.gfx.full = false;
            self.tree.damage.clear();
            self.gfx.dirty.add_all();
        } else {
            for r in self.tree.damage.drain(..) {
                self.gfx.dirty.add(r);
            }
        }
        let Ui {
            tree, st, geo, gfx, ..
        } = self;
        let whole = PixelRect::new(0, 0, w, h);
        for &rect in gfx.dirty.rects() {
            let paint = |p: &mut Painter<'_>| paint_items(tree, st, &geo.items, p);
            if rect == whole {
                // The whole canvas: paint in place instead of through a
                // canvas-sized scratch buffer (same bytes, no copy).
                gfx.canvas.repaint_rect_in_place(
                    rect,
                    gfx.background,
                    &mut gfx.text,
                    &mut gfx.scratch.masks,
                    paint,
                );
            } else {
                gfx.canvas.repaint_rect(
                    rect,
                    gfx.background,
                    &mut gfx.text,
                    &mut gfx.scratch,
                    paint,
                );
            }
        }
        if needs_paint {
            self.tree.clear_paint_requests();
        }
        self.gfx.dirty.rects()
    }

    /// [`Ui::render`], returning the repainted rects together with the
    /// canvas, for a host that uploads them (see [`Damage`]).
    pub fn render_damage(&mut self) -> Damage<'_> {
        self.render();
        Damage::new(&self.gfx.canvas, self.gfx.dirty.rects())
    }

    /// Paints the current state from scratch into `target` (resized to the
    /// UI's canvas), leaving the UI's own canvas, damage and flags untouched
    /// (it runs [`Ui::update`] first). The reference that partial repaint is
    /// tested against; also handy for screenshots.
    pub fn render_full_into(&mut self, target: &mut Canvas) {
        self.update();
        let (w, h) = pixel_size(self.st.canvas);
        let _ = target.resize(w, h);
        let Ui {
            tree, st, geo, gfx, ..
        } = self;
        target.repaint_rect_in_place(
            PixelRect::new(0, 0, w, h),
            gfx.background,
            &mut gfx.text,
            &mut gfx.scratch.masks,
            |p| paint_items(tree, st, &geo.items, p),
        );
    }

    /// Refreshes the remembered paint bounds of every visible widget that
    /// requested paint and damages both the old and the new bounds; a widget
    /// that asked for part of itself only (`request_paint_rect`) damages
    /// that part within its paint bounds.
    fn collect_paint_requests(&mut self) {
        for item in &mut self.geo.items {
            let Some(node) = self.tree.get_mut(item.id()) else {
                continue;
            };
            if !node.st.flags.request_paint() {
                continue;
            }
            let new = paint_bounds_of(node.widget.as_deref(), item.rect(), item.clip());
            let old = std::mem::replace(&mut node.st.paint_bounds, new);
            item.set_paint_bounds(new);
            self.gfx.dirty.add(old);
            self.gfx.dirty.add(new);
        }
        for &(id, part) in &self.tree.paint_parts {
            // A whole repaint already covers it; hidden or stale widgets
            // have nothing on the canvas to repaint.
            let Some(st) = self.tree.state(id) else {
                continue;
            };
            if st.flags.request_paint() || !st.eff_visible {
                continue;
            }
            // Its paint bounds did not change (a state change that moves
            // them requests a whole repaint), so the remembered ones are
            // current.
            let abs = part.translate(st.abs_rect.min);
            self.gfx.dirty.add(abs.intersect(&st.paint_bounds));
        }
    }
}

/// Paints every item whose paint bounds meet the painter's clip, in order,
/// each through a painter clipped to its bounds.
fn paint_items(tree: &mut Tree, st: &UiState, items: &[PaintItem], p: &mut Painter<'_>) {
    for item in items {
        if !p.is_visible(item.paint_bounds()) {
            continue;
        }
        let id = item.id();
        let Some(mut w) = tree.take_widget(id) else {
            continue;
        };
        paint_one(&mut *w, st, item, p);
        tree.put_widget(id, w);
    }
}

fn paint_one(w: &mut dyn Widget, st: &UiState, item: &PaintItem, p: &mut Painter<'_>) {
    // Computed fresh (not the remembered bounds) so a full repaint of any
    // state never depends on what was rendered before.
    let mut local = *item;
    local.set_paint_bounds(paint_bounds_of(Some(&*w), item.rect(), item.clip()));
    let mut sub = p.reborrow_clipped(local.paint_bounds());
    if sub.is_clipped_out() {
        return;
    }
    let id = item.id();
    let mut cx = PaintCtx {
        item: &local,
        painter: &mut sub,
        hovered: st.is_hovered(id),
        pressed: st.is_pressed(id),
        focused: st.focus == Some(id),
    };
    w.paint(&mut cx);
}
