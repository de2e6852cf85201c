//! Scroll by copy: a `ScrollView` with an opaque background moves the pixels
//! it already drew when it scrolls by whole texels, repaints only the strip
//! that came into view and its scrollbar, reports the moved region for
//! upload, and ends up with exactly the pixels of a full repaint.

use diegetic::glam::Vec2;
use diegetic::{Canvas, Color, PixelRect, PointerId, PointerInput, Size, Ui};
use diegetic_widgets::{Column, Label, ScrollView};

const W: u32 = 240;
const H: u32 = 320;

fn list_ui() -> Ui {
    let mut ui = Ui::new(Size::new(W as f32, H as f32));
    let mut column = Column::new();
    for i in 0..60 {
        column = column.with_child(Label::new(format!("Row number {i} of the list")));
    }
    ui.set_root(ScrollView::new(column).with_background(Color::rgb(18, 20, 28)));
    ui.render();
    ui
}

fn assert_matches_full_repaint(ui: &mut Ui, what: &str) {
    let mut full = Canvas::default();
    ui.render_full_into(&mut full);
    assert!(
        ui.canvas().pixels() == full.pixels(),
        "{what}: the canvas differs from a full repaint"
    );
}

fn scroll(ui: &mut Ui, dy: f32) -> (Vec<PixelRect>, u64) {
    ui.pointer_event(
        PointerId::MOUSE,
        PointerInput::Scroll(Vec2::new(0.0, dy)),
        Vec2::new(W as f32 / 2.0, H as f32 / 2.0),
    );
    let damage = ui.render().to_vec();
    (damage, ui.repainted_texels())
}

#[test]
fn a_whole_texel_scroll_repaints_only_the_strip_that_came_into_view() {
    let mut ui = list_ui();
    let canvas = u64::from(W * H);
    let (damage, repainted) = scroll(&mut ui, 10.0);
    assert!(
        !damage.is_empty(),
        "the moved pixels are reported for upload"
    );
    let uploaded: u64 = damage.iter().map(PixelRect::area).sum();
    assert!(
        uploaded > canvas / 2,
        "the moved region is reported ({uploaded} of {canvas} texels)"
    );
    // The 10 rows that came into view and the scrollbar column (its 6-texel
    // track and a little of the thumb's travel), nothing else.
    let bar = u64::from(H) * 8;
    assert!(
        repainted <= 10 * u64::from(W) + bar,
        "repainted {repainted} of {canvas} texels"
    );
    assert_matches_full_repaint(&mut ui, "after scrolling 10 texels");

    // Back up, by more, and by less than a texel: every amount ends exact.
    for dy in [-25.0, 3.0, 0.5, -7.25, 400.0, -1000.0] {
        scroll(&mut ui, dy);
        assert_matches_full_repaint(&mut ui, &format!("after scrolling {dy} texels"));
    }
}

#[test]
fn without_an_opaque_background_the_view_is_repainted() {
    let mut ui = Ui::new(Size::new(W as f32, H as f32));
    let mut column = Column::new();
    for i in 0..60 {
        column = column.with_child(Label::new(format!("Row {i}")));
    }
    ui.set_root(ScrollView::new(column).with_background(Color::rgba(18, 20, 28, 200)));
    ui.render();
    let (_, repainted) = scroll(&mut ui, 10.0);
    assert!(
        repainted * 2 > u64::from(W * H),
        "a translucent view repaints what it shows ({repainted} texels)"
    );
    assert_matches_full_repaint(&mut ui, "translucent view");
}
