//! The CPU reference: the effect applied to a premultiplied RGBA8 canvas.
//!
//! Per output pixel it calls the same [`CrtFrame::warp`] that input uses, then
//! samples, shades and quantises exactly like the shader (`crt_math.wgsl` + `crt_fullscreen.wgsl`) (same `f32`
//! operations in the same order), so GPU output matches within rounding.

use super::error::CrtError;
use super::frame::CrtFrame;
use super::noise::{SALT_GRAIN, hash3, pcg, unit_f32};
use super::shader::CrtUniforms;
use super::warp::edge_distance;

/// A read-only premultiplied RGBA8 image: row-major, stride `width * 4` bytes.
#[derive(Clone, Copy, Debug)]
pub struct CanvasRef<'a> {
    pixels: &'a [u8],
    width: u32,
    height: u32,
}

impl<'a> CanvasRef<'a> {
    /// Wraps `pixels` as a `width × height` texel image. Errors on a zero size
    /// or a length other than `width * height * 4`.
    pub fn new(pixels: &'a [u8], width: u32, height: u32) -> Result<Self, CrtError> {
        if width == 0 || height == 0 {
            return Err(CrtError::EmptyCanvas);
        }
        let expected = byte_len(width, height);
        if pixels.len() != expected {
            return Err(CrtError::BufferSize {
                expected,
                actual: pixels.len(),
            });
        }
        Ok(CanvasRef {
            pixels,
            width,
            height,
        })
    }

    /// Width in texels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in texels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// Premultiplied RGB of texel `(x, y)` in `0..1`, coordinates clamped to the edge.
    fn texel(&self, x: i32, y: i32) -> [f32; 3] {
        // Negative coordinates clamp to 0, the rest to the last texel (`new`
        // rejects a zero side); compared as u32, so no side can wrap.
        let x = u32::try_from(x).unwrap_or(0).min(self.width - 1) as usize;
        let y = u32::try_from(y).unwrap_or(0).min(self.height - 1) as usize;
        let i = (y * self.width as usize + x) * 4;
        match self.pixels.get(i..i + 3) {
            Some(p) => [unorm(p[0]), unorm(p[1]), unorm(p[2])],
            None => [0.0; 3],
        }
    }

    /// Manual bilinear filter at canvas UV `uv`, on texel centres, clamp to
    /// edge — the definition `sample_canvas` in `crt_fullscreen.wgsl` follows.
    #[expect(
        clippy::cast_possible_truncation,
        reason = "the warp returns only on-picture UVs (0..=1), so the texel coordinates lie within -1..=side; float → i32 saturates regardless"
    )]
    fn bilinear(&self, uv_x: f32, uv_y: f32) -> [f32; 3] {
        let px = uv_x * self.width as f32 - 0.5;
        let py = uv_y * self.height as f32 - 0.5;
        let fx = px.floor();
        let fy = py.floor();
        let tx = px - fx;
        let ty = py - fy;
        let x0 = fx as i32;
        let y0 = fy as i32;
        let c00 = self.texel(x0, y0);
        let c10 = self.texel(x0 + 1, y0);
        let c01 = self.texel(x0, y0 + 1);
        let c11 = self.texel(x0 + 1, y0 + 1);
        let mut out = [0.0; 3];
        for (i, o) in out.iter_mut().enumerate() {
            let top = lerp(c00[i], c10[i], tx);
            let bottom = lerp(c01[i], c11[i], tx);
            *o = lerp(top, bottom, ty);
        }
        out
    }
}

fn byte_len(width: u32, height: u32) -> usize {
    width as usize * height as usize * 4
}

fn unorm(b: u8) -> f32 {
    UNORM[usize::from(b)]
}

/// `b / 255` for every byte `b`: the same correctly rounded quotients as
/// dividing each time, looked up instead (twelve a pixel in the bilinear
/// filter).
const UNORM: [f32; 256] = {
    let mut t = [0.0; 256];
    let mut i = 0;
    while i < 256 {
        t[i] = i as f32 / 255.0;
        i += 1;
    }
    t
};

