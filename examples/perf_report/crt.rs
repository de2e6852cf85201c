//! `crt`: the CPU reference of the CRT effect at 1024×1024, and — when a
//! Vulkan device is present — the bytes a GPU host uploads for a hover frame
//! (damage rects only) against a whole-canvas upload.

use std::time::Instant;

use diegetic::effects::{CanvasRef, Crt, render_cpu};
use diegetic::{PixelRect, PointerId, PointerInput, Size};
use diegetic_wgpu_host::{GpuCrt, HostError};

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
    gpu_upload();
}

/// Uploads a 1024² menu once whole, then only the damage rects of the frame
/// in which a pointer moves onto a button.
fn gpu_upload() {
    let mut gpu = match GpuCrt::new(N, N) {
        Ok(g) => g,
        Err(HostError::NoAdapter(_) | HostError::Device(_)) => {
            println!("crt_gpu: no Vulkan device (skipped)");
            return;
        }
        Err(e) => {
            println!("crt_gpu_error: {e}");
            return;
        }
    };
    let (mut ui, menu) = match crate::menu::build_menu_sized(Size::new(N as f32, N as f32)) {
        Ok(m) => m,
        Err(e) => {
            println!("crt_gpu_error: {e}");
            return;
        }
    };
    ui.render();
    let whole = [PixelRect::new(0, 0, N, N)];
    let full = match gpu.upload(ui.canvas().pixels(), &whole) {
        Ok(b) => b,
        Err(e) => {
            println!("crt_gpu_error: {e}");
            return;
        }
    };
    let Some(button) = ui.rect(menu.new_game) else {
        println!("crt_gpu_error: the menu has no button rect");
        return;
    };
    ui.pointer_event(PointerId::MOUSE, PointerInput::Move, button.center());
    let damage = ui.render().to_vec();
    let partial = match gpu.upload(ui.canvas().pixels(), &damage) {
        Ok(b) => b,
        Err(e) => {
            println!("crt_gpu_error: {e}");
            return;
        }
    };
    println!("crt_gpu_adapter: {}", gpu.adapter_info().name);
    println!("crt_gpu_partial_upload_bytes: {partial}");
    println!("crt_gpu_full_upload_bytes: {full}");
    println!("crt_gpu_partial_rects: {}", damage.len());
    println!(
        "crt_gpu_partial_vs_full: {:.4}",
        partial as f64 / full.max(1) as f64
    );
}
