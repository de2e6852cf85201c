//! Damage tracking: which texels changed since the last upload (Slint's model).
//!
//! The region keeps at most a few rects so repaint and upload work stays
//! proportional to what changed. Adding a rect that overlaps an existing one
//! merges them; when there are more rects than the cap, the pair whose union
//! grows the covered area least is merged. Rects are whole texels, clamped to
//! the canvas.

use smallvec::SmallVec;

use crate::geom::Rect;

/// A rectangle of whole texels: what hosts upload. `x, y` is the top-left
/// texel, `width × height` its extent; origin top-left, y down.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct PixelRect {
    /// Left column, texels.
    pub x: u32,
    /// Top row, texels.
    pub y: u32,
    /// Width, texels.
    pub width: u32,
    /// Height, texels.
    pub height: u32,
}

impl PixelRect {
    /// A rect from its top-left texel and size.
    pub const fn new(x: u32, y: u32, width: u32, height: u32) -> Self {
        Self {
            x,
            y,
            width,
            height,
        }
    }

    /// Exclusive right edge.
    pub fn right(&self) -> u32 {
        self.x.saturating_add(self.width)
    }

    /// Exclusive bottom edge.
    pub fn bottom(&self) -> u32 {
        self.y.saturating_add(self.height)
    }

    /// Number of texels.
    pub fn area(&self) -> u64 {
        u64::from(self.width) * u64::from(self.height)
    }

    /// True when it covers no texel.
    pub fn is_empty(&self) -> bool {
        self.width == 0 || self.height == 0
    }

    /// True when the texel `(x, y)` is inside.
    pub fn contains(&self, x: u32, y: u32) -> bool {
        x >= self.x && y >= self.y && x < self.right() && y < self.bottom()
    }

    /// True when `other` lies entirely inside `self` (empty rects are inside anything).
    pub fn contains_rect(&self, other: &Self) -> bool {
        other.is_empty()
            || (other.x >= self.x
                && other.y >= self.y
                && other.right() <= self.right()
                && other.bottom() <= self.bottom())
    }

    /// The overlap (empty when disjoint).
    pub fn intersect(&self, other: &Self) -> Self {
        let x0 = self.x.max(other.x);
        let y0 = self.y.max(other.y);
        let x1 = self.right().min(other.right());
        let y1 = self.bottom().min(other.bottom());
        if x1 <= x0 || y1 <= y0 {
            Self::default()
        } else {
            Self::new(x0, y0, x1 - x0, y1 - y0)
        }
    }

    /// True when the two share a texel.
    pub fn intersects(&self, other: &Self) -> bool {
        !self.intersect(other).is_empty()
    }

    /// The bounding rect of both (an empty operand is ignored).
    pub fn union(&self, other: &Self) -> Self {
        if self.is_empty() {
            return *other;
        }
        if other.is_empty() {
            return *self;
        }
        let x0 = self.x.min(other.x);
        let y0 = self.y.min(other.y);
        let x1 = self.right().max(other.right());
        let y1 = self.bottom().max(other.bottom());
        Self::new(x0, y0, x1 - x0, y1 - y0)
    }

    /// The smallest texel rect covering `rect` (canvas texels), clamped to a
    /// `width × height` canvas. NaN / empty rects give an empty result.
    pub fn from_rect_clamped(rect: Rect, width: u32, height: u32) -> Self {
        if rect.is_empty() {
            return Self::default();
        }
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "clamped to 0..=max first; float → u32 maps NaN to 0"
        )]
        let clampf = |v: f32, max: u32| -> u32 { v.clamp(0.0, max as f32) as u32 };
        let x0 = clampf(rect.min.x.floor(), width);
        let y0 = clampf(rect.min.y.floor(), height);
        let x1 = clampf(rect.max.x.ceil(), width);
        let y1 = clampf(rect.max.y.ceil(), height);
        if x1 <= x0 || y1 <= y0 {
            Self::default()
        } else {
            Self::new(x0, y0, x1 - x0, y1 - y0)
        }
    }

    /// As a float [`Rect`] in canvas texels.
    pub fn to_rect(&self) -> Rect {
        Rect::new(
            self.x as f32,
            self.y as f32,
            self.width as f32,
            self.height as f32,
        )
    }
}

/// The set of damaged texels of a `width × height` canvas, as at most
/// `max_rects` disjoint [`PixelRect`]s.
#[derive(Clone, Debug)]
pub struct DirtyRegion {
    rects: SmallVec<[PixelRect; 8]>,
    max_rects: usize,
    width: u32,
    height: u32,
}

impl DirtyRegion {
    /// The default rect cap.
    pub const DEFAULT_MAX_RECTS: usize = 4;

    /// An empty region for a `width × height` canvas, with the default cap.
    pub fn new(width: u32, height: u32) -> Self {
        Self::with_max_rects(width, height, Self::DEFAULT_MAX_RECTS)
    }

    /// An empty region keeping at most `max_rects` rects (at least 1).
    pub fn with_max_rects(width: u32, height: u32, max_rects: usize) -> Self {
        Self {
            rects: SmallVec::new(),
            max_rects: max_rects.max(1),
            width,
            height,
        }
    }

    /// The rect cap.
    pub fn max_rects(&self) -> usize {
        self.max_rects
    }

