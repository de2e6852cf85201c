//! The layout pass: the base root is laid out under tight constraints of the
//! canvas, then every open popup is measured and placed (`passes::popup`).
//! Only widgets that asked for layout, and their ancestors, run
//! [`Widget::layout`](crate::Widget::layout): the per-widget step with its
//! constraint cache is `widget::layout_widget`, through which
//! [`LayoutCtx::layout_child`](crate::LayoutCtx::layout_child) recurses.

use super::UiCore;
use crate::layout::BoxConstraints;
use crate::widget::layout_widget;

impl UiCore {
    /// Lays out the base root and the popups.
    pub(crate) fn layout_pass(&mut self) {
        let canvas = self.st.canvas;
        if let Some(root) = self.root() {
            layout_widget(
                &mut self.tree,
                &self.text,
                root,
                BoxConstraints::tight(canvas),
            );
        }
        self.place_popups();
        self.st.canvas_changed = false;
    }
}
