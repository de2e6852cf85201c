//! Input events: what the host feeds in, and what widgets receive.

use glam::Vec2;

/// One pointing device. Every pointer has its own hover, press and capture, so
/// two hands can drag two widgets at once.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct PointerId(pub u32);

impl PointerId {
    /// The desktop mouse.
    pub const MOUSE: Self = Self(0);
    /// The left XR controller / hand ray.
    pub const LEFT_HAND: Self = Self(1);
    /// The right XR controller / hand ray.
    pub const RIGHT_HAND: Self = Self(2);
    /// A gaze ray.
    pub const GAZE: Self = Self(3);
}

/// A pointer button (or trigger / pinch for XR pointers).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PointerButton {
    /// Left mouse button, trigger, pinch.
    Primary,
    /// Right mouse button.
    Secondary,
    /// Middle mouse button.
    Middle,
    /// Any other button, by number.
    Other(u16),
}

/// What happened to a pointer, as fed to [`Ui::pointer_event`](crate::Ui::pointer_event).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PointerInput {
    /// The pointer moved to the given position.
    Move,
    /// A button went down at the given position.
    Down(PointerButton),
    /// A button went up at the given position.
    Up(PointerButton),
    /// Scroll by a delta in texels (positive y scrolls content up, i.e. moves
    /// the view down), at the given position.
    Scroll(Vec2),
    /// The pointer left the surface (the ray misses it). Clears hover, keeps a
    /// capture so a drag can continue when the ray comes back. Position ignored.
    Leave,
    /// The device was lost or the gesture aborted: the press and capture end
    /// without a click. Position ignored.
    Cancel,
}

/// What a widget is told about a pointer.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum PointerEventKind {
    /// The pointer moved (over the widget, or anywhere while it holds the capture).
    Move,
    /// A button went down over the widget.
    Down(PointerButton),
    /// A button went up (over the widget, or anywhere while it holds the capture).
    Up(PointerButton),
    /// Released over the widget that was pressed, without dragging past the
    /// pointer's drag threshold. Sent after the matching `Up`.
    Click(PointerButton),
    /// Scroll delta in texels; bubbles until a scrollable widget handles it.
    Scroll(Vec2),
    /// The press ended without a release: the host cancelled the pointer
    /// (device lost, gesture aborted), or the capture was taken away because
    /// the widget holding it became hidden or disabled. Sent to the widget
    /// that held the capture (even when hidden or disabled, unlike every
    /// other pointer event) and bubbling, so it can drop a press or drag of
    /// its own; no `Up` or `Click` follows for that press.
    Cancel,
}

/// A pointer event as delivered to [`Widget::on_pointer`](crate::Widget::on_pointer).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointerEvent {
    /// Which device.
    pub pointer: PointerId,
    /// What happened.
    pub kind: PointerEventKind,
    /// Pointer position in canvas texels. May lie outside the canvas (negative
    /// or beyond its size) while the pointer is captured.
    pub position: Vec2,
    /// The same position relative to the receiving widget's top-left corner, texels.
    pub local: Vec2,
    /// Presses in the current quick series of this pointer: 1 for a single
    /// press, 2 for a double-click, 3 for a triple-click, … — set on `Down`
    /// and kept for the events until the next press. Presses count as one
    /// series when each comes within [`MULTI_CLICK_SECONDS`] of UI time
    /// ([`Ui::advance`](crate::Ui::advance)) and the pointer's drag
    /// threshold of the last, with the same button; a press before the
    /// first advance counts as at time 0 (so the first double-click of a
    /// session counts), and a host that never advances time gets 1 for
    /// every press.
    pub clicks: u32,
}

/// Longest pause between the presses of a double- or triple-click, seconds
/// of UI time.
pub const MULTI_CLICK_SECONDS: f64 = 0.5;

/// Modifier keys held during a key event.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Modifiers {
    /// Shift.
    pub shift: bool,
    /// Control (or Command on macOS, at the host's choice).
    pub ctrl: bool,
    /// Alt / Option.
    pub alt: bool,
}

impl Modifiers {
    /// No modifier.
    pub const NONE: Self = Self {
        shift: false,
        ctrl: false,
        alt: false,
    };
    /// Shift alone.
    pub const SHIFT: Self = Self {
        shift: true,
        ctrl: false,
        alt: false,
    };
    /// Control alone.
    pub const CTRL: Self = Self {
        shift: false,
        ctrl: true,
        alt: false,
    };
}

