//! Rendering: the canvas (premultiplied RGBA8 texture), a painter in canvas
//! texel coordinates, text over fontdue with a glyph cache (also laid along
//! any [`TextPath`] and drawn from glyph outlines), damage tracking and
//! partial repaint, and host upload helpers (with [`mips`], mip levels
//! regenerated only inside the damage).
//!
//! This part never decides *what* changed: widgets report paint bounds, the
//! UI turns them into a [`DirtyRegion`], and each damage rect is repainted
//! with [`Canvas::repaint_rect`] (or `_in_place`), painting only widgets whose
//! bounds meet it. Because every primitive is translation-exact, the repainted
//! texels equal a full repaint byte for byte.
//!
//! Units: texels (canvas pixels) everywhere, origin top-left, y down.
//! Colours: [`Color`] is sRGB-encoded straight alpha; the canvas stores
//! premultiplied sRGB-encoded bytes (see [`upload`] for GPU formats).

mod blend;
mod canvas;
mod color;
mod damage;
mod damage_frame;
mod error;
mod flat_text;
mod image;
mod irect;
mod limits;
pub mod mips;
mod painter;
mod path_fill;
mod png;
mod repaint;
mod shape;
mod shape_cache;
pub mod text;
pub mod upload;

pub(crate) use canvas::canvas_pixel_size;
pub use canvas::{Canvas, MAX_CANVAS_SIDE, PixelsMut};
pub use color::{Color, ParseColorError};
pub use damage::{DirtyRegion, PixelRect, ScrollCopy, TexelMove};
pub use damage_frame::Damage;
pub use error::RenderError;
pub use image::{ImageData, ImageQuality};
pub use limits::{CacheLimits, CacheUsage};
pub use painter::Painter;
pub use path_fill::MaskScratch;
pub use repaint::PaintScratch;
pub use shape::CornerRadii;
pub use text::{
    ArcPath, PathGlyph, PathMethod, PathSide, PathSpacing, PathTextLayout, PathTextOptions,
    StartOffset, TextAnchor, TextPath,
};
pub use text::{
    CachedText, FontError, FontId, TextAlign, TextDirection, TextLayout, TextOverflow, TextStyle,
    TextSystem, TextWrap,
};

/// tiny-skia path types accepted by [`Painter::fill_path`] / [`Painter::stroke_path`].
pub use tiny_skia::{FillRule, LineCap, LineJoin, Path, PathBuilder, Stroke};
