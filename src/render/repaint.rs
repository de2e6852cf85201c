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
use super::path_fill::MaskScratch;
use super::text::TextSystem;
use super::{Color, Painter};

/// Reusable buffers for repainting: the scratch target and the path masks.
/// Keep one per UI; after warm-up, repaints allocate nothing here.
#[derive(Debug, Default)]
pub struct PaintScratch {
    target: Vec<u8>,
    /// Path coverage masks, shared with full-canvas painters.
    pub masks: MaskScratch,
}

impl PaintScratch {
    /// Empty scratch.
    pub fn new() -> PaintScratch {
        PaintScratch::default()
    }

    /// Bytes currently reserved for the scratch target.
    pub fn target_capacity(&self) -> usize {
        self.target.capacity()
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
    pub fn repaint_rect(
        &mut self,
        rect: PixelRect,
        background: Color,
        text: &mut TextSystem,
        scratch: &mut PaintScratch,
        paint: impl FnOnce(&mut Painter<'_>),
    ) -> PixelRect {
        let r = rect.intersect(&PixelRect::new(0, 0, self.width(), self.height()));
        if r.is_empty() {
            return PixelRect::default();
        }
        let len = r.width as usize * r.height as usize * 4;
        scratch.target.clear();
        scratch.target.resize(len, 0);
        let Some(target) = PixelsMut::new(&mut scratch.target, r.width, r.height) else {
            return PixelRect::default();
        };
        {
            let origin = IVec2::new(r.x as i32, r.y as i32);
            let mut p = Painter::new(target, origin, text, &mut scratch.masks);
            p.clear(background);
            paint(&mut p);
        }
        let stride = self.stride();
        let row_bytes = r.width as usize * 4;
        let dst = self.pixels_mut();
        for (i, src) in scratch.target.chunks_exact(row_bytes).enumerate() {
            let a = (r.y as usize + i) * stride + r.x as usize * 4;
            if let Some(d) = dst.get_mut(a..a + row_bytes) {
                d.copy_from_slice(src);
            }
        }
        r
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
        let r = rect.intersect(&PixelRect::new(0, 0, self.width(), self.height()));
        if r.is_empty() {
            return PixelRect::default();
        }
        let mut p = self.painter(text, masks);
        // A base clip, not a pushed one: an unbalanced `pop_clip` in `paint`
        // must not let it draw outside the damage rect.
        p.restrict_base(r.to_rect());
        p.clear(background);
        paint(&mut p);
        r
    }
}
