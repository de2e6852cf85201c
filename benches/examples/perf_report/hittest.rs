//! `hittest`: the spatial hit index against a uGUI-style linear scan.
//!
//! Scene: panels (clipping) in a grid, each with clipping groups of leaf
//! buttons; 30% of the leaves are shifted to overlap their neighbours (some
//! past their group's clip). The baseline tests every widget's rect and walks
//! its ancestors' clips, collects the candidates and sorts them by depth, as
//! Unity's GraphicRaycaster does.

use std::hint::black_box;

use diegetic::glam::Vec2;
use diegetic::{Rect, Size, Ui, WidgetId};

use crate::alloc_counter::allocations;
use crate::hit_tree::Placed;
use diegetic_benches::{interleaved, spread_sample, time};

const CANVAS: f32 = 1024.0;
const QUERIES: usize = 10_000;
/// Interleaved timing rounds.
const ROUNDS: usize = 41;
/// Queries the index answers in a timed sample: short samples (well under a
/// scheduler time slice here) are rarely interrupted.
const TIMED_QUERIES: usize = 2_000;
/// Queries the linear scan answers in a timed sample.
const LINEAR_QUERIES: usize = 200;

/// A tiny deterministic xorshift generator.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn unit(&mut self) -> f32 {
        (self.next() >> 40) as f32 / (1u64 << 24) as f32
    }
}

/// What the baseline knows about each widget (uGUI keeps the same: rect,
/// parent, whether it masks, and a depth).
struct Flat {
    id: WidgetId,
    rect: Rect,
    parent: Option<usize>,
    clips: bool,
    accepts: bool,
    depth: usize,
}

/// Builds a scene of about `n` widgets; returns the UI and the baseline's list.
fn scene(n: usize, rng: &mut Rng) -> (Ui, Vec<Flat>) {
    let mut ui = Ui::new(Size::new(CANVAS, CANVAS));
    // 1 panel = 1 + 4 groups + 4 * 11 leaves = 49 widgets.
    let panels = (n / 49).max(1);
    let side = (panels as f32).sqrt().ceil() as usize;
    let cell = CANVAS / side as f32;
    let mut panel_rects = Vec::new();
    for p in 0..panels {
        let (px, py) = ((p % side) as f32 * cell, (p / side) as f32 * cell);
        panel_rects.push(Rect::new(px + 2.0, py + 2.0, cell - 4.0, cell - 4.0));
    }
    let root = ui.set_root(Placed {
        size: Size::new(CANVAS, CANVAS),
        child_rects: panel_rects.clone(),
        accepts: false,
        left_half: false,
    });
    let mut flat = vec![Flat {
        id: root,
        rect: Rect::new(0.0, 0.0, CANVAS, CANVAS),
        parent: None,
        clips: false,
        accepts: false,
        depth: 0,
    }];
    for pr in &panel_rects {
        let g = pr.width() / 2.0;
        let groups: Vec<Rect> = (0..4)
            .map(|k| {
                Rect::new(
                    (k % 2) as f32 * g + 1.0,
                    (k / 2) as f32 * g + 1.0,
                    g - 2.0,
                    g - 2.0,
                )
            })
            .collect();
        let panel = ui
            .add_child(
                root,
                Placed {
                    size: pr.size(),
                    child_rects: groups.clone(),
                    accepts: false,
                    left_half: false,
                },
            )
            .unwrap_or(root);
        ui.widget_mut(panel).map(|mut h| h.set_clip(true)).ok();
        let pi = flat.len();
        flat.push(Flat {
            id: panel,
            rect: *pr,
            parent: Some(0),
            clips: true,
            accepts: false,
            depth: 0,
        });
        for gr in &groups {
            let lw = gr.width() / 3.0;
            let lh = gr.height() / 4.0;
            let leaves: Vec<Rect> = (0..11)
                .map(|k| {
                    let mut r = Rect::new(
                        (k % 3) as f32 * lw + 1.0,
                        (k / 3) as f32 * lh + 1.0,
                        lw - 2.0,
                        lh - 2.0,
                    );
                    if rng.unit() < 0.3 {
                        r = r
                            .translate(Vec2::new((rng.unit() - 0.3) * lw, (rng.unit() - 0.3) * lh));
                    }
                    r
                })
                .collect();
            let group = ui
                .add_child(
                    panel,
                    Placed {
                        size: gr.size(),
                        child_rects: leaves.clone(),
                        accepts: false,
                        left_half: false,
                    },
                )
                .unwrap_or(root);
            ui.widget_mut(group).map(|mut h| h.set_clip(true)).ok();
            let gi = flat.len();
            let gabs = gr.translate(pr.min);
            flat.push(Flat {
                id: group,
                rect: gabs,
                parent: Some(pi),
                clips: true,
                accepts: false,
                depth: 0,
            });
            for lr in &leaves {
                let leaf = ui
                    .add_child(
                        group,
                        Placed {
                            size: lr.size(),
                            child_rects: vec![],
                            accepts: true,
                            left_half: false,
                        },
                    )
                    .unwrap_or(root);
                flat.push(Flat {
                    id: leaf,
                    rect: lr.translate(gabs.min),
                    parent: Some(gi),
                    clips: false,
                    accepts: true,
                    depth: 0,
                });
            }
        }
    }
    ui.update();
    // Depth = paint order index, as uGUI's depth.
    let order: std::collections::HashMap<WidgetId, usize> = ui
        .paint_order()
        .iter()
        .enumerate()
        .map(|(i, p)| (p.id(), i))
        .collect();
    for f in &mut flat {
        f.depth = order.get(&f.id).copied().unwrap_or(0);
    }
    (ui, flat)
}

