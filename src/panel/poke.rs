//! Touch input: a fingertip poking the panel's surface.
//!
//! Each sample projects the fingertip onto the surface
//! ([`SurfaceRaycaster::project`](crate::SurfaceRaycaster::project)) and
//! reads its signed distance (positive in front). A small state machine per
//! pointer turns that into the same pointer events a ray gives — hover,
//! press, drag, release — so capture, dwell and every widget work unchanged:
//!
//! ```text
//!            d > hover           hover ≥ d > touch        d ≤ touch (or behind)
//! Away ──────────────────── Hover ──────────────────► Pressed ──┐ drag at the
//!   ▲  (Leave)                 ▲   armed: came from the front   │ surface point
//!   │                          └──── d > release (Up) ◄─────────┘
//!   └── a fingertip that appears behind, or inside, without passing
//!       through Hover is not armed: it never presses
//! ```
//!
//! The release distance exceeds the touch distance (hysteresis), so a
//! finger jittering at the threshold clicks once.

use super::Panel;
use super::pointer::{PointerOutcome, Sample};
use crate::input::{PointerButton, PointerId, PointerInput};
use crate::surface::SurfaceHit;
use crate::surface::placement;
use glam::Vec3;

/// Distances (world units) that shape a poke. The defaults suit a VR hand
/// in metres: hover from 5 cm, touch at 5 mm, release past 1.5 cm, and a
/// fingertip more than 10 cm behind the surface counts as gone.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PokeOptions {
    /// In front of the surface within this distance, the fingertip hovers.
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
    /// The options with every distance finite and non-negative and
    /// `touch ≤ release ≤ hover` (NaN counts as 0; a release nearer than
    /// the touch is raised to it, a hover nearer than the release too).
    fn sanitized(self) -> Self {
        let clean = |x: f32| if x >= 0.0 && x.is_finite() { x } else { 0.0 };
        let touch = clean(self.touch_distance);
        let release = clean(self.release_distance).max(touch);
        Self {
            hover_distance: clean(self.hover_distance).max(release),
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

/// What one poke sample did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PokeOutcome {
    /// The phase after the sample.
    pub phase: PokePhase,
    /// Signed distance of the fingertip from the surface (world units,
    /// positive in front), when the surface point was found within reach.
    pub distance: Option<f32>,
    /// The last pointer event's outcome (texel, hit, handled, hovered); its
    /// hit is the surface point — never one behind the surface.
    pub pointer: PointerOutcome,
}

/// Per-pointer poke memory.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct PokeState {
    /// The last sample hovered in front: a touch now is a press.
    armed: bool,
    pressed: bool,
}

impl Panel {
    /// Feeds one fingertip sample (world-space position) for `pointer`.
    ///
    /// - In front within [`PokeOptions::hover_distance`]: hover at the
    ///   nearest surface point.
    /// - Touching ([`touch_distance`](PokeOptions::touch_distance)) or
    ///   through the surface, having come from the front: press
    ///   ([`PointerButton::Primary`]), then drag at the surface point while
    ///   it stays pressed — a fingertip that went through the panel still
    ///   reports the surface point, not one behind it.
    /// - Withdrawn past [`release_distance`](PokeOptions::release_distance)
    ///   (or deeper than [`max_depth`](PokeOptions::max_depth) behind):
    ///   release, which clicks the widget still under the finger.
    /// - Appearing behind the surface, or inside the touch distance without
    ///   hovering first, never presses.
    ///
    /// Several fingers are independent [`PointerId`]s; capture, dwell and
    /// drag past the edge work as for rays. A surface without
    /// [`project`](crate::SurfaceRaycaster::project) never sees a poke. A
    /// non-finite fingertip is a miss (a press is released at its last
    /// point). Never panics.
    pub fn pointer_poke(&mut self, pointer: PointerId, fingertip: Vec3) -> PokeOutcome {
        let opts = self.poke_options(pointer);
        let state = self.track_mut(pointer).poke;
        let reach = opts.hover_distance.max(opts.max_depth);
        let found = if fingertip.is_finite() {
            placement::project_placed(&*self.surface, self.placement.as_ref(), fingertip, reach)
        } else {
            None
        };
        let signed = found.map(|h| {
            if h.front_face {
                h.distance
            } else {
                -h.distance
            }
        });
        let (next, events) = step(state, signed, &opts);
        self.track_mut(pointer).poke = next;
        let mut last = None;
        for input in events.iter().flatten() {
            last = Some(self.poke_event(pointer, *input, found.as_ref()));
        }
        let pointer_outcome = match last {
            Some(o) => o,
            None => self.poke_event(pointer, PointerInput::Leave, None),
        };
        let phase = if next.pressed {
            PokePhase::Pressed
        } else if next.armed {
            PokePhase::Hover
        } else {
            PokePhase::Away
        };
        PokeOutcome {
            phase,
            distance: signed,
            pointer: pointer_outcome,
        }
    }

    /// Sets a pointer's poke distances (see [`PokeOptions`]); they are
    /// sanitised so `touch ≤ release ≤ hover`.
    pub fn set_poke_options(&mut self, pointer: PointerId, options: PokeOptions) {
        self.track_mut(pointer).poke_options = Some(options.sanitized());
    }

    /// A pointer's poke distances (the defaults until set).
    pub fn poke_options(&self, pointer: PointerId) -> PokeOptions {
        self.track(pointer)
            .and_then(|t| t.poke_options)
            .unwrap_or_default()
    }

    /// One pointer event at the poke's surface point (or, without one, at
    /// the last position: a release must still end the press).
    fn poke_event(
        &mut self,
        pointer: PointerId,
        input: PointerInput,
        hit: Option<&SurfaceHit>,
    ) -> PointerOutcome {
        match (input, hit) {
            (PointerInput::Leave | PointerInput::Cancel, _) => {
                self.feed(pointer, input, Sample::None)
            }
            (_, Some(h)) => self.feed(pointer, input, Sample::Hit(*h)),
            (_, None) => self.feed(pointer, input, Sample::Uv(self.last_poke_uv(pointer))),
        }
    }

    /// The last surface UV this pointer was at (NaN when none: a UV
    /// sample there misses, and a held press goes to its last texel).
    fn last_poke_uv(&self, pointer: PointerId) -> glam::Vec2 {
        self.track(pointer)
            .and_then(|t| t.last_surface_uv())
            .unwrap_or(glam::Vec2::NAN)
    }
}

/// The poke state machine: the state after a sample with signed distance
/// `d` (`None`: nothing within reach), and the pointer events to send.
fn step(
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
