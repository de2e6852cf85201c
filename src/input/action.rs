//! Typed actions that widgets emit and the app drains (no callbacks).

use std::any::Any;
use std::fmt;
use std::sync::Arc;

use crate::tree::WidgetId;

/// Something a widget did that the app may care about.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Action {
    /// A button-like widget was activated (pointer click, Enter/Space, gamepad).
    Clicked,
    /// A two-state widget changed to the given state.
    Toggled(bool),
    /// An item was chosen from a list (dropdown, radio group), by index.
    Selected(usize),
    /// A continuous value changed (slider), in the widget's own units.
    ValueChanged(f32),
    /// Editable text changed; the new full text.
    TextChanged(String),
    /// Editable text was submitted (Enter); the full text.
    Submitted(String),
    /// Anything else, for custom widgets; downcast the payload.
    Custom(CustomAction),
}

/// A shared payload for [`Action::Custom`]. Equality is identity of the payload.
#[derive(Clone)]
pub struct CustomAction(Arc<dyn Any + Send + Sync>);

impl CustomAction {
    /// Wraps any value.
    pub fn new<T: Any + Send + Sync>(value: T) -> Self {
        Self(Arc::new(value))
    }

    /// The payload, if it is a `T`.
    pub fn downcast_ref<T: Any>(&self) -> Option<&T> {
        (*self.0).downcast_ref::<T>()
    }
}

impl fmt::Debug for CustomAction {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("CustomAction(..)")
    }
}

impl PartialEq for CustomAction {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

/// An action together with the widget that emitted it.
#[derive(Clone, Debug, PartialEq)]
pub struct ActionEvent {
    /// The emitting widget.
    pub widget: WidgetId,
    /// What it did.
    pub action: Action,
}
