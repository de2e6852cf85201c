//! The row kernel of the CPU reference: the per-pixel math of
//! `crt_math.wgsl` (`warp`, `crt_shade`) and `crt_fullscreen.wgsl`
//! (`sample_canvas`), eight output pixels at a time.
//!
//! The work is split by what it depends on: the frame (`Kernel`, once), the
//! output column (`Columns`, once a frame), the output row (`Row`, once a
//! row) and the pixel (the chunk loops). Every value that reaches the output
//! is computed with the same `f32` operations in the same order as the
//! shader and as the scalar reference this replaced (a frozen copy of which
//! the tests compare against byte for byte); only values that depend on
//! fewer coordinates are taken out of the loop, which does not change them.
//! Each stage is a plain loop over `[f32; LANES]` arrays so the compiler
//! turns it into SIMD code without `unsafe` or intrinsics. `f32::floor`
//! would be a libm call on the baseline x86-64 target (no SSE4.1 `roundps`),
//! which keeps a loop scalar; [`floor`] computes the same value from a
//! truncating conversion instead.

use super::cpu::CanvasRef;
use super::frame::CrtFrame;
use super::noise::{SALT_GRAIN, pcg};
use super::shader::CrtUniforms;
use super::warp::edge_distance;

/// Output pixels shaded together: two SSE registers of `f32`.
pub(super) const LANES: usize = 8;
type Lanes = [f32; LANES];

/// `b / 255` for every byte `b`: the same correctly rounded quotients as
/// dividing each time (no multiplication by a constant gives all 256 of
/// them), looked up instead.
const UNORM: [f32; 256] = {
    let mut t = [0.0; 256];
    let mut i = 0;
    while i < 256 {
        t[i] = i as f32 / 255.0;
        i += 1;
    }
    t
};

/// `x.floor()`, bit for bit (checked for every `f32`, signed zeros and NaN
/// included): truncation through `i32` is exact below 2²³, where it is
/// corrected by one for negative non-integers; from 2²³ on every `f32` is an
/// integer already (and NaN / infinities stay as they are). The sign is
/// copied so `-0.0` stays `-0.0`.
#[expect(
    clippy::cast_possible_truncation,
    reason = "only used where |x| < 2^23, where the conversion to i32 is exact truncation"
)]
#[inline(always)]
fn floor(x: f32) -> f32 {
    let t = (x as i32) as f32;
    let t = if t > x { t - 1.0 } else { t };
    if x.abs() < 8_388_608.0 {
        t.copysign(x)
    } else {
        x
    }
}

/// `x.clamp(lo, hi)` (NaN stays NaN) without its `lo <= hi` assertion,
/// which every caller here guarantees.
#[inline(always)]
fn clamp(x: f32, lo: f32, hi: f32) -> f32 {
    let x = if x < lo { lo } else { x };
    if x > hi { hi } else { x }
}

/// `a + (b - a) * t`, as `lerp` in the shader.
#[inline(always)]
fn lerp(a: f32, b: f32, t: f32) -> f32 {
    a + (b - a) * t
}

/// Float colour `0..1` to a byte, round to nearest (what `Rgba8Unorm`
/// stores). Through `i32`: the clamped value lies in `0.5..=255.5` (NaN
/// converts to 0 either way), so this is the same byte as `as u8`.
#[expect(
    clippy::cast_possible_truncation,
    clippy::cast_sign_loss,
    reason = "clamped to 0..=1 first (NaN saturates to 0), so this rounds into 0..=255"
)]
#[inline(always)]
fn quantise(c: f32) -> u8 {
    (clamp(c, 0.0, 1.0) * 255.0 + 0.5) as i32 as u8
}

/// Texel index along an axis of `side` texels, clamped to the edge.
#[expect(
    clippy::cast_sign_loss,
    reason = "negative values are mapped to 0 before the conversion"
)]
#[inline(always)]
fn clamp_index(i: i32, last: u32) -> u32 {
    if i < 0 { 0 } else { (i as u32).min(last) }
}

/// Everything of the frame the pixels read, once a render.
pub(super) struct Kernel<'a> {
    frame: &'a CrtFrame,
    canvas: CanvasRef<'a>,
    u: CrtUniforms,
    /// `pcg(noise_frame ^ pcg(seed ^ SALT_GRAIN))`: the inner part of the
    /// grain hash `hash3(x, y, noise_frame ^ grain_key)`, the same for every pixel.
    grain_frame: u32,
    /// Per output column, padded to whole chunks: `qx = dx * 2 - 1` of the
    /// pixel centre's displayed U, and `qx * qx`.
    qx: Vec<Lanes>,
    qx2: Vec<Lanes>,
}