/// `a + (b - a) * t`, spelled out because WGSL's `mix` may round differently.
fn lerp(a: f32, b: f32, t: f32) -> f32 {
    a + (b - a) * t
}

/// Renders `frame` applied to `canvas` into `out` (premultiplied RGBA8,
/// `out_width × out_height`, stride `out_width * 4`). The output is opaque:
/// the canvas is shown over the tube's black, alpha is 255 everywhere.
///
/// Errors if `out` has the wrong length or `frame` was resolved for a canvas
/// of another size. A zero output size is a no-op.
pub fn render_cpu(
    frame: &CrtFrame,
    canvas: CanvasRef<'_>,
    out: &mut [u8],
    out_width: u32,
    out_height: u32,
) -> Result<(), CrtError> {
    if !check(frame, canvas, out.len(), out_width, out_height)? {
        return Ok(());
    }
    let u = CrtUniforms::new(frame, out_width, out_height);
    render_rows(frame, &u, canvas, out, out_width, 0);
    Ok(())
}

/// [`render_cpu`] on up to `threads` threads (std scoped threads, one band of
/// whole rows each): the same bytes, as every output pixel depends only on
/// its own coordinates. `threads` 0 or 1, or an output of one row, renders on
/// the calling thread. Errors as [`render_cpu`].
pub fn render_cpu_parallel(
    frame: &CrtFrame,
    canvas: CanvasRef<'_>,
    out: &mut [u8],
    out_width: u32,
    out_height: u32,
    threads: usize,
) -> Result<(), CrtError> {
    let threads = threads.clamp(1, out_height.max(1) as usize);
    if threads == 1 {
        return render_cpu(frame, canvas, out, out_width, out_height);
    }
    if !check(frame, canvas, out.len(), out_width, out_height)? {
        return Ok(());
    }
    let u = CrtUniforms::new(frame, out_width, out_height);
    let row_bytes = out_width as usize * 4;
    // A few bands per thread, taken from a shared queue: a band that shades
    // slower (more of the picture inside the tube) does not hold up the rest.
    let band_rows = (out_height as usize).div_ceil(threads * 4);
    let bands: Vec<(u32, &mut [u8])> = (0u32..)
        .step_by(band_rows)
        .zip(out.chunks_mut(band_rows * row_bytes))
        .collect();
    let queue = std::sync::Mutex::new(bands);
    let work = || {
        // A poisoned queue cannot happen (shading does not panic); it would
        // only end this worker.
        while let Some((first, rows)) = queue.lock().ok().and_then(|mut q| q.pop()) {
            render_rows(frame, &u, canvas, rows, out_width, first);
        }
    };
    std::thread::scope(|scope| {
        for _ in 1..threads {
            // Without more threads (the OS refused one) the calling thread
            // renders what is left.
            if std::thread::Builder::new()
                .spawn_scoped(scope, work)
                .is_err()
            {
                break;
            }
        }
        work();
    });
    Ok(())
}

/// The errors of [`render_cpu`]: `Ok(false)` when there is nothing to
/// render (a zero output size).
fn check(
    frame: &CrtFrame,
    canvas: CanvasRef<'_>,
    out_len: usize,
    out_width: u32,
    out_height: u32,
) -> Result<bool, CrtError> {
    let expected = byte_len(out_width, out_height);
    if out_len != expected {
        return Err(CrtError::BufferSize {
            expected,
            actual: out_len,
        });
    }
    let fc = frame.canvas_size();
    if fc.width != canvas.width as f32 || fc.height != canvas.height as f32 {
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "the frame's canvas size is finite and at least 1 (`CrtFrame::new` clamps it); float → u32 saturates a size beyond u32, which the error reports as such"
        )]
        return Err(CrtError::CanvasMismatch {
            frame: (fc.width as u32, fc.height as u32),
            canvas: (canvas.width, canvas.height),
        });
    }
    Ok(expected != 0)
}

