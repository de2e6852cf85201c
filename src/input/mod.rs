//! Input: the event types that come in, per-pointer options and state, the
//! input state of a [`Ui`](crate::Ui) (hover, press, capture, focus, open
//! popups, the capture a handler asked for), popup options and placement, and the actions
//! that go out. Routing events to widgets is the event pass, hit testing the
//! hit index the compose pass builds (both in the crate's `passes`).

mod action;
mod event;
pub(crate) mod pointer;
pub(crate) mod popup;
pub(crate) mod state;

pub use action::{Action, ActionEvent, CustomAction};
pub use event::{
    ImeEvent, Key, KeyEvent, KeyState, MULTI_CLICK_SECONDS, Modifiers, NavDirection, PointerButton,
    PointerEvent, PointerEventKind, PointerId, PointerInput, StatusChange,
};
pub use pointer::PointerOptions;
pub(crate) use popup::Popup;
pub use popup::{PopupClose, PopupInfo, PopupOptions, place_popup};
