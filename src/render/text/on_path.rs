//! Text along a path, with the semantics of SVG `textPath`.
//!
//! The text is shaped exactly like straight text (same glyphs, advances and
//! kerning from the same `shape` step), then each glyph is placed so that
//! the centre of its advance on the baseline (its *mid-baseline* point) lies
//! on the path at that point's arc-length position, rotated so its baseline
//! follows the tangent there. Glyphs are drawn from their outlines
//! ([`Painter::draw_text_on_path`](crate::render::Painter::draw_text_on_path)),
//! so they are as crisp at 37° as upright.
//!
//! Any path works through the small [`TextPath`] trait (arc length, point and
//! tangent at a distance, curvature); `diegetic::spline::Spline<Vec2>`
//! implements it.
//!
//! All distances are **texels** in the path's space (texture space for a
//! widget: origin top-left, y down).

use glam::Vec2;

use crate::geom::Rect;

use super::FontId;
use super::shape::{OutlineBox, ShapedGlyph, ShapedText};

/// A curve text can follow, parameterised by arc length.
///
/// Coordinates are texels in texture space (origin top-left, y down). The
/// **normal** of a path is its unit tangent rotated by +90° in those
/// coordinates, `(-t.y, t.x)`: on screen (y down) that is the right-hand side
/// of the direction of travel. Text on the path's left side (the default)
/// stands on the opposite side, so its "up" is `-normal`.
pub trait TextPath {
    /// Arc length, texels. Non-finite or non-positive: nothing is laid out.
    fn length(&self) -> f32;

    /// Whether the path is a closed loop (text wraps around it).
    fn is_closed(&self) -> bool;

    /// The point and the unit tangent at arc length `s` texels from the start,
    /// `s` in `0..=length()`.
    fn point_and_tangent(&self, s: f32) -> (Vec2, Vec2);

    /// Signed curvature at arc length `s`, 1/texels: `(x'y'' − y'x'') / |v|³`
    /// in texture coordinates, positive when the path bends toward its normal
    /// (clockwise on a y-down screen). A circle traversed clockwise on screen
    /// has curvature `1/r`.
    fn curvature_at_distance(&self, s: f32) -> f32;
}

/// Where the text starts along the path (SVG `startOffset`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StartOffset {
    /// Texels of arc length from the start of the path (after [`PathSide`]
    /// has chosen the direction).
    Texels(f32),
    /// A fraction of the path's length (`0.5`: the middle).
    Fraction(f32),
}

impl Default for StartOffset {
    fn default() -> Self {
        Self::Texels(0.0)
    }
}

/// Which point of the text sits at the start offset (SVG `text-anchor`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum TextAnchor {
    /// The text begins at the offset.
    #[default]
    Start,
    /// The text is centred on the offset.
    Middle,
    /// The text ends at the offset.
    End,
}

/// How glyphs follow the path (SVG `method`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum PathMethod {
    /// Glyphs keep their shape and size; each is rotated and moved as a whole.
    #[default]
    Align,
    /// The text is stretched along the path so it fills the length available
    /// at its anchor: from the offset to the end for [`TextAnchor::Start`],
    /// from the start to the offset for [`TextAnchor::End`], symmetrically
    /// around the offset for [`TextAnchor::Middle`], the whole loop on a
    /// closed path. Advances and glyph widths are scaled by the same factor
    /// (each glyph by an affine transform; outlines are not bent).
    Stretch,
}

/// Which side of the path the text stands on (SVG 2 `side`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum PathSide {
    /// On the left of the direction of travel, reading from the path's start.
    #[default]
    Left,
    /// On the right: the path is traversed from its end backwards (the start
    /// offset is measured from the end), so the text is mirrored across it.
    Right,
}

/// How advances are measured along a curved path (SVG `spacing`). The
/// default here is [`PathSpacing::Auto`] (SVG's is `exact`): on straight
/// stretches both are the same, on bends auto reads better.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum PathSpacing {
    /// Advances are arc length on the path itself: on the inside of a bend
    /// the tops of the glyphs crowd, on the outside they gape.
    Exact,
    /// Advances are measured along the curve offset to the middle of the
    /// x-height (`ds_offset = (1 + κ·h)·ds` with `h` the height above the
    /// path, κ as in [`TextPath::curvature_at_distance`]), so letters keep their straight
    /// spacing where the eye reads it. With [`PathMethod::Align`], a glyph
    /// whose ink box would still overlap its predecessor's (the outside of a
    /// bend fans the glyph bottoms together, the inside the tops) is moved on
    /// along the path until they are apart, by at most one em.
    #[default]
    Auto,
}

