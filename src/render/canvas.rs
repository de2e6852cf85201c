//! The canvas: the UI's premultiplied RGBA8 texture, and a borrowed view of
//! any pixel buffer a [`Painter`](super::Painter) can draw into.

use super::damage::PixelRect;
use super::{Color, RenderError};
use crate::geom::Size;

/// Largest canvas or image side in texels. tiny-skia's antialiased rasterizer
/// and our `u32` byte offsets stay well inside their limits below this.
pub const MAX_CANVAS_SIDE: u32 = 16384;

/// The UI's pixels: `width × height` texels of **premultiplied, sRGB-encoded
/// RGBA8**, row-major, stride `width * 4` bytes, origin top-left.
///
/// Backed by a tiny-skia [`tiny_skia::Pixmap`]. A zero-sized canvas is valid
/// (tiny-skia refuses 0-sized pixmaps, so it simply holds no pixmap): painting
/// into it is a no-op and [`Canvas::pixels`] is empty.
#[derive(Clone, Debug)]
pub struct Canvas {
    pixmap: Option<tiny_skia::Pixmap>,
    width: u32,
    height: u32,
}

impl Default for Canvas {
    /// An empty (zero-sized) canvas.
    fn default() -> Self {
        Self {
            pixmap: None,
            width: 0,
            height: 0,
        }
    }
}

impl Canvas {
    /// A transparent canvas of `width × height` texels.
    ///
    /// Errors with [`RenderError::TooLarge`] beyond [`MAX_CANVAS_SIDE`].
    pub fn new(width: u32, height: u32) -> Result<Self, RenderError> {
        let mut c = Self {
            pixmap: None,
            width: 0,
            height: 0,
        };
        c.resize(width, height)?;
        Ok(c)
    }

    /// Resizes to `width × height` texels. Contents become transparent when the
    /// size changes (the caller repaints everything after a resize); a resize to
    /// the current size keeps the pixels.
    pub fn resize(&mut self, width: u32, height: u32) -> Result<(), RenderError> {
        if width > MAX_CANVAS_SIDE || height > MAX_CANVAS_SIDE {
            return Err(RenderError::TooLarge { width, height });
        }
        if width == self.width && height == self.height {
            return Ok(());
        }
        self.pixmap = tiny_skia::Pixmap::new(width, height);
        if self.pixmap.is_none() {
            // Zero-sized: keep the canvas empty on both axes.
            self.width = 0;
            self.height = 0;
            if width != 0 && height != 0 {
                return Err(RenderError::TooLarge { width, height });
            }
        } else {
            self.width = width;
            self.height = height;
        }
        Ok(())
    }

    /// Width in texels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in texels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// True when the canvas has no texels.
    pub fn is_empty(&self) -> bool {
        self.pixmap.is_none()
    }

    /// Premultiplied sRGB-encoded RGBA8 bytes, row-major, stride `width * 4`.
    pub fn pixels(&self) -> &[u8] {
        self.pixmap.as_ref().map_or(&[], |p| p.data())
    }

    /// Mutable access to the bytes of [`Canvas::pixels`].
    pub fn pixels_mut(&mut self) -> &mut [u8] {
        self.pixmap.as_mut().map_or(&mut [], |p| p.data_mut())
    }

    /// Row stride in bytes (`width * 4`).
    pub fn stride(&self) -> usize {
        self.width as usize * 4
    }

    /// The premultiplied pixel at `(x, y)` texels, `None` outside.
    pub fn pixel(&self, x: u32, y: u32) -> Option<[u8; 4]> {
        let p = self.pixmap.as_ref()?.pixel(x, y)?;
        Some([p.red(), p.green(), p.blue(), p.alpha()])
    }

    /// Fills the whole canvas with `color`.
    pub fn clear(&mut self, color: Color) {
        // Our own premultiplication (not tiny-skia's float path) so a clear and a
        // partial repaint's background fill produce the same bytes.
        let px = color.premultiplied();
        for chunk in self.pixels_mut().chunks_exact_mut(4) {
            chunk.copy_from_slice(&px);
        }
    }

    /// Moves pixels inside `rect` (clamped to the canvas): every texel `p`
    /// of `rect` with `p + (dx, dy)` also inside takes that texel's value;
    /// the others keep theirs. Returns the texels written to (empty when the
    /// move leaves nothing inside). A scroll by copy (see
    /// [`Widget::scrolls_by_copy`](crate::Widget::scrolls_by_copy)).
    pub(crate) fn move_pixels(&mut self, rect: PixelRect, dx: i32, dy: i32) -> PixelRect {
        let dst = self.move_dst(rect, dx, dy);
        if dst.is_empty() {
            return dst;
        }
        let (x, y, w, h) = (dst.x, dst.y, dst.width, dst.height);
        let stride = self.stride();
        let row = w as usize * 4;
        let src_x = x.saturating_add_signed(dx) as usize * 4;
        let pixels = self.pixels_mut();
        let mut copy = |ty: u32| {
            let sy = ty.saturating_add_signed(dy) as usize;
            let from = sy * stride + src_x;
            pixels.copy_within(from..from + row, ty as usize * stride + x as usize * 4);
        };
        // Rows are read before they are overwritten: from the top when the
        // source lies below, from the bottom when it lies above.
        if dy > 0 {
            (y..y + h).for_each(&mut copy);
        } else {
            (y..y + h).rev().for_each(&mut copy);
        }
        dst
    }

