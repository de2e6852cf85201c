//! Mapping between byte offsets of a one-line [`TextLayout`] and x positions
//! (texels from the layout's left edge): caret placement and pointer hits.

use diegetic::TextLayout;

/// The x of a caret before the char at `byte` (at the end for `byte` ≥ the
/// last glyph), texels from the layout's left edge.
pub fn caret_x(layout: &TextLayout, byte: usize) -> f32 {
    let glyphs = layout.glyphs();
    match glyphs.iter().find(|g| g.byte as usize >= byte) {
        Some(g) => g.pen_x,
        None => glyphs.last().map_or(0.0, |g| g.pen_x + g.advance),
    }
}

/// The char boundary nearest to `x` (texels from the layout's left edge):
/// left half of a glyph → before it, right half → after it.
pub fn byte_at_x(layout: &TextLayout, text_len: usize, x: f32) -> usize {
    let glyphs = layout.glyphs();
    for (i, g) in glyphs.iter().enumerate() {
        if x < g.pen_x + g.advance / 2.0 {
            return g.byte as usize;
        }
        if x < g.pen_x + g.advance {
            return glyphs.get(i + 1).map_or(text_len, |n| n.byte as usize);
        }
    }
    text_len
}