/// How text is laid along a path. Lengths in texels.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct PathTextOptions {
    /// Where the anchor point of the text goes along the path.
    pub start_offset: StartOffset,
    /// Which point of the text sits at the start offset.
    pub anchor: TextAnchor,
    /// Align (rigid glyphs) or stretch (fill the available length).
    pub method: PathMethod,
    /// The side of the path the text stands on.
    pub side: PathSide,
    /// How advances are measured on a bend.
    pub spacing: PathSpacing,
    /// Extra space between consecutive glyphs, texels (may be negative; NaN
    /// counts as 0).
    pub letter_spacing: f32,
    /// Raises the baseline this many texels above the path (negative: below),
    /// e.g. `-(ascent + descent) / 2` centres the glyphs on the path. NaN counts as 0.
    pub baseline_shift: f32,
}

impl PathTextOptions {
    /// Builder: start offset.
    pub fn with_start_offset(mut self, start_offset: StartOffset) -> Self {
        self.start_offset = start_offset;
        self
    }
    /// Builder: anchor.
    pub fn with_anchor(mut self, anchor: TextAnchor) -> Self {
        self.anchor = anchor;
        self
    }
    /// Builder: method.
    pub fn with_method(mut self, method: PathMethod) -> Self {
        self.method = method;
        self
    }
    /// Builder: side.
    pub fn with_side(mut self, side: PathSide) -> Self {
        self.side = side;
        self
    }
    /// Builder: spacing.
    pub fn with_spacing(mut self, spacing: PathSpacing) -> Self {
        self.spacing = spacing;
        self
    }
    /// Builder: letter spacing, texels.
    pub fn with_letter_spacing(mut self, letter_spacing: f32) -> Self {
        self.letter_spacing = letter_spacing;
        self
    }
    /// Builder: baseline shift, texels above the path.
    pub fn with_baseline_shift(mut self, baseline_shift: f32) -> Self {
        self.baseline_shift = baseline_shift;
        self
    }
}

/// One glyph placed on a path. Positions are texels in the path's space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathGlyph {
    /// Glyph index in the font.
    pub glyph: u16,
    /// The font the glyph is from (the style's, or a fallback font).
    pub font: FontId,
    /// Byte offset of the source character.
    pub byte: u32,
    /// The mid-baseline point: the centre of the glyph's advance on its
    /// baseline (on the path itself unless a baseline shift is set).
    pub position: Vec2,
    /// Unit direction of the baseline (the path's tangent, reversed for
    /// [`PathSide::Right`]).
    pub tangent: Vec2,
    /// Arc length of the mid-baseline point along the path in the reading
    /// direction, texels (`0..length` on a closed path).
    pub distance: f32,
    /// Advance along the baseline after stretching, texels.
    pub advance: f32,
    /// Horizontal scale of the glyph (1 for [`PathMethod::Align`]).
    pub scale_x: f32,
    /// Upright ink box (the exact outline bounds) relative to the pen origin
    /// on the baseline (y down), texels before `scale_x`: `(left, top, width,
    /// height)`, [`offset`](Self::offset) included. Zero-sized for glyphs
    /// without ink.
    pub ink: (f32, f32, f32, f32),
    /// Where the shaper put the glyph's outline relative to the pen origin
    /// (y down, texels before `scale_x`; map it with [`map`](Self::map)):
    /// zero except for glyphs the font positions, such as a mark placed over
    /// its base.
    pub offset: Vec2,
}

impl PathGlyph {
    /// The glyph's "up" direction (unit): the tangent turned a quarter to
    /// the left on screen.
    pub fn up(&self) -> Vec2 {
        Vec2::new(self.tangent.y, -self.tangent.x)
    }

