//! The update-status pass: after compose, interaction may not stay on
//! widgets that became hidden or disabled. Focus leaves them, hover and
//! capture are dropped, and popups whose owner became unusable close. The
//! handlers this runs (`on_status`) queue requests like any other, applied
//! by the mutate pass before it returns.

use super::UiCore;
use crate::input::PointerId;
use crate::tree::WidgetId;

impl UiCore {
    /// Focus, hover and capture may not stay on hidden or disabled widgets.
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
        for p in &mut self.st.pointers {
            if let Some(h) = p.hovered
                && !usable(h)
            {
                lost_hover.push((p.id, h));
            }
            if p.capture.is_some_and(|c| !usable(c)) {
                p.capture = None;
                p.press = None;
            }
        }
        let orphaned = self.popups_of_unusable_owners();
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
