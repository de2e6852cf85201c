//! Keyboard focus order and directional (gamepad / d-pad) navigation.
//!
//! The focus scope is the topmost layer that holds a focusable widget (an open
//! menu keeps Tab and arrows inside it); the order within it is paint order.

use smallvec::SmallVec;

use super::compose::PaintSlot;
use crate::input::NavDirection;
use crate::tree::Tree;
use crate::tree::WidgetId;

/// Whether `item` can take focus now: visible (it is in the paint order),
/// enabled, and its widget accepts focus.
fn focusable(tree: &Tree, item: &PaintSlot) -> bool {
    tree.state(item.id).is_some_and(|s| s.eff_enabled)
        && tree.widget(item.id).is_some_and(|w| w.accepts_focus())
}

fn rect_of(tree: &Tree, id: WidgetId) -> crate::geom::Rect {
    tree.state(id)
        .map_or(crate::geom::Rect::ZERO, |s| s.abs_rect)
}

/// The focusable widgets of the focus scope, in order.
pub(crate) fn focus_order(
    tree: &Tree,
    items: &[PaintSlot],
) -> SmallVec<[(WidgetId, crate::geom::Rect); 32]> {
    let top = items
        .iter()
        .filter(|i| focusable(tree, i))
        .map(|i| i.layer)
        .max();
    let Some(layer) = top else {
        return SmallVec::new();
    };
    items
        .iter()
        .filter(|i| i.layer == layer && focusable(tree, i))
        .map(|i| (i.id, rect_of(tree, i.id)))
        .collect()
}

/// The next (or previous) widget in focus order after `current`, wrapping.
pub(crate) fn next_in_order(
    tree: &Tree,
    items: &[PaintSlot],
    current: Option<WidgetId>,
    backwards: bool,
) -> Option<WidgetId> {
    let order = focus_order(tree, items);
    if order.is_empty() {
        return None;
    }
    let n = order.len();
    let pos = current.and_then(|c| order.iter().position(|(id, _)| *id == c));
    let i = match (pos, backwards) {
        (None, false) => 0,
        (None, true) => n - 1,
        (Some(p), false) => (p + 1) % n,
        (Some(p), true) => (p + n - 1) % n,
    };
    Some(order[i].0)
}

/// The focusable widget nearest to `current` in `dir`: among those whose centre
/// lies ahead (along the direction, by more than half a texel), the one with
/// the smallest `along + 2 * across` distance between centres; ties go to the
/// earlier one in focus order. Without a current focus, the first in order.
pub(crate) fn navigate(
    tree: &Tree,
    items: &[PaintSlot],
    current: Option<WidgetId>,
    dir: NavDirection,
) -> Option<WidgetId> {
    let order = focus_order(tree, items);
    let from = current.and_then(|c| order.iter().find(|(id, _)| *id == c));
    let Some(&(from_id, from_rect)) = from else {
        return order.first().map(|(id, _)| *id);
    };
    let v = dir.vector();
    let perp = glam::Vec2::new(-v.y, v.x);
    let c0 = from_rect.center();
    let mut best: Option<(f32, WidgetId)> = None;
    for &(id, rect) in &order {
        if id == from_id {
            continue;
        }
        let d = rect.center() - c0;
        let along = d.dot(v);
        if along <= 0.5 {
            continue;
        }
        let cost = along + 2.0 * d.dot(perp).abs();
        if best.is_none_or(|(b, _)| cost < b) {
            best = Some((cost, id));
        }
    }
    best.map(|(_, id)| id)
}
