//! The hit index against a brute-force oracle over random trees: nested clips,
//! several layers (popups), z-index ties, hidden / disabled /
//! pointer-transparent widgets, a non-rectangular hit shape, random points.
//! `hit_test`, `hit_test_all` (order included) and the radius search must agree.

#![allow(clippy::unwrap_used)] // Tests fail loudly on purpose.

use std::cmp::Ordering;

use diegetic::glam::Vec2;
use diegetic::{
    BoxConstraints, LayoutCtx, PopupClose, PopupOptions, Rect, Size, Ui, Widget, WidgetId,
};
use proptest::prelude::*;

const CANVAS: f32 = 100.0;

/// A widget with fixed child rects and fixed interaction properties.
struct Node {
    size: Size,
    child_rects: Vec<Rect>,
    accepts: bool,
    /// Hit shape: only the left half of the rect.
    left_half: bool,
}

impl Widget for Node {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        for (i, c) in cx.children().into_iter().enumerate() {
            let r = self.child_rects.get(i).copied().unwrap_or(Rect::ZERO);
            cx.layout_child(c, BoxConstraints::tight(r.size()));
            cx.place_child(c, r.min);
        }
        bc.constrain(self.size)
    }
    fn accepts_pointer(&self) -> bool {
        self.accepts
    }
    fn hit_shape_contains(&self, local: Vec2, size: Size) -> bool {
        !self.left_half || local.x < size.width / 2.0
    }
}

#[derive(Clone, Debug)]
struct Spec {
    parent_pick: usize,
    rect: Rect,
    clip: bool,
    visible: bool,
    enabled: bool,
    accepts: bool,
    left_half: bool,
    z: i32,
}

#[derive(Clone, Debug)]
struct PopupSpec {
    anchor: Rect,
    root_size: Size,
    nodes: Vec<Spec>,
}

fn half(lo: i32, hi: i32) -> impl Strategy<Value = f32> {
    (lo * 2..hi * 2).prop_map(|v| v as f32 / 2.0)
}

fn spec() -> impl Strategy<Value = Spec> {
    (
        any::<usize>(),
        (half(-20, 100), half(-20, 100), half(0, 70), half(0, 70)),
        prop::bool::weighted(0.35),
        prop::bool::weighted(0.9),
        prop::bool::weighted(0.9),
        prop::bool::weighted(0.7),
        prop::bool::weighted(0.1),
        -1i32..=1,
    )
        .prop_map(
            |(parent_pick, (x, y, w, h), clip, visible, enabled, accepts, left_half, z)| Spec {
                parent_pick,
                rect: Rect::new(x, y, w, h),
                clip,
                visible,
                enabled,
                accepts,
                left_half,
                z,
            },
        )
}

fn popup() -> impl Strategy<Value = PopupSpec> {
    (
        (half(-10, 110), half(-10, 110), half(0, 40), half(0, 30)),
        (half(1, 80), half(1, 120)),
        prop::collection::vec(spec(), 0..6),
    )
        .prop_map(|((x, y, w, h), (rw, rh), nodes)| PopupSpec {
            anchor: Rect::new(x, y, w, h),
            root_size: Size::new(rw, rh),
            nodes,
        })
}

/// The oracle's view of one widget.
struct Flat {
    id: WidgetId,
    rect: Rect,
    clip: Rect,
    visible: bool,
    enabled: bool,
    accepts: bool,
    left_half: bool,
    /// (layer, then (z, sibling index) from the root down).
    key: (u16, Vec<(i32, usize)>),
}

