//! The WGSL shader shipped with the crate and its uniform block.

use super::frame::CrtFrame;

/// The CRT shader (WGSL): a fullscreen-triangle vertex stage `vs_main` and a
/// fragment stage `fs_main` that computes exactly what
/// [`render_cpu`](super::render_cpu) computes.
///
/// Bindings (group 0): `0` = `CrtUniforms` (uniform buffer, [`CrtUniforms::SIZE`]
/// bytes from [`CrtUniforms::to_bytes`]), `1` = the canvas as a
/// `texture_2d<f32>` in `Rgba8Unorm` (premultiplied, *not* sRGB: no colour
/// conversion may happen). No sampler: the shader reads texels with
/// `textureLoad` and filters bilinearly itself, like the CPU reference. Render
/// into an `Rgba8Unorm` target whose size is the output size in the uniforms;
/// draw 3 vertices, no vertex buffers.
pub const CRT_WGSL: &str = concat!(
    include_str!("crt_math.wgsl"),
    include_str!("crt_fullscreen.wgsl")
);

/// The CRT math of [`CRT_WGSL`] without bindings or entry points, for a
/// shader of your own that shows the effect on a mesh (the windowed host's
/// screen shader, a game engine's material): prepend it to your source,
/// declare `var<uniform> u: CrtUniforms;` (filled from [`CrtUniforms`]),
/// then per fragment call `warp(d)` with the displayed UV `d` (0..1, top-left
/// origin), sample the canvas at the returned `source` UV when `inside` (with
/// a sampler and mips if you like), and `crt_shade(w, d, cell, colour)` with
/// the grain cell `cell` (in the fullscreen pass: the output pixel).
/// One source of truth: [`CRT_WGSL`] is this plus its fullscreen pass.
pub const CRT_WGSL_MATH: &str = include_str!("crt_math.wgsl");

/// The shader's uniform block, laid out as WGSL's `struct CrtUniforms`
/// (every member a 16-byte `vec4`, so no hidden padding anywhere).
///
/// Build it with [`CrtUniforms::new`]; the fields are public for inspection.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CrtUniforms {
    /// Canvas width, height (texels), and their reciprocals.
    pub canvas: [f32; 4],
    /// `1 / output width`, `1 / output height` (pixels), edge sharpness
    /// (1 / width of the anti-aliased tube rim, in canvas UV), vignette amount.
    pub output: [f32; 4],
    /// Curvature, pixel block size (texels, `0` = off), `1 / block`, unused.
    pub warp: [f32; 4],
    /// Displacement amplitude (canvas UV), band count, band probability, unused.
    pub displacement: [f32; 4],
    /// Stripe count, intensity, phase `[0,1)`, vertical (`1.0`) or horizontal (`0.0`).
    pub stripes: [f32; 4],
    /// Grain amount, interference amount, interference bar position `[0,1)`, unused.
    pub noise: [f32; 4],
    /// Seed, grain frame counter, displacement epoch counter, unused.
    pub counters: [u32; 4],
}

impl CrtUniforms {
    /// Size of the uniform block in bytes.
    pub const SIZE: usize = 7 * 16;

    /// Uniforms for rendering `frame` into an output of `out_width × out_height`
    /// pixels (each clamped to at least 1).
    pub fn new(frame: &CrtFrame, out_width: u32, out_height: u32) -> Self {
        let ow = out_width.max(1) as f32;
        let oh = out_height.max(1) as f32;
        // The curved tube's rim is anti-aliased over about two output pixels.
        // A flat picture's rim is the image edge itself: no fade there, so
        // `Crt::off()` reproduces the canvas exactly.
        let sharpness = if frame.curvature > 0.0 {
            0.5 * ow.min(oh)
        } else {
            1e30
        };
        Self {
            canvas: [
                frame.canvas.x,
                frame.canvas.y,
                frame.inv_canvas.x,
                frame.inv_canvas.y,
            ],
            output: [1.0 / ow, 1.0 / oh, sharpness, frame.vignette],
            warp: [frame.curvature, frame.block, frame.inv_block, 0.0],
            displacement: [
                frame.disp_amplitude,
                frame.band_count,
                frame.disp_probability,
                0.0,
            ],
            stripes: [
                frame.stripe_count,
                frame.stripe_intensity,
                frame.stripe_phase,
                if frame.stripe_vertical { 1.0 } else { 0.0 },
            ],
            noise: [
                frame.noise_amount,
                frame.interference,
                frame.roll_phase,
                0.0,
            ],
            counters: [frame.seed, frame.noise_frame, frame.disp_epoch, 0],
        }
    }

    /// The block as uniform-buffer bytes (little-endian, WGSL layout).
    pub fn to_bytes(&self) -> [u8; Self::SIZE] {
        let mut out = [0u8; Self::SIZE];
        let floats = [
            self.canvas,
            self.output,
            self.warp,
            self.displacement,
            self.stripes,
            self.noise,
        ];
        let words = floats
            .iter()
            .flatten()
            .map(|f| f.to_bits())
            .chain(self.counters.iter().copied());
        for (chunk, w) in out.chunks_exact_mut(4).zip(words) {
            chunk.copy_from_slice(&w.to_le_bytes());
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn size_matches_repr_c_layout() {
        assert_eq!(std::mem::size_of::<CrtUniforms>(), CrtUniforms::SIZE);
    }
}
