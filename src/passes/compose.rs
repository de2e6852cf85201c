//! The compose pass: absolute rects, effective clips / visibility / enabled
//! state, layers, the paint order, damage for moved widgets, and the hit index,
//! rebuilt together from the tree whenever its geometry changed.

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

struct Visit {
    id: WidgetId,
    content_origin: Vec2,
    clip: Rect,
    visible: bool,
    enabled: bool,
    layer: u16,
    force_clip: bool,
}

/// Paint order + hit index, rebuilt together whenever the tree's geometry changed.
#[derive(Default)]
pub(crate) struct Geometry {
    pub items: Vec<PaintSlot>,
    pub hit: HitIndex,
    stack: Vec<Visit>,
    kids: Vec<(i32, usize, WidgetId)>,
}

impl Geometry {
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
            });
            while let Some(v) = self.stack.pop() {
                self.visit(tree, v);
            }
        }
        self.hit.clear();
        for item in self.items.iter().rev() {
            let Some(st) = tree.state(item.id) else {
                continue;
            };
            let bounds = st.abs_rect.intersect(&st.clip_rect);
            if st.eff_enabled && !bounds.is_empty() {
                self.hit.push(HitEntry {
                    id: item.id,
                    rect: st.abs_rect,
                    bounds,
                    layer: item.layer,
                });
            }
        }
        self.hit.build(canvas);
        tree.geometry_dirty = false;
    }

    fn visit(&mut self, tree: &mut Tree, v: Visit) {
        let Some(node) = tree.get_mut(v.id) else {
            return;
        };
        let st = &mut node.st;
        let rect = Rect::from_origin_size(v.content_origin + st.origin, st.size);
        let visible = v.visible && st.visible;
        let enabled = v.enabled && st.enabled;
        // Accessibility nodes carry the layout rect and the effective enabled
        // state, so a change of either must resend the node.
        let access_changed = st.placed && (st.abs_rect != rect || st.eff_enabled != enabled);
        let old_bounds = st.paint_bounds;
        let old_rect = st.abs_rect;
        let new_bounds = if visible {
            paint_bounds_of(node.widget.as_deref(), rect, v.clip)
        } else {
            Rect::ZERO
        };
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
        let child_clip = if st.clip || v.force_clip {
            v.clip.intersect(&rect)
        } else {
            v.clip
        };
        let child_origin = rect.min - st.scroll_offset;
        if visible {
            self.items.push(PaintSlot {
                id: v.id,
                layer: v.layer,
            });
        }
        self.kids.clear();
        self.kids
            .extend(node.children.iter().enumerate().map(|(i, c)| (0, i, *c)));
        if access_changed {
            tree.mark(v.id, crate::tree::WidgetFlags::REQUEST_ACCESSIBILITY);
        }
        if moved {
            // Slint's rule: a geometry change damages both where the widget
            // was and where it is now.
            if !old_bounds.is_empty() {
                tree.damage.push(old_bounds);
            }
            if !new_bounds.is_empty() {
                tree.damage.push(new_bounds);
            }
        }
        for k in &mut self.kids {
            k.0 = tree.state(k.2).map_or(0, |s| s.z_index);
        }
        // Keys are unique (index breaks ties), so an unstable sort is exact
        // and does not allocate.
        self.kids.sort_unstable_by_key(|k| (k.0, k.1));
        // Push back to front reversed, so the stack pops them in paint order.
        for &(_, _, child) in self.kids.iter().rev() {
            self.stack.push(Visit {
                id: child,
                content_origin: child_origin,
                clip: child_clip,
                visible,
                enabled,
                layer: v.layer,
                force_clip: false,
            });
        }
    }
}
