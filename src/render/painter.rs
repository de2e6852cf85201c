//! The painter: what widgets draw with. Every coordinate is in **canvas
//! texels** (origin top-left, y down), whatever the target buffer is.
//!
//! # Translation-exact by construction
//!
//! A target may be the whole canvas or a scratch buffer covering a sub-rect
//! (its top-left given as `origin`). Every primitive computes the coverage of
//! a texel from canvas coordinates only (analytic rects / rounded rects /
//! circles, path masks in a frame chosen from the path, image samples at the
//! texel centre, glyphs at whole-texel origins) and blends with integer math.
//! So painting a scene into a scratch target for rect R gives exactly the bytes
//! of painting it into the full canvas and cropping R. That is the base of the
//! "partial repaint equals full repaint" invariant.
//!
//! Clip rects are snapped to whole texels (scissor semantics) and nest by
//! intersection. Non-finite or empty geometry draws nothing.

use glam::{IVec2, Vec2};
use smallvec::SmallVec;
use tiny_skia::{FillRule, Path, Stroke, Transform};

use super::Color;
use super::blend::{
    FLAT_BUILD_TEXELS, blend_coverage_run, blend_premul, blend_solid, coverage_u8, fill_copy,
    fill_span, flat_blend_all, flat_blend_run, flat_colour, mul255,
};
use super::canvas::PixelsMut;
use super::flat_text;
use super::image::{ImageData, ImageQuality};
use super::irect::{IRect, offset, to_i32};
use super::path_fill::{self, MaskScratch};
use super::shape::{CornerRadii, RoundedBox, RowSpans};
use super::shape_cache::RowPlan;
use super::text::{PathTextLayout, TextLayout, TextSystem};
use crate::geom::Rect;

/// Draws into a [`PixelsMut`] target in canvas texel coordinates.
///
/// Create one per repainted region (cheap: no allocation), paint, drop.
#[derive(Debug)]
pub struct Painter<'a> {
    data: &'a mut [u8],
    width: u32,
    origin: IVec2,
    clip: IRect,
    stack: SmallVec<[IRect; 8]>,
    text: &'a mut TextSystem,
    masks: &'a mut MaskScratch,
}

/// Canvas row `y`, columns `x0..x1`, of a target of `width` texels whose
/// texel `(0, 0)` is canvas texel `origin`.
#[inline]
fn row_in(data: &mut [u8], width: u32, origin: IVec2, y: i32, x0: i32, x1: i32) -> &mut [u8] {
    // Callers pass rows/columns inside the clip ⊆ the target.
    let ty = offset(origin.y, y);
    let stride = width as usize * 4;
    let a = ty * stride + offset(origin.x, x0) * 4;
    let b = ty * stride + offset(origin.x, x1) * 4;
    data.get_mut(a..b).unwrap_or(&mut [])
}

/// The bytes of `n` pixels from byte `a` of `data`, plus up to three more
/// before `row_end` (the end of that canvas row): a text run's last pixels
/// then take the four-pixel blend, which leaves the extra ones byte for
/// byte as they were ([`blend_coverage_run`]).
fn run_with_slack(data: &mut [u8], a: usize, n: usize, row_end: usize) -> Option<&mut [u8]> {
    let e = (a + n.next_multiple_of(4) * 4).min(row_end);
    data.get_mut(a..e.max(a + n * 4))
}

/// Coverage of texel column/row `[i, i+1)` by the interval `[a, b)`.
#[inline]
fn span_cov(i: i32, a: f32, b: f32) -> f32 {
    let lo = (i as f32).max(a);
    let hi = ((i + 1) as f32).min(b);
    (hi - lo).clamp(0.0, 1.0)
}

fn finite_rect(r: &Rect) -> bool {
    r.min.is_finite() && r.max.is_finite() && !r.is_empty()
}

impl<'a> Painter<'a> {
    /// A painter over `target`, whose texel `(0, 0)` is canvas texel `origin`.
    /// Use `IVec2::ZERO` for the full canvas.
    pub fn new(
        target: PixelsMut<'a>,
        origin: IVec2,
        text: &'a mut TextSystem,
        masks: &'a mut MaskScratch,
    ) -> Self {
        let w = i32::try_from(target.width).unwrap_or(i32::MAX);
        let h = i32::try_from(target.height).unwrap_or(i32::MAX);
        let rect = IRect::new(
            origin.x,
            origin.y,
            origin.x.saturating_add(w),
            origin.y.saturating_add(h),
        );
        let rect = if rect.is_empty() { IRect::EMPTY } else { rect };
        Painter {
            data: target.data,
            width: target.width,
            origin,
            clip: rect,
            stack: SmallVec::new(),
            text,
            masks,
        }
    }

    /// The text system (for laying out text while painting).
    pub fn text_system(&self) -> &TextSystem {
        self.text
    }

