//! [`Panel`]: the in-world object a host puts in its world — one [`Ui`], the
//! surface it is shown on, where the canvas sits in the surface's UVs, and an
//! optional CRT effect that input is mapped through.
//!
//! The data flow of one pointer sample:
//!
//! ```text
//! world ray ─► SurfaceRaycaster::cast ─► SurfaceHit.uv        (surface UV = displayed UV)
//!            ─► CanvasMapping        ─► displayed texel         (where the tube face is hit)
//!            ─► CrtFrame::warp       ─► canvas texel            (what the eye sees there)
//!            ─► Ui::pointer_event(pointer, input, canvas texel)
//! ```
//!
//! Modules, one job each:
//! - `landing` — surface UV → canvas texel, through the effect when there is one;
//! - `pointer` — per-pointer ray state (last surface point, tangent-plane
//!   extrapolation past the edge for captured pointers) and [`PointerOutcome`];
//! - `dwell` — dwell clicks for gaze pointers;
//! - `anchor` — the inverse query, texel → world point, for cursor dots and tooltips;
//! - `multi` — [`route_pointer_ray`]: several panels, nearest hit wins.
//!
//! # Time
//!
//! The panel has no clock. The host passes the time explicitly:
//! [`Panel::set_effect_time`] (absolute seconds of effect time, the same value
//! it gives the CRT shader) and [`Panel::advance`] (seconds elapsed since the
//! previous call, which drives dwell clicks).
//!
//! # Example
//!
//! ```
//! use diegetic::glam::Vec3;
//! use diegetic::panel::Panel;
//! use diegetic::{PointerId, PointerInput, QuadSurface, Ray, Size, Ui};
//!
//! // A 2 × 1 world-unit quad facing +z, showing a 256 × 128-texel canvas.
//! let quad = QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::Y, 2.0, 1.0).expect("quad");
//! let mut panel = Panel::new(Ui::new(Size::new(256.0, 128.0)), quad);
//! let ray = Ray::new(Vec3::new(0.5, 0.25, 3.0), -Vec3::Z);
//! let out = panel.pointer_ray(PointerId::MOUSE, &ray, PointerInput::Move);
//! // x = 0.5 is 3/4 across the quad, y = 0.25 is 1/4 from the top.
//! assert_eq!(out.texel, Some(diegetic::glam::Vec2::new(192.0, 32.0)));
//! ```

mod a11y;
mod anchor;
mod dwell;
mod landing;
mod multi;
mod pointer;
mod poke;
mod scroll_stick;
#[cfg(test)]
mod tests;
mod touch;

use glam::{Mat4, Vec2};
use smallvec::SmallVec;

pub use dwell::{DwellClick, DwellOptions, DwellStatus};
pub use multi::{RoutedPointer, route_pointer_ray};
pub use pointer::{Contact, PointerOutcome};
pub use poke::PokeOutcome;
pub use scroll_stick::ScrollStickOptions;
pub use touch::{PokeOptions, PokePhase};

use crate::effects::{Crt, CrtFrame};
use crate::input::{PointerId, PointerInput, PointerOptions};
use crate::render::{Canvas, Damage};
use crate::surface::placement::{self, Placement};
use crate::surface::{
    CanvasMapping, Ray, ShapeError, SurfaceHit, SurfacePoint, SurfaceRaycaster, UvOrigin,
};
use crate::ui::Ui;
use pointer::PointerTrack;

/// Whether a [`Panel`]'s pointer input follows its effect's warp.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum InputWarp {
    /// Hits land where the user sees the (warped) canvas.
    #[default]
    ThroughEffect,
    /// Hits land where the undistorted canvas would be (diagnostics).
    Undistorted,
}

