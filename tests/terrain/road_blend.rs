//! The road blend (eq. 12): the CPU reference's math. (Its shipped WGSL is
//! validated and translated in `examples/wgpu_host/tests/wgsl/road_blend.rs`,
//! and the GPU runs it against the CPU in
//! `examples/wgpu_host/tests/gpu_matches_cpu.rs`.)

use diegetic::terrain::{
    Rgba8, RoadBlendUniforms, TerrainError, blend_cpu, edge_alpha, lerp_rgba8,
};

#[test]
fn alpha_is_one_on_the_core_zero_at_the_edge_and_smooth_between() {
    let falloff = 0.8;
    assert_eq!(edge_alpha(-5.0, falloff), 1.0);
    assert_eq!(edge_alpha(-0.8, falloff), 1.0);
    assert_eq!(edge_alpha(0.0, falloff), 0.0);
    assert_eq!(edge_alpha(3.0, falloff), 0.0);
    assert!((edge_alpha(-0.4, falloff) - 0.5).abs() < 1e-6);
    let mut prev = 1.0;
    for k in 0..=100 {
        let a = edge_alpha(-0.8 + 0.008 * k as f32, falloff);
        assert!(a <= prev + 1e-7, "monotone");
        prev = a;
    }
    // Smoothstep: flat at both ends of the falloff.
    let slope = |e: f32| (edge_alpha(e + 1e-3, falloff) - edge_alpha(e - 1e-3, falloff)) / 2e-3;
    assert!(slope(-0.799).abs() < 0.01 && slope(-0.001).abs() < 0.01);
    // Hard edge and bad input.
    for bad in [0.0, -1.0, f32::NAN] {
        assert_eq!(edge_alpha(-1e-3, bad), 1.0);
        assert_eq!(edge_alpha(1e-3, bad), 0.0);
    }
    assert_eq!(edge_alpha(f32::NAN, falloff), 0.0);
}

#[test]
fn lerp_is_eq_12() {
    let (b, d) = ([200, 100, 0, 255], [0, 100, 250, 255]);
    assert_eq!(lerp_rgba8(b, d, 0.0), b);
    assert_eq!(lerp_rgba8(b, d, 1.0), d);
    assert_eq!(lerp_rgba8(b, d, 0.5), [100, 100, 125, 255]);
    assert_eq!(lerp_rgba8(b, d, f32::NAN), b);
}

fn img(data: &[u8], width: u32, height: u32) -> Rgba8<'_> {
    Rgba8 {
        data,
        width,
        height,
    }
}

#[test]
fn blend_cpu_tiles_detail_and_checks_sizes() {
    let base = vec![10u8; 4 * 4 * 4];
    let detail: Vec<u8> = (0..2 * 2 * 4).map(|k| (k * 15) as u8).collect();
    let edge: Vec<f32> = (0..16)
        .map(|k| if k % 2 == 0 { -10.0 } else { 10.0 })
        .collect();
    let u = RoadBlendUniforms::new(1.0);
    let mut out = vec![0u8; 64];
    blend_cpu(img(&base, 4, 4), img(&detail, 2, 2), &edge, &u, &mut out).expect("blend");
    for k in 0..16usize {
        let (x, y) = (k % 4, k / 4);
        let want = if k % 2 == 0 {
            let d = ((y % 2) * 2 + x % 2) * 4;
            [detail[d], detail[d + 1], detail[d + 2], detail[d + 3]]
        } else {
            [10; 4]
        };
        assert_eq!(&out[k * 4..k * 4 + 4], &want, "texel {k}");
    }
    assert!(matches!(
        blend_cpu(
            img(&base, 4, 4),
            img(&detail, 2, 2),
            &edge[..3],
            &u,
            &mut out
        ),
        Err(TerrainError::LengthMismatch { .. })
    ));
    assert!(matches!(
        blend_cpu(img(&base, 4, 4), img(&[], 0, 0), &edge, &u, &mut out),
        Err(TerrainError::TooSmall { .. })
    ));
}
