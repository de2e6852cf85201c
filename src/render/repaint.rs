//! Partial repaint: repaint one damage rect of the canvas.
//!
//! Two equivalent routes, both byte-identical to a full repaint (see the
//! painter's module docs):
//! - [`Canvas::repaint_rect`]: render into a scratch buffer the size of the
//!   rect (target origin = rect top-left), then copy its rows into the canvas.
//!   This is the design's reference route; the scratch buffer is reused.
//! - [`Canvas::repaint_rect_in_place`]: paint straight into the canvas with the
//!   rect as the clip. No copy; preferred when nothing else reads the canvas
//!   concurrently.

use glam::IVec2;

use super::canvas::{Canvas, PixelsMut};
use super::damage::PixelRect;
use super::limits::CacheLimits;
use super::path_fill::MaskScratch;
use super::text::TextSystem;
use super::{Color, Painter};

/// Reusable buffers for repainting: the scratch target and the path masks.
/// Keep one per UI; after warm-up, repaints allocate nothing here.
///
/// The scratch target holds at most [`CacheLimits::paint_scratch_bytes`]
/// (or one canvas row, if wider): a larger damage rect is repainted in
/// bands of whole rows that fit.
#[derive(Debug)]
pub struct PaintScratch {
    target: Vec<u8>,
    limit: usize,
    /// Path coverage masks, shared with full-canvas painters.
    pub masks: MaskScratch,
}

impl Default for PaintScratch {
    fn default() -> Self {
        Self {
            target: Vec::new(),
            limit: CacheLimits::DEFAULT.paint_scratch_bytes,
            masks: MaskScratch::default(),
        }
    }
}

impl PaintScratch {
    /// Empty scratch with the default limit.
    pub fn new() -> Self {
        Self::default()
    }

    /// Bytes currently reserved for the scratch target.
    pub fn target_capacity(&self) -> usize {
        self.target.capacity()
    }

    /// The most bytes the scratch target grows to (see
    /// [`CacheLimits::paint_scratch_bytes`]).
    pub fn limit(&self) -> usize {
        self.limit
    }

    /// Sets the scratch target's limit in bytes, releasing what it holds
    /// beyond it now.
    pub fn set_limit(&mut self, bytes: usize) {
        self.limit = bytes;
        if self.target.capacity() > bytes {
            self.target = Vec::new();
        }
    }
}

