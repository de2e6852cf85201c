//! The compose pass's incremental walk (widgets that only moved, resized or
//! scrolled) against a full one: after random batches of edits, a UI that
//! was updated after every batch has the same rects, clips, paint order
//! (with layers, enabled state and paint bounds) and hit-test answers as a
//! UI built fresh in the final state. Debug builds also check every compose
//! against a full recomputation inside the library.

#![allow(clippy::unwrap_used, reason = "tests fail loudly on purpose")]

use std::collections::HashMap;

use crate::common::Probe;
use diegetic::glam::Vec2;
use diegetic::{PopupOptions, Rect, Size, Ui, WidgetId};
use diegetic_widgets::{Button, Column, Label, Row};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

const CANVAS: f32 = 100.0;

/// One widget of the model: a `Probe` placing its children at their rects.
#[derive(Clone, Debug)]
struct Node {
    parent: Option<usize>,
    /// Where the parent places it (for a popup root: its size only).
    rect: Rect,
    children: Vec<usize>,
    scroll: Vec2,
    visible: bool,
    enabled: bool,
    clip: bool,
    button: bool,
    alive: bool,
}

impl Node {
    fn new(parent: Option<usize>, rect: Rect, button: bool) -> Self {
        Self {
            parent,
            rect,
            children: Vec::new(),
            scroll: Vec2::ZERO,
            visible: true,
            enabled: true,
            clip: false,
            button,
            alive: true,
        }
    }
}

/// Node 0 is the base root, node 1 a popup's root.
struct Model {
    nodes: Vec<Node>,
}

const ROOT: usize = 0;
const POPUP: usize = 1;
/// Nodes 2.. are a grid of small fillers under the root, enough for the hit
/// index to have cells small enough that big widgets are kept apart as wide
/// ones; the random nodes follow.
const FILLERS: usize = 256;
const FIRST_RANDOM: usize = 2 + FILLERS;

fn probe(button: bool, size: Size) -> Probe {
    if button {
        Probe::button("n", size.width, size.height)
    } else {
        Probe::new("n", size.width, size.height)
    }
}

impl Model {
    fn child_rects(&self, i: usize) -> Vec<Rect> {
        self.nodes[i]
            .children
            .iter()
            .map(|&c| self.nodes[c].rect)
            .collect()
    }

    /// Builds the model's state in a new UI; returns it and each node's id.
    fn build(&self) -> (Ui, Vec<Option<WidgetId>>) {
        let mut ui = Ui::new(Size::new(CANVAS, CANVAS));
        let mut ids = vec![None; self.nodes.len()];
        ids[ROOT] = Some(
            ui.set_root(probe(false, Size::new(CANVAS, CANVAS)).children(&self.child_rects(ROOT))),
        );
        let popup = &self.nodes[POPUP];
        ids[POPUP] = Some(
            ui.open_popup(
                None,
                probe(popup.button, popup.rect.size()).children(&self.child_rects(POPUP)),
                PopupOptions::anchored(Rect::new(30.0, 20.0, 10.0, 10.0)),
            )
            .unwrap(),
        );
        let mut stack = vec![ROOT, POPUP];
        while let Some(i) = stack.pop() {
            let id = ids[i].unwrap();
            for &c in &self.nodes[i].children {
                let n = &self.nodes[c];
                let cid = ui
                    .add_child(
                        id,
                        probe(n.button, n.rect.size()).children(&self.child_rects(c)),
                    )
                    .unwrap();
                ids[c] = Some(cid);
                stack.push(c);
            }
            let n = &self.nodes[i];
            let mut w = ui.widget_mut(id).unwrap();
            w.set_scroll_offset(n.scroll);
            w.set_visible(n.visible);
            w.set_enabled(n.enabled);
            w.set_clip(n.clip);
        }
        ui.update();
        (ui, ids)
    }

    fn alive(&self) -> Vec<usize> {
        (0..self.nodes.len())
            .filter(|&i| self.nodes[i].alive)
            .collect()
    }

