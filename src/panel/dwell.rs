//! Dwell clicks for gaze pointers: resting on an interactive widget for a set
//! time clicks it, once per dwell.
//!
//! "Interactive" means pointer-accepting: the widget the Ui reports as
//! [`hovered`](crate::Ui::hovered) (containers and labels are transparent to
//! the pointer and never hovered). Time comes from [`Panel::advance`].

use smallvec::SmallVec;

use super::Panel;
use crate::input::{PointerButton, PointerId, PointerInput};
use crate::tree::WidgetId;

/// Dwell-click settings for one pointer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DwellOptions {
    /// How long the pointer must rest on one widget before it is clicked,
    /// seconds. `0` clicks at the next [`Panel::advance`]; negative or
    /// non-finite values disable dwelling.
    pub duration: f32,
    /// The button the synthesized click uses.
    pub button: PointerButton,
}

impl DwellOptions {
    /// A primary-button dwell click after `seconds`.
    pub fn new(seconds: f32) -> Self {
        Self {
            duration: seconds,
            button: PointerButton::Primary,
        }
    }
}

/// Where a pointer's dwell stands, for drawing a progress ring.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DwellStatus {
    /// The widget being dwelt on.
    pub target: WidgetId,
    /// Progress towards the click, `0..=1` (`1` once it fired).
    pub progress: f32,
    /// The click for this dwell has fired; it will not fire again until the
    /// pointer moves to another widget (or leaves and comes back).
    pub fired: bool,
}

/// A dwell click that [`Panel::advance`] performed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DwellClick {
    /// The dwelling pointer.
    pub pointer: PointerId,
    /// The widget that was clicked.
    pub widget: WidgetId,
}

/// One pointer's dwell timer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct DwellState {
    options: DwellOptions,
    target: Option<WidgetId>,
    /// Seconds spent resting on `target`.
    elapsed: f32,
    fired: bool,
}

impl DwellState {
    fn new(options: DwellOptions) -> Self {
        Self {
            options,
            target: None,
            elapsed: 0.0,
            fired: false,
        }
    }

    /// Follows the hovered widget; a different one restarts the dwell.
    fn retarget(&mut self, hovered: Option<WidgetId>) {
        if hovered != self.target {
            self.target = hovered;
            self.elapsed = 0.0;
            self.fired = false;
        }
    }

    fn enabled(&self) -> bool {
        self.options.duration.is_finite() && self.options.duration >= 0.0
    }

    fn status(&self) -> Option<DwellStatus> {
        let target = self.target.filter(|_| self.enabled())?;
        let d = self.options.duration;
        let progress = if self.fired || d <= 0.0 {
            if self.fired { 1.0 } else { 0.0 }
        } else {
            (self.elapsed / d).clamp(0.0, 1.0)
        };
        Some(DwellStatus {
            target,
            progress,
            fired: self.fired,
        })
    }
}

impl Panel {
    /// Turns dwell clicking on (`Some`) or off (`None`) for `pointer` — meant
    /// for gaze pointers without buttons. Progress restarts.
    pub fn set_dwell(&mut self, pointer: PointerId, options: Option<DwellOptions>) {
        let hovered = self.ui.hovered(pointer);
        let t = self.track_mut(pointer);
        t.dwell = options.map(|o| {
            let mut s = DwellState::new(o);
            s.retarget(hovered);
            s
        });
    }

    /// The dwell settings of `pointer` (`None`: dwell off).
    pub fn dwell_options(&self, pointer: PointerId) -> Option<DwellOptions> {
        self.track(pointer).and_then(|t| t.dwell).map(|d| d.options)
    }

    /// Where `pointer`'s dwell stands: `None` when dwell is off or the pointer
    /// rests on nothing interactive.
    pub fn dwell_status(&self, pointer: PointerId) -> Option<DwellStatus> {
        self.track(pointer).and_then(|t| t.dwell)?.status()
    }

    /// Advances the panel's timers by `dt` seconds (the frame time; negative or
    /// non-finite values count as 0): first held scroll sticks scroll
    /// ([`set_scroll_stick`](Self::set_scroll_stick)), then the UI's animations
    /// ([`Ui::advance`](crate::Ui::advance), which caps one step at
    /// [`Ui::MAX_FRAME_TIME`](crate::Ui::MAX_FRAME_TIME)), then due dwell clicks: a `Down`
    /// then `Up` of the dwell button at the pointer's last position, on the
    /// widget it rests on. A pointer that is pressed or captured (a real
    /// button is held) does not dwell, and a real press on the widget counts
    /// as that dwell's click (no second click while resting on it). Returns
    /// the clicks performed.
    pub fn advance(&mut self, dt: f32) -> SmallVec<[DwellClick; 2]> {
        let dt = if dt.is_finite() && dt > 0.0 { dt } else { 0.0 };
        self.advance_scroll_sticks(dt.min(crate::ui::Ui::MAX_FRAME_TIME));
        self.ui.advance(dt);
        let mut due = SmallVec::<[(PointerId, WidgetId, PointerButton); 2]>::new();
        for i in 0..self.pointers.len() {
            let id = self.pointers[i].id;
            let hovered = self.ui.hovered(id);
            let engaged = self.engaged(id);
            let Some(d) = &mut self.pointers[i].dwell else {
                continue;
            };
            d.retarget(hovered);
            let Some(target) = d.target else { continue };
            if d.fired || engaged || !d.enabled() {
                continue;
            }
            d.elapsed += dt;
            if d.elapsed >= d.options.duration {
                d.fired = true;
                due.push((id, target, d.options.button));
            }
        }
        let mut clicks = SmallVec::new();
        for (pointer, widget, button) in due {
            let Some(pos) = self.ui.pointer_position(pointer) else {
                continue;
            };
            self.ui
                .pointer_event(pointer, PointerInput::Down(button), pos);
            self.ui
                .pointer_event(pointer, PointerInput::Up(button), pos);
            clicks.push(DwellClick { pointer, widget });
            // The click may have changed what is hovered (a popup opened):
            // that starts a new dwell, not a second click on this widget.
            self.sync_dwell(pointer);
        }
        clicks
    }

    /// Marks the current dwell of `pointer` as done without clicking.
    pub(crate) fn consume_dwell(&mut self, pointer: PointerId) {
        if let Some(t) = self.pointers.iter_mut().find(|p| p.id == pointer)
            && let Some(d) = &mut t.dwell
            && d.target.is_some()
        {
            d.fired = true;
        }
    }

    /// Re-targets `pointer`'s dwell after its hover may have changed.
    pub(crate) fn sync_dwell(&mut self, pointer: PointerId) {
        let hovered = self.ui.hovered(pointer);
        if let Some(t) = self.pointers.iter_mut().find(|p| p.id == pointer)
            && let Some(d) = &mut t.dwell
        {
            d.retarget(hovered);
        }
    }
}
