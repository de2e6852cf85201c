//! Checker `big_tree`: trees of up to 100,000 widgets (the `events` checker
//! stops at 400), generated from a decoded seed and shape — how deep, how
//! big the rects (tiny ones crowd a grid cell, large ones go to the hit
//! index's list of wide entries), how many clip, hide, disable, refuse the
//! pointer, use a half-rect hit shape or a z-index — on the base layer and
//! in popups. The fast hit index must equal the brute-force scan
//! (`support/hit_tree.rs`): `hit_test`, `hit_test_all` (order included) and
//! the radius search, at points spread over the canvas and at widget
//! centres.

use arbitrary::{Result, Unstructured};
use diegetic::Rect;
use diegetic::glam::Vec2;

use super::common::Rng;
use super::hit_tree::{CANVAS, PopupSpec, Spec, build, oracle_hits, oracle_radius};

/// Most widgets in one input.
pub const MAX_WIDGETS: usize = 100_000;
/// Deepest nesting generated (the oracle keeps a key per ancestor).
const MAX_DEPTH: usize = 32;

#[derive(Debug, Clone, Copy)]
struct Shape {
    /// Out of 256: chance a widget nests under a recent one rather than
    /// anywhere earlier.
    deep: u8,
    /// Rect size class: 0 tiny, 1 small, 2 mixed, 3 large.
    size: u8,
    clip: u8,
    hidden: u8,
    disabled: u8,
    transparent: u8,
    left_half: u8,
    z: u8,
}

#[derive(Debug)]
struct Input {
    n: usize,
    popup_sizes: Vec<usize>,
    seed: u64,
    shape: Shape,
    random_points: usize,
    radius: f32,
}

fn decode(data: &[u8]) -> Result<Input> {
    let mut u = Unstructured::new(data);
    let n = match u.int_in_range(0u8..=3)? {
        0 => u.int_in_range(0..=500)?,
        1 => u.int_in_range(500..=10_000)?,
        _ => u.int_in_range(10_000..=MAX_WIDGETS)?,
    };
    let np = u.int_in_range(0..=2)?;
    let mut popup_sizes = Vec::with_capacity(np);
    for _ in 0..np {
        popup_sizes.push(u.int_in_range(0..=2_000)?);
    }
    Ok(Input {
        n,
        popup_sizes,
        seed: u.arbitrary()?,
        shape: Shape {
            deep: u.arbitrary()?,
            size: u.int_in_range(0..=3)?,
            clip: u.arbitrary()?,
            hidden: u.arbitrary::<u8>()? / 4,
            disabled: u.arbitrary::<u8>()? / 4,
            transparent: u.arbitrary()?,
            left_half: u.arbitrary::<u8>()? / 4,
            z: u.arbitrary()?,
        },
        random_points: u.int_in_range(0..=48)?,
        radius: f32::from(u.int_in_range(0u8..=24)?) / 2.0,
    })
}

fn chance(rng: &mut Rng, per_256: u8) -> bool {
    ((rng.next_u64() >> 56) as u8) < per_256
}

fn half_in(rng: &mut Rng, lo: i32, hi: i32) -> f32 {
    let span = (hi - lo) as u64 * 2 + 1;
    (lo * 2 + (rng.next_u64() % span) as i32) as f32 / 2.0
}

/// `n` widget specs with nesting at most [`MAX_DEPTH`] deep.
fn specs(rng: &mut Rng, n: usize, shape: Shape) -> Vec<Spec> {
    // depth[i]: depth of node i (node 0 is the layer root).
    let mut depth = vec![0usize];
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let count = i + 1;
        let mut parent = if chance(rng, shape.deep) {
            count - 1 - (rng.next_u64() % count.min(8) as u64) as usize
        } else {
            (rng.next_u64() % count as u64) as usize
        };
        if depth[parent] >= MAX_DEPTH {
            parent = 0;
        }
        depth.push(depth[parent] + 1);
        let size_class = match shape.size {
            3 => 3,
            2 => rng.next_u64() % 4,
            s => u64::from(s),
        };
        let (w, h) = match size_class {
            0 => (half_in(rng, 0, 2), half_in(rng, 0, 2)),
            1 => (half_in(rng, 0, 12), half_in(rng, 0, 12)),
            2 => (half_in(rng, 0, 40), half_in(rng, 0, 40)),
            _ => (half_in(rng, 40, 120), half_in(rng, 40, 120)),
        };
        let z = if chance(rng, shape.z) {
            match rng.next_u64() % 6 {
                0 => i32::MIN,
                1 => i32::MAX,
                k => k as i32 - 3,
            }
        } else {
            0
        };
        out.push(Spec {
            parent_pick: parent,
            rect: Rect::new(half_in(rng, -20, 100), half_in(rng, -20, 100), w, h),
            clip: chance(rng, shape.clip),
            visible: !chance(rng, shape.hidden),
            enabled: !chance(rng, shape.disabled),
            accepts: !chance(rng, shape.transparent),
            left_half: chance(rng, shape.left_half),
            z,
        });
    }
    out
}

pub fn check(data: &[u8]) {
    let Ok(input) = decode(data) else {
        return;
    };
    super::common::debug_input(&input);
    let mut rng = Rng(input.seed | 1);
    let base = specs(&mut rng, input.n, input.shape);
    let popups: Vec<PopupSpec> = input
        .popup_sizes
        .iter()
        .map(|&k| PopupSpec {
            anchor: Rect::new(
                half_in(&mut rng, -10, 90),
                half_in(&mut rng, -10, 90),
                20.0,
                10.0,
            ),
            root_size: ::diegetic::Size::new(half_in(&mut rng, 1, 80), half_in(&mut rng, 1, 100)),
            nodes: specs(&mut rng, k, input.shape),
        })
        .collect();
    let (ui, flat) = build(&base, &popups, chance(&mut rng, 128));
    assert_eq!(ui.len(), flat.len());
    let mut points: Vec<Vec2> = (0..input.random_points)
        .map(|_| Vec2::new(half_in(&mut rng, -5, 105), half_in(&mut rng, -5, 105)))
        .collect();
    // Widget centres hit something far more often than random points.
    for _ in 0..16 {
        if flat.is_empty() {
            break;
        }
        let f = &flat[(rng.next_u64() % flat.len() as u64) as usize];
        let c = f.rect.center();
        if c.is_finite() && (0.0..CANVAS).contains(&c.x) && (0.0..CANVAS).contains(&c.y) {
            points.push(c);
        }
    }
    let mut buf = Vec::new();
    for &p in &points {
        let want = oracle_hits(&flat, p);
        ui.hit_test_all_into(p, &mut buf);
        assert_eq!(
            buf,
            want,
            "hit_test_all at {p:?} over {} widgets",
            flat.len()
        );
        assert_eq!(ui.hit_test(p), want.first().copied(), "hit_test at {p:?}");
        assert_eq!(
            ui.hit_test_with_radius(p, input.radius),
            oracle_radius(&flat, p, input.radius),
            "hit_test_with_radius at {p:?}, radius {}",
            input.radius
        );
    }
}
