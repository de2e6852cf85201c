//! A texture kept the way a GPU host keeps it from a render's `Damage`: the
//! move of a scroll by copy (`Damage::moved`) made on its own texels, then
//! rects copied from the canvas. Shared by the scroll-copy tests, the
//! partial-repaint property and the `damage` fuzz checker (`#[path]`).

#![allow(dead_code, reason = "each includer uses a subset")]

use diegetic::{Damage, PixelRect};

/// Which rects a host copies from the canvas after the move.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Upload {
    /// `Damage::rects` (what a host under `ScrollCopy::Host` uploads).
    Rects,
    /// `Damage::repainted` (a host making the move under `ScrollCopy::Canvas`).
    Repainted,
}

/// Premultiplied RGBA8 texels, stride `width * 4`, like the canvas.
#[derive(Debug, Default)]
pub struct HostTexture {
    pub pixels: Vec<u8>,
}

impl HostTexture {
    /// A texture holding `pixels` (the frame uploaded so far).
    pub fn from_pixels(pixels: &[u8]) -> Self {
        Self {
            pixels: pixels.to_vec(),
        }
    }

    /// Brings the texture up to `damage`: a canvas of another size starts
    /// from transparent (a resize repaints everything), then the move, then
    /// the `upload` rects. Returns whether a move was made and the texels
    /// copied from the canvas.
    pub fn apply(&mut self, damage: &Damage<'_>, upload: Upload) -> (bool, u64) {
        let canvas = damage.canvas();
        let (w, h) = (canvas.width(), canvas.height());
        let stride = canvas.stride();
        if self.pixels.len() != canvas.pixels().len() {
            self.pixels = vec![0; canvas.pixels().len()];
        }
        let moved = damage.moved();
        if let Some(m) = moved {
            let (src, dst) = (m.src(), m.dst);
            assert!(
                src.x + src.width <= w && src.y + src.height <= h,
                "move source {src:?} outside {w}x{h}"
            );
            let row = dst.width as usize * 4;
            let rows: Vec<u8> = (0..src.height as usize)
                .flat_map(|y| {
                    let at = (src.y as usize + y) * stride + src.x as usize * 4;
                    self.pixels[at..at + row].to_vec()
                })
                .collect();
            for (y, r) in rows.chunks_exact(row.max(1)).enumerate() {
                let at = (dst.y as usize + y) * stride + dst.x as usize * 4;
                self.pixels[at..at + row].copy_from_slice(r);
            }
        }
        let rects: &[PixelRect] = match upload {
            Upload::Rects => damage.rects(),
            Upload::Repainted => damage.repainted(),
        };
        let mut copied = 0;
        for r in rects {
            assert!(
                r.x + r.width <= w && r.y + r.height <= h,
                "rect {r:?} outside {w}x{h}"
            );
            copied += r.area();
            for y in r.y as usize..(r.y + r.height) as usize {
                let at = y * stride + r.x as usize * 4;
                let len = r.width as usize * 4;
                self.pixels[at..at + len].copy_from_slice(&canvas.pixels()[at..at + len]);
            }
        }
        (moved.is_some(), copied)
    }
}
