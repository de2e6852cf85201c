//! Text over fontdue: fonts, shaping with kerning, wrapping / alignment /
//! ellipsis layout, and a glyph cache.
//!
//! All sizes are in **texels** (canvas pixels). Glyph origins are snapped to
//! whole texels, which keeps text crisp and lets one cached rasterization per
//! (font, glyph, size) serve every occurrence.
//!
//! Module seams: `shape` turns text into glyphs with advances and kerning
//! (replaceable by a real shaper), [`layout`] breaks and aligns shaped glyphs,
//! `glyph_cache` rasterizes lazily at draw time, within a byte budget
//! ([`CacheLimits`]). [`on_path`] lays the same
//! shaped glyphs along a curve; those are drawn from outlines (`outline`,
//! cached per font and glyph in font units) because they are rotated.

mod arc_path;
mod cached;
mod clock;
pub(crate) use clock::FxHasher;
mod glyph_cache;
pub mod layout;
mod mask_cache;
pub mod on_path;
mod outline;
pub(crate) mod shape;
mod space_context;
mod style;
mod word_cache;

use std::fmt;
use std::sync::{Arc, OnceLock};

pub use arc_path::ArcPath;
pub use cached::CachedText;
pub use layout::{LineLayout, PositionedGlyph, TextLayout};
pub use on_path::{
    PathGlyph, PathMethod, PathSide, PathSpacing, PathTextLayout, PathTextOptions, StartOffset,
    TextAnchor, TextPath,
};
pub use shape::TextDirection;
pub use style::{TextAlign, TextOverflow, TextStyle, TextWrap};

use crate::geom::Size;
use crate::render::CacheLimits;
pub(crate) use glyph_cache::RasterGlyph;
use glyph_cache::{GlyphCache, GlyphKey};
pub(crate) use mask_cache::TextMask;
use outline::OutlineCache;
use shape::{ChainFont, ShapedText};
use smallvec::SmallVec;

/// Largest font size in texels; larger sizes are clamped (a glyph bitmap at
/// this size is at most a few hundred KiB).
pub const MAX_FONT_PX: f32 = 512.0;

/// A font loaded into a [`TextSystem`]. Ids are never reused.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct FontId(pub u32);

impl FontId {
    /// The first font loaded: DejaVu Sans with the `default-font` feature.
    pub const DEFAULT: Self = Self(0);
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
            Self::Invalid(msg) => write!(f, "invalid font data: {msg}"),
            Self::NoGlyphs => f.write_str("font has no glyphs"),
        }
    }
}

impl std::error::Error for FontError {}

/// Fonts plus the glyph cache. One per UI; the painter borrows it to draw text.
pub struct TextSystem {
    /// Shared so the embedded fonts are parsed once per process, not per UI
    /// (parsing DejaVu Sans takes tens of milliseconds).
    fonts: Vec<Arc<fontdue::Font>>,
    /// The same fonts for harfrust (same index as `fonts`; a clone shares
    /// the parsed tables).
    shapers: Vec<harfrust::Font>,
    /// The bytes of each font (same index as `fonts`): fontdue keeps no
    /// outlines, and glyphs drawn at an angle are filled from them.
    font_data: Vec<FontData>,
    /// Fonts tried, in order, for characters the style's font lacks.
    fallbacks: Vec<FontId>,
    /// Per font (same index as `fonts`): no layout lookup sees its space
    /// glyph, so its ASCII words may be shaped and cached one by one.
    inert_space: Vec<bool>,
    plans: shape::PlanCache,
    words: word_cache::WordCache,
    cache: GlyphCache,
    masks: mask_cache::MaskCache,
    outlines: OutlineCache,
    #[cfg(feature = "default-font")]
    bold: Option<FontId>,
}

impl fmt::Debug for TextSystem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("TextSystem")
            .field("fonts", &self.fonts.len())
            .field("fallbacks", &self.fallbacks)
            .field("cached_glyphs", &self.cache.len())
            .field("rasterizations", &self.cache.rasterizations())
            .field("cached_outlines", &self.outlines.len())
            .finish()
    }
}

