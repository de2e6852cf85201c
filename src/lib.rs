//! # diegetic
//!
//! In-world user interfaces for games and XR: a retained widget tree laid out in
//! texture space (texels), rasterized on the CPU into a texture that the host
//! engine puts on any UV-mapped mesh, and driven by 3D rays mapped through the
//! mesh's UVs back to widget events.
//!
//! Coordinate spaces used throughout the crate:
//!
//! - **texture space**: origin top-left, x right, y down, in texels;
//! - **UV space**: `(0,0)` top-left by default (glTF convention), `(1,1)` bottom-right;
//! - **world space**: right-handed, in whatever units the host uses.
//!
//! # Errors and no-ops
//!
//! Bad input never panics (the `fuzz/` targets check it). It is either a
//! typed error or a documented no-op:
//!
//! - **Errors** (`Result`): building surfaces — [`MeshSurface::new`] and
//!   its `with_*` builders ([`MeshError`]: buffer length mismatch, index count
//!   not a multiple of 3, index out of range, NaN / infinite positions, UVs or
//!   normals, singular transform, negative max distance), the analytic shapes
//!   ([`ShapeError`]); pixel buffers — [`Canvas::new`] / `resize` beyond the
//!   size limit, images with wrong data lengths, PNG decoding
//!   ([`RenderError`]); font bytes ([`render::FontError`]); hex colours;
//!   CRT input buffers ([`effects::CrtError`]); height fields, PNG height
//!   maps and the road blend's buffers ([`terrain::TerrainError`]); roads:
//!   bad widths or style values, a road leaving the terrain
//!   ([`terrain::RoadError`]); tree edits and focus
//!   ([`TreeError`]: stale id, cycle, index out of range, the widget is busy
//!   running a handler, not focusable, reparenting a root).
//! - **No-ops**: an invalid [`Ray`] (NaN / infinite origin, zero or
//!   non-finite direction) hits nothing; a hit whose distance overflows f32
//!   is a miss; degenerate triangles never hit; NaN / infinite pointer
//!   positions are ignored ([`Ui::pointer_event`] returns false) and hit
//!   nothing in [`Ui::hit_test`]; NaN / negative canvas sizes count as 0 and
//!   a zero-sized canvas is valid; NaN / negative pointer options, scroll
//!   offsets and child origins are ignored or treated as 0; queries with a
//!   stale [`WidgetId`] return `None` / empty, and the input state (hover,
//!   capture, press, focus, popups) never reports a removed widget, even one
//!   removed from inside its own handler; text with a NaN, zero or negative
//!   size lays out empty, sizes above `MAX_FONT_PX` (512 texels) are clamped,
//!   NaN / infinite widths mean unbounded, and any string (control
//!   characters, combining marks, 100k characters) gives a finite layout;
//!   text along a path with a NaN, infinite or non-positive length lays out
//!   nothing, NaN offsets / spacings count as 0, and glyphs whose placement
//!   would overflow are hidden.

#![forbid(unsafe_code)]

pub use accesskit;
pub use glam;

pub mod effects;
pub mod geom;
pub mod render;
pub mod spline;
pub mod surface;
pub mod terrain;

pub use effects::{Crt, CrtFrame};
pub use geom::{Rect, Size};
// The root re-exports what ordinary code names; plumbing (paint scratch
// buffers, dirty regions, paint items, flags, error details) stays public in
// its module.
pub use render::{
    CachedText, Canvas, Color, CornerRadii, Damage, FontId, ImageData, ImageQuality, Painter,
    PixelRect, RenderError, TextAlign, TextLayout, TextStyle, TextSystem,
};
pub use surface::{
    CanvasMapping, CylinderFacing, CylinderSurface, HitFaces, MeshError, MeshSurface, QuadSurface,
    Ray, ShapeError, SphereCapSurface, SurfaceHit, SurfacePoint, SurfaceRaycaster, UvOrigin,
};

pub mod a11y;
pub mod input;
pub mod layout;
mod passes;
pub mod testing;
pub mod tree;
pub mod ui;
pub mod widget;

pub use a11y::AccessAction;
pub use input::{
    Action, ActionEvent, CustomAction, Key, KeyEvent, KeyState, Modifiers, NavDirection,
    PointerButton, PointerEvent, PointerEventKind, PointerId, PointerInput, PointerOptions,
    PopupClose, PopupInfo, PopupOptions, StatusChange,
};
pub use layout::{BoxConstraints, Insets};
pub use tree::{TreeError, WidgetId, WidgetMut};
pub use ui::Ui;
pub use widget::{AccessCtx, AnimCtx, EventCtx, InsertCtx, LayoutCtx, Motion, PaintCtx, Widget};

pub mod panel;
pub use panel::{
    Contact, DwellClick, DwellOptions, DwellStatus, InputWarp, Panel, PointerOutcome,
    RoutedPointer, route_pointer_ray,
};

/// The README's quick-start, compiled and run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
