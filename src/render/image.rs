//! Images: premultiplied RGBA8 pixel blocks that the painter scales into
//! destination rects.

use super::{MAX_CANVAS_SIDE, RenderError};

/// How an image is sampled when scaled.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum ImageQuality {
    /// Nearest texel: crisp pixel art.
    Nearest,
    /// Bilinear filtering of premultiplied texels.
    #[default]
    Bilinear,
}

/// An immutable image: `width × height` pixels of premultiplied sRGB-encoded
/// RGBA8, row-major, stride `width * 4`. Zero-sized images are valid and draw nothing.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ImageData {
    width: u32,
    height: u32,
    data: Vec<u8>,
}

fn check(width: u32, height: u32, len: usize) -> Result<(), RenderError> {
    if width > MAX_CANVAS_SIDE || height > MAX_CANVAS_SIDE {
        return Err(RenderError::TooLarge { width, height });
    }
    let expected = width as usize * height as usize * 4;
    if len != expected {
        return Err(RenderError::BadPixelData {
            expected,
            actual: len,
        });
    }
    Ok(())
}

impl ImageData {
    /// From premultiplied RGBA8 bytes (channels above alpha are clamped to it).
    pub fn from_premultiplied(
        width: u32,
        height: u32,
        mut data: Vec<u8>,
    ) -> Result<Self, RenderError> {
        check(width, height, data.len())?;
        for px in data.chunks_exact_mut(4) {
            let a = px[3];
            for c in &mut px[..3] {
                *c = (*c).min(a);
            }
        }
        Ok(Self {
            width,
            height,
            data,
        })
    }

    /// From straight-alpha sRGB RGBA8 bytes (what PNG decoders produce).
    pub fn from_straight_rgba(width: u32, height: u32, rgba: &[u8]) -> Result<Self, RenderError> {
        check(width, height, rgba.len())?;
        let mut data = Vec::with_capacity(rgba.len());
        for px in rgba.chunks_exact(4) {
            let p = tiny_skia::ColorU8::from_rgba(px[0], px[1], px[2], px[3]).premultiply();
            data.extend_from_slice(&[p.red(), p.green(), p.blue(), p.alpha()]);
        }
        Ok(Self {
            width,
            height,
            data,
        })
    }

    /// From a tiny-skia pixmap (already premultiplied).
    pub fn from_pixmap(pixmap: tiny_skia::Pixmap) -> Result<Self, RenderError> {
        let (w, h) = (pixmap.width(), pixmap.height());
        Self::from_premultiplied(w, h, pixmap.take())
    }

    /// Decodes a PNG file's bytes.
    pub fn decode_png(bytes: &[u8]) -> Result<Self, RenderError> {
        let p =
            tiny_skia::Pixmap::decode_png(bytes).map_err(|e| RenderError::Png(e.to_string()))?;
        Self::from_pixmap(p)
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// Premultiplied RGBA8 bytes.
    pub fn data(&self) -> &[u8] {
        &self.data
    }

    #[inline]
    fn texel(&self, x: u32, y: u32) -> [u32; 4] {
        let i = (y as usize * self.width as usize + x as usize) * 4;
        match self.data.get(i..i + 4) {
            Some(p) => [p[0].into(), p[1].into(), p[2].into(), p[3].into()],
            None => [0; 4],
        }
    }

    /// Samples at image-space position `(u, v)` in pixels (pixel centres at
    /// `i + 0.5`), clamping at the edges. Returns premultiplied channels.
    #[inline]
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "texel indices are clamped into 0..=side - 1 and weights are in 0..=256 before the cast; NaN (from a non-finite position) saturates to texel 0 / weight 0"
    )]
    pub(crate) fn sample(&self, u: f32, v: f32, quality: ImageQuality) -> [u32; 4] {
        let (w, h) = (self.width as f32, self.height as f32);
        match quality {
            ImageQuality::Nearest => {
                let x = u.floor().clamp(0.0, w - 1.0) as u32;
                let y = v.floor().clamp(0.0, h - 1.0) as u32;
                self.texel(x, y)
            }
            ImageQuality::Bilinear => {
                let (u, v) = (u - 0.5, v - 0.5);
                let (fu, fv) = (u.floor(), v.floor());
                let wx = ((u - fu) * 256.0 + 0.5) as u32;
                let wy = ((v - fv) * 256.0 + 0.5) as u32;
                let x0 = fu.clamp(0.0, w - 1.0) as u32;
                let x1 = (fu + 1.0).clamp(0.0, w - 1.0) as u32;
                let y0 = fv.clamp(0.0, h - 1.0) as u32;
                let y1 = (fv + 1.0).clamp(0.0, h - 1.0) as u32;
                let (p00, p10, p01, p11) = (
                    self.texel(x0, y0),
                    self.texel(x1, y0),
                    self.texel(x0, y1),
                    self.texel(x1, y1),
                );
                let mut out = [0u32; 4];
                for k in 0..4 {
                    let top = p00[k] * (256 - wx) + p10[k] * wx;
                    let bot = p01[k] * (256 - wx) + p11[k] * wx;
                    out[k] = (top * (256 - wy) + bot * wy + 32768) >> 16;
                }
                out
            }
        }
    }
}
