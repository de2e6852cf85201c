//! Property tests of the render layer's invariants:
//! - painting into a scratch target for sub-rect R equals painting the full
//!   canvas and cropping R, byte for byte (and so does in-place clipped repaint);
//! - a DirtyRegion's rects cover everything added, stay disjoint and within the cap.

use diegetic::Rect;
use diegetic::glam::{IVec2, Vec2};
use diegetic::render::{
    Canvas, Color, CornerRadii, DirtyRegion, FillRule, ImageData, ImageQuality, MaskScratch,
    PaintScratch, Painter, PathBuilder, PixelRect, PixelsMut, Stroke, TextLayout, TextStyle,
    TextSystem,
};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;
use std::sync::OnceLock;

// Wider than one path tile (128 texels) so tile seams fall inside the canvas.
const W: u32 = 160;
const H: u32 = 136;

#[derive(Clone, Debug)]
enum Op {
    Rect(Rect, Color),
    Rounded(Rect, [f32; 4], Color),
    StrokeRounded(Rect, f32, f32, Color),
    Circle(Vec2, f32, Color),
    Path(Vec<Vec2>, Color),
    StrokePath(Vec<Vec2>, f32, Color),
    Image(Rect, bool, f32),
    Text(usize, Vec2, Color),
    PushClip(Rect),
    PopClip,
}

fn coord() -> impl Strategy<Value = f32> {
    (-20.0f32..180.0).prop_map(|v| (v * 8.0).round() / 8.0 + 0.01)
}

fn rect() -> impl Strategy<Value = Rect> {
    (coord(), coord(), 0.5f32..70.0, 0.5f32..70.0).prop_map(|(x, y, w, h)| Rect::new(x, y, w, h))
}

fn color() -> impl Strategy<Value = Color> {
    (
        any::<u8>(),
        any::<u8>(),
        any::<u8>(),
        prop_oneof![Just(255u8), any::<u8>()],
    )
        .prop_map(|(r, g, b, a)| Color::rgba(r, g, b, a))
}

fn op() -> impl Strategy<Value = Op> {
    prop_oneof![
        (rect(), color()).prop_map(|(r, c)| Op::Rect(r, c)),
        (rect(), prop::array::uniform4(0.0f32..30.0), color())
            .prop_map(|(r, k, c)| Op::Rounded(r, k, c)),
        (rect(), 0.0f32..20.0, 0.3f32..6.0, color())
            .prop_map(|(r, k, w, c)| Op::StrokeRounded(r, k, w, c)),
        (coord(), coord(), 0.5f32..40.0, color()).prop_map(|(x, y, r, c)| Op::Circle(
            Vec2::new(x, y),
            r,
            c
        )),
        (prop::collection::vec((coord(), coord()), 3..7), color())
            .prop_map(|(p, c)| Op::Path(p.into_iter().map(|(x, y)| Vec2::new(x, y)).collect(), c)),
        (
            prop::collection::vec((coord(), coord()), 2..5),
            0.5f32..5.0,
            color()
        )
            .prop_map(|(p, w, c)| Op::StrokePath(
                p.into_iter().map(|(x, y)| Vec2::new(x, y)).collect(),
                w,
                c
            )),
        (rect(), any::<bool>(), 0.2f32..1.0).prop_map(|(r, n, o)| Op::Image(r, n, o)),
        (0usize..3, coord(), coord(), color()).prop_map(|(i, x, y, c)| Op::Text(
            i,
            Vec2::new(x, y),
            c
        )),
        // Large paths take the tiled rasterization route.
        (
            prop::collection::vec((-300.0f32..450.0, -300.0f32..450.0), 3..6),
            color()
        )
            .prop_map(|(p, c)| Op::Path(p.into_iter().map(|(x, y)| Vec2::new(x, y)).collect(), c)),
        rect().prop_map(Op::PushClip),
        Just(Op::PopClip),
    ]
}

struct Fixtures {
    layouts: Vec<TextLayout>,
    image: ImageData,
}

fn text_system() -> TextSystem {
    TextSystem::new()
}

fn fixtures(ts: &TextSystem) -> Fixtures {
    let layouts = vec![
        ts.layout("Hello, AVATAR", &TextStyle::sized(13.0), f32::INFINITY),
        ts.layout(
            "wrapped words in a box of text",
            &TextStyle::sized(10.5),
            60.0,
        ),
        ts.layout("Big", &TextStyle::sized(40.0), f32::INFINITY),
    ];
    let mut px = Vec::new();
    for y in 0..5u8 {
        for x in 0..7u8 {
            px.extend_from_slice(&[x * 36, y * 50, 200 - x * 20, 100 + x * 20]);
        }
    }
    Fixtures {
        layouts,
        image: ImageData::from_straight_rgba(7, 5, &px).expect("image"),
    }
}

