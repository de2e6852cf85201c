//! Interactive and display controls: [`Label`], [`CurvedLabel`], [`Button`], [`Checkbox`],
//! [`Toggle`], [`Slider`], [`Image`] and [`ProgressBar`].
//!
//! Every control keeps its own `enabled` flag (set with the `enabled(bool)`
//! builder or `set_enabled`): a disabled control refuses pointer hits and
//! focus and ignores keys and activation, exactly like a widget disabled
//! through [`diegetic::WidgetMut::set_enabled`]. Both paint the disabled look.

mod button;
mod checkbox;
mod curved_label;
mod image;
mod label;
mod press;
mod progress;
mod slider;
pub(crate) mod visual;

pub use button::Button;
pub use checkbox::{Checkbox, Toggle};
pub use curved_label::CurvedLabel;
pub use image::{Image, ImageFit};
pub use label::Label;
pub use progress::{INDETERMINATE_PERIOD, ProgressBar, ProgressCaption};
pub use slider::{Orientation, Slider};
pub use visual::FADE_SECONDS;
