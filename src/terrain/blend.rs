//! The road blend of eq. 12, `Lerp(base, detail, alpha)`, on the CPU: the
//! reference that the shipped WGSL shader ([`ROAD_BLEND_WGSL`]) reproduces.
//!
//! `alpha` comes from the signed distance to the road's edge: with
//! `e = |offset from the centreline| − half width` (world units, negative on
//! the road), `alpha = 1 − smoothstep(−falloff, 0, e)`. It is 1 on the road's
//! core (`e ≤ −falloff`), falls smoothly over the last `falloff` world units
//! and is 0 at and beyond the edge. Road meshes carry it per vertex; a
//! [`SplatMask`](super::SplatMask) carries `e` per texel of a terrain texture.

use super::TerrainError;

/// The WGSL shader: a fullscreen-triangle vertex stage `vs_main` and a fragment
/// stage `fs_main` computing exactly [`blend_cpu`]; its functions
/// `road_alpha(edge, params)` and `road_blend(base, detail, alpha)` can be
/// reused by a host's own terrain or road shader.
///
/// Bindings (group 0): `0` = [`RoadBlendUniforms`] (uniform buffer,
/// [`RoadBlendUniforms::SIZE`] bytes), `1` = base texture, `2` = detail
/// texture (tiled: texel `(x mod w, y mod h)`), both `texture_2d<f32>` in
/// `Rgba8Unorm` (premultiplied, not sRGB), `3` = the edge distances as a
/// `texture_2d<f32>` in `R32Float` (world units, one per output texel). No
/// samplers: texels are read with `textureLoad`. Render into an `Rgba8Unorm`
/// target the size of the base texture; draw 3 vertices, no vertex buffers.
pub const ROAD_BLEND_WGSL: &str = include_str!("road_blend.wgsl");

/// The road blend's uniform block, laid out as WGSL's `struct RoadBlendUniforms`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoadBlendUniforms {
    /// `falloff` (world units), `1 / falloff` (`1e30` for a hard edge), unused, unused.
    pub params: [f32; 4],
}

impl RoadBlendUniforms {
    /// Size of the uniform block in bytes.
    pub const SIZE: usize = 16;

    /// Uniforms for an edge falloff of `falloff` world units; NaN, negative
    /// or zero falloff is a hard edge.
    pub fn new(falloff: f32) -> Self {
        let falloff = if falloff > 0.0 && falloff.is_finite() {
            falloff
        } else {
            0.0
        };
        let inv = if falloff > 0.0 { 1.0 / falloff } else { 1e30 };
        Self {
            params: [falloff, inv, 0.0, 0.0],
        }
    }

    /// The block as uniform-buffer bytes (little-endian, WGSL layout).
    pub fn to_bytes(&self) -> [u8; Self::SIZE] {
        let mut out = [0u8; Self::SIZE];
        for (chunk, f) in out.chunks_exact_mut(4).zip(self.params) {
            chunk.copy_from_slice(&f.to_bits().to_le_bytes());
        }
        out
    }

    /// `alpha` for signed edge distance `edge` (world units, negative on the
    /// road): `1 − smoothstep(−falloff, 0, edge)`, in the shader's operation
    /// order. NaN counts as off the road (0).
    pub fn alpha(&self, edge: f32) -> f32 {
        let [falloff, inv, ..] = self.params;
        let t = ((edge + falloff) * inv).clamp(0.0, 1.0);
        if t.is_nan() {
            return 0.0;
        }
        1.0 - t * t * (3.0 - 2.0 * t)
    }
}

/// The blend alpha of eq. 12 for a signed edge distance `edge`: with
/// `edge = |offset from the centreline| − half width` (world units, negative
/// on the road), `alpha = 1 − smoothstep(−falloff, 0, edge)`. It is 1 on the
/// road's core (`edge ≤ −falloff`), falls smoothly over the last `falloff`
/// world units and is 0 at and beyond the edge. Road meshes carry it per
/// vertex; a [`SplatMask`](super::SplatMask) carries `edge` per texel. The
/// same function as [`RoadBlendUniforms::alpha`] and the shader's `road_alpha`.
pub fn edge_alpha(edge: f32, falloff: f32) -> f32 {
    RoadBlendUniforms::new(falloff).alpha(edge)
}