impl<'a> Kernel<'a> {
    pub(super) fn new(
        frame: &'a CrtFrame,
        canvas: CanvasRef<'a>,
        out_width: u32,
        out_height: u32,
    ) -> Self {
        let u = CrtUniforms::new(frame, out_width, out_height);
        let chunks = (out_width as usize).div_ceil(LANES);
        let mut qx = vec![[0.0; LANES]; chunks];
        let mut qx2 = vec![[0.0; LANES]; chunks];
        for (c, (q, q2)) in (0u32..).zip(qx.iter_mut().zip(qx2.iter_mut())) {
            for (l, (q, q2)) in (0u32..).zip(q.iter_mut().zip(q2.iter_mut())) {
                // The columns past the output's right edge (padding) are
                // shaded and thrown away; any finite value does.
                let x = c.wrapping_mul(LANES as u32).wrapping_add(l);
                let dx = (x as f32 + 0.5) * u.output[0];
                *q = dx * 2.0 - 1.0;
                *q2 = *q * *q;
            }
        }
        let grain_key = pcg(frame.seed ^ SALT_GRAIN);
        Self {
            frame,
            canvas,
            u,
            grain_frame: pcg(frame.noise_frame ^ grain_key),
            qx,
            qx2,
        }
    }

    /// Shades whole output rows into `rows`, the first being output row `first`.
    pub(super) fn rows(&self, rows: &mut [u8], out_width: u32, first: u32) {
        for (y, row) in (first..).zip(rows.chunks_exact_mut(out_width as usize * 4)) {
            self.row(row, y);
        }
    }