    /// Maps a point of the upright glyph (texels from the pen origin, x
    /// along the baseline, y down) to the path's space.
    pub fn map(&self, local: Vec2) -> Vec2 {
        let u = local.x * self.scale_x - self.advance * 0.5;
        self.position + self.tangent * u - self.up() * local.y
    }

    /// The corners of the glyph's ink box placed on the path (top-left,
    /// top-right, bottom-right, bottom-left of the upright box).
    pub fn corners(&self) -> [Vec2; 4] {
        let (l, t, w, h) = self.ink;
        [
            self.map(Vec2::new(l, t)),
            self.map(Vec2::new(l + w, t)),
            self.map(Vec2::new(l + w, t + h)),
            self.map(Vec2::new(l, t + h)),
        ]
    }
}

/// Text laid out along a path, ready for
/// [`Painter::draw_text_on_path`](crate::render::Painter::draw_text_on_path).
/// Built by [`TextSystem::layout_on_path`](super::TextSystem::layout_on_path).
#[derive(Clone, Debug, PartialEq)]
pub struct PathTextLayout {
    pub(crate) font: FontId,
    pub(crate) px: f32,
    pub(crate) glyphs: Vec<PathGlyph>,
    pub(crate) hidden: usize,
    pub(crate) span: (f32, f32),
    pub(crate) ascent: f32,
    pub(crate) descent: f32,
    pub(crate) path_length: f32,
    /// Laid along a closed path.
    pub(crate) closed: bool,
}

impl PathTextLayout {
    /// An empty layout.
    pub fn empty() -> Self {
        Self {
            font: FontId::DEFAULT,
            px: 0.0,
            glyphs: Vec::new(),
            hidden: 0,
            span: (0.0, 0.0),
            ascent: 0.0,
            descent: 0.0,
            path_length: 0.0,
            closed: false,
        }
    }

    /// The visible glyphs in reading order (spaces included: they have no ink).
    pub fn glyphs(&self) -> &[PathGlyph] {
        &self.glyphs
    }

    /// Glyphs not shown because their mid-baseline point fell before the
    /// start or past the end of an open path. A closed path hides none:
    /// text longer than one loop goes round again over itself (see
    /// [`wraps_over_itself`](Self::wraps_over_itself)).
    pub fn hidden_glyphs(&self) -> usize {
        self.hidden
    }

    /// Arc lengths where the text starts and ends along the path in the
    /// reading direction, texels (before wrapping on closed paths; may lie
    /// outside `0..=length` when glyphs are hidden).
    pub fn span(&self) -> (f32, f32) {
        self.span
    }

    /// Whether the text is longer than one loop of its closed path, so its
    /// end is drawn over its start (shorten it, use a smaller size, or
    /// [`PathMethod::Stretch`], which fits it to the loop); always false on
    /// an open path.
    pub fn wraps_over_itself(&self) -> bool {
        // Half a texel of slack: text stretched to fill the loop exactly
        // ends where it starts, up to rounding.
        self.closed && (self.span.1 - self.span.0).abs() > self.path_length + 0.5
    }

    /// The font the glyphs belong to.
    pub fn font(&self) -> FontId {
        self.font
    }

    /// The font size in texels.
    pub fn font_size(&self) -> f32 {
        self.px
    }

    /// Font ascent above the baseline (positive) and descent below it
    /// (negative), texels: the band the text occupies around its baseline.
    pub fn ascent_descent(&self) -> (f32, f32) {
        (self.ascent, self.descent)
    }

    /// The path's length when laid out, texels.
    pub fn path_length(&self) -> f32 {
        self.path_length
    }

    /// Whether `point` (texels, the path's space) lies in the band the text
    /// occupies, widened by `pad` texels: inside some glyph's advance cell
    /// (its advance along the baseline × the font's descent..ascent), so the
    /// gaps between words count and the space beside the path does not. For
    /// hit testing text on a curve.
    pub fn band_contains(&self, point: Vec2, pad: f32) -> bool {
        let pad = if pad.is_finite() { pad.max(0.0) } else { 0.0 };
        if !point.is_finite() {
            return false;
        }
        self.glyphs.iter().any(|g| {
            let d = point - g.position;
            let u = d.dot(g.tangent);
            let v = d.dot(g.up());
            u.abs() <= g.advance * 0.5 + pad && v <= self.ascent + pad && v >= self.descent - pad
        })
    }

