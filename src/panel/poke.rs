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
use super::touch::{PokeOptions, PokePhase, step};
use crate::input::{PointerId, PointerInput};
use crate::surface::SurfaceHit;
use crate::surface::placement;
use glam::Vec3;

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

impl Panel {
    /// Feeds one fingertip sample (world-space position) for `pointer`.
    ///
    /// - In front within [`PokeOptions::hover_distance`]: hover at the
    ///   nearest surface point.
    /// - Touching ([`touch_distance`](PokeOptions::touch_distance)) or
    ///   through the surface, having come from the front: press
    ///   ([`PointerButton::Primary`](crate::input::PointerButton::Primary)), then drag at the surface point while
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
        PokeOutcome {
            phase: next.phase(),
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
