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

use arbitrary::{Result, Unstructured};
use diegetic::glam::Vec2;
use diegetic::{Rect, Size, Ui, WidgetId};

use super::common::{half, wild_f32};
use super::hit_tree::{PopupSpec, Spec, build, oracle_hits, oracle_radius};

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

/// Decodes `data` and checks the hit index against the oracle; panics with a
/// description on any disagreement.
pub fn check(data: &[u8]) {
    let Ok(input) = decode(data) else {
        return;
    };
    let (ui, flat) = build(&input.base, &input.popups, input.root_accepts);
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
