//! `crt`: the CPU reference of the CRT effect at 1024×1024.

use std::time::Instant;

use diegetic::Size;
use diegetic::effects::{CanvasRef, Crt, render_cpu};

const N: u32 = 1024;
const RUNS: usize = 7;

/// Median milliseconds of `RUNS` CPU renders of `crt` over a 1024² canvas.
fn median_ms(crt: &Crt, canvas: &[u8]) -> Option<f64> {
    let src = CanvasRef::new(canvas, N, N).ok()?;
    let mut out = vec![0u8; (N * N * 4) as usize];
    let mut times = Vec::with_capacity(RUNS);
    for i in 0..RUNS {
        let frame = crt.frame(0.5 + i as f32 * 0.1, Size::new(N as f32, N as f32));
        let start = Instant::now();
        render_cpu(&frame, src, &mut out, N, N).ok()?;
        times.push(start.elapsed().as_secs_f64() * 1e3);
    }
    times.sort_by(f64::total_cmp);
    times.get(RUNS / 2).copied()
}

pub fn run() {
    // A busy opaque canvas: hashing texel coordinates into colours.
    let canvas: Vec<u8> = (0..N * N)
        .flat_map(|i| {
            let h = diegetic::effects::noise::pcg(i);
            [h as u8, (h >> 8) as u8, (h >> 16) as u8, 255]
        })
        .collect();
    let (Some(full), Some(off)) = (
        median_ms(&Crt::broken_tv(), &canvas),
        median_ms(&Crt::off(), &canvas),
    ) else {
        println!("crt_error: render failed");
        return;
    };
    println!("crt_cpu_ms_1024: {full:.2}");
    // Baseline: the same pass with every effect off (warp + bilinear + store).
    println!("crt_cpu_off_ms_1024: {off:.2}");
    println!("crt_cpu_ratio_vs_off: {:.2}", full / off);
}
