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
/// [`LANES`] as a column count.
const LANES_U32: u32 = 8;
type Lanes = [f32; LANES];

/// 2²³: from here on every `f32` is an integer.
const TWO23: f32 = 8_388_608.0;

/// `x.floor()`, bit for bit (checked for every `f32`, signed zeros and NaN
/// included), without a float → int conversion (Rust's saturating `as`
/// does not vectorise on SSE2): below 2²³ adding and taking away 2²³ rounds
/// to an integer, corrected by one where that rounded up; from 2²³ on every
/// `f32` is an integer already (and NaN / infinities stay as they are). The
/// sign is copied so `-0.0` and `-0.3` keep it.
#[inline(always)]
fn floor(x: f32) -> f32 {
    let m = TWO23.copysign(x);
    let r = (x + m) - m;
    let r = if r > x { r - 1.0 } else { r };
    if x.abs() < TWO23 { r.copysign(x) } else { x }
}

/// 1.5 · 2²³: adding it to an `f32` within ±2²² rounds that to an integer
/// (the sum lies in 2²³..2²⁴, where the spacing of `f32` is 1).
const ROUND_MAGIC: f32 = 12_582_912.0;

/// `x.floor()` for `|x| < 2²²` (where it equals it up to the sign of a zero
/// result, which nothing downstream can see), in four operations instead of
/// [`floor`]'s seven: for the values that reach the output, which all lie in
/// that range; other lanes get an arbitrary value (NaN stays NaN) and are
/// dropped.
#[inline(always)]
fn floor_near(x: f32) -> f32 {
    let r = (x + ROUND_MAGIC) - ROUND_MAGIC;
    if r > x { r - 1.0 } else { r }
}

/// [`floor_near`] on a canvas whose sides are at most 2²¹ texels (`SMALL`),
/// where every texel coordinate of a pixel on the picture (in `-1..=side+1`)
/// is within its range; [`floor`] on any other.
#[inline(always)]
fn floor_in<const SMALL: bool>(x: f32) -> f32 {
    if SMALL { floor_near(x) } else { floor(x) }
}

