//! The accessibility pass: builds a [`TreeUpdate`] holding only the nodes whose
//! widgets asked (`request_accessibility`), found by following
//! `needs_accessibility` down from the roots, plus the synthetic root when its
//! children or properties changed. The shape of the tree is described in
//! [`crate::a11y`]; where popups go in it is `passes::popup`.

use accesskit::{Action, Node, NodeId, Role, TreeInfo, TreeUpdate};

use super::UiCore;
use super::popup::{owned_nodes, ownerless, ownerless_nodes};
use crate::a11y::AccessState;
use crate::a11y::bounds::{affine_to_accesskit, rect_to_accesskit};
use crate::a11y::{ROOT_NODE_ID, node_id};
use crate::geom::Rect;
use crate::input::state::UiState;
use crate::tree::WidgetId;
use crate::tree::{Tree, WidgetFlags};
use crate::widget::AccessCtx;

impl UiCore {
    /// The work of [`Ui::accessibility_update`](crate::Ui::accessibility_update)
    /// once the update ran.
    pub(crate) fn accessibility_update(&mut self) -> Option<TreeUpdate> {
        build_update(&mut self.tree, &self.st, &mut self.a11y)
    }

    /// The work of [`Ui::accessibility_snapshot`](crate::Ui::accessibility_snapshot)
    /// once the update ran.
    pub(crate) fn accessibility_snapshot(&mut self) -> TreeUpdate {
        snapshot(&mut self.tree, &self.st, &self.a11y)
    }
}

/// Runs the pass; `None` when nothing changed since the last update (then it
/// touches only the roots' flags and allocates nothing).
fn build_update(tree: &mut Tree, st: &UiState, a: &mut AccessState) -> Option<TreeUpdate> {
    let live = |id: Option<WidgetId>| id.filter(|i| tree.contains(*i));
    let root = live(st.root);
    let focus = live(st.focus).map_or(ROOT_NODE_ID, node_id);
    let popups_changed = a.sent_popups.len() != st.popups.len()
        || a.sent_popups
            .iter()
            .zip(&st.popups)
            .any(|(s, p)| *s != (p.root, p.owner));
    let root_changed = a.full
        || a.root_dirty
        || root != a.sent_root
        || st.canvas != a.sent_canvas
        || (popups_changed && ownerless_changed(a, st));
    let roots_dirty = root
        .into_iter()
        .chain(st.popups.iter().map(|p| p.root))
        .any(|r| tree.state(r).is_some_and(|s| s.flags.needs_accessibility()));
    if !a.full && !root_changed && !popups_changed && !roots_dirty && focus == a.sent_focus {
        return None;
    }

    if popups_changed {
        // The owners' child lists change (popup roots are their last children).
        for (_, owner) in a.sent_popups.iter().copied() {
            if let Some(o) = owner {
                tree.mark(o, WidgetFlags::REQUEST_ACCESSIBILITY);
            }
        }
        for p in &st.popups {
            if let Some(o) = p.owner {
                tree.mark(o, WidgetFlags::REQUEST_ACCESSIBILITY);
            }
        }
        a.sent_popups.clear();
        a.sent_popups
            .extend(st.popups.iter().map(|p| (p.root, p.owner)));
    }

    let mut nodes: Vec<(NodeId, Node)> = Vec::new();
    if root_changed {
        nodes.push((ROOT_NODE_ID, root_node(st, a, root)));
    }
    let full = a.full;
    a.stack.clear();
    a.stack.extend(root);
    a.stack.extend(st.popups.iter().map(|p| p.root));
    while let Some(id) = a.stack.pop() {
        let Some(n) = tree.get_mut(id) else { continue };
        let flags = n.st.flags;
        n.st.flags.remove(WidgetFlags::ACCESSIBILITY);
        if full || flags.request_accessibility() {
            if let Some(node) = widget_node(tree, st, id) {
                nodes.push((node_id(id), node));
            }
        }
        if full {
            a.stack.extend_from_slice(tree.children(id));
        } else if flags.needs_accessibility() {
            // Descend only where something asked: a wide container with one
            // changed child costs a flag read per child, not a visit.
            let asked = tree
                .children(id)
                .iter()
                .copied()
                .filter(|&c| tree.state(c).is_some_and(|s| s.flags.needs_accessibility()));
            a.stack.extend(asked);
        }
    }

    let tree_info = full.then(tree_info);
    a.full = false;
    a.root_dirty = false;
    a.sent_root = root;
    a.sent_canvas = st.canvas;
    a.sent_focus = focus;
    Some(TreeUpdate {
        nodes,
        tree: tree_info,
        tree_id: a.tree_id,
        focus,
    })
}

