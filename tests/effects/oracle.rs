//! A frozen copy of the scalar CPU reference as it was before the row kernel
//! (src/effects/cpu.rs, warp.rs, noise.rs at 93efa9b), restated over the
//! public [`CrtUniforms`] (which carry every value of the frame the render
//! reads), and property tests that the library's fast path gives the same
//! bytes for every input. The fast path reorders nothing that reaches the
//! output, so any difference here is a bug there, however small.
//!
//! Keep this file as it is: it is the definition the optimised code is held to.

use diegetic::Size;
use diegetic::effects::{
    CanvasRef, Crt, CrtUniforms, Displacement, Freeze, Noise, StripeDirection, Stripes, render_cpu,
    render_cpu_parallel,
};
use proptest::prelude::*;

const SALT_GRAIN: u32 = 0x9e37_79b9;
const SALT_BANDS: u32 = 0x85eb_ca6b;

fn pcg(v: u32) -> u32 {
    let state = v.wrapping_mul(747_796_405).wrapping_add(2_891_336_453);
    let word = ((state >> ((state >> 28) + 4)) ^ state).wrapping_mul(277_803_737);
    (word >> 22) ^ word
}

fn hash3(a: u32, b: u32, c: u32) -> u32 {
    pcg(a ^ pcg(b ^ pcg(c)))
}

fn unit_f32(h: u32) -> f32 {
    (h >> 8) as f32 * (1.0 / 16_777_216.0)
}

fn edge_distance(x: f32, y: f32) -> f32 {
    x.min(1.0 - x).min(y.min(1.0 - y))
}

fn lerp(a: f32, b: f32, t: f32) -> f32 {
    a + (b - a) * t
}

fn unorm(b: u8) -> f32 {
    f32::from(b) / 255.0
}

fn quantise(c: f32) -> u8 {
    (c.clamp(0.0, 1.0) * 255.0 + 0.5) as u8
}

struct Warped {
    curved: (f32, f32),
    displaced: (f32, f32),
    source: (f32, f32),
}

/// `CrtFrame::band_shift`.
fn band_shift(u: &CrtUniforms, v: f32) -> f32 {
    let [amplitude, band_count, probability, _] = u.displacement;
    if band_count <= 0.0 {
        return 0.0;
    }
    let band = (v * band_count).floor().clamp(0.0, band_count - 1.0) as u32;
    let h = hash3(band, u.counters[2], u.counters[0] ^ SALT_BANDS);
    if unit_f32(h) < probability {
        amplitude * (unit_f32(pcg(h)) * 2.0 - 1.0)
    } else {
        0.0
    }
}

/// `CrtFrame::snap`.
fn snap(u: &CrtUniforms, c: f32, size: f32, inv_size: f32) -> f32 {
    let t = ((c * size * u.warp[2]).floor() + 0.5) * u.warp[1];
    t.clamp(0.5, size - 0.5) * inv_size
}

/// `CrtFrame::warp_parts_shifted`.
fn warp(u: &CrtUniforms, dx: f32, dy: f32, shift: f32) -> Option<Warped> {
    if !(dx.is_finite() && dy.is_finite()) {
        return None;
    }
    let k = u.warp[0];
    let qx = dx * 2.0 - 1.0;
    let qy = dy * 2.0 - 1.0;
    let s = 1.0 + k * (qx * qx + qy * qy);
    let cx = qx * s * 0.5 + 0.5;
    let cy = qy * s * 0.5 + 0.5;
    let on_picture = edge_distance(cx, cy) > 0.0;
    if !on_picture {
        return None;
    }
    let px = cx + shift;
    let on_picture = edge_distance(px, cy) > 0.0;
    if !on_picture {
        return None;
    }
    let (sx, sy) = if u.warp[1] > 0.0 {
        (
            snap(u, px, u.canvas[0], u.canvas[2]),
            snap(u, cy, u.canvas[1], u.canvas[3]),
        )
    } else {
        (px, cy)
    };
    Some(Warped {
        curved: (cx, cy),
        displaced: (px, cy),
        source: (sx, sy),
    })
}

fn texel(px: &[u8], w: u32, h: u32, x: i32, y: i32) -> [f32; 3] {
    let x = u32::try_from(x).unwrap_or(0).min(w - 1) as usize;
    let y = u32::try_from(y).unwrap_or(0).min(h - 1) as usize;
    let i = (y * w as usize + x) * 4;
    [unorm(px[i]), unorm(px[i + 1]), unorm(px[i + 2])]
}

