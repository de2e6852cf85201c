//! The event pass: input reaches widgets. Pointer targeting, hover / press /
//! capture per pointer, click synthesis, bubbling, keyboard focus and its
//! defaults (Tab, arrows, Enter / Space, Escape), accessibility actions.
//!
//! Handlers run here with an [`EventCtx`]; what they ask of other widgets
//! (focus, popups, messages) waits in the input state's queue for the mutate
//! pass (`passes::mutate`), which every entry point runs before it returns,
//! followed by an update.

use glam::Vec2;

use super::{UiCore, focus};
use crate::a11y::AccessAction;
use crate::input::pointer::Press;
use crate::input::{
    Key, KeyEvent, NavDirection, PointerButton, PointerEvent, PointerEventKind, PointerId,
    PointerInput, StatusChange,
};
use crate::tree::WidgetId;
use crate::tree::{TreeError, WidgetFlags};
use crate::widget::{EventCtx, Widget};

impl UiCore {
    /// The work of [`Ui::pointer_event`](crate::Ui::pointer_event).
    pub(crate) fn pointer_event(
        &mut self,
        pointer: PointerId,
        input: PointerInput,
        position: Vec2,
    ) -> bool {
        let needs_pos = !matches!(input, PointerInput::Leave | PointerInput::Cancel);
        if needs_pos && !position.is_finite() {
            return false;
        }
        self.update();
        let handled = match input {
            PointerInput::Move => self.on_move(pointer, position),
            PointerInput::Down(b) => self.on_down(pointer, b, position),
            PointerInput::Up(b) => self.on_up(pointer, b, position),
            PointerInput::Scroll(delta) => {
                delta.is_finite() && self.on_scroll(pointer, delta, position)
            }
            PointerInput::Leave => self.on_leave(pointer),
            PointerInput::Cancel => self.on_cancel(pointer),
        };
        self.finish_input();
        handled
    }

    /// The routing target at `pos` for `pointer`: the hit (with the pointer's
    /// search radius), unless a modal popup blocks its layer.
    fn target_at(&self, pointer: PointerId, pos: Vec2) -> Option<WidgetId> {
        let radius = self.pointer_options(pointer).search_radius;
        let e = self.geo.hit.hit_radius(&self.tree, pos, radius)?;
        match self.modal_layer() {
            Some(layer) if e.layer < layer => None,
            _ => Some(e.id),
        }
    }

    fn on_move(&mut self, pointer: PointerId, pos: Vec2) -> bool {
        let raw = self.target_at(pointer, pos);
        let ps = self.st.pointer_mut(pointer);
        ps.position = Some(pos);
        let threshold = ps.options.drag_threshold;
        if let Some(press) = &mut ps.press
            && pos.distance(press.origin) > threshold
        {
            press.dragged = true;
        }
        let capture = ps.capture;
        self.set_hover(pointer, hover_for(capture, raw));
        self.st.pending.capture = None;
        let handled = match capture.or(raw) {
            Some(r) => self.dispatch_pointer(r, pointer, PointerEventKind::Move, pos),
            None => false,
        };
        self.settle_capture(pointer, raw, true);
        handled
    }

    fn on_down(&mut self, pointer: PointerId, button: PointerButton, pos: Vec2) -> bool {
        let raw = self.target_at(pointer, pos);
        let now = self.st.clock;
        let ps = self.st.pointer_mut(pointer);
        ps.position = Some(pos);
        // Count the press into a quick series (double-, triple-click).
        let near = ps.options.drag_threshold.max(1.0);
        ps.clicks = match (now, ps.last_down) {
            (Some(t), Some((t0, p0, b0)))
                if b0 == button
                    && t - t0 <= crate::input::MULTI_CLICK_SECONDS
                    && pos.distance(p0) <= near =>
            {
                ps.clicks.saturating_add(1)
            }
            _ => 1,
        };
        // Before the host's first `advance` the clock reads its origin: a
        // press then still starts a series the next (clocked) press can
        // continue. Without any clock no series is counted.
        ps.last_down = Some((now.unwrap_or(0.0), pos, button));
        if let Some(c) = ps.capture {
            // Another button while one is held: only the capturer hears about it.
            return self.dispatch_pointer(c, pointer, PointerEventKind::Down(button), pos);
        }
        if self.press_outside_topmost_popup(pos) {
            return true;
        }
        self.set_hover(pointer, raw);
        let Some(target) = raw else {
            self.set_focus_internal(None);
            return false;
        };
        // A popup belongs to its owner: a press on a non-focusable part of
        // it (a dropdown's list) keeps focus on the owner instead of clearing it.
        // A widget that keeps focus on press (an on-surface keyboard) stops
        // the walk: focus stays where it was.
        let mut focus_target = Some(target);
        let mut keep = false;
        while let Some(f) = focus_target {
            if self.can_focus(f) {
                break;
            }
            if self
                .tree
                .widget(f)
                .is_some_and(|w| w.keeps_focus_on_press())
            {
                keep = true;
                break;
            }
            focus_target = self.logical_parent(f);
        }
        if !keep {
            self.set_focus_internal(focus_target);
        }
        let ps = self.st.pointer_mut(pointer);
        ps.press = Some(Press {
            widget: target,
            button,
            origin: pos,
            dragged: false,
        });
        ps.capture = Some(target);
        self.tree.mark(target, WidgetFlags::REQUEST_PAINT);
        self.st.pending.capture = None;
        let handled = self.dispatch_pointer(target, pointer, PointerEventKind::Down(button), pos);
        self.settle_capture(pointer, raw, false);
        handled
    }

