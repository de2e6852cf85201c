//! Text over fontdue: fonts, shaping with kerning, wrapping / alignment /
//! ellipsis layout, and a glyph cache.
//!
//! All sizes are in **texels** (canvas pixels). Glyph origins are snapped to
//! whole texels, which keeps text crisp and lets one cached rasterization per
//! (font, glyph, size) serve every occurrence.
//!
//! Module seams: `shape` turns text into glyphs with advances and kerning
//! (replaceable by a real shaper), [`layout`] breaks and aligns shaped glyphs,
//! `glyph_cache` rasterizes lazily at draw time.

mod cached;
mod glyph_cache;
pub mod layout;
pub(crate) mod shape;
mod style;

use std::fmt;
use std::sync::{Arc, OnceLock};

pub use cached::CachedText;
pub use layout::{LineLayout, PositionedGlyph, TextLayout};
pub use style::{TextAlign, TextOverflow, TextStyle, TextWrap};

use crate::geom::Size;
pub(crate) use glyph_cache::RasterGlyph;
use glyph_cache::{GlyphCache, GlyphKey};
use shape::ShapedText;

/// Largest font size in texels; larger sizes are clamped (a glyph bitmap at
/// this size is at most a few hundred KiB).
pub const MAX_FONT_PX: f32 = 512.0;

/// A font loaded into a [`TextSystem`]. Ids are never reused.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct FontId(pub u32);

impl FontId {
    /// The first font loaded: DejaVu Sans with the `default-font` feature.
    pub const DEFAULT: FontId = FontId(0);
}

/// Font bytes that could not be loaded.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum FontError {
    /// The parser rejected the data.
    Invalid(&'static str),
    /// The font parsed but has no glyphs.
    NoGlyphs,
}

impl fmt::Display for FontError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FontError::Invalid(msg) => write!(f, "invalid font data: {msg}"),
            FontError::NoGlyphs => f.write_str("font has no glyphs"),
        }
    }
}

impl std::error::Error for FontError {}

/// Fonts plus the glyph cache. One per UI; the painter borrows it to draw text.
pub struct TextSystem {
    /// Shared so the embedded fonts are parsed once per process, not per UI
    /// (parsing DejaVu Sans takes tens of milliseconds).
    fonts: Vec<Arc<fontdue::Font>>,
    cache: GlyphCache,
    #[cfg(feature = "default-font")]
    bold: Option<FontId>,
}

impl fmt::Debug for TextSystem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("TextSystem")
            .field("fonts", &self.fonts.len())
            .field("cached_glyphs", &self.cache.len())
            .field("rasterizations", &self.cache.rasterizations())
            .finish()
    }
}

impl Default for TextSystem {
    fn default() -> Self {
        TextSystem::new()
    }
}

impl TextSystem {
    /// A text system with the default font loaded as [`FontId::DEFAULT`] (with
    /// the `default-font` feature; otherwise empty).
    pub fn new() -> TextSystem {
        #[allow(unused_mut)]
        let mut ts = TextSystem::without_fonts();
        #[cfg(feature = "default-font")]
        {
            static REGULAR: OnceLock<Option<Arc<fontdue::Font>>> = OnceLock::new();
            // The embedded font is known-good; failure would only mean a broken build.
            if let Some(f) = REGULAR.get_or_init(|| parse_font(dejavu::sans::regular()).ok()) {
                ts.fonts.push(Arc::clone(f));
            }
        }
        ts
    }

    /// A text system with no fonts (text lays out empty until one is added).
    pub fn without_fonts() -> TextSystem {
        TextSystem {
            fonts: Vec::new(),
            cache: GlyphCache::default(),
            #[cfg(feature = "default-font")]
            bold: None,
        }
    }

    /// Loads a TrueType / OpenType font from bytes.
    pub fn add_font(&mut self, bytes: &[u8]) -> Result<FontId, FontError> {
        let font = parse_font(bytes)?;
        Ok(self.push_font(font))
    }

    fn push_font(&mut self, font: Arc<fontdue::Font>) -> FontId {
        let id = FontId(self.fonts.len() as u32);
        self.fonts.push(font);
        id
    }