fn bilinear(px: &[u8], w: u32, h: u32, uv_x: f32, uv_y: f32) -> [f32; 3] {
    let fx0 = uv_x * w as f32 - 0.5;
    let fy0 = uv_y * h as f32 - 0.5;
    let fx = fx0.floor();
    let fy = fy0.floor();
    let tx = fx0 - fx;
    let ty = fy0 - fy;
    let x0 = fx as i32;
    let y0 = fy as i32;
    let c00 = texel(px, w, h, x0, y0);
    let c10 = texel(px, w, h, x0 + 1, y0);
    let c01 = texel(px, w, h, x0, y0 + 1);
    let c11 = texel(px, w, h, x0 + 1, y0 + 1);
    let mut out = [0.0; 3];
    for (i, o) in out.iter_mut().enumerate() {
        let top = lerp(c00[i], c10[i], tx);
        let bottom = lerp(c01[i], c11[i], tx);
        *o = lerp(top, bottom, ty);
    }
    out
}

/// The old `render_cpu` for the frame behind `u` (built for `ow × oh`).
pub fn render(u: &CrtUniforms, canvas: &[u8], cw: u32, ch: u32, ow: u32, oh: u32) -> Vec<u8> {
    let mut out = vec![0u8; (ow * oh * 4) as usize];
    let grain_key = pcg(u.counters[0] ^ SALT_GRAIN);
    for y in 0..oh {
        let dy = (y as f32 + 0.5) * u.output[1];
        let mut t = dy - u.noise[2];
        t -= t.floor();
        let mut bar = 4.0 * t * (1.0 - t);
        bar *= bar;
        bar *= bar;
        bar *= bar;
        bar *= bar;
        let shift = band_shift(u, dy);
        for x in 0..ow {
            let dx = (x as f32 + 0.5) * u.output[0];
            let rgb = match warp(u, dx, dy, shift) {
                None => [0.0; 3],
                Some(w) => {
                    let sharp = u.output[2];
                    let mask = (edge_distance(w.curved.0, w.curved.1) * sharp).clamp(0.0, 1.0)
                        * (edge_distance(w.displaced.0, w.displaced.1) * sharp).clamp(0.0, 1.0);
                    let mut col = bilinear(canvas, cw, ch, w.source.0, w.source.1);
                    let [count, intensity, phase, vertical] = u.stripes;
                    let along = if vertical > 0.5 {
                        w.curved.0
                    } else {
                        w.curved.1
                    };
                    let mut f = along * count + phase;
                    f -= f.floor();
                    let stripe = 1.0 - intensity * (1.0 - 4.0 * f * (1.0 - f));
                    let n = unit_f32(hash3(x, y, u.counters[1] ^ grain_key));
                    let [amount, interference, _, _] = u.noise;
                    let glow = interference * bar * (0.5 + 0.5 * n);
                    let (cx, cy) = w.curved;
                    let e = 16.0 * cx * (1.0 - cx) * cy * (1.0 - cy);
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
            };
            let i = ((y * ow + x) * 4) as usize;
            out[i] = quantise(rgb[0]);
            out[i + 1] = quantise(rgb[1]);
            out[i + 2] = quantise(rgb[2]);
            out[i + 3] = 255;
        }
    }
    out
}

/// A float parameter: ordinary values of its range, edges, and the
/// out-of-range values the frame clamps (NaN, infinities, negatives, huge).
fn param(lo: f32, hi: f32) -> impl Strategy<Value = f32> {
    prop_oneof![
        6 => lo..=hi,
        1 => Just(0.0f32),
        1 => Just(hi),
        1 => prop_oneof![
            Just(f32::NAN),
            Just(f32::INFINITY),
            Just(f32::NEG_INFINITY),
            Just(-1.0f32),
            Just(1e9f32),
            -10.0f32..100.0,
        ],
    ]
}

fn crt() -> impl Strategy<Value = Crt> {
    let noise = (
        param(0.0, 1.0),
        param(0.0, 60.0),
        param(0.0, 1.0),
        param(-2.0, 2.0),
    )
        .prop_map(|(amount, rate, interference, roll_speed)| Noise {
            amount,
            rate,
            interference,
            roll_speed,
        });
    let stripes = (
        param(0.0, 400.0),
        any::<bool>(),
        param(0.0, 1.0),
        param(-5.0, 5.0),
    )
        .prop_map(|(count, vertical, intensity, speed)| Stripes {
            count,
            direction: if vertical {
                StripeDirection::Vertical
            } else {
                StripeDirection::Horizontal
            },
            intensity,
            speed,
        });
    let displacement = (
        param(0.0, 0.5),
        param(0.0, 20.0),
        param(0.0, 0.5),
        param(0.0, 1.0),
    )
        .prop_map(|(amplitude, rate, band_height, probability)| Displacement {
            amplitude,
            rate,
            band_height,
            probability,
        });
    let freeze =
        (param(0.0, 5.0), param(0.0, 1.0)).prop_map(|(period, duty)| Freeze { period, duty });
    (
        any::<u32>(),
        prop_oneof![Just(0.0f32), param(0.0, 0.6), param(0.0, 2.0), Just(5.0f32)],
        prop_oneof![Just(0.0f32), param(0.0, 12.0), Just(1.5f32), Just(3.0f32)],
        noise,
        stripes,
        displacement,
        freeze,
        param(0.0, 1.0),
    )
        .prop_map(
            |(seed, curvature, pixel_size, noise, stripes, displacement, freeze, vignette)| Crt {
                seed,
                curvature,
                pixel_size,
                noise,
                stripes,
                displacement,
                freeze,
                vignette,
            },
        )
}

fn time() -> impl Strategy<Value = f32> {
    prop_oneof![
        8 => -50.0f32..200.0,
        1 => Just(0.0f32),
        1 => prop_oneof![Just(f32::NAN), Just(1e7f32), Just(-1e7f32)],
    ]
}

/// A canvas of `w × h` texels and random bytes, and an output size.
fn case() -> impl Strategy<Value = (u32, u32, Vec<u8>, u32, u32)> {
    let side = || prop_oneof![3 => 1u32..=40, 1 => Just(1u32), 1 => 41u32..=90];
    (side(), side(), side(), side()).prop_flat_map(|(w, h, ow, oh)| {
        (
            Just(w),
            Just(h),
            proptest::collection::vec(any::<u8>(), (w * h * 4) as usize),
            Just(ow),
            Just(oh),
        )
    })
}

/// Every byte from the library's render and the oracle's, the first
/// difference reported.
fn compare(
    crt: &Crt,
    t: f32,
    case: &(u32, u32, Vec<u8>, u32, u32),
    threads: usize,
) -> Result<(), String> {
    let (w, h, src, ow, oh) = case;
    let (w, h, ow, oh) = (*w, *h, *ow, *oh);
    let canvas = CanvasRef::new(src, w, h).map_err(|e| e.to_string())?;
    let frame = crt.frame(t, Size::new(w as f32, h as f32));
    let mut got = vec![7u8; (ow * oh * 4) as usize];
    if threads == 1 {
        render_cpu(&frame, canvas, &mut got, ow, oh).map_err(|e| e.to_string())?;
    } else {
        render_cpu_parallel(&frame, canvas, &mut got, ow, oh, threads)
            .map_err(|e| e.to_string())?;
    }
    let want = render(&CrtUniforms::new(&frame, ow, oh), src, w, h, ow, oh);
    match got.iter().zip(&want).position(|(a, b)| a != b) {
        None => Ok(()),
        Some(i) => {
            let p = i / 4;
            Err(format!(
                "{w}×{h} → {ow}×{oh} at t={t}: pixel ({}, {}) channel {} is {} (oracle {})",
                p % ow as usize,
                p / ow as usize,
                i % 4,
                got[i],
                want[i]
            ))
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    #[test]
    fn the_render_is_byte_identical_to_the_scalar_oracle(crt in crt(), t in time(), case in case()) {
        if let Err(e) = compare(&crt, t, &case, 1) {
            return Err(TestCaseError::fail(format!("{e}\n{crt:?}")));
        }
    }

    #[test]
    fn the_parallel_render_is_byte_identical_to_the_scalar_oracle(crt in crt(), t in time(), case in case(), threads in 2usize..5) {
        if let Err(e) = compare(&crt, t, &case, threads) {
            return Err(TestCaseError::fail(format!("{e}\n{crt:?}")));
        }
    }
}

/// The presets on bigger pictures (a whole row of chunks, the border and the
/// rim at full resolution), scaled both ways.
#[test]
fn the_presets_are_byte_identical_to_the_scalar_oracle() {
    let (w, h) = (203, 157);
    let src: Vec<u8> = (0..w * h)
        .flat_map(|i| {
            let v = pcg(i);
            [v as u8, (v >> 8) as u8, (v >> 16) as u8, (v >> 24) as u8]
        })
        .collect();
    let mut presets: Vec<Crt> = Crt::paper_steps().iter().map(|(_, c)| *c).collect();
    presets.extend([Crt::off(), Crt::subtle()]);
    for crt in presets {
        for (ow, oh) in [(w, h), (256, 192), (97, 131)] {
            for t in [0.0f32, 1.3, 3.9, 17.25] {
                let case = (w, h, src.clone(), ow, oh);
                if let Err(e) = compare(&crt, t, &case, 1) {
                    panic!("{e}\n{crt:?}");
                }
            }
        }
    }
}