    /// Changes the canvas size; existing rects are clamped to it.
    pub fn set_canvas_size(&mut self, width: u32, height: u32) {
        self.width = width;
        self.height = height;
        let all = PixelRect::new(0, 0, width, height);
        self.rects.iter_mut().for_each(|r| *r = r.intersect(&all));
        self.rects.retain(|r| !r.is_empty());
    }

    /// Marks `rect` (canvas texels, rounded out to whole texels and clamped).
    pub fn add(&mut self, rect: Rect) {
        self.add_pixel_rect(PixelRect::from_rect_clamped(rect, self.width, self.height));
    }

    /// Marks the whole canvas.
    pub fn add_all(&mut self) {
        self.rects.clear();
        self.add_pixel_rect(PixelRect::new(0, 0, self.width, self.height));
    }

    /// Marks a texel rect (clamped to the canvas).
    pub fn add_pixel_rect(&mut self, rect: PixelRect) {
        let rect = rect.intersect(&PixelRect::new(0, 0, self.width, self.height));
        if rect.is_empty() || self.rects.iter().any(|r| r.contains_rect(&rect)) {
            return;
        }
        self.rects.retain(|r| !rect.contains_rect(r));
        self.rects.push(rect);
        self.normalize();
    }

    /// Merges overlapping rects, then merges least-growth pairs down to the cap.
    fn normalize(&mut self) {
        loop {
            let n = self.rects.len();
            let mut overlap: Option<(usize, usize)> = None;
            let mut best: Option<(u64, usize, usize)> = None;
            for i in 0..n {
                for j in i + 1..n {
                    let (a, b) = (self.rects[i], self.rects[j]);
                    if overlap.is_none() && a.intersects(&b) {
                        overlap = Some((i, j));
                    }
                    let covered = a.area() + b.area() - a.intersect(&b).area();
                    let growth = a.union(&b).area() - covered;
                    if best.is_none_or(|(g, _, _)| growth < g) {
                        best = Some((growth, i, j));
                    }
                }
            }
            let pair = match (overlap, best) {
                (Some(p), _) => p,
                (None, Some((_, i, j))) if n > self.max_rects => (i, j),
                _ => return,
            };
            let merged = self.rects[pair.0].union(&self.rects[pair.1]);
            self.rects.swap_remove(pair.1);
            self.rects.swap_remove(pair.0);
            self.rects.retain(|r| !merged.contains_rect(r));
            self.rects.push(merged);
        }
    }

    /// The damaged rects: disjoint, non-empty, at most [`DirtyRegion::max_rects`].
    pub fn rects(&self) -> &[PixelRect] {
        &self.rects
    }

    /// True when nothing is damaged.
    pub fn is_empty(&self) -> bool {
        self.rects.is_empty()
    }

    /// Forgets all damage (after repaint and upload).
    pub fn clear(&mut self) {
        self.rects.clear();
    }

    /// Total damaged texels (rects are disjoint, so this is exact).
    pub fn area(&self) -> u64 {
        self.rects.iter().map(PixelRect::area).sum()
    }

    /// The bounding rect of all damage.
    pub fn bounds(&self) -> PixelRect {
        self.rects
            .iter()
            .fold(PixelRect::default(), |a, r| a.union(r))
    }
}

/// Texels a render moved inside the canvas (a scroll by copy, see
/// [`Widget::scrolls_by_copy`](crate::Widget::scrolls_by_copy)): each texel
/// of `dst` took the value the texel `(src_x, src_y)` texels further on had
/// before (`dst` shifted to `(src_x, src_y)` is the source, inside the
/// canvas; the two may overlap). A host whose texture still holds the
/// previous frame can make the same move on the GPU (copy through a scratch
/// texture where they overlap) and then upload only
/// [`Damage::repainted`](crate::render::Damage::repainted).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TexelMove {
    /// Where the moved texels are now, texels.
    pub dst: PixelRect,
    /// Left column of where they were, texels.
    pub src_x: u32,
    /// Top row of where they were, texels.
    pub src_y: u32,
}

/// Who makes the move of a scroll by copy ([`TexelMove`]), set with
/// [`Ui::set_scroll_copy`](crate::Ui::set_scroll_copy).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ScrollCopy {
    /// The canvas moves its own texels (the default): [`Ui::canvas`](crate::Ui::canvas)
    /// is always the whole current picture and
    /// [`Damage::rects`](crate::render::Damage::rects) cover the moved
    /// texels, so a host that uploads those rects stays right.
    #[default]
    Canvas,
    /// The host makes every [`Damage::moved`](crate::render::Damage::moved)
    /// in its own texture (a GPU copy, as `GpuMipTexture::update_damage`
    /// does in the wgpu host) and uploads the rects: the canvas skips the
    /// move, which on a canvas-wide list is most of a scrolled frame (a
    /// 1024² canvas is 4 MiB to move). [`Damage::rects`](crate::render::Damage::rects)
    /// and [`Ui::render`](crate::Ui::render) then hold only what was
    /// repainted, and after a scroll the canvas is a staging buffer: its
    /// texels inside a move's `dst` but outside the rects repainted since
    /// keep what was painted there before, until the next full repaint. Use
    /// [`ScrollCopy::Canvas`] when something reads the whole canvas (the CPU
    /// CRT reference, screenshots, CPU mips).
    Host,
}

impl TexelMove {
    /// Where the moved texels were, texels (same size as `dst`).
    pub fn src(&self) -> PixelRect {
        PixelRect::new(self.src_x, self.src_y, self.dst.width, self.dst.height)
    }
}
