//! Text along a path (SVG `textPath` semantics): where glyphs land on a
//! circle and a line, stretch, spacing on a tight bend, wrapping on closed
//! paths, hidden overflow, anchors and sides; and a golden image of rotated
//! glyphs drawn from outlines next to upright text.
//!
//! Bless the golden image with `DIEGETIC_BLESS=1 cargo test --test spline text_on_path`.

use std::f32::consts::{PI, TAU};

use diegetic::glam::Vec2;
use diegetic::render::{
    Canvas, Color, PaintScratch, PathGlyph, PathMethod, PathSide, PathSpacing, PathTextOptions,
    PixelRect, StartOffset, TextAnchor, TextPath, TextStyle, TextSystem,
};
use diegetic::testing::golden::assert_golden;

/// A circle traversed clockwise on screen (y down) from its rightmost
/// point: text on its left side stands outside it.
struct Circle {
    center: Vec2,
    r: f32,
}

impl TextPath for Circle {
    fn length(&self) -> f32 {
        TAU * self.r
    }
    fn is_closed(&self) -> bool {
        true
    }
    fn point_and_tangent(&self, s: f32) -> (Vec2, Vec2) {
        let a = s / self.r;
        (
            self.center + self.r * Vec2::new(a.cos(), a.sin()),
            Vec2::new(-a.sin(), a.cos()),
        )
    }
    fn curvature_at_distance(&self, _s: f32) -> f32 {
        1.0 / self.r
    }
}

/// An open arc of a circle: `from` to `to` radians, clockwise on screen.
struct Arc {
    circle: Circle,
    from: f32,
    to: f32,
}

impl TextPath for Arc {
    fn length(&self) -> f32 {
        (self.to - self.from) * self.circle.r
    }
    fn is_closed(&self) -> bool {
        false
    }
    fn point_and_tangent(&self, s: f32) -> (Vec2, Vec2) {
        self.circle.point_and_tangent(s + self.from * self.circle.r)
    }
    fn curvature_at_distance(&self, _s: f32) -> f32 {
        1.0 / self.circle.r
    }
}

struct Line {
    a: Vec2,
    b: Vec2,
}

impl TextPath for Line {
    fn length(&self) -> f32 {
        self.a.distance(self.b)
    }
    fn is_closed(&self) -> bool {
        false
    }
    fn point_and_tangent(&self, s: f32) -> (Vec2, Vec2) {
        let t = (self.b - self.a).normalize_or_zero();
        (self.a + t * s, t)
    }
    fn curvature_at_distance(&self, _s: f32) -> f32 {
        0.0
    }
}

const TEXT: &str = "AVA Wave To Dial";

fn style() -> TextStyle {
    TextStyle::sized(16.0)
}

/// Centres of the advances of the straight, kerned layout, texels from its start.
fn straight_mids(ts: &TextSystem, text: &str) -> Vec<f32> {
    let l = ts.layout(text, &style(), f32::INFINITY);
    l.glyphs()
        .iter()
        .map(|g| g.pen_x + g.advance / 2.0)
        .collect()
}

#[test]
fn on_a_circle_glyphs_sit_on_it_at_their_arc_positions() {
    let ts = TextSystem::new();
    let c = Circle {
        center: Vec2::new(150.0, 150.0),
        r: 100.0,
    };
    let mids = straight_mids(&ts, TEXT);
    let s0 = 40.0;
    for spacing in [PathSpacing::Exact, PathSpacing::Auto] {
        let opts = PathTextOptions::default()
            .with_start_offset(StartOffset::Texels(s0))
            .with_spacing(spacing);
        let l = ts.layout_on_path(TEXT, &style(), &c, &opts);
        assert_eq!(l.glyphs().len(), mids.len());
        assert_eq!(l.hidden_glyphs(), 0);
        // Auto spacing measures advances at mid x-height, outside the circle.
        let h = ts.x_height(&style()) / 2.0;
        let f = match spacing {
            PathSpacing::Exact => 1.0,
            PathSpacing::Auto => (c.r + h) / c.r,
        };
        for (g, m) in l.glyphs().iter().zip(&mids) {
            let d = g.position.distance(c.center);
            assert!(
                (d - c.r).abs() <= 0.5,
                "{spacing:?}: centre {d} from the centre"
            );
            let expected = s0 + m / f;
            let a = (g.position - c.center).to_angle().rem_euclid(TAU);
            let arc = a * c.r;
            assert!(
                (arc - expected).abs() <= 0.5,
                "{spacing:?}: glyph at arc {arc}, expected {expected}"
            );
            assert!((g.distance - expected).abs() <= 0.5);
            // Rotated by the tangent: the baseline is perpendicular to the radius.
            let radial = (g.position - c.center).normalize();
            assert!(g.tangent.dot(radial).abs() < 1e-4);
            // Upright on the outside: "up" points away from the centre.
            assert!(g.up().dot(radial) > 0.999);
        }
    }
}