    /// Shades output row `y` into `row` (`out_width * 4` bytes).
    #[expect(
        clippy::cast_possible_truncation,
        reason = "a chunk index times LANES is an output column, which fits u32"
    )]
    fn row(&self, row: &mut [u8], y: u32) {
        let u = &self.u;
        let dy = (y as f32 + 0.5) * u.output[1];
        let qy = dy * 2.0 - 1.0;
        let qy2 = qy * qy;
        let shift = self.frame.band_shift(dy);
        // Interference: a bright bar (profile (4t(1-t))^16) rolling down the screen.
        let mut t = dy - u.noise[2];
        t -= t.floor();
        let mut bar = 4.0 * t * (1.0 - t);
        bar *= bar;
        bar *= bar;
        bar *= bar;
        bar *= bar;
        let line = Row {
            qy,
            qy2,
            shift,
            // `interference * bar * (0.5 + 0.5 * n)` multiplies left to
            // right: the first product is the row's.
            glow: u.noise[1] * bar,
            grain_row: pcg(y ^ self.grain_frame),
        };
        let mut bytes = [0u8; LANES * 4];
        for (c, (px, (qx, qx2))) in row
            .chunks_mut(LANES * 4)
            .zip(self.qx.iter().zip(&self.qx2))
            .enumerate()
        {
            self.chunk(&line, qx, qx2, (c * LANES) as u32, &mut bytes);
            px.copy_from_slice(&bytes[..px.len()]);
        }
    }

    /// Shades the `LANES` pixels of row `line` from column `x0` into `out`.
    #[expect(
        clippy::cast_possible_truncation,
        reason = "float → i32 saturates; the texel coordinates of on-picture pixels lie within -1..=side"
    )]
    #[inline(always)]
    fn chunk(&self, line: &Row, qx: &Lanes, qx2: &Lanes, x0: u32, out: &mut [u8; LANES * 4]) {
        let u = &self.u;
        let k = u.warp[0];

        // The warp (`CrtFrame::warp_parts_shifted`).
        let mut cx = [0.0; LANES];
        let mut cy = [0.0; LANES];
        let mut dxs = [0.0; LANES];
        let mut inside = [false; LANES];
        for l in 0..LANES {
            let s = 1.0 + k * (qx2[l] + line.qy2);
            cx[l] = qx[l] * s * 0.5 + 0.5;
            cy[l] = line.qy * s * 0.5 + 0.5;
            dxs[l] = cx[l] + line.shift;
            inside[l] =
                (edge_distance(cx[l], cy[l]) > 0.0) & (edge_distance(dxs[l], cy[l]) > 0.0);
        }
        if !inside.iter().any(|&i| i) {
            // All on the tube's black border.
            for p in out.chunks_exact_mut(4) {
                p.copy_from_slice(&[0, 0, 0, 255]);
            }
            return;
        }

        // The sampled point: snapped to the block centre when pixelating.
        let mut sx = dxs;
        let mut sy = cy;
        let [cw, ch, icw, ich] = u.canvas;
        let block = u.warp[1];
        if block > 0.0 {
            let inv_block = u.warp[2];
            for l in 0..LANES {
                let t = (floor(dxs[l] * cw * inv_block) + 0.5) * block;
                sx[l] = clamp(t, 0.5, cw - 0.5) * icw;
                let t = (floor(cy[l] * ch * inv_block) + 0.5) * block;
                sy[l] = clamp(t, 0.5, ch - 0.5) * ich;
            }
        }

        // Bilinear filter on texel centres, clamp to edge (`sample_canvas`).
        let (w, h) = (self.canvas.width(), self.canvas.height());
        let (wf, hf) = (w as f32, h as f32);
        let mut tx = [0.0; LANES];
        let mut ty = [0.0; LANES];
        let mut ix = [[0u32; LANES]; 2];
        let mut iy = [[0u32; LANES]; 2];
        for l in 0..LANES {
            let px = sx[l] * wf - 0.5;
            let py = sy[l] * hf - 0.5;
            let fx = floor(px);
            let fy = floor(py);
            tx[l] = px - fx;
            ty[l] = py - fy;
            let x0 = fx as i32;
            let y0 = fy as i32;
            ix[0][l] = clamp_index(x0, w - 1);
            ix[1][l] = clamp_index(x0.wrapping_add(1), w - 1);
            iy[0][l] = clamp_index(y0, h - 1);
            iy[1][l] = clamp_index(y0.wrapping_add(1), h - 1);
        }
        let pixels = self.canvas.pixels();
        let mut col = [[0.0f32; LANES]; 3];
        for l in 0..LANES {
            let texel = |x: u32, y: u32| -> [f32; 3] {
                let i = (y as usize * w as usize + x as usize) * 4;
                match pixels.get(i..i + 3) {
                    Some(p) => [
                        UNORM[usize::from(p[0])],
                        UNORM[usize::from(p[1])],
                        UNORM[usize::from(p[2])],
                    ],
                    None => [0.0; 3],
                }
            };
            let c00 = texel(ix[0][l], iy[0][l]);
            let c10 = texel(ix[1][l], iy[0][l]);
            let c01 = texel(ix[0][l], iy[1][l]);
            let c11 = texel(ix[1][l], iy[1][l]);
            for c in 0..3 {
                let top = lerp(c00[c], c10[c], tx[l]);
                let bottom = lerp(c01[c], c11[c], tx[l]);
                col[c][l] = lerp(top, bottom, ty[l]);
            }
        }

        // Shading (`crt_shade`).
        let sharp = u.output[2];
        let vignette = u.output[3];
        let [count, intensity, phase, vertical] = u.stripes;
        let along = if vertical > 0.5 { &cx } else { &cy };
        let [amount, _, _, _] = u.noise;
        let mut fade = [0.0; LANES];
        let mut stripe = [0.0; LANES];
        let mut n = [0.0; LANES];
        for l in 0..LANES {
            let mask = clamp(edge_distance(cx[l], cy[l]) * sharp, 0.0, 1.0)
                * clamp(edge_distance(dxs[l], cy[l]) * sharp, 0.0, 1.0);
            // Stripes: a parabolic profile, dark at stripe boundaries.
            let mut f = along[l] * count + phase;
            f -= floor(f);
            stripe[l] = 1.0 - intensity * (1.0 - 4.0 * f * (1.0 - f));
            let e = 16.0 * cx[l] * (1.0 - cx[l]) * cy[l] * (1.0 - cy[l]);
            let vig = 1.0 - vignette * (1.0 - e);
            fade[l] = vig * mask;
        }
        // Grain: `hash3(x, y, noise_frame ^ grain_key)`, of which only the
        // outer `pcg` depends on the column.
        for (l, n) in (0u32..).zip(n.iter_mut()) {
            *n = unit(pcg_lane((x0 + l) ^ line.grain_row));
        }
        for c in &mut col {
            for l in 0..LANES {
                let glow = line.glow * (0.5 + 0.5 * n[l]);
                let mut v = c[l] * stripe[l];
                v += (n[l] - v) * amount;
                v += glow;
                c[l] = if inside[l] { v * fade[l] } else { 0.0 };
            }
        }
        for (l, p) in out.chunks_exact_mut(4).enumerate() {
            p[0] = quantise(col[0][l]);
            p[1] = quantise(col[1][l]);
            p[2] = quantise(col[2][l]);
            p[3] = 255;
        }
    }
}

/// What the pixels of one output row share.
struct Row {
    /// `qy = dy * 2 - 1` of the row's displayed V, and `qy * qy`.
    qy: f32,
    qy2: f32,
    /// The displacement band's sideways shift at the row.
    shift: f32,
    /// `interference * bar`: the row's part of the glow.
    glow: f32,
    /// `pcg(y ^ grain_frame)`: the grain hash up to its last round.
    grain_row: u32,
}

/// `noise::unit_f32`.
#[inline(always)]
fn unit(h: u32) -> f32 {
    (h >> 8) as f32 * (1.0 / 16_777_216.0)
}

/// `noise::pcg`, the same value.
#[inline(always)]
fn pcg_lane(v: u32) -> u32 {
    pcg(v)
}
