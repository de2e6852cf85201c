//! The `Ui`'s accessibility entry points; the work is the accessibility pass
//! (`passes::accessibility`) and, for action requests, the event pass.

use accesskit::{ActionRequest, TreeId, TreeUpdate};
use glam::Affine2;

use super::Ui;

impl Ui {
    /// The accessibility changes since the last call, for a screen reader
    /// through an AccessKit adapter; `None` when nothing changed (then it
    /// allocates nothing).
    ///
    /// The first update (and the first after
    /// [`Ui::set_accessibility_tree_id`] or [`Ui::accessibility_full_update`])
    /// carries the tree info and every node. Later ones carry only the nodes of
    /// widgets that changed (they or the tree asked through
    /// `request_accessibility`: their description, bounds, enabled state or
    /// focus changed), the parents whose children changed, and the focus
    /// (the focused widget, else the synthetic root). Runs [`Ui::update`]
    /// first, so bounds are current. See [`crate::a11y`] for the tree's shape.
    pub fn accessibility_update(&mut self) -> Option<TreeUpdate> {
        self.update();
        self.core.accessibility_update()
    }

    /// A complete tree (tree info and every node), e.g. for an AccessKit
    /// `ActivationHandler` when an adapter starts. Later
    /// [`Ui::accessibility_update`]s are incremental against it.
    pub fn accessibility_full_update(&mut self) -> TreeUpdate {
        self.core.a11y.full = true;
        self.update();
        let update = self.core.accessibility_update();
        // A full pass always produces an update; the fallback is never taken.
        update.unwrap_or_else(|| TreeUpdate {
            nodes: Vec::new(),
            tree: None,
            tree_id: self.core.a11y.tree_id,
            focus: crate::a11y::ROOT_NODE_ID,
        })
    }

    /// Every node as a full update would describe the UI now, without
    /// changing what the next [`Ui::accessibility_update`] sends (flags and
    /// incremental state are untouched) — a reference to check a consumer's
    /// tree against, or for debugging. Runs [`Ui::update`] first.
    pub fn accessibility_snapshot(&mut self) -> TreeUpdate {
        self.update();
        self.core.accessibility_snapshot()
    }

    /// The AccessKit tree this UI speaks for: [`TreeId::ROOT`] by default (the
    /// UI is the whole window); a distinct subtree id per panel when a host
    /// grafts several (see [`crate::a11y`]). Changing it makes the next update
    /// a full one.
    pub fn set_accessibility_tree_id(&mut self, tree_id: TreeId) {
        if self.core.a11y.tree_id != tree_id {
            self.core.a11y.tree_id = tree_id;
            self.core.a11y.full = true;
        }
    }

    /// See [`Ui::set_accessibility_tree_id`].
    pub fn accessibility_tree_id(&self) -> TreeId {
        self.core.a11y.tree_id
    }

    /// The host's transform from canvas texels to window pixels (origin
    /// top-left, y down), applied by AccessKit to every node's bounds; `None`
    /// leaves bounds in texels. For a panel in a 3D scene see
    /// [`Panel::fit_accessibility_transform`](crate::Panel::fit_accessibility_transform).
    /// Only the root node is sent again when it changes. A non-finite
    /// transform is ignored (documented no-op).
    pub fn set_accessibility_transform(&mut self, transform: Option<Affine2>) {
        if transform.is_some_and(|t| !t.is_finite()) || transform == self.core.a11y.transform {
            return;
        }
        self.core.a11y.transform = transform;
        self.core.a11y.root_dirty = true;
    }

    /// See [`Ui::set_accessibility_transform`].
    pub fn accessibility_transform(&self) -> Option<Affine2> {
        self.core.a11y.transform
    }

    /// The accessible name of the UI's root node (e.g. "Ship console").
    pub fn set_accessibility_name(&mut self, name: Option<&str>) {
        if self.core.a11y.name.as_deref() != name {
            self.core.a11y.name = name.map(str::to_owned);
            self.core.a11y.root_dirty = true;
        }
    }

    /// Routes an AccessKit action request to its widget as an
    /// [`AccessAction`](crate::AccessAction) through
    /// [`Widget::on_access_action`](crate::Widget::on_access_action),
    /// then applies focus / popup requests like any input. Returns whether a
    /// widget handled it.
    ///
    /// A documented no-op returning false for: requests for another tree, the
    /// synthetic root, stale ids, hidden or disabled widgets (or with a hidden
    /// or disabled ancestor), actions diegetic does not route and requests
    /// missing the data their action needs.
    pub fn accessibility_action(&mut self, request: ActionRequest) -> bool {
        self.core.accessibility_action(request)
    }
}
