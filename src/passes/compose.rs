//! The compose pass: absolute rects, effective clips / visibility / enabled
//! state, layers, the paint order, damage for moved widgets, and the hit index.
//! A structural change (`Tree::geometry_dirty`) rebuilds them together from
//! the tree; when widgets only moved, resized or scrolled (`Tree::moved`),
//! only their subtrees are walked again and the hit index is patched.

use glam::Vec2;

use super::hit::{HitEntry, HitIndex};
use crate::geom::Rect;
use crate::input::popup::layer_of;
use crate::tree::Tree;
use crate::tree::WidgetId;
use crate::tree::node::NodeState;
use crate::widget::Widget;

use crate::input::state::UiState;

/// One entry of the paint order: which widget, on which layer. Everything
/// else about the widget (rect, clip, paint bounds, enabled, active) is read
/// from its state in the tree, its only home, so no entry can go stale.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct PaintSlot {
    pub id: WidgetId,
    pub layer: u16,
}

/// The visible widgets in paint order (back to front), as of the last
/// update: see [`Ui::paint_order`](crate::Ui::paint_order).
#[derive(Clone, Copy)]
pub struct PaintOrder<'a> {
    tree: &'a Tree,
    slots: &'a [PaintSlot],
}

impl<'a> PaintOrder<'a> {
    pub(crate) fn new(tree: &'a Tree, slots: &'a [PaintSlot]) -> Self {
        PaintOrder { tree, slots }
    }
    /// The number of visible widgets.
    pub fn len(&self) -> usize {
        self.slots.len()
    }
    /// True when no widget is visible.
    pub fn is_empty(&self) -> bool {
        self.slots.is_empty()
    }
    /// The `index`-th widget from the back.
    pub fn get(&self, index: usize) -> Option<PaintItem<'a>> {
        let slot = self.slots.get(index)?;
        PaintItem::of(self.tree, *slot)
    }
    /// The widgets, back to front.
    pub fn iter(&self) -> PaintIter<'a> {
        PaintIter {
            tree: self.tree,
            slots: self.slots.iter(),
        }
    }
}

impl<'a> IntoIterator for PaintOrder<'a> {
    type Item = PaintItem<'a>;
    type IntoIter = PaintIter<'a>;
    fn into_iter(self) -> PaintIter<'a> {
        self.iter()
    }
}

/// Iterator over a [`PaintOrder`], back to front (reversible: front to back
/// is hit-test order).
#[derive(Clone)]
pub struct PaintIter<'a> {
    tree: &'a Tree,
    slots: std::slice::Iter<'a, PaintSlot>,
}

impl<'a> Iterator for PaintIter<'a> {
    type Item = PaintItem<'a>;
    fn next(&mut self) -> Option<PaintItem<'a>> {
        let tree = self.tree;
        self.slots.find_map(|s| PaintItem::of(tree, *s))
    }
}

impl std::fmt::Debug for PaintIter<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PaintIter")
            .field("remaining", &self.slots.len())
            .finish()
    }
}

impl DoubleEndedIterator for PaintIter<'_> {
    fn next_back(&mut self) -> Option<Self::Item> {
        let tree = self.tree;
        self.slots
            .rfind(|s| tree.contains(s.id))
            .and_then(|s| PaintItem::of(tree, *s))
    }
}

impl std::fmt::Debug for PaintOrder<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_list().entries(self.iter()).finish()
    }
}

/// One visible widget in paint order, read from the widget's state as of the
/// last update.
#[derive(Clone, Copy)]
pub struct PaintItem<'a> {
    id: WidgetId,
    layer: u16,
    st: &'a NodeState,
}

