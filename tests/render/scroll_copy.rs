//! Scroll by copy: a `ScrollView` with an opaque background moves the pixels
//! it already drew when it scrolls by whole texels, repaints only the strip
//! that came into view and its scrollbar's thumb, reports the moved region for
//! upload, and ends up with exactly the pixels of a full repaint.

use diegetic::glam::Vec2;
use diegetic::{Canvas, Color, PixelRect, PointerId, PointerInput, ScrollCopy, Size, Ui};
use diegetic_widgets::{Column, Label, ScrollView};

use crate::host_texture::{HostTexture, Upload};

const W: u32 = 240;
const H: u32 = 320;

fn list_ui() -> Ui {
    list_of(false)
}

/// 60 rows of labels, or of buttons (which hover repaints).
fn list_of(buttons: bool) -> Ui {
    let mut ui = Ui::new(Size::new(W as f32, H as f32));
    let mut column = Column::new();
    for i in 0..60 {
        let text = format!("Row number {i} of the list");
        column = if buttons {
            column.with_child(diegetic_widgets::Button::new(text))
        } else {
            column.with_child(Label::new(text))
        };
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

/// One wheel step of `dy` texels over the middle of the canvas (not rendered).
fn wheel(ui: &mut Ui, dy: f32) {
    ui.pointer_event(
        PointerId::MOUSE,
        PointerInput::Scroll(Vec2::new(0.0, dy)),
        Vec2::new(W as f32 / 2.0, H as f32 / 2.0),
    );
}

fn scroll(ui: &mut Ui, dy: f32) -> (Vec<PixelRect>, u64) {
    wheel(ui, dy);
    let damage = ui.render().to_vec();
    (damage, ui.repainted_texels())
}

#[test]
fn a_whole_texel_scroll_repaints_only_the_strip_that_came_into_view() {
    let mut ui = list_ui();
    let canvas = u64::from(W * H);
    let thumb_height = |ui: &Ui| {
        let view = ui.root().and_then(|r| ui.widget::<ScrollView>(r));
        let thumb = view.and_then(ScrollView::vertical_thumb);
        thumb.and_then(|t| ui.rect(t)).map_or(0.0, |r| r.height())
    };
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
    // The 10 rows that came into view and, in the scrollbar's column, the
    // thumb's old and new place (the track and its gutter keep their
    // pixels: they are left out of the move), nothing else.
    let thumb = thumb_height(&ui);
    assert!(thumb > 20.0 && thumb < H as f32 / 2.0, "thumb {thumb}");
    let bar = (thumb as u64 + 6) * 8;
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

/// A grid of buttons scrolled both ways, and a scroll view inside another,
/// the inner and the outer scrolled in turn and in the same frame: every
/// frame equals a full repaint.
#[test]
fn two_axis_and_nested_views_stay_exact() {
    use diegetic_widgets::{Button, Grid, ScrollAxes};
    let mut ui = Ui::new(Size::new(W as f32, H as f32));
    let mut grid = Grid::new(8);
    for i in 0..96 {
        grid = grid.with_child(Button::new(format!("B{i}")));
    }
    let inner = ScrollView::new(grid)
        .with_axes(ScrollAxes::Both)
        .with_background(Color::rgb(40, 30, 20));
    let mut column = Column::new().gap(6.0);
    for i in 0..4 {
        column = column.with_child(Label::new(format!("Above {i}")));
    }
    column = column.with_child(diegetic_widgets::SizedBox::new(200.0, 160.0).with_child(inner));
    for i in 0..30 {
        column = column.with_child(Label::new(format!("Below {i}")));
    }
    ui.set_root(ScrollView::new(column).with_background(Color::rgb(10, 12, 16)));
    ui.render();
    let at = |ui: &mut Ui, p: Vec2, d: Vec2| {
        ui.pointer_event(PointerId::MOUSE, PointerInput::Scroll(d), p);
    };
    let outer_spot = Vec2::new(20.0, 10.0);
    for (n, d) in [
        Vec2::new(0.0, 30.0),
        Vec2::new(0.0, 12.0),
        Vec2::new(0.0, -5.5),
    ]
    .into_iter()
    .enumerate()
    {
        at(&mut ui, outer_spot, d);
        ui.render();
        assert_matches_full_repaint(&mut ui, &format!("outer scroll {n}"));
    }
    // Wherever the inner view now is, scroll over its middle.
    let Some(inner_rect) = ui
        .paint_order()
        .iter()
        .filter(|item| ui.widget::<ScrollView>(item.id()).is_some())
        .map(|item| item.rect())
        .nth(1)
    else {
        panic!("the inner scroll view is painted");
    };
    let inner_spot = inner_rect.center();
    assert!(
        inner_spot.y < H as f32 - 10.0,
        "the inner view is in sight: {inner_rect:?}"
    );
    for (n, d) in [
        Vec2::new(7.0, 9.0),
        Vec2::new(-3.0, 20.0),
        Vec2::new(2.5, -4.0),
    ]
    .into_iter()
    .enumerate()
    {
        at(&mut ui, inner_spot, d);
        ui.render();
        assert_matches_full_repaint(&mut ui, &format!("inner scroll {n}"));
    }
    // Both in one frame: no copy can serve both, the frame is still exact.
    at(&mut ui, inner_spot, Vec2::new(0.0, 6.0));
    at(&mut ui, outer_spot, Vec2::new(0.0, 8.0));
    ui.render();
    assert_matches_full_repaint(&mut ui, "inner and outer in one frame");
}

/// A texture updated the way a GPU host does it (`HostTexture`): the move
/// from `Damage::moved`, made on the previous frame's texels, then the
/// `Damage::repainted` rects (or `Damage::rects` when `rects`) copied from
/// the canvas.
fn apply_move_then(texture: &mut HostTexture, ui: &mut Ui, rects: bool) -> (bool, u64) {
    let upload = if rects {
        Upload::Rects
    } else {
        Upload::Repainted
    };
    texture.apply(&ui.render_damage(), upload)
}

#[test]
fn a_host_that_makes_the_move_uploads_only_the_strip() {
    let mut ui = list_ui();
    let mut texture = HostTexture::from_pixels(ui.canvas().pixels());
    wheel(&mut ui, 10.0);
    let (moved, uploaded) = apply_move_then(&mut texture, &mut ui, false);
    assert!(moved, "a whole-texel scroll is reported as a move");
    assert!(
        texture.pixels == ui.canvas().pixels(),
        "move + repainted = the canvas"
    );
    let canvas = u64::from(W * H);
    assert!(
        uploaded < canvas / 8,
        "only the strip and the scrollbar are uploaded ({uploaded} of {canvas})"
    );
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig {
        cases: 48,
        failure_persistence: Some(Box::new(
            proptest::test_runner::FileFailurePersistence::WithSource("proptest-regressions"),
        )),
        ..proptest::prelude::ProptestConfig::default()
    })]
    /// Any sequence of scrolls (whole, fractional, larger than the view,
    /// both ways): the previous frame's texture, moved as `Damage::moved`
    /// says and given the `Damage::repainted` rects, is the canvas.
    #[test]
    fn move_then_repainted_rebuilds_the_canvas(steps in proptest::collection::vec(-400.0f32..400.0, 1..8)) {
        let mut ui = list_ui();
        let mut texture = HostTexture::from_pixels(ui.canvas().pixels());
        for (n, dy) in steps.into_iter().enumerate() {
            let dy = if n % 3 == 0 { dy.round() } else { dy };
            wheel(&mut ui, dy);
            apply_move_then(&mut texture, &mut ui, false);
            proptest::prop_assert!(texture.pixels == ui.canvas().pixels(), "after step {} ({})", n, dy);
        }
    }

    /// Under `ScrollCopy::Host`, any sequence of scrolls and hovers: the
    /// host's texture, moved as `Damage::moved` says and given
    /// `Damage::rects` from the canvas, is a full repaint of the UI.
    #[test]
    fn host_moves_then_rects_rebuild_the_picture(
        steps in proptest::collection::vec((-400.0f32..400.0, 0.0f32..1.0), 1..8),
    ) {
        let mut ui = list_of(true);
        ui.set_scroll_copy(ScrollCopy::Host);
        let mut texture = HostTexture::from_pixels(ui.canvas().pixels());
        for (n, (dy, hover)) in steps.into_iter().enumerate() {
            let dy = if n % 3 == 0 { dy.round() } else { dy };
            let at = Vec2::new(W as f32 / 2.0, hover * H as f32);
            ui.pointer_event(PointerId::MOUSE, PointerInput::Move, at);
            ui.pointer_event(PointerId::MOUSE, PointerInput::Scroll(Vec2::new(0.0, dy)), at);
            apply_move_then(&mut texture, &mut ui, true);
            proptest::prop_assert!(texture.pixels == full_repaint(&mut ui), "after step {} ({})", n, dy);
        }
    }
}

/// The full picture of `ui` now, painted from scratch.
fn full_repaint(ui: &mut Ui) -> Vec<u8> {
    let mut full = Canvas::default();
    ui.render_full_into(&mut full);
    full.pixels().to_vec()
}

#[test]
fn under_host_scroll_copy_the_canvas_skips_the_move_and_the_rects_are_the_strip() {
    let mut ui = list_ui();
    ui.set_scroll_copy(ScrollCopy::Host);
    assert_eq!(ui.scroll_copy(), ScrollCopy::Host);
    let mut texture = HostTexture::from_pixels(ui.canvas().pixels());
    let before = texture.pixels.clone();
    wheel(&mut ui, 10.0);
    let (moved, uploaded) = apply_move_then(&mut texture, &mut ui, true);
    assert!(moved, "the move is reported for the host to make");
    let canvas = u64::from(W * H);
    assert!(
        uploaded < canvas / 8,
        "the rects are the strip and the scrollbar only ({uploaded} of {canvas})"
    );
    assert!(
        texture.pixels == full_repaint(&mut ui),
        "the host's texture is the new picture"
    );
    // The canvas did not move: away from the strip and the scrollbar it
    // still holds the previous frame's texels.
    let row = W as usize * 4;
    let middle = (H as usize / 2) * row;
    assert_eq!(
        ui.canvas().pixels()[middle..middle + row / 2],
        before[middle..middle + row / 2],
        "the canvas's moved region was left alone"
    );
    // Back to the canvas making moves: the next render repaints it whole.
    ui.set_scroll_copy(ScrollCopy::Canvas);
    let rects = ui.render().to_vec();
    assert_eq!(rects, vec![PixelRect::new(0, 0, W, H)]);
    assert_matches_full_repaint(&mut ui, "after switching back to ScrollCopy::Canvas");
}
