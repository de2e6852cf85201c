//! Checker `hit_test`: random trees (base layer plus popups on higher layers,
//! z-index, clips, hidden / disabled / pointer-transparent widgets, a
//! non-rectangular hit shape) decoded from bytes; the fast hit index must equal
//! a brute-force scan over every widget — `hit_test`, `hit_test_all` (order
//! included), the radius search and the paint order.
//!
//! A "wild" input instead uses arbitrary floats (NaN, infinities, huge) for
//! rects, points and radii; there the oracle's plain float model no longer
//! holds, so it checks only that nothing panics and the queries agree with
//! each other.

use std::cmp::Ordering;

use arbitrary::{Result, Unstructured};
use diegetic::glam::Vec2;
use diegetic::{
    BoxConstraints, LayoutCtx, PopupClose, PopupOptions, Rect, Size, Ui, Widget, WidgetId,
};

use crate::common::{half, wild_f32};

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

#[derive(Debug)]
struct Input {
    wild: bool,
    base: Vec<Spec>,
    popups: Vec<PopupSpec>,
    root_accepts: bool,
    points: Vec<Vec2>,
    radius: f32,
}

fn coord(u: &mut Unstructured<'_>, wild: bool, lo: i32, hi: i32) -> Result<f32> {
    let v = half(u, lo, hi)?;
    if wild { wild_f32(u, v) } else { Ok(v) }
}

fn rect(u: &mut Unstructured<'_>, wild: bool, xy: (i32, i32), wh: i32) -> Result<Rect> {
    Ok(Rect::new(
        coord(u, wild, xy.0, xy.1)?,
        coord(u, wild, xy.0, xy.1)?,
        coord(u, wild, 0, wh)?,
        coord(u, wild, 0, wh)?,
    ))
}

fn spec(u: &mut Unstructured<'_>, wild: bool) -> Result<Spec> {
    Ok(Spec {
        parent_pick: u.arbitrary::<u8>()? as usize,
        rect: rect(u, wild, (-20, 100), 70)?,
        clip: u.ratio(1, 3)?,
        visible: !u.ratio(1, 10)?,
        enabled: !u.ratio(1, 10)?,
        accepts: u.ratio(7, 10)?,
        left_half: u.ratio(1, 10)?,
        z: match u.int_in_range(0u8..=9)? {
            0 => i32::MIN,
            1 => i32::MAX,
            n => i32::from(n % 3) - 1,
        },
    })
}

