//! `a11y`: the AccessKit tree of a 5,000-widget UI — a full tree build against
//! an incremental update after one label changed, and the idle frame.
//!
//! Scene: a fixed grid (so a text change moves nothing) of standard Labels and
//! Buttons. Times are medians of interleaved rounds; the one-change update is timed after `update()`
//! ran the layout, so it measures the accessibility pass alone, like the full
//! build it is compared with.

use std::cell::RefCell;
use std::hint::black_box;

use diegetic::glam::Vec2;
use diegetic::{BoxConstraints, LayoutCtx, Size, Ui, Widget, WidgetId};
use diegetic_widgets::{Button, Label};

use crate::alloc_counter::allocations;
use diegetic_benches::{interleaved, time};

const WIDGETS: usize = 5_000;
const COLUMNS: usize = 50;
const CELL: Vec2 = Vec2::new(40.0, 12.0);
/// Interleaved timing rounds.
const ROUNDS: usize = 31;
/// One-label changes a round.
const CHANGES: usize = 10;

/// Lays children out in fixed cells, row-major.
struct FixedGrid;

impl Widget for FixedGrid {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        for (i, c) in cx.children().into_iter().enumerate() {
            let cell = Vec2::new((i % COLUMNS) as f32, (i / COLUMNS) as f32) * CELL;
            cx.layout_child(c, BoxConstraints::tight(Size::new(CELL.x, CELL.y)));
            cx.place_child(c, cell);
        }
        bc.constrain(bc.max)
    }

    fn accepts_pointer(&self) -> bool {
        false
    }
}

pub fn run() {
    let rows = WIDGETS.div_ceil(COLUMNS);
    let mut ui = Ui::new(Size::new(COLUMNS as f32 * CELL.x, rows as f32 * CELL.y));
    let root = ui.set_root(FixedGrid);
    let mut labels: Vec<WidgetId> = Vec::new();
    for i in 0..WIDGETS - 1 {
        if i % 2 == 0 {
            labels.push(
                ui.add_child(root, Label::new(format!("L{i:05}")))
                    .unwrap_or(root),
            );
        } else {
            ui.add_child(root, Button::new(format!("B{i:05}")))
                .unwrap_or(root);
        }
    }
    ui.update();
    // The first update carries everything; take it out of the way.
    black_box(ui.accessibility_update());
    let ui_cell = RefCell::new(ui);

    // Interleaved: the full build, and CHANGES one-label changes a round
    // (the text change and layout untimed, the accessibility pass timed).
    let mut nodes = 0;
    let mut k = 0;
    let rounds = interleaved(
        ROUNDS,
        &mut [
            &mut |_| {
                let mut ui = ui_cell.borrow_mut();
                // Kept past the clock: its drop is not part of the build.
                let mut u = None;
                let dt = time(|| u = Some(black_box(ui.accessibility_full_update())));
                let listed = u.map_or(0, |u| u.nodes.len());
                assert!(listed > WIDGETS, "full update lists every node");
                dt
            },
            &mut |_| {
                let mut ui = ui_cell.borrow_mut();
                let mut secs = 0.0;
                for _ in 0..CHANGES {
                    let id = labels[(k * 37) % labels.len()];
                    if let Ok(mut w) = ui.widget_mut(id)
                        && let Some(l) = w.downcast_mut::<Label>()
                    {
                        l.set_text(&format!("C{k:05}"));
                    }
                    k += 1;
                    ui.update();
                    let mut u = None;
                    secs += time(|| u = black_box(ui.accessibility_update()));
                    nodes = nodes.max(u.map_or(0, |u| u.nodes.len()));
                }
                secs / CHANGES as f64
            },
        ],
    );
    let mut ui = ui_cell.into_inner();
    let (full, one) = (rounds.median(0), rounds.median(1));

    let before = allocations();
    let mut idle_some = 0;
    for _ in 0..1_000 {
        idle_some += usize::from(black_box(ui.accessibility_update()).is_some());
    }
    let idle_allocs = allocations() - before;

    println!("a11y_widgets: {}", ui.len());
    println!("a11y_full_update_us: {:.0}", full * 1e6);
    println!("a11y_one_change_us: {:.2}", one * 1e6);
    println!("a11y_one_change_nodes: {nodes}");
    rounds.ratio(1, 0).print("a11y_one_change_vs_full", 4);
    println!("a11y_idle_updates: {idle_some}");
    println!("a11y_idle_allocs: {idle_allocs}");
}