impl<'a> PaintItem<'a> {
    fn of(tree: &'a Tree, slot: PaintSlot) -> Option<Self> {
        Some(PaintItem {
            id: slot.id,
            layer: slot.layer,
            st: tree.state(slot.id)?,
        })
    }
    /// The widget.
    pub fn id(&self) -> WidgetId {
        self.id
    }
    /// Its layout rect, canvas texels.
    pub fn rect(&self) -> Rect {
        self.st.abs_rect
    }
    /// Its effective clip: intersection of its ancestors' clips and the canvas.
    pub fn clip(&self) -> Rect {
        self.st.clip_rect
    }
    /// Its layer (0 = base, popups above).
    pub fn layer(&self) -> u16 {
        self.layer
    }
    /// Its z-index among its siblings.
    pub fn z_index(&self) -> i32 {
        self.st.z_index
    }
    /// Effective enabled state (false when it or an ancestor is disabled).
    #[allow(
        clippy::misnamed_getters,
        reason = "the effective state, as documented; `NodeState::enabled` is the widget's own flag"
    )]
    pub fn enabled(&self) -> bool {
        self.st.eff_enabled
    }
    /// It marked itself active.
    pub fn active(&self) -> bool {
        self.st.active
    }
    /// Where it paints: [`Widget::paint_bounds`] of its rect ∩ its clip,
    /// canvas texels ([`Rect::ZERO`] when it cannot paint anything).
    pub fn paint_bounds(&self) -> Rect {
        self.st.paint_bounds
    }
}

impl std::fmt::Debug for PaintItem<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PaintItem")
            .field("id", &self.id)
            .field("rect", &self.rect())
            .field("clip", &self.clip())
            .field("layer", &self.layer)
            .field("z_index", &self.z_index())
            .field("enabled", &self.enabled())
            .field("active", &self.active())
            .field("paint_bounds", &self.paint_bounds())
            .finish()
    }
}

/// Where a widget with layout rect `rect` and effective clip `clip` (canvas
/// texels) paints: [`Widget::paint_bounds`] ∩ `clip`, or [`Rect::ZERO`] when
/// that is empty or not finite. The renderer clips the widget's painter to it,
/// so damage computed from it is exact whatever the widget draws.
pub(crate) fn paint_bounds_of(widget: Option<&dyn Widget>, rect: Rect, clip: Rect) -> Rect {
    let b = widget.map_or(rect, |w| w.paint_bounds(rect));
    let b = b.intersect(&clip);
    if b.is_empty() || !b.min.is_finite() || !b.max.is_finite() {
        Rect::ZERO
    } else {
        b
    }
}

/// Where a composed widget can be hit: its rect ∩ its clip, empty when it is
/// disabled.
fn hit_bounds(st: &NodeState) -> Rect {
    if st.eff_enabled {
        st.abs_rect.intersect(&st.clip_rect)
    } else {
        Rect::ZERO
    }
}

/// The hit index entry of a painted widget.
fn hit_entry(item: &PaintSlot, st: &NodeState) -> HitEntry {
    HitEntry {
        id: item.id,
        rect: st.abs_rect,
        bounds: hit_bounds(st),
        layer: item.layer,
    }
}

#[derive(Clone, Copy)]
struct Visit {
    id: WidgetId,
    content_origin: Vec2,
    clip: Rect,
    visible: bool,
    enabled: bool,
    layer: u16,
    force_clip: bool,
    /// Under the widget whose scroll moves its pixels (`Geometry::shift`).
    shifted: bool,
}

impl Visit {
    /// What the widget visited, now composed at `rect` with the effective
    /// flags `visible` and `enabled`, hands its children (their `id` is
    /// the widget's own until each child's is filled in).
    fn for_children(&self, st: &NodeState, rect: Rect, visible: bool, enabled: bool) -> Self {
        Self {
            id: self.id,
            content_origin: rect.min - st.scroll_offset,
            clip: if st.clip || self.force_clip {
                self.clip.intersect(&rect)
            } else {
                self.clip
            },
            visible,
            enabled,
            layer: self.layer,
            force_clip: false,
            shifted: self.shifted,
        }
    }
}

/// A scroll the paint pass carries out by moving pixels: under the
/// scrolled widget, content moves by `-delta` texels (whole texels), and a
/// descendant that moved exactly so, with the same clipping inside
/// `window`, needs no damage (its pixels move with the copy).
#[derive(Clone, Copy)]
struct Shift {
    delta: Vec2,
    /// The texels copied: inside the scrolled widget's opaque fill and its
    /// children's clip, before and after the move.
    window: Rect,
}

