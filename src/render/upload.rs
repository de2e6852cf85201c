//! Helpers for hosts uploading damage rects to a GPU texture.
//!
//! # Pixel format
//!
//! Canvas bytes are **premultiplied** RGBA8 whose colour channels are
//! **sRGB-encoded** (blending happens on the encoded values, as in tiny-skia
//! and most 2D UI toolkits).
//!
//! - wgpu: create the texture as `Rgba8UnormSrgb` (the GPU decodes to linear
//!   when sampling) and composite with premultiplied-alpha blending
//!   (`BlendState::PREMULTIPLIED_ALPHA_BLENDING`: src factor One, dst
//!   OneMinusSrcAlpha). Strictly, premultiplication happened in encoded space,
//!   so fully correct results need `Rgba8Unorm` + manual decode; for opaque UI
//!   and antialiased edges the difference is invisible and sRGB is the usual choice.
//! - OpenGL: `GL_SRGB8_ALPHA8`, `glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA)`.
//! - A host that needs straight alpha uses [`unpremultiply`]; one that needs
//!   linear-light floats uses [`to_linear_straight`].
//!
//! # Which upload iterator
//!
//! - [`packed_rects`]: each rect's rows copied tightly (`bytes_per_row =
//!   width * 4`). Works everywhere (`glTexSubImage2D` without
//!   `GL_UNPACK_ROW_LENGTH`, wgpu `queue.write_texture`). Copies the rect once
//!   into the caller's reusable buffer.
//! - [`strided_rects`]: zero-copy; the slice starts at the rect's first texel
//!   and rows are [`StridedRect::stride`] bytes apart (the canvas stride). Use
//!   with wgpu `write_texture` (`bytes_per_row = stride`, the slice as data) or
//!   GL with `GL_UNPACK_ROW_LENGTH = canvas width`. Note wgpu's
//!   `write_texture` does not require 256-byte row alignment (only buffer
//!   copies do).

use super::canvas::Canvas;
use super::damage::PixelRect;

/// A damage rect as a window into the full canvas bytes.
#[derive(Clone, Copy, Debug)]
pub struct StridedRect<'a> {
    /// The rect, texels (clamped to the canvas).
    pub rect: PixelRect,
    /// Bytes from the rect's top-left texel to the end of its last row.
    pub bytes: &'a [u8],
    /// Bytes between the starts of consecutive rows (canvas width * 4).
    pub stride: usize,
}

fn clamp(canvas: &Canvas, r: &PixelRect) -> PixelRect {
    r.intersect(&PixelRect::new(0, 0, canvas.width(), canvas.height()))
}

/// Copies the rows of `rect` (clamped) tightly into `out` (cleared first;
/// `rect.width * 4` bytes per row). Returns the clamped rect.
pub fn pack_rect(canvas: &Canvas, rect: PixelRect, out: &mut Vec<u8>) -> PixelRect {
    out.clear();
    let r = clamp(canvas, &rect);
    if r.is_empty() {
        return r;
    }
    let stride = canvas.stride();
    let row = r.width as usize * 4;
    out.reserve(row * r.height as usize);
    let px = canvas.pixels();
    for y in r.y..r.bottom() {
        let a = y as usize * stride + r.x as usize * 4;
        if let Some(s) = px.get(a..a + row) {
            out.extend_from_slice(s);
        }
    }
    r
}

/// Calls `upload(rect, tightly_packed_rows)` for every non-empty rect, reusing `buf`.
pub fn packed_rects(
    canvas: &Canvas,
    rects: &[PixelRect],
    buf: &mut Vec<u8>,
    mut upload: impl FnMut(PixelRect, &[u8]),
) {
    for r in rects {
        let r = pack_rect(canvas, *r, buf);
        if !r.is_empty() {
            upload(r, buf);
        }
    }
}

/// Zero-copy views of each non-empty rect (see the module docs).
pub fn strided_rects<'a>(
    canvas: &'a Canvas,
    rects: &'a [PixelRect],
) -> impl Iterator<Item = StridedRect<'a>> + 'a {
    let stride = canvas.stride();
    rects.iter().filter_map(move |r| {
        let r = clamp(canvas, r);
        if r.is_empty() {
            return None;
        }
        let start = r.y as usize * stride + r.x as usize * 4;
        let end = (r.bottom() as usize - 1) * stride + r.right() as usize * 4;
        let bytes = canvas.pixels().get(start..end)?;
        Some(StridedRect {
            rect: r,
            bytes,
            stride,
        })
    })
}

/// Converts premultiplied RGBA8 to straight alpha in place (colour of fully
/// transparent pixels becomes 0).
pub fn unpremultiply(pixels: &mut [u8]) {
    for px in pixels.chunks_exact_mut(4) {
        let a = u32::from(px[3]);
        if a == 0 {
            px[..3].fill(0);
        } else if a < 255 {
            for c in &mut px[..3] {
                *c = ((u32::from(*c) * 255 + a / 2) / a).min(255) as u8;
            }
        }
    }
}

/// Decodes one sRGB-encoded channel (0–255) to linear light (0.0–1.0).
pub fn srgb_to_linear(c: u8) -> f32 {
    let c = f32::from(c) / 255.0;
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// Encodes linear light (0.0–1.0, clamped) as an sRGB channel.
pub fn linear_to_srgb(l: f32) -> u8 {
    let l = if l.is_nan() { 0.0 } else { l.clamp(0.0, 1.0) };
    let c = if l <= 0.003_130_8 {
        l * 12.92
    } else {
        1.055 * l.powf(1.0 / 2.4) - 0.055
    };
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "c is in 0..=1 (l is clamped), so this rounds into 0..=255"
    )]
    let byte = (c * 255.0 + 0.5) as u8;
    byte
}

/// Converts premultiplied sRGB-encoded RGBA8 to **straight-alpha linear-light**
/// RGBA floats (`out` is cleared first; 4 floats per pixel).
pub fn to_linear_straight(pixels: &[u8], out: &mut Vec<[f32; 4]>) {
    out.clear();
    out.reserve(pixels.len() / 4);
    for px in pixels.chunks_exact(4) {
        let a = px[3];
        let un = |c: u8| -> u8 {
            if a == 0 {
                0
            } else {
                ((u32::from(c) * 255 + u32::from(a) / 2) / u32::from(a)).min(255) as u8
            }
        };
        out.push([
            srgb_to_linear(un(px[0])),
            srgb_to_linear(un(px[1])),
            srgb_to_linear(un(px[2])),
            f32::from(a) / 255.0,
        ]);
    }
}
