//! A headless wgpu host for diegetic's CRT effect (and the road blend of
//! `diegetic::terrain`, [`GpuRoadBlend`], and the UI texture with a mip chain
//! regenerated inside the damage, [`GpuMipTexture`]).
//!
//! It keeps the UI canvas in an `Rgba8Unorm` texture (premultiplied, no sRGB
//! conversion), uploads **only the damage rectangles** of the canvas (the
//! [`diegetic::PixelRect`]s that `Ui::render` / `Panel::render` return) with
//! `queue.write_texture`, renders [`diegetic::effects::CRT_WGSL`] offscreen
//! into an `Rgba8Unorm` target and reads the frame back. No window, no
//! surface: it runs on a CPU Vulkan driver (Mesa's lavapipe) in CI.
//!
//! ```no_run
//! # fn main() -> Result<(), diegetic_wgpu_host::HostError> {
//! use diegetic::{Crt, PixelRect, Size};
//! use diegetic_wgpu_host::GpuCrt;
//! let (w, h) = (320, 240);
//! let canvas = vec![0u8; (w * h * 4) as usize];
//! let mut gpu = GpuCrt::new(w, h)?;
//! gpu.upload(&canvas, &[PixelRect::new(0, 0, w, h)])?;
//! let frame = Crt::broken_tv().frame(1.0, Size::new(w as f32, h as f32));
//! let pixels = gpu.render(&frame, w, h)?; // premultiplied RGBA8, stride w * 4
//! # let _ = pixels; Ok(()) }
//! ```

#![forbid(unsafe_code)]
// A library's `pub` should mean "part of the API": items only the crate uses
// say `pub(crate)`. Not workspace-wide: a test or example binary exports
// nothing, so there the lint would only ask for `pub(crate)` everywhere.
#![warn(unreachable_pub)]

mod block_on;
mod error;
mod gpu;
mod mips;
mod offscreen;
mod road;

pub use block_on::block_on;
pub use error::HostError;
pub use gpu::GpuCrt;
pub use mips::{GpuMipTexture, MIP_FORMAT, MipUpdate};
pub use offscreen::read_texture;
pub use road::GpuRoadBlend;
