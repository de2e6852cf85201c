//! Mapping between byte offsets of a one-line [`TextLayout`] and x positions
//! (texels from the layout's left edge): caret placement and pointer hits,
//! in shaped and bidirectional text.
//!
//! Glyphs come in visual order; a cluster (a ligature, a base with its
//! marks) is one or more glyphs with the same source byte. A caret before a
//! left-to-right cluster sits at its left edge, before a right-to-left one
//! at its right edge; a caret between two characters of one cluster (the
//! "f" and "i" of a ligature) divides the cluster's width by bytes.

use diegetic::TextLayout;

/// The visual extent `(left, right)` of the cluster starting at `byte`, and
/// whether it is right-to-left; `None` when no glyph starts there.
fn cluster(layout: &TextLayout, byte: usize) -> Option<(f32, f32, bool)> {
    let mut out: Option<(f32, f32, bool)> = None;
    for g in layout.glyphs().iter().filter(|g| g.byte as usize == byte) {
        let (l, r) = (g.pen_x, g.pen_x + g.advance);
        out = Some(match out {
            None => (l, r, g.rtl),
            Some((a, b, rtl)) => (a.min(l), b.max(r), rtl),
        });
    }
    out
}

/// Where the source text of the layout ends (its last line's bytes).
fn text_end(layout: &TextLayout) -> usize {
    layout.lines().last().map_or(0, |l| l.bytes.end)
}

/// The x of a caret before the char at `byte` (after the last one for
/// `byte` ≥ the text's end), texels from the layout's left edge.
pub fn caret_x(layout: &TextLayout, byte: usize) -> f32 {
    let glyphs = layout.glyphs();
    if glyphs.is_empty() {
        return 0.0;
    }
    // The cluster holding `byte`: the last cluster start at or before it.
    let start = glyphs
        .iter()
        .map(|g| g.byte as usize)
        .filter(|&b| b <= byte)
        .max();
    let end_of = |c: usize| {
        glyphs
            .iter()
            .map(|g| g.byte as usize)
            .filter(|&b| b > c)
            .min()
            .unwrap_or_else(|| text_end(layout).max(c + 1))
    };
    match start.and_then(|c| cluster(layout, c).map(|x| (c, x))) {
        Some((c, (left, right, rtl))) => {
            let end = end_of(c);
            let t = if byte >= end {
                1.0
            } else {
                (byte - c) as f32 / (end - c) as f32
            };
            if rtl {
                right - (right - left) * t
            } else {
                left + (right - left) * t
            }
        }
        // Before every cluster (leading characters without glyphs): the
        // line's start edge.
        None => match layout.lines().first() {
            Some(l) if l.rtl => glyphs
                .iter()
                .map(|g| g.pen_x + g.advance)
                .fold(0.0, f32::max),
            _ => glyphs.iter().map(|g| g.pen_x).fold(f32::INFINITY, f32::min),
        },
    }
}

/// The byte offset nearest to `x` (texels from the layout's left edge): the
/// glyph under `x`, its half toward the text before it → before its
/// cluster, the other half → after it (within a ligature, by bytes). The
/// caller snaps the result to a grapheme boundary.
pub fn byte_at_x(layout: &TextLayout, text_len: usize, x: f32) -> usize {
    let glyphs = layout.glyphs();
    let Some(first) = glyphs.first() else {
        return 0;
    };
    let g = glyphs
        .iter()
        .find(|g| x < g.pen_x + g.advance)
        .or_else(|| glyphs.last())
        .unwrap_or(first);
    let c = g.byte as usize;
    let Some((left, right, rtl)) = cluster(layout, c) else {
        return text_len;
    };
    let end = glyphs
        .iter()
        .map(|g| g.byte as usize)
        .filter(|&b| b > c)
        .min()
        .unwrap_or(text_len)
        .min(text_len)
        .max(c);
    if x < left && !rtl {
        return c;
    }
    if x >= right {
        return if rtl { c } else { end };
    }
    let w = (right - left).max(f32::MIN_POSITIVE);
    let t = ((x - left) / w).clamp(0.0, 1.0);
    let t = if rtl { 1.0 - t } else { t };
    // The nearest of the cluster's byte offsets to the fraction `t`.
    let n = end - c;
    let at = (0..=n)
        .min_by(|&a, &b| {
            let da = (a as f32 - n as f32 * t).abs();
            let db = (b as f32 - n as f32 * t).abs();
            da.total_cmp(&db)
        })
        .unwrap_or(0);
    c + at
}

/// The visual spans `(left, right)` (texels from the layout's left edge) of
/// the text in `bytes`: one per run of neighbouring selected glyphs, so a
/// selection across a change of direction is as many boxes as it shows.
/// Clusters are selected whole when their first byte is in `bytes`.
pub fn selection_spans(layout: &TextLayout, bytes: std::ops::Range<usize>) -> Vec<(f32, f32)> {
    let mut spans: Vec<(f32, f32)> = Vec::new();
    let mut open = false;
    for g in layout.glyphs() {
        if bytes.contains(&(g.byte as usize)) {
            let (l, r) = (g.pen_x, g.pen_x + g.advance);
            match spans.last_mut() {
                Some(last) if open => *last = (last.0.min(l), last.1.max(r)),
                _ => spans.push((l, r)),
            }
            open = true;
        } else {
            open = false;
        }
    }
    spans
}