    /// The box around every visible glyph's ink, texels, one texel of margin
    /// for antialiasing; `Rect::ZERO` when nothing has ink. Use it as paint bounds.
    pub fn ink_bounds(&self) -> Rect {
        let mut lo = Vec2::splat(f32::INFINITY);
        let mut hi = Vec2::splat(f32::NEG_INFINITY);
        for g in &self.glyphs {
            if g.ink.2 <= 0.0 || g.ink.3 <= 0.0 {
                continue;
            }
            let corners = g.corners();
            if corners.iter().all(|c| c.is_finite()) {
                for c in corners {
                    lo = lo.min(c);
                    hi = hi.max(c);
                }
            }
        }
        if lo.is_finite() && hi.is_finite() {
            Rect::from_min_max(lo.floor() - Vec2::ONE, hi.ceil() + Vec2::ONE)
        } else {
            Rect::ZERO
        }
    }
}

/// Sub-step of the spacing integration as a fraction of the font size
/// (midpoint rule: exact on arcs, error ~step²·|κ'| elsewhere), clamped to
/// `MIN_STEP..=MAX_STEP` texels.
const STEP_EM: f32 = 0.5;
const MIN_STEP: f32 = 1.0;
const MAX_STEP: f32 = 12.0;
/// Most integration steps over one path length: keeps the work bounded on
/// absurdly long paths (at the cost of accuracy there only).
const MAX_STEPS: f32 = 65_536.0;
/// Smallest ratio of offset-curve to path length: near a cusp the offset
/// curve folds (1 + κh ≤ 0); text still advances.
const MIN_FACTOR: f32 = 0.1;

/// The path in the reading direction chosen by [`PathSide`], with the
/// spacing measure.
struct Oriented<'a> {
    path: &'a dyn TextPath,
    len: f32,
    closed: bool,
    reversed: bool,
    /// Height above the path where advances are measured (0: exact).
    h: f32,
    step: f32,
    /// The measure of one whole loop of a closed path (`len` otherwise).
    loop_measure: f32,
}

impl Oriented<'_> {
    fn local(&self, s: f32) -> f32 {
        let s = if self.closed {
            s.rem_euclid(self.len)
        } else {
            s.clamp(0.0, self.len)
        };
        if self.reversed { self.len - s } else { s }
    }

    fn point(&self, s: f32) -> Option<(Vec2, Vec2)> {
        let (p, t) = self.path.point_and_tangent(self.local(s));
        let t = t.normalize_or_zero();
        let t = if self.reversed { -t } else { t };
        (p.is_finite() && t != Vec2::ZERO).then_some((p, t))
    }

    /// Length of the measured line per unit of path length at `s`.
    fn factor(&self, s: f32) -> f32 {
        if self.h == 0.0 || (!self.closed && !(0.0..=self.len).contains(&s)) {
            return 1.0;
        }
        let k = self.path.curvature_at_distance(self.local(s));
        let k = if self.reversed { -k } else { k };
        if k.is_finite() {
            (1.0 + k * self.h).max(MIN_FACTOR)
        } else {
            1.0
        }
    }

    /// The measure of the path from `a` to `b` (`a <= b`).
    fn measure(&self, a: f32, b: f32) -> f32 {
        if self.h == 0.0 {
            return b - a;
        }
        if a.is_nan() || b.is_nan() || b <= a {
            return 0.0;
        }
        let mut m = 0.0;
        let mut s = a;
        // Bounded work for absurd spans (offsets of 1e30 texels).
        let step = self.step.max((b - a) / MAX_STEPS);
        while s < b {
            let ds = step.min(b - s);
            let next = s + ds;
            if next <= s {
                // Far out (offsets of 1e8 texels) a step is below the
                // spacing of floats there: adding it would never move `s`.
                // The rest in equal pieces placed from `s`, as many as steps.
                let rest = b - s;
                let pieces = (rest / step).ceil().clamp(1.0, MAX_STEPS);
                let piece = rest / pieces;
                let mut i = 0.0;
                while i < pieces {
                    m += self.factor(s + piece * (i + 0.5)) * piece;
                    i += 1.0;
                }
                break;
            }
            m += self.factor(s + ds * 0.5) * ds;
            s = next;
        }
        m
    }

    /// The arc length reached from `s` after `d` units of the measure
    /// (negative: backwards).
    fn walk(&self, mut s: f32, mut d: f32) -> f32 {
        if self.h == 0.0 || !d.is_finite() {
            return if d.is_finite() { s + d } else { s };
        }
        let dir = d.signum();
        d = d.abs();
        if self.closed {
            // Whole loops in one go: the walk stays bounded for any spacing.
            let loop_measure = self.loop_measure;
            if loop_measure > 0.0 && d > loop_measure {
                let loops = (d / loop_measure).floor();
                s += dir * loops * self.len;
                d = d.rem_euclid(loop_measure);
            }
        }
        // A path at most MAX_STEPS steps long is crossed in a bounded number
        // of steps; the budget only guards against float surprises.
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "a constant: 4 · 65536 / 0.1 ≈ 2.6e6 fits u32"
        )]
        let mut budget = (4.0 * MAX_STEPS / MIN_FACTOR) as u32;
        while d > 0.0 {
            budget = budget.saturating_sub(1);
            if budget == 0 {
                return s + dir * d;
            }
            if !self.closed {
                // Beyond the ends the path is continued straight (factor 1).
                let outside = if dir > 0.0 {
                    s >= self.len || s + d <= 0.0
                } else {
                    s <= 0.0 || s - d >= self.len
                };
                if outside {
                    return s + dir * d;
                }
                if dir > 0.0 && s < 0.0 {
                    d += s;
                    s = 0.0;
                    continue;
                }
                if dir < 0.0 && s > self.len {
                    d -= s - self.len;
                    s = self.len;
                    continue;
                }
            }
            // Midpoint rule over the next step, or over what is left when
            // that is shorter (the usual case between neighbouring glyphs).
            let ds = self.step.min(d);
            let f = self.factor(s + dir * ds * 0.5);
            if ds >= d || f * ds >= d {
                return s + dir * d / f;
            }
            s += dir * ds;
            d -= f * ds;
        }
        s
    }
}