/// A scroll waiting for the paint pass to move its pixels
/// ([`Widget::scrolls_by_copy`]): every texel of `inner` at `p` takes the
/// value of `p + delta` where both are inside `inner`; the rest of `outer`
/// is damaged.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct PendingShift {
    /// Whole texels, x and y.
    pub delta: (i32, i32),
    /// Texels fully inside the scrolled widget's fill and its children's clip.
    pub inner: crate::render::PixelRect,
    /// Every texel the scrolled widget's subtree can paint.
    pub outer: crate::render::PixelRect,
    /// Texels of `outer` left as they are, neither moved nor repainted: a
    /// strip along an edge of the view, across the scroll, that only
    /// widgets the copy does not carry paint into (a scrollbar's gutter);
    /// empty when there is none.
    pub kept: crate::render::PixelRect,
}

/// What a visited widget hands its children, and whether its own composed
/// rects changed.
struct Composed {
    child: Visit,
    changed: bool,
}

/// Paint order + hit index, kept up to date with the tree: rebuilt whole
/// after a structural change, patched from the moved widgets otherwise.
#[derive(Default)]
pub(crate) struct Geometry {
    pub items: Vec<PaintSlot>,
    pub hit: HitIndex,
    stack: Vec<Visit>,
    kids: Vec<(i32, usize, WidgetId)>,
    /// Scratch of the incremental walk: moved widgets by depth.
    starts: Vec<(u32, WidgetId)>,
    /// Scratch of the incremental walk: widgets whose rect or clip changed.
    changed: Vec<WidgetId>,
    /// Scratch of the incremental walk: widgets whose pixels a scroll copy
    /// carries (see [`Shift`]).
    shifted: Vec<WidgetId>,
    /// `shifted` as a set of slot indices (a bit each), while the damage of
    /// a scroll is worked out: every widget painted after the scrolled one
    /// is looked up in it (all zero otherwise).
    shifted_bits: Vec<u64>,
    /// The scroll for the paint pass to carry out by moving pixels (see
    /// [`PendingShift`]): set by one compose, taken by the next render (or,
    /// as plain damage, by the next compose).
    pub pending_shift: Option<PendingShift>,
    /// The scroll being carried by this walk (visits under it are marked
    /// `shifted`): kept here rather than in every visit, which stay small.
    shift: Option<Shift>,
}

/// Whether `id`'s slot has its bit in `bits` (see `Geometry::shifted_bits`).
fn is_set(bits: &[u64], id: WidgetId) -> bool {
    bits.get((id.index() / 64) as usize)
        .is_some_and(|w| w & (1 << (id.index() % 64)) != 0)
}

/// The texels lying wholly inside `rect`, clamped to a `width × height` canvas.
pub(super) fn inner_pixels(rect: Rect, width: u32, height: u32) -> crate::render::PixelRect {
    let inner = Rect::from_min_max(rect.min.ceil(), rect.max.floor());
    if inner.is_empty() {
        return crate::render::PixelRect::default();
    }
    crate::render::PixelRect::from_rect_clamped(inner, width, height)
}

/// Whether `a` and `b` cover the same part of `window` (both nothing counts).
fn same_within(a: Rect, b: Rect, window: Rect) -> bool {
    let (a, b) = (a.intersect(&window), b.intersect(&window));
    (a.is_empty() && b.is_empty()) || a == b
}

impl Geometry {
    /// The compose pass: an incremental walk from the widgets that moved
    /// when the structure did not change (see [`Tree::moved`]), else a full
    /// rebuild. Both give the same state, paint order, hit index, damage and
    /// accessibility requests; debug builds check that after every pass.
    pub(crate) fn compose(&mut self, tree: &mut Tree, state: &UiState) {
        // A scroll copy still waiting for the paint pass cannot be combined
        // with this pass's changes (the canvas is older than both): its
        // region is repainted instead.
        if let Some(s) = self.pending_shift.take() {
            tree.damage.push(s.outer.to_rect());
        }
        if tree.geometry_dirty || !self.recompose(tree, state) {
            self.rebuild(tree, state);
        }
        // Every other scrolled widget is repainted: what it paints may
        // depend on its scroll offset.
        let copied = tree
            .scrolled
            .first()
            .map(|s| s.0)
            .filter(|_| self.pending_shift.is_some());
        for (id, _) in std::mem::take(&mut tree.scrolled) {
            if Some(id) != copied {
                tree.mark(id, crate::tree::WidgetFlags::REQUEST_PAINT);
            }
        }
        #[cfg(debug_assertions)]
        self.check(tree, state);
    }