#[test]
fn kerning_is_kept_along_the_path() {
    let ts = TextSystem::new();
    let line = Line {
        a: Vec2::new(0.0, 50.0),
        b: Vec2::new(500.0, 50.0),
    };
    let opts = PathTextOptions::default().with_spacing(PathSpacing::Exact);
    let l = ts.layout_on_path("AVA", &style(), &line, &opts);
    let av = ts.layout("AVA", &style(), f32::INFINITY);
    let (a, v) = (av.glyphs()[0], av.glyphs()[1]);
    // DejaVu Sans kerns "AV" tighter than the sum of the advances (the
    // shaper folds the kerning into the A's advance, as HarfBuzz does).
    let nominal = ts.layout("A", &style(), f32::INFINITY).glyphs()[0].advance;
    assert!(v.pen_x < nominal - 0.5);
    let gap = l.glyphs()[1].position.x - l.glyphs()[0].position.x;
    assert!((gap - (v.pen_x + v.advance / 2.0 - a.advance / 2.0)).abs() < 1e-3);
}

#[test]
fn stretch_fills_the_path_length() {
    let ts = TextSystem::new();
    let line = Line {
        a: Vec2::new(10.0, 50.0),
        b: Vec2::new(410.0, 80.0),
    };
    let len = line.length();
    let opts = PathTextOptions::default().with_method(PathMethod::Stretch);
    let l = ts.layout_on_path("stretch me", &style(), &line, &opts);
    let first = l.glyphs()[0];
    let last = *l.glyphs().last().expect("glyphs");
    let start = (first.position - first.tangent * first.advance / 2.0).distance(line.a);
    let end = (last.position + last.tangent * last.advance / 2.0).distance(line.a);
    assert!(start <= 1.0, "text starts {start} texels into the path");
    assert!((end - len).abs() <= 1.0, "text ends at {end} of {len}");
    assert!(first.scale_x > 2.0, "glyphs are stretched too");

    // On a closed circle with auto spacing the text goes once around.
    let c = Circle {
        center: Vec2::new(100.0, 100.0),
        r: 60.0,
    };
    let l = ts.layout_on_path("all the way round", &style(), &c, &opts);
    let (a, b) = l.span();
    assert!(((b - a) - c.length()).abs() <= 1.0, "span {a}..{b}");
    // Advances are measured at mid x-height, outside the circle.
    let f = (c.r + ts.x_height(&style()) / 2.0) / c.r;
    let first = l.glyphs()[0];
    let last = *l.glyphs().last().expect("glyphs");
    let gap_start = first.distance - first.advance / 2.0 / f;
    let gap_end = c.length() - (last.distance + last.advance / 2.0 / f);
    assert!(gap_start.abs() <= 1.0 && gap_end.abs() <= 1.0);
}

/// Whether two convex quads overlap (separating axis test), shrunk by
/// `margin` texels so touching boxes do not count.
fn overlap(a: &[Vec2; 4], b: &[Vec2; 4], margin: f32) -> bool {
    for quad in [a, b] {
        for i in 0..4 {
            let e = quad[(i + 1) % 4] - quad[i];
            let axis = Vec2::new(-e.y, e.x).normalize();
            let range = |q: &[Vec2; 4]| {
                q.iter()
                    .map(|p| p.dot(axis))
                    .fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), v| {
                        (lo.min(v), hi.max(v))
                    })
            };
            let (a0, a1) = range(a);
            let (b0, b1) = range(b);
            if a1 - margin <= b0 || b1 - margin <= a0 {
                return false;
            }
        }
    }
    true
}

