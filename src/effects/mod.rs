//! The paper's old-CRT-TV effect, identical on CPU and GPU, with the UV warp
//! that keeps the surface interactive through it.
//!
//! - [`Crt`] holds the parameters of each effect (curvature, pixelation,
//!   noise and interference, stripes, displacement and freeze, vignette) and presets.
//! - [`CrtFrame`] is the effect resolved for one time and canvas size.
//!   [`CrtFrame::warp`] maps a **displayed UV** (the point of the tube face a
//!   ray hit) to the **canvas UV** the eye sees there — the single source of
//!   truth for both the picture and input.
//! - [`render_cpu`] is the CPU reference (premultiplied RGBA8 in and out); it
//!   evaluates `warp` for every output pixel, so picture and input agree by
//!   construction. [`render_cpu_parallel`] gives the same bytes on several
//!   threads (bands of whole rows), for hosts without a GPU path.
//! - [`CRT_WGSL`] is the same math as a WGSL shader, driven by [`CrtUniforms`].
//!
//! # Determinism
//!
//! Output depends only on the parameters (including [`Crt::seed`]), the time
//! and the sizes. Random choices use integer hashes ([`noise`]) that WGSL
//! reproduces bit for bit; time-dependent values are resolved once per frame on
//! the CPU, so the GPU never evaluates `floor(time * rate)` itself.
//!
//! # Input during a freeze
//!
//! While [`CrtFrame::is_frozen`] is true the tube shows the frame from the
//! start of the freeze. Input keeps working and goes through the *frozen* warp
//! (displacement and snapping of the held frame), so a click lands on the
//! widget the held picture shows at that spot. The host should keep its last
//! image (and may defer texture uploads) until the freeze ends; widget changes
//! caused by such clicks become visible then, like on a real stuck set.

mod cpu;
mod error;
mod frame;
mod kernel;
pub mod noise;
mod params;
mod shader;
mod warp;

pub use cpu::{CanvasRef, render_cpu, render_cpu_parallel};
pub use error::CrtError;
pub use frame::CrtFrame;
pub use params::{Crt, Displacement, Freeze, Noise, StripeDirection, Stripes};
pub use shader::{CRT_WGSL, CRT_WGSL_MATH, CrtUniforms};

use crate::geom::Size;
use glam::Vec2;

impl Crt {
    /// This effect resolved at `time` seconds for a canvas of `canvas` texels.
    pub fn frame(&self, time: f32, canvas: Size) -> CrtFrame {
        CrtFrame::new(self, time, canvas)
    }

    /// Shorthand for `self.frame(time, canvas).warp(displayed_uv)`: the canvas
    /// UV seen at `displayed_uv` at `time`, `None` on the tube's black border.
    /// The canvas size is needed because pixel blocks are measured in texels.
    pub fn warp(&self, displayed_uv: Vec2, time: f32, canvas: Size) -> Option<Vec2> {
        self.frame(time, canvas).warp(displayed_uv)
    }
}
