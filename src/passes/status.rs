//! The update-status pass: after compose, interaction may not stay on
//! widgets that became hidden or disabled. Focus leaves them, hover is
//! dropped, a capture is dropped and its holder hears `Cancel`, popups
//! follow an owner that moved, and popups whose owner became unusable (or
//! scrolled out of sight) close. The
//! handlers this runs (`on_status`) queue requests like any other, applied
//! by the mutate pass before it returns.

use super::UiCore;
use crate::input::PointerId;
use crate::tree::{WidgetFlags, WidgetId};

impl UiCore {
    /// Focus, hover and capture may not stay on hidden or disabled widgets;
    /// a widget that loses a capture here is sent `Cancel`.
    pub(crate) fn update_status(&mut self) {
        if let Some(f) = self.st.focus
            && !self.can_focus(f)
        {
            self.set_focus_internal(None);
        }
        let tree = &self.tree;
        let usable = |id: WidgetId| {
            tree.state(id)
                .is_some_and(|s| s.eff_visible && s.eff_enabled)
        };
        let mut lost_hover = smallvec::SmallVec::<[(PointerId, WidgetId); 2]>::new();
        let mut lost_capture = smallvec::SmallVec::<[(PointerId, WidgetId); 2]>::new();
        for p in &mut self.st.pointers {
            if let Some(h) = p.hovered
                && !usable(h)
            {
                lost_hover.push((p.id, h));
            }
            if let Some(c) = p.capture.filter(|c| !usable(*c)) {
                p.capture = None;
                p.press = None;
                lost_capture.push((p.id, c));
            }
        }
        self.follow_owners();
        let orphaned = self.popups_of_unusable_owners();
        // The press is over for the core; the widget must hear it too, or
        // it keeps its own press or drag and a later Up clicks, or a Move
        // drags, once it is usable again.
        for (p, c) in lost_capture {
            self.tree.mark(c, WidgetFlags::REQUEST_PAINT);
            self.send_cancel(c, p, None);
        }
        for (p, _) in lost_hover {
            self.set_hover(p, None);
        }
        for root in orphaned {
            self.close_popup_now(root);
        }
        self.process_pending();
    }

    /// True when `id` accepts focus and it and its ancestors are visible and enabled.
    pub(crate) fn can_focus(&self, id: WidgetId) -> bool {
        self.tree.widget(id).is_some_and(|w| w.accepts_focus()) && self.chain_usable(id)
    }

    /// The widget and every ancestor have their visible and enabled flags set
    /// (read live, so it holds between compose passes too).
    pub(crate) fn chain_usable(&self, id: WidgetId) -> bool {
        let mut cur = Some(id);
        while let Some(c) = cur {
            match self.tree.state(c) {
                Some(s) if s.visible && s.enabled => cur = self.tree.parent(c),
                _ => return false,
            }
        }
        true
    }
}
