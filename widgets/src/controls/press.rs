//! The press-and-release gesture of click-like controls (Button, Checkbox,
//! Toggle): the primary button goes down on the control and comes up inside
//! it, from the same pointer. A release elsewhere, another pointer's release
//! or a cancel ends the press without activating. While one pointer holds
//! the control, another's press is ignored (the first hand keeps it).
//!
//! Deliberately not the core's `Click` (which also requires the pointer not
//! to travel past its drag threshold): jittery XR lasers drift while the
//! trigger is held, and a release still on the control should count.

use diegetic::{EventCtx, PointerButton, PointerEvent, PointerEventKind, PointerId};

/// Which pointer, if any, is pressing the control.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct Press(Option<PointerId>);

impl Press {
    /// Forgets a press in progress (the control was disabled).
    pub(crate) fn clear(&mut self) {
        self.0 = None;
    }

    /// Feeds one pointer event; `inside` says whether the event's point is
    /// on the control. Returns `true` when the event is the pressing
    /// pointer's release on the control: the caller activates it then. Marks
    /// the events it consumes handled and repaints when a press ends.
    pub(crate) fn on_pointer(
        &mut self,
        cx: &mut EventCtx<'_>,
        event: &PointerEvent,
        inside: bool,
    ) -> bool {
        match event.kind {
            // One pointer at a time, as on a Slider: while a hand holds the
            // control (its press still captured here), another hand's press
            // is consumed and its capture given back.
            PointerEventKind::Down(PointerButton::Primary)
                if self
                    .0
                    .is_some_and(|p| p != event.pointer && cx.has_capture_of(p)) =>
            {
                cx.release_pointer();
                cx.set_handled();
                false
            }
            PointerEventKind::Down(PointerButton::Primary) => {
                self.0 = Some(event.pointer);
                cx.set_handled();
                false
            }
            PointerEventKind::Up(PointerButton::Primary) if self.0 == Some(event.pointer) => {
                self.0 = None;
                cx.request_paint();
                cx.set_handled();
                inside
            }
            PointerEventKind::Cancel if self.0 == Some(event.pointer) => {
                self.0 = None;
                cx.request_paint();
                false
            }
            _ => false,
        }
    }
}
