//! The fingertip's state machine: from a signed distance to the surface per
//! sample to the pointer events a ray would have given (see the `poke`
//! module for how a panel feeds it). Knows nothing of panels or surfaces.

use crate::input::{PointerButton, PointerInput};

/// Distances (world units) that shape a poke. The defaults suit a VR hand
/// in metres: hover from 5 cm, touch at 5 mm, release past 1.5 cm, and a
/// fingertip more than 10 cm behind the surface counts as gone.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PokeOptions {
    /// In front of the surface within this distance, the fingertip hovers
    /// (`f32::INFINITY`: at any distance the surface is found).
    pub hover_distance: f32,
    /// Within this distance of the surface (in front), or through it, the
    /// fingertip presses — the finger's radius.
    pub touch_distance: f32,
    /// A press ends when the fingertip withdraws farther than this in
    /// front; more than `touch_distance`, so jitter does not click twice.
    pub release_distance: f32,
    /// A pressed fingertip deeper than this behind the surface is released
    /// (the hand went through the wall).
    pub max_depth: f32,
}

impl Default for PokeOptions {
    fn default() -> Self {
        Self {
            hover_distance: 0.05,
            touch_distance: 0.005,
            release_distance: 0.015,
            max_depth: 0.1,
        }
    }
}

impl PokeOptions {
    /// The options with every distance non-negative, finite except an
    /// infinite hover distance (a fingertip that hovers at any distance), and
    /// `touch ≤ release ≤ hover` (NaN counts as 0; a release nearer than
    /// the touch is raised to it, a hover nearer than the release too).
    pub(super) fn sanitized(self) -> Self {
        let clean = |x: f32| if x >= 0.0 && x.is_finite() { x } else { 0.0 };
        let touch = clean(self.touch_distance);
        let release = clean(self.release_distance).max(touch);
        let hover = if self.hover_distance == f32::INFINITY {
            f32::INFINITY
        } else {
            clean(self.hover_distance)
        };
        Self {
            hover_distance: hover.max(release),
            touch_distance: touch,
            release_distance: release,
            max_depth: clean(self.max_depth),
        }
    }
}

/// Where a poking fingertip is, after a sample.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PokePhase {
    /// Beyond the hover distance, or behind the surface without a press.
    Away,
    /// In front, within the hover distance: the widget under it is hovered.
    Hover,
    /// Touching (or through the surface after touching from the front): the
    /// press is held and moves drag along the surface.
    Pressed,
}

/// Per-pointer poke memory.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct PokeState {
    /// The last sample hovered in front: a touch now is a press.
    armed: bool,
    pressed: bool,
}

impl PokeState {
    /// The phase this state reports.
    pub(super) fn phase(self) -> PokePhase {
        if self.pressed {
            PokePhase::Pressed
        } else if self.armed {
            PokePhase::Hover
        } else {
            PokePhase::Away
        }
    }
}

/// The poke state machine: the state after a sample with signed distance
/// `d` (`None`: nothing within reach), and the pointer events to send.
pub(super) fn step(
    state: PokeState,
    d: Option<f32>,
    o: &PokeOptions,
) -> (PokeState, [Option<PointerInput>; 2]) {
    let down = PointerInput::Down(PointerButton::Primary);
    let up = PointerInput::Up(PointerButton::Primary);
    let away = PokeState {
        armed: false,
        pressed: false,
    };
    match d {
        None if state.pressed => (away, [Some(up), Some(PointerInput::Leave)]),
        None => (away, [Some(PointerInput::Leave), None]),
        Some(d) if state.pressed => {
            if d > o.release_distance {
                let hover = d <= o.hover_distance;
                let next = PokeState {
                    armed: hover,
                    pressed: false,
                };
                let after = if hover {
                    PointerInput::Move
                } else {
                    PointerInput::Leave
                };
                (next, [Some(up), Some(after)])
            } else if -d > o.max_depth {
                (away, [Some(up), Some(PointerInput::Leave)])
            } else {
                (state, [Some(PointerInput::Move), None])
            }
        }
        Some(d) if d > o.hover_distance => (away, [Some(PointerInput::Leave), None]),
        Some(d) if d > o.touch_distance => (
            PokeState {
                armed: true,
                pressed: false,
            },
            [Some(PointerInput::Move), None],
        ),
        Some(_) if state.armed => (
            PokeState {
                armed: true,
                pressed: true,
            },
            [Some(PointerInput::Move), Some(down)],
        ),
        // Touching or behind without having hovered in front: not a press.
        Some(_) => (away, [Some(PointerInput::Leave), None]),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(ds: &[Option<f32>]) -> Vec<PointerInput> {
        let o = PokeOptions::default();
        let mut s = PokeState::default();
        let mut out = Vec::new();
        for &d in ds {
            let (n, ev) = step(s, d, &o);
            s = n;
            out.extend(ev.iter().flatten().copied());
        }
        out
    }

    fn presses(ev: &[PointerInput]) -> usize {
        ev.iter()
            .filter(|e| matches!(e, PointerInput::Down(_)))
            .count()
    }

    #[test]
    fn approach_touch_withdraw_presses_once() {
        let ev = run(&[
            Some(0.2),
            Some(0.04),
            Some(0.01),
            Some(0.003),
            Some(-0.01),
            Some(0.03),
        ]);
        assert_eq!(presses(&ev), 1);
        assert!(ev.contains(&PointerInput::Up(PointerButton::Primary)));
    }

    #[test]
    fn jitter_at_the_touch_threshold_presses_once() {
        let mut ds = vec![Some(0.03)];
        for k in 0..40 {
            ds.push(Some(if k % 2 == 0 { 0.004 } else { 0.007 }));
        }
        let ev = run(&ds);
        assert_eq!(presses(&ev), 1);
        assert!(!ev.contains(&PointerInput::Up(PointerButton::Primary)));
    }

    #[test]
    fn from_behind_never_presses() {
        let ev = run(&[Some(-0.05), Some(-0.01), Some(0.002), Some(0.01)]);
        assert_eq!(presses(&ev), 0);
    }
}