/// A UI shown on a surface in the world, driven by world-space rays.
///
/// Owns the [`Ui`] (reach it with [`ui`](Self::ui) / [`ui_mut`](Self::ui_mut)
/// to build widgets and drain actions), a `Box<dyn SurfaceRaycaster + Send>` (a
/// [`MeshSurface`](crate::MeshSurface), an analytic surface, or the host's
/// own), the placement of the canvas in the surface's UV space, and an
/// optional [`Crt`] effect. A panel is `Send`: an engine can keep it in a
/// component or hand it to a worker thread.
///
/// The canvas mapping always has the Ui's canvas size in texels (see
/// [`mapping`](Self::mapping)); only its UV rectangle and UV origin are set here,
/// so resizing the Ui can never desynchronise input from the texture.
/// Canvas sizes are meant to be whole texels; a fractional size is rounded up
/// for the texture.
///
/// Every pointer keeps its own state, so two hands can drag two sliders at
/// once: hover, press and capture live in the Ui per [`PointerId`]; the
/// panel adds, per pointer, the last surface point (for capture past the
/// edge) and the dwell timer.
pub struct Panel {
    ui: Ui,
    surface: Box<dyn SurfaceRaycaster + Send>,
    uv_min: Vec2,
    uv_max: Vec2,
    uv_origin: UvOrigin,
    effect: Option<Crt>,
    effect_time: f32,
    effect_in_input: bool,
    /// Where the surface's own space sits in the world (`None`: identity).
    placement: Option<Placement>,
    pointers: SmallVec<[PointerTrack; 4]>,
}

impl Panel {
    /// A panel showing `ui`'s canvas over the whole UV square `[0,1]²` of
    /// `surface`, without effect.
    pub fn new(ui: Ui, surface: impl SurfaceRaycaster + Send + 'static) -> Self {
        Self::from_boxed(ui, Box::new(surface))
    }

    /// [`Panel::new`] for an already boxed surface.
    pub fn from_boxed(ui: Ui, surface: Box<dyn SurfaceRaycaster + Send>) -> Self {
        Self {
            ui,
            surface,
            uv_min: Vec2::ZERO,
            uv_max: Vec2::ONE,
            uv_origin: UvOrigin::TopLeft,
            effect: None,
            effect_time: 0.0,
            effect_in_input: true,
            placement: None,
            pointers: SmallVec::new(),
        }
    }

    /// The canvas occupies the UV rectangle `uv_min..uv_max` of the surface
    /// (UV space, surface convention; an atlas uses a part). An empty or
    /// non-finite rectangle maps nothing: every ray then misses the canvas.
    pub fn with_uv_rect(mut self, uv_min: Vec2, uv_max: Vec2) -> Self {
        self.uv_min = uv_min;
        self.uv_max = uv_max;
        self
    }

    /// Which way the surface's UVs run: [`UvOrigin::BottomLeft`] for OpenGL-style
    /// UVs whose v grows upwards (default [`UvOrigin::TopLeft`]).
    pub fn with_uv_origin(mut self, origin: UvOrigin) -> Self {
        self.uv_origin = origin;
        self
    }

    /// Adopts the UV rectangle and UV origin of `mapping`. Its texel size is
    /// ignored: the panel's mapping always has the Ui's canvas size.
    pub fn with_mapping(self, mapping: CanvasMapping) -> Self {
        let (min, max) = mapping.uv_rect();
        self.with_uv_rect(min, max)
            .with_uv_origin(mapping.uv_origin())
    }

    /// Shows the canvas through `effect`, and maps input through its warp.
    pub fn with_effect(mut self, effect: Crt) -> Self {
        self.effect = Some(effect);
        self
    }

    // ----- parts ------------------------------------------------------------------

    /// The UI.
    pub fn ui(&self) -> &Ui {
        &self.ui
    }

    /// The UI, mutably: build widgets, drain actions, resize the canvas.
    pub fn ui_mut(&mut self) -> &mut Ui {
        &mut self.ui
    }

    /// Gives the UI back.
    pub fn into_ui(self) -> Ui {
        self.ui
    }