    /// The live node `pick` chooses, if any besides the two roots: three
    /// times in four one of the random ones when there are any, else any
    /// (fillers included).
    fn pick_child(&self, pick: usize) -> Option<usize> {
        let alive: Vec<usize> = self.alive().into_iter().filter(|&i| i > POPUP).collect();
        let random: Vec<usize> = alive
            .iter()
            .copied()
            .filter(|&i| i >= FIRST_RANDOM)
            .collect();
        let from = if !pick.is_multiple_of(4) && !random.is_empty() {
            random
        } else {
            alive
        };
        (!from.is_empty()).then(|| from[(pick / 4) % from.len()])
    }

    fn pick_any(&self, pick: usize) -> usize {
        match self.pick_child(pick) {
            Some(i) if !pick.is_multiple_of(8) => i,
            _ => [ROOT, POPUP][(pick / 8) % 2],
        }
    }
}

#[derive(Clone, Debug)]
enum Edit {
    Move(usize, f32, f32),
    Resize(usize, f32, f32),
    Scroll(usize, f32, f32),
    Insert(usize, Rect, bool),
    Remove(usize),
    Visible(usize),
    Enabled(usize),
    Clip(usize),
}

fn half(lo: i32, hi: i32) -> impl Strategy<Value = f32> {
    (lo * 2..hi * 2).prop_map(|v| v as f32 / 2.0)
}

fn rect() -> impl Strategy<Value = Rect> {
    (half(-20, 90), half(-20, 90), half(0, 60), half(0, 60))
        .prop_map(|(x, y, w, h)| Rect::new(x, y, w, h))
}

/// Mostly geometry-only edits (the incremental walk), some structural ones.
fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        4 => (any::<usize>(), half(-30, 30), half(-30, 30)).prop_map(|(p, x, y)| Edit::Move(p, x, y)),
        3 => (any::<usize>(), half(0, 60), half(0, 60)).prop_map(|(p, w, h)| Edit::Resize(p, w, h)),
        3 => (any::<usize>(), half(-40, 40), half(-40, 40)).prop_map(|(p, x, y)| Edit::Scroll(p, x, y)),
        2 => (any::<usize>(), rect(), any::<bool>()).prop_map(|(p, r, b)| Edit::Insert(p, r, b)),
        1 => any::<usize>().prop_map(Edit::Remove),
        1 => any::<usize>().prop_map(Edit::Visible),
        1 => any::<usize>().prop_map(Edit::Enabled),
        1 => any::<usize>().prop_map(Edit::Clip),
    ]
}

