//! The painter keeps the antialiased edges of the last rounded boxes it
//! painted and reuses them for the same shape moved by whole texels: a
//! box painted with a warm cache has the bytes of the same box painted
//! with a fresh one, wherever it lands, however it is clipped, filled or
//! stroked, on edges that are multiples of 1/256 texel (the cached kind)
//! or not.

use diegetic::Rect;
use diegetic::glam::{IVec2, Vec2};
use diegetic::render::{Canvas, Color, CornerRadii, MaskScratch, Painter, TextSystem};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

const W: u32 = 180;
const H: u32 = 140;

/// A background whose bytes all differ from their neighbours.
fn canvas() -> Canvas {
    let mut c = Canvas::new(W, H).expect("canvas");
    for (i, b) in c.pixels_mut().iter_mut().enumerate() {
        *b = (i * 53 + i / 700) as u8;
    }
    c
}

#[derive(Clone, Copy, Debug)]
struct Shape {
    /// Size, texels.
    size: Vec2,
    radii: [f32; 4],
    /// `Some(width)`: a stroke.
    stroke: Option<f32>,
    color: Color,
}

fn paint(p: &mut Painter<'_>, s: &Shape, at: Vec2, clip: Option<Rect>) {
    if let Some(c) = clip {
        p.push_clip(c);
    }
    let r = Rect::new(at.x, at.y, s.size.x, s.size.y);
    let radii = CornerRadii {
        top_left: s.radii[0],
        top_right: s.radii[1],
        bottom_right: s.radii[2],
        bottom_left: s.radii[3],
    };
    match s.stroke {
        Some(w) => p.stroke_rounded_rect(r, radii, w, s.color),
        None => p.fill_rounded_rect(r, radii, s.color),
    }
}

/// Multiples of 1/256 (what the cache keeps), or of 1/100 (what it does not).
fn fine(lo: f32, hi: f32) -> impl Strategy<Value = f32> {
    prop_oneof![
        3 => (lo..hi).prop_map(|v| (v * 256.0).round() / 256.0),
        1 => (lo..hi).prop_map(|v| (v * 8.0).round() / 8.0),
        1 => (lo..hi).prop_map(|v| (v * 100.0).round() / 100.0 + 0.001),
    ]
}

fn shape() -> impl Strategy<Value = Shape> {
    (
        (fine(0.3, 110.0), fine(0.3, 90.0)),
        prop::array::uniform4(prop_oneof![
            Just(0.0f32),
            fine(0.0, 30.0),
            Just(4.0),
            Just(8.0)
        ]),
        prop_oneof![Just(None), fine(0.25, 6.0).prop_map(Some)],
        (
            any::<u8>(),
            any::<u8>(),
            any::<u8>(),
            prop_oneof![Just(255u8), any::<u8>()],
        ),
    )
        .prop_map(|((w, h), radii, stroke, (r, g, b, a))| Shape {
            size: Vec2::new(w, h),
            radii,
            stroke,
            color: Color::rgba(r, g, b, a),
        })
}

fn clip() -> impl Strategy<Value = Option<Rect>> {
    prop_oneof![
        Just(None),
        (0u32..W, 0u32..H, 1u32..W, 1u32..H)
            .prop_map(|(x, y, w, h)| Some(Rect::new(x as f32, y as f32, w as f32, h as f32))),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 300,
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::default()
    })]

    /// Moves between variants of one shape that share most of the key:
    /// the same size with other radii, as a stroke, or at another
    /// sub-texel offset, each reached again after the others.
    #[test]
    fn a_shape_painted_again_elsewhere_has_the_bytes_of_a_first_paint(
        base in shape(),
        other in shape(),
        starts in prop::array::uniform2((fine(-20.0, 120.0), fine(-20.0, 100.0))),
        moves in prop::collection::vec(((-60i32..60, -50i32..50), clip(), 0usize..4, 0usize..3, 0usize..4), 1..8),
    ) {
        let variants = [
            base,
            Shape { radii: other.radii, ..base },
            Shape { stroke: other.stroke.or(Some(1.0)), ..base },
            Shape { stroke: None, ..base },
        ];
        let mut ts = TextSystem::without_fonts();
        let mut warm = MaskScratch::default();
        for ((dx, dy), clip, k, st, far) in moves {
            let s = &variants[k];
            // Whole-texel moves from one of three starts: the first, and
            // the first at another sub-texel offset across or down (each
            // a different key).
            let start = [starts[0], (starts[0].0, starts[1].1), (starts[1].0, starts[0].1)][st];
            let at = Vec2::new(start.0.floor() + dx as f32, start.1.floor() + dy as f32)
                + Vec2::new(start.0.fract(), start.1.fract());
            // The target may sit far out on a large canvas: up to the
            // cache's 2^14 limit, and past it (no cache there).
            let origin = [IVec2::ZERO, IVec2::new(9000, 5000), IVec2::new(16100, 16200), IVec2::new(20000, 3)][far];
            let (at, clip) = (at + origin.as_vec2(), clip.map(|c| c.translate(origin.as_vec2())));
            let mut got = canvas();
            paint(&mut Painter::new(got.as_pixels_mut(), origin, &mut ts, &mut warm), s, at, clip);
            let mut fresh = MaskScratch::default();
            let mut want = canvas();
            paint(&mut Painter::new(want.as_pixels_mut(), origin, &mut ts, &mut fresh), s, at, clip);
            prop_assert!(
                got.pixels() == want.pixels(),
                "{:?} at {:?} clip {:?}: first difference at byte {:?}", s, at, clip,
                got.pixels().iter().zip(want.pixels()).position(|(a, b)| a != b)
            );
        }
    }
}

/// A page of equal buttons keeps one shape: the second paint of the page
/// computes no new edge (the cache's bytes do not grow), and a hover
/// colour reuses it too.
#[test]
fn equal_buttons_share_one_cached_shape() {
    let mut ts = TextSystem::without_fonts();
    let mut masks = MaskScratch::default();
    let mut c = canvas();
    let page = |p: &mut Painter<'_>, color: Color| {
        for i in 0..8 {
            let r = Rect::new(6.0, 4.0 + 16.0 * i as f32, 110.0, 14.0);
            p.fill_rounded_rect(r, 4.0, color);
        }
    };
    page(
        &mut Painter::new(c.as_pixels_mut(), IVec2::ZERO, &mut ts, &mut masks),
        Color::rgb(43, 49, 66),
    );
    let after_first = masks.bytes();
    page(
        &mut Painter::new(c.as_pixels_mut(), IVec2::ZERO, &mut ts, &mut masks),
        Color::rgb(61, 99, 221),
    );
    assert!(after_first > 0, "the button's edges are kept");
    assert_eq!(masks.bytes(), after_first, "nothing new for the same shape");
}
