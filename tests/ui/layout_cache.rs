//! Layout re-runs only for the subtrees that asked: changing one leaf lays out
//! its ancestor chain, never its untouched siblings' subtrees.

#![allow(clippy::unwrap_used, reason = "tests fail loudly on purpose")]

use crate::common;

use common::{Counter, Probe};
use diegetic::{BoxConstraints, InsertCtx, LayoutCtx, Size, Ui, Widget, WidgetId};
use diegetic_widgets::{Column, Row};

/// Counts `layout` calls of any widget.
struct Counted<W> {
    inner: W,
    count: Counter,
}

impl<W: Widget> Widget for Counted<W> {
    fn on_insert(&mut self, cx: &mut InsertCtx<'_>) {
        self.inner.on_insert(cx);
    }
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        self.count.set(self.count.get() + 1);
        self.inner.layout(cx, bc)
    }

    fn accepts_pointer(&self) -> bool {
        false
    }
}

struct Tree {
    ui: Ui,
    /// Every widget with its layout counter.
    counters: Vec<(WidgetId, Counter)>,
    leaves: Vec<WidgetId>,
    columns: Vec<WidgetId>,
    root: WidgetId,
}

/// Root Row → 3 Columns → 3 leaf probes each.
fn build() -> Tree {
    let mut ui = Ui::new(Size::new(300.0, 200.0));
    let rc = Counter::new(0);
    let root = ui.set_root(Counted {
        inner: Row::new().gap(4.0),
        count: rc.clone(),
    });
    let mut counters = vec![(root, rc)];
    let (mut leaves, mut columns) = (vec![], vec![]);
    for _ in 0..3 {
        let cc = Counter::new(0);
        let col = ui
            .add_child(
                root,
                Counted {
                    inner: Column::new().gap(2.0),
                    count: cc.clone(),
                },
            )
            .unwrap();
        counters.push((col, cc));
        columns.push(col);
        for _ in 0..3 {
            let p = Probe::new("leaf", 20.0, 10.0);
            let lc = p.layouts.clone();
            let leaf = ui.add_child(col, p).unwrap();
            counters.push((leaf, lc));
            leaves.push(leaf);
        }
    }
    ui.update();
    Tree {
        ui,
        counters,
        leaves,
        columns,
        root,
    }
}

fn snapshot(t: &Tree) -> Vec<usize> {
    t.counters.iter().map(|(_, c)| c.get()).collect()
}

#[test]
fn changing_one_leaf_relayouts_only_its_ancestor_chain() {
    let mut t = build();
    assert!(
        snapshot(&t).iter().all(|&n| n == 1),
        "first layout runs everything once"
    );
    let before = snapshot(&t);
    let leaf = t.leaves[4]; // middle leaf of the middle column
    t.ui.widget_mut(leaf)
        .unwrap()
        .downcast_mut::<Probe>()
        .unwrap()
        .size = Size::new(30.0, 25.0);
    t.ui.update();
    let after = snapshot(&t);
    let chain = [t.root, t.columns[1], leaf];
    for (k, (id, _)) in t.counters.iter().enumerate() {
        let ran = after[k] - before[k];
        if chain.contains(id) {
            assert_eq!(ran, 1, "{id:?} on the chain runs once");
        } else {
            assert_eq!(ran, 0, "{id:?} is untouched");
        }
    }
    // Siblings below the grown leaf moved without being laid out.
    let below = t.leaves[5];
    assert_eq!(t.ui.rect(below).unwrap().min.y, 10.0 + 2.0 + 25.0 + 2.0);
    // An idle update runs nothing.
    let idle = snapshot(&t);
    t.ui.update();
    assert_eq!(snapshot(&t), idle);
}

#[test]
fn a_paint_request_or_scroll_runs_no_layout_and_a_resize_runs_all() {
    let mut t = build();
    let before = snapshot(&t);
    t.ui.widget_mut(t.leaves[0]).unwrap().request_paint();
    t.ui.widget_mut(t.columns[2])
        .unwrap()
        .set_scroll_offset(diegetic::glam::Vec2::new(0.0, 5.0));
    t.ui.update();
    assert_eq!(snapshot(&t), before);
    assert_eq!(
        t.ui.rect(t.leaves[6]).unwrap().min.y,
        -5.0,
        "content translated by the scroll offset"
    );
    t.ui.set_canvas_size(Size::new(310.0, 200.0));
    t.ui.update();
    // The root gets new tight constraints; the columns get the same loose ones
    // from the row, so they stay cached.
    let after = snapshot(&t);
    assert_eq!(after[0], before[0] + 1);
    assert_eq!(after[1..], before[1..]);
}