fn decode(data: &[u8]) -> Result<Input> {
    let mut u = Unstructured::new(data);
    let wild = u.ratio(1, 8)?;
    let n = u.int_in_range(0..=24)?;
    let base = (0..n).map(|_| spec(&mut u, wild)).collect::<Result<_>>()?;
    let np = u.int_in_range(0..=3)?;
    let mut popups = Vec::new();
    for _ in 0..np {
        let anchor = rect(&mut u, wild, (-10, 110), 40)?;
        let root_size = Size::new(coord(&mut u, wild, 1, 80)?, coord(&mut u, wild, 1, 120)?);
        let k = u.int_in_range(0..=6)?;
        let nodes = (0..k).map(|_| spec(&mut u, wild)).collect::<Result<_>>()?;
        popups.push(PopupSpec {
            anchor,
            root_size,
            nodes,
        });
    }
    let root_accepts = u.arbitrary()?;
    let radius = coord(&mut u, wild, 0, 12)?;
    let mut points = Vec::new();
    for _ in 0..16 {
        points.push(Vec2::new(
            coord(&mut u, wild, -10, 110)?,
            coord(&mut u, wild, -10, 110)?,
        ));
    }
    Ok(Input {
        wild,
        base,
        popups,
        root_accepts,
        points,
        radius,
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
    let mut child_rects: Vec<Vec<Rect>> = vec![vec![]];
    for (i, s) in specs.iter().enumerate() {
        let p = s.parent_pick % (i + 1);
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
        if let Some(w) = ui.widget_mut(ids[k]).expect("live").downcast_mut::<Node>() {
            w.child_rects = rects_k;
        }
    }
    for k in 0..ids.len() {
        let (accepts, left_half) = if k == 0 {
            let w = ui.widget::<Node>(ids[0]).expect("root node");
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

fn build(input: &Input) -> (Ui, Vec<Flat>) {
    let mut ui = Ui::new(Size::new(CANVAS, CANVAS));
    let root = ui.set_root(Node {
        size: Size::new(CANVAS, CANVAS),
        child_rects: vec![],
        accepts: input.root_accepts,
        left_half: false,
    });
    let mut flat = Vec::new();
    let canvas = Rect::new(0.0, 0.0, CANVAS, CANVAS);
    build_layer(&mut ui, &input.base, (root, canvas, false), 0, &mut flat);
    let mut roots = Vec::new();
    for (i, p) in input.popups.iter().enumerate() {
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
            .expect("owner is live");
        roots.push(proot);
    }
    // Popup rects are known after the first update; children rects are
    // relative to them.
    ui.update();
    for (i, p) in input.popups.iter().enumerate() {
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

/// Decodes `data` and checks the hit index against the oracle; panics with a
/// description on any disagreement.
pub fn check(data: &[u8]) {
    let Ok(input) = decode(data) else {
        return;
    };
    let (ui, flat) = build(&input);
    if input.wild {
        check_self_consistent(&ui, &input);
        return;
    }
    // The geometry the Ui computed is the oracle's.
    for f in &flat {
        assert_eq!(ui.rect(f.id), Some(f.rect), "rect of {:?}", f.id);
        assert_eq!(ui.clip_rect(f.id), Some(f.clip), "clip of {:?}", f.id);
    }
    let mut buf = Vec::new();
    for &p in &input.points {
        let want = oracle_hits(&flat, p);
        ui.hit_test_all_into(p, &mut buf);
        assert_eq!(buf, want, "hit_test_all at {p:?}");
        assert_eq!(ui.hit_test(p), want.first().copied(), "hit_test at {p:?}");
        assert_eq!(
            ui.hit_test_with_radius(p, input.radius),
            oracle_radius(&flat, p, input.radius),
            "hit_test_with_radius at {p:?}, radius {}",
            input.radius
        );
    }
    check_paint_order(&ui, &input);
}

/// Paint order is the exact reverse of hit order: hits, read back to front,
/// appear in paint order; every painted widget is visible and live.
fn check_paint_order(ui: &Ui, input: &Input) {
    let order: Vec<WidgetId> = ui.paint_order().iter().map(|i| i.id()).collect();
    for id in &order {
        assert!(ui.contains(*id) && ui.is_visible(*id), "painted {id:?}");
    }
    for &p in &input.points {
        let pos: Vec<usize> = ui
            .hit_test_all(p)
            .iter()
            .rev()
            .map(|h| {
                order
                    .iter()
                    .position(|o| o == h)
                    .unwrap_or_else(|| panic!("hit {h:?} at {p:?} is not painted"))
            })
            .collect();
        assert!(
            pos.windows(2).all(|w| w[0] < w[1]),
            "hit order at {p:?} is not reverse paint order"
        );
    }
}

/// For wild inputs: the queries must agree with each other and hit only live,
/// visible, enabled widgets.
fn check_self_consistent(ui: &Ui, input: &Input) {
    for &p in &input.points {
        let all = ui.hit_test_all(p);
        let first = ui.hit_test(p);
        assert_eq!(
            first,
            all.first().copied(),
            "hit_test vs hit_test_all at {p:?}"
        );
        if !p.is_finite() {
            assert!(all.is_empty(), "non-finite point {p:?} hit {all:?}");
        }
        for id in &all {
            assert!(ui.contains(*id) && ui.is_visible(*id) && ui.is_enabled(*id));
            let r = ui.rect(*id).expect("live");
            let c = ui.clip_rect(*id).expect("live");
            assert!(
                r.contains(p) && c.contains(p),
                "{id:?} at {p:?}: {r:?} {c:?}"
            );
        }
        let near = ui.hit_test_with_radius(p, input.radius);
        if first.is_some() {
            assert_eq!(near, first, "radius search must prefer a direct hit");
        }
        assert_eq!(ui.hit_test_with_radius(p, 0.0), first);
    }
    check_paint_order(ui, input);
}
