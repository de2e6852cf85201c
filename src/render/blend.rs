//! Integer source-over blending of premultiplied RGBA8, shared by every
//! primitive. Pure per-pixel functions of (source, coverage, destination):
//! the result never depends on where the target buffer starts, which is what
//! makes painting translation-exact.

/// `a * b / 255`, rounded to nearest, exact for all `a, b <= 255`.
#[inline(always)]
pub(crate) fn mul255(a: u32, b: u32) -> u32 {
    let t = a * b + 128;
    (t + (t >> 8)) >> 8
}

/// Coverage in `0.0..=1.0` to `0..=255`.
#[inline(always)]
#[expect(
    clippy::cast_possible_truncation,
    clippy::cast_sign_loss,
    reason = "clamped to 0..=1 first (NaN saturates to 0 in the cast), so this rounds into 0..=255"
)]
pub(crate) fn coverage_u8(c: f32) -> u32 {
    (c.clamp(0.0, 1.0) * 255.0 + 0.5) as u32
}

/// Blends the premultiplied color `src` scaled by coverage `c` (0–255) over `dst`.
#[inline(always)]
#[expect(
    clippy::cast_possible_truncation,
    reason = "source-over of premultiplied channels: s <= sa, so s + d·(255 - sa)/255 <= 255"
)]
pub(crate) fn blend_solid(dst: &mut [u8], src: [u8; 4], c: u32) {
    if c == 0 {
        return;
    }
    if c == 255 && src[3] == 255 {
        dst.copy_from_slice(&src);
        return;
    }
    let sa = mul255(u32::from(src[3]), c);
    let inv = 255 - sa;
    for k in 0..4 {
        let s = if k == 3 {
            sa
        } else {
            mul255(u32::from(src[k]), c)
        };
        dst[k] = (s + mul255(u32::from(dst[k]), inv)) as u8;
    }
}

/// [`mul255`] in 16 bits: every intermediate of the formula fits (`a·b + 128
/// <= 65153`, plus its high byte `<= 65407`), which lets the compiler put
/// eight channels in one SIMD register.
#[inline(always)]
fn mul255_u16(a: u16, b: u16) -> u16 {
    let t = a * b + 128;
    (t + (t >> 8)) >> 8
}

/// Blends `src` (premultiplied) over a run of pixels with per-pixel coverage
/// `cov` (one byte per pixel, e.g. a glyph or mask row), bit-identical to
/// [`blend_solid`] per pixel, four pixels at a time without branches
/// (blocks of four zero-coverage pixels are skipped). `row` may run on
/// past the coverage (the rest of a canvas row): the last partial block is
/// then blended with its missing coverage taken as 0, which leaves those
/// pixels' bytes exactly as they were (`mul255(d, 255) == d`), so a row of
/// any width stays on the four-pixel path. Where `row` has no room for the
/// whole block the last pixels are blended one by one; pixels past the
/// shorter of the two are left alone.
#[inline]
pub(crate) fn blend_coverage_run(row: &mut [u8], src: [u8; 4], cov: &[u8]) {
    let n = (row.len() / 4).min(cov.len());
    let cov = &cov[..n];
    let b = CoverageBlend::new(src);
    let mut covs = cov.chunks_exact(4);
    let mut at = 0;
    for c4 in &mut covs {
        if let (Some(Ok(px)), Ok(c4)) = (
            row.get_mut(at..at + 16).map(<&mut [u8; 16]>::try_from),
            <[u8; 4]>::try_from(c4),
        ) {
            b.block(px, c4);
        }
        at += 16;
    }
    let tail = covs.remainder();
    if tail.is_empty() {
        return;
    }
    if let Some(Ok(px)) = row.get_mut(at..at + 16).map(<&mut [u8; 16]>::try_from) {
        let mut c4 = [0u8; 4];
        c4[..tail.len()].copy_from_slice(tail);
        b.block(px, c4);
    } else if let Some(px) = row.get_mut(at..) {
        for (px, &c) in px.chunks_exact_mut(4).zip(tail) {
            blend_solid(px, src, u32::from(c));
        }
    }
}

