//! `crt`: the CPU reference of the CRT effect at 1024×1024, and — when a
//! Vulkan device is present — the bytes a GPU host uploads for a hover frame
//! (damage rects only) against a whole-canvas upload.

use std::cell::RefCell;

use diegetic::effects::{CanvasRef, Crt, render_cpu, render_cpu_parallel};
use diegetic::{PixelRect, PointerId, PointerInput, Size};
use diegetic_wgpu_host::{GpuCrt, GpuMipTexture, HostError};

use diegetic_benches::{interleaved, time};

const N: u32 = 1024;
/// Interleaved timing rounds.
const ROUNDS: usize = 15;
/// Fills of the baseline a round.
const FILLS: usize = 4;

/// Seconds of one CPU render of `crt` over a 1024² canvas at a time that
/// moves with the round (so noise and displacement differ from round to
/// round, as in a running effect).
fn render_s(crt: &Crt, src: CanvasRef<'_>, out: &mut [u8], round: usize) -> f64 {
    let frame = crt.frame(0.5 + round as f32 * 0.1, Size::new(N as f32, N as f32));
    let mut result = Ok(());
    let secs = time(|| result = render_cpu(&frame, src, out, N, N));
    if let Err(e) = result {
        panic!("crt: the CPU render failed: {e}");
    }
    secs
}

pub fn run() {
    // A busy opaque canvas: hashing texel coordinates into colours.
    let canvas: Vec<u8> = (0..N * N)
        .flat_map(|i| {
            let h = diegetic::effects::noise::pcg(i);
            [h as u8, (h >> 8) as u8, (h >> 16) as u8, 255]
        })
        .collect();
    let src = match CanvasRef::new(&canvas, N, N) {
        Ok(s) => s,
        Err(e) => {
            println!("crt_error: {e}");
            return;
        }
    };
    let mut out = vec![0u8; (N * N * 4) as usize];
    let Some(mut pixmap) = tiny_skia::Pixmap::new(N, N) else {
        println!("crt_error: pixmap");
        return;
    };
    let (full, off) = (Crt::broken_tv(), Crt::off());
    let out = RefCell::new(&mut out[..]);
    let rounds = interleaved(
        ROUNDS,
        &mut [
            &mut |round| render_s(&full, src, &mut out.borrow_mut(), round),
            &mut |round| render_s(&off, src, &mut out.borrow_mut(), round),
            &mut |_| {
                time(|| {
                    for _ in 0..FILLS {
                        pixmap.fill(tiny_skia::Color::from_rgba8(20, 22, 28, 255));
                    }
                }) / FILLS as f64
            },
        ],
    );
    println!("crt_cpu_ms_1024: {:.2}", rounds.median(0) * 1e3);
    // Baseline: the same pass with every effect off (warp + bilinear + store).
    println!("crt_cpu_off_ms_1024: {:.2}", rounds.median(1) * 1e3);
    rounds.ratio(0, 1).print("crt_cpu_ratio_vs_off", 2);
    // The full effect against filling a canvas of the same size.
    rounds.ratio(0, 2).print("crt_cpu_vs_fill", 1);

    // The same full effect on every core (`render_cpu_parallel`), against
    // one thread, interleaved.
    let threads = std::thread::available_parallelism().map_or(1, usize::from);
    let par = interleaved(
        ROUNDS,
        &mut [
            &mut |round| render_s(&full, src, &mut out.borrow_mut(), round),
            &mut |round| {
                let frame = full.frame(0.5 + round as f32 * 0.1, Size::new(N as f32, N as f32));
                let mut result = Ok(());
                let secs = time(|| {
                    result = render_cpu_parallel(&frame, src, &mut out.borrow_mut(), N, N, threads);
                });
                if let Err(e) = result {
                    panic!("crt: the parallel CPU render failed: {e}");
                }
                secs
            },
        ],
    );
    println!("crt_cpu_threads: {threads}");
    println!("crt_cpu_parallel_ms_1024: {:.2}", par.median(1) * 1e3);
    par.ratio(0, 1).print("crt_cpu_threads_speedup", 2);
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
    mips(&mut ui, menu.new_game, menu.quit);
}

/// The UI texture with its mip chain (`GpuMipTexture`): bytes uploaded and
/// mip texels regenerated by a full frame and by a hover frame.
fn mips(ui: &mut diegetic::Ui, from: diegetic::WidgetId, to: diegetic::WidgetId) {
    let mut tex = match GpuMipTexture::new(N, N) {
        Ok(t) => t,
        Err(e) => {
            println!("mip_gpu_error: {e}");
            return;
        }
    };
    let whole = [PixelRect::new(0, 0, N, N)];
    let full = match tex.update(ui.canvas().pixels(), &whole) {
        Ok(u) => u,
        Err(e) => {
            println!("mip_gpu_error: {e}");
            return;
        }
    };
    // Hover leaves one button for another.
    let (Some(a), Some(b)) = (ui.rect(from), ui.rect(to)) else {
        println!("mip_gpu_error: the menu has no button rects");
        return;
    };
    ui.pointer_event(PointerId::MOUSE, PointerInput::Move, a.center());
    let damage = ui.render().to_vec();
    let _ = tex.update(ui.canvas().pixels(), &damage);
    ui.pointer_event(PointerId::MOUSE, PointerInput::Move, b.center());
    let damage = ui.render().to_vec();
    let hover = match tex.update(ui.canvas().pixels(), &damage) {
        Ok(u) => u,
        Err(e) => {
            println!("mip_gpu_error: {e}");
            return;
        }
    };
    println!("mip_levels: {}", tex.level_count());
    println!("mip_full_upload_bytes: {}", full.uploaded_bytes);
    println!("mip_full_regenerated_texels: {}", full.regenerated_texels);
    println!("mip_hover_upload_bytes: {}", hover.uploaded_bytes);
    println!("mip_hover_regenerated_texels: {}", hover.regenerated_texels);
    println!(
        "mip_hover_vs_full_texels: {:.4}",
        hover.regenerated_texels as f64 / full.regenerated_texels.max(1) as f64
    );
}
