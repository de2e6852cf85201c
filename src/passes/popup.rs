//! Popups through every pass, in one place: opening (the record itself is
//! `input::popup`), placement by the layout pass, what a press outside the
//! topmost popup does, modal layers, closing (by request, by an outside
//! press, by Escape, with the owner told), pruning when the root or
//! owner goes, following the owner when it moves and closing when it becomes
//! unusable or leaves sight, the layers compose
//! gives them, and where the accessibility pass puts them in the tree.
//!
//! Layers: popup `i` of the open list (bottom to top) is on layer `i + 1`
//! (`input::popup::layer_of`); compose clips each popup's root to its rect.
//! Accessibility: a popup with an owner is the last child of its owner's
//! node (a dropdown's list is a child of the dropdown); one without is a
//! child of the synthetic root.

use accesskit::NodeId;
use smallvec::SmallVec;

use super::UiCore;
use crate::a11y::node_id;
use crate::geom::{Rect, Size};
use crate::input::popup::{Popup, layer_of, open_popup, owned_by, place_popup};
use crate::input::{PopupClose, PopupInfo, PopupOptions, StatusChange};
use crate::layout::BoxConstraints;
use crate::tree::TreeError;
use crate::tree::WidgetId;
use crate::widget::{Widget, layout_widget};

impl UiCore {
    /// The work of [`Ui::open_popup`](crate::Ui::open_popup).
    pub(crate) fn open_popup(
        &mut self,
        owner: Option<WidgetId>,
        content: Box<dyn Widget>,
        options: PopupOptions,
    ) -> Result<WidgetId, TreeError> {
        if let Some(o) = owner
            && !self.tree.contains(o)
        {
            return Err(TreeError::StaleId(o));
        }
        // Inserting a detached root cannot fail.
        let root = self.tree.insert(content, None, None)?;
        self.tree.geometry_dirty = true;
        Ok(open_popup(&mut self.st.popups, owner, root, options))
    }

    /// Lays out every open popup under the canvas (at least as wide as its
    /// anchor when asked) and places it with [`place_popup`]; a popup that
    /// moved, is new or saw the canvas change is composed again.
    pub(crate) fn place_popups(&mut self) {
        let canvas = self.st.canvas;
        for i in 0..self.st.popups.len() {
            let p = &self.st.popups[i];
            let (root, opts) = (p.root, p.options);
            let min_w = if opts.match_anchor_width && opts.anchor.width().is_finite() {
                opts.anchor.width().max(0.0).min(canvas.width)
            } else {
                0.0
            };
            let bc = BoxConstraints::new(Size::new(min_w, 0.0), canvas);
            let size = layout_widget(&mut self.tree, &self.text, root, bc);
            let rect = place_popup(opts.anchor, size, canvas);
            let p = &mut self.st.popups[i];
            if p.dirty || p.rect != rect {
                p.dirty = false;
                p.rect = rect;
                if let Some(n) = self.tree.get_mut(root) {
                    n.st.origin = rect.min;
                    n.st.size = rect.size();
                }
                self.tree.geometry_dirty = true;
            }
        }
    }

    /// Every popup is placed again at the next layout pass (the canvas changed).
    pub(crate) fn replace_popups(&mut self) {
        for p in &mut self.st.popups {
            p.dirty = true;
        }
    }

    /// Closes a popup now: removes its subtree, damages its rect, returns focus
    /// to the owner if it was inside, and tells the owner.
    pub(crate) fn close_popup_now(&mut self, root: WidgetId) -> bool {
        let Some(i) = self.st.popup_index(root) else {
            return false;
        };
        let popup = self.st.popups.remove(i);
        let focus_inside = self
            .st
            .focus
            .is_some_and(|f| self.tree.is_ancestor_or_self(root, f));
        if !popup.rect.is_empty() {
            self.tree.damage.push(popup.rect);
        }
        let _ = self.tree.remove(root);
        self.tree.geometry_dirty = true;
        self.prune();
        if let Some(owner) = popup.owner.filter(|o| self.tree.contains(*o)) {
            if focus_inside && self.can_focus(owner) {
                self.set_focus_internal(Some(owner));
            }
            self.deliver_status_no_pointer(owner, StatusChange::PopupClosed(root));
        }
        true
    }

    /// Closes the topmost popup; false when none is open.
    pub(crate) fn close_topmost_inner(&mut self) -> bool {
        match self.st.popups.last() {
            Some(p) => {
                let root = p.root;
                self.close_popup_now(root)
            }
            None => false,
        }
    }

    /// The work of [`Ui::close_popup`](crate::Ui::close_popup).
    pub(crate) fn close_popup(&mut self, root: WidgetId) -> bool {
        let closed = self.close_popup_now(root);
        self.process_pending();
        closed
    }

    /// The work of [`Ui::close_topmost_popup`](crate::Ui::close_topmost_popup).
    pub(crate) fn close_topmost_popup(&mut self) -> bool {
        let closed = self.close_topmost_inner();
        self.process_pending();
        closed
    }

