//! `WidgetMut`: the handle through which widgets are changed from outside.

use std::any::Any;

use glam::Vec2;

use super::{Tree, TreeError, WidgetFlags, WidgetId};
use crate::widget::Widget;

/// A mutable handle on one live widget.
///
/// Every setter marks exactly the flags its change needs (merged up to the
/// ancestors), so callers never have to remember to invalidate. Obtained from
/// [`Ui::widget_mut`](crate::Ui::widget_mut) or from an event context
/// ([`EventCtx::widget_mut`](crate::EventCtx::widget_mut)).
pub struct WidgetMut<'a> {
    pub(crate) tree: &'a mut Tree,
    pub(crate) id: WidgetId,
}

/// The handle's widget; the tree it borrows is not listed.
impl std::fmt::Debug for WidgetMut<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("WidgetMut")
            .field("id", &self.id)
            .finish_non_exhaustive()
    }
}

impl<'a> WidgetMut<'a> {
    pub(crate) fn new(tree: &'a mut Tree, id: WidgetId) -> Result<Self, TreeError> {
        if tree.contains(id) {
            Ok(WidgetMut { tree, id })
        } else {
            Err(TreeError::StaleId(id))
        }
    }

    /// The widget this handle edits.
    pub fn id(&self) -> WidgetId {
        self.id
    }

    fn edit_state(&mut self, f: impl FnOnce(&mut super::node::NodeState) -> bool, request: u8) {
        let changed = match self.tree.get_mut(self.id) {
            Some(n) => f(&mut n.st),
            None => false,
        };
        if changed {
            self.tree.mark(self.id, request);
            self.tree.geometry_dirty = true;
        }
    }

    /// Like `edit_state`, but the whole subtree is repainted: for changes that
    /// alter how descendants paint without moving them.
    fn edit_subtree_state(
        &mut self,
        f: impl FnOnce(&mut super::node::NodeState) -> bool,
        request: u8,
    ) {
        let changed = match self.tree.get_mut(self.id) {
            Some(n) => f(&mut n.st),
            None => false,
        };
        if changed {
            self.tree.mark(self.id, request);
            self.tree.mark_subtree(self.id, WidgetFlags::REQUEST_PAINT);
            self.tree.geometry_dirty = true;
        }
    }

    /// Shows or hides the widget and its subtree. Hidden widgets keep their
    /// layout space but are not painted, hit or focused.
    pub fn set_visible(&mut self, visible: bool) {
        self.edit_state(
            |st| std::mem::replace(&mut st.visible, visible) != visible,
            WidgetFlags::REQUEST_PAINT | WidgetFlags::REQUEST_ACCESSIBILITY,
        );
    }

    /// Enables or disables the widget and its subtree. Disabled widgets are
    /// painted (as disabled) but never hit, focused or sent input.
    pub fn set_enabled(&mut self, enabled: bool) {
        // Descendants paint as disabled too.
        self.edit_subtree_state(
            |st| std::mem::replace(&mut st.enabled, enabled) != enabled,
            WidgetFlags::REQUEST_PAINT | WidgetFlags::REQUEST_ACCESSIBILITY,
        );
    }

    /// Orders the widget among its siblings: higher is painted later and hit
    /// first; equal values keep tree order. Its subtree moves with it.
    pub fn set_z_index(&mut self, z: i32) {
        // The subtree's paint order against its siblings changes.
        self.edit_subtree_state(
            |st| std::mem::replace(&mut st.z_index, z) != z,
            WidgetFlags::REQUEST_PAINT,
        );
    }

    /// Clips (or stops clipping) the widget's descendants to its rect, for
    /// painting and for hit testing.
    pub fn set_clip(&mut self, clip: bool) {
        self.edit_state(
            |st| std::mem::replace(&mut st.clip, clip) != clip,
            WidgetFlags::REQUEST_PAINT,
        );
    }

    /// Translates the widget's children by `-offset` texels (scrolling) without
    /// a relayout. Non-finite offsets are ignored.
    ///
    /// This is the raw offset the compose pass reads: no widget sees it
    /// first, so nothing keeps it within the content. To scroll a
    /// `ScrollView` (which clamps, and reports its range to screen readers),
    /// use its own `jump_to` / `scroll_to` through
    /// [`downcast_mut`](Self::downcast_mut).
    pub fn set_scroll_offset(&mut self, offset: Vec2) {
        if !offset.is_finite() {
            return;
        }
        let Some(old) = self
            .tree
            .get_mut(self.id)
            .map(|n| std::mem::replace(&mut n.st.scroll_offset, offset))
        else {
            return;
        };
        if old != offset {
            // Only the children's rects move: the compose pass re-walks them
            // from this widget, and asks for its repaint unless the scroll
            // can move the pixels already drawn.
            if !self.tree.scrolled.iter().any(|&(id, _)| id == self.id) {
                self.tree.scrolled.push((self.id, old));
            }
            self.tree.note_moved(self.id);
        }
    }

