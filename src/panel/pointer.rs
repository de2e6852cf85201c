//! Per-pointer ray state and the path of one pointer sample into the Ui:
//! hit → canvas texel, or — for a captured pointer whose ray left the
//! canvas — a texel extrapolated on the tangent plane of the last surface point.

use glam::Vec2;

use super::Panel;
use super::dwell::DwellState;
use super::landing::Landing;
use crate::input::{PointerId, PointerInput};
use crate::surface::frame;
use crate::surface::placement::Placement;
use crate::surface::{Ray, SurfaceHit, SurfacePoint};
use crate::tree::WidgetId;

/// How a pointer sample met the panel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Contact {
    /// The ray hit the surface where the canvas is shown; the input went to
    /// the Ui at [`PointerOutcome::texel`].
    Canvas,
    /// The pointer is captured (or pressed) and its ray left the visible
    /// canvas: the input went to a texel extrapolated past the edge (possibly
    /// outside the canvas), so the drag continues.
    PastEdge,
    /// The pointer is captured (or pressed) but no position could be derived
    /// (the ray runs parallel to, or away from, the last tangent plane; the
    /// canvas is zero-sized; the last hit had no usable `dpdu` / `dpdv` and
    /// the surface's `locate` does not answer around it, so no tangent frame
    /// can be derived). A `Move` was dropped; `Down` / `Up` / `Scroll`
    /// went to the last known position (a `Cancel` when there is none), so a
    /// press always ends.
    Held,
    /// The ray hit the surface outside the visible canvas (outside the
    /// canvas's UV rectangle, or on the CRT's black border) and the pointer is
    /// free: only its hover was left. The surface still occludes what is behind.
    OffCanvas,
    /// The ray missed the surface (or was invalid), or the input was `Leave` /
    /// `Cancel`; for a free pointer only its hover was left.
    Miss,
}

/// What one pointer sample did, for the host (cursor drawing, haptics, sound).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointerOutcome {
    /// How the sample met the panel.
    pub contact: Contact,
    /// The surface hit, world space (`None` on a miss, for UV samples, and
    /// for `Leave` / `Cancel`).
    pub hit: Option<SurfaceHit>,
    /// The canvas position the input was delivered at, texels (texture
    /// space; outside the canvas for [`Contact::PastEdge`]). `None` when no
    /// positional event was sent.
    pub texel: Option<Vec2>,
    /// Whether a widget handled the event (see [`crate::Ui::pointer_event`]).
    pub handled: bool,
    /// The widget the pointer hovers afterwards.
    pub hovered: Option<WidgetId>,
}

/// One sample, as the host gave it.
pub(crate) enum Sample<'a> {
    /// A ray and its cast result on this panel's surface.
    Ray(&'a Ray, Option<SurfaceHit>),
    /// A hit from the host's own physics.
    Hit(SurfaceHit),
    /// A surface UV.
    Uv(Vec2),
    /// No position (`Leave`, `Cancel`).
    None,
}

/// The panel's memory of one pointer.
#[derive(Clone, Debug)]
pub(crate) struct PointerTrack {
    pub id: PointerId,
    /// The last point where a ray met the surface (world space, with its
    /// tangent frame), for extrapolating captured drags past the edge.
    last_point: Option<SurfacePoint>,
    /// The last UV sample on the canvas, when the host fed UVs rather than
    /// hits; located lazily if a ray later needs a tangent plane.
    last_uv: Option<Vec2>,
    /// The last `(displayed texel, canvas texel)` pair where the canvas was
    /// visible. Past the edge, the canvas texel moves by the displayed
    /// texel's offset from this pair, so it continues smoothly from the last
    /// real position even through the effect's warp.
    anchor: Option<(Vec2, Vec2)>,
    pub dwell: Option<DwellState>,
    /// Touch input ([`Panel::pointer_poke`]).
    pub poke: super::touch::PokeState,
    pub poke_options: Option<super::touch::PokeOptions>,
    /// Thumbstick scrolling ([`Panel::set_scroll_stick`]).
    pub scroll_stick: super::scroll_stick::ScrollStick,
}

impl PointerTrack {
    pub(super) fn new(id: PointerId) -> Self {
        Self {
            id,
            last_point: None,
            last_uv: None,
            anchor: None,
            dwell: None,
            poke: super::touch::PokeState::default(),
            poke_options: None,
            scroll_stick: super::scroll_stick::ScrollStick::default(),
        }
    }

    /// Moves the remembered surface point with the panel (`delta`: old world
    /// → new world).
    pub(super) fn move_surface(&mut self, delta: &Placement) {
        if let Some(p) = &mut self.last_point {
            *p = delta.surface_point_to_world(*p);
        }
    }

    /// The UV of the last surface point or UV sample.
    pub(super) fn last_surface_uv(&self) -> Option<Vec2> {
        self.last_point.map(|p| p.uv).or(self.last_uv)
    }

    /// Drops everything that refers to the surface's geometry.
    pub(super) fn forget_surface(&mut self) {
        self.last_point = None;
        self.last_uv = None;
        self.anchor = None;
    }
}

