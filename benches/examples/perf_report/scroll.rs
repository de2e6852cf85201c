//! `scroll` section: a full-canvas list (a `ScrollView` with an opaque
//! background over 150 buttons, 1024² texels — a level-select menu)
//! scrolled by 10 texels at a time. A scroll by copy moves the pixels
//! already drawn and repaints only the strip that came into view and the
//! scrollbar: the share of the canvas repainted, and the time of such a
//! frame against a full redraw of the same UI, interleaved. The same over
//! plain labels (`_labels`), which draw so fast that moving 4 MiB of pixels
//! is most of the frame. `scroll_frame_vs_full` is the frame of a host that
//! makes the move on the GPU (`ScrollCopy::Host`); `_canvas_move_` the frame
//! in which the CPU canvas moves its 4 MiB as well (the default).

use std::cell::RefCell;

use diegetic::glam::Vec2;
use diegetic::{Color, PixelRect, PointerId, PointerInput, ScrollCopy, Size, Ui};
use diegetic_widgets::{Button, Column, Label, ScrollView};

use diegetic_benches::{interleaved, time};

const SIDE: u32 = 1024;
const ROWS: usize = 150;
const ROUNDS: usize = 21;
/// Frames timed a round (their mean is the round's figure).
const FRAMES: usize = 8;
const STEP: f32 = 10.0;

fn list(buttons: bool) -> Ui {
    let mut ui = Ui::new(Size::new(SIDE as f32, SIDE as f32));
    let mut column = Column::new().gap(4.0);
    for i in 0..ROWS {
        let text = format!("Row {i:03}: a line of the list that fills the width");
        column = if buttons {
            column.with_child(Button::new(text))
        } else {
            column.with_child(Label::new(text))
        };
    }
    ui.set_root(ScrollView::new(column).with_background(Color::rgb(16, 18, 26)));
    ui.render();
    ui
}

/// One wheel step of `dy` texels over the list, rendered; returns the
/// uploaded texels.
fn scroll(ui: &mut Ui, dy: f32) -> u64 {
    let centre = Vec2::splat(SIDE as f32 / 2.0);
    ui.pointer_event(
        PointerId::MOUSE,
        PointerInput::Scroll(Vec2::new(0.0, dy)),
        centre,
    );
    ui.render().iter().map(PixelRect::area).sum()
}

pub fn run() {
    measure(true, "");
    measure(false, "_labels");
}

fn measure(buttons: bool, suffix: &str) {
    let canvas = f64::from(SIDE * SIDE);
    let mut ui = list(buttons);
    // Away from the top first, so steps both ways stay inside the list.
    for _ in 0..20 {
        scroll(&mut ui, STEP);
    }
    let uploaded = scroll(&mut ui, STEP);
    let repainted = ui.repainted_texels();
    // What a host that makes `Damage::moved` on the GPU uploads: the
    // repainted rects only (same step once more, the other way).
    let centre = Vec2::splat(SIDE as f32 / 2.0);
    ui.pointer_event(
        PointerId::MOUSE,
        PointerInput::Scroll(Vec2::new(0.0, -STEP)),
        centre,
    );
    let damage = ui.render_damage();
    let moved = damage.moved().is_some();
    let after_move: u64 = damage.repainted().iter().map(PixelRect::area).sum();
    println!(
        "scroll_repaint_pixel_fraction{suffix}: {:.4}",
        repainted as f64 / canvas
    );
    println!(
        "scroll_upload_pixel_fraction{suffix}: {:.4}",
        uploaded as f64 / canvas
    );
    println!(
        "scroll_upload_after_gpu_move_pixel_fraction{suffix}: {:.4}{}",
        after_move as f64 / canvas,
        if moved { "" } else { " (no move reported)" }
    );

    // The same list with the host making the moves (`ScrollCopy::Host`, what
    // a GPU host such as `GpuMipTexture::update_damage` does): the canvas
    // skips moving its texels.
    let mut host = list(buttons);
    host.set_scroll_copy(ScrollCopy::Host);
    for _ in 0..20 {
        scroll(&mut host, STEP);
    }
    let ui = RefCell::new(ui);
    let host = RefCell::new(host);
    let frames = |ui: &RefCell<Ui>, round: usize| {
        let mut ui = ui.borrow_mut();
        // Down on even rounds, back up on odd ones.
        let dy = if round.is_multiple_of(2) { STEP } else { -STEP };
        time(|| {
            for _ in 0..FRAMES {
                scroll(&mut ui, dy);
            }
        }) / FRAMES as f64
    };
    let rounds = interleaved(
        ROUNDS,
        &mut [
            &mut |round| frames(&host, round),
            &mut |round| frames(&ui, round),
            &mut |_| {
                let mut ui = ui.borrow_mut();
                time(|| {
                    for _ in 0..FRAMES {
                        ui.request_full_repaint();
                        ui.render();
                    }
                }) / FRAMES as f64
            },
        ],
    );
    println!("scroll_frame_us{suffix}: {:.1}", rounds.median(0) * 1e6);
    println!(
        "scroll_frame_canvas_move_us{suffix}: {:.1}",
        rounds.median(1) * 1e6
    );
    println!(
        "scroll_full_redraw_us{suffix}: {:.1}",
        rounds.median(2) * 1e6
    );
    // A frame of a host that makes the move on the GPU (`ScrollCopy::Host`).
    rounds
        .ratio(0, 2)
        .print(&format!("scroll_frame_vs_full{suffix}"), 3);
    // A frame in which the CPU canvas moves its texels too (the default).
    rounds
        .ratio(1, 2)
        .print(&format!("scroll_frame_canvas_move_vs_full{suffix}"), 3);
}
