//! How a block of text is laid out: font, size, alignment, wrapping, truncation.

use super::FontId;
use super::shape::TextDirection;

/// Horizontal alignment of each line inside the layout width.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum TextAlign {
    /// Lines start where the paragraph's direction starts: the left edge
    /// (x = 0) for left-to-right text, the right edge for right-to-left.
    #[default]
    Start,
    /// Lines are centred (offsets rounded to whole texels).
    Center,
    /// Lines end where the paragraph's direction ends: the right edge of
    /// the width for left-to-right text, the left edge for right-to-left.
    End,
}

/// Whether lines break to fit the maximum width.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum TextWrap {
    /// Break at spaces; a word longer than the line is broken between characters.
    #[default]
    Word,
    /// One line per paragraph (`'\n'` still breaks); long lines overflow or are
    /// ellipsized according to [`TextOverflow`].
    None,
}

/// What happens to text that does not fit.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum TextOverflow {
    /// Keep the glyphs; the painter's clip cuts them.
    #[default]
    Clip,
    /// End the last visible line with "…" so it fits the width.
    Ellipsis,
}

/// The style of a text block. Sizes are in **texels** (canvas pixels).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TextStyle {
    /// The font; an unknown id falls back to the first loaded font.
    pub font: FontId,
    /// Font size in texels per em. NaN, negative and zero give an empty-looking
    /// layout; values above [`MAX_FONT_PX`](super::MAX_FONT_PX) are clamped.
    pub size: f32,
    /// Line advance as a multiple of the font's natural line height (ascent −
    /// descent + line gap). `1.0` is the font's own spacing; clamped to `0..=10`.
    pub line_height: f32,
    /// Horizontal alignment of lines.
    pub align: TextAlign,
    /// Line breaking.
    pub wrap: TextWrap,
    /// Maximum number of lines kept; `None` keeps all.
    pub max_lines: Option<u32>,
    /// Truncation behaviour when text does not fit the width or `max_lines`.
    pub overflow: TextOverflow,
    /// Base direction of each paragraph (default [`TextDirection::Auto`]:
    /// from its first strong character). [`TextAlign::Start`] and
    /// [`TextAlign::End`] follow it.
    pub direction: TextDirection,
}

impl Default for TextStyle {
    fn default() -> Self {
        Self {
            font: FontId::DEFAULT,
            size: 16.0,
            line_height: 1.0,
            align: TextAlign::Start,
            wrap: TextWrap::Word,
            max_lines: None,
            overflow: TextOverflow::Clip,
            direction: TextDirection::Auto,
        }
    }
}

impl TextStyle {
    /// The default style at `size` texels.
    pub fn sized(size: f32) -> Self {
        Self {
            size,
            ..Self::default()
        }
    }

    /// Builder: font.
    pub fn with_font(mut self, font: FontId) -> Self {
        self.font = font;
        self
    }

    /// Builder: alignment.
    pub fn with_align(mut self, align: TextAlign) -> Self {
        self.align = align;
        self
    }

    /// Builder: wrapping.
    pub fn with_wrap(mut self, wrap: TextWrap) -> Self {
        self.wrap = wrap;
        self
    }

    /// Builder: maximum line count.
    pub fn with_max_lines(mut self, max_lines: Option<u32>) -> Self {
        self.max_lines = max_lines;
        self
    }

    /// Builder: overflow behaviour.
    pub fn with_overflow(mut self, overflow: TextOverflow) -> Self {
        self.overflow = overflow;
        self
    }

    /// Builder: the paragraphs' base direction.
    pub fn with_direction(mut self, direction: TextDirection) -> Self {
        self.direction = direction;
        self
    }

    /// Builder: line height factor.
    pub fn with_line_height(mut self, line_height: f32) -> Self {
        self.line_height = line_height;
        self
    }

    /// Size after sanitising: `0.0` for NaN / non-positive, clamped to the maximum.
    pub fn effective_size(&self) -> f32 {
        if self.size > 0.0 {
            self.size.min(super::MAX_FONT_PX)
        } else {
            0.0
        }
    }

    pub(crate) fn effective_line_height(&self) -> f32 {
        if self.line_height >= 0.0 {
            self.line_height.min(10.0)
        } else {
            1.0
        }
    }

    /// True when `other` needs new glyph shaping (font or size changed), as
    /// opposed to only re-wrapping.
    pub(crate) fn shaping_differs(&self, other: &Self) -> bool {
        self.font != other.font
            || self.direction != other.direction
            || self.effective_size().to_bits() != other.effective_size().to_bits()
    }

    /// Bitwise equality (NaN-safe) used for cache invalidation.
    pub(crate) fn same_as(&self, other: &Self) -> bool {
        !self.shaping_differs(other)
            && self.line_height.to_bits() == other.line_height.to_bits()
            && self.align == other.align
            && self.wrap == other.wrap
            && self.max_lines == other.max_lines
            && self.overflow == other.overflow
    }
}
