//! The paint pass: collect damage, repaint only the dirty rects
//! of the UI's canvas, report them for partial upload.
//!
//! Damage sources (Slint's model — each widget remembers its last paint
//! bounds, see `NodeState::paint_bounds`):
//! - the compose pass: a widget whose paint bounds or rect changed (moved,
//!   resized, shown, hidden, re-clipped, scrolled) damages its old and new
//!   bounds; removed widgets and closed popups damage their last bounds;
//! - paint requests: a widget that requested paint damages its remembered
//!   bounds and its freshly computed ones (they differ when
//!   `Widget::paint_bounds` depends on state, e.g. a focus ring);
//! - partial paint requests (`request_paint_rect`, e.g. a blinking caret):
//!   that part of the widget, within its paint bounds;
//! - the first frame, a canvas resize, a background change or
//!   `Ui::request_full_repaint`: the whole canvas;
//! - a scroll by copy (`Widget::scrolls_by_copy`, see the compose pass):
//!   the pixels of the view are moved first, then the damage so far, that
//!   damage where the copy put it, the strip that came into view and the
//!   rest of the view's edge are repainted, rect by rect.
//!
//! Every painter is clipped to its widget's paint bounds, so nothing a widget
//! draws can land outside the damage its changes produce: the incremental
//! canvas equals a full repaint byte for byte (property-tested in
//! `tests/render/partial.rs`, fuzzed by the `damage` target).

use super::UiCore;
use super::compose::{PaintSlot, inner_pixels, paint_bounds_of};
use crate::input::state::UiState;
use crate::render::{
    Canvas, Color, DirtyRegion, PaintScratch, Painter, PixelRect, ScrollCopy, TexelMove,
    canvas_pixel_size,
};
use crate::tree::Tree;
use crate::tree::WidgetId;
use crate::widget::{PaintCtx, Widget};

/// The background every repaint starts from until the host sets one:
/// fully transparent (see [`Ui::DEFAULT_BACKGROUND`](crate::Ui::DEFAULT_BACKGROUND)).
pub(crate) const DEFAULT_BACKGROUND: Color = Color::TRANSPARENT;

/// Pixels and paint resources of the paint pass.
pub(crate) struct Gfx {
    pub canvas: Canvas,
    pub scratch: PaintScratch,
    pub dirty: DirtyRegion,
    pub background: Color,
    /// The next render repaints the whole canvas.
    pub full: bool,
    /// The cache bounds set by the host (`Ui::set_cache_limits`).
    pub limits: crate::render::CacheLimits,
    /// What a render after a scroll by copy repaints (reused): unlike
    /// `dirty`, overlapping rects are kept apart rather than merged, so the
    /// strip that came into view and a scrollbar across it do not become
    /// their bounding box.
    pub repaint: Vec<PixelRect>,
    /// Texels the last render repainted (the scroll copy not counted).
    pub repainted: u64,
    /// What the last render moved (a scroll by copy); `repaint` then holds
    /// what it repainted.
    pub last_move: Option<TexelMove>,
    /// Scratch of `make_disjoint` (reused).
    pub repaint_work: Vec<PixelRect>,
    /// What the repaint of one rect need not clear (`opaque_under`, reused).
    pub keep: Vec<PixelRect>,
    /// Who makes a scroll's move (`Ui::set_scroll_copy`).
    pub scroll_copy: ScrollCopy,
}

/// Most rects a render after a scroll by copy repaints one by one; past it
/// they are merged like any damage.
const MAX_REPAINT_RECTS: usize = 24;

impl Gfx {
    /// What the last render reports for upload: the dirty rects, or under
    /// `ScrollCopy::Host` after a move only what was repainted (the host
    /// makes the move).
    pub(crate) fn output_rects(&self) -> &[PixelRect] {
        if self.last_move.is_some() && self.scroll_copy == ScrollCopy::Host {
            &self.repaint
        } else {
            self.dirty.rects()
        }
    }

    pub(crate) fn new() -> Self {
        Self {
            // Allocated at the first render, so UIs used only for input or
            // layout (and tests building thousands of them) cost no pixels.
            canvas: Canvas::default(),
            scratch: PaintScratch::new(),
            dirty: DirtyRegion::new(0, 0),
            background: DEFAULT_BACKGROUND,
            full: true,
            limits: crate::render::CacheLimits::DEFAULT,
            repaint: Vec::new(),
            repainted: 0,
            last_move: None,
            repaint_work: Vec::new(),
            keep: Vec::new(),
            scroll_copy: ScrollCopy::Canvas,
        }
    }
}

