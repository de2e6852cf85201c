//! Mip levels of a canvas, regenerated only where it changed: the CPU
//! reference for hosts that sample the UI texture from a distance (a panel
//! seen at a grazing angle or across a room shimmers without them).
//!
//! Level `l` is `max(1, width >> l) × max(1, height >> l)` texels; its texel
//! `(x, y)` is the average of the 2 × 2 texels `(2x + i, 2y + j)` of level
//! `l − 1` (coordinates clamped to that level, so an odd last column or row
//! is left out, as in most GPU mip generators). Levels are built one from the
//! next, each stored as bytes, as a GPU pass writing an 8-bit level and
//! reading it for the next does.
//!
//! # Colour
//!
//! Texels are premultiplied RGBA8 with sRGB-encoded colour channels (the
//! canvas format, see [`upload`](super::upload)). The average is taken the
//! way the sampler of an `Rgba8UnormSrgb` texture (the format [`upload`]
//! recommends) filters between texels: each colour channel decoded to linear
//! light, alpha as stored, the four averaged, colour encoded back. So
//! minified text blends like magnified text does, and a level agrees with
//! trilinear filtering of the level above it; premultiplied values are
//! averaged as they are (no division by alpha), so transparent texels add
//! no colour.
//!
//! # Partial regeneration
//!
//! [`mip_rect`] maps a damage rect of the canvas to the texels of a level
//! whose 2 × 2 sources (level by level) include any damaged texel;
//! [`MipChain::update`] regenerates exactly those, which gives the same bytes
//! as regenerating every level from scratch.
//!
//! [`upload`]: super::upload

use super::canvas::Canvas;
use super::damage::PixelRect;
use super::upload::linear_to_srgb;

/// Levels of a full chain for a `width × height` texture, level 0 included:
/// `1 + floor(log2(max(width, height)))`; 0 when either side is 0.
pub fn mip_level_count(width: u32, height: u32) -> u32 {
    if width == 0 || height == 0 {
        0
    } else {
        32 - width.max(height).leading_zeros()
    }
}

/// The size of `level` of a `width × height` texture, texels:
/// `max(1, width >> level) × max(1, height >> level)` (levels past the last
/// stay 1 × 1).
pub fn mip_size(width: u32, height: u32, level: u32) -> (u32, u32) {
    let shift = |v: u32| v.checked_shr(level).unwrap_or(0).max(1);
    (shift(width), shift(height))
}

/// The texels of `level` that read, through the 2 × 2 averages of every
/// level between, any texel of `rect` (level-0 texels of a `width × height`
/// texture). Empty when `rect` is empty or outside the texture.
pub fn mip_rect(rect: PixelRect, level: u32, width: u32, height: u32) -> PixelRect {
    let mut r = rect.intersect(&PixelRect::new(0, 0, width, height));
    for l in 1..=level {
        if r.is_empty() {
            break;
        }
        let (w, h) = mip_size(width, height, l);
        let x0 = r.x / 2;
        let y0 = r.y / 2;
        let x1 = r.right().div_ceil(2).min(w);
        let y1 = r.bottom().div_ceil(2).min(h);
        r = PixelRect::new(
            x0.min(x1),
            y0.min(y1),
            x1.saturating_sub(x0),
            y1.saturating_sub(y0),
        );
    }
    if r.is_empty() {
        PixelRect::new(0, 0, 0, 0)
    } else {
        r
    }
}

/// The mip levels 1 and below of a canvas (level 0 is the canvas itself),
/// kept in step with it by [`update`](Self::update).
#[derive(Clone, Debug)]
pub struct MipChain {
    width: u32,
    height: u32,
    /// `levels[i]` is level `i + 1`, premultiplied RGBA8, stride `w * 4`.
    levels: Vec<Vec<u8>>,
    /// sRGB byte → linear light.
    decode: Box<[f32; 256]>,
}

impl MipChain {
    /// Every level of `canvas`, built from scratch.
    pub fn new(canvas: &Canvas) -> Self {
        let mut decode = Box::new([0.0f32; 256]);
        for (c, d) in (0u8..=255).zip(decode.iter_mut()) {
            *d = super::upload::srgb_to_linear(c);
        }
        let mut chain = Self {
            width: 0,
            height: 0,
            levels: Vec::new(),
            decode,
        };
        chain.rebuild(canvas);
        chain
    }