fn finite_or_zero(v: f32) -> f32 {
    if v.is_finite() { v } else { 0.0 }
}

/// Lays `shaped` along `path`. `outlines` holds each glyph's outline box
/// (from the same shaping); `x_height` is the font's x-height in texels.
pub(crate) fn layout(
    shaped: &ShapedText,
    outlines: &[OutlineBox],
    x_height: f32,
    path: &dyn TextPath,
    options: &PathTextOptions,
) -> PathTextLayout {
    // Bidi text goes along the path in visual order (the one line of
    // `super::layout`'s reordering; '\n' does not break here).
    let rtl = shaped.paragraphs.first().is_some_and(|p| p.rtl);
    let reordered: Option<(Vec<ShapedGlyph>, Vec<OutlineBox>)> =
        super::layout::visual_order(&shaped.glyphs, rtl).map(|order| {
            (
                order
                    .iter()
                    .filter_map(|&i| shaped.glyphs.get(i).copied())
                    .collect(),
                order
                    .iter()
                    .filter_map(|&i| outlines.get(i).copied())
                    .collect(),
            )
        });
    let (src_glyphs, src_outlines): (&[ShapedGlyph], &[OutlineBox]) = match &reordered {
        Some((g, o)) => (g, o),
        None => (&shaped.glyphs, outlines),
    };
    let len = path.length();
    let mut out = PathTextLayout {
        font: shaped.font,
        px: shaped.px,
        ascent: shaped.ascent,
        descent: shaped.descent,
        path_length: if len.is_finite() { len.max(0.0) } else { 0.0 },
        closed: path.is_closed(),
        ..PathTextLayout::empty()
    };
    if !(len.is_finite() && len > 0.0) || src_glyphs.is_empty() {
        return out;
    }
    let closed = path.is_closed();
    let shift = finite_or_zero(options.baseline_shift);
    let spacing = finite_or_zero(options.letter_spacing);
    let h = match options.spacing {
        PathSpacing::Exact => 0.0,
        PathSpacing::Auto => shift + finite_or_zero(x_height) * 0.5,
    };
    let mut view = Oriented {
        path,
        len,
        closed,
        reversed: options.side == PathSide::Right,
        h,
        step: (shaped.px * STEP_EM)
            .clamp(MIN_STEP, MAX_STEP)
            .min(len / 16.0)
            .max(len / MAX_STEPS),
        loop_measure: len,
    };
    if closed {
        view.loop_measure = view.measure(0.0, len);
    }

    // Pen positions of the straight, kerned text (the same sums as `layout`).
    let mut starts = Vec::with_capacity(src_glyphs.len());
    let mut pen = 0.0f32;
    for (i, g) in src_glyphs.iter().enumerate() {
        if i > 0 {
            pen += spacing;
        }
        starts.push(pen);
        pen += g.advance;
    }
    let total = pen;

    let offset = match options.start_offset {
        StartOffset::Texels(t) => finite_or_zero(t),
        StartOffset::Fraction(f) => finite_or_zero(f) * len,
    };
    let (scale, s_start) = match options.method {
        PathMethod::Align => {
            let s0 = match options.anchor {
                TextAnchor::Start => offset,
                TextAnchor::Middle => view.walk(offset, -total * 0.5),
                TextAnchor::End => view.walk(offset, -total),
            };
            (1.0, s0)
        }
        PathMethod::Stretch => {
            let (a, b) = match (options.anchor, closed) {
                (TextAnchor::Start, true) => (offset, offset + len),
                (TextAnchor::Middle, true) => (offset - len * 0.5, offset + len * 0.5),
                (TextAnchor::End, true) => (offset - len, offset),
                (TextAnchor::Start, false) => (offset, len.max(offset)),
                (TextAnchor::Middle, false) => {
                    let half = offset.min(len - offset).max(0.0);
                    (offset - half, offset + half)
                }
                (TextAnchor::End, false) => (offset.min(0.0), offset),
            };
            let want = view.measure(a, b);
            let k = if total > 0.0 && want > 0.0 {
                want / total
            } else {
                1.0
            };
            (k, a)
        }
    };
    // Auto spacing with rigid glyphs also keeps neighbours' ink apart
    // (`place`); when that pushed glyphs on, a centred or end-anchored text
    // is moved back by the extra length so its anchor stays put.
    let separate = options.spacing == PathSpacing::Auto && options.method == PathMethod::Align;
    let run = (src_glyphs, src_outlines, shaped.px);
    let place_at = |s0: f32| place(&view, run, &starts, scale, s0, shift, separate);
    let (mut glyphs, mut hidden, extra, mut last) = place_at(s_start);
    let mut s_start = s_start;
    let back = match options.anchor {
        TextAnchor::Start => 0.0,
        TextAnchor::Middle => 0.5,
        TextAnchor::End => 1.0,
    };
    if extra > 0.0 && back > 0.0 {
        s_start -= extra * back;
        (glyphs, hidden, _, last) = place_at(s_start);
    }
    // From the last mid point on to the end of the text (pushes included).
    out.span = (s_start, view.walk(last.1, total * scale - last.0));
    out.glyphs = glyphs;
    out.hidden = hidden;
    out
}

