//! Properties of the CRT UV warp, the mapping input and picture share.

use diegetic::Size;
use diegetic::effects::{Crt, CrtFrame, Displacement, Freeze};
use diegetic::glam::Vec2;
use proptest::prelude::*;

const CANVAS: Size = Size::new(640.0, 480.0);

fn curved(k: f32) -> Crt {
    Crt {
        curvature: k,
        ..Crt::off()
    }
}

fn displaced(seed: u32) -> Crt {
    Crt {
        seed,
        displacement: Displacement {
            amplitude: 0.08,
            rate: 5.0,
            band_height: 0.1,
            probability: 0.6,
        },
        ..Crt::off()
    }
}

proptest! {
    #[test]
    fn off_is_the_identity(x in 0.0f32..1.0, y in 0.0f32..1.0, t in -100.0f32..100.0) {
        let w = Crt::off().warp(Vec2::new(x, y), t, CANVAS);
        let w = w.expect("no border without curvature");
        prop_assert!((w - Vec2::new(x, y)).abs().max_element() < 1e-6, "{w:?}");
    }

    #[test]
    fn curvature_is_monotonic_along_both_axes(k in 0.01f32..1.0, a in 0.0f32..0.999, step in 0.0005f32..0.01) {
        let f = curved(k).frame(0.0, CANVAS);
        let b = (a + step).min(1.0);
        for (p, q) in [
            (Vec2::new(a, 0.5), Vec2::new(b, 0.5)),
            (Vec2::new(0.5, a), Vec2::new(0.5, b)),
        ] {
            if let (Some(wp), Some(wq)) = (f.warp(p), f.warp(q)) {
                prop_assert!(wq.x > wp.x || wq.y > wp.y, "k={k} {p:?}->{wp:?} {q:?}->{wq:?}");
            }
        }
    }

    #[test]
    fn same_time_and_seed_give_the_same_warp(seed in any::<u32>(), t in 0.0f32..50.0, x in 0.0f32..1.0, y in 0.0f32..1.0) {
        let d = Vec2::new(x, y);
        let a = Crt::broken_tv();
        let b = Crt { seed, ..a };
        prop_assert_eq!(a.warp(d, t, CANVAS), a.warp(d, t, CANVAS));
        prop_assert_eq!(b.warp(d, t, CANVAS), b.warp(d, t, CANVAS));
    }

    #[test]
    fn unwarp_inverts_the_continuous_warp(k in 0.0f32..0.5, x in 0.15f32..0.85, y in 0.15f32..0.85, t in 0.0f32..10.0) {
        let crt = Crt { curvature: k, ..displaced(3) };
        let f = crt.frame(t, CANVAS);
        let target = Vec2::new(x, y);
        if let Some(d) = f.unwarp(target) {
            let w = f.warp(d).expect("unwarp returns points on the picture");
            prop_assert!((w - target).abs().max_element() < 1e-4, "{target:?} -> {d:?} -> {w:?}");
        }
    }
}

#[test]
fn curvature_keeps_the_centre_and_blacks_out_the_corners() {
    for k in [0.1, 0.3, 0.8] {
        let f = curved(k).frame(0.0, CANVAS);
        assert_eq!(f.warp(Vec2::splat(0.5)), Some(Vec2::splat(0.5)));
        for corner in [
            Vec2::ZERO,
            Vec2::X,
            Vec2::Y,
            Vec2::ONE,
            Vec2::new(0.02, 0.03),
        ] {
            assert_eq!(f.warp(corner), None, "k={k} corner {corner:?}");
        }
        // Mid-edges of the tube are outside the picture too (the picture is
        // magnified), but points well inside are not.
        assert_eq!(f.warp(Vec2::new(0.0, 0.5)), None);
        assert!(f.warp(Vec2::new(0.3, 0.6)).is_some());
    }
}

#[test]
fn outside_the_tube_is_none() {
    let f = Crt::broken_tv().frame(1.0, CANVAS);
    for d in [
        Vec2::new(-0.1, 0.5),
        Vec2::new(0.5, 1.2),
        Vec2::NAN,
        Vec2::INFINITY,
    ] {
        assert_eq!(f.warp(d), None, "{d:?}");
    }
}

#[test]
fn pixelation_snaps_to_block_centres() {
    let crt = Crt {
        pixel_size: 8.0,
        ..Crt::off()
    };
    let f = crt.frame(0.0, CANVAS);
    for (x, y) in [(0.2, 0.1), (3.0, 9.5), (17.9, 100.2), (639.9, 479.9)] {
        let d = Vec2::new(x / CANVAS.width, y / CANVAS.height);
        let w = f.warp(d).expect("inside") * CANVAS.to_vec2();
        let centre = ((Vec2::new(x, y) / 8.0).floor() + 0.5) * 8.0;
        assert!(
            (w - centre).abs().max_element() < 1e-3,
            "{x},{y}: {w:?} vs {centre:?}"
        );
    }
}

