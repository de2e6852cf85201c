//! The input entry points of a [`Ui`]: each runs the event pass
//! (`passes::event`), then the mutate pass and an update, so geometry is
//! current when it returns.

use glam::Vec2;

use super::Ui;
use crate::input::{KeyEvent, NavDirection, PointerId, PointerInput};

impl Ui {
    /// Feeds one pointer event, `position` in canvas texels (may be outside the
    /// canvas, e.g. negative, for a captured drag; ignored for `Leave` and
    /// `Cancel`). Returns whether a widget handled it (or a popup consumed it).
    ///
    /// Routing: a captured pointer goes to its capturer; otherwise to the hit
    /// target (see [`Ui::hit_test_with_radius`], with the pointer's search
    /// radius), bubbling to ancestors until handled. `Down` presses and
    /// implicitly captures the target and focuses its nearest focusable
    /// ancestor-or-self (a popup's owner counts as the parent of the popup's
    /// root; focus is cleared when there is none); `Up` over the
    /// pressed widget, within the drag threshold, also sends it a `Click`. A
    /// `Down` outside the topmost popup is consumed when that popup is
    /// [`PopupClose::OnOutsidePress`](crate::PopupClose::OnOutsidePress) (which also closes it) or
    /// [`PopupClose::Modal`](crate::PopupClose::Modal). A non-finite position is a no-op returning false.
    pub fn pointer_event(
        &mut self,
        pointer: PointerId,
        input: PointerInput,
        position: Vec2,
    ) -> bool {
        self.core.pointer_event(pointer, input, position)
    }

    /// Feeds a key event: to the focused widget, bubbling; if unhandled, the
    /// defaults run on presses: Tab / Shift+Tab move focus, Enter / Space
    /// activate the focused widget, Escape closes the topmost popup, arrows
    /// navigate focus. Returns whether anything handled it.
    pub fn key_event(&mut self, event: KeyEvent) -> bool {
        self.core.key_event(event)
    }

    /// Feeds typed text to the focused widget, bubbling. Returns whether a
    /// widget handled it (false when nothing is focused).
    pub fn text_event(&mut self, text: &str) -> bool {
        self.core.text_event(text)
    }

    /// Feeds an input-method composition step to the focused widget,
    /// bubbling (see [`ImeEvent`](crate::ImeEvent); map winit's
    /// `Ime::Preedit` / `Commit` / `Disabled` one to one). Returns whether a
    /// widget handled it (false when nothing is focused).
    pub fn ime_event(&mut self, event: &crate::input::ImeEvent) -> bool {
        self.core.ime_event(event)
    }

    /// Where the focused widget's text cursor is, canvas texels, as of the
    /// last update (`None` when nothing focused has one, or no update has
    /// placed it yet): where a host puts the IME's
    /// candidate window (winit's `Window::set_ime_cursor_area`, through
    /// [`Panel::texel_to_world`](crate::Panel::texel_to_world) and the
    /// camera for an in-world panel).
    pub fn ime_cursor_area(&self) -> Option<crate::geom::Rect> {
        self.core.ime_cursor_area()
    }

    /// Moves focus to the next focusable widget in order (Tab); wraps around.
    pub fn focus_next(&mut self) -> bool {
        self.core.focus_next()
    }

    /// Moves focus to the previous focusable widget in order (Shift+Tab).
    pub fn focus_previous(&mut self) -> bool {
        self.core.focus_previous()
    }

    /// Moves focus to the nearest focusable widget in `direction` (gamepad
    /// d-pad, arrow keys); see the focus navigation rules in `passes::focus`. With no focus, focuses
    /// the first focusable. Returns whether focus moved.
    pub fn navigate(&mut self, direction: NavDirection) -> bool {
        self.core.navigate(direction)
    }

    /// Runs the focused widget's [`Widget::on_activate`](crate::Widget::on_activate) (Enter / Space /
    /// gamepad confirm). Returns whether it handled it.
    pub fn activate_focused(&mut self) -> bool {
        self.core.activate_focused()
    }

    /// Gamepad "back" / Escape without a keyboard: closes the topmost popup.
    pub fn cancel(&mut self) -> bool {
        self.core.cancel()
    }
}