/// Places the glyphs from `s_start`: returns them, the number hidden, the
/// arc length added to keep ink boxes apart (when `separate`), and the last
/// glyph's (text position, arc length) of its mid point.
fn place(
    view: &Oriented<'_>,
    (src, outlines, px): (&[ShapedGlyph], &[OutlineBox], f32),
    starts: &[f32],
    scale: f32,
    s_start: f32,
    shift: f32,
    separate: bool,
) -> (Vec<PathGlyph>, usize, f32, (f32, f32)) {
    let (len, closed) = (view.len, view.closed);
    let mut glyphs: Vec<PathGlyph> = Vec::with_capacity(src.len());
    let mut hidden = 0;
    let mut extra = 0.0f32;
    // First nudge and limit for separating ink boxes: at most one em.
    let max_push = px.max(0.01);
    let nudge = max_push / 32.0;
    // The previous inked glyph: its placed box and where its ink ends in
    // the straight text.
    let mut prev_ink: Option<([Vec2; 4], f32)> = None;
    // Walk forward glyph by glyph (mid points are increasing unless letter
    // spacing is negative, which `walk` handles backwards).
    let mut at = (0.0f32, s_start);
    for ((g, &x), &outline) in src.iter().zip(starts).zip(outlines) {
        let mid = (x + g.advance * 0.5) * scale;
        let mut s = view.walk(at.1, mid - at.0);
        let make = |s: f32| -> Option<PathGlyph> {
            let inside = closed || (0.0..=len).contains(&s);
            let (p, t) = if inside { view.point(s)? } else { return None };
            let up = Vec2::new(t.y, -t.x);
            let position = p + up * shift;
            let advance = g.advance * scale;
            // Huge shifts or stretch factors overflow: such a glyph is hidden.
            if !(position.is_finite() && advance.is_finite()) {
                return None;
            }
            Some(PathGlyph {
                glyph: g.glyph,
                font: g.font,
                byte: g.byte,
                position,
                tangent: t,
                distance: if closed { s.rem_euclid(len) } else { s },
                advance,
                scale_x: scale,
                ink: outline.ink,
                offset: Vec2::new(outline.offset.0, outline.offset.1),
            })
        };
        let mut placed = make(s);
        let (ink_left, _, ink_width, ink_height) = outline.ink;
        let has_ink = ink_width > 0.0 && ink_height > 0.0;
        // Pairs whose boxes overlap in straight text too (kerned "AV") are
        // as the font wants them.
        if separate
            && has_ink
            && let (Some((prev, prev_end)), Some(_)) = (prev_ink, placed)
            && prev_end <= x + ink_left
        {
            let clear = |push: f32| match make(s + push) {
                Some(c) => !quads_overlap(&prev, &c.corners()),
                // Pushed off the end: hidden, nothing to overlap.
                None => true,
            };
            let overlapping = placed.is_some_and(|c| quads_overlap(&prev, &c.corners()));
            if overlapping {
                // Smallest push (at most one em) that separates the boxes:
                // double until clear, then bisect to 1/512 em.
                let (mut lo, mut hi) = (0.0f32, nudge);
                while !clear(hi) && hi < max_push {
                    lo = hi;
                    hi = (hi * 2.0).min(max_push);
                }
                for _ in 0..4 {
                    let m = (lo + hi) * 0.5;
                    if clear(m) {
                        hi = m;
                    } else {
                        lo = m;
                    }
                }
                s += hi;
                extra += hi;
                placed = make(s);
            }
        }
        at = (mid, s);
        let Some(glyph) = placed else {
            hidden += 1;
            continue;
        };
        if has_ink {
            prev_ink = Some((glyph.corners(), x + ink_left + ink_width));
        }
        glyphs.push(glyph);
    }
    (glyphs, hidden, extra, at)
}

