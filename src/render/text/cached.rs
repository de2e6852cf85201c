//! A text block that re-shapes and re-wraps only when its inputs change.

use crate::geom::Size;

use super::layout::{self, TextLayout};
use super::shape::{GlyphKind, ShapedGlyph, ShapedText};
use super::{TextStyle, TextSystem};

/// Source text + style with its cached shaping and layout, owned by a widget.
///
/// Following parley's "shape once, re-wrap often": changing the text, font or
/// size re-shapes; changing only the width, alignment, wrapping, line height or
/// truncation re-wraps the existing shaping; asking again with nothing changed
/// returns the cached [`TextLayout`] without any work.
#[derive(Clone, Debug)]
pub struct CachedText {
    text: String,
    style: TextStyle,
    shaped: Option<ShapedText>,
    /// Non-empty while the shaped glyphs are folded into the layout: when
    /// the layout shows every shaped glyph unchanged (no line cut, no
    /// ellipsis), its glyphs already hold all of a shaped glyph but the
    /// kind, level and break opportunity, so only those stay here and `shaped.glyphs` is
    /// empty — one copy of each glyph instead of two. A re-wrap rebuilds
    /// the shaped glyphs from both first (no re-shaping).
    folded: Box<[GlyphRest]>,
    layout: Option<(u32, TextLayout)>,
    /// Counts (saturating; 32 bits keep a label within its memory goal).
    shapes: u32,
    layouts: u32,
}

/// What a shaped glyph has that its laid-out twin does not.
#[derive(Clone, Copy, Debug)]
struct GlyphRest {
    kind: GlyphKind,
    level: u8,
    break_before: bool,
}

impl CachedText {
    /// A block showing `text` in `style`; nothing is computed until first use.
    pub fn new(text: impl Into<String>, style: TextStyle) -> Self {
        Self {
            text: text.into(),
            style,
            shaped: None,
            folded: Box::default(),
            layout: None,
            shapes: 0,
            layouts: 0,
        }
    }

    /// The source text.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// The style.
    pub fn style(&self) -> &TextStyle {
        &self.style
    }

    /// Replaces the text; returns true (and invalidates) only if it differs.
    pub fn set_text(&mut self, text: &str) -> bool {
        if self.text == text {
            return false;
        }
        self.text.clear();
        self.text.push_str(text);
        self.shaped = None;
        self.folded = Box::default();
        self.layout = None;
        true
    }

    /// Replaces the style; returns true only if it differs. Only a font or size
    /// change discards the shaping.
    pub fn set_style(&mut self, style: TextStyle) -> bool {
        if self.style.same_as(&style) {
            return false;
        }
        if self.style.shaping_differs(&style) {
            self.shaped = None;
            self.folded = Box::default();
        } else {
            // The layout is dropped: take the glyphs folded into it back.
            self.unfold();
        }
        self.layout = None;
        self.style = style;
        true
    }

    /// The layout for `max_width` texels (NaN / infinite: unbounded), rebuilt
    /// only when something changed since the last call.
    pub fn layout(&mut self, text_system: &TextSystem, max_width: f32) -> &TextLayout {
        let width_bits = max_width.to_bits();
        let fresh = matches!(&self.layout, Some((w, _)) if *w == width_bits);
        if !fresh {
            self.unfold();
            if self.shaped.is_none() {
                self.shaped = text_system.shape(&self.text, &self.style);
                self.shapes = self.shapes.saturating_add(1);
            }
            let laid = match &self.shaped {
                Some(s) => text_system.layout_shaped(s, &self.style, max_width),
                None => TextLayout::empty(),
            };
            self.layouts = self.layouts.saturating_add(1);
            self.layout = Some((width_bits, laid));
            self.fold();
        }
        // Always filled above; the closure never runs.
        &self
            .layout
            .get_or_insert_with(|| (width_bits, TextLayout::empty()))
            .1
    }

    /// Moves the shaped glyphs into the layout's (see `folded`) when the
    /// layout holds each of them, in order, with the same glyph, source
    /// byte, advance and bitmap box; otherwise keeps both.
    fn fold(&mut self) {
        let (Some(shaped), Some((_, laid))) = (&mut self.shaped, &self.layout) else {
            return;
        };
        let same = |s: &ShapedGlyph, p: &layout::PositionedGlyph| {
            s.glyph == p.glyph
                && s.font == p.font
                && (s.level % 2 == 1) == p.rtl
                && s.byte == p.byte
                && s.advance.to_bits() == p.advance.to_bits()
                && (s.left, s.top, s.width, s.height) == (p.left, p.top, p.width, p.height)
        };
        if shaped.glyphs.is_empty()
            || shaped.glyphs.len() != laid.glyphs.len()
            || !shaped
                .glyphs
                .iter()
                .zip(&laid.glyphs)
                .all(|(s, p)| same(s, p))
        {
            return;
        }
        self.folded = shaped
            .glyphs
            .iter()
            .map(|g| GlyphRest {
                kind: g.kind,
                level: g.level,
                break_before: g.break_before,
            })
            .collect();
        shaped.glyphs = Vec::new();
    }

    /// Rebuilds the shaped glyphs folded into the layout, exactly as shaped.
    fn unfold(&mut self) {
        if self.folded.is_empty() {
            return;
        }
        let rest = std::mem::take(&mut self.folded);
        match (&mut self.shaped, &self.layout) {
            (Some(shaped), Some((_, laid))) => {
                shaped.glyphs = laid
                    .glyphs
                    .iter()
                    .zip(&rest)
                    .map(|(p, r)| ShapedGlyph {
                        byte: p.byte,
                        glyph: p.glyph,
                        font: p.font,
                        advance: p.advance,
                        kind: r.kind,
                        level: r.level,
                        break_before: r.break_before,
                        left: p.left,
                        top: p.top,
                        width: p.width,
                        height: p.height,
                    })
                    .collect();
            }
            // Folding needs both and only `set_text` / `set_style` drop
            // them, clearing or unfolding first; shape again if not.
            _ => self.shaped = None,
        }
    }

    /// The measured size for `max_width` (see [`TextLayout::size`]).
    pub fn measure(&mut self, text_system: &TextSystem, max_width: f32) -> Size {
        self.layout(text_system, max_width).size()
    }

    /// The last computed layout, if any (no work done).
    pub fn current_layout(&self) -> Option<&TextLayout> {
        self.layout.as_ref().map(|(_, l)| l)
    }

    /// How many times the text was shaped (for tests and profiling; stops
    /// at `u32::MAX`).
    pub fn shape_count(&self) -> u64 {
        u64::from(self.shapes)
    }

    /// How many times a layout was built (for tests and profiling; stops at
    /// `u32::MAX`).
    pub fn layout_count(&self) -> u64 {
        u64::from(self.layouts)
    }
}