impl Default for TextSystem {
    fn default() -> Self {
        Self::new()
    }
}

impl TextSystem {
    /// A text system with the default font loaded as [`FontId::DEFAULT`] (with
    /// the `default-font` feature; otherwise empty).
    pub fn new() -> Self {
        #[allow(unused_mut, reason = "mutated only with the default-font feature")]
        let mut ts = Self::without_fonts();
        #[cfg(feature = "default-font")]
        {
            static REGULAR: OnceLock<Option<Parsed>> = OnceLock::new();
            // The embedded font is known-good; failure would only mean a broken build.
            if let Some(f) =
                REGULAR.get_or_init(|| parse_font(FontData::Static(dejavu::sans::regular())).ok())
            {
                ts.push_font(f.clone());
            }
        }
        ts
    }

    /// A text system with no fonts (text lays out empty until one is added).
    pub fn without_fonts() -> Self {
        Self {
            fonts: Vec::new(),
            shapers: Vec::new(),
            font_data: Vec::new(),
            fallbacks: Vec::new(),
            inert_space: Vec::new(),
            plans: shape::PlanCache::default(),
            words: word_cache::WordCache::default(),
            cache: GlyphCache::default(),
            masks: mask_cache::MaskCache::default(),
            outlines: OutlineCache::default(),
            #[cfg(feature = "default-font")]
            bold: None,
        }
    }

    /// Loads a TrueType / OpenType font from bytes.
    pub fn add_font(&mut self, bytes: &[u8]) -> Result<FontId, FontError> {
        let font = parse_font(FontData::Shared(Arc::new(bytes.to_vec())))?;
        Ok(self.push_font(font))
    }

    /// Loads a font and appends it to the fallback chain: characters that a
    /// style's font lacks (a script, symbols, emoji) are shaped with the
    /// first fallback font that has them, in the order they were added.
    pub fn add_fallback_font(&mut self, bytes: &[u8]) -> Result<FontId, FontError> {
        let id = self.add_font(bytes)?;
        self.fallbacks.push(id);
        Ok(id)
    }

    /// Sets the fallback chain (fonts already loaded; unknown ids are
    /// skipped when shaping). See [`TextSystem::add_fallback_font`].
    pub fn set_fallback_fonts(&mut self, fonts: &[FontId]) {
        self.fallbacks.clear();
        self.fallbacks.extend_from_slice(fonts);
    }

    /// The fallback chain, in order.
    pub fn fallback_fonts(&self) -> &[FontId] {
        &self.fallbacks
    }

    fn push_font(&mut self, font: Parsed) -> FontId {
        // Saturates only past four billion fonts, which do not fit in memory.
        let id = FontId(u32::try_from(self.fonts.len()).unwrap_or(u32::MAX));
        self.fonts.push(font.raster);
        self.shapers.push(font.shaper);
        self.font_data.push(font.data);
        self.inert_space.push(font.inert_space);
        id
    }

