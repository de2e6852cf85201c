//! Standard widgets for [`diegetic`]: containers (`Column`, `Row`, `Stack`,
//! `Padding`, `Grid`) and controls. Every widget here is written against the
//! public `diegetic::Widget` API only, exactly as a third-party widget would be.

#![forbid(unsafe_code)]
// A library's `pub` should mean "part of the API": items only the crate uses
// say `pub(crate)`. Not workspace-wide: a test or example binary exports
// nothing, so there the lint would only ask for `pub(crate)` everywhere.
#![warn(unreachable_pub)]
// Casts that may truncate, lose the sign or wrap say why at the smallest
// scope (`#[expect]` with a reason) or go through a checked conversion: the
// widgets handle canvas, pointer and accessibility values a user controls.
#![warn(
    clippy::cast_possible_truncation,
    clippy::cast_sign_loss,
    clippy::cast_possible_wrap
)]

pub mod containers;
pub mod controls;

pub use containers::{
    Alignment, Column, CrossAxisAlignment, Frame, FramePointer, Grid, MainAxisAlignment, Overflow,
    Padding, Row, SizedBox, Stack, StackSizing,
};
pub use controls::{
    Button, Checkbox, CurvedLabel, Image, ImageFit, Label, Orientation, ProgressBar,
    ProgressCaption, Slider, Toggle,
};

pub mod theme;

pub use theme::Theme;

pub mod dropdown;
pub mod keyboard;
pub mod scroll_view;
pub mod text_input;

pub use dropdown::Dropdown;
pub use keyboard::{KeyboardPage, ShiftState, VirtualKeyboard};
pub use scroll_view::{ScrollAxes, ScrollView};
pub use text_input::{Clipboard, MemoryClipboard, TextEditor, TextInput};