#[test]
fn displacement_shifts_whole_bands_and_changes_over_time() {
    let crt = displaced(11);
    let mut shifted_bands = 0;
    let mut epochs_differ = false;
    for t in [0.0f32, 0.2, 0.4, 0.6] {
        let f = crt.frame(t, CANVAS);
        let g = crt.frame(t + 0.2, CANVAS);
        for band in 0..10 {
            let v = (band as f32 + 0.5) / 10.0;
            let a = f
                .warp(Vec2::new(0.5, v))
                .expect("centre column stays on the picture");
            let b = f.warp(Vec2::new(0.5, v + 0.04)).expect("same band");
            assert!((a.x - b.x).abs() < 1e-6, "one shift per band");
            assert!((a.y - v).abs() < 1e-6, "displacement is horizontal only");
            if (a.x - 0.5).abs() > 1e-4 {
                shifted_bands += 1;
            }
            if g.warp(Vec2::new(0.5, v)) != Some(a) {
                epochs_differ = true;
            }
        }
    }
    assert!(shifted_bands > 5, "{shifted_bands}");
    assert!(epochs_differ);
    // Another seed picks other bands.
    let other = displaced(12).frame(0.0, CANVAS);
    let this = crt.frame(0.0, CANVAS);
    let differs = (0..10).any(|b| {
        let d = Vec2::new(0.5, (b as f32 + 0.5) / 10.0);
        other.warp(d) != this.warp(d)
    });
    assert!(differs);
}

#[test]
fn freeze_holds_the_frame_from_its_start() {
    let crt = Crt {
        freeze: Freeze {
            period: 2.0,
            duty: 0.25,
        },
        ..displaced(5)
    };
    // Cycle [2, 4): runs on [2, 3.5), frozen on [3.5, 4).
    let running = crt.frame(3.0, CANVAS);
    assert!(!running.is_frozen());
    assert_eq!(running.effective_time(), 3.0);
    let start = crt.frame(3.5, CANVAS);
    let later = crt.frame(3.9, CANVAS);
    assert!(start.is_frozen() && later.is_frozen());
    assert_eq!(later.effective_time(), 3.5);
    assert_eq!(later.time(), 3.9);
    // The warp during the freeze is the warp of the held frame, everywhere.
    let unfrozen_at_start = displaced(5).frame(3.5, CANVAS);
    for i in 0..50 {
        let d = Vec2::new(0.5, i as f32 / 50.0 + 0.01);
        assert_eq!(later.warp(d), unfrozen_at_start.warp(d));
    }
    assert!(!crt.frame(4.0, CANVAS).is_frozen());
}

#[test]
fn garbage_parameters_do_not_panic() {
    let crt = Crt {
        curvature: f32::NAN,
        pixel_size: f32::INFINITY,
        vignette: -3.0,
        displacement: Displacement {
            amplitude: f32::NAN,
            rate: f32::NEG_INFINITY,
            band_height: -1.0,
            probability: 9.0,
        },
        freeze: Freeze {
            period: f32::NAN,
            duty: 2.0,
        },
        ..Crt::broken_tv()
    };
    for t in [f32::NAN, -1e30, 0.0, 1e30] {
        for size in [Size::ZERO, Size::new(f32::NAN, -4.0), CANVAS] {
            let f = crt.frame(t, size);
            let _ = f.warp(Vec2::splat(0.5));
            let _ = f.unwarp(Vec2::splat(0.5));
        }
    }
}

#[test]
fn a_huge_displayed_uv_is_on_the_border_not_nan() {
    // |q|² overflows to infinity; with no curvature 0 · ∞ is NaN, which
    // must count as off the picture rather than come out as a UV.
    for crt in [Crt::off(), Crt::subtle(), Crt::broken_tv()] {
        let frame = CrtFrame::new(&crt, 1.0, Size::new(64.0, 48.0));
        for uv in [
            Vec2::new(1.1e27, 0.16),
            Vec2::new(-3.2e37, 0.62),
            Vec2::new(0.5, 3e38),
            Vec2::new(f32::MAX, f32::MAX),
        ] {
            assert_eq!(frame.warp(uv), None, "{crt:?} at {uv:?}");
            assert!(frame.unwarp(uv).is_none_or(|d| d.is_finite()));
        }
    }
}