impl UiCore {
    /// The work of [`Ui::render`](crate::Ui::render).
    pub(crate) fn render(&mut self) -> &[PixelRect] {
        self.update();
        self.gfx.dirty.clear();
        let (w, h) = canvas_pixel_size(self.st.canvas);
        if (w, h) != (self.gfx.canvas.width(), self.gfx.canvas.height()) {
            // `canvas_pixel_size` never exceeds the limit, so this cannot fail; on a
            // zero-sized canvas it empties it.
            let _ = self.gfx.canvas.resize(w, h);
            self.gfx.full = true;
        }
        self.gfx.dirty.set_canvas_size(w, h);
        let needs_paint = self.needs_paint();
        if needs_paint {
            self.collect_paint_requests();
        }
        let shift = self.geo.pending_shift.take();
        if self.gfx.full {
            self.gfx.full = false;
            self.tree.damage.clear();
            self.gfx.dirty.add_all();
        } else {
            for r in self.tree.damage.drain(..) {
                self.gfx.dirty.add(r);
            }
        }
        let whole = PixelRect::new(0, 0, w, h);
        let moved = match shift {
            Some(s) if !self.gfx.dirty.rects().contains(&whole) => self.move_scrolled(s),
            Some(s) => {
                self.gfx.dirty.add_pixel_rect(s.outer);
                None
            }
            None => None,
        };
        let Self {
            tree,
            st,
            geo,
            gfx,
            text,
            ..
        } = self;
        let rects = if moved.is_some() {
            &gfx.repaint[..]
        } else {
            gfx.dirty.rects()
        };
        gfx.repainted = rects.iter().map(PixelRect::area).sum();
        for &rect in rects {
            opaque_under(tree, &geo.items, rect, &mut gfx.keep);
            if rect == whole {
                // In place instead of through a canvas-sized scratch buffer
                // (same bytes, no copy).
                gfx.canvas.repaint_rect_in_place_keeping(
                    whole,
                    gfx.background,
                    &gfx.keep,
                    text,
                    &mut gfx.scratch.masks,
                    |p| paint_items(tree, st, &geo.items, p),
                );
            } else {
                gfx.canvas.repaint_rect_keeping(
                    rect,
                    gfx.background,
                    &gfx.keep,
                    text,
                    &mut gfx.scratch,
                    |p| paint_items(tree, st, &geo.items, p),
                );
            }
        }
        if needs_paint {
            self.tree.clear_paint_requests();
        }
        self.gfx.last_move = moved.filter(|m| !m.dst.is_empty());
        if let Some(moved) = moved {
            // The host uploads what moved as well as what was repainted
            // (or makes the move itself: `Damage::moved`), unless it makes
            // every move itself (then the canvas did not move).
            if self.gfx.scroll_copy == ScrollCopy::Canvas {
                self.gfx.dirty.add_pixel_rect(moved.dst);
            }
            for i in 0..self.gfx.repaint.len() {
                let r = self.gfx.repaint[i];
                self.gfx.dirty.add_pixel_rect(r);
            }
        }
        self.gfx.output_rects()
    }