impl Panel {
    /// The whole path of one sample; see [`Panel::pointer_ray`].
    pub(crate) fn feed(
        &mut self,
        pointer: PointerId,
        input: PointerInput,
        sample: Sample<'_>,
    ) -> PointerOutcome {
        if !super::is_positional(input) {
            return self.feed_positionless(pointer, input);
        }
        let (hit, landing) = match &sample {
            Sample::Ray(_, Some(h)) | Sample::Hit(h) => {
                let t = self.track_mut(pointer);
                t.last_point = Some(h.point());
                t.last_uv = None;
                (Some(*h), Some(self.land(h.uv)))
            }
            Sample::Uv(uv) => {
                let landing = self.land(*uv);
                // Only a UV on the canvas is surely on the surface (one past
                // the edge would not locate); keep the older point otherwise.
                if matches!(landing, Landing::Canvas { .. }) {
                    let t = self.track_mut(pointer);
                    t.last_point = None;
                    t.last_uv = Some(*uv);
                }
                (None, Some(landing))
            }
            Sample::Ray(_, None) | Sample::None => (None, None),
        };

        let off_displayed = match landing {
            Some(Landing::Canvas { displayed, texel }) => {
                self.track_mut(pointer).anchor = Some((displayed, texel));
                let handled = self.ui.pointer_event(pointer, input, texel);
                return self.outcome(pointer, input, Contact::Canvas, hit, Some(texel), handled);
            }
            Some(Landing::Off { displayed }) => displayed,
            None => None,
        };

        if !self.engaged(pointer) {
            let handled = self.leave_hover(pointer);
            let contact = if landing.is_some() {
                Contact::OffCanvas
            } else {
                Contact::Miss
            };
            return self.outcome(pointer, input, contact, hit, None, handled);
        }

        // Captured or pressed, off the visible canvas: extrapolate.
        let displayed = match (landing, &sample) {
            (None, Sample::Ray(ray, None)) => self.tangent_plane_texel(pointer, ray),
            _ => off_displayed,
        };
        let anchor = self.track(pointer).and_then(|t| t.anchor);
        let texel = displayed
            .map(|d| anchor.map_or(d, |(a_disp, a_tex)| a_tex + (d - a_disp)))
            .filter(|t| t.is_finite());
        if let Some(t) = texel {
            let handled = self.ui.pointer_event(pointer, input, t);
            return self.outcome(pointer, input, Contact::PastEdge, hit, Some(t), handled);
        }
        if input == PointerInput::Move {
            return self.outcome(pointer, input, Contact::Held, hit, None, false);
        }
        let last = self
            .ui
            .pointer_position(pointer)
            .or(anchor.map(|(_, tex)| tex));
        let (handled, texel) = match last {
            Some(p) => (self.ui.pointer_event(pointer, input, p), Some(p)),
            // Nowhere to put it: end the press rather than leave it dangling.
            None => (
                self.ui
                    .pointer_event(pointer, PointerInput::Cancel, Vec2::ZERO),
                None,
            ),
        };
        self.outcome(pointer, input, Contact::Held, hit, texel, handled)
    }

    /// `Leave` and `Cancel`.
    fn feed_positionless(&mut self, pointer: PointerId, input: PointerInput) -> PointerOutcome {
        let handled = match input {
            PointerInput::Cancel => {
                self.track_mut(pointer).forget_surface();
                self.ui.pointer_event(pointer, input, Vec2::ZERO)
            }
            _ => self.leave_hover(pointer),
        };
        self.outcome(pointer, input, Contact::Miss, None, None, handled)
    }

    /// Sends `Leave` when the pointer is on the canvas (hovering or with a
    /// position), so misses of a pointer that is already away cost nothing.
    pub(crate) fn leave_hover(&mut self, pointer: PointerId) -> bool {
        let present =
            self.ui.hovered(pointer).is_some() || self.ui.pointer_position(pointer).is_some();
        present
            && self
                .ui
                .pointer_event(pointer, PointerInput::Leave, Vec2::ZERO)
    }

    /// The displayed texel where `ray` crosses the tangent plane of the
    /// pointer's last surface point (texture space, possibly outside the canvas).
    ///
    /// A point without a usable `dpdu` / `dpdv` (a custom raycaster that left
    /// them zero, a UV-degenerate triangle) gets a frame from finite
    /// differences of `locate` around its UV instead, so the drag goes on;
    /// only when `locate` does not answer there either is the move held.
    fn tangent_plane_texel(&self, pointer: PointerId, ray: &Ray) -> Option<Vec2> {
        let track = self.track(pointer)?;
        let mut point = match track.last_point {
            Some(p) => p,
            None => self.surface_locate(track.last_uv?)?,
        };
        if !frame::has_frame(&point) {
            point = frame::derive_frame(&point, |uv| self.surface_locate(uv))?;
        }
        let uv = point.tangent_plane_uv(ray)?;
        self.mapping().uv_to_texel_extrapolated(uv)
    }

    fn outcome(
        &mut self,
        pointer: PointerId,
        input: PointerInput,
        contact: Contact,
        hit: Option<SurfaceHit>,
        texel: Option<Vec2>,
        handled: bool,
    ) -> PointerOutcome {
        self.sync_dwell(pointer);
        if matches!(input, PointerInput::Down(_)) {
            // A real press on the dwell target is the user's click: the
            // dwell must not click it again while the pointer rests there.
            self.consume_dwell(pointer);
        }
        PointerOutcome {
            contact,
            hit,
            texel,
            handled,
            hovered: self.ui.hovered(pointer),
        }
    }
}
