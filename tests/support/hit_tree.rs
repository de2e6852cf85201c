//! Random widget trees for hit-testing checks and the brute-force oracle they
//! are checked against: a base layer plus popups on higher layers, z-index,
//! clips, hidden / disabled / pointer-transparent widgets and a
//! non-rectangular hit shape.
//!
//! One copy, included with `#[path]` by `tests/input/hit_oracle.rs`
//! (proptest strategies), by the `hit_test` fuzz checker (decoded bytes) and,
//! for its [`Placed`] widget, by `perf_report`'s `hittest` section.

#![allow(dead_code, reason = "each includer uses a subset")]

use std::cmp::Ordering;

use diegetic::glam::Vec2;
use diegetic::{
    BoxConstraints, LayoutCtx, PopupClose, PopupOptions, Rect, Size, Ui, Widget, WidgetId,
};

/// Canvas side, texels.
pub const CANVAS: f32 = 100.0;

/// A widget that places its children at fixed local rects (texels, relative
/// to its own top-left) and has fixed interaction properties.
pub struct Placed {
    pub size: Size,
    pub child_rects: Vec<Rect>,
    pub accepts: bool,
    /// Hit shape: only the left half of the rect.
    pub left_half: bool,
}

impl Widget for Placed {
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

/// One widget of a random tree.
#[derive(Clone, Debug)]
pub struct Spec {
    /// The parent is node `parent_pick % (index + 1)` (0: the layer root).
    pub parent_pick: usize,
    /// Relative to the parent's top-left, texels.
    pub rect: Rect,
    pub clip: bool,
    pub visible: bool,
    pub enabled: bool,
    pub accepts: bool,
    pub left_half: bool,
    pub z: i32,
}

/// A popup: anchor rect (canvas texels), its root's size and its widgets.
#[derive(Clone, Debug)]
pub struct PopupSpec {
    pub anchor: Rect,
    pub root_size: Size,
    pub nodes: Vec<Spec>,
}

/// The oracle's view of one widget.
pub struct Flat {
    pub id: WidgetId,
    /// Canvas texels.
    pub rect: Rect,
    /// The clip its ancestors impose, canvas texels.
    pub clip: Rect,
    pub visible: bool,
    pub enabled: bool,
    pub accepts: bool,
    pub left_half: bool,
    /// (layer, then (z, sibling index) from the root down).
    pub key: (u16, Vec<(i32, usize)>),
}

/// Builds the tree into a fresh `CANVAS`-sized `Ui` (updated) and the
/// oracle's flat list of every widget.
pub fn build(base: &[Spec], popups: &[PopupSpec], root_accepts: bool) -> (Ui, Vec<Flat>) {
    let mut ui = Ui::new(Size::new(CANVAS, CANVAS));
    let root = ui.set_root(Placed {
        size: Size::new(CANVAS, CANVAS),
        child_rects: vec![],
        accepts: root_accepts,
        left_half: false,
    });
    let mut flat = Vec::new();
    let canvas = Rect::new(0.0, 0.0, CANVAS, CANVAS);
    build_layer(&mut ui, base, (root, canvas, false), 0, &mut flat);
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
                Placed {
                    size: p.root_size,
                    child_rects: vec![],
                    accepts: i % 2 == 0,
                    left_half: false,
                },
                PopupOptions::anchored(p.anchor).with_close(close),
            )
            .expect("owner is live");
        roots.push(proot);
    }
    // Popup rects are known after the first update; children rects are
    // relative to them.
    ui.update();
    for (i, p) in popups.iter().enumerate() {
        let info = ui
            .popups()
            .find(|info| info.root == roots[i])
            .expect("popup stays open");
        build_layer(
            &mut ui,
            &p.nodes,
            (roots[i], info.rect, true),
            info.layer,
            &mut flat,
        );
    }
    ui.update();
    (ui, flat)
}

/// Builds one layer's widgets into `ui` and the oracle's flat list. Node 0 is
/// the layer root (already inserted: id, rect, whether it clips).
fn build_layer(
    ui: &mut Ui,
    specs: &[Spec],
    root: (WidgetId, Rect, bool),
    layer: u16,
    flat: &mut Vec<Flat>,
) {
    let (root_id, root_rect, root_clips) = root;
    let canvas = Rect::new(0.0, 0.0, CANVAS, CANVAS);
    let mut ids = vec![root_id];
    let mut rects = vec![root_rect];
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
    // Per-parent child rect lists, set on the parent widget before its
    // children are laid out (all at the next update).
    let mut child_rects: Vec<Vec<Rect>> = vec![vec![]];
    for (i, s) in specs.iter().enumerate() {
        let p = s.parent_pick % (i + 1);
        let id = ui
            .add_child(
                ids[p],
                Placed {
                    size: s.rect.size(),
                    child_rects: vec![],
                    accepts: s.accepts,
                    left_half: s.left_half,
                },
            )
            .expect("parent is live");
        {
            let mut h = ui.widget_mut(id).expect("just inserted");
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
        if let Some(w) = ui
            .widget_mut(ids[k])
            .expect("live")
            .downcast_mut::<Placed>()
        {
            w.child_rects = rects_k;
        }
    }
    for k in 0..ids.len() {
        let (accepts, left_half) = if k == 0 {
            let w = ui.widget::<Placed>(ids[0]).expect("root node");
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

/// Every widget under `p` (canvas texels), front to back, by brute force.
pub fn oracle_hits(flat: &[Flat], p: Vec2) -> Vec<WidgetId> {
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

/// The frontmost hit, or else the nearest visible rect within `radius`
/// texels (ties: the one in front); a radius of 0 disables the search.
pub fn oracle_radius(flat: &[Flat], p: Vec2, radius: f32) -> Option<WidgetId> {
    if let Some(first) = oracle_hits(flat, p).first() {
        return Some(*first);
    }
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