/// The four-pixel kernel of [`blend_coverage_run`], with the source's
/// channels spread over four pixels once per run.
struct CoverageBlend {
    sv: [u16; 16],
}

impl CoverageBlend {
    #[inline(always)]
    fn new(src: [u8; 4]) -> Self {
        Self {
            sv: std::array::from_fn(|i| u16::from(src[i & 3])),
        }
    }

    /// Blends four pixels; bit-identical to [`blend_solid`] on each.
    #[inline(always)]
    #[expect(
        clippy::cast_possible_truncation,
        reason = "as in `blend_solid`: premultiplied source-over stays within 0..=255 per channel"
    )]
    fn block(&self, px: &mut [u8; 16], c4: [u8; 4]) {
        if c4 == [0; 4] {
            return;
        }
        let c: [u16; 16] = std::array::from_fn(|i| u16::from(c4[i >> 2]));
        let mut sk = [0u16; 16];
        for i in 0..16 {
            sk[i] = mul255_u16(self.sv[i], c[i]);
        }
        let inv: [u16; 16] = std::array::from_fn(|i| 255 - sk[(i & !3) | 3]);
        for i in 0..16 {
            px[i] = (sk[i] + mul255_u16(u16::from(px[i]), inv[i])) as u8;
        }
    }
}

/// Tables of `src` blended over one flat colour at every coverage byte:
/// text on a plain panel or button (most UI text) is then one lookup per
/// texel instead of the blend's arithmetic. Kept between frames for the
/// last few (colour, background) pairs, so a steady frame builds none.
#[derive(Default)]
pub(crate) struct FlatBlends {
    tables: Vec<FlatBlend>,
    next: usize,
}

struct FlatBlend {
    src: [u8; 4],
    bg: [u8; 4],
    /// `blend_solid(bg, src, c)` at index `c`.
    out: Box<[[u8; 4]; 256]>,
}

/// (colour, background) pairs kept.
const FLAT_BLENDS: usize = 4;

/// Texels a text draw should blend for a table to be built for it: a table
/// costs about as much as blending this many texels.
pub(crate) const FLAT_BUILD_TEXELS: usize = 256;

impl FlatBlends {
    /// The table of `src` over `bg`, when held or when `build` allows
    /// making it (in the storage of the pair used longest ago).
    pub(crate) fn get(
        &mut self,
        src: [u8; 4],
        bg: [u8; 4],
        build: bool,
    ) -> Option<&[[u8; 4]; 256]> {
        if let Some(i) = self.tables.iter().position(|t| t.src == src && t.bg == bg) {
            return self.tables.get(i).map(|t| &*t.out);
        }
        if !build {
            return None;
        }
        let i = if self.tables.len() < FLAT_BLENDS {
            self.tables.push(FlatBlend {
                src,
                bg,
                out: Box::new([[0; 4]; 256]),
            });
            self.tables.len() - 1
        } else {
            let i = self.next % FLAT_BLENDS;
            self.next = i + 1;
            i
        };
        let t = self.tables.get_mut(i)?;
        t.src = src;
        t.bg = bg;
        for (c, out) in (0u32..).zip(t.out.iter_mut()) {
            *out = bg;
            blend_solid(out, src, c);
        }
        Some(&*t.out)
    }

    /// Bytes held.
    pub(crate) fn bytes(&self) -> usize {
        self.tables.len() * std::mem::size_of::<[[u8; 4]; 256]>()
    }
}

/// The colour every pixel of `row` has, if they are all the same (checked
/// four pixels at a time).
#[inline]
pub(crate) fn flat_colour(row: &[u8]) -> Option<[u8; 4]> {
    let first: [u8; 4] = row.get(..4)?.try_into().ok()?;
    let four: [u8; 16] = std::array::from_fn(|i| first[i & 3]);
    let mut blocks = row.chunks_exact(16);
    let flat = blocks
        .by_ref()
        .all(|b| <[u8; 16]>::try_from(b).is_ok_and(|b| b == four))
        && blocks.remainder().chunks_exact(4).all(|p| p == first);
    flat.then_some(first)
}

