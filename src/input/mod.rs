//! Input: events in, hit testing with z-order, per-pointer hover / press /
//! capture, click synthesis, keyboard focus and navigation, popups, actions out.

mod action;
mod event;
pub(crate) mod pointer;
pub(crate) mod popup;
pub(crate) mod state;

pub use action::{Action, ActionEvent, CustomAction};
pub use event::{
    Key, KeyEvent, KeyState, Modifiers, NavDirection, PointerButton, PointerEvent,
    PointerEventKind, PointerId, PointerInput, StatusChange,
};
pub use pointer::PointerOptions;
pub(crate) use popup::Popup;
pub use popup::{PopupClose, PopupInfo, PopupOptions, place_popup};
