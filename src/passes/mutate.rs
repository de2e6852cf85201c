//! The mutate pass: what handlers asked for beyond their own widget is
//! applied once they returned, so no handler observes a half-applied change.
//!
//! Requests wait in one FIFO, the tree's deferred queue: messages
//! (`EventCtx::send_message`), edits (`EventCtx::mutate_later`), removals
//! beyond the handler's own subtree, focus changes (`request_focus`,
//! `resign_focus`; a newer one replaces one not yet applied) and popup closes.
//! (The pointer capture of the running pointer event is settled by the event
//! pass itself.) A round applies the entries queued so far, in the order
//! asked; replies wait for the next round. At most [`MAX_MESSAGE_ROUNDS`] rounds run, so
//! two widgets that keep answering each other cannot loop forever.
//!
//! Pruning belongs here too: after any removal, ids of removed widgets are
//! dropped from hover, press, capture, focus and the accessible-name table,
//! and popups whose root or owner is gone close (`passes::popup`).

use super::{Limit, MAX_MESSAGE_ROUNDS, UiCore};
use crate::input::state::InjectedInput;
use crate::tree::WidgetId;
use crate::tree::{Deferred, WidgetMut};

/// The most key / text events widgets may send during one input call
/// (an on-surface keyboard sends one or two per key press).
pub(crate) const MAX_INJECTED: usize = 64;

impl UiCore {
    /// The end of every input call: requests made by handlers are applied,
    /// then layout and geometry are brought up to date, so what the input
    /// changed (a popup it opened, a widget it added or moved) has its rects
    /// when the call returns.
    pub(crate) fn finish_input(&mut self) {
        self.process_pending();
        self.update();
        self.feed_injected();
    }

    /// Feeds the key and text input widgets sent (an on-surface keyboard)
    /// to the focused widget, in order, each as the host's own
    /// `Ui::key_event` / `Ui::text_event` would — at most
    /// [`MAX_INJECTED`] per input call; what a fed event sends in turn
    /// joins the queue. Runs at the outermost input call only.
    pub(crate) fn feed_injected(&mut self) {
        if self.st.injecting || self.st.injected.is_empty() {
            return;
        }
        self.st.injecting = true;
        for _ in 0..MAX_INJECTED {
            let Some(input) = self.st.injected.pop_front() else {
                break;
            };
            match input {
                InjectedInput::Key(event) => {
                    self.key_event(event);
                }
                InjectedInput::Text(text) => {
                    self.text_event(&text);
                }
            }
        }
        if !self.st.injected.is_empty() {
            self.note_limit(Limit::Messages);
            self.st.injected.clear();
        }
        self.st.injecting = false;
    }

    /// Applies requests made by handlers until none are left, in at most
    /// [`MAX_MESSAGE_ROUNDS`] rounds.
    pub(crate) fn process_pending(&mut self) {
        for _ in 0..MAX_MESSAGE_ROUNDS {
            self.prune();
            self.st.pending.capture = None;
            if self.tree.deferred.is_empty() {
                return;
            }
            // Only what was queued so far: replies wait for the next round,
            // so the round limit also bounds a ping-pong.
            for _ in 0..self.tree.deferred.len() {
                let Some(d) = self.tree.deferred.pop_front() else {
                    break;
                };
                self.apply(d);
            }
        }
        if !self.tree.deferred.is_empty() {
            // What is left waits for the next input call or update.
            self.note_limit(Limit::Messages);
        }
    }

    /// Applies one deferred entry; targets removed meanwhile are skipped.
    fn apply(&mut self, d: Deferred) {
        match d {
            Deferred::Message { target, payload } => {
                self.with_event_ctx(target, None, |w, cx| w.on_message(cx, &*payload));
            }
            Deferred::Edit { target, edit } => {
                if let Ok(handle) = WidgetMut::new(&mut self.tree, target) {
                    edit(handle);
                }
            }
            Deferred::Remove(target) => {
                if self.st.root == Some(target) {
                    self.st.root = None;
                }
                let _ = self.tree.remove(target);
            }
            Deferred::Focus(Some(id)) => {
                if self.can_focus(id) {
                    self.set_focus_internal(Some(id));
                }
            }
            Deferred::Focus(None) => self.set_focus_internal(None),
            Deferred::ClosePopup(root) => {
                self.close_popup_now(root);
            }
        }
    }

    /// Drops stale ids from input state and closes popups whose root or owner
    /// is gone. Each round either ends or removes the subtree of a popup
    /// whose owner went (which may orphan popups opened from inside it), so
    /// it runs at most once per open popup, plus one.
    pub(crate) fn prune(&mut self) {
        while self.tree.removed_since_prune {
            self.tree.removed_since_prune = false;
            self.drop_stale_ids();
            self.prune_popups();
        }
    }

    /// Hover, press, capture, focus, the root and the accessible-name table
    /// forget removed widgets.
    fn drop_stale_ids(&mut self) {
        let tree = &self.tree;
        if self.st.root.is_some_and(|r| !tree.contains(r)) {
            self.st.root = None;
        }
        let alive = |id: Option<WidgetId>| id.filter(|i| tree.contains(*i));
        for p in &mut self.st.pointers {
            p.hovered = alive(p.hovered);
            p.capture = alive(p.capture);
            if p.press.is_some_and(|pr| !tree.contains(pr.widget)) {
                p.press = None;
            }
        }
        self.st.focus = alive(self.st.focus);
        self.tree.prune_access_names();
    }
}
