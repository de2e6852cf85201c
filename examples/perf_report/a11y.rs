//! `a11y`: the AccessKit tree of a 5,000-widget UI — a full tree build against
//! an incremental update after one label changed, and the idle frame.
//!
//! Scene: a fixed grid (so a text change moves nothing) of standard Labels and
//! Buttons. Times are medians; the one-change update is timed after `update()`
//! ran the layout, so it measures the accessibility pass alone, like the full
//! build it is compared with.

use std::hint::black_box;
use std::time::Instant;

use diegetic::glam::Vec2;
use diegetic::{BoxConstraints, LayoutCtx, Size, Ui, Widget, WidgetId};
use diegetic_widgets::{Button, Label};

use crate::alloc_counter::allocations;
use crate::measure::median;

const WIDGETS: usize = 5_000;
const COLUMNS: usize = 50;
const CELL: Vec2 = Vec2::new(40.0, 12.0);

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

    let full: Vec<f64> = (0..15)
        .map(|_| {
            let t = Instant::now();
            let u = black_box(ui.accessibility_full_update());
            let dt = t.elapsed().as_secs_f64();
            assert!(u.nodes.len() > WIDGETS, "full update lists every node");
            dt
        })
        .collect();
    let full = median(full);

    let mut one = Vec::new();
    let mut nodes = 0;
    for k in 0..201 {
        let id = labels[(k * 37) % labels.len()];
        if let Ok(mut w) = ui.widget_mut(id)
            && let Some(l) = w.downcast_mut::<Label>()
        {
            l.set_text(&format!("C{k:05}"));
        }
        ui.update();
        let t = Instant::now();
        let u = black_box(ui.accessibility_update());
        one.push(t.elapsed().as_secs_f64());
        nodes = nodes.max(u.map_or(0, |u| u.nodes.len()));
    }
    let one = median(one);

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
    println!("a11y_one_change_vs_full: {:.4}", one / full);
    println!("a11y_idle_updates: {idle_some}");
    println!("a11y_idle_allocs: {idle_allocs}");
}