    /// DejaVu Sans Bold, loaded on first use.
    #[cfg(feature = "default-font")]
    pub fn default_bold(&mut self) -> Result<FontId, FontError> {
        if let Some(id) = self.bold {
            return Ok(id);
        }
        static BOLD: OnceLock<Result<Parsed, FontError>> = OnceLock::new();
        let font = BOLD
            .get_or_init(|| parse_font(FontData::Static(dejavu::sans::bold())))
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

    /// The style's font (or the default) then the fallbacks, each once.
    fn chain(&self, font: FontId) -> SmallVec<[ChainFont<'_>; 4]> {
        let mut chain = SmallVec::new();
        let Some((id, _)) = self.resolve(font) else {
            return chain;
        };
        for f in std::iter::once(id).chain(self.fallbacks.iter().copied()) {
            let i = f.0 as usize;
            if chain.iter().any(|c: &ChainFont<'_>| c.id == f) {
                continue;
            }
            if let (Some(raster), Some(shaper)) = (self.fonts.get(i), self.shapers.get(i)) {
                chain.push(ChainFont {
                    id: f,
                    raster,
                    shaper,
                    inert_space: self.inert_space.get(i).copied().unwrap_or(false),
                });
            }
        }
        chain
    }

    pub(crate) fn shape(&self, text: &str, style: &TextStyle) -> Option<ShapedText> {
        shape::Shaper::new(&self.plans, Some(&self.words)).shape(
            &self.chain(style.font),
            text,
            style.effective_size(),
            style.direction,
            None,
        )
    }

    /// Lays out `text` in `style` within `max_width` texels (`f32::INFINITY`
    /// or NaN: unbounded). Never panics; any input gives a finite layout.
    pub fn layout(&self, text: &str, style: &TextStyle, max_width: f32) -> TextLayout {
        match self.shape(text, style) {
            Some(s) => self.layout_shaped(&s, style, max_width),
            None => TextLayout::empty(),
        }
    }

    /// Lays out `shaped` (shaped by this system) for `style` within
    /// `max_width` texels; the ellipsis glyphs are looked up only when
    /// `style` ellipsizes.
    pub(crate) fn layout_shaped(
        &self,
        shaped: &ShapedText,
        style: &TextStyle,
        max_width: f32,
    ) -> TextLayout {
        let ellipsis = match style.overflow {
            TextOverflow::Ellipsis => self
                .resolve(shaped.font)
                .map(|(id, f)| shape::ellipsis(id, f, shaped.px, shaped.text_len)),
            TextOverflow::Clip => None,
        };
        layout::layout(shaped, style, max_width, ellipsis.as_ref())
    }

    /// Lays `text` along `path` (see [`on_path`]): shaped and kerned like
    /// [`TextSystem::layout`] (one line: `'\n'` does not break), each glyph's
    /// mid-baseline point on the path. Never panics; a degenerate path or
    /// non-finite options give an empty layout or are treated as 0.
    pub fn layout_on_path(
        &self,
        text: &str,
        style: &TextStyle,
        path: &dyn TextPath,
        options: &PathTextOptions,
    ) -> PathTextLayout {
        let mut outlines = Vec::new();
        let Some(shaped) = shape::Shaper::new(&self.plans, Some(&self.words)).shape(
            &self.chain(style.font),
            text,
            style.effective_size(),
            style.direction,
            Some(&mut outlines),
        ) else {
            return PathTextLayout::empty();
        };
        on_path::layout(&shaped, &outlines, self.x_height(style), path, options)
    }

    /// The x-height of `style`'s font in texels (the height of 'x'; half the
    /// size when the font has no 'x').
    pub fn x_height(&self, style: &TextStyle) -> f32 {
        let px = style.effective_size();
        match self.resolve(style.font) {
            Some((_, f)) if f.lookup_glyph_index('x') != 0 => {
                let h = f.metrics('x', px).bounds.height;
                if h.is_finite() && h > 0.0 {
                    h
                } else {
                    px * 0.5
                }
            }
            _ => px * 0.5,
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

    /// Bytes held by cached glyph bitmaps (bitmaps plus per-entry
    /// overhead), at most [`CacheLimits::glyph_bytes`] plus the last glyph.
    pub fn cached_glyph_bytes(&self) -> usize {
        self.cache.bytes()
    }

    /// Glyph bitmaps evicted since creation to stay within the budget.
    pub fn glyph_evictions(&self) -> u64 {
        self.cache.evictions()
    }

    /// Number of cached glyph outlines, and the bytes accounted to them (at
    /// most [`CacheLimits::outline_bytes`] plus the last outline).
    pub fn cached_outlines(&self) -> (usize, usize) {
        (self.outlines.len(), self.outlines.bytes())
    }

    /// Applies the glyph and outline budgets of `limits`
    /// ([`CacheLimits::glyph_bytes`], [`CacheLimits::outline_bytes`]),
    /// evicting down to them now. Drawing is unchanged: evicted glyphs are
    /// rasterized again, identically.
    pub fn set_cache_limits(&mut self, limits: &CacheLimits) {
        self.cache.set_budget(limits.glyph_bytes);
        self.masks.set_budget(limits.glyph_bytes);
        self.outlines.set_budget(limits.outline_bytes);
        self.words.lock().set_budget(limits.glyph_bytes);
    }

    /// Drops all cached glyph bitmaps and outlines (e.g. after a UI scale change).
    pub fn clear_glyph_cache(&mut self) {
        self.cache.clear();
        self.masks.clear();
        self.outlines.clear();
    }

    /// Glyph outlines built since creation (for glyphs drawn along a path).
    /// Drawing the same glyphs again builds nothing.
    pub fn outline_builds(&self) -> u64 {
        self.outlines.builds()
    }

    /// The outline of a glyph in font units (y up), built on first request;
    /// `None` for glyphs without one (spaces) or an unknown font.
    pub(crate) fn outline(&mut self, font: FontId, glyph: u16) -> Option<&tiny_skia::Path> {
        let data = self.font_data.get(font.0 as usize)?;
        self.outlines.get_or_build(font, glyph, data.bytes())
    }

    /// Font units per em of a loaded font (what outlines are measured in).
    pub(crate) fn units_per_em(&self, font: FontId) -> Option<f32> {
        let f = self.fonts.get(font.0 as usize)?;
        let u = f.units_per_em();
        (u.is_finite() && u > 0.0).then_some(u)
    }

    /// The merged coverage of every glyph of `layout` at `px` texels per em
    /// ([`mask_cache`]), made on first request; `None` when the text is to
    /// be drawn glyph by glyph.
    pub(crate) fn text_mask(&mut self, layout: &TextLayout, px: f32) -> Option<&TextMask> {
        self.masks
            .get_or_build(layout, px, &mut self.cache, &self.fonts)
    }

    /// Whole-text coverage masks made since creation (one per distinct
    /// text and size drawn; drawing it again makes none).
    pub fn text_mask_builds(&self) -> u64 {
        self.masks.builds()
    }

    /// Number of cached whole-text coverage masks, and the bytes accounted
    /// to them (at most [`CacheLimits::glyph_bytes`] plus the last mask).
    pub fn cached_text_masks(&self) -> (usize, usize) {
        (self.masks.len(), self.masks.bytes())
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

/// The bytes a font was loaded from.
#[derive(Clone)]
enum FontData {
    /// Embedded in the binary (the default fonts).
    #[cfg_attr(
        not(feature = "default-font"),
        allow(dead_code, reason = "only the default fonts are embedded")
    )]
    Static(&'static [u8]),
    /// Copied from [`TextSystem::add_font`]'s argument (a `Vec` so harfrust
    /// can share it without another copy).
    Shared(Arc<Vec<u8>>),
}

impl FontData {
    fn bytes(&self) -> &[u8] {
        match self {
            Self::Static(b) => b,
            Self::Shared(b) => b,
        }
    }

    /// The same bytes for harfrust, shared (no copy).
    fn blob(&self) -> harfrust::font::Blob {
        match self {
            Self::Static(b) => harfrust::font::Blob::from(*b),
            Self::Shared(b) => {
                let shared: Arc<dyn AsRef<[u8]> + Send + Sync> = b.clone();
                harfrust::font::Blob::from(shared)
            }
        }
    }
}

/// A font parsed for rasterizing and for shaping, with its bytes.
#[derive(Clone)]
struct Parsed {
    raster: Arc<fontdue::Font>,
    shaper: harfrust::Font,
    data: FontData,
    /// See [`TextSystem::inert_space`].
    inert_space: bool,
}

/// Parses font bytes. fontdue parses untrusted tables; a malformed font must
/// be an error, not a crash.
/// Most code points the format 12 / 13 groups of a font's `cmap` may cover
/// together: every Unicode scalar value a few times over. fontdue visits
/// each mapped code point once while parsing, and one crafted group can
/// span 2³² of them (a fuzz finding: minutes per font).
const MAX_CMAP_CODE_POINTS: u64 = 4 * 0x11_0000;

/// Code points covered by the format 12 and 13 groups of the first face's
/// `cmap` tables (read from the raw tables; 0 when missing or cut short).
/// Every table record tagged `cmap` counts: a crafted directory may list
/// several, and fontdue's parser need not pick the one a binary search
/// finds (a fuzz timeout: 67 s for one font).
fn cmap_code_points(bytes: &[u8]) -> u64 {
    let Ok(face) = ttf_parser::RawFace::parse(bytes, 0) else {
        return 0;
    };
    let tag = ttf_parser::Tag::from_bytes(b"cmap");
    let mut total = 0u64;
    for record in face.table_records {
        if record.tag != tag {
            continue;
        }
        let (start, len) = (record.offset as usize, record.length as usize);
        let Some(cmap) = face.data.get(start..start.saturating_add(len)) else {
            continue;
        };
        total = total.saturating_add(cmap_table_code_points(cmap));
        if total > MAX_CMAP_CODE_POINTS {
            return total;
        }
    }
    total
}

/// [`cmap_code_points`] of one `cmap` table.
fn cmap_table_code_points(cmap: &[u8]) -> u64 {
    let u16_at = |d: &[u8], at: usize| d.get(at..at + 2).map(|b| u16::from_be_bytes([b[0], b[1]]));
    let u32_at = |d: &[u8], at: usize| {
        d.get(at..at + 4)
            .map(|b| u32::from_be_bytes([b[0], b[1], b[2], b[3]]))
    };
    let tables = u16_at(cmap, 2).unwrap_or(0);
    let mut total = 0u64;
    for t in 0..usize::from(tables) {
        let Some(offset) = u32_at(cmap, 4 + t * 8 + 4) else {
            break;
        };
        let Some(sub) = usize::try_from(offset).ok().and_then(|o| cmap.get(o..)) else {
            continue;
        };
        if !matches!(u16_at(sub, 0), Some(12 | 13)) {
            continue;
        }
        let groups = u32_at(sub, 12).unwrap_or(0);
        for g in 0..groups as usize {
            let (Some(start), Some(end)) = (u32_at(sub, 16 + g * 12), u32_at(sub, 20 + g * 12))
            else {
                break;
            };
            total += u64::from(end.saturating_sub(start)) + 1;
            if total > MAX_CMAP_CODE_POINTS {
                return total;
            }
        }
    }
    total
}

fn parse_font(data: FontData) -> Result<Parsed, FontError> {
    let bytes = data.bytes();
    if cmap_code_points(bytes) > MAX_CMAP_CODE_POINTS {
        return Err(FontError::Invalid(
            "cmap maps more code points than Unicode has",
        ));
    }
    let settings = fontdue::FontSettings::default();
    let parsed = std::panic::catch_unwind(|| fontdue::Font::from_bytes(bytes, settings))
        .map_err(|_| FontError::Invalid("font parser failed"))?;
    let font = parsed.map_err(FontError::Invalid)?;
    if font.glyph_count() == 0 {
        return Err(FontError::NoGlyphs);
    }
    let shaper = std::panic::catch_unwind(|| harfrust::Font::new(data.blob(), 0))
        .ok()
        .flatten()
        .ok_or(FontError::Invalid("the shaper rejected the font"))?;
    let space = harfrust::ShaperFont::new(&shaper).nominal_glyph(u32::from(' '));
    let inert_space = space.is_some_and(|g| space_context::space_is_inert(bytes, g.to_u32()));
    Ok(Parsed {
        raster: Arc::new(font),
        shaper,
        data,
        inert_space,
    })
}