fn overlapping_pairs(glyphs: &[PathGlyph]) -> usize {
    let boxes: Vec<[Vec2; 4]> = glyphs
        .iter()
        .filter(|g| g.ink.2 > 0.0)
        .map(|g| g.corners())
        .collect();
    boxes
        .windows(2)
        .filter(|w| overlap(&w[0], &w[1], 0.01))
        .count()
}

#[test]
fn auto_spacing_keeps_glyph_boxes_apart_on_a_tight_bend() {
    let ts = TextSystem::new();
    let size = 16.0;
    // Radius 2 × font size; the text on the inside (side right turns it
    // toward the centre) and on the outside.
    let c = Circle {
        center: Vec2::new(100.0, 100.0),
        r: 2.0 * size,
    };
    let text = "Curved text on a dial";
    for side in [PathSide::Left, PathSide::Right] {
        let opts = PathTextOptions::default().with_side(side);
        let l = ts.layout_on_path(text, &TextStyle::sized(size), &c, &opts);
        assert_eq!(l.glyphs().len(), text.len());
        assert_eq!(l.hidden_glyphs(), 0);
        assert_eq!(overlapping_pairs(l.glyphs()), 0, "{side:?}");
    }
    // Measured on the path itself, the inside crowds: the boxes collide.
    let exact = PathTextOptions::default()
        .with_side(PathSide::Right)
        .with_spacing(PathSpacing::Exact);
    let l = ts.layout_on_path(text, &TextStyle::sized(size), &c, &exact);
    assert!(overlapping_pairs(l.glyphs()) > 0);
}

#[test]
fn closed_paths_wrap_and_open_paths_hide_the_overflow() {
    let ts = TextSystem::new();
    let c = Circle {
        center: Vec2::new(100.0, 100.0),
        r: 30.0,
    };
    let long = "a text longer than the circle is round";
    let len = c.length();
    let opts = PathTextOptions::default().with_start_offset(StartOffset::Texels(len - 20.0));
    let l = ts.layout_on_path(long, &style(), &c, &opts);
    assert_eq!(l.hidden_glyphs(), 0);
    assert_eq!(l.glyphs().len(), long.chars().count());
    assert!(l.glyphs().iter().all(|g| (0.0..len).contains(&g.distance)));
    // It started 20 texels before the seam and carried on past it.
    assert!(l.glyphs()[0].distance > len - 20.0);
    assert!(l.glyphs()[4].distance < 40.0);
    // Longer than the loop: its end is drawn over its start, and it says so.
    assert!(l.wraps_over_itself());
    assert!(
        !ts.layout_on_path("short", &style(), &c, &opts)
            .wraps_over_itself()
    );
    let fit = opts.with_method(PathMethod::Stretch);
    assert!(
        !ts.layout_on_path(long, &style(), &c, &fit)
            .wraps_over_itself()
    );

    // The same on an open arc of that circle: what passes the end is hidden.
    let arc = Arc {
        circle: Circle {
            center: Vec2::new(100.0, 100.0),
            r: 30.0,
        },
        from: 0.0,
        to: PI,
    };
    let l = ts.layout_on_path(long, &style(), &arc, &PathTextOptions::default());
    assert!(l.hidden_glyphs() > 0);
    assert!(!l.wraps_over_itself(), "an open path hides, never wraps");
    assert_eq!(l.glyphs().len() + l.hidden_glyphs(), long.chars().count());
    for g in l.glyphs() {
        assert!((0.0..=arc.length()).contains(&g.distance));
    }
    // Negative offsets hide the glyphs before the start.
    let opts = PathTextOptions::default().with_start_offset(StartOffset::Texels(-30.0));
    let l = ts.layout_on_path("abcdefgh", &style(), &arc, &opts);
    assert!(l.hidden_glyphs() >= 2);
    assert!(l.glyphs().iter().all(|g| g.distance >= 0.0));
}