/// A logical key.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Key {
    /// Enter / Return.
    Enter,
    /// Space bar (text still arrives separately through text events).
    Space,
    /// Escape.
    Escape,
    /// Tab.
    Tab,
    /// Up arrow.
    ArrowUp,
    /// Down arrow.
    ArrowDown,
    /// Left arrow.
    ArrowLeft,
    /// Right arrow.
    ArrowRight,
    /// Home.
    Home,
    /// End.
    End,
    /// Backspace.
    Backspace,
    /// Delete (forward).
    Delete,
    /// Page up.
    PageUp,
    /// Page down.
    PageDown,
    /// A character key, for shortcuts such as Ctrl+A. Typed text arrives via
    /// [`Ui::text_event`](crate::Ui::text_event), not through this.
    Character(char),
}

/// Whether a key went down or up.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum KeyState {
    /// Pressed (or auto-repeated).
    Pressed,
    /// Released.
    Released,
}

/// A keyboard (or gamepad-mapped) key event, sent to the focused widget and
/// bubbling to its ancestors.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct KeyEvent {
    /// The key.
    pub key: Key,
    /// Down or up.
    pub state: KeyState,
    /// Modifiers held.
    pub modifiers: Modifiers,
    /// An auto-repeat of a held key.
    pub repeat: bool,
}

impl KeyEvent {
    /// A key press without modifiers.
    pub fn press(key: Key) -> Self {
        Self {
            key,
            state: KeyState::Pressed,
            modifiers: Modifiers::NONE,
            repeat: false,
        }
    }

    /// A key release without modifiers.
    pub fn release(key: Key) -> Self {
        Self {
            state: KeyState::Released,
            ..Self::press(key)
        }
    }

    /// The same event with `modifiers` held.
    pub fn with_modifiers(self, modifiers: Modifiers) -> Self {
        Self { modifiers, ..self }
    }

    /// True for a press (including repeats).
    pub fn is_press(&self) -> bool {
        self.state == KeyState::Pressed
    }
}

/// A direction for gamepad / d-pad / arrow-key focus navigation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum NavDirection {
    /// Towards smaller y.
    Up,
    /// Towards larger y.
    Down,
    /// Towards smaller x.
    Left,
    /// Towards larger x.
    Right,
}

impl NavDirection {
    /// Unit vector in texture space (y down).
    pub fn vector(self) -> Vec2 {
        match self {
            Self::Up => Vec2::new(0.0, -1.0),
            Self::Down => Vec2::new(0.0, 1.0),
            Self::Left => Vec2::new(-1.0, 0.0),
            Self::Right => Vec2::new(1.0, 0.0),
        }
    }
}

/// A change of a widget's interaction status, sent to
/// [`Widget::on_status`](crate::Widget::on_status). Paint is requested
/// automatically for hover, press and focus changes.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum StatusChange {
    /// A pointer started (`true`) or stopped (`false`) hovering the widget.
    Hovered {
        /// Which pointer.
        pointer: PointerId,
        /// Hovering now.
        hovered: bool,
    },
    /// The widget gained (`true`) or lost (`false`) keyboard focus.
    Focused(bool),
    /// A popup this widget opened was closed (by an outside press, Escape, the
    /// app or the widget itself); the value is the popup's root id.
    PopupClosed(crate::tree::WidgetId),
    /// A descendant of this widget (the value) gained keyboard focus. Sent to
    /// every ancestor of the newly focused widget, nearest first, after the
    /// widget's own `Focused(true)`; scroll views use it to keep the focused
    /// child visible.
    DescendantFocused(crate::tree::WidgetId),
}

/// Input-method (IME) composition, as a host receives it from the platform
/// (winit's `WindowEvent::Ime`), for the focused widget. Players typing
/// Japanese, Chinese or Korean compose text in several steps before it is
/// committed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ImeEvent {
    /// The text being composed (not yet part of the field), and the cursor
    /// inside it as a byte range (`None`: no cursor shown). An empty text
    /// ends the composition without inserting anything (cancel).
    Preedit {
        /// The composition, shown at the caret.
        text: String,
        /// Cursor / selection inside `text`, byte offsets.
        cursor: Option<(usize, usize)>,
    },
    /// Text to insert (the composition's result); ends the composition.
    Commit(String),
    /// The input method was turned off: a composition in progress is dropped.
    Disabled,
}