    /// The surface the canvas is shown on.
    pub fn surface(&self) -> &dyn SurfaceRaycaster {
        &*self.surface
    }

    /// Replaces the surface (e.g. the host re-meshed the object; to move it,
    /// use [`set_transform`](Self::set_transform) instead, which rebuilds
    /// nothing). Per-pointer surface points are forgotten; captures in the Ui
    /// are kept; the panel's transform applies to the new surface too.
    pub fn set_surface(&mut self, surface: Box<dyn SurfaceRaycaster + Send>) {
        self.surface = surface;
        for p in &mut self.pointers {
            p.forget_surface();
        }
    }

    /// Places the surface in the world: `model` maps the surface's own space
    /// (where its vertices or shape parameters, and any transform given to
    /// the surface itself, live) to world space. For a moving object — a menu
    /// on a wrist, a TV the player carries — call it every frame with the
    /// object's world matrix: it costs one matrix inverse, no rebuild. Rays
    /// go into the surface's space; hits, [`texel_to_world`](Self::texel_to_world)
    /// and accessibility bounds come back in world space. Captured drags keep
    /// going: each pointer's last surface point moves with the panel.
    ///
    /// Errors: [`ShapeError::InvalidTransform`] for non-finite or singular
    /// matrices; the previous transform is kept.
    pub fn set_transform(&mut self, model: Mat4) -> Result<(), ShapeError> {
        let new = if model == Mat4::IDENTITY {
            None
        } else {
            Some(Placement::new(model).ok_or(ShapeError::InvalidTransform)?)
        };
        let old_inverse = self.placement.map_or(Mat4::IDENTITY, |p| p.inverse());
        // old world → surface space → new world.
        if let Some(delta) = Placement::new(model * old_inverse) {
            for track in &mut self.pointers {
                track.move_surface(&delta);
            }
        }
        self.placement = new;
        Ok(())
    }

    /// The model matrix set with [`set_transform`](Self::set_transform)
    /// (surface space → world; identity by default).
    pub fn transform(&self) -> Mat4 {
        self.placement.map_or(Mat4::IDENTITY, |p| p.model())
    }

    /// The surface's closest hit of the world-space `ray`, in world space.
    pub(crate) fn surface_cast(&self, ray: &Ray) -> Option<SurfaceHit> {
        placement::cast_placed(&*self.surface, self.placement.as_ref(), ray)
    }

    /// The surface point at `uv`, in world space.
    pub(crate) fn surface_locate(&self, uv: Vec2) -> Option<SurfacePoint> {
        placement::locate_placed(&*self.surface, self.placement.as_ref(), uv)
    }

    /// The UV ↔ texel mapping in use: the Ui's canvas size (texels, see
    /// [`texture_size`](Self::texture_size)) over the panel's UV rectangle.
    pub fn mapping(&self) -> CanvasMapping {
        let (w, h) = self.texture_size();
        CanvasMapping::new(w, h)
            .with_uv_rect(self.uv_min, self.uv_max)
            .with_uv_origin(self.uv_origin)
    }