    /// The visit that composes `id` from its parent's composed state, as the
    /// full walk would reach it; `None` when the full walk does not reach it
    /// (a detached widget).
    fn visit_of(tree: &Tree, state: &UiState, canvas: Rect, id: WidgetId) -> Option<Visit> {
        let Some(parent) = tree.parent(id) else {
            if state.root == Some(id) {
                return Some(Visit {
                    id,
                    content_origin: Vec2::ZERO,
                    clip: canvas,
                    visible: true,
                    enabled: true,
                    layer: 0,
                    force_clip: false,
                    shifted: false,
                });
            }
            return state.popup_index(id).map(|i| Visit {
                id,
                content_origin: Vec2::ZERO,
                clip: canvas,
                visible: true,
                enabled: true,
                layer: layer_of(i),
                force_clip: true,
                shifted: false,
            });
        };
        let p = tree.state(parent)?;
        let popup_root = tree.parent(parent).is_none() && state.popup_index(parent).is_some();
        Some(Visit {
            id,
            content_origin: p.abs_rect.min - p.scroll_offset,
            clip: if p.clip || popup_root {
                p.clip_rect.intersect(&p.abs_rect)
            } else {
                p.clip_rect
            },
            visible: p.eff_visible,
            enabled: p.eff_enabled,
            layer: p.layer,
            force_clip: false,
            shifted: false,
        })
    }

    /// The incremental walk: every moved widget, shallowest first, is
    /// composed again from its parent's state, then its children, and
    /// theirs for as long as a widget's rect or clip changed (a widget's
    /// children depend on nothing else of it that can change without a
    /// structural change, and one whose scroll offset changed is itself
    /// among the moved). The paint order cannot change, so it is kept; the
    /// hit index is patched for the widgets whose rects changed. Returns
    /// false, having changed nothing, when a moved widget was never
    /// composed (the caller rebuilds).
    fn recompose(&mut self, tree: &mut Tree, state: &UiState) -> bool {
        let canvas = Rect::from_origin_size(Vec2::ZERO, state.canvas);
        self.starts.clear();
        for &id in &tree.moved {
            if !tree.contains(id) {
                continue;
            }
            let (mut depth, mut top) = (0u32, id);
            while let Some(p) = tree.parent(top) {
                depth = depth.saturating_add(1);
                top = p;
            }
            if state.root != Some(top) && state.popup_index(top).is_none() {
                // Detached: the full walk does not reach it either.
                continue;
            }
            if !tree.state(id).is_some_and(|s| s.placed) {
                return false;
            }
            self.starts.push((depth, id));
        }
        tree.moved.clear();
        self.starts.sort_unstable_by_key(|&(d, id)| (d, id.index()));
        self.starts.dedup();
        self.changed.clear();
        self.shifted.clear();
        self.shift = None;
        // One scrolled widget at a time may have its pixels moved.
        let scrolled = match tree.scrolled.as_slice() {
            &[one] => Some(one),
            _ => None,
        };
        for k in 0..self.starts.len() {
            let id = self.starts[k].1;
            let Some(v) = Self::visit_of(tree, state, canvas, id) else {
                continue;
            };
            let Some(mut c) = self.apply(tree, v) else {
                continue;
            };
            if let Some((sid, old_offset)) = scrolled
                && sid == id
                && self.pending_shift.is_none()
            {
                self.shift = self.begin_shift(tree, state, id, old_offset, &c);
                c.child.shifted = self.shift.is_some();
                if c.child.shifted
                    && let Some(n) = tree.get_mut(id)
                    && n.st.paint_for_layout
                {
                    // The paint request came with a relayout only (a scroll
                    // view moving its bars), which does not change what it
                    // paints (see `Widget::scrolls_by_copy`); any other
                    // request repaints it whole.
                    n.st.flags.remove(crate::tree::WidgetFlags::REQUEST_PAINT);
                }
            }
            self.push_children(tree, &c.child, false);
            while let Some(v) = self.stack.pop() {
                if let Some(c) = self.apply(tree, v)
                    && c.changed
                {
                    self.push_children(tree, &c.child, false);
                }
            }
        }
        if let (Some((sid, _)), Some(shift)) = (scrolled, self.pending_shift) {
            let canvas_px = crate::render::canvas_pixel_size(state.canvas);
            self.damage_uncarried(tree, sid, shift.outer.to_rect(), canvas_px);
        }
        let mut patched = true;
        for &id in &self.changed {
            let Some(st) = tree.state(id) else {
                continue;
            };
            if !st.eff_visible {
                continue;
            }
            if !self.hit.patch(id, st.abs_rect, hit_bounds(st)) {
                patched = false;
                break;
            }
        }
        if !patched {
            self.rebuild_hit(tree, canvas);
        }
        true
    }

