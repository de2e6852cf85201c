//! Generational widget ids.

use std::fmt;

/// Identifies one widget in a [`Ui`](crate::Ui)'s tree.
///
/// An id is an arena slot index plus the slot's generation at insertion time.
/// Removing a widget bumps its slot's generation, so an old id never aliases a
/// widget inserted later into the same slot: every lookup with a stale id fails
/// (returns `None` or [`TreeError::StaleId`](crate::TreeError::StaleId)).
/// Generations do not wrap: a slot whose generation reached `u32::MAX` is
/// retired when that widget is removed, so no id is ever issued twice. At most
/// `u32::MAX` slots exist (index `u32::MAX` is never issued); when every one
/// holds a widget or is retired, inserting fails with
/// [`TreeError::ArenaFull`](crate::TreeError::ArenaFull).
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct WidgetId {
    index: u32,
    generation: u32,
}

impl WidgetId {
    pub(crate) const fn new(index: u32, generation: u32) -> Self {
        Self { index, generation }
    }

    /// The arena slot index (reused after removal).
    pub const fn index(self) -> u32 {
        self.index
    }

    /// The slot generation this id was issued for.
    pub const fn generation(self) -> u32 {
        self.generation
    }

    /// A unique 64-bit value for this id (generation in the high half), suitable
    /// as an `accesskit::NodeId` or a map key outside the crate.
    pub const fn to_raw(self) -> u64 {
        ((self.generation as u64) << 32) | self.index as u64
    }
}

impl fmt::Debug for WidgetId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "WidgetId({}v{})", self.index, self.generation)
    }
}

impl fmt::Display for WidgetId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "#{}v{}", self.index, self.generation)
    }
}
