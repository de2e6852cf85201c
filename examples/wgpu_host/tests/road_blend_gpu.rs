//! The road blend shader (`ROAD_BLEND_WGSL`) on a real Vulkan device
//! (lavapipe in CI) matches the CPU reference `blend_cpu`.
//!
//! Without a Vulkan adapter the test prints a loud SKIP and passes, unless
//! `DIEGETIC_REQUIRE_GPU=1` (set by `.ci/run`), where it fails instead.

mod support;

use diegetic::terrain::{Rgba8, RoadBlendUniforms, blend_cpu};
use diegetic_wgpu_host::{GpuRoadBlend, HostError};

/// Largest allowed difference per channel, in 1/255 steps (as for the CRT:
/// unorm conversion may round to either neighbour, multiply-adds may fuse).
const TOLERANCE: u8 = 2;

fn gpu() -> Option<GpuRoadBlend> {
    support::gpu_or_skip(
        GpuRoadBlend::new(),
        "road-blend GPU-vs-CPU comparison",
        |g| format!("{:?}", g.adapter_info()),
    )
}

/// Premultiplied test image: smooth gradients plus a hard checker, partly translucent.
fn image(w: u32, h: u32, seed: u32) -> Vec<u8> {
    let mut out = Vec::with_capacity((w * h * 4) as usize);
    for y in 0..h {
        for x in 0..w {
            let a = if (x / 7 + y / 5 + seed).is_multiple_of(3) {
                140u32
            } else {
                255
            };
            let r = (x * 255 / w.max(1) + seed * 40) % 256;
            let g = (y * 255 / h.max(1)) % 256;
            let b = if (x / 3 + y / 3) % 2 == 0 { 230 } else { 20 };
            // Premultiplied: colour channels never exceed alpha.
            out.extend_from_slice(&[r * a / 255, g * a / 255, b * a / 255, a].map(|c| c as u8));
        }
    }
    out
}

#[test]
fn road_blend_on_gpu_matches_the_cpu_reference() {
    let Some(mut gpu) = gpu() else { return };
    let (w, h) = (203, 157);
    let (dw, dh) = (32, 24);
    let base = image(w, h, 0);
    let detail = image(dw, dh, 1);
    // Signed distance to the edge of a winding road of half width 9 texels
    // (world units = texels here): every alpha from 0 to 1 occurs.
    let edge: Vec<f32> = (0..w * h)
        .map(|k| {
            let (x, y) = ((k % w) as f32, (k / w) as f32);
            let centre = h as f32 * 0.5 + 30.0 * (x * 0.05).sin();
            (y - centre).abs() - 9.0
        })
        .collect();
    let mut worst = 0;
    for falloff in [4.0f32, 0.5, 0.0, 25.0] {
        let u = RoadBlendUniforms::new(falloff);
        let b = Rgba8 {
            data: &base,
            width: w,
            height: h,
        };
        let d = Rgba8 {
            data: &detail,
            width: dw,
            height: dh,
        };
        let got = gpu.render(b, d, &edge, &u).expect("gpu render");
        let mut want = vec![0u8; base.len()];
        blend_cpu(b, d, &edge, &u, &mut want).expect("cpu blend");
        assert_eq!(got.len(), want.len());
        let mut over = 0;
        for (a, b) in want.iter().zip(&got) {
            let diff = a.abs_diff(*b);
            worst = worst.max(diff);
            if diff > TOLERANCE {
                over += 1;
            }
        }
        assert_eq!(
            over, 0,
            "falloff {falloff}: {over} channels differ by more than {TOLERANCE}/255"
        );
    }
    eprintln!("max road-blend GPU-vs-CPU channel difference: {worst}/255");
}

#[test]
fn bad_sizes_are_errors_not_panics() {
    let Some(mut gpu) = gpu() else { return };
    let u = RoadBlendUniforms::new(1.0);
    let px = [0u8; 16];
    let ok = Rgba8 {
        data: &px,
        width: 2,
        height: 2,
    };
    let empty = Rgba8 {
        data: &[],
        width: 0,
        height: 0,
    };
    assert!(matches!(
        gpu.render(empty, ok, &[], &u),
        Err(HostError::BadSize { .. })
    ));
    assert!(matches!(
        gpu.render(ok, ok, &[0.0; 3], &u),
        Err(HostError::CanvasSize { .. })
    ));
}