/// Applies `edit` to the model and to `ui` (whose ids are `ids`).
fn apply(model: &mut Model, ui: &mut Ui, ids: &mut Vec<Option<WidgetId>>, edit: &Edit) {
    // Tells a parent where its children now go.
    fn relayout(model: &Model, ui: &mut Ui, ids: &[Option<WidgetId>], parent: usize) {
        let rects = model.child_rects(parent);
        let mut w = ui.widget_mut(ids[parent].unwrap()).unwrap();
        w.downcast_mut::<Probe>().unwrap().child_rects = rects;
        w.request_layout();
    }
    match *edit {
        Edit::Move(pick, dx, dy) => {
            if let Some(i) = model.pick_child(pick) {
                let r = model.nodes[i].rect;
                model.nodes[i].rect = r.translate(Vec2::new(dx, dy));
                relayout(model, ui, ids, model.nodes[i].parent.unwrap());
            }
        }
        Edit::Resize(pick, w, h) => {
            if let Some(i) = model.pick_child(pick) {
                let r = model.nodes[i].rect;
                model.nodes[i].rect = Rect::new(r.min.x, r.min.y, w, h);
                relayout(model, ui, ids, model.nodes[i].parent.unwrap());
            }
        }
        Edit::Scroll(pick, x, y) => {
            let i = model.pick_any(pick);
            model.nodes[i].scroll = Vec2::new(x, y);
            ui.widget_mut(ids[i].unwrap())
                .unwrap()
                .set_scroll_offset(Vec2::new(x, y));
        }
        Edit::Insert(pick, r, button) => {
            let parent = model.pick_any(pick);
            let i = model.nodes.len();
            model.nodes.push(Node::new(Some(parent), r, button));
            model.nodes[parent].children.push(i);
            let id = ui
                .add_child(ids[parent].unwrap(), probe(button, r.size()))
                .unwrap();
            ids.push(Some(id));
            relayout(model, ui, ids, parent);
        }
        Edit::Remove(pick) => {
            if let Some(i) = model.pick_child(pick) {
                let parent = model.nodes[i].parent.unwrap();
                model.nodes[parent].children.retain(|&c| c != i);
                let mut stack = vec![i];
                while let Some(k) = stack.pop() {
                    model.nodes[k].alive = false;
                    stack.extend(model.nodes[k].children.iter().copied());
                }
                ui.remove(ids[i].unwrap()).unwrap();
                relayout(model, ui, ids, parent);
            }
        }
        Edit::Visible(pick) => {
            let i = model.pick_any(pick);
            let v = !model.nodes[i].visible;
            model.nodes[i].visible = v;
            ui.widget_mut(ids[i].unwrap()).unwrap().set_visible(v);
        }
        Edit::Enabled(pick) => {
            let i = model.pick_any(pick);
            let e = !model.nodes[i].enabled;
            model.nodes[i].enabled = e;
            ui.widget_mut(ids[i].unwrap()).unwrap().set_enabled(e);
        }
        Edit::Clip(pick) => {
            let i = model.pick_any(pick);
            let c = !model.nodes[i].clip;
            model.nodes[i].clip = c;
            ui.widget_mut(ids[i].unwrap()).unwrap().set_clip(c);
        }
    }
}

type PaintRow = (usize, Rect, Rect, u16, bool, Rect);

/// The paint order as model nodes with what each item reports.
fn paint_rows(ui: &Ui, node_of: &HashMap<WidgetId, usize>) -> Vec<PaintRow> {
    ui.paint_order()
        .iter()
        .map(|p| {
            (
                node_of[&p.id()],
                p.rect(),
                p.clip(),
                p.layer(),
                p.enabled(),
                p.paint_bounds(),
            )
        })
        .collect()
}

