//! Checker `canvas`: huge, tiny, thin, fractional and invalid (NaN,
//! infinite, negative) canvas sizes in resize sequences, on a raw `Canvas`
//! and on a `Ui` whose widgets change between renders.
//!
//! Invariants: no panic; `Canvas::new` / `resize` fail with `TooLarge`
//! exactly beyond `MAX_CANVAS_SIDE`, and otherwise hold `width * height`
//! texels (a zero side empties both); the `Ui`'s canvas is its canvas size
//! rounded up and clamped; every damage rect lies inside the canvas and the
//! packed upload has its texels; the incremental canvas equals a full repaint
//! after every render.

use arbitrary::{Result, Unstructured};
use diegetic::render::MAX_CANVAS_SIDE;
use diegetic::{Canvas, Color, Insets, RenderError, Size, Ui, WidgetId};
use diegetic_widgets::{Button, Column, CrossAxisAlignment, Label, ProgressBar};

use super::common::SPECIAL_F32;

#[derive(Debug)]
enum Step {
    Resize(Size),
    RawResize(u32, u32),
    Text(u8, u8),
    Progress(u8),
    Background(u32),
    FullRepaint,
    Render,
}

#[derive(Debug)]
struct Input {
    first: Size,
    steps: Vec<Step>,
}

/// One side, texels: tiny, ordinary, very long, or invalid.
fn side(u: &mut Unstructured<'_>, long: bool) -> Result<f32> {
    Ok(match u.int_in_range(0u8..=9)? {
        0 => f32::from(u.int_in_range(0u8..=8)?) / 4.0,
        1 if long => f32::from(u.arbitrary::<u16>()?) / 2.0,
        2 if long => *u.choose(&[
            MAX_CANVAS_SIDE as f32,
            MAX_CANVAS_SIDE as f32 - 0.5,
            MAX_CANVAS_SIDE as f32 + 1.0,
            1e9,
        ])?,
        3 => *u.choose(&SPECIAL_F32)?,
        _ => f32::from(u.int_in_range(1u16..=320)?) + f32::from(u.arbitrary::<u8>()?) / 256.0,
    })
}

/// A size whose texel area stays small enough to repaint quickly: at most
/// one side is long.
fn size(u: &mut Unstructured<'_>) -> Result<Size> {
    let long_w = u.arbitrary::<bool>()?;
    let a = side(u, true)?;
    let b = side(u, false)?.min(48.0);
    Ok(if long_w {
        Size::new(a, b)
    } else {
        Size::new(b, a)
    })
}

fn raw_side(u: &mut Unstructured<'_>) -> Result<u32> {
    Ok(match u.int_in_range(0u8..=7)? {
        0 => 0,
        1 => MAX_CANVAS_SIDE + 1,
        2 => u32::MAX,
        3 => u.arbitrary::<u32>()? | (MAX_CANVAS_SIDE + 1),
        _ => u.int_in_range(1..=64)?,
    })
}

fn decode(data: &[u8]) -> Result<Input> {
    let mut u = Unstructured::new(data);
    let first = size(&mut u)?;
    let n = u.int_in_range(0..=24)?;
    let mut steps = Vec::with_capacity(n);
    for _ in 0..n {
        steps.push(match u.int_in_range(0u8..=9)? {
            0 | 1 => Step::Resize(size(&mut u)?),
            2 => Step::RawResize(raw_side(&mut u)?, raw_side(&mut u)?),
            3 => Step::Text(u.arbitrary()?, u.arbitrary()?),
            4 => Step::Progress(u.arbitrary()?),
            5 => Step::Background(u.arbitrary()?),
            6 => Step::FullRepaint,
            _ => Step::Render,
        });
    }
    Ok(Input { first, steps })
}

const WORDS: &[&str] = &["", "PLAY", "a much longer line that wraps", "Ω", "x\ny\nz"];

struct Scene {
    ui: Ui,
    labels: Vec<WidgetId>,
    bar: WidgetId,
}

