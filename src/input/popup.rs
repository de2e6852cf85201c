//! Popups: widget subtrees on layers above the base layer, placed inside the
//! canvas next to an anchor rect.
//!
//! This file holds what a popup is (its options, its record in the open
//! list, its placement rule) and the list operations any context may use;
//! the passes that close, place, prune and describe popups live in
//! `passes::popup`.

use crate::geom::{Rect, Size};
use crate::tree::WidgetId;

/// What a press outside the topmost popup does.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum PopupClose {
    /// Close the popup and consume the press, so the widget underneath is not
    /// pressed or clicked (menus, dropdown lists).
    #[default]
    OnOutsidePress,
    /// Do nothing: the press goes to whatever is under it (tooltips, toasts).
    Ignore,
    /// Keep the popup open and consume the press; nothing below the popup
    /// receives pointer input while it is open (dialogs).
    Modal,
}

/// How to open a popup.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PopupOptions {
    /// The rect the popup attaches to, canvas texels (usually the opener's rect).
    pub anchor: Rect,
    /// Reaction to outside presses.
    pub close: PopupClose,
    /// Make the popup at least as wide as the anchor (dropdown lists).
    pub match_anchor_width: bool,
}

impl PopupOptions {
    /// A popup below `anchor` that closes on an outside press.
    pub fn anchored(anchor: Rect) -> Self {
        Self {
            anchor,
            close: PopupClose::OnOutsidePress,
            match_anchor_width: false,
        }
    }

    /// The same options with another close behaviour.
    pub fn with_close(self, close: PopupClose) -> Self {
        Self { close, ..self }
    }

    /// The same options, at least as wide as the anchor.
    pub fn matching_anchor_width(self) -> Self {
        Self {
            match_anchor_width: true,
            ..self
        }
    }
}

/// A snapshot of one open popup.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PopupInfo {
    /// The root widget of the popup's content; also identifies the popup.
    pub root: WidgetId,
    /// The widget that opened it (`None` when the app opened it).
    pub owner: Option<WidgetId>,
    /// Its layer: 1 for the first open popup, increasing upward (0 is the base).
    pub layer: u16,
    /// Where it is placed, canvas texels (empty before the first update).
    pub rect: Rect,
    /// Reaction to outside presses.
    pub close: PopupClose,
}

#[derive(Clone, Debug)]
pub(crate) struct Popup {
    pub root: WidgetId,
    pub owner: Option<WidgetId>,
    pub options: PopupOptions,
    pub rect: Rect,
    /// Must be laid out / placed again (new, or canvas changed).
    pub dirty: bool,
    /// The owner's rect (canvas texels) as of the last compose that saw
    /// it: when the owner moves (its list scrolls, its parent relays it
    /// out), the anchor moves by as much, so the popup stays at its field.
    pub owner_rect: Option<Rect>,
}

/// The layer of the popup at `index` in the open list (bottom to top): the
/// base tree is layer 0, so popup `i` is on layer `i + 1`.
pub(crate) fn layer_of(index: usize) -> u16 {
    u16::try_from(index + 1).unwrap_or(u16::MAX)
}

/// Opens a popup: registers `root` (just inserted as a detached root) on a
/// new topmost layer, to be placed by the next layout pass (the caller marks
/// the geometry dirty).
pub(crate) fn open_popup(
    popups: &mut Vec<Popup>,
    owner: Option<WidgetId>,
    root: WidgetId,
    options: PopupOptions,
) -> WidgetId {
    popups.push(Popup {
        root,
        owner,
        options,
        rect: Rect::ZERO,
        dirty: true,
        owner_rect: None,
    });
    root
}

/// Root ids of the open popups `owner` opened, bottom to top.
pub(crate) fn owned_by(popups: &[Popup], owner: WidgetId) -> impl Iterator<Item = WidgetId> + '_ {
    popups
        .iter()
        .filter(move |p| p.owner == Some(owner))
        .map(|p| p.root)
}

/// Places a popup of natural size `content` next to `anchor` inside a canvas of
/// `canvas` texels.
///
/// Rules, in order: the size is limited to the canvas (so long content gets a
/// viewport the height of the canvas and scrolls); it goes below the anchor if
/// it fits there, else above it if it fits there, else it is shifted up until
/// its bottom is inside the canvas (overlapping the anchor). Horizontally it
/// starts at the anchor's left edge and shifts sideways to stay inside. A
/// non-finite anchor is treated as the canvas' top-left point.
pub fn place_popup(anchor: Rect, content: Size, canvas: Size) -> Rect {
    let cw = canvas.width.max(0.0);
    let ch = canvas.height.max(0.0);
    let fin = |v: f32| if v.is_finite() { v } else { 0.0 };
    let w = fin(content.width).max(0.0).min(cw);
    let h = fin(content.height).max(0.0).min(ch);
    let (amin, amax) = if anchor.min.is_finite() && anchor.max.is_finite() {
        (anchor.min, anchor.max)
    } else {
        (glam::Vec2::ZERO, glam::Vec2::ZERO)
    };
    let room_below = ch - amax.y;
    let room_above = amin.y;
    let y = if h <= room_below {
        amax.y.max(0.0)
    } else if h <= room_above {
        (amin.y - h).min(ch - h)
    } else {
        amax.y.min(ch - h).max(0.0)
    };
    let x = amin.x.min(cw - w).max(0.0);
    Rect::new(x, y, w, h)
}