impl Canvas {
    /// A painter over the whole canvas (origin `(0, 0)`), for full repaints.
    pub fn painter<'a>(
        &'a mut self,
        text: &'a mut TextSystem,
        masks: &'a mut MaskScratch,
    ) -> Painter<'a> {
        Painter::new(self.as_pixels_mut(), IVec2::ZERO, text, masks)
    }

    /// Repaints `rect` (clamped to the canvas) through a scratch buffer: clears
    /// it to `background`, runs `paint` with a painter whose target covers only
    /// `rect` (canvas coordinates as usual), then copies the rows back.
    /// Returns the clamped rect actually repainted.
    ///
    /// When `rect` needs more than [`PaintScratch::limit`] bytes, it is
    /// repainted in horizontal bands that fit (at least one row), calling
    /// `paint` once per band; the texels are the same either way.
    pub fn repaint_rect(
        &mut self,
        rect: PixelRect,
        background: Color,
        text: &mut TextSystem,
        scratch: &mut PaintScratch,
        paint: impl FnMut(&mut Painter<'_>),
    ) -> PixelRect {
        self.repaint_rect_keeping(rect, background, &[], text, scratch, paint)
    }

    /// [`Canvas::repaint_rect`] without clearing the texels of `keep`
    /// (sorted by left edge), which `paint` covers opaquely.
    pub(crate) fn repaint_rect_keeping(
        &mut self,
        rect: PixelRect,
        background: Color,
        keep: &[PixelRect],
        text: &mut TextSystem,
        scratch: &mut PaintScratch,
        mut paint: impl FnMut(&mut Painter<'_>),
    ) -> PixelRect {
        let r = rect.intersect(&PixelRect::new(0, 0, self.width(), self.height()));
        if r.is_empty() {
            return PixelRect::default();
        }
        let row_bytes = r.width as usize * 4;
        let band_rows = u32::try_from((scratch.limit / row_bytes).clamp(1, r.height as usize))
            .unwrap_or(r.height);
        let mut y = r.y;
        while y < r.bottom() {
            let rows = band_rows.min(r.bottom() - y);
            let band = PixelRect::new(r.x, y, r.width, rows);
            self.repaint_band(band, background, keep, text, scratch, &mut paint);
            y += rows;
        }
        r
    }

    /// One band of [`Canvas::repaint_rect`]: `band` is inside the canvas and
    /// fits the scratch limit (or is one row).
    fn repaint_band(
        &mut self,
        band: PixelRect,
        background: Color,
        keep: &[PixelRect],
        text: &mut TextSystem,
        scratch: &mut PaintScratch,
        paint: &mut impl FnMut(&mut Painter<'_>),
    ) {
        let len = band.width as usize * band.height as usize * 4;
        // Grown only (zeroing it each band cost as much as the clear that
        // follows); what a smaller band leaves there is overwritten: the
        // clear writes every texel but those under opaque widgets, which
        // their paint covers.
        if scratch.target.len() < len {
            scratch.target.clear();
            // Exact: amortized growth could double past the limit.
            scratch.target.reserve_exact(len);
            scratch.target.resize(len, 0);
        }
        let Some(target) = scratch
            .target
            .get_mut(..len)
            .and_then(|t| PixelsMut::new(t, band.width, band.height))
        else {
            return;
        };
        {
            // Canvas sides are at most MAX_CANVAS_SIDE, far inside i32.
            let origin = IVec2::new(
                i32::try_from(band.x).unwrap_or(i32::MAX),
                i32::try_from(band.y).unwrap_or(i32::MAX),
            );
            let mut p = Painter::new(target, origin, text, &mut scratch.masks);
            p.clear_keeping(background, keep);
            paint(&mut p);
        }
        let stride = self.stride();
        let row_bytes = band.width as usize * 4;
        let dst = self.pixels_mut();
        let painted = scratch.target.get(..len).unwrap_or(&[]);
        for (i, src) in painted.chunks_exact(row_bytes).enumerate() {
            let a = (band.y as usize + i) * stride + band.x as usize * 4;
            if let Some(d) = dst.get_mut(a..a + row_bytes) {
                d.copy_from_slice(src);
            }
        }
    }

    /// Repaints `rect` (clamped) directly in the canvas with `rect` as the clip:
    /// same bytes as [`Canvas::repaint_rect`], without the copy.
    pub fn repaint_rect_in_place(
        &mut self,
        rect: PixelRect,
        background: Color,
        text: &mut TextSystem,
        masks: &mut MaskScratch,
        paint: impl FnOnce(&mut Painter<'_>),
    ) -> PixelRect {
        self.repaint_rect_in_place_keeping(rect, background, &[], text, masks, paint)
    }

    /// [`Canvas::repaint_rect_in_place`] without clearing the texels of
    /// `keep` (sorted by left edge), which `paint` covers opaquely.
    pub(crate) fn repaint_rect_in_place_keeping(
        &mut self,
        rect: PixelRect,
        background: Color,
        keep: &[PixelRect],
        text: &mut TextSystem,
        masks: &mut MaskScratch,
        paint: impl FnOnce(&mut Painter<'_>),
    ) -> PixelRect {
        let r = rect.intersect(&PixelRect::new(0, 0, self.width(), self.height()));
        if r.is_empty() {
            return PixelRect::default();
        }
        let mut p = self.painter(text, masks);
        // A base clip, not a pushed one: an unbalanced `pop_clip` in `paint`
        // must not let it draw outside the damage rect.
        p.restrict_base(r.to_rect());
        p.clear_keeping(background, keep);
        paint(&mut p);
        r
    }
}