    /// Applies the capture or release a handler asked for during this
    /// pointer's `Down` (`mid_gesture` false) or a `Move` of its press
    /// (`true`): the press follows the capture (a press taken over mid
    /// gesture has become a drag for its new holder, so it clicks nothing),
    /// hover follows the rule of a capture, and a holder that lost the
    /// capture without asking hears `Cancel`, so it drops a press of its own
    /// (a button under a finger that started scrolling its list).
    fn settle_capture(&mut self, pointer: PointerId, raw: Option<WidgetId>, mid_gesture: bool) {
        let Some(req) = self.st.pending.capture.take() else {
            return;
        };
        let ps = self.st.pointer_mut(pointer);
        // Only a held press can change hands: a capture of a pointer that is
        // not pressed would never see the `Up` that ends it.
        if req.pointer != pointer || ps.capture == req.to || ps.press.is_none() {
            return;
        }
        let old = ps.capture;
        ps.capture = req.to;
        match (req.to, &mut ps.press) {
            (Some(c), Some(pr)) => {
                pr.widget = c;
                pr.dragged |= mid_gesture;
            }
            _ => ps.press = None,
        }
        for id in old.into_iter().chain(req.to) {
            self.tree.mark(id, WidgetFlags::REQUEST_PAINT);
        }
        self.set_hover(pointer, hover_for(req.to, raw));
        if let Some(o) = old.filter(|o| *o != req.by) {
            self.send_cancel(o, pointer, Some(req.by));
        }
    }

    fn on_up(&mut self, pointer: PointerId, button: PointerButton, pos: Vec2) -> bool {
        let raw = self.target_at(pointer, pos);
        let ps = self.st.pointer_mut(pointer);
        ps.position = Some(pos);
        let (press, capture, threshold) = (ps.press, ps.capture, ps.options.drag_threshold);
        let ends_press = press.is_none_or(|p| p.button == button);
        let mut handled = match capture.or(raw) {
            Some(r) => self.dispatch_pointer(r, pointer, PointerEventKind::Up(button), pos),
            None => false,
        };
        if !ends_press {
            return handled;
        }
        if let Some(pr) = press {
            let dragged = pr.dragged || pos.distance(pr.origin) > threshold;
            let over = raw.is_some_and(|t| self.tree.is_ancestor_or_self(pr.widget, t));
            // The Up handler may have released or removed the widget.
            let still = self.st.pointer(pointer).is_some_and(|p| p.press.is_some());
            if !dragged && over && still && self.tree.contains(pr.widget) {
                handled |=
                    self.dispatch_pointer(pr.widget, pointer, PointerEventKind::Click(button), pos);
            }
            self.tree.mark(pr.widget, WidgetFlags::REQUEST_PAINT);
        }
        let ps = self.st.pointer_mut(pointer);
        ps.press = None;
        ps.capture = None;
        let raw = raw.filter(|r| self.tree.contains(*r));
        self.set_hover(pointer, raw);
        handled
    }

    fn on_scroll(&mut self, pointer: PointerId, delta: Vec2, pos: Vec2) -> bool {
        self.st.pointer_mut(pointer).position = Some(pos);
        match self.target_at(pointer, pos) {
            Some(t) => self.dispatch_pointer(t, pointer, PointerEventKind::Scroll(delta), pos),
            None => false,
        }
    }

    fn on_leave(&mut self, pointer: PointerId) -> bool {
        self.st.pointer_mut(pointer).position = None;
        self.set_hover(pointer, None);
        false
    }

