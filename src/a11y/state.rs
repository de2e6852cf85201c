//! What a `Ui` remembers about the last accessibility update it produced.

use accesskit::{NodeId, TreeId};
use glam::Affine2;

use super::ROOT_NODE_ID;
use crate::geom::Size;
use crate::tree::WidgetId;

/// Per-`Ui` accessibility state: configuration plus the parts of the last
/// update that are not kept in per-widget flags.
pub(crate) struct AccessState {
    pub tree_id: TreeId,
    /// Texels → window pixels, set by the host.
    pub transform: Option<Affine2>,
    /// Accessible name of the synthetic root node.
    pub name: Option<String>,
    /// The next update must carry the tree info and every node.
    pub full: bool,
    /// The synthetic root node must be sent again (transform, name, canvas).
    pub root_dirty: bool,
    pub sent_focus: NodeId,
    pub sent_root: Option<WidgetId>,
    pub sent_canvas: Size,
    /// `(popup root, owner)` of the popups as of the last update, bottom to top.
    pub sent_popups: Vec<(WidgetId, Option<WidgetId>)>,
    /// Traversal stack, reused.
    pub stack: Vec<WidgetId>,
}

impl Default for AccessState {
    fn default() -> Self {
        Self {
            tree_id: TreeId::ROOT,
            transform: None,
            name: None,
            full: true,
            root_dirty: true,
            sent_focus: ROOT_NODE_ID,
            sent_root: None,
            sent_canvas: Size::ZERO,
            sent_popups: Vec::new(),
            stack: Vec::new(),
        }
    }
}
