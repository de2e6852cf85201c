//! [`Damage`]: what one render changed, together with the canvas it changed,
//! ready for a partial texture upload.

use super::canvas::Canvas;
use super::damage::{PixelRect, TexelMove};
use super::upload::{self, StridedRect};

/// The result of a render ([`Panel::render`](crate::Panel::render),
/// [`Ui::render_damage`](crate::Ui::render_damage)): the canvas texel rects
/// repainted since the previous render (texture space, disjoint, inside the
/// canvas, a few at most; none when nothing changed) and the canvas itself,
/// borrowed together so the host uploads straight from it.
///
/// Pixels are premultiplied, sRGB-encoded RGBA8 (see [`upload`]).
#[derive(Clone, Copy, Debug)]
pub struct Damage<'a> {
    canvas: &'a Canvas,
    rects: &'a [PixelRect],
    moved: Option<TexelMove>,
    repainted: &'a [PixelRect],
}

impl<'a> Damage<'a> {
    pub(crate) fn new(
        canvas: &'a Canvas,
        rects: &'a [PixelRect],
        moved: Option<TexelMove>,
        repainted: &'a [PixelRect],
    ) -> Self {
        Damage {
            canvas,
            rects,
            moved,
            repainted,
        }
    }

    /// The texels this render moved inside the canvas (a scroll by copy),
    /// if any. [`Damage::rects`] covers them too; a host that makes the move
    /// in its texture first needs to upload only [`Damage::repainted`].
    /// Under [`ScrollCopy::Host`](crate::render::ScrollCopy::Host) the canvas
    /// itself did not move and the host must make the move: `rects` then
    /// holds only what was repainted.
    pub fn moved(&self) -> Option<TexelMove> {
        self.moved
    }

    /// What changed other than by [`Damage::moved`], texels (inside the
    /// canvas, disjoint). With no move it is [`Damage::rects`].
    /// Texture = previous frame, then the move, then these rects from the
    /// canvas = the picture (the canvas itself under
    /// [`ScrollCopy::Canvas`](crate::render::ScrollCopy::Canvas)).
    pub fn repainted(&self) -> &'a [PixelRect] {
        self.repainted
    }

    /// The repainted rects, texels.
    pub fn rects(&self) -> &'a [PixelRect] {
        self.rects
    }

    /// True when nothing was repainted (an idle frame: upload nothing).
    pub fn is_empty(&self) -> bool {
        self.rects.is_empty()
    }

    /// The whole canvas, after the render.
    pub fn canvas(&self) -> &'a Canvas {
        self.canvas
    }

    /// Calls `upload(rect, rows)` per rect with its rows tightly packed
    /// (`rect.width * 4` bytes per row), reusing `buf` (wgpu
    /// `queue.write_texture`, `glTexSubImage2D`). See
    /// [`upload::packed_rects`].
    pub fn packed_rects(&self, buf: &mut Vec<u8>, upload: impl FnMut(PixelRect, &[u8])) {
        upload::packed_rects(self.canvas, self.rects, buf, upload);
    }

    /// Zero-copy views of each rect with the canvas stride
    /// (`GL_UNPACK_ROW_LENGTH`, wgpu `bytes_per_row = stride`). See
    /// [`upload::strided_rects`].
    pub fn strided_rects(&self) -> impl Iterator<Item = StridedRect<'a>> + 'a {
        upload::strided_rects(self.canvas, self.rects)
    }
}
