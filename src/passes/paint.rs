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
//!   `Ui::request_full_repaint`: the whole canvas.
//!
//! Every painter is clipped to its widget's paint bounds, so nothing a widget
//! draws can land outside the damage its changes produce: the incremental
//! canvas equals a full repaint byte for byte (property-tested in
//! `tests/render/partial.rs`, fuzzed by the `damage` target).

use super::UiCore;
use super::compose::{PaintSlot, paint_bounds_of};
use crate::geom::Size;
use crate::input::state::UiState;
use crate::render::{
    Canvas, Color, DirtyRegion, MAX_CANVAS_SIDE, MaskScratch, PaintScratch, Painter, PixelRect,
    TextSystem,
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
}

impl Gfx {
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
        }
    }
}

/// The canvas size in whole texels for a UI canvas of `size` texels: rounded
/// up, at most [`MAX_CANVAS_SIDE`].
pub(crate) fn pixel_size(size: Size) -> (u32, u32) {
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "finite and positive here; float → u32 saturates and is capped right after"
    )]
    let f = |v: f32| {
        if v.is_finite() && v > 0.0 {
            (v.ceil() as u32).min(MAX_CANVAS_SIDE)
        } else {
            0
        }
    };
    (f(size.width), f(size.height))
}

impl UiCore {
    /// The work of [`Ui::render`](crate::Ui::render).
    pub(crate) fn render(&mut self) -> &[PixelRect] {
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
        let Self {
            tree,
            st,
            geo,
            gfx,
            text,
            ..
        } = self;
        let whole = PixelRect::new(0, 0, w, h);
        for &rect in gfx.dirty.rects() {
            if rect == whole {
                // In place instead of through a canvas-sized scratch buffer
                // (same bytes, no copy).
                let masks = &mut gfx.scratch.masks;
                repaint_whole(
                    &mut gfx.canvas,
                    gfx.background,
                    masks,
                    text,
                    tree,
                    st,
                    &geo.items,
                );
            } else {
                gfx.canvas
                    .repaint_rect(rect, gfx.background, text, &mut gfx.scratch, |p| {
                        paint_items(tree, st, &geo.items, p);
                    });
            }
        }
        if needs_paint {
            self.tree.clear_paint_requests();
        }
        self.gfx.dirty.rects()
    }

    /// The work of [`Ui::render_full_into`](crate::Ui::render_full_into).
    pub(crate) fn render_full_into(&mut self, target: &mut Canvas) {
        self.update();
        let (w, h) = pixel_size(self.st.canvas);
        let _ = target.resize(w, h);
        let Self {
            tree,
            st,
            geo,
            gfx,
            text,
            ..
        } = self;
        let masks = &mut gfx.scratch.masks;
        repaint_whole(target, gfx.background, masks, text, tree, st, &geo.items);
    }

    /// Whether anything needs repainting.
    pub(crate) fn needs_paint(&self) -> bool {
        self.st
            .root
            .into_iter()
            .chain(self.st.popups.iter().map(|p| p.root))
            .any(|r| self.tree.state(r).is_some_and(|s| s.flags.needs_paint()))
            || !self.tree.damage.is_empty()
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

/// Paints every item whose paint bounds meet the painter's clip, in order,
/// each through a painter clipped to its bounds.
/// Repaints all of `target` in place from `background` up: a full repaint,
/// into the UI's own canvas or a host's.
fn repaint_whole(
    target: &mut Canvas,
    background: Color,
    masks: &mut MaskScratch,
    text: &mut TextSystem,
    tree: &mut Tree,
    st: &UiState,
    items: &[PaintSlot],
) {
    let whole = PixelRect::new(0, 0, target.width(), target.height());
    target.repaint_rect_in_place(whole, background, text, masks, |p| {
        paint_items(tree, st, items, p);
    });
}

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
