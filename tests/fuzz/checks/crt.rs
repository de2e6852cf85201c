//! Checker `crt`: arbitrary `Crt` parameters (every field NaN, infinite,
//! negative, huge or ordinary) and effect times through `CrtFrame::new`,
//! `CrtFrame::warp` / `unwarp` and the CPU effect `render_cpu` over small
//! canvases and outputs of any size (zero included).
//!
//! Invariants: no panic; `warp` gives `None` or a finite UV inside the
//! picture (`0..=1`, the canvas); `unwarp` gives `None` or a finite UV;
//! `render_cpu` accepts matching buffers and fills an opaque picture, and
//! rejects a wrong output length or a canvas of another size with the
//! documented errors; the same frame renders the same bytes twice.

use arbitrary::{Result, Unstructured};
use diegetic::effects::{
    CanvasRef, CrtError, Displacement, Freeze, Noise, StripeDirection, Stripes, render_cpu,
};
use diegetic::glam::Vec2;
use diegetic::{Crt, CrtFrame, Size};

use super::common::{any_f32, wild_f32};

#[derive(Debug)]
struct Input {
    crt: Crt,
    time: f32,
    canvas: (u32, u32),
    out: (u32, u32),
    uvs: Vec<Vec2>,
    pixel_seed: u64,
}

fn f(u: &mut Unstructured<'_>, lo: f32, hi: f32) -> Result<f32> {
    let t = f32::from(u.arbitrary::<u8>()?) / 255.0;
    wild_f32(u, lo + (hi - lo) * t)
}

fn decode(data: &[u8]) -> Result<Input> {
    let mut u = Unstructured::new(data);
    let crt = Crt {
        seed: u.arbitrary()?,
        curvature: f(&mut u, -0.5, 1.5)?,
        pixel_size: f(&mut u, -2.0, 40.0)?,
        noise: Noise {
            amount: f(&mut u, -0.2, 1.2)?,
            rate: f(&mut u, -10.0, 120.0)?,
            interference: f(&mut u, -0.2, 1.2)?,
            roll_speed: f(&mut u, -5.0, 5.0)?,
        },
        stripes: Stripes {
            count: f(&mut u, -10.0, 600.0)?,
            direction: if u.arbitrary()? {
                StripeDirection::Vertical
            } else {
                StripeDirection::Horizontal
            },
            intensity: f(&mut u, -0.2, 1.2)?,
            speed: f(&mut u, -50.0, 50.0)?,
        },
        displacement: Displacement {
            amplitude: f(&mut u, -0.5, 1.5)?,
            rate: f(&mut u, -10.0, 60.0)?,
            band_height: f(&mut u, -0.1, 1.1)?,
            probability: f(&mut u, -0.2, 1.2)?,
        },
        freeze: Freeze {
            period: f(&mut u, -1.0, 10.0)?,
            duty: f(&mut u, -0.2, 1.2)?,
        },
        vignette: f(&mut u, -0.5, 1.5)?,
    };
    let time = match u.int_in_range(0u8..=7)? {
        0 => any_f32(&mut u)?,
        1 => 1e7 * f32::from(u.arbitrary::<u8>()?),
        _ => f(&mut u, -5.0, 100.0)?,
    };
    let side = |u: &mut Unstructured<'_>| -> Result<u32> { u.int_in_range(0..=40) };
    let canvas = (side(&mut u)?, side(&mut u)?);
    let out = (side(&mut u)?, side(&mut u)?);
    let n = u.int_in_range(0..=24)?;
    let mut uvs = Vec::with_capacity(n);
    for _ in 0..n {
        uvs.push(Vec2::new(f(&mut u, -0.2, 1.2)?, f(&mut u, -0.2, 1.2)?));
    }
    Ok(Input {
        crt,
        time,
        canvas,
        out,
        uvs,
        pixel_seed: u.arbitrary()?,
    })
}

/// Premultiplied texels from a seed (channels never above alpha).
fn pixels(seed: u64, w: u32, h: u32) -> Vec<u8> {
    let mut rng = super::common::Rng(seed | 1);
    let mut px = rng.bytes(w as usize * h as usize * 4);
    for p in px.chunks_exact_mut(4) {
        let a = p[3];
        for c in &mut p[..3] {
            *c = (*c).min(a);
        }
    }
    px
}

pub fn check(data: &[u8]) {
    let Ok(input) = decode(data) else {
        return;
    };
    super::common::debug_input(&input);
    let (cw, ch) = input.canvas;
    let frame = CrtFrame::new(&input.crt, input.time, Size::new(cw as f32, ch as f32));
    let _ = (frame.time(), frame.effective_time(), frame.is_frozen());
    for &uv in &input.uvs {
        if let Some(w) = frame.warp(uv) {
            assert!(w.is_finite(), "warp({uv:?}) = {w:?}");
            assert!(
                (-1e-4..=1.0 + 1e-4).contains(&w.x) && (-1e-4..=1.0 + 1e-4).contains(&w.y),
                "warp({uv:?}) = {w:?} is off the picture"
            );
        }
        if let Some(d) = frame.unwarp(uv) {
            assert!(d.is_finite(), "unwarp({uv:?}) = {d:?}");
        }
    }
    if cw == 0 || ch == 0 {
        assert!(matches!(
            CanvasRef::new(&[], cw, ch),
            Err(CrtError::EmptyCanvas)
        ));
        return;
    }
    let px = pixels(input.pixel_seed, cw, ch);
    let canvas = CanvasRef::new(&px, cw, ch).expect("matching buffer");
    let (ow, oh) = input.out;
    let mut out = vec![0u8; ow as usize * oh as usize * 4];
    render_cpu(&frame, canvas, &mut out, ow, oh).expect("matching buffers");
    assert!(
        out.chunks_exact(4).all(|p| p[3] == 255),
        "the CRT picture is opaque"
    );
    let mut again = vec![0u8; out.len()];
    let canvas = CanvasRef::new(&px, cw, ch).expect("matching buffer");
    render_cpu(&frame, canvas, &mut again, ow, oh).expect("matching buffers");
    assert!(out == again, "the same frame renders the same bytes");
    // Wrong output length, and a frame resolved for another canvas size.
    let mut short = vec![0u8; out.len() + 4];
    let canvas = CanvasRef::new(&px, cw, ch).expect("matching buffer");
    assert!(matches!(
        render_cpu(&frame, canvas, &mut short, ow, oh),
        Err(CrtError::BufferSize { .. })
    ));
    let other = CrtFrame::new(
        &input.crt,
        input.time,
        Size::new(cw as f32 + 1.0, ch as f32),
    );
    let canvas = CanvasRef::new(&px, cw, ch).expect("matching buffer");
    assert!(matches!(
        render_cpu(&other, canvas, &mut out, ow, oh),
        Err(CrtError::CanvasMismatch { .. })
    ));
}