/// An integer-valued `f` in `0..2²³` as that integer, from its bits: adding
/// 2²³ puts the integer in the low mantissa bits.
#[inline(always)]
fn small_int(f: f32) -> u32 {
    (f + TWO23).to_bits() - 0x4b00_0000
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
/// stores): `(c.clamp(0.0, 1.0) * 255.0 + 0.5) as u8`, the same byte for
/// every `f32` (checked exhaustively; NaN gives 0 as `as` does), written with
/// selects, [`floor`] and [`small_int`] so a loop of it vectorises.
#[expect(
    clippy::cast_possible_truncation,
    reason = "the value is an integer in 0..=255 by then"
)]
#[inline(always)]
fn quantise(c: f32) -> u8 {
    // `!(c >= 0)` also catches NaN.
    let c = if c >= 0.0 { c } else { 0.0 };
    let c = if c > 1.0 { 1.0 } else { c };
    small_int(floor_near(c * 255.0 + 0.5)) as u8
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
    /// Both canvas sides are at most 2²¹ texels, so texel coordinates are
    /// floored with [`floor_near`] and indices convert with [`small_int`].
    small_canvas: bool,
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
                let x = c.wrapping_mul(LANES_U32).wrapping_add(l);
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
            small_canvas: canvas.width() <= 1 << 21 && canvas.height() <= 1 << 21,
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
        let full = row.len() / (LANES * 4);
        let mut chunks = row.chunks_exact_mut(LANES * 4);
        let mut columns = self.qx.iter().zip(&self.qx2);
        for (c, (px, (qx, qx2))) in chunks.by_ref().zip(columns.by_ref()).enumerate() {
            // Fixed-size: written in place, no call to memcpy.
            if let Ok(px) = <&mut [u8; LANES * 4]>::try_from(px) {
                if self.small_canvas {
                    self.chunk::<true>(&line, qx, qx2, (c * LANES) as u32, px);
                } else {
                    self.chunk::<false>(&line, qx, qx2, (c * LANES) as u32, px);
                }
            }
        }
        // The last, partial chunk: shaded whole (the column tables are
        // padded), the pixels past the edge dropped.
        let rest = chunks.into_remainder();
        if let Some((qx, qx2)) = columns.next() {
            let mut bytes = [0u8; LANES * 4];
            let x0 = (full * LANES) as u32;
            if self.small_canvas {
                self.chunk::<true>(&line, qx, qx2, x0, &mut bytes);
            } else {
                self.chunk::<false>(&line, qx, qx2, x0, &mut bytes);
            }
            rest.copy_from_slice(&bytes[..rest.len()]);
        }
    }

    /// The integer-valued `f` clamped to `0..=last` as an index (NaN → 0).
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "clamped to 0..=last, an index of the canvas, first"
    )]
    #[inline(always)]
    fn index<const SMALL: bool>(f: f32, last: f32) -> u32 {
        let f = if f >= 0.0 { f } else { 0.0 };
        let f = if f > last { last } else { f };
        if SMALL { small_int(f) } else { f as u32 }
    }

    /// Shades the `LANES` pixels of row `line` from column `x0` into `out`.
    #[inline(always)]
    fn chunk<const SMALL: bool>(
        &self,
        line: &Row,
        qx: &Lanes,
        qx2: &Lanes,
        x0: u32,
        out: &mut [u8; LANES * 4],
    ) {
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
                (edge_distance(cx[l], cy[l]) >= 0.0) & (edge_distance(dxs[l], cy[l]) >= 0.0);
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
                let t = (floor_in::<SMALL>(dxs[l] * cw * inv_block) + 0.5) * block;
                sx[l] = clamp(t, 0.5, cw - 0.5) * icw;
                let t = (floor_in::<SMALL>(cy[l] * ch * inv_block) + 0.5) * block;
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
        let (lastx, lasty) = ((w - 1) as f32, (h - 1) as f32);
        for l in 0..LANES {
            let px = sx[l] * wf - 0.5;
            let py = sy[l] * hf - 0.5;
            let fx = floor_in::<SMALL>(px);
            let fy = floor_in::<SMALL>(py);
            tx[l] = px - fx;
            ty[l] = py - fy;
            // Clamp to edge in float: the same texels as clamping `fx as
            // i32` and `fx as i32 + 1` wherever the pixel is on the picture
            // (there `fx` lies within -1..=side); off it, any texel does, the
            // colour is dropped. NaN clamps to 0.
            ix[0][l] = Self::index::<SMALL>(fx, lastx);
            ix[1][l] = Self::index::<SMALL>(fx + 1.0, lastx);
            iy[0][l] = Self::index::<SMALL>(fy, lasty);
            iy[1][l] = Self::index::<SMALL>(fy + 1.0, lasty);
        }
        // The gather is scalar (no gather instructions on the baseline
        // target); the filter after it is not.
        let pixels = self.canvas.pixels();
        let mut col = [[0.0f32; LANES]; 3];
        if tx.iter().chain(&ty).all(|&t| t == 0.0) {
            // Every lane samples a texel centre (block snapping with an odd
            // block on a power-of-two canvas does): `lerp(a, b, 0)` is `a`
            // exactly, so one texel gives the filtered colour.
            let mut words = [0u32; LANES];
            for (l, word) in words.iter_mut().enumerate() {
                *word = texel(pixels, iy[0][l] as usize * w as usize + ix[0][l] as usize);
            }
            unorm_channels(&words, &mut col);
        } else {
            self.filter(pixels, &ix, &iy, &tx, &ty, &mut col);
        }
        self.shade(line, x0, &cx, &cy, &dxs, &inside, &mut col, out);
    }

    /// The bilinear filter of `sample_canvas` from the corner texel indices
    /// and the fractions, into `col` (channel × lane).
    #[inline(always)]
    fn filter(
        &self,
        pixels: &[u8],
        ix: &[[u32; LANES]; 2],
        iy: &[[u32; LANES]; 2],
        tx: &Lanes,
        ty: &Lanes,
        col: &mut [[f32; LANES]; 3],
    ) {
        let w = self.canvas.width();
        // Corner texels (00, 10, 01, 11) × channel × lane.
        let mut texels = [[[0.0f32; LANES]; 3]; 4];
        for (corner, (cx, cy)) in [(0, 0), (1, 0), (0, 1), (1, 1)].into_iter().enumerate() {
            let mut words = [0u32; LANES];
            for (l, word) in words.iter_mut().enumerate() {
                *word = texel(pixels, iy[cy][l] as usize * w as usize + ix[cx][l] as usize);
            }
            unorm_channels(&words, &mut texels[corner]);
        }
        for c in 0..3 {
            for l in 0..LANES {
                let top = lerp(texels[0][c][l], texels[1][c][l], tx[l]);
                let bottom = lerp(texels[2][c][l], texels[3][c][l], tx[l]);
                col[c][l] = lerp(top, bottom, ty[l]);
            }
        }
    }

    /// Shading (`crt_shade`) of the filtered colours `col` of the `LANES`
    /// pixels from column `x0`, stored into `out`.
    #[expect(
        clippy::too_many_arguments,
        reason = "the per-lane arrays of one chunk, split out of `chunk` only to share it between its two fetch paths"
    )]
    #[inline(always)]
    fn shade(
        &self,
        line: &Row,
        x0: u32,
        cx: &Lanes,
        cy: &Lanes,
        dxs: &Lanes,
        inside: &[bool; LANES],
        col: &mut [[f32; LANES]; 3],
        out: &mut [u8; LANES * 4],
    ) {
        let u = &self.u;

        // Shading (`crt_shade`).
        let sharp = u.output[2];
        let vignette = u.output[3];
        let [count, intensity, phase, vertical] = u.stripes;
        let along = if vertical > 0.5 { cx } else { cy };
        let [amount, _, _, _] = u.noise;
        let mut fade = [0.0; LANES];
        let mut stripe = [0.0; LANES];
        let mut n = [0.0; LANES];
        for l in 0..LANES {
            let mask = clamp(edge_distance(cx[l], cy[l]) * sharp, 0.0, 1.0)
                * clamp(edge_distance(dxs[l], cy[l]) * sharp, 0.0, 1.0);
            // Stripes: a parabolic profile, dark at stripe boundaries.
            let mut f = along[l] * count + phase;
            // Within ±2²² wherever the pixel is on the picture (`along` is
            // in 0..1 there, `count` at most 100,000).
            f -= floor_near(f);
            stripe[l] = 1.0 - intensity * (1.0 - 4.0 * f * (1.0 - f));
            let e = 16.0 * cx[l] * (1.0 - cx[l]) * cy[l] * (1.0 - cy[l]);
            let vig = 1.0 - vignette * (1.0 - e);
            // Off the picture the colour is black: a zero fade makes the
            // result ±0 or NaN (from whatever the lane computed), and
            // `quantise` turns each into 0. A select on a `bool` array
            // here kept the loop below scalar.
            fade[l] = if inside[l] { vig * mask } else { 0.0 };
        }
        // Grain: `hash3(x, y, noise_frame ^ grain_key)`, of which only the
        // outer `pcg` depends on the column.
        for (l, n) in (0u32..).zip(n.iter_mut()) {
            *n = unit(pcg_lane(x0.wrapping_add(l) ^ line.grain_row));
        }
        for c in col.iter_mut() {
            for l in 0..LANES {
                let glow = line.glow * (0.5 + 0.5 * n[l]);
                let mut v = c[l] * stripe[l];
                v += (n[l] - v) * amount;
                v += glow;
                c[l] = v * fade[l];
            }
        }
        // Whole pixels as words, then stored as bytes (little-endian RGBA):
        // one vector store instead of 32 byte stores.
        let mut words = [0u32; LANES];
        for (l, word) in words.iter_mut().enumerate() {
            *word = u32::from(quantise(col[0][l]))
                | u32::from(quantise(col[1][l])) << 8
                | u32::from(quantise(col[2][l])) << 16
                | 0xff00_0000;
        }
        for (p, word) in out.chunks_exact_mut(4).zip(words) {
            p.copy_from_slice(&word.to_le_bytes());
        }
    }
}

