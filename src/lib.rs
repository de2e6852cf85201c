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

#![forbid(unsafe_code)]

pub use accesskit;
pub use glam;

pub mod effects;
pub mod geom;
pub mod render;
pub mod surface;

pub use effects::{Crt, CrtFrame};
pub use geom::{Rect, Size};
pub use render::{
    CachedText, Canvas, Color, CornerRadii, DirtyRegion, FontId, Image, ImageQuality, PaintScratch,
    Painter, PixelRect, RenderError, TextAlign, TextLayout, TextStyle, TextSystem,
};
pub use surface::{
    CanvasMapping, CylinderFacing, CylinderSurface, MeshData, MeshError, MeshSurface, QuadSurface,
    Ray, ShapeError, SphereCapSurface, SurfaceHit, SurfacePoint, SurfaceRaycaster, TriangleMesh,
};

pub mod a11y;
pub mod input;
pub mod layout;
pub mod testing;
pub mod tree;
pub mod ui;
pub mod widget;

pub use a11y::AccessAction;
pub use input::{
    Action, ActionEvent, CustomAction, Key, KeyEvent, KeyState, Modifiers, NavDirection,
    PointerButton, PointerEvent, PointerEventKind, PointerId, PointerInput, PointerOptions,
    PopupClose, PopupInfo, PopupOptions, StatusChange, place_popup,
};
pub use layout::{BoxConstraints, Insets};
pub use tree::{ChildIds, TreeError, WidgetFlags, WidgetId, WidgetMut};
pub use ui::{PaintItem, Ui};
pub use widget::{AccessCtx, EventCtx, InsertCtx, LayoutCtx, PaintCtx, Widget};

pub mod panel;
pub use panel::{
    Contact, DwellClick, DwellOptions, DwellStatus, Panel, PointerOutcome, RoutedPointer,
    route_pointer_ray,
};

/// The README's quick-start, compiled and run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