    /// The texels [`Canvas::move_pixels`] would write, without moving any.
    pub(crate) fn move_dst(&self, rect: PixelRect, dx: i32, dy: i32) -> PixelRect {
        let rect = rect.intersect(&PixelRect::new(0, 0, self.width, self.height));
        let shrink = |start: u32, len: u32, d: i32| -> (u32, u32) {
            let len = len.saturating_sub(d.unsigned_abs());
            let start = if d < 0 {
                start + d.unsigned_abs()
            } else {
                start
            };
            (start, len)
        };
        let (x, w) = shrink(rect.x, rect.width, dx);
        let (y, h) = shrink(rect.y, rect.height, dy);
        let dst = PixelRect::new(x, y, w, h);
        if dst.is_empty() {
            PixelRect::default()
        } else {
            dst
        }
    }

    /// The underlying tiny-skia pixmap (`None` when zero-sized).
    pub fn pixmap(&self) -> Option<&tiny_skia::Pixmap> {
        self.pixmap.as_ref()
    }

    /// A painter view of the whole canvas (target origin `(0, 0)`).
    pub fn as_pixels_mut(&mut self) -> PixelsMut<'_> {
        let (w, h) = (self.width, self.height);
        PixelsMut {
            data: self.pixels_mut(),
            width: w,
            height: h,
        }
    }
}

/// A mutable view of premultiplied RGBA8 pixels (`width × height`, stride
/// `width * 4`): the target a [`Painter`](super::Painter) draws into. It may be
/// the whole canvas or a scratch buffer covering a sub-rectangle of it.
#[derive(Debug)]
pub struct PixelsMut<'a> {
    pub(crate) data: &'a mut [u8],
    pub(crate) width: u32,
    pub(crate) height: u32,
}

impl<'a> PixelsMut<'a> {
    /// Wraps `data` as `width × height` pixels; `None` when `data` is shorter
    /// than `width * height * 4` bytes.
    pub fn new(data: &'a mut [u8], width: u32, height: u32) -> Option<Self> {
        let need = (width as usize)
            .checked_mul(height as usize)?
            .checked_mul(4)?;
        let data = data.get_mut(..need)?;
        Some(PixelsMut {
            data,
            width,
            height,
        })
    }

    /// A view of a tiny-skia pixmap.
    pub fn from_pixmap(pixmap: &'a mut tiny_skia::Pixmap) -> Self {
        let (width, height) = (pixmap.width(), pixmap.height());
        PixelsMut {
            data: pixmap.data_mut(),
            width,
            height,
        }
    }

    /// Width in texels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in texels.
    pub fn height(&self) -> u32 {
        self.height
    }
}

/// The canvas size in whole texels for a UI canvas of `size` texels: rounded
/// up, at most [`MAX_CANVAS_SIDE`].
pub(crate) fn canvas_pixel_size(size: Size) -> (u32, u32) {
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "finite and positive here; float → u32 saturates and is capped right after"
    )]
    let f = |v: f32| {
        if v.is_finite() && v > 0.0 {
            (v.ceil() as u32).min(MAX_CANVAS_SIDE)
        } else {
            0
        }
    };
    (f(size.width), f(size.height))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_sized_canvas_is_harmless() {
        let mut c = Canvas::new(0, 10).expect("canvas");
        assert!(c.is_empty());
        assert_eq!(c.pixels().len(), 0);
        c.clear(Color::WHITE);
        assert!(c.resize(4, 2).is_ok());
        assert_eq!(c.pixels().len(), 4 * 2 * 4);
        assert!(c.resize(4, 0).is_ok());
        assert_eq!((c.width(), c.height()), (0, 0));
        assert!(matches!(
            c.resize(MAX_CANVAS_SIDE + 1, 1),
            Err(RenderError::TooLarge { .. })
        ));
    }

    #[test]
    fn clear_writes_premultiplied() {
        let mut c = Canvas::new(2, 1).expect("canvas");
        c.clear(Color::rgba(255, 0, 0, 128));
        assert_eq!(c.pixel(1, 0), Some([128, 0, 0, 128]));
    }
}