    /// Carries out a scroll by copy (see `Widget::scrolls_by_copy`): moves
    /// the pixels of `s.inner` and lists in `gfx.repaint` what must be
    /// repainted after it — the damage so far, that damage where the copy
    /// put its pixels, the strip that came into view and the rest of
    /// `s.outer`. Returns the texels the copy wrote, or `None` when the
    /// repaint list would grow too long (then `gfx.dirty` holds the damage
    /// and `s.outer` instead, and nothing moved).
    fn move_scrolled(&mut self, s: super::compose::PendingShift) -> Option<TexelMove> {
        let (dx, dy) = s.delta;
        let gfx = &mut self.gfx;
        gfx.repaint.clear();
        gfx.repaint.extend_from_slice(gfx.dirty.rects());
        let n = gfx.repaint.len();
        for i in 0..n {
            let r = gfx.repaint[i];
            // What lay at `p + delta` now shows at `p`; where that is inside
            // `r` it is repainted already.
            let at = shift_rect(r, -dx, -dy).intersect(&s.inner);
            gfx.repaint.extend(subtract(at, r));
        }
        let kept = shift_rect(s.inner, -dx, -dy).intersect(&s.inner);
        gfx.repaint.extend(subtract(s.inner, kept));
        // The rest of the view, but for a strip that keeps its pixels.
        for part in subtract(s.outer, s.inner) {
            gfx.repaint.extend(subtract(part, s.kept));
        }
        gfx.repaint.retain(|r| !r.is_empty());
        // Disjoint, so no texel is painted twice and the list can be
        // uploaded as it is (`ScrollCopy::Host` returns it from `render`).
        make_disjoint(&mut gfx.repaint, &mut gfx.repaint_work);
        if gfx.repaint.len() > MAX_REPAINT_RECTS {
            gfx.dirty.add_pixel_rect(s.outer);
            return None;
        }
        let dst = match gfx.scroll_copy {
            ScrollCopy::Canvas => gfx.canvas.move_pixels(s.inner, dx, dy),
            ScrollCopy::Host => gfx.canvas.move_dst(s.inner, dx, dy),
        };
        Some(TexelMove {
            dst,
            src_x: dst.x.saturating_add_signed(dx),
            src_y: dst.y.saturating_add_signed(dy),
        })
    }

    /// The work of [`Ui::render_full_into`](crate::Ui::render_full_into).
    pub(crate) fn render_full_into(&mut self, target: &mut Canvas) {
        self.update();
        let (w, h) = canvas_pixel_size(self.st.canvas);
        let _ = target.resize(w, h);
        let Self {
            tree,
            st,
            geo,
            gfx,
            text,
            ..
        } = self;
        // In place, from the background up, with nothing kept uncleared:
        // the host's canvas holds nothing of ours yet.
        let whole = PixelRect::new(0, 0, target.width(), target.height());
        target.repaint_rect_in_place(whole, gfx.background, text, &mut gfx.scratch.masks, |p| {
            paint_items(tree, st, &geo.items, p);
        });
    }

    /// Whether anything needs repainting: also a whole-canvas repaint that
    /// is pending (first frame, resize, background, a host's request), so a
    /// host that renders only when asked recovers a lost texture.
    pub(crate) fn needs_paint(&self) -> bool {
        self.gfx.full
            || canvas_pixel_size(self.st.canvas)
                != (self.gfx.canvas.width(), self.gfx.canvas.height())
            || self
                .st
                .root
                .into_iter()
                .chain(self.st.popups.iter().map(|p| p.root))
                .any(|r| self.tree.state(r).is_some_and(|s| s.flags.needs_paint()))
            || !self.tree.damage.is_empty()
            || !self.tree.scrolled.is_empty()
            || self.geo.pending_shift.is_some()
    }