/// Whether two convex quads overlap by more than a hair (separating axes).
fn quads_overlap(a: &[Vec2; 4], b: &[Vec2; 4]) -> bool {
    const EPS: f32 = 1e-3;
    for quad in [a, b] {
        for i in 0..4 {
            let e = quad[(i + 1) % 4] - quad[i];
            let axis = Vec2::new(-e.y, e.x).normalize_or_zero();
            if axis == Vec2::ZERO {
                continue;
            }
            let range = |q: &[Vec2; 4]| {
                q.iter()
                    .fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), p| {
                        let v = p.dot(axis);
                        (lo.min(v), hi.max(v))
                    })
            };
            let (a0, a1) = range(a);
            let (b0, b1) = range(b);
            if a1 - EPS <= b0 || b1 - EPS <= a0 {
                return false;
            }
        }
    }
    true
}

/// A 2D spline in texture space (texels) is a text path: arc length,
/// point and tangent by distance, and its signed curvature (same sign
/// convention as [`TextPath::curvature_at_distance`]). Closed splines wrap.
impl TextPath for crate::spline::Spline<Vec2> {
    fn length(&self) -> f32 {
        Self::length(self)
    }

    fn is_closed(&self) -> bool {
        Self::is_closed(self)
    }

    fn point_and_tangent(&self, s: f32) -> (Vec2, Vec2) {
        // One arc-length inversion, then two cheap evaluations.
        let t = self.param_at_distance(s);
        (self.position(t), self.tangent(t))
    }

    fn curvature_at_distance(&self, s: f32) -> f32 {
        Self::curvature_at_distance(self, s)
    }
}
