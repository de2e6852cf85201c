//! Identity mapping between widgets and AccessKit nodes and trees.

use accesskit::{Node, NodeId, Role, TreeId, Uuid};

use crate::tree::WidgetId;

/// The node id of the synthetic root node every `Ui` tree has.
///
/// `u64::MAX` would be the raw id of a widget in slot `u32::MAX` with
/// generation `u32::MAX`; an arena never holds 2³² slots, so no widget maps here.
pub const ROOT_NODE_ID: NodeId = NodeId(u64::MAX);

/// The AccessKit node id of a widget: its [`WidgetId::to_raw`]. Stable for the
/// widget's lifetime and never reused after removal (generations).
pub const fn node_id(widget: WidgetId) -> NodeId {
    NodeId(widget.to_raw())
}

/// The widget a node id names (`None` for [`ROOT_NODE_ID`]). The id may be
/// stale: check it with [`Ui::contains`](crate::Ui::contains).
#[expect(
    clippy::cast_possible_truncation,
    reason = "the node id packs the index in its low and the generation in its high 32 bits (see `node_id`)"
)]
pub const fn widget_id(node: NodeId) -> Option<WidgetId> {
    if node.0 == ROOT_NODE_ID.0 {
        return None;
    }
    Some(WidgetId::new(node.0 as u32, (node.0 >> 32) as u32))
}

/// A deterministic subtree id for panel number `n` of a host (any `u128` the
/// host keeps unique, e.g. an entity id). Never [`TreeId::ROOT`]: `n` is
/// offset so that 0 is usable.
pub fn subtree_id(n: u128) -> TreeId {
    // The nil UUID is TreeId::ROOT; set the top bit to stay clear of it.
    TreeId(Uuid::from_u128(n | (1u128 << 127)))
}

/// A node for the host's own tree that grafts the `Ui` whose tree id is `tree`
/// at that place: role [`Role::GenericContainer`], no children (the subtree's
/// root becomes its only child), `label` as its accessible name when given.
pub fn graft_node(tree: TreeId, label: Option<&str>) -> Node {
    let mut node = Node::new(Role::GenericContainer);
    node.set_tree_id(tree);
    if let Some(l) = label {
        node.set_label(l);
    }
    node
}