fn polyline(points: &[Vec2], close: bool) -> Option<diegetic::render::Path> {
    let mut pb = PathBuilder::new();
    for (i, p) in points.iter().enumerate() {
        if i == 0 {
            pb.move_to(p.x, p.y)
        } else {
            pb.line_to(p.x, p.y)
        }
    }
    if close {
        pb.close();
    }
    pb.finish()
}

fn paint(p: &mut Painter<'_>, ops: &[Op], fx: &Fixtures) {
    for op in ops {
        match op {
            Op::Rect(r, c) => p.fill_rect(*r, *c),
            Op::Rounded(r, k, c) => p.fill_rounded_rect(
                *r,
                CornerRadii {
                    top_left: k[0],
                    top_right: k[1],
                    bottom_right: k[2],
                    bottom_left: k[3],
                },
                *c,
            ),
            Op::StrokeRounded(r, k, w, c) => p.stroke_rounded_rect(*r, *k, *w, *c),
            Op::Circle(ctr, r, c) => p.fill_circle(*ctr, *r, *c),
            Op::Path(pts, c) => {
                if let Some(path) = polyline(pts, true) {
                    p.fill_path(&path, FillRule::EvenOdd, *c);
                }
            }
            Op::StrokePath(pts, w, c) => {
                if let Some(path) = polyline(pts, false) {
                    p.stroke_path(
                        &path,
                        &Stroke {
                            width: *w,
                            ..Stroke::default()
                        },
                        *c,
                    );
                }
            }
            Op::Image(r, nearest, o) => {
                let q = if *nearest {
                    ImageQuality::Nearest
                } else {
                    ImageQuality::Bilinear
                };
                p.draw_image_with_opacity(&fx.image, *r, q, *o);
            }
            Op::Text(i, at, c) => p.draw_text(&fx.layouts[*i], *at, *c),
            Op::PushClip(r) => p.push_clip(*r),
            Op::PopClip => p.pop_clip(),
        }
    }
}

fn shared() -> &'static std::sync::Mutex<(TextSystem, Fixtures)> {
    static S: OnceLock<std::sync::Mutex<(TextSystem, Fixtures)>> = OnceLock::new();
    S.get_or_init(|| {
        let ts = text_system();
        let fx = fixtures(&ts);
        std::sync::Mutex::new((ts, fx))
    })
}

const BG: Color = Color::rgb(20, 22, 28);

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 500,
        // Past failures are kept next to this file; by default proptest
        // would keep them in tests/proptest-regressions/, apart from it.
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::default()
    })]

    #[test]
    fn scratch_subrect_equals_crop_of_full(
        ops in prop::collection::vec(op(), 1..14),
        (rx, ry) in (0u32..W, 0u32..H),
        (rw, rh) in (1u32..W, 1u32..H),
    ) {
        let mut guard = shared().lock().unwrap_or_else(|e| e.into_inner());
        let (ts, fx) = &mut *guard;
        let mut masks = MaskScratch::new();
        let mut full = Canvas::new(W, H).expect("canvas");
        full.clear(BG);
        paint(&mut full.painter(ts, &mut masks), &ops, fx);

        let r = PixelRect::new(rx, ry, rw.min(W - rx), rh.min(H - ry));

        // Scratch target covering only r.
        let mut buf = vec![0u8; r.width as usize * r.height as usize * 4];
        {
            let target = PixelsMut::new(&mut buf, r.width, r.height).expect("target");
            let mut p = Painter::new(target, IVec2::new(r.x as i32, r.y as i32), ts, &mut masks);
            p.clear(BG);
            paint(&mut p, &ops, fx);
        }
        for row in 0..r.height as usize {
            let a = ((r.y as usize + row) * W as usize + r.x as usize) * 4;
            let crop = &full.pixels()[a..a + r.width as usize * 4];
            let got = &buf[row * r.width as usize * 4..(row + 1) * r.width as usize * 4];
            prop_assert!(crop == got, "row {} of {:?} differs at byte {:?}", row, r,
                crop.iter().zip(got).position(|(a, b)| a != b));
        }

        // Both repaint routes on a canvas holding garbage restore the full-repaint bytes.
        for in_place in [false, true] {
            let mut c = full.clone();
            c.clear(Color::rgba(255, 0, 255, 255));
            let mut scratch = PaintScratch::new();
            let all = PixelRect::new(0, 0, W, H);
            if in_place {
                c.repaint_rect_in_place(all, BG, ts, &mut scratch.masks, |p| paint(p, &ops, fx));
                let mut d = full.clone();
                d.repaint_rect_in_place(r, BG, ts, &mut scratch.masks, |p| paint(p, &ops, fx));
                prop_assert!(d.pixels() == full.pixels(), "partial repaint (in place: {}) differs", in_place);
            } else {
                c.repaint_rect(all, BG, ts, &mut scratch, |p| paint(p, &ops, fx));
                let mut d = full.clone();
                d.repaint_rect(r, BG, ts, &mut scratch, |p| paint(p, &ops, fx));
                prop_assert!(d.pixels() == full.pixels(), "partial repaint (in place: {}) differs", in_place);
            }
            prop_assert!(c.pixels() == full.pixels(), "full repaint route (in place: {}) differs", in_place);
        }
    }

    #[test]
    fn dirty_region_covers_everything_added(
        rects in prop::collection::vec((-10.0f32..70.0, -10.0f32..70.0, 0.0f32..40.0, 0.0f32..40.0), 0..24),
        cap in 1usize..8,
    ) {
        const S: u32 = 64;
        let mut region = DirtyRegion::with_max_rects(S, S, cap);
        let mut covered = vec![false; (S * S) as usize];
        for (x, y, w, h) in rects {
            let r = Rect::new(x, y, w, h);
            region.add(r);
            let pr = PixelRect::from_rect_clamped(r, S, S);
            for yy in pr.y..pr.bottom() {
                for xx in pr.x..pr.right() {
                    covered[(yy * S + xx) as usize] = true;
                }
            }
            prop_assert!(region.rects().len() <= cap);
            for (i, a) in region.rects().iter().enumerate() {
                prop_assert!(!a.is_empty());
                prop_assert!(a.right() <= S && a.bottom() <= S);
                for b in &region.rects()[i + 1..] {
                    prop_assert!(!a.intersects(b), "{:?} overlaps {:?}", a, b);
                }
            }
            for yy in 0..S {
                for xx in 0..S {
                    if covered[(yy * S + xx) as usize] {
                        prop_assert!(region.rects().iter().any(|r| r.contains(xx, yy)), "({}, {}) lost", xx, yy);
                    }
                }
            }
        }
        let area: u64 = region.rects().iter().map(|r| r.area()).sum();
        prop_assert_eq!(region.area(), area);
    }
}

