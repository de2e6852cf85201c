//! Golden PNGs of every widget-a control in its states (normal, hovered,
//! pressed, focused, disabled; checked / unchecked; slider positions), in the
//! dark and the light theme. Hover and press come from real pointer input,
//! each state from its own pointer so all show at once.
//!
//! Bless with `DIEGETIC_BLESS=1 cargo test -p diegetic-widgets --test widgets golden`;
//! a mismatch writes actual and diff PNGs under `target/golden/` (see
//! `diegetic::testing::golden`).

#![allow(clippy::unwrap_used, reason = "tests fail loudly on purpose")]

use diegetic::testing::Harness;
use diegetic::testing::golden::assert_golden;
use diegetic::{
    BoxConstraints, Color, ImageQuality, Insets, LayoutCtx, PaintCtx, PointerId, Size, TextAlign,
    Widget, WidgetId,
};
use diegetic_widgets::{
    Button, Checkbox, Column, CrossAxisAlignment, Image, ImageFit, Label, ProgressBar, Row, Slider,
    Theme, Toggle,
};

/// The committed reference PNG `widgets/tests/golden/<name>.png`.
fn golden(name: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("tests/golden/{name}.png"))
}

/// A pointer that only hovers, one that presses and holds.
const HOVER: PointerId = PointerId(10);
const PRESS: PointerId = PointerId(11);

/// Fills its rect with a colour behind its one child (a panel background).
struct Backdrop {
    color: Color,
    child: Option<Box<dyn Widget>>,
}

impl Backdrop {
    fn new(color: Color, child: impl Widget) -> Self {
        Self {
            color,
            child: Some(Box::new(child)),
        }
    }
}

impl Widget for Backdrop {
    fn on_insert(&mut self, cx: &mut diegetic::InsertCtx<'_>) {
        if let Some(c) = self.child.take() {
            cx.add_child_boxed(c);
        }
    }

    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        let Some(c) = cx.children().first().copied() else {
            return bc.constrain(Size::ZERO);
        };
        let s = cx.layout_child(c, bc);
        cx.place_child(c, diegetic::glam::Vec2::ZERO);
        bc.constrain(s)
    }

    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let r = cx.rect();
        cx.painter().fill_rect(r, self.color);
    }

    fn accepts_pointer(&self) -> bool {
        false
    }
}

fn themes() -> [Theme; 2] {
    [Theme::dark(), Theme::light()]
}

/// Side-by-side panels, one per theme, each a padded column.
fn panels(canvas: Size, build: impl Fn(&Theme) -> Column) -> Harness {
    let mut row = Row::new().cross_alignment(CrossAxisAlignment::Stretch);
    for t in themes() {
        let col = build(&t).gap(8.0).padding(Insets::uniform(14.0));
        row = row.with_flex_child(Backdrop::new(t.background, col), 1.0);
    }
    Harness::new(canvas, Backdrop::new(Color::rgb(40, 40, 48), row))
}

/// The column of panel `i` (0 = dark, 1 = light).
fn panel_column(h: &Harness, i: usize) -> WidgetId {
    let row = h.ui().children(h.root().unwrap())[0];
    let panel = h.ui().children(row)[i];
    h.ui().children(panel)[0]
}

/// The `k`-th child of panel `i`'s column.
fn item(h: &Harness, i: usize, k: usize) -> WidgetId {
    h.ui().children(panel_column(h, i))[k]
}

/// Hovers, presses and focuses the given items of every panel (several
/// pointers per panel, so each state is visible at once), then renders.
fn states(h: &mut Harness, hovered: usize, pressed: usize, focused: Option<usize>) {
    for i in 0..2 {
        let off = 2 * i as u32;
        let c = h.center_of(item(h, i, pressed)).unwrap();
        h.pointer_down(PointerId(PRESS.0 + off), c);
        let c = h.center_of(item(h, i, hovered)).unwrap();
        h.pointer_move(PointerId(HOVER.0 + off), c);
    }
    // One focus per UI: the dark panel shows it.
    if let Some(f) = focused {
        let id = item(h, 0, f);
        h.ui_mut().set_focus(Some(id)).unwrap();
    }
    h.render();
}

#[test]
fn golden_buttons() {
    let icon = diegetic::ImageData::from_straight_rgba(8, 8, &rocket()).unwrap();
    let mut h = panels(Size::new(440.0, 330.0), |t| {
        Column::new()
            .with_child(Button::new("Normal").with_theme(t.clone()))
            .with_child(Button::new("Hovered").with_theme(t.clone()))
            .with_child(Button::new("Pressed").with_theme(t.clone()))
            .with_child(Button::new("Focused").with_theme(t.clone()))
            .with_child(Button::new("Disabled").with_theme(t.clone()).enabled(false))
            .with_child(
                Button::new("Launch")
                    .with_theme(t.clone())
                    .with_image(icon.clone())
                    .with_image_size(24.0)
                    .with_image_quality(ImageQuality::Nearest),
            )
    });
    states(&mut h, 1, 2, Some(3));
    assert_golden(h.canvas(), golden("buttons"));
}

#[test]
fn golden_checkboxes_and_toggles() {
    let mut h = panels(Size::new(560.0, 470.0), |t| {
        let c = |s: &str| Checkbox::new(s).with_theme(t.clone());
        let s = |s: &str| Toggle::new(s).with_theme(t.clone());
        Column::new()
            .with_child(c("Unchecked"))
            .with_child(c("Checked").checked(true))
            .with_child(c("Hovered"))
            .with_child(c("Pressed").checked(true))
            .with_child(c("Focused").checked(true))
            .with_child(c("Disabled").enabled(false))
            .with_child(c("Disabled on").enabled(false).checked(true))
            .with_child(s("Off"))
            .with_child(s("On (hover)").checked(true))
            .with_child(s("Disabled").enabled(false).checked(true))
    });
    // Hover the 9th (a toggle) with a second hover pointer too.
    for i in 0..2 {
        let c = h.center_of(item(&h, i, 2)).unwrap();
        h.pointer_move(PointerId(20 + i as u32), c);
    }
    states(&mut h, 8, 3, Some(4));
    assert_golden(h.canvas(), golden("toggles"));
}