    /// The canvas rect that can currently change: target ∩ clips, texels.
    /// Widgets entirely outside it need not paint.
    pub fn visible_rect(&self) -> Rect {
        self.clip.to_rect()
    }

    /// True when `bounds` (canvas texels) meets [`Painter::visible_rect`].
    #[expect(
        clippy::cast_precision_loss,
        reason = "clip edges are canvas texels, whole numbers far below 2^24: exact"
    )]
    pub fn is_visible(&self, bounds: Rect) -> bool {
        // The answer of intersecting `bounds` rounded out to whole texels
        // with the clip, without the rounding: for a whole `c`,
        // `floor(a) < c` exactly when `a < c`, and `ceil(b) > c` exactly when
        // `b > c`. (On the SSE2 baseline floor and ceil are calls, and the
        // paint pass asks this of every widget on every frame.)
        let c = &self.clip;
        !bounds.is_empty()
            && !c.is_empty()
            && bounds.min.x < c.x1 as f32
            && bounds.max.x > c.x0 as f32
            && bounds.min.y < c.y1 as f32
            && bounds.max.y > c.y0 as f32
    }

    /// Restricts drawing to `rect` (canvas texels, snapped to the nearest
    /// texel) intersected with the current clip, until the matching [`Painter::pop_clip`].
    pub fn push_clip(&mut self, rect: Rect) {
        self.stack.push(self.clip);
        self.clip = self.clip.intersect(&IRect::round(&rect));
    }

    /// Restores the clip saved by the last [`Painter::push_clip`]; a no-op when none.
    pub fn pop_clip(&mut self) {
        if let Some(c) = self.stack.pop() {
            self.clip = c;
        }
    }

    /// Narrows the base clip (which `pop_clip` can never remove) to `rect`.
    pub(crate) fn restrict_base(&mut self, rect: Rect) {
        self.clip = self.clip.intersect(&IRect::round(&rect));
        for c in &mut self.stack {
            *c = c.intersect(&IRect::round(&rect));
        }
    }

    /// A painter over the same target for one widget: its base clip is the
    /// current clip ∩ `rect` (snapped like [`Painter::push_clip`]) and cannot be
    /// popped, so whatever the widget does stays inside `rect`.
    pub(crate) fn reborrow_clipped(&mut self, rect: Rect) -> Painter<'_> {
        Painter {
            data: &mut *self.data,
            width: self.width,
            origin: self.origin,
            clip: self.clip.intersect(&IRect::round(&rect)),
            stack: SmallVec::new(),
            text: &mut *self.text,
            masks: &mut *self.masks,
        }
    }

    /// True when nothing can be drawn (the clip is empty).
    pub fn is_clipped_out(&self) -> bool {
        self.clip.is_empty()
    }

    /// Number of clips pushed and not yet popped.
    pub fn clip_depth(&self) -> usize {
        self.stack.len()
    }

    /// Runs `f` with `rect` pushed as a clip.
    pub fn with_clip<R>(&mut self, rect: Rect, f: impl FnOnce(&mut Self) -> R) -> R {
        self.push_clip(rect);
        let r = f(self);
        self.pop_clip();
        r
    }

    #[inline]
    fn row_mut(&mut self, y: i32, x0: i32, x1: i32) -> &mut [u8] {
        row_in(self.data, self.width, self.origin, y, x0, x1)
    }

    /// Overwrites (no blending) the visible region with `color`: the background
    /// clear of a repaint.
    pub fn clear(&mut self, color: Color) {
        let px = color.premultiplied();
        let c = self.clip;
        for y in c.y0..c.y1 {
            fill_copy(self.row_mut(y, c.x0, c.x1), px);
        }
    }

    /// [`Painter::clear`] but for the texels of `keep` (canvas texels,
    /// sorted by their left edge): what an opaque widget is about to cover
    /// (`Widget::opaque_rect`) needs no clearing first.
    pub(crate) fn clear_keeping(&mut self, color: Color, keep: &[super::PixelRect]) {
        if keep.is_empty() {
            self.clear(color);
            return;
        }
        let px = color.premultiplied();
        let c = self.clip;
        let edges = |k: &super::PixelRect| {
            let v = |u: u32| i32::try_from(u).unwrap_or(i32::MAX);
            (v(k.x), v(k.y), v(k.right()), v(k.bottom()))
        };
        for y in c.y0..c.y1 {
            let mut x = c.x0;
            for (kx0, ky0, kx1, ky1) in keep.iter().map(edges) {
                if y < ky0 || y >= ky1 || kx1 <= x {
                    continue;
                }
                if kx0 > x {
                    let end = kx0.min(c.x1);
                    fill_copy(self.row_mut(y, x, end), px);
                }
                x = kx1;
                if x >= c.x1 {
                    break;
                }
            }
            if x < c.x1 {
                fill_copy(self.row_mut(y, x, c.x1), px);
            }
        }
    }

    /// Fills `rect` (canvas texels); fractional edges are antialiased by exact
    /// area coverage. Snap rects to whole texels in layout for crisp edges.
    pub fn fill_rect(&mut self, rect: Rect, color: Color) {
        if !finite_rect(&rect) || color.a == 0 {
            return;
        }
        let b = IRect::round_out(&rect).intersect(&self.clip);
        if b.is_empty() {
            return;
        }
        let src = color.premultiplied();
        let (x0, x1) = (rect.min.x, rect.max.x);
        // Columns fully inside horizontally.
        let ix0 = to_i32(x0.ceil()).clamp(b.x0, b.x1);
        let ix1 = to_i32(x1.floor()).clamp(ix0, b.x1);
        for y in b.y0..b.y1 {
            let cy = span_cov(y, rect.min.y, rect.max.y);
            if cy <= 0.0 {
                continue;
            }
            let cov_mid = coverage_u8(cy);
            let row = self.row_mut(y, b.x0, b.x1);
            let at = |x: i32| offset(b.x0, x) * 4;
            for x in (b.x0..ix0).chain(ix1..b.x1) {
                let c = coverage_u8(span_cov(x, x0, x1) * cy);
                if let Some(px) = row.get_mut(at(x)..at(x) + 4) {
                    blend_solid(px, src, c);
                }
            }
            if ix1 > ix0
                && let Some(span) = row.get_mut(at(ix0)..at(ix1))
            {
                fill_span(span, src, cov_mid);
            }
        }
    }

    /// Strokes the inside of `rect`: a border `width` texels wide (like CSS borders).
    pub fn stroke_rect(&mut self, rect: Rect, width: f32, color: Color) {
        self.stroke_rounded_rect(rect, CornerRadii::default(), width, color);
    }

    /// Fills a rounded rect; radii (texels) are clamped to half the shorter side.
    pub fn fill_rounded_rect(&mut self, rect: Rect, radii: impl Into<CornerRadii>, color: Color) {
        if let Some(b) =
            RoundedBox::new(rect.min.x, rect.min.y, rect.max.x, rect.max.y, radii.into())
        {
            self.paint_rounded(&b, None, color);
        }
    }

    /// Strokes the inside of a rounded rect with a border `width` texels wide;
    /// the inner corners use `radius - width`.
    pub fn stroke_rounded_rect(
        &mut self,
        rect: Rect,
        radii: impl Into<CornerRadii>,
        width: f32,
        color: Color,
    ) {
        let radii = radii.into();
        if width.is_nan() || width <= 0.0 {
            return;
        }
        let Some(outer) = RoundedBox::new(rect.min.x, rect.min.y, rect.max.x, rect.max.y, radii)
        else {
            return;
        };
        let inner_r = CornerRadii {
            top_left: radii.top_left - width,
            top_right: radii.top_right - width,
            bottom_right: radii.bottom_right - width,
            bottom_left: radii.bottom_left - width,
        };
        let inner = RoundedBox::new(
            rect.min.x + width,
            rect.min.y + width,
            rect.max.x - width,
            rect.max.y - width,
            inner_r,
        );
        self.paint_rounded(&outer, inner.as_ref(), color);
    }

    /// Fills a circle of `radius` texels around `center`.
    pub fn fill_circle(&mut self, center: Vec2, radius: f32, color: Color) {
        let r = Rect::from_min_max(center - Vec2::splat(radius), center + Vec2::splat(radius));
        self.fill_rounded_rect(r, CornerRadii::all(radius), color);
    }

    /// Strokes the inside of a circle: a ring from `radius - width` to `radius`.
    pub fn stroke_circle(&mut self, center: Vec2, radius: f32, width: f32, color: Color) {
        let r = Rect::from_min_max(center - Vec2::splat(radius), center + Vec2::splat(radius));
        self.stroke_rounded_rect(r, CornerRadii::all(radius), width, color);
    }

    fn paint_rounded(&mut self, outer: &RoundedBox, inner: Option<&RoundedBox>, color: Color) {
        if color.a == 0 {
            return;
        }
        let bounds = IRect::new(
            to_i32(outer.x0.floor()),
            to_i32(outer.y0.floor()),
            to_i32(outer.x1.ceil()),
            to_i32(outer.y1.ceil()),
        );
        let b = bounds.intersect(&self.clip);
        if b.is_empty() {
            return;
        }
        let src = color.premultiplied();
        if self.paint_rounded_cached(outer, inner, bounds, b, src) {
            return;
        }
        let col = |v: f32| to_i32((v - 0.5).ceil()).clamp(b.x0, b.x1);
        // The edge coverage of a straight row (`RoundedBox::straight_full_row`),
        // per half: a tall shape (a scrollbar track, a panel) computes it
        // once instead of once per row. Fills only.
        let mut straight: [Option<EdgeCoverage>; 2] = [None, None];
        // Made at the first straight row: most fills (a button's few rows)
        // never need its 512 bytes.
        let mut memo: Option<RowMemo<bool>> = None;
        for y in b.y0..b.y1 {
            let py = y as f32 + 0.5;
            if inner.is_none()
                && let Some(half) = outer.straight_full_row(py)
            {
                let slot = &mut straight[usize::from(half)];
                let edges = match slot {
                    Some(e) => e,
                    None => {
                        let Some(orow) = outer.row(py) else { continue };
                        let l = col(orow.left_end);
                        let r = col(orow.right_start).max(l);
                        slot.insert(EdgeCoverage::new(b.x0, l, r, b.x1, |px| {
                            coverage_u8(outer.coverage(px, py))
                        }))
                    }
                };
                if let Some(edges) = edges.as_ref() {
                    let row = self.row_mut(y, b.x0, b.x1);
                    // Over the same pixels as the row before (a track over a
                    // plain background) the result is the same bytes.
                    let memo = memo.get_or_insert_with(RowMemo::new);
                    if !memo.replay(half, row) {
                        memo.input(half, row);
                        edges.paint(row, b.x0, src);
                        memo.output(row);
                    }
                    continue;
                }
            }
            let Some(orow) = outer.row(py) else { continue };
            let irow = inner.and_then(|i| i.row(py));
            let RowSpans {
                left_end,
                right_start,
                mid,
            } = orow.minus(irow.as_ref());
            let l = col(left_end);
            let r = col(right_start).max(l);
            let cov = |px: f32| {
                let o = outer.coverage(px, py);
                match (irow.is_some(), inner) {
                    (true, Some(i)) => (o - i.coverage(px, py)).max(0.0),
                    _ => o,
                }
            };
            let row = self.row_mut(y, b.x0, b.x1);
            for x in (b.x0..l).chain(r..b.x1) {
                let c = coverage_u8(cov(x as f32 + 0.5));
                let i = offset(b.x0, x) * 4;
                if let Some(px) = row.get_mut(i..i + 4) {
                    blend_solid(px, src, c);
                }
            }
            if r > l {
                let (a, e) = (offset(b.x0, l) * 4, offset(b.x0, r) * 4);
                if let Some(span) = row.get_mut(a..e) {
                    fill_span(span, src, coverage_u8(mid));
                }
            }
        }
    }

    /// [`Painter::paint_rounded`] through the shape cache, for a box whose
    /// edges are exact relative to its `bounds` (see `shape_cache`): every
    /// row is worked out from those relative numbers once per shape, and
    /// painted from them wherever the box lies. False (nothing painted)
    /// for any other box.
    fn paint_rounded_cached(
        &mut self,
        outer: &RoundedBox,
        inner: Option<&RoundedBox>,
        bounds: IRect,
        b: IRect,
        src: [u8; 4],
    ) -> bool {
        let (bw, bh) = (offset(bounds.x0, bounds.x1), offset(bounds.y0, bounds.y1));
        // Texels a row works out one by one, at most: on each side the
        // largest radius (a stroke's inset plus its inner radius) and three.
        let inset = inner.map_or(0.0, |i| {
            (i.x0 - outer.x0).max(outer.x1 - i.x1) + i.max_radius()
        });
        let side = outer.max_radius().max(inset).ceil() + 3.0;
        let rim = 2 * usize::try_from(to_i32(side)).unwrap_or(usize::MAX / 4);
        let Some(mut rows) =
            self.masks
                .shapes
                .rows(outer, inner, (bounds.x0, bounds.y0), (bw, bh), rim)
        else {
            return false;
        };
        #[expect(
            clippy::cast_precision_loss,
            reason = "a whole texel under 2^14 in magnitude (the cache's condition) is exact"
        )]
        let base = bounds.x0 as f32;
        let width = i32::try_from(bw).unwrap_or(0);
        let rel = |v: f32| usize::try_from(to_i32((v - 0.5).ceil()).clamp(0, width)).unwrap_or(0);
        let (cx0, cx1) = (offset(bounds.x0, b.x0), offset(bounds.x0, b.x1));
        let mut memo: Option<RowMemo<_>> = None;
        for y in b.y0..b.y1 {
            let py = y as f32 + 0.5;
            let plan = || {
                let irow = inner.and_then(|i| i.row_from(py, base));
                let RowSpans {
                    left_end,
                    right_start,
                    mid,
                } = outer.row_from(py, base)?.minus(irow.as_ref());
                let l = rel(left_end);
                Some(RowPlan {
                    l,
                    r: rel(right_start).max(l),
                    mid: u8::try_from(coverage_u8(mid)).unwrap_or(u8::MAX),
                })
            };
            let inner_here = inner.filter(|i| i.row_from(py, base).is_some());
            let cov = |i: usize| {
                let x = bounds
                    .x0
                    .saturating_add(i32::try_from(i).unwrap_or(i32::MAX));
                let px = x as f32 + 0.5;
                let o = outer.coverage(px, py);
                let c = match inner_here {
                    Some(i) => (o - i.coverage(px, py)).max(0.0),
                    None => o,
                };
                u8::try_from(coverage_u8(c)).unwrap_or(u8::MAX)
            };
            let Some(sr) = rows.row(offset(bounds.y0, y), plan, cov) else {
                continue;
            };
            let row = row_in(self.data, self.width, self.origin, y, b.x0, b.x1);
            // A narrow box's rows over the same pixels as the row above,
            // with the same coverage, come out the same. (No memo is made
            // for wider rows: it would not keep them.)
            let mut remember =
                (row.len() <= MEMO_BYTES).then(|| memo.get_or_insert_with(RowMemo::new));
            if let Some(m) = remember.as_deref_mut() {
                if m.replay(sr.id, row) {
                    continue;
                }
                m.input(sr.id, row);
            }
            let at = |i: usize| (i - cx0) * 4;
            for i in cx0..cx1.min(sr.left.len()) {
                if let (Some(p), Some(&c)) = (row.get_mut(at(i)..at(i) + 4), sr.left.get(i)) {
                    blend_solid(p, src, u32::from(c));
                }
            }
            let (m0, m1) = (cx0.max(sr.left.len()), cx1.min(sr.right_from));
            if m1 > m0
                && let Some(span) = row.get_mut(at(m0)..at(m1))
            {
                fill_span(span, src, u32::from(sr.mid));
            }
            for i in cx0.max(sr.right_from)..cx1 {
                let c = sr.right.get(i - sr.right_from);
                if let (Some(p), Some(&c)) = (row.get_mut(at(i)..at(i) + 4), c) {
                    blend_solid(p, src, u32::from(c));
                }
            }
            if let Some(m) = remember {
                m.output(row);
            }
        }
        true
    }

    /// Fills a tiny-skia path given in canvas texels (antialiased).
    pub fn fill_path(&mut self, path: &Path, fill_rule: FillRule, color: Color) {
        if color.a == 0 {
            return;
        }
        let src = color.premultiplied();
        let clip = self.clip;
        let origin = self.origin;
        let stride = self.width as usize * 4;
        let data = &mut *self.data;
        path_fill::fill_path(self.masks, path, fill_rule, clip, &mut |x, y, cov| {
            let a = offset(origin.y, y) * stride + offset(origin.x, x) * 4;
            if let Some(row) = data.get_mut(a..a + cov.len() * 4) {
                blend_coverage_run(row, src, cov);
            }
        });
    }

    /// Strokes a path given in canvas texels with tiny-skia's stroker.
    pub fn stroke_path(&mut self, path: &Path, stroke: &Stroke, color: Color) {
        if let Some(outline) = path.stroke(stroke, 1.0) {
            self.fill_path(&outline, FillRule::Winding, color);
        }
    }

    /// Draws `image` scaled into `dest` (canvas texels).
    pub fn draw_image(&mut self, image: &ImageData, dest: Rect, quality: ImageQuality) {
        self.draw_image_with_opacity(image, dest, quality, 1.0);
    }

    /// Draws `image` scaled into `dest` with `opacity` in `0.0..=1.0`.
    pub fn draw_image_with_opacity(
        &mut self,
        image: &ImageData,
        dest: Rect,
        quality: ImageQuality,
        opacity: f32,
    ) {
        if !finite_rect(&dest) || image.width() == 0 || image.height() == 0 {
            return;
        }
        let alpha = coverage_u8(opacity);
        if alpha == 0 {
            return;
        }
        let b = IRect::round_out(&dest).intersect(&self.clip);
        if b.is_empty() {
            return;
        }
        let sx = image.width() as f32 / dest.width();
        let sy = image.height() as f32 / dest.height();
        for y in b.y0..b.y1 {
            let cy = span_cov(y, dest.min.y, dest.max.y);
            let v = (y as f32 + 0.5 - dest.min.y) * sy;
            let row = self.row_mut(y, b.x0, b.x1);
            for (x, px) in (b.x0..b.x1).zip(row.chunks_exact_mut(4)) {
                let c = mul255(coverage_u8(span_cov(x, dest.min.x, dest.max.x) * cy), alpha);
                if c == 0 {
                    continue;
                }
                let u = (x as f32 + 0.5 - dest.min.x) * sx;
                let s = image.sample(u, v, quality);
                let s = if c == 255 {
                    s
                } else {
                    [
                        mul255(s[0], c),
                        mul255(s[1], c),
                        mul255(s[2], c),
                        mul255(s[3], c),
                    ]
                };
                blend_premul(px, s);
            }
        }
    }

    /// Draws a text layout with its top-left at `origin` (canvas texels, rounded
    /// to whole texels so glyphs stay crisp and cached).
    ///
    /// Glyphs are rasterized on first use and cached in the [`TextSystem`];
    /// drawing the same text again rasterizes nothing.
    pub fn draw_text(&mut self, layout: &TextLayout, origin: Vec2, color: Color) {
        if color.a == 0 || !origin.is_finite() {
            return;
        }
        let ox = to_i32(origin.x.round());
        let oy = to_i32(origin.y.round());
        let clip = self.clip;
        if clip.is_empty() {
            return;
        }
        let src = color.premultiplied();
        let px = layout.font_size();
        let stride = self.width as usize * 4;
        if let Some(mask) = self.text.text_mask(layout, px) {
            // Every texel is touched by at most one glyph (the mask's
            // condition), so one blend of the merged rows is the same bytes.
            let mx = ox.saturating_add(mask.x);
            let my = oy.saturating_add(mask.y);
            let w = i32::try_from(mask.width).unwrap_or(i32::MAX);
            let h = i32::try_from(mask.height()).unwrap_or(i32::MAX);
            let rect = IRect::new(mx, my, mx.saturating_add(w), my.saturating_add(h));
            let vis = rect.intersect(&clip);
            if vis.is_empty() {
                return;
            }
            let (vx0, vx1) = (offset(mx, vis.x0), offset(mx, vis.x1));
            // Texels this draw blends at most: worth a flat table.
            let area = offset(vis.x0, vis.x1) * offset(vis.y0, vis.y1);
            // The whole text blended over the last flat colour met, as kept
            // between frames (see `flat_text`).
            let mut whole: Option<([u8; 4], FlatRows<'_>)> = None;
            // At most one whole text is made a draw: over a background
            // whose rows are each another flat colour (a gradient), the
            // others use the table.
            let mut made = false;
            for y in vis.y0..vis.y1 {
                let r = offset(my, y);
                let Some(&[s, e]) = mask.spans.get(r) else {
                    continue;
                };
                let (s, e) = (vx0.max(s as usize), vx1.min(e as usize));
                if s >= e {
                    continue;
                }
                let mr = r * mask.width;
                let cov = mask.coverage.get(mr + s..mr + e).unwrap_or(&[]);
                let line = offset(self.origin.y, y) * stride;
                let a = line + (offset(self.origin.x, vis.x0) + (s - vx0)) * 4;
                // On a flat background (a panel, a button) every texel's
                // result is a table entry, and the whole text's entries are
                // kept: the row is a copy.
                let bg = self.data.get(a..a + cov.len() * 4).and_then(flat_colour);
                if let Some(bg) = bg {
                    if whole.is_none_or(|(b, _)| b != bg) {
                        let MaskScratch {
                            flat, flat_texts, ..
                        } = &mut *self.masks;
                        let len = mask.coverage.len() * 4;
                        whole = flat.get(src, bg, area >= FLAT_BUILD_TEXELS).map(|table| {
                            let key = flat_text::key(mask.id, src, bg);
                            let kept = flat_texts.get_or_make(key, len, !made, |out| {
                                made = true;
                                flat_blend_all(out, table, &mask.coverage);
                            });
                            (bg, kept.map_or(FlatRows::Table(table), FlatRows::Kept))
                        });
                    }
                    if let (Some((_, way)), Some(row)) =
                        (whole, self.data.get_mut(a..a + cov.len() * 4))
                    {
                        match way {
                            FlatRows::Kept(kept) => {
                                if let Some(kept) = kept.get((mr + s) * 4..(mr + e) * 4) {
                                    row.copy_from_slice(kept);
                                    continue;
                                }
                            }
                            FlatRows::Table(table) => {
                                flat_blend_run(row, table, cov);
                                continue;
                            }
                        }
                    }
                }
                if let Some(row) = run_with_slack(self.data, a, cov.len(), line + stride) {
                    blend_coverage_run(row, src, cov);
                }
            }
            return;
        }
        for line in layout.lines() {
            let (t, b) = (
                oy.saturating_add(line.ink_y.0),
                oy.saturating_add(line.ink_y.1),
            );
            if b <= clip.y0 || t >= clip.y1 {
                continue;
            }
            let Some(glyphs) = layout.glyphs().get(line.glyphs.clone()) else {
                continue;
            };
            for g in glyphs {
                if g.width == 0 || g.height == 0 {
                    continue;
                }
                let gx = ox.saturating_add(g.x).saturating_add(g.left);
                let gy = oy.saturating_add(g.baseline).saturating_add(g.top);
                let rect = IRect::new(
                    gx,
                    gy,
                    gx.saturating_add(i32::try_from(g.width).unwrap_or(i32::MAX)),
                    gy.saturating_add(i32::try_from(g.height).unwrap_or(i32::MAX)),
                );
                let vis = rect.intersect(&clip);
                if vis.is_empty() {
                    continue;
                }
                let Some(raster) = self.text.raster(g.font, g.glyph, px) else {
                    continue;
                };
                // Placed where the layout put it (`left` and `top` carry the
                // shaper's offset of a mark, which the raster does not know);
                // the raster's size is authoritative for its buffer.
                let rrect = IRect::new(
                    gx,
                    gy,
                    gx.saturating_add(i32::try_from(raster.width).unwrap_or(i32::MAX)),
                    gy.saturating_add(i32::try_from(raster.height).unwrap_or(i32::MAX)),
                );
                let vis = rrect.intersect(&clip);
                for y in vis.y0..vis.y1 {
                    let gr = offset(gy, y) * raster.width as usize;
                    let cov = raster
                        .coverage
                        .get(gr + offset(gx, vis.x0)..gr + offset(gx, vis.x1))
                        .unwrap_or(&[]);
                    let line = offset(self.origin.y, y) * stride;
                    let a = line + offset(self.origin.x, vis.x0) * 4;
                    if let Some(row) = run_with_slack(self.data, a, cov.len(), line + stride) {
                        blend_coverage_run(row, src, cov);
                    }
                }
            }
        }
    }

    /// Draws text laid along a path ([`TextSystem::layout_on_path`]) with
    /// the path's origin at `origin` (canvas texels; not rounded: a path in
    /// widget-local texels is drawn at the widget's rect origin).
    ///
    /// Each glyph is filled from its outline with its own rotation, so
    /// rotated glyphs are as crisp as upright ones (no resampled bitmaps).
    /// Outlines are built once per (font, glyph) and cached in the
    /// [`TextSystem`]; every fill is translation-exact like [`Painter::fill_path`].
    pub fn draw_text_on_path(&mut self, layout: &PathTextLayout, origin: Vec2, color: Color) {
        if color.a == 0 || self.clip.is_empty() || !origin.is_finite() {
            return;
        }
        let src = color.premultiplied();
        let (clip, target) = (self.clip, self.origin);
        let stride = self.width as usize * 4;
        for g in layout.glyphs() {
            if g.ink.2 <= 0.0 || g.ink.3 <= 0.0 {
                continue;
            }
            let c = g.corners().map(|c| c + origin);
            let lo = c[0].min(c[1]).min(c[2]).min(c[3]);
            let hi = c[0].max(c[1]).max(c[2]).max(c[3]);
            let bounds = Rect::from_min_max(lo - Vec2::ONE, hi + Vec2::ONE);
            if !finite_rect(&bounds) || IRect::round_out(&bounds).intersect(&clip).is_empty() {
                continue;
            }
            // Each glyph in its own font's units (fallback fonts differ).
            let Some(upem) = self.text.units_per_em(g.font) else {
                continue;
            };
            let scale = layout.font_size() / upem;
            let Some(outline) = self.text.outline(g.font, g.glyph) else {
                continue;
            };
            // Font units (y up) -> baseline frame (x along the tangent,
            // y toward the glyph's up), origin at the pen.
            let (t, k) = (g.tangent, g.scale_x);
            // The pen, moved by the shaper's offset (a mark over its base).
            let pen = origin + g.map(g.offset);
            let ts = Transform::from_row(
                k * scale * t.x,
                k * scale * t.y,
                scale * t.y,
                -scale * t.x,
                pen.x,
                pen.y,
            );
            let data = &mut *self.data;
            path_fill::fill_path_transformed(
                self.masks,
                outline,
                ts,
                FillRule::Winding,
                clip,
                &mut |x, y, cov| {
                    let a = offset(target.y, y) * stride + offset(target.x, x) * 4;
                    if let Some(row) = data.get_mut(a..a + cov.len() * 4) {
                        blend_coverage_run(row, src, cov);
                    }
                },
            );
        }
    }
}