#[test]
fn anchors_put_the_start_middle_or_end_of_the_text_at_the_offset() {
    let ts = TextSystem::new();
    let line = Line {
        a: Vec2::new(0.0, 40.0),
        b: Vec2::new(400.0, 40.0),
    };
    let text = "anchored";
    let width = ts
        .layout(text, &style(), f32::INFINITY)
        .glyphs()
        .last()
        .map_or(0.0, |g| g.pen_x + g.advance);
    for (anchor, start) in [
        (TextAnchor::Start, 200.0),
        (TextAnchor::Middle, 200.0 - width / 2.0),
        (TextAnchor::End, 200.0 - width),
    ] {
        let opts = PathTextOptions::default()
            .with_anchor(anchor)
            .with_start_offset(StartOffset::Fraction(0.5));
        let l = ts.layout_on_path(text, &style(), &line, &opts);
        let (a, b) = l.span();
        assert!((a - start).abs() < 1e-3, "{anchor:?}: starts at {a}");
        assert!((b - a - width).abs() < 1e-3);
        let g = l.glyphs()[0];
        assert!((g.position.x - g.advance / 2.0 - start).abs() < 1e-3);
    }
}

#[test]
fn side_right_reverses_the_direction() {
    let ts = TextSystem::new();
    let line = Line {
        a: Vec2::new(0.0, 40.0),
        b: Vec2::new(300.0, 40.0),
    };
    let opts = PathTextOptions::default()
        .with_side(PathSide::Right)
        .with_start_offset(StartOffset::Texels(10.0));
    let l = ts.layout_on_path("mirror", &style(), &line, &opts);
    let gs = l.glyphs();
    // Reading from the end of the line backwards, glyphs hanging below it.
    assert!(
        gs.iter()
            .all(|g| g.tangent.abs_diff_eq(Vec2::new(-1.0, 0.0), 1e-6))
    );
    assert!(gs.iter().all(|g| g.up().y > 0.999));
    assert!(gs.windows(2).all(|w| w[1].position.x < w[0].position.x));
    assert!((gs[0].position.x + gs[0].advance / 2.0 - 290.0).abs() < 1e-3);
    // Their ink lies below the line.
    for g in gs.iter().filter(|g| g.ink.2 > 0.0) {
        assert!(g.corners().iter().all(|c| c.y >= 39.0));
    }
}

#[test]
fn letter_spacing_and_baseline_shift() {
    let ts = TextSystem::new();
    let line = Line {
        a: Vec2::new(0.0, 40.0),
        b: Vec2::new(400.0, 40.0),
    };
    let plain = ts.layout_on_path("spaced", &style(), &line, &PathTextOptions::default());
    let opts = PathTextOptions::default()
        .with_letter_spacing(3.0)
        .with_baseline_shift(5.0);
    let spaced = ts.layout_on_path("spaced", &style(), &line, &opts);
    for (i, (a, b)) in plain.glyphs().iter().zip(spaced.glyphs()).enumerate() {
        assert!((b.position.x - a.position.x - 3.0 * i as f32).abs() < 1e-3);
        assert!((b.position.y - 35.0).abs() < 1e-4, "raised 5 texels");
    }
}

