//! The CPU reference: it shows, at every displayed pixel, the canvas at the
//! warp of that pixel; it is deterministic and refuses bad buffers.

use diegetic::effects::{
    CanvasRef, Crt, CrtError, Displacement, Noise, Stripes, render_cpu, render_cpu_parallel,
};
use diegetic::glam::Vec2;
use diegetic::testing::golden::Golden;
use diegetic::{Canvas, Size};
use std::path::PathBuf;

const CELL: u32 = 16;

/// Opaque premultiplied RGBA8 test pattern: 16-texel cells of distinct colours.
fn cells(w: u32, h: u32) -> Vec<u8> {
    let mut px = Vec::with_capacity((w * h * 4) as usize);
    for y in 0..h {
        for x in 0..w {
            px.extend_from_slice(&cell_colour(x / CELL, y / CELL));
        }
    }
    px
}

fn cell_colour(cx: u32, cy: u32) -> [u8; 4] {
    [
        (cx * 37 % 256) as u8,
        (cy * 53 % 256) as u8,
        ((cx + cy) * 29 % 256) as u8,
        255,
    ]
}

fn render(crt: &Crt, t: f32, src: &[u8], w: u32, h: u32, ow: u32, oh: u32) -> Vec<u8> {
    let canvas = CanvasRef::new(src, w, h).expect("valid canvas");
    let frame = crt.frame(t, Size::new(w as f32, h as f32));
    let mut out = vec![0; (ow * oh * 4) as usize];
    render_cpu(&frame, canvas, &mut out, ow, oh).expect("valid output");
    out
}

#[test]
fn off_reproduces_an_opaque_canvas_exactly() {
    let (w, h) = (200, 120);
    let src = cells(w, h);
    let out = render(&Crt::off(), 3.0, &src, w, h, w, h);
    assert!(out == src, "Crt::off() changed the picture");
}

#[test]
fn every_pixel_shows_the_canvas_at_its_warp() {
    let (w, h) = (320, 240);
    let (ow, oh) = (400, 300);
    let src = cells(w, h);
    let crt = Crt {
        curvature: 0.35,
        displacement: Displacement {
            amplitude: 0.06,
            rate: 3.0,
            band_height: 0.1,
            probability: 0.5,
        },
        ..Crt::off()
    };
    for t in [0.0f32, 0.7, 2.2] {
        let out = render(&crt, t, &src, w, h, ow, oh);
        let frame = crt.frame(t, Size::new(w as f32, h as f32));
        // The same tube without displacement: where the curved point is, to
        // stay off the anti-aliased rim.
        let tube = Crt {
            curvature: 0.35,
            ..Crt::off()
        }
        .frame(t, Size::new(w as f32, h as f32));
        let near_edge = |p: Vec2| p.x.min(1.0 - p.x).min(p.y.min(1.0 - p.y)) < 0.02;
        let (mut checked, mut black) = (0, 0);
        for y in 0..oh {
            for x in 0..ow {
                let d = Vec2::new((x as f32 + 0.5) / ow as f32, (y as f32 + 0.5) / oh as f32);
                let i = ((y * ow + x) * 4) as usize;
                let got = &out[i..i + 4];
                let Some(uv) = frame.warp(d) else {
                    assert_eq!(got, [0, 0, 0, 255], "border is black at {x},{y}");
                    black += 1;
                    continue;
                };
                let p = uv * Vec2::new(w as f32, h as f32);
                let inner =
                    |v: f32| (v % CELL as f32) > 1.5 && (v % CELL as f32) < CELL as f32 - 1.5;
                let rim = near_edge(uv) || tube.warp(d).is_none_or(near_edge);
                if inner(p.x) && inner(p.y) && !rim {
                    let want = cell_colour(p.x as u32 / CELL, p.y as u32 / CELL);
                    assert_eq!(got, want, "pixel {x},{y} at t={t}: warp {uv:?}");
                    checked += 1;
                }
            }
        }
        assert!(checked > (ow * oh / 4) as usize, "{checked}");
        assert!(black > 1000, "{black}");
    }
}

#[test]
fn same_inputs_same_picture_and_time_animates_it() {
    let (w, h) = (96, 72);
    let src = cells(w, h);
    let crt = Crt::broken_tv();
    let a = render(&crt, 1.3, &src, w, h, w, h);
    assert_eq!(a, render(&crt, 1.3, &src, w, h, w, h));
    assert_ne!(a, render(&crt, 1.4, &src, w, h, w, h));
    assert!(a.chunks_exact(4).all(|p| p[3] == 255), "output is opaque");
}