/// `Lerp(base, detail, alpha)` per channel on premultiplied RGBA8 (each
/// channel as `c / 255`), rounded to nearest: eq. 12 for one texel.
#[expect(
    clippy::cast_possible_truncation,
    clippy::cast_sign_loss,
    reason = "clamped to 0..=255 right before the cast"
)]
pub fn lerp_rgba8(base: [u8; 4], detail: [u8; 4], alpha: f32) -> [u8; 4] {
    let a = if alpha.is_nan() {
        0.0
    } else {
        alpha.clamp(0.0, 1.0)
    };
    let mut out = [0u8; 4];
    for k in 0..4 {
        let b = f32::from(base[k]) / 255.0;
        let d = f32::from(detail[k]) / 255.0;
        let v = b + (d - b) * a;
        out[k] = (v * 255.0 + 0.5).floor().clamp(0.0, 255.0) as u8;
    }
    out
}

/// A premultiplied RGBA8 image borrowed for [`blend_cpu`] (stride `width · 4`).
#[derive(Clone, Copy, Debug)]
pub struct Rgba8<'a> {
    /// Texels, row-major, origin top-left.
    pub data: &'a [u8],
    /// Width in texels.
    pub width: u32,
    /// Height in texels.
    pub height: u32,
}

/// The CPU reference of [`ROAD_BLEND_WGSL`]: for every texel `(x, y)` of
/// `base`, `out = Lerp(base[x, y], detail[x mod dw, y mod dh], alpha(edge[x, y]))`
/// with `edge` one signed edge distance per base texel (world units) and
/// `uniforms` holding the falloff. `out` has the base's size and layout.
///
/// Errors: [`TerrainError::LengthMismatch`] when a buffer's length does not
/// match its size (or `edge` / `out` do not match the base), and
/// [`TerrainError::TooSmall`] for a zero-sized detail texture.
pub fn blend_cpu(
    base: Rgba8<'_>,
    detail: Rgba8<'_>,
    edge: &[f32],
    uniforms: &RoadBlendUniforms,
    out: &mut [u8],
) -> Result<(), TerrainError> {
    let texels = |img: &Rgba8<'_>| (img.width as usize).saturating_mul(img.height as usize);
    let n = texels(&base);
    for (expected, actual) in [
        (n.saturating_mul(4), base.data.len()),
        (texels(&detail).saturating_mul(4), detail.data.len()),
        (n, edge.len()),
        (n.saturating_mul(4), out.len()),
    ] {
        if expected != actual {
            return Err(TerrainError::LengthMismatch { expected, actual });
        }
    }
    if detail.width == 0 || detail.height == 0 {
        return Err(TerrainError::TooSmall {
            columns: detail.width,
            rows: detail.height,
        });
    }
    let texel = |img: &Rgba8<'_>, x: u32, y: u32| {
        let i = (y as usize * img.width as usize + x as usize) * 4;
        match img.data.get(i..i + 4) {
            Some(&[r, g, b, a]) => [r, g, b, a],
            _ => [0; 4],
        }
    };
    // Texel coordinates from the index in usize: a base of more than 2³²
    // texels is valid, and they fit u32 again (x < width, y < height).
    let w = base.width.max(1) as usize;
    for (k, (px, e)) in out.chunks_exact_mut(4).zip(edge).enumerate() {
        let (Ok(x), Ok(y)) = (u32::try_from(k % w), u32::try_from(k / w)) else {
            break;
        };
        let b = texel(&base, x, y);
        let d = texel(&detail, x % detail.width, y % detail.height);
        px.copy_from_slice(&lerp_rgba8(b, d, uniforms.alpha(*e)));
    }
    Ok(())
}