    /// Brings the levels in step with `canvas` after the texels inside
    /// `damage` (canvas texels, as `Ui::render` returns them) changed.
    /// Returns the texels regenerated over all levels. A canvas of another
    /// size than last time rebuilds every level.
    pub fn update(&mut self, canvas: &Canvas, damage: &[PixelRect]) -> u64 {
        if (canvas.width(), canvas.height()) != (self.width, self.height) {
            return self.rebuild(canvas);
        }
        let mut texels = 0;
        for r in damage {
            for level in 1..self.level_count() {
                let dst = mip_rect(*r, level, self.width, self.height);
                if dst.is_empty() {
                    break;
                }
                texels += self.regenerate(canvas, level, dst);
            }
        }
        texels
    }

    /// Levels in the chain, level 0 (the canvas) included; 0 for an empty canvas.
    pub fn level_count(&self) -> u32 {
        mip_level_count(self.width, self.height)
    }

    /// The canvas size the chain was built for, texels.
    pub fn size(&self) -> (u32, u32) {
        (self.width, self.height)
    }

    /// The bytes of `level` (1 and below; premultiplied RGBA8, stride
    /// `mip_size(..).0 * 4`). `None` for level 0 (that is the canvas) and
    /// past the last level.
    pub fn level(&self, level: u32) -> Option<&[u8]> {
        let i = usize::try_from(level.checked_sub(1)?).ok()?;
        self.levels.get(i).map(Vec::as_slice)
    }

    fn rebuild(&mut self, canvas: &Canvas) -> u64 {
        self.width = canvas.width();
        self.height = canvas.height();
        let count = self.level_count();
        self.levels
            .resize_with(count.saturating_sub(1) as usize, Vec::new);
        let mut texels = 0;
        for level in 1..count {
            let (w, h) = mip_size(self.width, self.height, level);
            let bytes = w as usize * h as usize * 4;
            let i = level as usize - 1;
            self.levels[i].clear();
            self.levels[i].resize(bytes, 0);
            texels += self.regenerate(canvas, level, PixelRect::new(0, 0, w, h));
        }
        texels
    }

    /// Recomputes `rect` (texels of `level`, inside it) from level `level − 1`.
    fn regenerate(&mut self, canvas: &Canvas, level: u32, rect: PixelRect) -> u64 {
        let (sw, sh) = mip_size(self.width, self.height, level - 1);
        let (dw, _) = mip_size(self.width, self.height, level);
        let i = level as usize - 1;
        let (before, rest) = self.levels.split_at_mut(i);
        let src: &[u8] = if level == 1 {
            canvas.pixels()
        } else {
            &before[i - 1]
        };
        let src_stride = if level == 1 {
            canvas.stride()
        } else {
            sw as usize * 4
        };
        let dst = &mut rest[0];
        let decode = &self.decode;
        for y in rect.y..rect.bottom() {
            let rows = [(2 * y).min(sh - 1), (2 * y + 1).min(sh - 1)];
            for x in rect.x..rect.right() {
                let cols = [(2 * x).min(sw - 1), (2 * x + 1).min(sw - 1)];
                let mut lin = [0.0f32; 3];
                let mut alpha = 0u32;
                for row in rows {
                    for col in cols {
                        let at = row as usize * src_stride + col as usize * 4;
                        let px = &src[at..at + 4];
                        for (l, &c) in lin.iter_mut().zip(&px[..3]) {
                            *l += decode[usize::from(c)];
                        }
                        alpha += u32::from(px[3]);
                    }
                }
                let at = (y as usize * dw as usize + x as usize) * 4;
                let out = &mut dst[at..at + 4];
                for (o, l) in out.iter_mut().zip(lin) {
                    *o = linear_to_srgb(l * 0.25);
                }
                #[expect(
                    clippy::cast_possible_truncation,
                    reason = "the rounded mean of four bytes is a byte"
                )]
                let a = ((alpha + 2) / 4) as u8;
                out[3] = a;
            }
        }
        rect.area()
    }
}