    /// Starts moving the pixels of `id`'s scroll from `old_offset` when it
    /// can be done exactly (see [`Widget::scrolls_by_copy`]): whole texels,
    /// less than the view, the widget itself unmoved and visible. Records
    /// the [`PendingShift`] and returns what its children inherit.
    fn begin_shift(
        &mut self,
        tree: &Tree,
        state: &UiState,
        id: WidgetId,
        old_offset: Vec2,
        c: &Composed,
    ) -> Option<Shift> {
        if c.changed || self.changed.contains(&id) {
            return None;
        }
        let node = tree.get(id)?;
        let st = &node.st;
        if !st.eff_visible
            || !st.clip
            || !node.widget.as_deref().is_some_and(|w| w.scrolls_by_copy())
        {
            return None;
        }
        let delta = st.scroll_offset - old_offset;
        if !delta.is_finite() || delta == Vec2::ZERO || delta.fract() != Vec2::ZERO {
            return None;
        }
        let (w, h) = crate::render::canvas_pixel_size(state.canvas);
        let inner = inner_pixels(c.child.clip.intersect(&st.paint_bounds), w, h);
        let outer = crate::render::PixelRect::from_rect_clamped(c.child.clip, w, h);
        let fits = |d: f32, side: u32| d.abs() < side as f32;
        if inner.is_empty() || !fits(delta.x, inner.width) || !fits(delta.y, inner.height) {
            return None;
        }
        #[expect(
            clippy::cast_possible_truncation,
            reason = "whole numbers smaller than a canvas side"
        )]
        let d = (delta.x as i32, delta.y as i32);
        let inner_rect = inner.to_rect();
        self.pending_shift = Some(PendingShift {
            delta: d,
            inner,
            outer,
            kept: crate::render::PixelRect::default(),
        });
        Some(Shift {
            delta,
            window: inner_rect.intersect(&inner_rect.translate(-delta)),
        })
    }

    /// Damages, within `outer`, every widget painted after the scrolled
    /// widget `id` whose pixels the copy does not carry (scrollbars that
    /// stay put, overlapping siblings, popups): the copy moves what lies
    /// under them, and the paint pass also damages those rects moved by
    /// the scroll.
    fn damage_uncarried(&mut self, tree: &mut Tree, id: WidgetId, outer: Rect, (w, h): (u32, u32)) {
        let Some(pos) = self.items.iter().position(|s| s.id == id) else {
            return;
        };
        self.set_shifted_bits(true);
        self.keep_fixed_strip(tree, pos, (w, h));
        let kept = self.pending_shift.map(|s| s.kept).unwrap_or_default();
        for slot in &self.items[pos + 1..] {
            if is_set(&self.shifted_bits, slot.id) {
                continue;
            }
            if let Some(st) = tree.state(slot.id) {
                let b = st.paint_bounds.intersect(&outer);
                let px = crate::render::PixelRect::from_rect_clamped(b, w, h);
                // Its pixels in the kept strip did not move.
                if !b.is_empty() && px.intersect(&kept) != px {
                    tree.damage.push(b);
                }
            }
        }
        self.set_shifted_bits(false);
    }

    /// Sets (or clears again) the bits of `shifted` in `shifted_bits`.
    fn set_shifted_bits(&mut self, on: bool) {
        for id in &self.shifted {
            let (word, bit) = ((id.index() / 64) as usize, id.index() % 64);
            if word >= self.shifted_bits.len() {
                if !on {
                    continue;
                }
                self.shifted_bits.resize(word + 1, 0);
            }
            if let Some(w) = self.shifted_bits.get_mut(word) {
                if on {
                    *w |= 1 << bit;
                } else {
                    *w &= !(1 << bit);
                }
            }
        }
    }

    /// Leaves out of the move (`PendingShift::kept`) the strip from a bar
    /// that stays put (an uncarried widget after the scrolled one, across
    /// at least half of the view along the scroll) to the view's nearer
    /// edge, when nothing the copy carries paints there: those texels keep
    /// their pixels, so the bar and its gutter are not repainted. Scrolls
    /// along one axis only.
    fn keep_fixed_strip(&mut self, tree: &Tree, pos: usize, (w, h): (u32, u32)) {
        use crate::render::PixelRect;
        let Some(s) = self.pending_shift else {
            return;
        };
        let (dx, dy) = s.delta;
        if (dx != 0) == (dy != 0) {
            return;
        }
        let inner = s.inner;
        let px = |r: Rect| PixelRect::from_rect_clamped(r, w, h);
        let strip_of = |b: PixelRect| -> Option<PixelRect> {
            let b = b.intersect(&inner);
            if b.is_empty() {
                return None;
            }
            // Along the scroll, across: (start, length) of `b` and `inner`.
            let (along, span, lo, len, side) = if dy != 0 {
                (b.height, inner.height, b.x, b.width, (inner.x, inner.width))
            } else {
                (b.width, inner.width, b.y, b.height, (inner.y, inner.height))
            };
            if along * 2 < span {
                return None;
            }
            let (s0, s1) = (side.0, side.0 + side.1);
            let (a, e) = if (lo - s0) + len / 2 >= side.1 / 2 {
                (lo, s1)
            } else {
                (s0, lo + len)
            };
            // The rest of the view must still be a rect that moves.
            if a <= s0 && e >= s1 {
                return None;
            }
            Some(if dy != 0 {
                PixelRect::new(a, inner.y, e - a, inner.height)
            } else {
                PixelRect::new(inner.x, a, inner.width, e - a)
            })
        };
        let strip = self.items[pos + 1..]
            .iter()
            .filter(|slot| !is_set(&self.shifted_bits, slot.id))
            .filter_map(|slot| tree.state(slot.id))
            .find_map(|st| strip_of(px(st.paint_bounds)));
        let Some(strip) = strip else {
            return;
        };
        let carried_there = self
            .shifted
            .iter()
            .filter_map(|&id| tree.state(id))
            .any(|st| px(st.paint_bounds).intersects(&strip));
        if carried_there {
            return;
        }
        // The strip spans the view along the scroll at one edge: what is
        // left of the view is one rect.
        let Some(moved) = super::paint::subtract(inner, strip)
            .into_iter()
            .find(|r| !r.is_empty())
        else {
            return;
        };
        self.pending_shift = Some(PendingShift {
            inner: moved,
            kept: strip,
            ..s
        });
    }

    /// Rebuilds everything from the tree. Allocation-free once the buffers have
    /// grown to the tree's size.
    pub(crate) fn rebuild(&mut self, tree: &mut Tree, state: &UiState) {
        self.items.clear();
        let canvas = Rect::from_origin_size(Vec2::ZERO, state.canvas);
        let roots = state.root.map(|r| (r, 0u16, false)).into_iter().chain(
            state
                .popups
                .iter()
                .enumerate()
                .map(|(i, p)| (p.root, layer_of(i), true)),
        );
        for (root, layer, force_clip) in roots {
            self.stack.push(Visit {
                id: root,
                content_origin: Vec2::ZERO,
                clip: canvas,
                visible: true,
                enabled: true,
                layer,
                force_clip,
                shifted: false,
            });
            while let Some(v) = self.stack.pop() {
                let Some(c) = self.apply(tree, v) else {
                    continue;
                };
                if c.child.visible {
                    self.items.push(PaintSlot {
                        id: v.id,
                        layer: v.layer,
                    });
                }
                self.push_children(tree, &c.child, true);
            }
        }
        self.changed.clear();
        self.rebuild_hit(tree, canvas);
        tree.geometry_dirty = false;
        tree.moved.clear();
    }

    /// The hit index from the paint order, front to back.
    fn rebuild_hit(&mut self, tree: &Tree, canvas: Rect) {
        self.hit.clear(self.items.len());
        for item in self.items.iter().rev() {
            if let Some(st) = tree.state(item.id) {
                self.hit.push(hit_entry(item, st));
            }
        }
        self.hit.build(canvas);
    }

    /// Composes one widget under `v`: its absolute rect, clip, effective
    /// flags, layer and paint bounds; damage where it was and is when it
    /// moved; an accessibility request when its rect or enabled state
    /// changed. Returns what its children inherit (`child.id` is the widget
    /// itself), or `None` for a stale id.
    fn apply(&mut self, tree: &mut Tree, v: Visit) -> Option<Composed> {
        let node = tree.get_mut(v.id)?;
        let st = &mut node.st;
        let rect = Rect::from_origin_size(v.content_origin + st.origin, st.size);
        let visible = v.visible && st.visible;
        let enabled = v.enabled && st.enabled;
        // Accessibility nodes carry the layout rect and the effective enabled
        // and visible states (a hidden widget loses its `Focus` action), so
        // a change of any must resend the node.
        let access_changed = st.placed
            && (st.abs_rect != rect || st.eff_enabled != enabled || st.eff_visible != visible);
        let old_bounds = st.paint_bounds;
        let old_rect = st.abs_rect;
        let changed = old_rect != rect || st.clip_rect != v.clip;
        let new_bounds = if visible {
            paint_bounds_of(node.widget.as_deref(), rect, v.clip)
        } else {
            Rect::ZERO
        };
        // Moved with the scrolled content, clipped the same inside the
        // copied window: the copy carries its pixels.
        let carried = v.shifted
            && self.shift.is_some_and(|sh| {
                st.placed
                    && st.eff_visible == visible
                    && rect == old_rect.translate(-sh.delta)
                    && same_within(new_bounds, old_bounds.translate(-sh.delta), sh.window)
            });
        st.abs_rect = rect;
        st.clip_rect = v.clip;
        st.eff_visible = visible;
        st.eff_enabled = enabled;
        st.layer = v.layer;
        st.placed = true;
        st.paint_bounds = new_bounds;
        // Also when only the rect changed: a widget larger than its clip can
        // move (or scroll) under an unchanged visible region.
        let moved = old_bounds != new_bounds || (!new_bounds.is_empty() && old_rect != rect);
        let child = v.for_children(st, rect, visible, enabled);
        if access_changed {
            tree.mark(v.id, crate::tree::WidgetFlags::REQUEST_ACCESSIBILITY);
        }
        if carried {
            self.shifted.push(v.id);
        } else if moved {
            // Slint's rule: a geometry change damages both where the widget
            // was and where it is now.
            if !old_bounds.is_empty() {
                tree.damage.push(old_bounds);
            }
            if !new_bounds.is_empty() {
                tree.damage.push(new_bounds);
            }
        }
        if changed {
            self.changed.push(v.id);
        }
        Some(Composed { child, changed })
    }

    /// Queues `parent.id`'s children under `parent` (what it hands them);
    /// `ordered` pushes them so the stack pops them in paint order.
    fn push_children(&mut self, tree: &Tree, parent: &Visit, ordered: bool) {
        let children = tree.children(parent.id);
        let visit = |child: WidgetId| Visit {
            id: child,
            ..*parent
        };
        if !ordered {
            self.stack.extend(children.iter().map(|&c| visit(c)));
            return;
        }
        self.kids.clear();
        self.kids.extend(
            children
                .iter()
                .enumerate()
                .map(|(i, c)| (tree.state(*c).map_or(0, |s| s.z_index), i, *c)),
        );
        // Keys are unique (index breaks ties), so an unstable sort is exact
        // and does not allocate.
        self.kids.sort_unstable_by_key(|k| (k.0, k.1));
        // Push back to front reversed, so the stack pops them in paint order.
        for &(_, _, child) in self.kids.iter().rev() {
            self.stack.push(visit(child));
        }
    }

    /// The debug oracle: recomputes, without changing anything, what a full
    /// rebuild gives — every reachable widget's rect, clip, effective flags,
    /// layer and paint bounds, the paint order and the hit index — and
    /// panics where the composed geometry differs. Paint bounds are skipped
    /// for widgets that requested paint (the paint pass refreshes those).
    #[cfg(debug_assertions)]
    fn check(&self, tree: &Tree, state: &UiState) {
        let canvas = Rect::from_origin_size(Vec2::ZERO, state.canvas);
        let mut items = Vec::new();
        let mut stack: Vec<Visit> = Vec::new();
        let mut kids: Vec<(i32, usize, WidgetId)> = Vec::new();
        let roots = state.root.map(|r| (r, 0u16, false)).into_iter().chain(
            state
                .popups
                .iter()
                .enumerate()
                .map(|(i, p)| (p.root, layer_of(i), true)),
        );
        for (root, layer, force_clip) in roots {
            stack.push(Visit {
                id: root,
                content_origin: Vec2::ZERO,
                clip: canvas,
                visible: true,
                enabled: true,
                layer,
                force_clip,
                shifted: false,
            });
            while let Some(v) = stack.pop() {
                let Some(node) = tree.get(v.id) else {
                    continue;
                };
                let st = &node.st;
                let rect = Rect::from_origin_size(v.content_origin + st.origin, st.size);
                let visible = v.visible && st.visible;
                let enabled = v.enabled && st.enabled;
                let bounds = if visible {
                    paint_bounds_of(node.widget.as_deref(), rect, v.clip)
                } else {
                    Rect::ZERO
                };
                assert!(
                    st.abs_rect == rect
                        && st.clip_rect == v.clip
                        && st.eff_visible == visible
                        && st.eff_enabled == enabled
                        && st.layer == v.layer
                        && st.placed
                        && (st.paint_bounds == bounds || st.flags.request_paint()),
                    "incremental compose differs from a full rebuild at {:?}: rect {:?} vs {rect:?}, \
                     clip {:?} vs {:?}, paint bounds {:?} vs {bounds:?}",
                    v.id,
                    st.abs_rect,
                    st.clip_rect,
                    v.clip,
                    st.paint_bounds
                );
                if visible {
                    items.push(PaintSlot {
                        id: v.id,
                        layer: v.layer,
                    });
                }
                let child = v.for_children(st, rect, visible, enabled);
                kids.clear();
                kids.extend(
                    node.children
                        .iter()
                        .enumerate()
                        .map(|(i, c)| (tree.state(*c).map_or(0, |s| s.z_index), i, *c)),
                );
                kids.sort_unstable_by_key(|k| (k.0, k.1));
                stack.extend(kids.iter().rev().map(|&(_, _, c)| Visit { id: c, ..child }));
            }
        }
        assert!(
            items == self.items,
            "incremental compose changed the paint order"
        );
        let mut hit = HitIndex::default();
        for item in items.iter().rev() {
            if let Some(st) = tree.state(item.id) {
                hit.push(hit_entry(item, st));
            }
        }
        hit.build_like(&self.hit);
        assert!(
            self.hit.same_as(&hit),
            "incrementally patched hit index differs from a fresh build"
        );
    }
}