    /// Part of pruning: popups whose root is gone leave the list (their rect
    /// is damaged); popups whose owner is gone are removed, which sets
    /// `removed_since_prune` again so pruning runs until nothing refers to a
    /// dead widget.
    pub(crate) fn prune_popups(&mut self) {
        let tree = &self.tree;
        let mut orphaned = SmallVec::<[WidgetId; 2]>::new();
        let mut gone = SmallVec::<[Rect; 2]>::new();
        self.st.popups.retain(|p| {
            if !tree.contains(p.root) {
                if !p.rect.is_empty() {
                    gone.push(p.rect);
                }
                return false;
            }
            if p.owner.is_some_and(|o| !tree.contains(o)) {
                orphaned.push(p.root);
            }
            true
        });
        self.tree.damage.extend(gone);
        for root in orphaned {
            let _ = self.tree.remove(root);
        }
    }

    /// Popups whose owner is hidden, disabled or scrolled out of sight (as
    /// of the last compose): a popup belongs to its owner's interaction, so
    /// a dropdown disabled or hidden while its list is open must not keep
    /// accepting choices, nor float over a list its field has left.
    pub(crate) fn popups_of_unusable_owners(&self) -> SmallVec<[WidgetId; 2]> {
        let tree = &self.tree;
        // Usable, and in sight: a field scrolled out of its list takes its
        // popup with it (an owner of no size, which is never in sight, only
        // anchors).
        let usable = |id: WidgetId| {
            tree.state(id).is_some_and(|s| {
                let out_of_sight =
                    !s.abs_rect.is_empty() && s.abs_rect.intersect(&s.clip_rect).is_empty();
                s.eff_visible && s.eff_enabled && !out_of_sight
            })
        };
        self.st
            .popups
            .iter()
            .filter(|p| p.owner.is_some_and(|o| !usable(o)))
            .map(|p| p.root)
            .collect()
    }

    /// Moves each owned popup's anchor with its owner, as compose placed
    /// the owner (a dropdown in a list that scrolled keeps its list at the
    /// field); a popup whose anchor moved is placed again by the next
    /// layout pass (the settle loop of `update` runs it).
    pub(crate) fn follow_owners(&mut self) {
        let tree = &self.tree;
        let mut moved = false;
        for p in &mut self.st.popups {
            let Some(now) = p
                .owner
                .and_then(|o| tree.state(o))
                .filter(|s| s.placed)
                .map(|s| s.abs_rect)
            else {
                continue;
            };
            if let Some(was) = p.owner_rect.replace(now)
                && was.min != now.min
            {
                let delta = now.min - was.min;
                if delta.is_finite() {
                    p.options.anchor = p.options.anchor.translate(delta);
                    p.dirty = true;
                    moved = true;
                }
            }
        }
        if moved {
            self.tree.geometry_dirty = true;
        }
    }

    /// The work of [`Ui::popups`](crate::Ui::popups).
    pub(crate) fn popups(&self) -> impl Iterator<Item = PopupInfo> + '_ {
        let tree = &self.tree;
        self.st
            .popups
            .iter()
            .enumerate()
            .filter(move |(_, p)| tree.contains(p.root) && p.owner.is_none_or(|o| tree.contains(o)))
            .map(|(i, p)| PopupInfo {
                root: p.root,
                owner: p.owner,
                layer: layer_of(i),
                rect: p.rect,
                close: p.options.close,
            })
    }

    /// A press at `pos` (canvas texels) outside the topmost popup: closes it
    /// when it is [`PopupClose::OnOutsidePress`]; returns whether the press
    /// is consumed (then, or when the popup is [`PopupClose::Modal`]).
    pub(crate) fn press_outside_topmost_popup(&mut self, pos: glam::Vec2) -> bool {
        let Some(top) = self.st.popups.last() else {
            return false;
        };
        if top.rect.contains(pos) {
            return false;
        }
        match top.options.close {
            PopupClose::OnOutsidePress => {
                let root = top.root;
                self.close_popup_now(root);
                true
            }
            PopupClose::Modal => true,
            PopupClose::Ignore => false,
        }
    }

    /// The parent of `id`, where a popup's root counts as a child of the
    /// popup's owner (focus and pointer presses in a dropdown's list belong
    /// to the dropdown).
    pub(crate) fn logical_parent(&self, id: WidgetId) -> Option<WidgetId> {
        self.tree.parent(id).or_else(|| {
            let i = self.st.popup_index(id)?;
            self.st.popups.get(i).and_then(|p| p.owner)
        })
    }

    /// The layer below which a modal popup blocks pointer input, if one is open.
    pub(crate) fn modal_layer(&self) -> Option<u16> {
        self.st
            .popups
            .iter()
            .rposition(|p| p.options.close == PopupClose::Modal)
            .map(layer_of)
    }
}

/// Accessibility: the node ids of the popups `owner` opened, which follow
/// its children in its node.
pub(crate) fn owned_nodes(popups: &[Popup], owner: WidgetId) -> impl Iterator<Item = NodeId> + '_ {
    owned_by(popups, owner).map(node_id)
}

/// Accessibility: the node ids of the popups opened without an owner,
/// children of the synthetic root after the base root.
pub(crate) fn ownerless_nodes(popups: &[Popup]) -> impl Iterator<Item = NodeId> + '_ {
    ownerless(popups).map(node_id)
}

/// Root ids of the popups opened without an owner, bottom to top.
pub(crate) fn ownerless(popups: &[Popup]) -> impl Iterator<Item = WidgetId> + '_ {
    popups.iter().filter(|p| p.owner.is_none()).map(|p| p.root)
}
