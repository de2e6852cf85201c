//! What the arena stores per widget besides the widget itself.

use glam::Vec2;
use smallvec::SmallVec;

use super::{WidgetFlags, WidgetId};
use crate::geom::{Rect, Size};
use crate::layout::BoxConstraints;
use crate::widget::Widget;

/// Child ids of one widget, in tree order.
pub type ChildIds = SmallVec<[WidgetId; 4]>;

/// How a node stores its child ids: room for two inline (no larger than a
/// `Vec`), since most widgets are leaves or wrap a single child.
pub(crate) type NodeChildren = SmallVec<[WidgetId; 2]>;

/// One arena entry: the widget box plus the tree's bookkeeping for it.
pub(crate) struct Node {
    /// `None` only while the widget is being called (taken out of its slot so
    /// the rest of the tree stays mutable from its contexts).
    pub widget: Option<Box<dyn Widget>>,
    pub parent: Option<WidgetId>,
    pub children: NodeChildren,
    pub st: NodeState,
}

/// Properties set through handles / contexts, and results of the passes.
#[derive(Clone, Debug)]
pub(crate) struct NodeState {
    pub flags: WidgetFlags,
    /// Own visibility flag; the effective one also needs every ancestor visible.
    pub visible: bool,
    /// Own enabled flag; the effective one also needs every ancestor enabled.
    pub enabled: bool,
    /// Children are clipped to this widget's rect.
    pub clip: bool,
    /// Set by the widget itself (e.g. a dropdown while its list is open).
    pub active: bool,
    /// The pending `REQUEST_PAINT` came only with a `request_layout` (see
    /// `Tree::mark_layout`): a scroll by copy may drop it, as a relayout
    /// does not change what such a widget paints.
    pub paint_for_layout: bool,
    /// Orders this widget among its siblings (higher is in front); ties keep
    /// tree order.
    pub z_index: i32,
    /// Top-left corner relative to the parent's content origin, texels.
    pub origin: Vec2,
    /// Size from the last layout, texels.
    pub size: Size,
    /// Content translation applied to children (scrolling), texels.
    pub scroll_offset: Vec2,
    /// Constraints of the last layout run; a hit lets layout skip this subtree.
    pub layout_cache: Option<BoxConstraints>,

    // Results of the geometry pass (absolute texture space).
    pub abs_rect: Rect,
    /// Intersection of the ancestors' clips (and the canvas), texels.
    pub clip_rect: Rect,
    pub eff_visible: bool,
    pub eff_enabled: bool,
    pub layer: u16,
    /// Whether the geometry pass has placed this widget at least once.
    pub placed: bool,
    /// Where the widget's pixels are (as of the last geometry pass or render):
    /// `Widget::paint_bounds(abs_rect) ∩ clip_rect`, empty while hidden. The
    /// renderer damages it when it changes, when the widget requests paint and
    /// when the widget is removed.
    pub paint_bounds: Rect,
}

impl Default for NodeState {
    fn default() -> Self {
        Self {
            flags: WidgetFlags::default(),
            visible: true,
            enabled: true,
            clip: false,
            active: false,
            paint_for_layout: false,
            z_index: 0,
            origin: Vec2::ZERO,
            size: Size::ZERO,
            scroll_offset: Vec2::ZERO,
            layout_cache: None,
            abs_rect: Rect::ZERO,
            clip_rect: Rect::ZERO,
            eff_visible: false,
            eff_enabled: false,
            layer: 0,
            placed: false,
            paint_bounds: Rect::ZERO,
        }
    }
}