#[test]
fn golden_sliders() {
    let mut h = panels(Size::new(560.0, 400.0), |t| {
        let s = |v: f32| Slider::new(0.0..=1.0).with_value(v).with_theme(t.clone());
        Column::new()
            .with_child(s(0.0))
            .with_child(s(0.3))
            .with_child(s(0.6))
            .with_child(s(1.0))
            .with_child(s(0.5).enabled(false))
            .with_child(
                Row::new()
                    .gap(6.0)
                    .with_child(s(0.2).vertical().with_length(100.0))
                    .with_child(s(0.7).vertical().with_length(100.0))
                    .with_child(s(0.9).vertical().with_length(100.0).enabled(false))
                    .with_child(Label::new("Vertical").with_theme(t.clone()).with_size(14.0)),
            )
    });
    // Slider 1 hovered, slider 2 dragged (pressed on its thumb), 3 focused.
    for i in 0..2 {
        let s = item(&h, i, 2);
        let r = h.ui().rect(s).unwrap();
        let (a, b) = h.ui().widget::<Slider>(s).unwrap().thumb_travel(r);
        h.pointer_down(PointerId(PRESS.0 + 2 * i as u32), a.lerp(b, 0.6));
        let s = item(&h, i, 1);
        let r = h.ui().rect(s).unwrap();
        let (a, b) = h.ui().widget::<Slider>(s).unwrap().thumb_travel(r);
        h.pointer_move(PointerId(HOVER.0 + 2 * i as u32), a.lerp(b, 0.3));
    }
    let id = item(&h, 0, 3);
    h.ui_mut().set_focus(Some(id)).unwrap();
    h.render();
    assert_golden(h.canvas(), golden("sliders"));
}

#[test]
fn golden_labels_images_progress() {
    let picture = diegetic::ImageData::from_straight_rgba(32, 16, &sunset(32, 16)).unwrap();
    let mut h = panels(Size::new(600.0, 400.0), |t| {
        let fit = |f| {
            Backdrop::new(
                t.surface,
                Image::new(picture.clone())
                    .with_fit(f)
                    .with_size(Size::new(56.0, 56.0)),
            )
        };
        Column::new()
            .cross_alignment(CrossAxisAlignment::Stretch)
            .with_child(Label::new("STATUS").with_theme(t.clone()).with_size(t.title_size))
            .with_child(
                Label::new("Hull integrity nominal. Shields at full strength; reroute power to the aft array before jumping.")
                    .with_theme(t.clone()),
            )
            .with_child(
                Label::new("Centred, dim text")
                    .with_theme(t.clone())
                    .with_color(t.text_dim)
                    .with_align(TextAlign::Center),
            )
            .with_child(
                Label::new("A single line that is much too long to fit gets an ellipsis")
                    .with_theme(t.clone())
                    .single_line()
                    .with_ellipsis(),
            )
            .with_child(Label::new("Disabled label").with_theme(t.clone()).enabled(false))
            .with_child(
                Row::new()
                    .gap(8.0)
                    .main_alignment(diegetic_widgets::MainAxisAlignment::Center)
                    .with_child(fit(ImageFit::Fill))
                    .with_child(fit(ImageFit::Contain))
                    .with_child(fit(ImageFit::Cover))
                    .with_child(fit(ImageFit::None)),
            )
            .with_child(ProgressBar::new(0.35).with_theme(t.clone()))
            .with_child(ProgressBar::new(0.62).with_theme(t.clone()).caption(diegetic_widgets::ProgressCaption::Percentage))
    });
    h.render();
    assert_golden(h.canvas(), golden("display"));
}

/// An 8×8 pixel-art rocket icon (straight RGBA).
fn rocket() -> Vec<u8> {
    const ART: [&str; 8] = [
        "...##...", "..####..", "..#oo#..", "..####..", ".######.", "#.####.#", "..#..#..",
        "..*..*..",
    ];
    let mut px = Vec::new();
    for row in ART {
        for c in row.chars() {
            px.extend_from_slice(match c {
                '#' => &[220, 230, 240, 255],
                'o' => &[60, 160, 255, 255],
                '*' => &[255, 150, 40, 255],
                _ => &[0, 0, 0, 0],
            });
        }
    }
    px
}

/// A small sunset picture: sky gradient, sun, ground (straight RGBA).
fn sunset(w: u32, h: u32) -> Vec<u8> {
    let mut px = Vec::new();
    for y in 0..h {
        for x in 0..w {
            let t = y as f32 / h as f32;
            let (dx, dy) = (x as f32 - w as f32 * 0.65, y as f32 - h as f32 * 0.55);
            let c = if y > h * 3 / 4 {
                [30, 60 + (x * 3 % 20) as u8, 40]
            } else if dx * dx + dy * dy < 16.0 {
                [255, 220, 90]
            } else {
                [
                    (250.0 * t + 40.0) as u8,
                    (80.0 + 60.0 * t) as u8,
                    (160.0 - 100.0 * t) as u8,
                ]
            };
            px.extend_from_slice(&[c[0], c[1], c[2], 255]);
        }
    }
    px
}
