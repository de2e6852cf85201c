//! The retained widget tree: a generational arena of widgets, parent/child
//! links, per-widget flags, and handles through which all mutation goes.

mod arena;
mod error;
mod flags;
mod handle;
mod id;
pub(crate) mod node;

pub(crate) use arena::{Deferred, Tree};
pub use error::TreeError;
pub use flags::WidgetFlags;
pub use handle::WidgetMut;
pub use id::WidgetId;
pub use node::ChildIds;
