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
//!   not a multiple of 3, index out of range, more than `u32::MAX`
//!   triangles, NaN / infinite positions, UVs or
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
//!
//! # Memory bounds
//!
//! A UI runs for hours on player content (chat in every script, text whose
//! size animates, widgets coming and going), so nothing it keeps between
//! frames grows without a bound. The host sets the bounds with
//! [`Ui::set_cache_limits`] (a [`render::CacheLimits`]; defaults on each
//! field) and reads what is held with [`Ui::cache_usage`]; evicting never
//! changes a texel (evicted glyphs are rasterized again identically, and
//! partial repaint stays equal to a full repaint).
//!
//! | what | bound | when over it |
//! |---|---|---|
//! | glyph bitmaps (per font, glyph, size) | `glyph_bytes`, default 4 MiB, plus the glyph being drawn | least recently used evicted (clock) |
//! | glyph outlines (text along a path) | `outline_bytes`, default 1 MiB, and 4096 outlines | least recently used evicted (clock) |
//! | partial-repaint scratch target | `paint_scratch_bytes`, default 4 MiB, or one canvas row if wider | the damage rect is repainted in bands of rows |
//! | whole-text coverage masks (one per distinct text and size drawn) | `glyph_bytes` again, a budget of its own, plus the mask being drawn; none larger than 64 KiB | least recently used evicted (clock) |
//! | path coverage masks | 256 KiB + one 16 KiB tile (fixed) | a path's mask is sized for that path |
//! | rounded-box edges (the antialiased rims of the last 8 shapes painted) | 64 KiB per shape (fixed) | the oldest shape's storage is reused; rows past 64 KiB are computed |
//! | text-over-flat-background tables (last 4 colour pairs) | 4 KiB (fixed) | the oldest pair's table is rebuilt |
//! | whole texts blended over a flat background (per text, colour and background) | one arena of 64 KiB doubling to half of `glyph_bytes`, at most 2 MiB, and an index of at most 2048 entries; none larger than an eighth of the arena's bound | the oldest texts' storage is reused (a ring) |
//! | pending geometric damage (until [`Ui::render`] / [`Ui::drain_damage`]) | `damage_rects`, default 256 | folded into their bounding rect |
//! | pending partial repaints (`request_paint_rect`) | `paint_parts` widgets, default 64 | those widgets repaint whole |
//! | the dirty region of one render | [`render::DirtyRegion::DEFAULT_MAX_RECTS`] rects | least-growth pairs merged |
//! | text layouts ([`CachedText`], in each text widget) | one shaping and one layout per text block, proportional to its text | rebuilt when the text, style or width changes |
//! | widget arena (slots), paint order, hit index, accessibility traversal buffers | proportional to the widgets alive at the busiest moment; the hit index releases what is far above its current need at each rebuild | — |
//! | per-pointer state (hover, press, capture, options) | one entry per [`PointerId`] the host uses: reuse ids for devices | — |
//! | queued actions | until the host takes them ([`Ui::drain_actions`] each frame) | — |
//! | the canvas | [`Ui::canvas_size`] × 4 bytes, sides at most [`render::MAX_CANVAS_SIDE`] | — |
//!
//! Widget ids are never reused: see [`WidgetId`] (after 2³² reuses a slot
//! is retired) and [`TreeError::ArenaFull`] (all `u32::MAX` slots taken).

#![forbid(unsafe_code)]
// A library's `pub` should mean "part of the API": items only the crate uses
// say `pub(crate)`. Not workspace-wide: a test or example binary exports
// nothing, so there the lint would only ask for `pub(crate)` everywhere.
#![warn(unreachable_pub)]
// Casts that may truncate, lose the sign or wrap say why at the smallest
// scope (`#[expect]` with the reason the value is in range) or go through a
// checked conversion: sizes, coordinates, counts and indices come from users.
#![warn(
    clippy::cast_possible_truncation,
    clippy::cast_sign_loss,
    clippy::cast_possible_wrap
)]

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
    CacheLimits, CachedText, Canvas, Color, CornerRadii, Damage, FontId, ImageData, ImageQuality,
    Painter, PixelRect, RenderError, ScrollCopy, TextAlign, TextDirection, TextLayout, TextStyle,
    TextSystem,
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
    Action, ActionEvent, CustomAction, ImeEvent, Key, KeyEvent, KeyState, MULTI_CLICK_SECONDS,
    Modifiers, NavDirection, PointerButton, PointerEvent, PointerEventKind, PointerId,
    PointerInput, PointerOptions, PopupClose, PopupInfo, PopupOptions, StatusChange,
};
pub use layout::{BoxConstraints, Insets};
pub use tree::{TreeError, WidgetId, WidgetMut};
pub use ui::Ui;
pub use widget::{AccessCtx, AnimCtx, EventCtx, InsertCtx, LayoutCtx, Motion, PaintCtx, Widget};

pub mod panel;
pub use panel::{
    Contact, DwellClick, DwellOptions, DwellStatus, InputWarp, Panel, PointerOutcome, PokeOptions,
    PokeOutcome, PokePhase, RoutedPointer, ScrollStickOptions, route_pointer_ray,
};

/// The README's quick-start, compiled and run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