    /// The name assistive technology announces for this widget (its
    /// AccessKit label), replacing the one the widget gives itself — e.g. a
    /// name for a slider or an icon button. `None` goes back to the widget's
    /// own name. Takes precedence over [`set_labelled_by`](Self::set_labelled_by).
    pub fn set_accessible_label(&mut self, label: Option<&str>) {
        self.tree.edit_access_name(self.id, |name| {
            if name.label.as_deref() == label {
                return false;
            }
            name.label = label.map(Into::into);
            true
        });
    }

    /// Names this widget after another one (AccessKit `labelled_by`): a
    /// screen reader announces `label`'s text as this widget's name (e.g. a
    /// text label placed next to a text field or a slider). The widget's own name is then not sent. `None`
    /// removes the link; the link also ends when `label` is removed.
    /// Errors: [`TreeError::StaleId`] when `label` is not a live widget
    /// (nothing changes).
    pub fn set_labelled_by(&mut self, label: Option<WidgetId>) -> Result<(), TreeError> {
        if let Some(l) = label
            && !self.tree.contains(l)
        {
            return Err(TreeError::StaleId(l));
        }
        self.tree.edit_access_name(self.id, |name| {
            std::mem::replace(&mut name.labelled_by, label) != label
        });
        Ok(())
    }

    /// Asks for this widget to be laid out again.
    pub fn request_layout(&mut self) {
        self.tree.mark(self.id, WidgetFlags::REQUEST_LAYOUT);
    }

    /// Asks for this widget to be repainted.
    pub fn request_paint(&mut self) {
        self.tree.mark(self.id, WidgetFlags::REQUEST_PAINT);
    }

    /// Asks for this widget's accessibility node to be rebuilt.
    pub fn request_accessibility(&mut self) {
        self.tree.mark(self.id, WidgetFlags::REQUEST_ACCESSIBILITY);
    }

    /// Asks for one [`Widget::on_anim_frame`] of this widget at the next
    /// [`Ui::advance`](crate::Ui::advance).
    pub fn request_anim_frame(&mut self) {
        self.tree.mark(self.id, WidgetFlags::REQUEST_ANIM);
    }

    /// The concrete widget, if it is a `W`. Because the caller may change
    /// anything, this conservatively requests layout, paint and accessibility
    /// for this widget (its untouched siblings stay cached). `None` when the
    /// type differs or the widget is currently running its own handler.
    pub fn downcast_mut<W: Widget>(&mut self) -> Option<&mut W> {
        let is_w = self
            .tree
            .widget(self.id)
            .is_some_and(|w| (w as &dyn Any).is::<W>());
        if !is_w {
            return None;
        }
        self.tree.mark(
            self.id,
            WidgetFlags::REQUEST_LAYOUT
                | WidgetFlags::REQUEST_PAINT
                | WidgetFlags::REQUEST_ACCESSIBILITY,
        );
        let w = self.tree.get_mut(self.id)?.widget.as_deref_mut()?;
        (w as &mut dyn Any).downcast_mut::<W>()
    }

    /// The widget's children, in tree order.
    pub fn children(&self) -> &[WidgetId] {
        self.tree.children(self.id)
    }

    /// Appends a new child; returns its id.
    pub fn add_child(&mut self, widget: impl Widget) -> WidgetId {
        // The parent is live (checked when the handle was made), so this cannot fail.
        self.tree
            .insert(Box::new(widget), Some(self.id), None)
            .unwrap_or(self.id)
    }

    /// Inserts a new child at `index` (0 = first).
    pub fn insert_child(
        &mut self,
        index: usize,
        widget: impl Widget,
    ) -> Result<WidgetId, TreeError> {
        self.tree
            .insert(Box::new(widget), Some(self.id), Some(index))
    }

    /// Removes a child and its subtree.
    pub fn remove_child(&mut self, child: WidgetId) -> Result<(), TreeError> {
        if self.tree.parent(child) != Some(self.id) {
            return Err(TreeError::NotAChild {
                parent: self.id,
                child,
            });
        }
        self.tree.remove(child)
    }

    /// Moves the child at `from` to index `to`.
    pub fn move_child(&mut self, from: usize, to: usize) -> Result<(), TreeError> {
        self.tree.move_child(self.id, from, to)
    }

    /// A handle on one of this widget's children.
    pub fn child_mut(&mut self, child: WidgetId) -> Result<WidgetMut<'_>, TreeError> {
        if self.tree.parent(child) != Some(self.id) {
            return Err(TreeError::NotAChild {
                parent: self.id,
                child,
            });
        }
        WidgetMut::new(self.tree, child)
    }
}
