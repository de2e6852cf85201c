//! The geometry pass: absolute rects, effective clips / visibility / enabled
//! state, layers, the paint order, damage for moved widgets, and the hit index.

use glam::Vec2;

use crate::WidgetId;
use crate::geom::Rect;
use crate::input::hit::{HitEntry, HitIndex};
use crate::tree::Tree;
use crate::widget::Widget;

use super::state::UiState;

/// One visible widget in paint order (back to front), as the renderer needs it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PaintItem {
    id: WidgetId,
    rect: Rect,
    clip: Rect,
    layer: u16,
    z_index: i32,
    enabled: bool,
    active: bool,
    bounds: Rect,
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

impl PaintItem {
    /// The widget.
    pub fn id(&self) -> WidgetId {
        self.id
    }
    /// Its layout rect, canvas texels.
    pub fn rect(&self) -> Rect {
        self.rect
    }
    /// Its effective clip: intersection of its ancestors' clips and the canvas.
    pub fn clip(&self) -> Rect {
        self.clip
    }
    /// Its layer (0 = base, popups above).
    pub fn layer(&self) -> u16 {
        self.layer
    }
    /// Its z-index among its siblings.
    pub fn z_index(&self) -> i32 {
        self.z_index
    }
    /// Effective enabled state (false when it or an ancestor is disabled).
    pub fn enabled(&self) -> bool {
        self.enabled
    }
    /// It marked itself active.
    pub fn active(&self) -> bool {
        self.active
    }
    /// Where it paints: [`Widget::paint_bounds`] of its rect ∩ its clip,
    /// canvas texels ([`Rect::ZERO`] when it cannot paint anything).
    pub fn paint_bounds(&self) -> Rect {
        self.bounds
    }
    pub(crate) fn set_paint_bounds(&mut self, bounds: Rect) {
        self.bounds = bounds;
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
    pub items: Vec<PaintItem>,
    pub hit: HitIndex,
    stack: Vec<Visit>,
    kids: Vec<(i32, usize, WidgetId)>,
}

impl Geometry {
    /// Rebuilds everything from the tree. Allocation-free once the buffers have
    /// grown to the tree's size.
    pub fn rebuild(&mut self, tree: &mut Tree, state: &UiState) {
        self.items.clear();
        let canvas = Rect::from_origin_size(Vec2::ZERO, state.canvas);
        let roots = state.root.map(|r| (r, 0u16, false)).into_iter().chain(
            state
                .popups
                .iter()
                .enumerate()
                .map(|(i, p)| (p.root, (i + 1).min(u16::MAX as usize) as u16, true)),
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
            let bounds = item.rect.intersect(&item.clip);
            if item.enabled && !bounds.is_empty() {
                self.hit.push(HitEntry {
                    id: item.id,
                    rect: item.rect,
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
            self.items.push(PaintItem {
                id: v.id,
                rect,
                clip: v.clip,
                bounds: new_bounds,
                layer: v.layer,
                z_index: st.z_index,
                enabled,
                active: st.active,
            });
        }
        self.kids.clear();
        self.kids
            .extend(node.children.iter().enumerate().map(|(i, c)| (0, i, *c)));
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