/// How the rows of a text over one flat colour are drawn.
#[derive(Clone, Copy)]
enum FlatRows<'a> {
    /// Copied from the whole text kept blended over it (`flat_text`).
    Kept(&'a [u8]),
    /// Looked up per texel in the colour pair's table (the text is too
    /// large to keep, or this draw already made one whole text).
    Table(&'a [[u8; 4]; 256]),
}

/// Most edge pixels of a straight row [`EdgeCoverage`] keeps (two or three
/// on each side for any box; a wider ramp is painted row by row).
const MAX_EDGE_PIXELS: usize = 8;

/// The coverage of one straight row of a rounded fill (see
/// `RoundedBox::straight_full_row`): columns `x0..l` and `r..x1` with their
/// own coverage, `l..r` fully covered. `None` inside when the edges hold more
/// than [`MAX_EDGE_PIXELS`] columns.
struct EdgeCoverage(Option<Edges>);

struct Edges {
    l: i32,
    r: i32,
    x1: i32,
    cov: [u32; MAX_EDGE_PIXELS],
}

impl EdgeCoverage {
    fn new(x0: i32, l: i32, r: i32, x1: i32, cov: impl Fn(f32) -> u32) -> Self {
        let n = offset(x0, l) + offset(r, x1);
        if n > MAX_EDGE_PIXELS {
            return Self(None);
        }
        let mut c = [0; MAX_EDGE_PIXELS];
        for (slot, x) in c.iter_mut().zip((x0..l).chain(r..x1)) {
            *slot = cov(x as f32 + 0.5);
        }
        Self(Some(Edges { l, r, x1, cov: c }))
    }

    fn as_ref(&self) -> Option<&Edges> {
        self.0.as_ref()
    }
}

impl Edges {
    /// Paints the row whose first column is `x0` (`row` starts there).
    fn paint(&self, row: &mut [u8], x0: i32, src: [u8; 4]) {
        for (x, &c) in (x0..self.l).chain(self.r..self.x1).zip(&self.cov) {
            let i = offset(x0, x) * 4;
            if let Some(px) = row.get_mut(i..i + 4) {
                blend_solid(px, src, c);
            }
        }
        if self.r > self.l {
            let (a, e) = (offset(x0, self.l) * 4, offset(x0, self.r) * 4);
            if let Some(span) = row.get_mut(a..e) {
                fill_span(span, src, 255);
            }
        }
    }
}

/// Widest row, bytes, [`RowMemo`] keeps (a scrollbar, a thin rule, the
/// straight part of a narrow control).
const MEMO_BYTES: usize = 256;

/// The last straight row a rounded fill painted: the pixels it found and
/// the ones it left. Blending is a pure function of those pixels, the
/// colour and the coverage, and every straight row of a half has the same
/// coverage, so a row that finds the same pixels gets the same result.
struct RowMemo<K> {
    /// What the row's coverage is (the half of the box, or a cached row's
    /// identity) and the row length; `None` when nothing usable is held.
    key: Option<(K, usize)>,
    before: [u8; MEMO_BYTES],
    after: [u8; MEMO_BYTES],
}

impl<K: Copy + PartialEq> RowMemo<K> {
    fn new() -> Self {
        Self {
            key: None,
            before: [0; MEMO_BYTES],
            after: [0; MEMO_BYTES],
        }
    }

    /// Writes the remembered result into `row` when it holds what the
    /// remembered row held before painting; false otherwise.
    fn replay(&self, tag: K, row: &mut [u8]) -> bool {
        if self.key != Some((tag, row.len())) {
            return false;
        }
        let n = row.len();
        if self.before[..n] != row[..] {
            return false;
        }
        row.copy_from_slice(&self.after[..n]);
        true
    }

    /// Remembers `row` before painting (forgets all when it is too wide).
    fn input(&mut self, tag: K, row: &[u8]) {
        let n = row.len();
        if n > MEMO_BYTES {
            self.key = None;
            return;
        }
        self.before[..n].copy_from_slice(row);
        self.key = Some((tag, n));
    }

    /// Remembers `row` after painting.
    fn output(&mut self, row: &[u8]) {
        if let Some((_, n)) = self.key
            && n == row.len()
        {
            self.after[..n].copy_from_slice(row);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `is_visible` answers as rounding `bounds` out to whole texels and
    /// intersecting that with the clip, for every rect whose edges lie on,
    /// just off or far from the clip's (whole and fractional, huge,
    /// infinite, NaN), against three clips.
    #[test]
    fn visible_is_the_rounded_out_intersection() {
        let edges = [
            f32::NEG_INFINITY,
            -3.0e9,
            -1.0,
            0.0,
            1.5,
            2.0,
            2.25,
            3.0,
            6.75,
            7.0,
            7.5,
            8.0,
            8.5,
            3.0e9,
            f32::INFINITY,
            f32::NAN,
        ];
        let mut pixels = vec![0u8; 16 * 16 * 4];
        let mut text = TextSystem::new();
        let mut masks = MaskScratch::default();
        for clip in [
            Rect::from_min_max(Vec2::new(2.0, 3.0), Vec2::new(7.0, 8.0)),
            Rect::from_min_max(Vec2::new(-5.0, 0.0), Vec2::new(3.0, 7.0)),
            Rect::from_min_max(Vec2::new(3.0, 3.0), Vec2::new(3.0, 9.0)),
        ] {
            let Some(target) = PixelsMut::new(&mut pixels, 16, 16) else {
                panic!("target");
            };
            let mut p = Painter::new(target, IVec2::new(-1, 0), &mut text, &mut masks);
            p.push_clip(clip);
            for &x0 in &edges {
                for &y0 in &edges {
                    for &x1 in &edges {
                        for &y1 in &edges {
                            let b = Rect {
                                min: Vec2::new(x0, y0),
                                max: Vec2::new(x1, y1),
                            };
                            let want = !IRect::round_out(&b).intersect(&p.clip).is_empty();
                            assert_eq!(p.is_visible(b), want, "{b:?} clip {:?}", p.clip);
                        }
                    }
                }
            }
        }
    }
}
