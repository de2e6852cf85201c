//! Accessibility through AccessKit: one AccessKit (sub)tree per [`Ui`](crate::Ui),
//! built incrementally from the widget tree's `needs_accessibility` flags (by
//! the accessibility pass, [`Ui::accessibility_update`](crate::Ui::accessibility_update)),
//! and action requests from assistive technology routed back to widgets as
//! events. This module holds the ids, the action type, what the last update
//! sent, and the bounds conversions.
//!
//! # The tree a `Ui` exposes
//!
//! - A synthetic root node ([`ROOT_NODE_ID`], role [`Role::Pane`](accesskit::Role::Pane))
//!   whose bounds are the canvas (texels) and whose `transform` is the host's
//!   optional texel → window-pixel transform
//!   ([`Ui::set_accessibility_transform`](crate::Ui::set_accessibility_transform)).
//!   Its children are the base root widget, then popups opened without an owner.
//! - One node per widget, [`NodeId`](accesskit::NodeId) = [`WidgetId::to_raw`](crate::WidgetId::to_raw)
//!   (see [`ids`]). Children are the widget's children in tree order, followed
//!   by the roots of the popups the widget opened (a dropdown's list is a child
//!   of the dropdown). Bounds are the widget's layout rect in canvas texels.
//! - Widgets fill role, label, value, states and actions through
//!   [`Widget::accessibility_role`](crate::Widget::accessibility_role) and
//!   [`Widget::accessibility`](crate::Widget::accessibility); the pass then sets
//!   bounds, children, `hidden` (own visibility flag off — AccessKit hides the
//!   subtree), `disabled` (it or an ancestor disabled) and the `Focus` action
//!   for focusable widgets, overriding whatever the widget set for those.
//!
//! # Several panels in one window
//!
//! Every `Ui` speaks for its own AccessKit tree, identified by a
//! [`TreeId`](accesskit::TreeId) ([`TreeId::ROOT`](accesskit::TreeId::ROOT) by
//! default, for a UI that is the whole window). To graft panels into a window
//! tree, give each `Ui` a distinct id with
//! [`Ui::set_accessibility_tree_id`](crate::Ui::set_accessibility_tree_id)
//! (e.g. [`subtree_id`]), put a graft node ([`graft_node`]) for it into the
//! host's own tree, and forward each `Ui`'s updates as they are. Node ids are
//! per tree, so panels never collide. Action requests carry the target tree;
//! [`Ui::accessibility_action`](crate::Ui::accessibility_action) ignores those
//! for other trees, so a host can offer each request to every panel.

pub(crate) mod actions;
pub mod bounds;
pub mod ids;
pub(crate) mod state;

pub use actions::AccessAction;
pub use ids::{ROOT_NODE_ID, graft_node, node_id, subtree_id, widget_id};
pub(crate) use state::AccessState;
