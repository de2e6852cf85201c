//! The hit index against a brute-force oracle over random trees: nested clips,
//! several layers (popups), z-index ties, hidden / disabled /
//! pointer-transparent widgets, a non-rectangular hit shape, random points.
//! `hit_test`, `hit_test_all` (order included) and the radius search must agree.

#![allow(clippy::unwrap_used, reason = "tests fail loudly on purpose")]

use crate::hit_tree;

use diegetic::glam::Vec2;
use diegetic::{Rect, Size, Ui, WidgetId};
use hit_tree::{Flat, Placed, PopupSpec, Spec, build, oracle_hits, oracle_radius};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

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

/// `hit_test`, `hit_test_all` (order included) and the radius search at
/// every point equal the oracle's answers.
fn queries_match_oracle(
    ui: &Ui,
    flat: &[Flat],
    points: &[(f32, f32)],
    radius: f32,
) -> Result<(), TestCaseError> {
    let mut buf = Vec::new();
    for &(x, y) in points {
        let p = Vec2::new(x, y);
        let want = oracle_hits(flat, p);
        ui.hit_test_all_into(p, &mut buf);
        prop_assert_eq!(&buf, &want, "hit_test_all at {:?}", p);
        prop_assert_eq!(ui.hit_test(p), want.first().copied());
        prop_assert_eq!(
            ui.hit_test_with_radius(p, radius),
            oracle_radius(flat, p, radius)
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 10_000,
        // Past failures are kept next to this file; by default proptest
        // would keep them in tests/proptest-regressions/, apart from it.
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::default()
    })]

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
        queries_match_oracle(&ui, &flat, &points, radius)?;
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
    #![proptest_config(ProptestConfig {
        cases: 256,
        // Past failures are kept next to this file; by default proptest
        // would keep them in tests/proptest-regressions/, apart from it.
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::default()
    })]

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
        queries_match_oracle(&ui, &flat, &points, radius)?;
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
    ui.set_root(Placed {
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
