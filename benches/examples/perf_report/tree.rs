//! `tree` section: a 10,000-widget UI (100 rows of 50 Labels and 50 Buttons
//! in a column) — building it, its first update (every widget laid out and
//! composed), the update after one label's text changed, and the heap each
//! widget costs.
//!
//! The one-change update is what a game does every frame a score or a timer
//! changes; it must stay a tiny fraction of laying out the whole tree.

use std::cell::RefCell;
use std::hint::black_box;

use diegetic::{CacheLimits, Size, Ui, WidgetId};
use diegetic_widgets::{Button, Column, Label, Row};

use crate::alloc_counter::live_bytes;
use diegetic_benches::{interleaved, time};

const ROWS: usize = 100;
const PER_ROW: usize = 100;
/// Interleaved timing rounds.
const ROUNDS: usize = 15;
/// One-label changes timed a round (their mean is the round's figure).
const CHANGES: usize = 50;

/// The scene: a column of rows, each alternating Label and Button. Returns
/// the UI (not yet updated) and the labels' ids.
fn build() -> (Ui, Vec<WidgetId>) {
    build_in(Ui::new(Size::new(4096.0, 2048.0)))
}

/// [`build`] into `ui`.
fn build_in(mut ui: Ui) -> (Ui, Vec<WidgetId>) {
    let root = ui.set_root(Column::new().gap(2.0));
    let mut labels = Vec::with_capacity(ROWS * PER_ROW / 2);
    for r in 0..ROWS {
        let Ok(row) = ui.add_child(root, Row::new().gap(2.0)) else {
            continue;
        };
        for c in 0..PER_ROW {
            let i = r * PER_ROW + c;
            if c % 2 == 0 {
                if let Ok(id) = ui.add_child(row, Label::new(format!("L{i:05}"))) {
                    labels.push(id);
                }
            } else {
                let _ = ui.add_child(row, Button::new(format!("B{i:05}")));
            }
        }
    }
    (ui, labels)
}

pub fn run() {
    // Heap per widget: the live bytes the tree holds after its first update
    // (layout and compose done; nothing rendered, so no glyph is cached),
    // less an empty `Ui`'s, over the widget count.
    // A first UI and tree, dropped, so that what is allocated once per
    // process (the default font's parsed tables) is not counted.
    drop(build());
    // The text caches are left out like the glyph cache: with a glyph
    // budget of 0 the shaped-word cache (which the same budget bounds, and
    // which would hold all 10,000 distinct words here) keeps nothing.
    let no_text_cache = |ui: &mut Ui| {
        ui.set_cache_limits(CacheLimits {
            glyph_bytes: 0,
            ..CacheLimits::DEFAULT
        });
    };
    let empty_start = live_bytes();
    let mut empty = Ui::new(Size::new(4096.0, 2048.0));
    no_text_cache(&mut empty);
    let empty_bytes = live_bytes() - empty_start;
    drop(empty);
    let start = live_bytes();
    let mut fresh = Ui::new(Size::new(4096.0, 2048.0));
    no_text_cache(&mut fresh);
    let (mut ui, labels) = build_in(fresh);
    ui.update();
    let tree_bytes = live_bytes() - start - empty_bytes;
    let widgets = ui.len();
    let bytes_per_widget = tree_bytes as f64 / widgets as f64;
    // The timed updates run with the text caches a game has.
    ui.set_cache_limits(CacheLimits::DEFAULT);

    let steady = RefCell::new(ui);
    let mut k = 0;
    let rounds = interleaved(
        ROUNDS,
        &mut [
            // Building the tree (its drop untimed).
            &mut |_| {
                let mut built = None;
                let dt = time(|| built = Some(black_box(build())));
                drop(built);
                dt
            },
            // The first update of a fresh tree: every widget laid out.
            &mut |_| {
                let (mut ui, _) = build();
                let dt = time(|| ui.update());
                assert!(
                    labels.first().is_some_and(|l| ui.rect(*l).is_some()),
                    "the first update places the widgets"
                );
                dt
            },
            // One label's text changed, then the update.
            &mut |_| {
                let mut ui = steady.borrow_mut();
                let mut secs = 0.0;
                for _ in 0..CHANGES {
                    let id = labels[(k * 37) % labels.len()];
                    if let Ok(mut w) = ui.widget_mut(id)
                        && let Some(l) = w.downcast_mut::<Label>()
                    {
                        l.set_text(&format!("C{k:05}"));
                    }
                    k += 1;
                    secs += time(|| ui.update());
                }
                secs / CHANGES as f64
            },
        ],
    );

    println!("tree_widgets: {widgets}");
    println!("bytes_per_widget: {bytes_per_widget:.0}");
    println!(
        "widget_struct_bytes_label_button: {} {}",
        std::mem::size_of::<Label>(),
        std::mem::size_of::<Button>()
    );
    println!("build_10k_ms: {:.2}", rounds.median(0) * 1e3);
    println!("full_layout_10k_ms: {:.2}", rounds.median(1) * 1e3);
    println!("update_one_change_us: {:.1}", rounds.median(2) * 1e6);
    rounds
        .ratio(2, 1)
        .print("update_one_change_vs_full_layout", 5);
}