fn scene(size: Size) -> Scene {
    let mut ui = Ui::new(size);
    let root = ui.set_root(
        Column::new()
            .gap(3.0)
            .padding(Insets::uniform(2.0))
            .cross_alignment(CrossAxisAlignment::Stretch),
    );
    let mut labels = Vec::new();
    for w in WORDS.iter().take(3) {
        labels.push(ui.add_child(root, Label::new(*w)).expect("live root"));
    }
    ui.add_child(root, Button::new("OK")).expect("live root");
    let bar = ui
        .add_child(root, ProgressBar::new(0.3))
        .expect("live root");
    Scene { ui, labels, bar }
}

/// The texel size the `Ui` must give its canvas for a canvas size.
fn expected_pixels(s: Size) -> (u32, u32) {
    let f = |v: f32| {
        if v.is_finite() && v > 0.0 {
            (v.ceil().min(MAX_CANVAS_SIDE as f32)) as u32
        } else {
            0
        }
    };
    (f(s.width), f(s.height))
}

fn render_and_check(s: &mut Scene, buf: &mut Vec<u8>) {
    let size = s.ui.canvas_size();
    let damage = s.ui.render_damage();
    let canvas = damage.canvas();
    let (w, h) = (canvas.width(), canvas.height());
    let (ew, eh) = expected_pixels(size);
    if ew == 0 || eh == 0 {
        assert_eq!((w, h), (0, 0), "canvas for {size:?}");
    } else {
        assert_eq!((w, h), (ew, eh), "canvas for {size:?}");
    }
    let mut texels = 0u64;
    for r in damage.rects() {
        assert!(
            !r.is_empty() && r.right() <= w && r.bottom() <= h,
            "{r:?} in {w}x{h}"
        );
        texels += r.area();
    }
    let mut uploaded = 0u64;
    damage.packed_rects(buf, |r, bytes| {
        assert_eq!(bytes.len() as u64, r.area() * 4);
        uploaded += r.area();
    });
    assert_eq!(uploaded, texels);
    let mut full = Canvas::default();
    s.ui.render_full_into(&mut full);
    assert!(
        s.ui.canvas().pixels() == full.pixels(),
        "incremental canvas differs from a full repaint at {size:?}"
    );
}

fn raw_resize(c: &mut Canvas, w: u32, h: u32) {
    let before = (c.width(), c.height());
    match c.resize(w, h) {
        Ok(()) => {
            assert!(w <= MAX_CANVAS_SIDE && h <= MAX_CANVAS_SIDE);
            let want = if w == 0 || h == 0 { (0, 0) } else { (w, h) };
            assert_eq!((c.width(), c.height()), want);
            assert_eq!(c.pixels().len(), want.0 as usize * want.1 as usize * 4);
        }
        Err(RenderError::TooLarge { .. }) => {
            assert!(
                w > MAX_CANVAS_SIDE || h > MAX_CANVAS_SIDE,
                "{w}x{h} refused"
            );
            assert_eq!(
                (c.width(), c.height()),
                before,
                "a refused resize keeps the canvas"
            );
        }
        Err(e) => panic!("unexpected error {e:?}"),
    }
}

pub fn check(data: &[u8]) {
    let Ok(input) = decode(data) else {
        return;
    };
    super::common::debug_input(&input);
    let mut s = scene(input.first);
    let mut raw = Canvas::default();
    let mut buf = Vec::new();
    render_and_check(&mut s, &mut buf);
    for step in &input.steps {
        match *step {
            Step::Resize(size) => s.ui.set_canvas_size(size),
            Step::RawResize(w, h) => raw_resize(&mut raw, w, h),
            Step::Text(which, word) => {
                let id = s.labels[which as usize % s.labels.len()];
                let text = WORDS[word as usize % WORDS.len()];
                if let Ok(mut w) = s.ui.widget_mut(id)
                    && let Some(l) = w.downcast_mut::<Label>()
                {
                    l.set_text(text);
                }
            }
            Step::Progress(v) => {
                if let Ok(mut w) = s.ui.widget_mut(s.bar)
                    && let Some(b) = w.downcast_mut::<ProgressBar>()
                {
                    b.set_progress(f32::from(v) / 255.0);
                }
            }
            Step::Background(rgb) => s.ui.set_background(Color::from_rgb_u32(rgb & 0xff_ffff)),
            Step::FullRepaint => s.ui.request_full_repaint(),
            Step::Render => render_and_check(&mut s, &mut buf),
        }
    }
    render_and_check(&mut s, &mut buf);
}