/// Texel `i` of `pixels` as a little-endian word (RGBA from the low byte);
/// 0 past the end, which clamped indices never reach.
#[inline(always)]
fn texel(pixels: &[u8], i: usize) -> u32 {
    pixels
        .get(i * 4..i * 4 + 4)
        .and_then(|p| <[u8; 4]>::try_from(p).ok())
        .map_or(0, u32::from_le_bytes)
}

/// The red, green and blue bytes of each lane's texel word as `b / 255`,
/// divided in a vector: the correctly rounded quotient, as in the shader's
/// unorm read (no multiplication by a constant gives all 256 of them).
#[expect(
    clippy::cast_possible_wrap,
    reason = "a byte, 0..=255, as i32 is the same value"
)]
#[inline(always)]
fn unorm_channels(words: &[u32; LANES], col: &mut [[f32; LANES]; 3]) {
    for (c, col) in (0u32..).zip(col.iter_mut()) {
        for (v, w) in col.iter_mut().zip(words) {
            *v = ((w >> (8 * c)) & 0xff) as i32 as f32 / 255.0;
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
#[expect(
    clippy::cast_possible_wrap,
    reason = "`h >> 8` is below 2²⁴, the same value as i32"
)]
fn unit(h: u32) -> f32 {
    // Through i32: SSE2 converts signed integers in one instruction.
    ((h >> 8) as i32) as f32 * (1.0 / 16_777_216.0)
}

/// `noise::pcg`, the same value, written so a loop of it can vectorise: the
/// shift by a data-dependent 4..=19 bits (which SSE2 has no instruction for)
/// is a shift by 4 and four conditional shifts by 1, 2, 4 and 8 bits. On the
/// SSE2 baseline LLVM still keeps the loop scalar, for its two 32-bit lane
/// multiplications (SSE2 has none; spelling them from 16-bit halves is folded
/// back into the scalar multiply); from SSE4.1 on it vectorises.
#[inline(always)]
fn pcg_lane(v: u32) -> u32 {
    let state = v.wrapping_mul(747_796_405).wrapping_add(2_891_336_453);
    let top = state >> 28;
    let mut x = state >> 4;
    x = if top & 1 != 0 { x >> 1 } else { x };
    x = if top & 2 != 0 { x >> 2 } else { x };
    x = if top & 4 != 0 { x >> 4 } else { x };
    x = if top & 8 != 0 { x >> 8 } else { x };
    let word = (x ^ state).wrapping_mul(277_803_737);
    (word >> 22) ^ word
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `f32`s around `x`: `x` and up to `n` neighbours on each side.
    fn around(x: f32, n: u32) -> impl Iterator<Item = f32> {
        let mut down = x;
        let mut up = x;
        std::iter::once(x).chain((0..n).flat_map(move |_| {
            down = down.next_down();
            up = up.next_up();
            [down, up]
        }))
    }

    #[test]
    fn floor_near_is_floor_within_its_range() {
        let limit = 4_194_304.0; // 2²²
        let strided = (0..u32::MAX).step_by(9973).map(f32::from_bits);
        let quarters = (-8000..8000).map(|i| i as f32 * 0.25);
        let integers = (-70_000..70_000)
            .step_by(7)
            .flat_map(|i| around(i as f32, 3));
        let edges = [limit, -limit, 0.0, -0.0, 0.5, -0.5]
            .into_iter()
            .flat_map(|x| around(x, 64));
        let mut checked = 0;
        for x in strided.chain(quarters).chain(integers).chain(edges) {
            if x.abs() < limit {
                // `==`: a zero's sign may differ, nothing downstream sees it.
                assert!(
                    floor_near(x) == x.floor(),
                    "floor_near({x:e}) = {:e}",
                    floor_near(x)
                );
                checked += 1;
            }
        }
        assert!(checked > 300_000, "{checked}");
    }

    #[test]
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "the reference is the saturating `as` the store rounds like"
    )]
    fn quantise_rounds_as_the_texture_store_does() {
        let reference = |c: f32| (c.clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
        // Where `c * 255 + 0.5` crosses an integer, densely.
        let steps = (0..=256).flat_map(|k| around((k as f32 - 0.5) / 255.0, 4000));
        let strided = (0..u32::MAX).step_by(9973).map(f32::from_bits);
        let specials = [
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::MAX,
            f32::MIN,
        ]
        .into_iter()
        .chain(around(0.0, 64))
        .chain(around(1.0, 64));
        for c in steps.chain(strided).chain(specials) {
            let expected = if c.is_nan() { 0 } else { reference(c) };
            assert_eq!(quantise(c), expected, "quantise({c:e})");
        }
    }

    #[test]
    fn pcg_lane_is_pcg() {
        for v in (0..u32::MAX).step_by(65_521).chain([u32::MAX]) {
            assert_eq!(pcg_lane(v), pcg(v), "{v}");
        }
    }

    #[test]
    fn unit_is_noise_unit() {
        for h in (0..u32::MAX).step_by(65_521).chain([u32::MAX]) {
            assert_eq!(
                unit(h).to_bits(),
                super::super::noise::unit_f32(h).to_bits(),
                "{h}"
            );
        }
    }
}