/// Builds one layer's widgets into `ui` and the oracle's flat list. Node 0 is
/// the layer root (already inserted as `root_id` with rect `root_rect`).
fn build_layer(
    ui: &mut Ui,
    specs: &[Spec],
    root_id: WidgetId,
    root_rect: Rect,
    root_clips: bool,
    layer: u16,
    flat: &mut Vec<Flat>,
) {
    // parents[i] for node i+1 (node 0 = root).
    let n = specs.len();
    let parent_of: Vec<usize> = (0..n).map(|i| specs[i].parent_pick % (i + 1)).collect();
    let mut ids = vec![root_id];
    let mut rects = vec![root_rect];
    let canvas = Rect::new(0.0, 0.0, CANVAS, CANVAS);
    let mut clips = vec![canvas];
    let mut child_clip = vec![if root_clips {
        canvas.intersect(&root_rect)
    } else {
        canvas
    }];
    let mut vis = vec![true];
    let mut en = vec![true];
    let mut keys: Vec<Vec<(i32, usize)>> = vec![vec![]];
    let mut sibling_count = vec![0usize];
    // Per-parent child rect lists, set on the parent widget before its children
    // are laid out (all at the first update).
    let mut child_rects: Vec<Vec<Rect>> = vec![vec![]];
    for (i, s) in specs.iter().enumerate() {
        let p = parent_of[i];
        let id = ui
            .add_child(
                ids[p],
                Node {
                    size: s.rect.size(),
                    child_rects: vec![],
                    accepts: s.accepts,
                    left_half: s.left_half,
                },
            )
            .unwrap();
        {
            let mut h = ui.widget_mut(id).unwrap();
            h.set_clip(s.clip);
            h.set_visible(s.visible);
            h.set_enabled(s.enabled);
            h.set_z_index(s.z);
        }
        child_rects[p].push(s.rect);
        let rect = s.rect.translate(rects[p].min);
        let clip = child_clip[p];
        ids.push(id);
        rects.push(rect);
        clips.push(clip);
        child_clip.push(if s.clip { clip.intersect(&rect) } else { clip });
        vis.push(vis[p] && s.visible);
        en.push(en[p] && s.enabled);
        let mut key = keys[p].clone();
        key.push((s.z, sibling_count[p]));
        sibling_count[p] += 1;
        keys.push(key);
        sibling_count.push(0);
        child_rects.push(vec![]);
    }
    for (k, rects_k) in child_rects.into_iter().enumerate() {
        if let Some(w) = ui.widget_mut(ids[k]).unwrap().downcast_mut::<Node>() {
            w.child_rects = rects_k;
        }
    }
    for k in 0..ids.len() {
        let (accepts, left_half) = if k == 0 {
            let w = ui.widget::<Node>(ids[0]).unwrap();
            (w.accepts, w.left_half)
        } else {
            (specs[k - 1].accepts, specs[k - 1].left_half)
        };
        flat.push(Flat {
            id: ids[k],
            rect: rects[k],
            clip: clips[k],
            visible: vis[k],
            enabled: en[k],
            accepts,
            left_half,
            key: (layer, keys[k].clone()),
        });
    }
}

fn oracle_hits(flat: &[Flat], p: Vec2) -> Vec<WidgetId> {
    let mut c: Vec<&Flat> = flat
        .iter()
        .filter(|f| {
            f.visible
                && f.enabled
                && f.accepts
                && f.rect.contains(p)
                && f.clip.contains(p)
                && (!f.left_half || p.x - f.rect.min.x < f.rect.width() / 2.0)
        })
        .collect();
    c.sort_by(|a, b| b.key.cmp(&a.key));
    c.iter().map(|f| f.id).collect()
}

fn oracle_radius(flat: &[Flat], p: Vec2, radius: f32) -> Option<WidgetId> {
    if let Some(first) = oracle_hits(flat, p).first() {
        return Some(*first);
    }
    // A radius of 0 disables the search.
    if radius <= 0.0 {
        return None;
    }
    let mut c: Vec<(&Flat, f32)> = flat
        .iter()
        .filter(|f| f.visible && f.enabled && f.accepts)
        .filter_map(|f| {
            let b = f.rect.intersect(&f.clip);
            if b.is_empty() {
                return None;
            }
            let d = b.distance_to(p);
            (d <= radius).then_some((f, d))
        })
        .collect();
    c.sort_by(|a, b| match a.1.partial_cmp(&b.1) {
        Some(Ordering::Equal) | None => b.0.key.cmp(&a.0.key),
        Some(o) => o,
    });
    c.first().map(|(f, _)| f.id)
}

