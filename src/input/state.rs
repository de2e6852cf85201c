//! The input state of a `Ui` that event contexts can reach besides the tree:
//! pointers, focus, open popups, queued actions and the requests handlers
//! made (applied by the mutate pass, `passes::mutate`).

use std::collections::VecDeque;

use smallvec::SmallVec;

use super::pointer::PointerState;
use super::{ActionEvent, PointerId, Popup};
use crate::geom::Size;
use crate::tree::WidgetId;

/// Requests made from inside handlers, applied by the `Ui` once the handler
/// returned (so a handler never observes a half-applied change).
#[derive(Default)]
pub(crate) struct Pending {
    /// `Some(new_focus)` when a handler asked to change focus.
    pub focus: Option<Option<WidgetId>>,
    /// The last capture / release asked for during a pointer event.
    pub capture: Option<(PointerId, Option<WidgetId>)>,
    pub close_popups: SmallVec<[WidgetId; 2]>,
}

impl Pending {
    pub(crate) fn is_empty(&self) -> bool {
        self.focus.is_none() && self.close_popups.is_empty()
    }
}

pub(crate) struct UiState {
    pub canvas: Size,
    pub canvas_changed: bool,
    pub root: Option<WidgetId>,
    pub pointers: SmallVec<[PointerState; 4]>,
    pub focus: Option<WidgetId>,
    /// Bottom to top; popup `i` is on layer `i + 1`.
    pub popups: Vec<Popup>,
    pub actions: VecDeque<ActionEvent>,
    pub pending: Pending,
}

impl UiState {
    pub(crate) fn new(canvas: Size) -> Self {
        Self {
            canvas,
            canvas_changed: true,
            root: None,
            pointers: SmallVec::new(),
            focus: None,
            popups: Vec::new(),
            actions: VecDeque::new(),
            pending: Pending::default(),
        }
    }

    pub(crate) fn pointer(&self, id: PointerId) -> Option<&PointerState> {
        self.pointers.iter().find(|p| p.id == id)
    }

    pub(crate) fn pointer_mut(&mut self, id: PointerId) -> &mut PointerState {
        let i = match self.pointers.iter().position(|p| p.id == id) {
            Some(i) => i,
            None => {
                self.pointers.push(PointerState::new(id));
                self.pointers.len() - 1
            }
        };
        &mut self.pointers[i]
    }

    pub(crate) fn is_hovered(&self, id: WidgetId) -> bool {
        self.pointers.iter().any(|p| p.hovered == Some(id))
    }

    pub(crate) fn is_pressed(&self, id: WidgetId) -> bool {
        self.pointers
            .iter()
            .any(|p| p.press.is_some_and(|pr| pr.widget == id))
    }

    pub(crate) fn popup_index(&self, root: WidgetId) -> Option<usize> {
        self.popups.iter().position(|p| p.root == root)
    }
}