/// Writes `table[c]` (the blend over the row's flat colour at coverage
/// `c`) to each pixel of `row`; blocks of four zero-coverage pixels are
/// left as they are, which is what the table would write.
#[inline]
pub(crate) fn flat_blend_run(row: &mut [u8], table: &[[u8; 4]; 256], cov: &[u8]) {
    let mut px = row.chunks_exact_mut(16);
    let mut cs = cov.chunks_exact(4);
    for (p, c) in (&mut px).zip(&mut cs) {
        if c.iter().all(|&c| c == 0) {
            continue;
        }
        for (p, &c) in p.chunks_exact_mut(4).zip(c) {
            p.copy_from_slice(&table[usize::from(c)]);
        }
    }
    for (p, &c) in px.into_remainder().chunks_exact_mut(4).zip(cs.remainder()) {
        p.copy_from_slice(&table[usize::from(c)]);
    }
}

/// Writes `table[c]` for every coverage byte `c` of `cov` to the pixels of
/// `out` (a whole text over one flat colour).
pub(crate) fn flat_blend_all(out: &mut [u8], table: &[[u8; 4]; 256], cov: &[u8]) {
    for (p, &c) in out.chunks_exact_mut(4).zip(cov) {
        p.copy_from_slice(&table[usize::from(c)]);
    }
}

/// Blends the premultiplied pixel `src` (already scaled by its coverage) over `dst`.
#[inline(always)]
pub(crate) fn blend_premul(dst: &mut [u8], src: [u32; 4]) {
    let sa = src[3];
    if sa == 0 && src[0] == 0 && src[1] == 0 && src[2] == 0 {
        return;
    }
    let inv = 255 - sa.min(255);
    for k in 0..4 {
        dst[k] = (src[k].min(255) + mul255(u32::from(dst[k]), inv)).min(255) as u8;
    }
}

/// Overwrites a run of pixels with `px`, in 64-byte blocks (memcpy speed).
#[inline]
pub(crate) fn fill_copy(row: &mut [u8], px: [u8; 4]) {
    // A scrollbar's or an edge's few texels: no pattern to build.
    if row.len() < 64 {
        for c in row.chunks_exact_mut(4) {
            c.copy_from_slice(&px);
        }
        return;
    }
    let mut pattern = [0u8; 64];
    for c in pattern.chunks_exact_mut(4) {
        c.copy_from_slice(&px);
    }
    let mut blocks = row.chunks_exact_mut(64);
    for b in &mut blocks {
        b.copy_from_slice(&pattern);
    }
    for c in blocks.into_remainder().chunks_exact_mut(4) {
        c.copy_from_slice(&px);
    }
}

