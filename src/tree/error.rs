//! Errors of tree operations.

use std::fmt;

use super::WidgetId;

/// Why a tree operation was refused. The tree is unchanged when one is returned.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum TreeError {
    /// The id does not name a live widget (it was removed, or never existed).
    StaleId(WidgetId),
    /// The widget is not a child of the given parent.
    NotAChild {
        /// The expected parent.
        parent: WidgetId,
        /// The widget that is not its child.
        child: WidgetId,
    },
    /// The move would make a widget its own ancestor.
    WouldCycle(WidgetId),
    /// A child index beyond the parent's child count.
    IndexOutOfRange {
        /// The index asked for.
        index: usize,
        /// The number of children.
        len: usize,
    },
    /// The widget is currently running one of its own methods (its box is out of
    /// the tree), so it cannot be borrowed.
    Busy(WidgetId),
    /// The operation needs a focusable, visible, enabled widget.
    NotFocusable(WidgetId),
    /// Root widgets (the base root and popup roots) cannot be moved under a parent
    /// this way; remove and re-insert them instead.
    IsRoot(WidgetId),
    /// The arena has no slot left: all `u32::MAX` slots hold a widget or are
    /// retired (a slot whose generation counter ran out is never reused, so
    /// no id is issued twice). Practically unreachable; removing widgets
    /// frees slots.
    ArenaFull,
    /// An event handler may edit directly only its own subtree and the
    /// popups it opened (with their subtrees); edits of any other widget go
    /// through [`EventCtx::mutate_later`](crate::EventCtx::mutate_later).
    NotOwned(WidgetId),
}

impl fmt::Display for TreeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::StaleId(id) => write!(f, "widget id {id} is stale or unknown"),
            Self::NotAChild { parent, child } => {
                write!(f, "widget {child} is not a child of {parent}")
            }
            Self::WouldCycle(id) => write!(f, "moving {id} would make it its own ancestor"),
            Self::IndexOutOfRange { index, len } => {
                write!(f, "child index {index} out of range (len {len})")
            }
            Self::Busy(id) => write!(f, "widget {id} is running its own handler"),
            Self::NotFocusable(id) => write!(f, "widget {id} cannot take keyboard focus"),
            Self::IsRoot(id) => write!(f, "widget {id} is a root"),
            Self::ArenaFull => f.write_str("the widget arena has no slot left"),
            Self::NotOwned(id) => {
                write!(
                    f,
                    "widget {id} is outside the handler's own subtree and popups"
                )
            }
        }
    }
}

impl std::error::Error for TreeError {}