/// The uGUI-style query: test all, walk clips, sort candidates by depth.
fn linear(flat: &[Flat], p: Vec2, candidates: &mut Vec<usize>) -> Option<WidgetId> {
    candidates.clear();
    let canvas = Rect::new(0.0, 0.0, CANVAS, CANVAS);
    if !canvas.contains(p) {
        return None;
    }
    for (i, f) in flat.iter().enumerate() {
        if !f.accepts || !f.rect.contains(p) {
            continue;
        }
        let mut ok = true;
        let mut a = f.parent;
        while let Some(k) = a {
            if flat[k].clips && !flat[k].rect.contains(p) {
                ok = false;
                break;
            }
            a = flat[k].parent;
        }
        if ok {
            candidates.push(i);
        }
    }
    candidates.sort_by(|a, b| flat[*b].depth.cmp(&flat[*a].depth));
    candidates.first().map(|&i| flat[i].id)
}

fn points(rng: &mut Rng) -> Vec<Vec2> {
    (0..QUERIES)
        .map(|_| Vec2::new(rng.unit() * CANVAS, rng.unit() * CANVAS))
        .collect()
}

/// Seconds per query of the index over every point.
fn time_ours(ui: &Ui, pts: &[Vec2]) -> f64 {
    time(|| {
        for &p in pts {
            black_box(ui.hit_test(black_box(p)));
        }
    }) / pts.len() as f64
}

pub fn run() {
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let (ui, flat) = scene(5_000, &mut rng);
    let pts = points(&mut rng);

    // Correctness first: both must agree on every point.
    let mut cand = Vec::new();
    let mismatches = pts
        .iter()
        .filter(|&&p| ui.hit_test(p) != linear(&flat, p, &mut cand))
        .count();

    let a0 = allocations();
    for &p in &pts {
        black_box(ui.hit_test(black_box(p)));
    }
    let allocs = (allocations() - a0) as f64 / pts.len() as f64;

    let (small, _) = scene(500, &mut rng);

    // Interleaved: the index on 5,000 widgets, the linear scan (on fewer
    // points: it is slow), the index on 500 widgets; the same points, spread
    // over the canvas, every round.
    let timed_pts = spread_sample(&pts, TIMED_QUERIES);
    let linear_pts = spread_sample(&pts, LINEAR_QUERIES);
    let rounds = interleaved(
        ROUNDS,
        &mut [
            &mut |_| time_ours(&ui, &timed_pts),
            &mut |_| {
                time(|| {
                    for &p in &linear_pts {
                        black_box(linear(&flat, black_box(p), &mut cand));
                    }
                }) / linear_pts.len() as f64
            },
            &mut |_| time_ours(&small, &timed_pts),
        ],
    );

    println!("hittest_widgets: {}", ui.len());
    println!("hittest_widgets_small: {}", small.len());
    println!("hittest_mismatches_vs_linear: {mismatches}");
    println!("hittest_ns_per_query: {:.1}", rounds.median(0) * 1e9);
    println!("hittest_linear_ns_per_query: {:.1}", rounds.median(1) * 1e9);
    rounds.ratio(1, 0).print("hittest_vs_linear", 1);
    rounds.ratio(0, 2).print("hittest_scaling_5000_vs_500", 2);
    println!("hittest_allocs_per_query: {allocs}");
}