    /// DejaVu Sans Bold, loaded on first use.
    #[cfg(feature = "default-font")]
    pub fn default_bold(&mut self) -> Result<FontId, FontError> {
        if let Some(id) = self.bold {
            return Ok(id);
        }
        static BOLD: OnceLock<Result<Arc<fontdue::Font>, FontError>> = OnceLock::new();
        let font = BOLD
            .get_or_init(|| parse_font(dejavu::sans::bold()))
            .clone()?;
        let id = self.push_font(font);
        self.bold = Some(id);
        Ok(id)
    }

    /// Number of loaded fonts.
    pub fn font_count(&self) -> usize {
        self.fonts.len()
    }

    /// The font's name from its name table, if any.
    pub fn font_name(&self, id: FontId) -> Option<&str> {
        self.fonts.get(id.0 as usize)?.name()
    }

    fn resolve(&self, id: FontId) -> Option<(FontId, &fontdue::Font)> {
        match self.fonts.get(id.0 as usize) {
            Some(f) => Some((id, &**f)),
            None => self.fonts.first().map(|f| (FontId::DEFAULT, &**f)),
        }
    }

    pub(crate) fn shape(&self, text: &str, style: &TextStyle) -> Option<ShapedText> {
        let (id, font) = self.resolve(style.font)?;
        Some(shape::shape(id, font, text, style.effective_size()))
    }

    /// Lays out `text` in `style` within `max_width` texels (`f32::INFINITY`
    /// or NaN: unbounded). Never panics; any input gives a finite layout.
    pub fn layout(&self, text: &str, style: &TextStyle, max_width: f32) -> TextLayout {
        match self.shape(text, style) {
            Some(s) => layout::layout(&s, style, max_width),
            None => TextLayout::empty(),
        }
    }

    /// The size `text` needs within `max_width` texels (see [`TextLayout::size`]).
    pub fn measure(&self, text: &str, style: &TextStyle, max_width: f32) -> Size {
        self.layout(text, style, max_width).size()
    }

    /// Height of one line in `style`, texels.
    pub fn line_height(&self, style: &TextStyle) -> f32 {
        match self.resolve(style.font) {
            Some((_, f)) => f
                .horizontal_line_metrics(style.effective_size())
                .map_or(0.0, |m| m.new_line_size * style.effective_line_height()),
            None => 0.0,
        }
    }

    /// Total glyph rasterizations since creation. Drawing text whose glyphs
    /// are cached does not increase it.
    pub fn rasterizations(&self) -> u64 {
        self.cache.rasterizations()
    }

    /// Number of cached glyph bitmaps.
    pub fn cached_glyphs(&self) -> usize {
        self.cache.len()
    }

    /// Drops all cached glyph bitmaps (e.g. after a UI scale change).
    pub fn clear_glyph_cache(&mut self) {
        self.cache.clear();
    }

    /// The coverage bitmap of a glyph, rasterized on first request.
    pub(crate) fn raster(&mut self, font: FontId, glyph: u16, px: f32) -> Option<&RasterGlyph> {
        let f = self.fonts.get(font.0 as usize)?;
        if glyph >= f.glyph_count() {
            return None;
        }
        let key = GlyphKey {
            font,
            glyph,
            px_bits: px.to_bits(),
        };
        Some(self.cache.get_or_rasterize(key, f))
    }
}

/// Parses font bytes. fontdue parses untrusted tables; a malformed font must
/// be an error, not a crash.
fn parse_font(bytes: &[u8]) -> Result<Arc<fontdue::Font>, FontError> {
    let settings = fontdue::FontSettings::default();
    let parsed = std::panic::catch_unwind(|| fontdue::Font::from_bytes(bytes, settings))
        .map_err(|_| FontError::Invalid("font parser failed"))?;
    let font = parsed.map_err(FontError::Invalid)?;
    if font.glyph_count() == 0 {
        return Err(FontError::NoGlyphs);
    }
    Ok(Arc::new(font))
}
