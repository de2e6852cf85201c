//! A screen reader's view of a `Ui`: every accessibility update is applied to
//! an `accesskit_consumer` tree (which panics on malformed updates), and after
//! each one the consumer tree is compared with the `Ui`'s own description and
//! with its widget tree.
#![allow(
    dead_code,
    reason = "shared by several test binaries; each uses a subset"
)]

pub mod local;

use accesskit::{NodeId, TreeId, TreeUpdate};
use accesskit_consumer::{NodeRef, Tree, TreeChangeHandler};
use diegetic::a11y::{ROOT_NODE_ID, node_id};
use diegetic::{Ui, WidgetId};

/// Counts what the consumer saw change.
#[derive(Default, Debug)]
pub struct Changes {
    pub added: usize,
    pub updated: usize,
    pub removed: usize,
    pub focus_moves: usize,
}

impl TreeChangeHandler for Changes {
    fn node_added(&mut self, _: &NodeRef) {
        self.added += 1;
    }
    fn node_updated(&mut self, _: &NodeRef, _: &NodeRef) {
        self.updated += 1;
    }
    fn focus_moved(&mut self, _: Option<&NodeRef>, _: Option<&NodeRef>) {
        self.focus_moves += 1;
    }
    fn node_removed(&mut self, _: &NodeRef) {
        self.removed += 1;
    }
}

/// The consumer tree of one `Ui` that is the whole window (`TreeId::ROOT`).
pub struct Screen {
    pub tree: Tree,
    /// Nodes in the last update applied (`None`: the last sync had no update).
    pub last_nodes: Option<usize>,
    pub changes: Changes,
}

impl Screen {
    /// Takes the first update (which must carry the tree info) and checks it.
    pub fn new(ui: &mut Ui) -> Self {
        let first = ui.accessibility_update().expect("first update");
        assert!(first.tree.is_some(), "first update carries the tree info");
        let n = first.nodes.len();
        assert_eq!(n, ui.len() + 1, "first update has every widget + the root");
        let s = Self {
            tree: Tree::new(first, true),
            last_nodes: Some(n),
            changes: Changes::default(),
        };
        s.check(ui);
        s
    }

    /// Applies the next update (if any) and checks the result.
    pub fn sync(&mut self, ui: &mut Ui) -> Option<usize> {
        self.last_nodes = self.apply(ui.accessibility_update());
        self.check(ui);
        self.last_nodes
    }

    pub fn apply(&mut self, update: Option<TreeUpdate>) -> Option<usize> {
        let u = update?;
        let n = u.nodes.len();
        self.tree.update_and_process_changes(u, &mut self.changes);
        Some(n)
    }

    /// The consumer's node for a widget.
    pub fn node(&self, w: WidgetId) -> Option<NodeRef<'_>> {
        self.tree
            .state()
            .node_by_tree_local_id(node_id(w), TreeId::ROOT)
    }

    /// The consumer's focused node (local id).
    pub fn focus(&self) -> NodeId {
        self.tree.state().focus_in_tree().locate().0
    }

    /// Full comparison against the `Ui` (see the module docs).
    pub fn check(&self, ui: &mut Ui) {
        check_tree(&self.tree, TreeId::ROOT, ui);
    }
}

/// Compares the consumer's copy of `tree_id` with what `ui` describes now:
/// node for node identical to a fresh full snapshot, no extra nodes, the same
/// focus, and children / parents matching the widget tree (children in tree
/// order, then the roots of the popups the widget owns).
pub fn check_tree(tree: &Tree, tree_id: TreeId, ui: &mut Ui) {
    let snap = ui.accessibility_snapshot();
    let state = tree.state();
    for (id, node) in &snap.nodes {
        let c = state
            .node_by_tree_local_id(*id, tree_id)
            .unwrap_or_else(|| panic!("consumer lacks node {id:?}"));
        assert_eq!(c.data(), node, "node {id:?} differs from a fresh build");
    }
    let root = state
        .node_by_tree_local_id(ROOT_NODE_ID, tree_id)
        .expect("root");
    let mut count = 0;
    let mut stack = vec![root];
    while let Some(n) = stack.pop() {
        count += 1;
        stack.extend(n.children());
    }
    assert_eq!(count, snap.nodes.len(), "consumer holds extra nodes");
    assert_eq!(count, ui.len() + 1, "one node per widget + the root");

    // Structure against the widget tree itself.
    let popups: Vec<_> = ui.popups().collect();
    let kids_of = |ui: &Ui, w: Option<WidgetId>| -> Vec<NodeId> {
        let base: Vec<NodeId> = match w {
            Some(w) => ui.children(w).iter().map(|c| node_id(*c)).collect(),
            None => ui.root().map(node_id).into_iter().collect(),
        };
        base.into_iter()
            .chain(
                popups
                    .iter()
                    .filter(|p| p.owner == w)
                    .map(|p| node_id(p.root)),
            )
            .collect()
    };
    let child_ids = |n: &NodeRef| -> Vec<NodeId> { n.children().map(|c| c.locate().0).collect() };
    assert_eq!(child_ids(&root), kids_of(ui, None), "root children");
    let mut stack: Vec<WidgetId> = ui.root().into_iter().collect();
    stack.extend(popups.iter().map(|p| p.root));
    while let Some(w) = stack.pop() {
        let n = state
            .node_by_tree_local_id(node_id(w), tree_id)
            .expect("widget node");
        assert_eq!(child_ids(&n), kids_of(ui, Some(w)), "children of {w:?}");
        assert_eq!(
            n.role(),
            ui.widget_dyn(w).expect("live").accessibility_role(),
            "role of {w:?}"
        );
        let rect = ui.rect(w).expect("live");
        let b = n.raw_bounds().expect("bounds");
        assert_eq!(
            (b.x0 as f32, b.y0 as f32, b.x1 as f32, b.y1 as f32),
            (rect.min.x, rect.min.y, rect.max.x, rect.max.y),
            "bounds of {w:?}"
        );
        assert_eq!(
            n.is_disabled(),
            !ui.is_enabled(w),
            "disabled state of {w:?}"
        );
        stack.extend(ui.children(w).iter().copied());
    }
    assert_eq!(
        snap.focus,
        ui.focused().map_or(ROOT_NODE_ID, node_id),
        "focus"
    );
    if tree_id == TreeId::ROOT {
        assert_eq!(
            state.focus_in_tree().locate().0,
            snap.focus,
            "consumer focus"
        );
    }
}