/// Every node as a full update would send it, without touching flags or the
/// incremental state (a reference for checking incremental updates).
fn snapshot(tree: &mut Tree, st: &UiState, a: &AccessState) -> TreeUpdate {
    let live = |id: Option<WidgetId>| id.filter(|i| tree.contains(*i));
    let root = live(st.root);
    let focus = live(st.focus).map_or(ROOT_NODE_ID, node_id);
    let mut nodes = vec![(ROOT_NODE_ID, root_node(st, a, root))];
    let mut stack: Vec<WidgetId> = root.into_iter().collect();
    stack.extend(st.popups.iter().map(|p| p.root));
    while let Some(id) = stack.pop() {
        if let Some(node) = widget_node(tree, st, id) {
            nodes.push((node_id(id), node));
        }
        stack.extend_from_slice(tree.children(id));
    }
    TreeUpdate {
        nodes,
        tree: Some(tree_info()),
        tree_id: a.tree_id,
        focus,
    }
}

fn tree_info() -> TreeInfo {
    TreeInfo {
        root: ROOT_NODE_ID,
        toolkit_name: Some("diegetic".to_owned()),
        toolkit_version: Some(env!("CARGO_PKG_VERSION").to_owned()),
    }
}

/// Whether the set of popups without an owner (children of the synthetic
/// root) differs from the last update.
fn ownerless_changed(a: &AccessState, st: &UiState) -> bool {
    let old = a.sent_popups.iter().filter(|p| p.1.is_none()).map(|p| p.0);
    !old.eq(ownerless(&st.popups))
}

fn root_node(st: &UiState, a: &AccessState, root: Option<WidgetId>) -> Node {
    let mut node = Node::new(Role::Pane);
    if let Some(name) = &a.name {
        node.set_label(name.as_str());
    }
    let canvas = Rect::from_origin_size(glam::Vec2::ZERO, st.canvas);
    node.set_bounds(rect_to_accesskit(canvas));
    if let Some(t) = a.transform {
        node.set_transform(affine_to_accesskit(t));
    }
    let children: Vec<NodeId> = root
        .map(node_id)
        .into_iter()
        .chain(ownerless_nodes(&st.popups))
        .collect();
    node.set_children(children);
    node
}

/// Builds one widget's node: the widget's own description, then the
/// properties the pass owns.
fn widget_node(tree: &mut Tree, st: &UiState, id: WidgetId) -> Option<Node> {
    let mut w = tree.take_widget(id)?;
    let mut node = Node::new(w.accessibility_role());
    {
        let mut cx = AccessCtx {
            tree,
            state: st,
            id,
        };
        w.accessibility(&mut cx, &mut node);
    }
    let accepts_focus = w.accepts_focus();
    tree.put_widget(id, w);
    let s = tree.state(id)?;
    // Names set from outside win over the widget's own: an explicit label
    // first, else the labelling widget (whose own label, or value for a
    // `Label` role, AccessKit reads as this node's name).
    // (Most UIs name nothing from outside: skip the lookup then.)
    if !tree.access_names.is_empty()
        && let Some(name) = tree.access_names.get(&id)
    {
        if let Some(l) = &name.label {
            node.set_label(&**l);
        } else if let Some(by) = name.labelled_by.filter(|b| tree.contains(*b)) {
            node.clear_label();
            node.set_labelled_by(vec![node_id(by)]);
        }
    }
    node.set_bounds(rect_to_accesskit(s.abs_rect));
    let children: Vec<NodeId> = tree
        .children(id)
        .iter()
        .copied()
        .map(node_id)
        .chain(owned_nodes(&st.popups, id))
        .collect();
    node.set_children(children);
    if s.visible {
        node.clear_hidden();
    } else {
        node.set_hidden();
    }
    if s.eff_enabled {
        node.clear_disabled();
    } else {
        node.set_disabled();
    }
    if accepts_focus && s.eff_enabled && s.eff_visible {
        node.add_action(Action::Focus);
    } else {
        node.remove_action(Action::Focus);
    }
    Some(node)
}
