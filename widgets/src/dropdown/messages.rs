//! What an open dropdown and its popup list tell each other. They share no
//! state: each owns its part (the dropdown the highlight and the choice, the
//! list its scroll view, each item whether it is drawn highlighted) and they
//! exchange these messages through `EventCtx::send_message`.
//!
//! Every message from the list names the list's popup root, so a message of a
//! list that has already closed is recognised and ignored.

use diegetic::WidgetId;

/// From the list's items to the dropdown.
#[derive(Clone, Copy, Debug)]
pub(crate) enum ToDropdown {
    /// Item `index` entered the tree with widget id `id`.
    ItemInserted {
        list: WidgetId,
        index: usize,
        id: WidgetId,
    },
    /// A pointer moved over item `index`: highlight it.
    Hovered { list: WidgetId, index: usize },
    /// The user chose item `index` (click or assistive click).
    Chosen { list: WidgetId, index: usize },
}

/// From the dropdown to its list's root.
#[derive(Clone, Copy, Debug)]
pub(crate) enum ToList {
    /// Scroll item `index` (widget `item`) into view unless it already is.
    Reveal {
        index: usize,
        item: Option<WidgetId>,
    },
}

/// From the dropdown to one item.
#[derive(Clone, Copy, Debug)]
pub(crate) enum ToItem {
    /// Draw the item highlighted or not.
    Highlighted(bool),
}