/// Shades whole output rows into `rows`, the first being output row `first`.
fn render_rows(
    frame: &CrtFrame,
    u: &CrtUniforms,
    canvas: CanvasRef<'_>,
    rows: &mut [u8],
    out_width: u32,
    first: u32,
) {
    let grain_key = pcg(frame.seed ^ SALT_GRAIN);
    for (y, row) in (first..).zip(rows.chunks_exact_mut(out_width as usize * 4)) {
        let line = Line::new(frame, u, y);
        for (x, px) in (0u32..).zip(row.chunks_exact_mut(4)) {
            let rgb = shade(frame, u, &line, canvas, grain_key, x, y);
            px[0] = quantise(rgb[0]);
            px[1] = quantise(rgb[1]);
            px[2] = quantise(rgb[2]);
            px[3] = 255;
        }
    }
}

/// Float colour `0..1` to a byte, round to nearest (what `Rgba8Unorm` stores).
#[expect(
    clippy::cast_possible_truncation,
    clippy::cast_sign_loss,
    reason = "clamped to 0..=1 first (NaN saturates to 0), so this rounds into 0..=255"
)]
fn quantise(c: f32) -> u8 {
    (c.clamp(0.0, 1.0) * 255.0 + 0.5) as u8
}

/// What [`shade`] computes from the output row alone, once a row.
struct Line {
    /// Displayed V of the row's pixel centres.
    dy: f32,
    /// The displacement band's sideways shift at `dy`.
    shift: f32,
    /// The interference bar's profile at `dy`, before the grain.
    bar: f32,
}

impl Line {
    fn new(frame: &CrtFrame, u: &CrtUniforms, y: u32) -> Self {
        let dy = (y as f32 + 0.5) * u.output[1];
        // Interference: a bright bar (profile (4t(1-t))^16) rolling down the screen.
        let mut t = dy - u.noise[2];
        t -= t.floor();
        let mut bar = 4.0 * t * (1.0 - t);
        bar *= bar;
        bar *= bar;
        bar *= bar;
        bar *= bar;
        Self {
            dy,
            shift: frame.band_shift(dy),
            bar,
        }
    }
}

/// The colour of output pixel `(x, y)`: keep in sync with `fs_main` in `crt_fullscreen.wgsl` and `crt_shade` in `crt_math.wgsl`.
fn shade(
    frame: &CrtFrame,
    u: &CrtUniforms,
    line: &Line,
    canvas: CanvasRef<'_>,
    grain_key: u32,
    x: u32,
    y: u32,
) -> [f32; 3] {
    let dx = (x as f32 + 0.5) * u.output[0];
    let dy = line.dy;
    let Some(w) = frame.warp_parts_shifted(glam::Vec2::new(dx, dy), line.shift) else {
        return [0.0; 3];
    };
    let sharp = u.output[2];
    let mask = (edge_distance(w.curved.x, w.curved.y) * sharp).clamp(0.0, 1.0)
        * (edge_distance(w.displaced.x, w.displaced.y) * sharp).clamp(0.0, 1.0);
    let mut col = canvas.bilinear(w.source.x, w.source.y);

    // Stripes: a parabolic profile, dark at stripe boundaries, continuous
    // across the wrap of the fractional part.
    let [count, intensity, phase, vertical] = u.stripes;
    let along = if vertical > 0.5 {
        w.curved.x
    } else {
        w.curved.y
    };
    let mut f = along * count + phase;
    f -= f.floor();
    let stripe = 1.0 - intensity * (1.0 - 4.0 * f * (1.0 - f));

    // Grain: one random grey per output pixel and grain frame.
    let n = unit_f32(hash3(x, y, frame.noise_frame ^ grain_key));
    let [amount, interference, _, _] = u.noise;
    let glow = interference * line.bar * (0.5 + 0.5 * n);

    let e = 16.0 * w.curved.x * (1.0 - w.curved.x) * w.curved.y * (1.0 - w.curved.y);
    let vig = 1.0 - u.output[3] * (1.0 - e);
    let fade = vig * mask;

    for c in &mut col {
        let mut v = *c * stripe;
        v += (n - v) * amount;
        v += glow;
        *c = v * fade;
    }
    col
}