#[test]
fn stripes_and_noise_darken_and_vary_the_picture() {
    let (w, h) = (64, 64);
    let src = vec![200u8; (w * h * 4) as usize];
    let striped = Crt {
        stripes: Stripes {
            count: 8.0,
            intensity: 1.0,
            ..Stripes::default()
        },
        ..Crt::off()
    };
    let out = render(&striped, 0.0, &src, w, h, w, h);
    let row_red = |y: u32| out[(y * w * 4) as usize];
    // 8 stripes of 8 rows: dark at the boundaries, full in the middle.
    assert!(row_red(0) < 60, "{}", row_red(0));
    assert!(row_red(4) > 190, "{}", row_red(4));
    let noisy = Crt {
        noise: Noise {
            amount: 0.5,
            rate: 10.0,
            ..Noise::default()
        },
        ..Crt::off()
    };
    let a = render(&noisy, 0.0, &src, w, h, w, h);
    let b = render(&noisy, 0.15, &src, w, h, w, h);
    let distinct: std::collections::BTreeSet<u8> = a.chunks_exact(4).map(|p| p[0]).collect();
    assert!(distinct.len() > 50, "grain varies per pixel");
    assert_ne!(a, b, "grain changes with the frame");
}

#[test]
fn bad_buffers_are_errors() {
    let src = cells(16, 16);
    let frame = Crt::subtle().frame(0.0, Size::new(16.0, 16.0));
    assert_eq!(
        CanvasRef::new(&src, 0, 16).err(),
        Some(CrtError::EmptyCanvas)
    );
    assert!(matches!(
        CanvasRef::new(&src[1..], 16, 16),
        Err(CrtError::BufferSize { .. })
    ));
    let canvas = CanvasRef::new(&src, 16, 16).expect("valid");
    let mut out = vec![0; 10];
    assert!(matches!(
        render_cpu(&frame, canvas, &mut out, 4, 4),
        Err(CrtError::BufferSize {
            expected: 64,
            actual: 10
        })
    ));
    let other = Crt::subtle().frame(0.0, Size::new(8.0, 8.0));
    let mut out = vec![0; 64];
    assert!(matches!(
        render_cpu(&other, canvas, &mut out, 4, 4),
        Err(CrtError::CanvasMismatch { .. })
    ));
    assert_eq!(render_cpu(&frame, canvas, &mut [], 0, 0), Ok(()));
}

#[test]
fn the_parallel_render_gives_the_same_bytes_on_any_thread_count() {
    let (w, h) = (96, 64);
    let src = cells(w, h);
    let canvas = CanvasRef::new(&src, w, h).expect("valid");
    for (ow, oh) in [(120, 90), (33, 7), (5, 1)] {
        let frame = Crt::broken_tv().frame(1.75, Size::new(w as f32, h as f32));
        let serial = render(&Crt::broken_tv(), 1.75, &src, w, h, ow, oh);
        for threads in [0, 1, 2, 3, 7, 64] {
            let mut out = vec![7; (ow * oh * 4) as usize];
            render_cpu_parallel(&frame, canvas, &mut out, ow, oh, threads).expect("valid output");
            assert!(
                out == serial,
                "{ow}×{oh} on {threads} threads differs from the serial render"
            );
        }
    }
    // The same errors as the serial render.
    let frame = Crt::subtle().frame(0.0, Size::new(w as f32, h as f32));
    assert!(matches!(
        render_cpu_parallel(&frame, canvas, &mut [0; 10], 4, 4, 4),
        Err(CrtError::BufferSize {
            expected: 64,
            actual: 10
        })
    ));
    let other = Crt::subtle().frame(0.0, Size::new(8.0, 8.0));
    assert!(matches!(
        render_cpu_parallel(&other, canvas, &mut [0; 64], 4, 4, 4),
        Err(CrtError::CanvasMismatch { .. })
    ));
    assert_eq!(
        render_cpu_parallel(&frame, canvas, &mut [], 0, 0, 4),
        Ok(())
    );
}

/// A small golden picture of the combined effect; bless with `DIEGETIC_BLESS=1`.
/// Channels may differ by 1 (the effect's float maths may round differently
/// across machines).
#[test]
fn broken_tv_golden() {
    let (w, h) = (96, 72);
    let out = render(&Crt::broken_tv(), 1.3, &cells(w, h), w, h, w, h);
    let mut actual = Canvas::new(w, h).expect("size");
    actual.pixels_mut().copy_from_slice(&out);
    Golden::new(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden/effects_broken_tv.png"),
    )
    .with_tolerance(1)
    .assert(&actual);
}