    /// Refreshes the remembered paint bounds of every visible widget that
    /// requested paint and damages both the old and the new bounds; a widget
    /// that asked for part of itself only (`request_paint_rect`) damages
    /// that part within its paint bounds.
    fn collect_paint_requests(&mut self) {
        for item in &self.geo.items {
            let Some(node) = self.tree.get_mut(item.id) else {
                continue;
            };
            if !node.st.flags.request_paint() {
                continue;
            }
            let new = paint_bounds_of(node.widget.as_deref(), node.st.abs_rect, node.st.clip_rect);
            let old = std::mem::replace(&mut node.st.paint_bounds, new);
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

/// `r` moved by `(dx, dy)` texels, cut at the canvas origin.
fn shift_rect(r: PixelRect, dx: i32, dy: i32) -> PixelRect {
    let x0 = i64::from(r.x) + i64::from(dx);
    let y0 = i64::from(r.y) + i64::from(dy);
    let x1 = x0 + i64::from(r.width);
    let y1 = y0 + i64::from(r.height);
    let c = |v: i64| u32::try_from(v.max(0)).unwrap_or(u32::MAX);
    let (x0, y0, x1, y1) = (c(x0), c(y0), c(x1), c(y1));
    PixelRect::new(x0, y0, x1.saturating_sub(x0), y1.saturating_sub(y0))
}

/// Rewrites `rects` as disjoint rects covering the same texels: each keeps
/// only the parts no earlier one covers (`work` is scratch).
fn make_disjoint(rects: &mut Vec<PixelRect>, work: &mut Vec<PixelRect>) {
    work.clear();
    for &r in rects.iter() {
        let mut pieces: smallvec::SmallVec<[PixelRect; 8]> = smallvec::smallvec![r];
        for &e in work.iter() {
            let mut rest = smallvec::SmallVec::<[PixelRect; 8]>::new();
            for p in pieces {
                rest.extend(subtract(p, e).into_iter().filter(|q| !q.is_empty()));
            }
            pieces = rest;
            if pieces.is_empty() {
                break;
            }
        }
        work.extend(pieces);
    }
    std::mem::swap(rects, work);
}

/// `a` minus `b`, as up to four disjoint rects (empty ones included).
pub(super) fn subtract(a: PixelRect, b: PixelRect) -> [PixelRect; 4] {
    let b = b.intersect(&a);
    if b.is_empty() {
        return [
            a,
            PixelRect::default(),
            PixelRect::default(),
            PixelRect::default(),
        ];
    }
    let top = PixelRect::new(a.x, a.y, a.width, b.y - a.y);
    let bottom = PixelRect::new(a.x, b.bottom(), a.width, a.bottom() - b.bottom());
    let left = PixelRect::new(a.x, b.y, b.x - a.x, b.height);
    let right = PixelRect::new(b.right(), b.y, a.right() - b.right(), b.height);
    [top, bottom, left, right]
}

/// Repaints smaller than this (texels) clear everything: looking for
/// opaque widgets would cost more than the clear it saves.
const OPAQUE_MIN_REPAINT: u64 = 128 * 128;
/// Opaque rects smaller than this (texels) are cleared anyway.
const OPAQUE_MIN_AREA: u64 = 32 * 32;
/// Most opaque rects one repaint leaves uncleared.
const MAX_OPAQUE: usize = 64;

/// Lists in `keep` (sorted by left edge) the whole texels of `rect` that a
/// widget painted there covers opaquely ([`Widget::opaque_rect`], within
/// what it may paint): the repaint of `rect` need not clear them first,
/// since that widget overwrites whatever was there, and what is painted
/// before it there is overwritten too.
fn opaque_under(tree: &Tree, items: &[PaintSlot], rect: PixelRect, keep: &mut Vec<PixelRect>) {
    keep.clear();
    if rect.area() < OPAQUE_MIN_REPAINT {
        return;
    }
    let r = rect.to_rect();
    for item in items {
        let Some(node) = tree.get(item.id) else {
            continue;
        };
        let st = &node.st;
        if !st.paint_bounds.intersects(&r) {
            continue;
        }
        let Some(w) = node.widget.as_deref() else {
            continue;
        };
        let Some(o) = w.opaque_rect(st.abs_rect) else {
            continue;
        };
        // What the widget may paint: its painter is clipped to this.
        let may = paint_bounds_of(Some(w), st.abs_rect, st.clip_rect);
        let o = o.intersect(&may).intersect(&r);
        // Whole texels only (a texel partly outside keeps its clear).
        let px = inner_pixels(o, rect.right(), rect.bottom()).intersect(&rect);
        if px.area() >= OPAQUE_MIN_AREA {
            keep.push(px);
            if keep.len() == MAX_OPAQUE {
                break;
            }
        }
    }
    keep.sort_unstable_by_key(|k| k.x);
}

/// Paints every item whose paint bounds meet the painter's clip, in order,
/// each through a painter clipped to its bounds.
fn paint_items(tree: &mut Tree, st: &UiState, items: &[PaintSlot], p: &mut Painter<'_>) {
    for item in items {
        let id = item.id;
        let Some(node) = tree.state(id) else {
            continue;
        };
        if !p.is_visible(node.paint_bounds) {
            continue;
        }
        let Some(mut w) = tree.take_widget(id) else {
            continue;
        };
        paint_one(&mut *w, tree, st, id, p);
        tree.put_widget(id, w);
    }
}

fn paint_one(w: &mut dyn Widget, tree: &Tree, st: &UiState, id: WidgetId, p: &mut Painter<'_>) {
    let Some(node) = tree.state(id) else {
        return;
    };
    // Computed fresh (not the remembered bounds) so a full repaint of any
    // state never depends on what was rendered before.
    let bounds = paint_bounds_of(Some(&*w), node.abs_rect, node.clip_rect);
    let mut sub = p.reborrow_clipped(bounds);
    if sub.is_clipped_out() {
        return;
    }
    let mut cx = PaintCtx {
        tree,
        state: st,
        id,
        bounds,
        painter: &mut sub,
    };
    w.paint(&mut cx);
}
