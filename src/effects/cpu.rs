//! The CPU reference: the effect applied to a premultiplied RGBA8 canvas.
//!
//! Per output pixel it computes the same warp as [`CrtFrame::warp`], which
//! input uses, then samples, shades and quantises exactly like the shader
//! (`crt_math.wgsl` + `crt_fullscreen.wgsl`) (same `f32` operations in the
//! same order), so GPU output matches within rounding. The per-pixel work is
//! the row kernel (`kernel.rs`), eight pixels at a time.

use super::error::CrtError;
use super::frame::CrtFrame;
use super::kernel::Kernel;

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

    /// The texels' bytes, row-major.
    pub(super) fn pixels(&self) -> &'a [u8] {
        self.pixels
    }
}

fn byte_len(width: u32, height: u32) -> usize {
    width as usize * height as usize * 4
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
    Kernel::new(frame, canvas, out_width, out_height).rows(out, out_width, 0);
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
    let kernel = Kernel::new(frame, canvas, out_width, out_height);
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
            kernel.rows(rows, out_width, first);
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
