//! A headless wgpu host for diegetic's CRT effect.
//!
//! It keeps the UI canvas in an `Rgba8Unorm` texture (premultiplied, no sRGB
//! conversion), uploads **only the damage rectangles** of the canvas with
//! `queue.write_texture`, renders [`diegetic::effects::CRT_WGSL`] offscreen
//! into an `Rgba8Unorm` target and reads the frame back. No window, no
//! surface: it runs on a CPU Vulkan driver (Mesa's lavapipe) in CI.
//!
//! ```no_run
//! # fn main() -> Result<(), diegetic_wgpu_host::HostError> {
//! use diegetic::{Crt, Size};
//! use diegetic_wgpu_host::{DamageRect, GpuCrt};
//! let (w, h) = (320, 240);
//! let canvas = vec![0u8; (w * h * 4) as usize];
//! let mut gpu = GpuCrt::new(w, h)?;
//! gpu.upload(&canvas, &[DamageRect::new(0, 0, w, h)])?;
//! let frame = Crt::broken_tv().frame(1.0, Size::new(w as f32, h as f32));
//! let pixels = gpu.render(&frame, w, h)?; // premultiplied RGBA8, stride w * 4
//! # let _ = pixels; Ok(()) }
//! ```

#![forbid(unsafe_code)]

mod block_on;
mod error;
mod gpu;

pub use error::HostError;
pub use gpu::GpuCrt;

/// A rectangle of canvas texels to upload: origin top-left, `x`/`y` the
/// top-left texel, `width`/`height` in texels.
///
/// A local stand-in for the render engine's damage rect type (not on this
/// branch yet); convert to it when the two meet.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct DamageRect {
    /// Left texel column.
    pub x: u32,
    /// Top texel row.
    pub y: u32,
    /// Width in texels.
    pub width: u32,
    /// Height in texels.
    pub height: u32,
}

impl DamageRect {
    /// The rect at `(x, y)` of `width × height` texels.
    pub const fn new(x: u32, y: u32, width: u32, height: u32) -> DamageRect {
        DamageRect {
            x,
            y,
            width,
            height,
        }
    }

    /// This rect clipped to a `width × height` canvas; `None` if nothing is left.
    pub fn clip(self, width: u32, height: u32) -> Option<DamageRect> {
        let x1 = self.x.saturating_add(self.width).min(width);
        let y1 = self.y.saturating_add(self.height).min(height);
        (self.x < x1 && self.y < y1)
            .then(|| DamageRect::new(self.x, self.y, x1 - self.x, y1 - self.y))
    }
}