#[test]
fn dirty_region_basics() {
    let mut d = DirtyRegion::new(100, 100);
    assert!(d.is_empty());
    d.add(Rect::new(10.2, 10.7, 5.0, 5.0));
    assert_eq!(d.rects(), &[PixelRect::new(10, 10, 6, 6)]);
    d.add(Rect::new(f32::NAN, 0.0, 5.0, 5.0));
    d.add(Rect::new(200.0, 0.0, 5.0, 5.0));
    assert_eq!(d.rects().len(), 1);
    d.add(Rect::new(12.0, 12.0, 10.0, 2.0)); // overlaps: merged
    assert_eq!(d.rects(), &[PixelRect::new(10, 10, 12, 6)]);
    d.add_all();
    assert_eq!(d.rects(), &[PixelRect::new(0, 0, 100, 100)]);
    d.set_canvas_size(50, 40);
    assert_eq!(d.area(), 2000);
    d.clear();
    assert!(d.is_empty());
}

/// Filled again from the mask scratch's kept coverage, a path gives the bytes
/// of its first fill: six small paths (more than the scratch keeps) at
/// whole-texel and fractional offsets, filled over and over through one
/// scratch, against each filled alone through a fresh one.
#[test]
fn paths_filled_again_match_a_first_fill() {
    let mut ts = text_system();
    let star = |dx: f32, dy: f32, k: usize| {
        let mut pb = PathBuilder::new();
        let r = 6.0 + k as f32;
        for i in 0..7 {
            let a = i as f32 * std::f32::consts::TAU * 3.0 / 7.0;
            let (x, y) = (20.0 + dx + r * a.cos(), 20.0 + dy + r * a.sin());
            if i == 0 {
                pb.move_to(x, y);
            } else {
                pb.line_to(x, y);
            }
        }
        pb.close();
        pb.finish().expect("a star")
    };
    let mut paint = |masks: &mut MaskScratch, path: &diegetic::render::Path| {
        let mut buf = vec![0u8; 48 * 48 * 4];
        {
            let target = PixelsMut::new(&mut buf, 48, 48).expect("target");
            let mut p = Painter::new(target, IVec2::ZERO, &mut ts, masks);
            p.fill_path(path, FillRule::EvenOdd, Color::rgba(200, 120, 40, 230));
        }
        buf
    };
    let mut kept = MaskScratch::new();
    for round in 0..3 {
        for k in 0..6 {
            for (dx, dy) in [(0.0, 0.0), (3.0, 1.0), (0.1, 0.1), (0.25, 0.5), (3.0, 1.0)] {
                let path = star(dx, dy, k);
                let again = paint(&mut kept, &path);
                let first = paint(&mut MaskScratch::new(), &path);
                assert!(
                    again == first,
                    "round {round}, path {k} at ({dx}, {dy}): a repeated fill differs"
                );
            }
        }
    }
}