#[test]
fn bad_input_lays_out_nothing_or_is_ignored() {
    struct Bad(f32);
    impl TextPath for Bad {
        fn length(&self) -> f32 {
            self.0
        }
        fn is_closed(&self) -> bool {
            true
        }
        fn point_and_tangent(&self, _s: f32) -> (Vec2, Vec2) {
            (Vec2::NAN, Vec2::ZERO)
        }
        fn curvature_at_distance(&self, _s: f32) -> f32 {
            f32::NAN
        }
    }
    let ts = TextSystem::new();
    for len in [f32::NAN, f32::INFINITY, 0.0, -3.0] {
        let l = ts.layout_on_path("text", &style(), &Bad(len), &PathTextOptions::default());
        assert!(l.glyphs().is_empty());
    }
    // A finite length but broken points: every glyph is hidden.
    let l = ts.layout_on_path("text", &style(), &Bad(50.0), &PathTextOptions::default());
    assert!(l.glyphs().is_empty());
    let line = Line {
        a: Vec2::ZERO,
        b: Vec2::new(100.0, 0.0),
    };
    let wild = PathTextOptions {
        start_offset: StartOffset::Fraction(f32::NAN),
        letter_spacing: f32::INFINITY,
        baseline_shift: f32::NAN,
        ..PathTextOptions::default()
    };
    let l = ts.layout_on_path("ok", &style(), &line, &wild);
    assert_eq!(l.glyphs().len(), 2);
    assert!(l.glyphs().iter().all(|g| g.position.is_finite()));
    // Huge letter spacing on a closed path stays fast and finite.
    let c = Circle {
        center: Vec2::ZERO,
        r: 10.0,
    };
    let huge = PathTextOptions::default().with_letter_spacing(1e30);
    let l = ts.layout_on_path("abc", &style(), &c, &huge);
    assert!(l.glyphs().iter().all(|g| g.position.is_finite()));
    // Absurd geometry finishes (bounded integration) and places only finite
    // glyphs: a circle of radius 1e30, stretch from an offset of -1e30, a
    // baseline shifted to the edge of f32.
    let giant = diegetic::render::ArcPath::circle(Vec2::ZERO, 1e30, 0.0);
    let wild = [
        PathTextOptions::default().with_method(PathMethod::Stretch),
        PathTextOptions::default()
            .with_method(PathMethod::Stretch)
            .with_start_offset(StartOffset::Texels(-1e30)),
        PathTextOptions::default().with_baseline_shift(-3e38),
        PathTextOptions::default()
            .with_anchor(TextAnchor::End)
            .with_letter_spacing(-1e30),
    ];
    for o in &wild {
        for path in [&giant as &dyn TextPath, &c, &line] {
            let l = ts.layout_on_path("wild input", &style(), path, o);
            assert!(
                l.glyphs()
                    .iter()
                    .all(|g| g.position.is_finite() && g.advance.is_finite())
            );
            let ink = l.ink_bounds();
            assert!(ink.min.is_finite() && ink.max.is_finite());
        }
    }
}