/// The incrementally updated `ui` answers like one built fresh from `model`.
fn same_as_fresh(model: &Model, ui: &Ui, ids: &[Option<WidgetId>]) -> Result<(), TestCaseError> {
    let (fresh, fresh_ids) = model.build();
    let node_of = |ids: &[Option<WidgetId>]| -> HashMap<WidgetId, usize> {
        model
            .alive()
            .into_iter()
            .map(|i| (ids[i].unwrap(), i))
            .collect()
    };
    let (live_nodes, fresh_nodes) = (node_of(ids), node_of(&fresh_ids));
    for i in model.alive() {
        let (a, b) = (ids[i].unwrap(), fresh_ids[i].unwrap());
        prop_assert_eq!(ui.rect(a), fresh.rect(b), "rect of node {}", i);
        prop_assert_eq!(ui.clip_rect(a), fresh.clip_rect(b), "clip of node {}", i);
    }
    prop_assert_eq!(
        paint_rows(ui, &live_nodes),
        paint_rows(&fresh, &fresh_nodes)
    );
    let mut buf = Vec::new();
    for y in 0..=40 {
        for x in 0..=40 {
            let p = Vec2::new(x as f32 * 2.5 - 0.25, y as f32 * 2.5 + 0.3);
            ui.hit_test_all_into(p, &mut buf);
            let live: Vec<usize> = buf.iter().map(|id| live_nodes[id]).collect();
            fresh.hit_test_all_into(p, &mut buf);
            let want: Vec<usize> = buf.iter().map(|id| fresh_nodes[id]).collect();
            prop_assert_eq!(&live, &want, "hit_test_all at {:?}", p);
            prop_assert_eq!(
                ui.hit_test_with_radius(p, 3.0).map(|id| live_nodes[&id]),
                fresh
                    .hit_test_with_radius(p, 3.0)
                    .map(|id| fresh_nodes[&id]),
                "hit_test_with_radius at {:?}",
                p
            );
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 128,
        // Past failures are kept next to this file; by default proptest
        // would keep them in tests/proptest-regressions/, apart from it.
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::default()
    })]

    #[test]
    fn incremental_compose_equals_fresh_ui(
        start in prop::collection::vec((any::<usize>(), rect(), any::<bool>()), 1..20),
        batches in prop::collection::vec(prop::collection::vec(edit(), 1..5), 1..8),
    ) {
        let mut model = Model {
            nodes: vec![
                Node::new(None, Rect::new(0.0, 0.0, CANVAS, CANVAS), false),
                Node::new(None, Rect::new(0.0, 0.0, 40.0, 30.0), true),
            ],
        };
        for k in 0..FILLERS {
            let (x, y) = ((k % 16) as f32 * 6.25, (k / 16) as f32 * 6.25);
            model.nodes.push(Node::new(Some(ROOT), Rect::new(x, y, 4.0, 4.0), k % 3 != 0));
            model.nodes[ROOT].children.push(2 + k);
        }
        for (pick, r, button) in start {
            let parent = model.pick_any(pick);
            let i = model.nodes.len();
            model.nodes.push(Node::new(Some(parent), r, button));
            model.nodes[parent].children.push(i);
        }
        let (mut ui, mut ids) = model.build();
        for batch in &batches {
            for e in batch {
                apply(&mut model, &mut ui, &mut ids, e);
            }
            ui.update();
            same_as_fresh(&model, &ui, &ids)?;
        }
    }
}

/// The perf report's scene, smaller: labels whose text changes one at a time
/// (each relays out its row and moves the widgets after it) end where a UI
/// built with the final texts starts.
#[test]
fn label_text_changes_equal_a_fresh_build() {
    fn build(texts: &[String]) -> (Ui, Vec<WidgetId>) {
        let mut ui = Ui::new(Size::new(400.0, 200.0));
        let root = ui.set_root(Column::new().gap(2.0));
        let mut labels = Vec::new();
        for r in 0..8 {
            let row = ui.add_child(root, Row::new().gap(2.0)).unwrap();
            for c in 0..8 {
                let i = r * 8 + c;
                if c % 2 == 0 {
                    labels.push(ui.add_child(row, Label::new(texts[i / 2].clone())).unwrap());
                } else {
                    ui.add_child(row, Button::new(format!("B{i}"))).unwrap();
                }
            }
        }
        ui.update();
        (ui, labels)
    }
    let mut texts: Vec<String> = (0..32).map(|i| format!("L{i}")).collect();
    let (mut ui, labels) = build(&texts);
    for k in 0..40 {
        let i = (k * 7) % labels.len();
        texts[i] = "W".repeat(k % 5 + 1);
        ui.widget_mut(labels[i])
            .unwrap()
            .downcast_mut::<Label>()
            .unwrap()
            .set_text(&texts[i]);
        ui.update();
    }
    let (fresh, _) = build(&texts);
    // Built in the same order without removals, both UIs issue the same ids.
    let rows = |ui: &Ui| -> Vec<(WidgetId, Rect, Rect, Rect)> {
        ui.paint_order()
            .iter()
            .map(|p| (p.id(), p.rect(), p.clip(), p.paint_bounds()))
            .collect()
    };
    assert_eq!(rows(&ui), rows(&fresh));
    for y in 0..50 {
        for x in 0..100 {
            let p = Vec2::new(x as f32 * 4.0 + 0.5, y as f32 * 4.0 + 0.5);
            assert_eq!(ui.hit_test_all(p), fresh.hit_test_all(p), "at {p:?}");
        }
    }
}
