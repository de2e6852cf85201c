//! Interaction through the effect: a pointer aimed at where a button is
//! *displayed* lands on that button once the hit UV goes through the warp, and
//! misses (or hits a neighbour) if the warp is left out of the input path.
//!
//! The pointer is the displayed UV a ray hits on the tube's mesh; the ray →
//! UV step (`surface`) and `Panel` are tested where they live.

use diegetic::effects::{Crt, CrtFrame, Displacement};
use diegetic::glam::Vec2;
use diegetic::{Rect, Size};

const CANVAS: Size = Size::new(640.0, 480.0);

/// A 5×4 grid of 48×40-texel buttons spread over the canvas, in texels.
fn buttons() -> Vec<Rect> {
    let mut out = Vec::new();
    for row in 0..4 {
        for col in 0..5 {
            let x = 40.0 + col as f32 * 124.0;
            let y = 40.0 + row as f32 * 112.0;
            out.push(Rect::new(x, y, 48.0, 40.0));
        }
    }
    out
}

/// The button under canvas UV `uv`, by index.
fn hit(buttons: &[Rect], uv: Vec2) -> Option<usize> {
    let p = uv * CANVAS.to_vec2();
    buttons
        .iter()
        .position(|b| p.x >= b.min.x && p.x < b.max.x && p.y >= b.min.y && p.y < b.max.y)
}

struct Outcome {
    visible: usize,
    hits_with_warp: usize,
    hits_without_warp: usize,
    /// Buttons whose displayed centre misses them (or hits a neighbour) without the warp.
    missed_without_warp: Vec<usize>,
}

fn aim_at_every_button(frame: &CrtFrame) -> Outcome {
    let buttons = buttons();
    let mut o = Outcome {
        visible: 0,
        hits_with_warp: 0,
        hits_without_warp: 0,
        missed_without_warp: Vec::new(),
    };
    for (i, b) in buttons.iter().enumerate() {
        let centre = b.center() / CANVAS.to_vec2();
        // Where the user sees the button's centre on the tube.
        let Some(displayed) = frame.unwarp(centre) else {
            continue;
        };
        o.visible += 1;
        let with = frame.warp(displayed).and_then(|uv| hit(&buttons, uv));
        assert_eq!(with, Some(i), "button {i}: displayed at {displayed:?}");
        o.hits_with_warp += 1;
        if hit(&buttons, displayed) == Some(i) {
            o.hits_without_warp += 1;
        } else {
            o.missed_without_warp.push(i);
        }
    }
    o
}

#[test]
fn strong_curvature_clicks_land_on_the_displayed_button() {
    let crt = Crt {
        curvature: 0.45,
        pixel_size: 4.0,
        ..Crt::off()
    };
    let o = aim_at_every_button(&crt.frame(0.0, CANVAS));
    assert_eq!(o.visible, 20, "every button is on the tube");
    assert_eq!(o.hits_with_warp, 20);
    // Without the warp, only buttons near the centre of the tube still work;
    // the side columns, where curvature moves the picture most, all miss.
    assert!(
        o.hits_without_warp <= 8,
        "{} still hit without warp",
        o.hits_without_warp
    );
    for ring in [0, 5, 10, 15, 4, 9, 14, 19] {
        assert!(
            o.missed_without_warp.contains(&ring),
            "button {ring}: {:?}",
            o.missed_without_warp
        );
    }
}

#[test]
fn displaced_bands_clicks_land_on_the_displayed_button_at_every_time() {
    let crt = Crt {
        seed: 3,
        curvature: 0.15,
        displacement: Displacement {
            amplitude: 0.12,
            rate: 4.0,
            band_height: 1.0 / 16.0,
            probability: 0.6,
        },
        ..Crt::off()
    };
    let (mut visible, mut missed) = (0, 0);
    for t in [0.1f32, 0.35, 0.6, 0.85, 1.1, 2.4, 5.0] {
        let o = aim_at_every_button(&crt.frame(t, CANVAS));
        assert!(o.visible >= 14, "t={t}: only {} buttons visible", o.visible);
        assert_eq!(o.hits_with_warp, o.visible, "t={t}");
        visible += o.visible;
        missed += o.visible - o.hits_without_warp;
    }
    // Shifted bands move buttons far enough that un-warped clicks miss.
    assert!(
        missed * 3 >= visible,
        "{missed} of {visible} missed without warp"
    );
}

#[test]
fn during_a_freeze_clicks_follow_the_held_picture() {
    let crt = Crt::broken_tv();
    // broken_tv freezes for the last 15% of every 4 s cycle: [3.4, 4.0).
    let held = crt.frame(3.9, CANVAS);
    assert!(held.is_frozen());
    let start = crt.frame(3.4, CANVAS);
    let buttons = buttons();
    for b in &buttons {
        let centre = b.center() / CANVAS.to_vec2();
        if let Some(d) = start.unwarp(centre) {
            // What was shown at the freeze start is still what is shown and clicked.
            assert_eq!(held.warp(d), start.warp(d));
        }
    }
}