    fn on_cancel(&mut self, pointer: PointerId) -> bool {
        let ps = self.st.pointer_mut(pointer);
        let capture = ps.capture.take();
        let press = ps.press.take();
        let mut handled = false;
        if let Some(c) = capture {
            handled = self.send_cancel(c, pointer, None);
        }
        if let Some(pr) = press {
            self.tree.mark(pr.widget, WidgetFlags::REQUEST_PAINT);
        }
        self.set_hover(pointer, None);
        handled
    }

    /// Tells the widget that held `pointer`'s capture (already taken from it
    /// in the input state) that its press ended without a release: `Cancel`
    /// goes to `holder` and bubbles up, stopping before `until` (a widget
    /// that took the capture over must not hear its own gain as a loss).
    ///
    /// Unlike other pointer events it also reaches hidden and disabled
    /// widgets: losing the capture because it was hidden or disabled is
    /// exactly when a widget must hear it, or it keeps a press or a drag the
    /// core has already forgotten (a later `Up` or `Move` would then click or
    /// drag). A capture or release asked for from a `Cancel` handler is
    /// ignored: the press it would belong to is over.
    pub(crate) fn send_cancel(
        &mut self,
        holder: WidgetId,
        pointer: PointerId,
        until: Option<WidgetId>,
    ) -> bool {
        let pos = self
            .st
            .pointer(pointer)
            .and_then(|p| p.position)
            .unwrap_or(Vec2::ZERO);
        let route = Route {
            until,
            unusable_too: true,
        };
        let handled =
            self.dispatch_pointer_on(holder, pointer, PointerEventKind::Cancel, pos, route);
        self.st.pending.capture = None;
        handled
    }

    /// Sends a pointer event to `target`, bubbling to ancestors until handled.
    fn dispatch_pointer(
        &mut self,
        target: WidgetId,
        pointer: PointerId,
        kind: PointerEventKind,
        position: Vec2,
    ) -> bool {
        self.dispatch_pointer_on(target, pointer, kind, position, Route::USABLE)
    }

    /// [`dispatch_pointer`](Self::dispatch_pointer) along a chosen route.
    fn dispatch_pointer_on(
        &mut self,
        target: WidgetId,
        pointer: PointerId,
        kind: PointerEventKind,
        position: Vec2,
        route: Route,
    ) -> bool {
        let clicks = self.st.pointer(pointer).map_or(1, |p| p.clicks.max(1));
        self.bubble_on(target, Some(pointer), route, |w, cx| {
            let event = PointerEvent {
                pointer,
                kind,
                position,
                local: position - cx.rect().min,
                clicks,
            };
            w.on_pointer(cx, &event);
        })
    }