    /// Width and height of the texture the canvas is rendered into, texels:
    /// the Ui's canvas size rounded up.
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "Ui sanitises its size to finite, non-negative values at most MAX_CANVAS_SIDE, so the rounded-up sides fit u32"
    )]
    pub fn texture_size(&self) -> (u32, u32) {
        let s = self.ui.canvas_size();
        (s.width.ceil() as u32, s.height.ceil() as u32)
    }

    /// Repaints what changed since the last call and returns the canvas
    /// texel rects that changed together with the canvas, for a partial
    /// upload ([`Damage::packed_rects`] for `queue.write_texture` /
    /// `glTexSubImage2D` per rect, [`Damage::strided_rects`] zero-copy).
    /// Empty when nothing changed. Same as [`Ui::render_damage`].
    pub fn render(&mut self) -> Damage<'_> {
        self.ui.render_damage()
    }

    /// The canvas the host uploads: premultiplied, sRGB-encoded RGBA8,
    /// [`texture_size`](Self::texture_size) texels, stride `width * 4`.
    /// Under [`ScrollCopy::Host`](crate::ScrollCopy::Host) (set through
    /// [`Panel::ui_mut`]) only what the renders repainted is current in it.
    pub fn canvas(&self) -> &Canvas {
        self.ui.canvas()
    }

    /// Whether the canvas texture must be redrawn: some widget asked for
    /// paint or layout, or a geometric change left damage behind (as of the
    /// last [`update`](Self::update), input or [`advance`](Self::advance)). The CRT effect animating on
    /// its own does not count: that is the shader's job each frame, over an
    /// unchanged texture.
    pub fn wants_redraw(&self) -> bool {
        if self.ui.needs_paint() {
            return true;
        }
        let roots = self
            .ui
            .root()
            .into_iter()
            .chain(self.ui.popups().map(|p| p.root));
        roots
            .filter_map(|r| self.ui.flags(r))
            .any(|f| f.needs_layout() || f.needs_paint())
    }

    /// Whether a widget animates ([`Ui::is_animating`]): while true, call
    /// [`Panel::advance`] every frame. Independent of
    /// [`Panel::wants_redraw`]: a blinking caret animates on every frame but
    /// needs a redraw only when it toggles, and an idle panel needs neither.
    pub fn is_animating(&self) -> bool {
        self.ui.is_animating()
    }

    /// Runs [`Ui::update`] (layout of what changed). Input methods do this
    /// themselves; call it after editing the tree and before rendering.
    pub fn update(&mut self) {
        self.ui.update();
    }

    // ----- effect --------------------------------------------------------------------

    /// The effect the canvas is shown through, if any.
    pub fn effect(&self) -> Option<&Crt> {
        self.effect.as_ref()
    }

    /// Sets or removes the effect.
    pub fn set_effect(&mut self, effect: Option<Crt>) {
        self.effect = effect;
    }

    /// Sets the effect time, seconds: the same time the host gives the CRT
    /// shader this frame, so input sees the picture the user sees (during a
    /// freeze, the held picture — see [`crate::effects`]). Non-finite times
    /// count as 0, as in [`CrtFrame::new`].
    pub fn set_effect_time(&mut self, seconds: f32) {
        self.effect_time = seconds;
    }

    /// The effect time, seconds.
    pub fn effect_time(&self) -> f32 {
        self.effect_time
    }

    /// The effect resolved at the current effect time for the Ui's canvas —
    /// the frame to render with ([`CrtUniforms`](crate::effects::CrtUniforms),
    /// [`render_cpu`](crate::effects::render_cpu)) so picture and input agree.
    pub fn effect_frame(&self) -> Option<CrtFrame> {
        self.effect
            .as_ref()
            .map(|crt| crt.frame(self.effect_time, self.ui.canvas_size()))
    }

    /// Whether input goes through the effect's warp (default
    /// [`InputWarp::ThroughEffect`]). [`InputWarp::Undistorted`] makes hits
    /// land where the *undistorted* canvas would be: wrong for users, useful
    /// to diagnose or to compare (the interaction tests do).
    pub fn set_input_warp(&mut self, warp: InputWarp) {
        self.effect_in_input = warp == InputWarp::ThroughEffect;
    }

    /// See [`set_input_warp`](Self::set_input_warp).
    pub fn input_warp(&self) -> InputWarp {
        if self.effect_in_input {
            InputWarp::ThroughEffect
        } else {
            InputWarp::Undistorted
        }
    }

    /// The frame input is mapped through: `None` without effect or with
    /// [`set_input_warp(InputWarp::Undistorted)`](Self::set_input_warp).
    fn input_frame(&self) -> Option<CrtFrame> {
        if self.effect_in_input {
            self.effect_frame()
        } else {
            None
        }
    }

    // ----- pointers -------------------------------------------------------------------

    /// The closest hit of `ray` (world space) with the panel's surface,
    /// without feeding anything to the UI. Hosts use it to compare against
    /// their own scene (a wall in front of the panel) before calling
    /// [`pointer_hit`](Self::pointer_hit).
    pub fn cast(&self, ray: &Ray) -> Option<SurfaceHit> {
        self.surface_cast(ray)
    }

    /// Feeds one pointer sample given as a world-space ray: casts it, maps the
    /// hit's UV (through the effect warp, if any) to canvas texels and sends
    /// `input` there. `input`'s position is the ray's; for
    /// [`PointerInput::Leave`] / [`PointerInput::Cancel`] the ray is ignored.
    ///
    /// - The ray hits the canvas: `input` goes to the Ui at that texel
    ///   ([`Contact::Canvas`]).
    /// - It misses (or hits the surface outside the canvas, or on the effect's
    ///   black border) and the pointer is **captured or pressed**: the texel
    ///   is extrapolated from the tangent plane of the last surface point,
    ///   outside the canvas if need be, and `input` goes there
    ///   ([`Contact::PastEdge`]), so drags neither freeze nor drop. A last
    ///   point without `dpdu` / `dpdv` (a custom raycaster that left them
    ///   zero) gets its frame from finite differences of the surface's
    ///   `locate` instead.
    /// - It misses and the pointer is free: only this pointer's hover is left
    ///   ([`PointerInput::Leave`]); a `Down` / `Up` / `Scroll` in the void is
    ///   dropped (focus is untouched). Other pointers are unaffected.
    ///
    /// Invalid rays (NaN, infinite, zero-length) miss. Never panics.
    pub fn pointer_ray(
        &mut self,
        pointer: PointerId,
        ray: &Ray,
        input: PointerInput,
    ) -> PointerOutcome {
        let hit = if is_positional(input) {
            self.surface_cast(ray)
        } else {
            None
        };
        self.feed(pointer, input, pointer::Sample::Ray(ray, hit))
    }

    /// Feeds one pointer sample from a hit the host already has (its own
    /// physics raycast), instead of a ray. Mapping, capture past the edge and
    /// dwell work as for [`pointer_ray`](Self::pointer_ray); the hit's
    /// `position`, `dpdu` and `dpdv` become the tangent frame for later
    /// misses.
    ///
    /// With Rapier / PhysX / Jolt on the same triangles as a
    /// [`MeshSurface`](crate::MeshSurface), build the hit from the reported
    /// triangle index and barycentrics with
    /// [`MeshSurface::hit_from_triangle`](crate::MeshSurface::hit_from_triangle)
    /// (or [`hit_from_triangle_point`](crate::MeshSurface::hit_from_triangle_point)
    /// for engines that report a world point):
    ///
    /// ```
    /// use diegetic::glam::{Vec2, Vec3};
    /// use diegetic::panel::Panel;
    /// use diegetic::{MeshSurface, PointerId, PointerInput, Ray, Size, Ui};
    ///
    /// let positions = [Vec3::new(-1.0, 1.0, 0.0), Vec3::new(1.0, 1.0, 0.0),
    ///                  Vec3::new(-1.0, -1.0, 0.0), Vec3::new(1.0, -1.0, 0.0)];
    /// let uvs = [Vec2::new(0.0, 0.0), Vec2::new(1.0, 0.0), Vec2::new(0.0, 1.0), Vec2::new(1.0, 1.0)];
    /// let indices = [0, 2, 1, 1, 2, 3];
    /// let mesh = MeshSurface::new(&positions, &uvs, &indices)?;
    /// // The physics engine reported triangle 0 at barycentrics (0.5, 0.25, 0.25).
    /// let ray = Ray::new(Vec3::new(-0.5, 0.5, 2.0), -Vec3::Z);
    /// let hit = mesh.hit_from_triangle(0, Vec3::new(0.5, 0.25, 0.25), &ray).expect("valid");
    /// let mut panel = Panel::new(Ui::new(Size::new(100.0, 100.0)), mesh);
    /// let out = panel.pointer_hit(PointerId::MOUSE, &hit, PointerInput::Move);
    /// assert_eq!(out.texel, Some(Vec2::new(25.0, 25.0)));
    /// # Ok::<(), diegetic::MeshError>(())
    /// ```
    pub fn pointer_hit(
        &mut self,
        pointer: PointerId,
        hit: &SurfaceHit,
        input: PointerInput,
    ) -> PointerOutcome {
        self.feed(pointer, input, pointer::Sample::Hit(*hit))
    }

    /// Feeds one pointer sample as a surface UV (UV space, surface convention
    /// — the *displayed* UV when there is an effect), for hosts that resolve
    /// UVs themselves. A UV outside the canvas is a miss for a free pointer
    /// and extrapolates linearly for a captured one (no tangent plane needed).
    pub fn pointer_uv(
        &mut self,
        pointer: PointerId,
        uv: Vec2,
        input: PointerInput,
    ) -> PointerOutcome {
        self.feed(pointer, input, pointer::Sample::Uv(uv))
    }

    /// The pointer left the panel: clears its hover (a capture is kept, as in
    /// [`PointerInput::Leave`]).
    pub fn pointer_leave(&mut self, pointer: PointerId) -> PointerOutcome {
        self.feed(pointer, PointerInput::Leave, pointer::Sample::None)
    }

    /// The pointer's device was lost: its press and capture end without a
    /// click, its hover is cleared ([`PointerInput::Cancel`]).
    pub fn pointer_cancel(&mut self, pointer: PointerId) -> PointerOutcome {
        self.feed(pointer, PointerInput::Cancel, pointer::Sample::None)
    }

    /// Sets a pointer's drag threshold and search radius (texels), forwarded
    /// to [`Ui::set_pointer_options`]. A jittery XR laser wants a search
    /// radius of a few texels and a larger drag threshold.
    pub fn set_pointer_options(&mut self, pointer: PointerId, options: PointerOptions) {
        self.ui.set_pointer_options(pointer, options);
    }

    /// A pointer's options (see [`Ui::pointer_options`]).
    pub fn pointer_options(&self, pointer: PointerId) -> PointerOptions {
        self.ui.pointer_options(pointer)
    }

    fn track(&self, pointer: PointerId) -> Option<&PointerTrack> {
        self.pointers.iter().find(|p| p.id == pointer)
    }

    fn track_mut(&mut self, pointer: PointerId) -> &mut PointerTrack {
        let i = match self.pointers.iter().position(|p| p.id == pointer) {
            Some(i) => i,
            None => {
                self.pointers.push(PointerTrack::new(pointer));
                self.pointers.len() - 1
            }
        };
        &mut self.pointers[i]
    }

    /// Whether the Ui holds a press or a capture for `pointer` (its input
    /// must keep flowing even off the canvas).
    fn engaged(&self, pointer: PointerId) -> bool {
        self.ui.captured(pointer).is_some() || self.ui.pressed(pointer).is_some()
    }
}

/// Inputs whose position matters (everything but `Leave` and `Cancel`).
fn is_positional(input: PointerInput) -> bool {
    !matches!(input, PointerInput::Leave | PointerInput::Cancel)
}

impl std::fmt::Debug for Panel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Panel")
            .field("ui", &self.ui)
            .field("uv_rect", &(self.uv_min, self.uv_max))
            .field("uv_origin", &self.uv_origin)
            .field("effect", &self.effect.is_some())
            .field("effect_time", &self.effect_time)
            .field("effect_in_input", &self.effect_in_input)
            .field("pointers", &self.pointers.len())
            .finish()
    }
}