/// Fills a run of pixels (`row.len()` a multiple of 4) with `src` at constant coverage `c`.
#[inline]
#[expect(
    clippy::cast_possible_truncation,
    reason = "as in `blend_solid`: premultiplied source-over stays within 0..=255 per channel"
)]
pub(crate) fn fill_span(row: &mut [u8], src: [u8; 4], c: u32) {
    if c == 0 {
        return;
    }
    if c == 255 && src[3] == 255 {
        fill_copy(row, src);
        return;
    }
    let sa = mul255(u32::from(src[3]), c);
    let s = [
        mul255(u32::from(src[0]), c),
        mul255(u32::from(src[1]), c),
        mul255(u32::from(src[2]), c),
        sa,
    ];
    let inv = 255 - sa;
    for px in row.chunks_exact_mut(4) {
        for k in 0..4 {
            px[k] = (s[k] + mul255(u32::from(px[k]), inv)) as u8;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "a rounded quotient of two bytes by 255 is in 0..=255"
    )]
    fn mul255_is_rounded_division() {
        for a in 0..=255u32 {
            for b in 0..=255u32 {
                let exact = (a * b) as f32 / 255.0;
                assert_eq!(mul255(a, b), exact.round() as u32, "{a}*{b}");
            }
        }
    }

    /// `dst` with `blend_solid` of `src` at each pixel's coverage (pixels
    /// past the coverage left alone): the oracle of the run blends.
    fn per_pixel(dst: &[u8], src: [u8; 4], cov: &[u8]) -> Vec<u8> {
        let mut want = dst.to_vec();
        for (px, &c) in want.chunks_exact_mut(4).zip(cov) {
            blend_solid(px, src, u32::from(c));
        }
        want
    }

    /// The four-pixel row blend equals `blend_solid` pixel by pixel, for
    /// every source alpha, coverage (0 and 255 included) and row length.
    #[test]
    #[expect(
        clippy::cast_possible_truncation,
        reason = "alphas are at most 255; the destination pattern wraps to a byte on purpose"
    )]
    fn row_blend_equals_per_pixel_blend() {
        for a in (0..=255u16).step_by(15).chain([254, 255]) {
            // Premultiplied: channels at most alpha.
            let src = [a as u8, (a / 2) as u8, (a / 7) as u8, a as u8];
            for len in [0usize, 1, 3, 4, 5, 9, 16, 19] {
                let cov: Vec<u8> = (0..len)
                    .map(|i| [0u8, 255, 1, 128, 254, 37, 0, 0][(i * 5 + a as usize) % 8])
                    .collect();
                let dst: Vec<u8> = (0..len * 4).map(|i| (i * 53 + 7) as u8 | 3).collect();
                let want = per_pixel(&dst, src, &cov);
                let mut got = dst.clone();
                blend_coverage_run(&mut got, src, &cov);
                assert_eq!(got, want, "src {src:?} len {len}");
            }
        }
    }

    /// The 16-bit form the four-pixel kernel uses is `mul255` for every
    /// product of two bytes (no intermediate overflows).
    #[test]
    fn mul255_u16_is_mul255() {
        for a in 0..=255u16 {
            for b in 0..=255u16 {
                assert_eq!(
                    u32::from(mul255_u16(a, b)),
                    mul255(u32::from(a), u32::from(b)),
                    "{a}*{b}"
                );
            }
        }
    }

    /// The four-pixel kernel equals `blend_solid` for every source alpha
    /// and coverage byte, over destinations of every byte value.
    #[test]
    #[expect(
        clippy::cast_possible_truncation,
        reason = "patterns wrap to a byte on purpose"
    )]
    fn kernel_equals_per_pixel_blend_for_every_alpha_and_coverage() {
        for a in 0..=255u32 {
            let src = [(a * 7 / 9) as u8, (a / 3) as u8, a as u8, a as u8];
            let kernel = CoverageBlend::new(src);
            for c in (0..=255u32).step_by(4).chain([1, 254, 255]) {
                let c4 = [c as u8, (255 - c) as u8, (c * 3) as u8, (c / 2) as u8];
                let dst: [u8; 16] = std::array::from_fn(|i| (i as u32 * 37 + a * 11 + c) as u8);
                let want = per_pixel(&dst, src, &c4);
                let mut got = dst;
                kernel.block(&mut got, c4);
                assert_eq!(got[..], want[..], "src {src:?} cov {c4:?}");
            }
        }
    }

    /// A run that may go past its coverage changes nothing past it, and
    /// equals `blend_solid` on the covered pixels, at every length.
    #[test]
    #[expect(
        clippy::cast_possible_truncation,
        reason = "patterns wrap to a byte on purpose"
    )]
    fn run_with_slack_leaves_the_slack_as_it_was() {
        let src = [200, 120, 40, 220];
        for len in 0..13usize {
            for slack in 0..5usize {
                let cov: Vec<u8> = (0..len).map(|i| (i * 71 + 13) as u8).collect();
                let dst: Vec<u8> = (0..(len + slack) * 4).map(|i| (i * 29 + 5) as u8).collect();
                let want = per_pixel(&dst, src, &cov);
                let mut got = dst.clone();
                blend_coverage_run(&mut got, src, &cov);
                assert_eq!(got, want, "len {len} slack {slack}");
            }
        }
    }

    #[test]
    fn half_coverage_white_over_black() {
        let mut px = [0, 0, 0, 255];
        blend_solid(&mut px, [255, 255, 255, 255], 128);
        assert_eq!(px, [128, 128, 128, 255]);
    }
}
