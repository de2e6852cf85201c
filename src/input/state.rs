//! The input state of a `Ui` that event contexts can reach besides the tree:
//! pointers, focus, open popups, queued actions and the pointer capture a
//! handler asked for. Handlers' other requests wait in the tree's deferred
//! queue for the mutate pass (`passes::mutate`).

use std::collections::VecDeque;

use smallvec::SmallVec;

use super::pointer::PointerState;
use super::{ActionEvent, PointerId, Popup};
use crate::geom::Size;
use crate::tree::WidgetId;

/// The pointer capture asked for from inside a pointer handler, settled by
/// the event pass once the handler returned. Every other request (focus,
/// popup closes, messages, edits, removals) waits in the tree's deferred
/// queue for the mutate pass.
#[derive(Default)]
pub(crate) struct Pending {
    /// The last capture / release asked for during a pointer event.
    pub capture: Option<CaptureRequest>,
}

/// One `EventCtx::capture_pointer` / `release_pointer` call.
#[derive(Clone, Copy, Debug)]
pub(crate) struct CaptureRequest {
    pub pointer: PointerId,
    /// The new holder; `None` releases the capture.
    pub to: Option<WidgetId>,
    /// The widget whose handler asked: a holder that loses the capture
    /// hears `Cancel` unless it asked itself.
    pub by: WidgetId,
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
    /// Key and text input that widgets sent to the focused widget
    /// (`EventCtx::send_key` / `send_text`), fed in order after the input
    /// call that produced them, through the same path as the host's.
    pub injected: VecDeque<InjectedInput>,
    /// The injected queue is being drained (input fed from it does not
    /// drain it again).
    pub injecting: bool,
    /// UI time: the sum of `Ui::advance` steps, seconds; `None` until the
    /// host first advances (multi-click counting needs a clock; a press
    /// before the first advance counts as at 0).
    pub clock: Option<f64>,
}

/// One entry of [`UiState::injected`].
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum InjectedInput {
    Key(crate::input::KeyEvent),
    Text(String),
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
            injected: VecDeque::new(),
            injecting: false,
            clock: None,
        }
    }

    /// Queues a key event for the focused widget (`EventCtx::send_key`).
    pub(crate) fn inject_key(&mut self, event: crate::input::KeyEvent) {
        self.injected.push_back(InjectedInput::Key(event));
    }

    /// Queues typed text for the focused widget; empty text is dropped.
    pub(crate) fn inject_text(&mut self, text: &str) {
        if !text.is_empty() {
            self.injected
                .push_back(InjectedInput::Text(text.to_owned()));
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