    /// Runs `f` on `start`, then each ancestor, until one sets `handled` or the
    /// chain is removed. Widgets that are (effectively) disabled or hidden are
    /// skipped.
    fn bubble(
        &mut self,
        start: WidgetId,
        pointer: Option<PointerId>,
        f: impl FnMut(&mut dyn Widget, &mut EventCtx<'_>),
    ) -> bool {
        self.bubble_on(start, pointer, Route::USABLE, f)
    }

    /// [`bubble`](Self::bubble) along a chosen route.
    fn bubble_on(
        &mut self,
        start: WidgetId,
        pointer: Option<PointerId>,
        route: Route,
        mut f: impl FnMut(&mut dyn Widget, &mut EventCtx<'_>),
    ) -> bool {
        let mut cur = Some(start);
        while let Some(id) = cur {
            if route.until == Some(id) {
                return false;
            }
            if route.unusable_too || self.chain_usable(id) {
                match self.with_event_ctx(id, pointer, &mut f) {
                    Some(true) => return true,
                    Some(false) => {}
                    None => return false,
                }
            }
            if !self.tree.contains(id) || self.tree.removal_queued(id) {
                return true;
            }
            cur = self.tree.parent(id);
        }
        false
    }

    pub(crate) fn set_hover(&mut self, pointer: PointerId, new: Option<WidgetId>) {
        let ps = self.st.pointer_mut(pointer);
        let old = ps.hovered;
        if old == new {
            return;
        }
        ps.hovered = new;
        if let Some(o) = old {
            self.tree.mark(o, WidgetFlags::REQUEST_PAINT);
            self.deliver_status(
                o,
                pointer,
                StatusChange::Hovered {
                    pointer,
                    hovered: false,
                },
            );
        }
        if let Some(n) = new {
            self.tree.mark(n, WidgetFlags::REQUEST_PAINT);
            self.deliver_status(
                n,
                pointer,
                StatusChange::Hovered {
                    pointer,
                    hovered: true,
                },
            );
        }
    }

    pub(crate) fn set_focus_internal(&mut self, new: Option<WidgetId>) {
        let old = self.st.focus;
        if old == new {
            return;
        }
        self.st.focus = new;
        let bits = WidgetFlags::REQUEST_PAINT | WidgetFlags::REQUEST_ACCESSIBILITY;
        if let Some(o) = old {
            self.tree.mark(o, bits);
            self.deliver_status_no_pointer(o, StatusChange::Focused(false));
        }
        if let Some(n) = new {
            self.tree.mark(n, bits);
            self.deliver_status_no_pointer(n, StatusChange::Focused(true));
            let mut up = self.tree.parent(n);
            while let Some(a) = up {
                self.deliver_status_no_pointer(a, StatusChange::DescendantFocused(n));
                up = self.tree.parent(a);
            }
        }
    }

    fn deliver_status(&mut self, id: WidgetId, pointer: PointerId, status: StatusChange) {
        self.with_event_ctx(id, Some(pointer), |w, cx| w.on_status(cx, &status));
    }

    pub(crate) fn deliver_status_no_pointer(&mut self, id: WidgetId, status: StatusChange) {
        self.with_event_ctx(id, None, |w, cx| w.on_status(cx, &status));
    }

    /// The work of [`Ui::key_event`](crate::Ui::key_event).
    pub(crate) fn key_event(&mut self, event: KeyEvent) -> bool {
        self.update();
        let mut handled = match self.focused() {
            Some(f) => self.bubble(f, None, |w, cx| w.on_key(cx, &event)),
            None => false,
        };
        self.process_pending();
        if !handled && event.is_press() {
            let plain = !event.modifiers.ctrl && !event.modifiers.alt;
            handled = match event.key {
                Key::Tab => self.move_focus(event.modifiers.shift),
                Key::Enter | Key::Space if plain => self.activate_inner(),
                Key::Escape => self.close_topmost_inner(),
                Key::ArrowUp => self.navigate_inner(NavDirection::Up),
                Key::ArrowDown => self.navigate_inner(NavDirection::Down),
                Key::ArrowLeft => self.navigate_inner(NavDirection::Left),
                Key::ArrowRight => self.navigate_inner(NavDirection::Right),
                _ => false,
            };
        }
        self.finish_input();
        handled
    }

    /// The work of [`Ui::text_event`](crate::Ui::text_event).
    pub(crate) fn text_event(&mut self, text: &str) -> bool {
        self.update();
        let handled = match self.focused() {
            Some(f) => self.bubble(f, None, |w, cx| w.on_text(cx, text)),
            None => false,
        };
        self.finish_input();
        handled
    }

    /// The work of [`Ui::ime_event`](crate::Ui::ime_event).
    pub(crate) fn ime_event(&mut self, event: &crate::input::ImeEvent) -> bool {
        self.update();
        let handled = match self.focused() {
            Some(f) => self.bubble(f, None, |w, cx| w.on_ime(cx, event)),
            None => false,
        };
        self.finish_input();
        handled
    }

    /// The work of [`Ui::ime_cursor_area`](crate::Ui::ime_cursor_area).
    pub(crate) fn ime_cursor_area(&self) -> Option<crate::geom::Rect> {
        let f = self.focused()?;
        // Not before an update placed it: a rect of zero would be a guess.
        let rect = self.rect(f)?;
        self.tree.widget(f)?.ime_cursor_area(rect)
    }

    /// The work of [`Ui::focus_next`](crate::Ui::focus_next).
    pub(crate) fn focus_next(&mut self) -> bool {
        self.update();
        let r = self.move_focus(false);
        self.finish_input();
        r
    }

    /// The work of [`Ui::focus_previous`](crate::Ui::focus_previous).
    pub(crate) fn focus_previous(&mut self) -> bool {
        self.update();
        let r = self.move_focus(true);
        self.finish_input();
        r
    }

    fn move_focus(&mut self, backwards: bool) -> bool {
        let next = focus::next_in_order(&self.tree, &self.geo.items, self.focused(), backwards);
        match next {
            Some(n) => {
                self.set_focus_internal(Some(n));
                true
            }
            None => false,
        }
    }

    /// The work of [`Ui::navigate`](crate::Ui::navigate).
    pub(crate) fn navigate(&mut self, direction: NavDirection) -> bool {
        self.update();
        let r = self.navigate_inner(direction);
        self.finish_input();
        r
    }

    fn navigate_inner(&mut self, direction: NavDirection) -> bool {
        let cur = self.focused();
        match focus::navigate(&self.tree, &self.geo.items, cur, direction) {
            Some(n) if Some(n) != cur => {
                self.set_focus_internal(Some(n));
                true
            }
            _ => false,
        }
    }

    /// The work of [`Ui::activate_focused`](crate::Ui::activate_focused).
    pub(crate) fn activate_focused(&mut self) -> bool {
        self.update();
        let r = self.activate_inner();
        self.finish_input();
        r
    }

    fn activate_inner(&mut self) -> bool {
        let Some(f) = self.focused() else {
            return false;
        };
        if !self.chain_usable(f) {
            return false;
        }
        self.with_event_ctx(f, None, |w, cx| w.on_activate(cx))
            .unwrap_or(false)
    }

    /// The work of [`Ui::cancel`](crate::Ui::cancel).
    pub(crate) fn cancel(&mut self) -> bool {
        self.close_topmost_popup()
    }

    /// Runs a handler on one widget with an event context; returns whether it
    /// set `handled`, or `None` if the widget is gone or busy.
    pub(crate) fn with_event_ctx(
        &mut self,
        id: WidgetId,
        pointer: Option<PointerId>,
        f: impl FnOnce(&mut dyn Widget, &mut EventCtx<'_>),
    ) -> Option<bool> {
        if self.tree.removal_queued(id) {
            return None;
        }
        let mut w = self.tree.take_widget(id)?;
        let handled = {
            let mut cx = EventCtx {
                tree: &mut self.tree,
                state: &mut self.st,
                text: &self.text,
                id,
                pointer,
                handled: false,
            };
            f(&mut *w, &mut cx);
            cx.handled
        };
        self.tree.put_widget(id, w);
        Some(handled)
    }

    /// The work of [`Ui::set_focus`](crate::Ui::set_focus).
    pub(crate) fn set_focus(&mut self, id: Option<WidgetId>) -> Result<(), TreeError> {
        if let Some(id) = id {
            if !self.tree.contains(id) {
                return Err(TreeError::StaleId(id));
            }
            if !self.can_focus(id) {
                return Err(TreeError::NotFocusable(id));
            }
        }
        self.set_focus_internal(id);
        self.process_pending();
        Ok(())
    }

    /// The work of [`Ui::accessibility_action`](crate::Ui::accessibility_action).
    pub(crate) fn accessibility_action(&mut self, request: accesskit::ActionRequest) -> bool {
        if request.target_tree != self.a11y.tree_id {
            return false;
        }
        let Some(id) =
            crate::a11y::widget_id(request.target_node).filter(|i| self.tree.contains(*i))
        else {
            return false;
        };
        let Some(action) = AccessAction::from_request(&request) else {
            return false;
        };
        self.update();
        if !self.chain_usable(id) {
            return false;
        }
        let handled = match action {
            AccessAction::ScrollIntoView { .. } => self.scroll_into_view(id),
            action => self
                .with_event_ctx(id, None, |w, cx| w.on_access_action(cx, &action))
                .unwrap_or(false),
        };
        self.finish_input();
        handled
    }

    /// Offers `ScrollIntoView` with the target's current rect to the target,
    /// then to every ancestor, re-running the geometry between steps so each
    /// sees where the previous scroll left the target.
    fn scroll_into_view(&mut self, target: WidgetId) -> bool {
        let mut handled = false;
        let mut cur = Some(target);
        while let Some(c) = cur {
            self.update();
            let Some(rect) = self.rect(target) else { break };
            let action = AccessAction::ScrollIntoView { rect };
            handled |= self
                .with_event_ctx(c, None, |w, cx| w.on_access_action(cx, &action))
                .unwrap_or(false);
            self.process_pending();
            cur = self.tree.parent(c);
        }
        handled
    }
}

/// Which widgets a bubbling event visits, from its target up.
#[derive(Clone, Copy, Debug)]
struct Route {
    /// Stop before this ancestor.
    until: Option<WidgetId>,
    /// Visit hidden and disabled widgets too (only `Cancel` does).
    unusable_too: bool,
}

impl Route {
    /// Every event but `Cancel`: up to the root, skipping hidden and
    /// disabled widgets.
    const USABLE: Self = Self {
        until: None,
        unusable_too: false,
    };
}

/// Under a capture, only the capturer can be hovered (and only while the
/// pointer is over it).
fn hover_for(capture: Option<WidgetId>, raw: Option<WidgetId>) -> Option<WidgetId> {
    match capture {
        Some(c) => raw.filter(|r| *r == c),
        None => raw,
    }
}