fn build(base: &[Spec], popups: &[PopupSpec], root_accepts: bool) -> (Ui, Vec<Flat>) {
    let mut ui = Ui::new(Size::new(CANVAS, CANVAS));
    let root = ui.set_root(Node {
        size: Size::new(CANVAS, CANVAS),
        child_rects: vec![],
        accepts: root_accepts,
        left_half: false,
    });
    let mut flat = Vec::new();
    build_layer(
        &mut ui,
        base,
        root,
        Rect::new(0.0, 0.0, CANVAS, CANVAS),
        false,
        0,
        &mut flat,
    );
    let mut roots = Vec::new();
    for (i, p) in popups.iter().enumerate() {
        let close = [
            PopupClose::OnOutsidePress,
            PopupClose::Ignore,
            PopupClose::Modal,
        ][i % 3];
        let proot = ui
            .open_popup(
                Some(root),
                Node {
                    size: p.root_size,
                    child_rects: vec![],
                    accepts: i % 2 == 0,
                    left_half: false,
                },
                PopupOptions::anchored(p.anchor).with_close(close),
            )
            .unwrap();
        roots.push(proot);
    }
    // Popup rects are known after the first update; children rects are
    // relative to them.
    ui.update();
    for (i, p) in popups.iter().enumerate() {
        let info = ui.popups().find(|info| info.root == roots[i]).unwrap();
        build_layer(
            &mut ui, &p.nodes, roots[i], info.rect, true, info.layer, &mut flat,
        );
    }
    ui.update();
    (ui, flat)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 10_000, ..ProptestConfig::default() })]

    #[test]
    fn fast_hit_test_equals_brute_force(
        base in prop::collection::vec(spec(), 0..24),
        popups in prop::collection::vec(popup(), 0..3),
        root_accepts in any::<bool>(),
        points in prop::collection::vec((half(-10, 110), half(-10, 110)), 16),
        radius in half(0, 12),
    ) {
        let (ui, flat) = build(&base, &popups, root_accepts);
        // The geometry the Ui computed is the oracle's.
        for f in &flat {
            prop_assert_eq!(ui.rect(f.id), Some(f.rect));
            prop_assert_eq!(ui.clip_rect(f.id), Some(f.clip));
        }
        let mut buf = Vec::new();
        for (x, y) in points {
            let p = Vec2::new(x, y);
            let want = oracle_hits(&flat, p);
            ui.hit_test_all_into(p, &mut buf);
            prop_assert_eq!(&buf, &want, "hit_test_all at {:?}", p);
            prop_assert_eq!(ui.hit_test(p), want.first().copied());
            prop_assert_eq!(ui.hit_test_with_radius(p, radius), oracle_radius(&flat, p, radius));
        }
        // Paint order is the exact reverse of hit order: hits, read back to
        // front, appear in paint order.
        let order: Vec<WidgetId> = ui.paint_order().iter().map(|i| i.id()).collect();
        let p = Vec2::new(50.0, 50.0);
        let hits = ui.hit_test_all(p);
        let pos: Vec<usize> = hits.iter().rev().map(|h| order.iter().position(|o| o == h).unwrap()).collect();
        prop_assert!(pos.windows(2).all(|w| w[0] < w[1]));
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    /// Hundreds of widgets make a fine grid, so many of them cover more
    /// cells than the index lists per cell and go to its separate list of
    /// large widgets; hits must still come front to back from both.
    #[test]
    fn crowded_trees_with_large_widgets_hit_like_brute_force(
        mut base in prop::collection::vec(spec(), 150..320),
        popups in prop::collection::vec(popup(), 0..3),
        points in prop::collection::vec((half(-10, 110), half(-10, 110)), 24),
        radius in half(0, 12),
    ) {
        // Parents among the first few nodes keep the tree shallow, so most
        // widgets stay on the canvas (deep chains of relative offsets leave it).
        for s in &mut base {
            s.parent_pick %= 5;
        }
        let (ui, flat) = build(&base, &popups, true);
        let mut buf = Vec::new();
        for (x, y) in points {
            let p = Vec2::new(x, y);
            let want = oracle_hits(&flat, p);
            ui.hit_test_all_into(p, &mut buf);
            prop_assert_eq!(&buf, &want, "hit_test_all at {:?}", p);
            prop_assert_eq!(ui.hit_test(p), want.first().copied());
            prop_assert_eq!(ui.hit_test_with_radius(p, radius), oracle_radius(&flat, p, radius));
        }
    }
}

#[test]
fn thousands_of_overlapping_full_canvas_widgets_index_quickly() {
    // 20,000 stacked full-canvas overlays: listed per cell this was
    // widgets × cells ≈ 3 · 10⁸ entries (seconds and gigabytes per update).
    let specs: Vec<Spec> = (0..20_000)
        .map(|i| Spec {
            parent_pick: 0,
            rect: Rect::new(0.0, 0.0, 100.0, 100.0),
            clip: false,
            visible: true,
            enabled: true,
            accepts: i % 7 == 3,
            left_half: false,
            z: 0,
        })
        .collect();
    let (ui, flat) = build(&specs, &[], true);
    for p in [
        Vec2::new(1.0, 1.0),
        Vec2::new(50.0, 50.0),
        Vec2::new(99.5, 0.5),
    ] {
        let want = oracle_hits(&flat, p);
        assert_eq!(ui.hit_test(p), want.first().copied());
        assert_eq!(ui.hit_test_all(p), want);
    }
}

#[test]
fn non_finite_points_hit_nothing() {
    let (ui, _) = build(&[], &[], true);
    assert!(ui.hit_test(Vec2::new(50.0, 50.0)).is_some());
    for p in [
        Vec2::new(f32::NAN, 5.0),
        Vec2::new(5.0, f32::INFINITY),
        Vec2::new(f32::NEG_INFINITY, f32::NAN),
    ] {
        assert_eq!(ui.hit_test(p), None);
        assert!(ui.hit_test_all(p).is_empty());
        assert_eq!(ui.hit_test_with_radius(p, 10.0), None);
    }
    assert!(
        ui.hit_test_with_radius(Vec2::new(50.0, 50.0), f32::NAN)
            .is_some()
    );
}

#[test]
fn zero_sized_canvas_hits_nothing() {
    let mut ui = Ui::new(Size::new(0.0, 0.0));
    ui.set_root(Node {
        size: Size::new(10.0, 10.0),
        child_rects: vec![],
        accepts: true,
        left_half: false,
    });
    ui.update();
    assert_eq!(ui.hit_test(Vec2::ZERO), None);
    let mut ui = Ui::new(Size::new(f32::NAN, -5.0));
    assert_eq!(ui.canvas_size(), Size::ZERO);
    ui.update();
}