fn render(
    w: u32,
    h: u32,
    ts: &mut TextSystem,
    f: impl FnOnce(&mut diegetic::Painter<'_>),
) -> Canvas {
    let mut canvas = Canvas::new(w, h).expect("canvas");
    let mut scratch = PaintScratch::new();
    canvas.clear(Color::from_rgb_u32(0x14161c));
    let mut p = canvas.painter(ts, &mut scratch.masks);
    f(&mut p);
    drop(p);
    canvas
}

#[test]
fn golden_rotated_glyphs_from_outlines() {
    let mut ts = TextSystem::new();
    let text = "Rotated 0123 Wg";
    let style = TextStyle::sized(15.0);
    // Rows: upright bitmap text, then the same text on straight lines at
    // 0°, 15°, 37°, 90°, 180°, and around a circle.
    let upright = ts.layout(text, &style, f32::INFINITY);
    let mut layouts = Vec::new();
    for (i, deg) in [0.0f32, 15.0, 37.0].into_iter().enumerate() {
        let a = deg.to_radians();
        let origin = Vec2::new(12.0, [48.0, 110.0, 230.0][i]);
        let line = Line {
            a: origin,
            b: origin + Vec2::new(a.cos(), -a.sin()) * 200.0,
        };
        layouts.push(ts.layout_on_path(text, &style, &line, &PathTextOptions::default()));
    }
    let down = Line {
        a: Vec2::new(196.0, 8.0),
        b: Vec2::new(196.0, 230.0),
    };
    layouts.push(ts.layout_on_path(text, &style, &down, &PathTextOptions::default()));
    let flipped = Line {
        a: Vec2::new(370.0, 236.0),
        b: Vec2::new(220.0, 236.0),
    };
    layouts.push(ts.layout_on_path(text, &style, &flipped, &PathTextOptions::default()));
    let c = Circle {
        center: Vec2::new(290.0, 120.0),
        r: 60.0,
    };
    let around = PathTextOptions::default().with_start_offset(StartOffset::Fraction(0.5));
    layouts.push(ts.layout_on_path(
        "Around a circle, rotated at every angle ·",
        &style,
        &c,
        &around,
    ));
    let canvas = render(380, 250, &mut ts, |p| {
        p.draw_text(&upright, Vec2::new(12.0, 4.0), Color::WHITE);
        for l in &layouts {
            p.draw_text_on_path(l, Vec2::ZERO, Color::WHITE);
        }
    });
    let golden = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/golden/text_on_path_angles.png");
    assert_golden(&canvas, golden);
}

#[test]
fn drawing_again_builds_no_outlines_and_partial_equals_full() {
    let mut ts = TextSystem::new();
    let c = Circle {
        center: Vec2::new(64.0, 64.0),
        r: 40.0,
    };
    let l = ts.layout_on_path("cached outlines", &style(), &c, &PathTextOptions::default());
    let full = render(128, 128, &mut ts, |p| {
        p.draw_text_on_path(&l, Vec2::ZERO, Color::WHITE)
    });
    let builds = ts.outline_builds();
    assert!(builds > 0);
    let again = render(128, 128, &mut ts, |p| {
        p.draw_text_on_path(&l, Vec2::ZERO, Color::WHITE)
    });
    assert_eq!(ts.outline_builds(), builds);
    assert_eq!(full.pixels(), again.pixels());
    assert!(full.pixels().chunks(4).any(|p| p[0] > 200), "some ink");
    // Repainting a sub-rect into a scratch target gives the full canvas' bytes.
    let mut scratch = PaintScratch::new();
    for (x, y, w, h) in [(37, 11, 50, 61), (0, 60, 128, 9), (70, 70, 3, 40)] {
        let mut part = full.clone();
        part.repaint_rect(
            PixelRect::new(x, y, w, h),
            Color::from_rgb_u32(0x14161c),
            &mut ts,
            &mut scratch,
            |p| p.draw_text_on_path(&l, Vec2::ZERO, Color::WHITE),
        );
        assert_eq!(part.pixels(), full.pixels(), "rect {x},{y} {w}x{h}");
    }
}

/// `Spline<Vec2>` is a `TextPath`: on a closed C2 spline through 24 points
/// of a circle the glyphs sit on the circle at their arc positions, and an
/// open spline hides what passes its end.
#[test]
fn splines_are_text_paths() {
    use diegetic::spline::Spline;
    let ts = TextSystem::new();
    let (center, r) = (Vec2::new(150.0, 150.0), 100.0);
    let points: Vec<Vec2> = (0..24)
        .map(|i| center + r * Vec2::from_angle(i as f32 / 24.0 * TAU))
        .collect();
    let spline = Spline::closed(&points).expect("spline");
    assert!(TextPath::is_closed(&spline));
    assert!((TextPath::length(&spline) - TAU * r).abs() < 0.05);
    assert!((TextPath::curvature_at_distance(&spline, 10.0) - 1.0 / r).abs() < 1e-3);
    let mids = straight_mids(&ts, TEXT);
    let s0 = 30.0;
    let opts = PathTextOptions::default()
        .with_start_offset(StartOffset::Texels(s0))
        .with_spacing(PathSpacing::Exact);
    let l = ts.layout_on_path(TEXT, &style(), &spline, &opts);
    assert_eq!(l.glyphs().len(), mids.len());
    for (g, m) in l.glyphs().iter().zip(&mids) {
        assert!((g.position.distance(center) - r).abs() <= 0.5);
        let arc = (g.position - center).to_angle().rem_euclid(TAU) * r;
        assert!((arc - (s0 + m)).abs() <= 0.5, "arc {arc} vs {}", s0 + m);
        assert!(g.up().dot((g.position - center).normalize()) > 0.999);
    }
    // Open: a wave shorter than the text.
    let wave = Spline::natural(&[
        Vec2::new(10.0, 60.0),
        Vec2::new(60.0, 30.0),
        Vec2::new(110.0, 60.0),
        Vec2::new(160.0, 30.0),
    ])
    .expect("spline");
    let long = "a caption far longer than the wave it rides on";
    let l = ts.layout_on_path(long, &style(), &wave, &PathTextOptions::default());
    assert!(l.hidden_glyphs() > 0 && !l.glyphs().is_empty());
    let len = TextPath::length(&wave);
    assert!(l.glyphs().iter().all(|g| g.distance <= len));
}

/// Coverage of texel `(x, y)` on a black canvas (red channel of white ink).
fn ink(c: &Canvas, x: i32, y: i32) -> i32 {
    c.pixel(x as u32, y as u32).map_or(0, |p| i32::from(p[0]))
}

/// As crisp as upright: a glyph filled from its outline at 0° matches
/// fontdue's upright bitmap, and at 90° matches that bitmap turned a
/// quarter, texel for texel (both are exact-area coverage; only the
/// rasterizers' rounding differs). A resampled rotated bitmap would smear
/// every edge over extra texels and fail the bound.
#[test]
fn outline_glyphs_match_the_upright_bitmap_at_0_and_90_degrees() {
    let mut ts = TextSystem::new();
    let style = TextStyle::sized(24.0);
    let black = |ts: &mut TextSystem, f: &dyn Fn(&mut diegetic::Painter<'_>)| {
        let mut canvas = Canvas::new(96, 96).expect("canvas");
        let mut scratch = PaintScratch::new();
        canvas.clear(Color::BLACK);
        let mut p = canvas.painter(ts, &mut scratch.masks);
        f(&mut p);
        drop(p);
        canvas
    };
    for ch in ["R", "g", "8", "W", "@"] {
        let upright = ts.layout(ch, &style, f32::INFINITY);
        let baseline = upright.lines()[0].baseline;
        let origin = Vec2::new(20.0, 10.0);
        let pen = origin + Vec2::new(0.0, baseline as f32);
        let a = black(&mut ts, &|p| p.draw_text(&upright, origin, Color::WHITE));
        // 0°: a line through the pen origin.
        let flat = Line {
            a: pen,
            b: pen + Vec2::new(60.0, 0.0),
        };
        let l0 = ts.layout_on_path(ch, &style, &flat, &PathTextOptions::default());
        let b = black(&mut ts, &|p| {
            p.draw_text_on_path(&l0, Vec2::ZERO, Color::WHITE)
        });
        // 90° (reading downwards): pen at (70, 10).
        let p90 = Vec2::new(70.0, 10.0);
        let down = Line {
            a: p90,
            b: p90 + Vec2::new(0.0, 80.0),
        };
        let l90 = ts.layout_on_path(ch, &style, &down, &PathTextOptions::default());
        let c = black(&mut ts, &|p| {
            p.draw_text_on_path(&l90, Vec2::ZERO, Color::WHITE)
        });
        let (mut total, mut diff0, mut diff90, mut max0, mut max90) = (0, 0, 0, 0, 0);
        for v in -40..40 {
            for u in -10..50 {
                let (ax, ay) = (pen.x as i32 + u, pen.y as i32 + v);
                let want = ink(&a, ax, ay);
                let d0 = (ink(&b, ax, ay) - want).abs();
                // Upright texel (u, v) lands at (p90.x - v - 1, p90.y + u).
                let d90 = (ink(&c, p90.x as i32 - v - 1, p90.y as i32 + u) - want).abs();
                total += want;
                (diff0, diff90) = (diff0 + d0, diff90 + d90);
                (max0, max90) = (max0.max(d0), max90.max(d90));
            }
        }
        assert!(total > 255 * 20, "{ch}: some ink");
        for (deg, diff, max) in [(0, diff0, max0), (90, diff90, max90)] {
            let rel = diff as f32 / total as f32;
            assert!(
                rel < 0.06 && max <= 48,
                "{ch} at {deg}°: {:.1} % of the ink differs, up to {max}/255 in one texel",
                rel * 100.0
            );
        }
    }
}

mod props {
    use super::*;
    use proptest::prelude::*;
    use proptest::test_runner::FileFailurePersistence;

    const WORDS: [&str; 5] = ["dial", "AVAWAY To", "curved caption", "ij.,;:!", "Wg 0123"];

    proptest! {
        #![proptest_config(ProptestConfig {
            cases: 96,
            // Past failures are kept next to this file; by default proptest
            // would keep them in tests/proptest-regressions/, apart from it.
            failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
            ..ProptestConfig::default()
        })]

        /// On any arc, every shown glyph sits on the circle (±0.5 texel),
        /// in reading order, inside an open arc, and stretch spans exactly
        /// the length available from the offset.
        #[test]
        fn glyphs_stay_on_any_arc(
            r in 20.0f32..300.0,
            start in -3.2f32..3.2,
            sweep in prop_oneof![0.5f32..6.0, -6.0f32..-0.5],
            closed in any::<bool>(),
            word in 0usize..5,
            size in 8.0f32..30.0,
            offset in 0.0f32..0.6,
            right in any::<bool>(),
            auto in any::<bool>(),
            stretch in any::<bool>(),
            spacing in 0.0f32..4.0,
        ) {
            let ts = TextSystem::new();
            let center = Vec2::new(400.0, 400.0);
            let arc = diegetic::render::ArcPath::new(center, r, start, if closed { TAU } else { sweep });
            let text = WORDS[word];
            let opts = PathTextOptions::default()
                .with_start_offset(StartOffset::Fraction(offset))
                .with_side(if right { PathSide::Right } else { PathSide::Left })
                .with_spacing(if auto { PathSpacing::Auto } else { PathSpacing::Exact })
                .with_method(if stretch { PathMethod::Stretch } else { PathMethod::Align })
                .with_letter_spacing(spacing);
            let l = ts.layout_on_path(text, &TextStyle::sized(size), &arc, &opts);
            let len = arc.length();
            prop_assert_eq!(l.glyphs().len() + l.hidden_glyphs(), text.chars().count());
            if closed {
                prop_assert_eq!(l.hidden_glyphs(), 0);
            }
            for g in l.glyphs() {
                prop_assert!((g.position.distance(center) - r).abs() <= 0.5);
                prop_assert!((g.tangent.length() - 1.0).abs() < 1e-4);
                if !closed {
                    prop_assert!(g.distance >= 0.0 && g.distance <= len + 1e-3);
                }
            }
            if !closed {
                prop_assert!(l.glyphs().windows(2).all(|w| w[1].distance > w[0].distance));
            }
            if stretch {
                let (a, b) = l.span();
                let want = if closed { len } else { len * (1.0 - offset) };
                prop_assert!(((b - a) - want).abs() <= 1.0, "span {} of {}", b - a, want);
            }
        }
    }
}

/// A fuzz finding: stretching text from an offset so far along a closed path
/// that the measuring step is below the spacing of floats there never ended.
#[test]
fn stretch_from_a_far_offset_on_a_closed_path_ends_and_wraps() {
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let ts = TextSystem::new();
        let c = Circle {
            center: Vec2::new(100.0, 100.0),
            r: 60.0,
        };
        let opts = PathTextOptions::default()
            .with_method(PathMethod::Stretch)
            .with_start_offset(StartOffset::Texels(3.0e8));
        let l = ts.layout_on_path("far away", &style(), &c, &opts);
        let wrapped = l
            .glyphs()
            .iter()
            .all(|g| g.position.is_finite() && (0.0..=c.length()).contains(&g.distance));
        // A send error only means the test already gave up waiting.
        let _ = tx.send((l.glyphs().len(), wrapped));
    });
    let (count, wrapped) = rx
        .recv_timeout(std::time::Duration::from_secs(20))
        .expect("the layout ends");
    assert_eq!(count, "far away".chars().count());
    assert!(wrapped, "every glyph lies on the circle");
}
