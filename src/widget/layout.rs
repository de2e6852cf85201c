//! Laying out one widget: runs its `layout` unless its cached result for the
//! same constraints is still valid. The layout pass (`passes::layout`) calls
//! this for each root; [`LayoutCtx::layout_child`] recurses through it.

use super::LayoutCtx;
use crate::geom::Size;
use crate::layout::BoxConstraints;
use crate::render::TextSystem;
use crate::tree::{Tree, WidgetFlags, WidgetId};

/// Lays out `id` under `bc` and returns its size in texels.
///
/// The cache hit condition is "this subtree does not need layout and was last
/// laid out under exactly `bc`": a sibling's change never re-runs this widget.
pub(crate) fn layout_widget(
    tree: &mut Tree,
    text: &TextSystem,
    id: WidgetId,
    bc: BoxConstraints,
) -> Size {
    let Some(node) = tree.get(id) else {
        return Size::ZERO;
    };
    if !node.st.flags.needs_layout() && node.st.layout_cache == Some(bc) {
        return node.st.size;
    }
    let Some(mut widget) = tree.take_widget(id) else {
        // The widget is already running (a cycle through the contexts); keep its
        // last size rather than recursing.
        return node_size(tree, id);
    };
    let raw = {
        let mut cx = LayoutCtx { tree, text, id };
        widget.layout(&mut cx, bc)
    };
    tree.put_widget(id, widget);
    let size = bc.constrain(raw);
    let size = Size::new(finite_or_zero(size.width), finite_or_zero(size.height));
    if let Some(n) = tree.get_mut(id) {
        let resized = n.st.size != size;
        n.st.size = size;
        n.st.layout_cache = Some(bc);
        n.st.flags.remove(WidgetFlags::LAYOUT);
        if resized {
            tree.mark(
                id,
                WidgetFlags::REQUEST_PAINT | WidgetFlags::REQUEST_ACCESSIBILITY,
            );
        }
    }
    tree.note_moved(id);
    size
}

fn node_size(tree: &Tree, id: WidgetId) -> Size {
    tree.state(id).map_or(Size::ZERO, |s| s.size)
}

fn finite_or_zero(v: f32) -> f32 {
    if v.is_finite() { v } else { 0.0 }
}
