//! Bedding roads into terrain (flatten / raise / lower, non-destructive),
//! the splat mask, and hit testing on the road against the spline's
//! nearest-point query.

use crate::support::{bad_triangles, conformity, spline, terrain};
use diegetic::Ray;
use diegetic::glam::{Vec2, Vec3};
use diegetic::spline::Spline;
use diegetic::terrain::{Banking, EditMode, Road, RoadError, RoadStyle, Terrain, TerrainEdit};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

fn gentle(pts: &[(f32, f32)]) -> Spline<Vec2> {
    spline(pts, 63.0, 12.0)
}

/// Whether some vertical line meets the road twice at different places
/// along it.
fn overlaps_itself(road: &Road, field: &impl Terrain) -> bool {
    let mesh = road.mesh(field).expect("mesh");
    let surface = mesh.surface().expect("surface");
    (0..64 * 4).any(|zi| {
        (0..64 * 4).any(|xi| {
            let (x, z) = (xi as f32 / 4.0, zi as f32 / 4.0);
            let down = surface.cast_road(&Ray::new(Vec3::new(x, 100.0, z), -Vec3::Y));
            let up = surface.cast_road(&Ray::new(Vec3::new(x, -100.0, z), Vec3::Y));
            matches!((down, up), (Some(a), Some(b)) if (a.along - b.along).abs() > 0.5)
        })
    })
}

/// Whether two points of the centreline more than half a turn of radius
/// `band` apart along it are closer than two bands.
fn parts_meet(road: &Road, band: f32) -> bool {
    let c = road.centreline();
    let len = c.length();
    let pts: Vec<(f32, Vec2)> = (0..=200)
        .map(|k| {
            let s = len * k as f32 / 200.0;
            (s, c.position_at_distance(s))
        })
        .collect();
    pts.iter().enumerate().any(|(i, &(s, p))| {
        pts[i + 1..]
            .iter()
            .any(|&(t, q)| t - s > std::f32::consts::PI * band && p.distance(q) < 2.0 * band)
    })
}

/// The documented closest fit of a field with 1-unit cells to the road's
/// level surface, `2 · c · h² / 16`: `c` is the surface's curvature across
/// a cell on the inside of a bend, the grade times the bend of the
/// stations there (`g · κ / (1 − κ · w/2)²`), `h = 1`; the largest along
/// the road, units.
fn fit_limit(road: &Road, width: f32) -> f32 {
    let c = road.centreline();
    let len = c.length();
    (0..=400)
        .map(|k| {
            let s = len * k as f32 / 400.0;
            let kappa = c.curvature_at_distance(s).abs();
            let (a, b) = ((s - 0.05).max(0.0), (s + 0.05).min(len));
            let grade = ((road.height_at(b) - road.height_at(a)) / (b - a)).abs();
            let inside = (1.0 - kappa * 0.5 * width).max(0.05);
            2.0 * grade * kappa / (inside * inside) / 16.0
        })
        .fold(0.0, f32::max)
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: std::env::var("TERRAIN_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(16),
        // Past failures are kept next to this file; by default proptest
        // would keep them in tests/proptest-regressions/, apart from it.
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::default()
    })]

    /// After flattening, a coarse road (2 quads across, sections up to 20
    /// units apart) with no lift lies on the edited terrain within its 3 cm
    /// tolerance, draped or level; raise never lowers, lower never raises; the
    /// original field is untouched and far samples keep their height.
    #[test]
    fn flattened_terrain_carries_the_road_without_lift(
        seed in any::<u64>(),
        pts in prop::collection::vec((0.0f32..1.0, 0.0f32..1.0), 2..5),
        width in 3.0f32..10.0,
        roughness in 0.0f32..0.3,
    ) {
        let field = terrain(seed, 64, 1.0, roughness);
        let before = field.clone();
        let mut style = RoadStyle::new(width).expect("style");
        style.lift = 0.0;
        style.tolerance = 0.03;
        style.cross_segments = 2;
        style.max_segment = 20.0;
        let road = match Road::new(gentle(&pts), style.clone(), &field) {
            Err(RoadError::OutsideTerrain { .. }) => return Err(TestCaseError::reject("outside")),
            r => r.expect("road"),
        };
        // Where the ribbon overlaps itself (hairpin legs closer than the
        // width) no terrain can carry both parts: the band carries the
        // higher one (documented), so such cases are left out here.
        prop_assume!(!overlaps_itself(&road, &field));
        // Bends tighter than the bedded band (half width + margin + a cell):
        // the indents of the two legs meet, and the terrain between them
        // cannot be at both heights (documented on `Road::terrain_edit`).
        let c = road.centreline();
        let band = 0.5 * width + 1.5 + 1.0;
        let sharpest = (0..=400)
            .map(|k| c.curvature_at_distance(c.length() * k as f32 / 400.0).abs())
            .fold(0.0f32, f32::max);
        prop_assume!(sharpest * band < 1.0);
        // Nor where two parts of the road far apart along it (its two ends,
        // a U's legs) come closer than their bands: the same limit.
        prop_assume!(!parts_meet(&road, band));
        // Where no bilinear field of 1-unit cells can carry the level
        // surface within the tolerance (steep grade round a tight bend,
        // documented on `Road::terrain_edit`), the conformity below is not
        // promised.
        prop_assume!(fit_limit(&road, width) <= style.tolerance);
        let edit = TerrainEdit::flatten(&field, 6.0);
        let flat = road.flatten(&field, &edit);
        prop_assert_eq!(&field, &before, "the input field is unchanged");
        for banking in [Banking::Level, Banking::FollowTerrain] {
            let mut st = style.clone();
            st.banking = banking;
            let r = Road::new(road.centreline().clone(), st, &field).expect("road");
            let mesh = r.mesh(&flat).expect("mesh");
            prop_assert_eq!(bad_triangles(&mesh).0, 0);
            let (worst, n) = conformity(&mesh, &flat, 0.0, 0.125);
            prop_assert!(n > 100);
            prop_assert!(worst <= 0.03, "{banking:?}: off the flattened terrain by {worst}");
        }
        // Far from the road (beyond indent + falloff) nothing changed.
        let reach = 0.5 * width + edit.margin + edit.falloff + 0.01;
        for j in (0..64).step_by(3) {
            for i in (0..64).step_by(3) {
                let p = field.sample_position(i, j);
                if road.centreline().nearest(Vec2::new(p.x, p.z)).distance > reach {
                    prop_assert_eq!(flat.sample(i, j), field.sample(i, j));
                }
            }
        }
        let raised = road.flatten(&field, &TerrainEdit { mode: EditMode::Raise, ..edit });
        let lowered = road.flatten(&field, &TerrainEdit { mode: EditMode::Lower, ..edit });
        for k in 0..field.heights().len() {
            let h = field.heights()[k];
            prop_assert!(raised.heights()[k] >= h);
            prop_assert!(lowered.heights()[k] <= h);
        }
    }
}

#[test]
fn edit_layer_applies_later_and_eases_back() {
    let field = terrain(5, 64, 1.0, 0.2);
    let road = Road::new(
        gentle(&[(0.0, 0.2), (0.5, 0.6), (1.0, 0.4)]),
        RoadStyle::new(6.0).expect("style"),
        &field,
    )
    .expect("road");
    let edit = TerrainEdit::flatten(&field, 8.0);
    let layer = road.terrain_edit(&field, &edit);
    let (_, _, cols, rows) = layer.region();
    assert!(cols > 10 && rows > 10);
    let flat = layer.apply(&field);
    assert_eq!(flat, road.flatten(&field, &edit));
    // In the indent the terrain is at road height; in the falloff it lies
    // between the road height and the original.
    let c = road.centreline();
    let mut seen_falloff = 0;
    for j in 0..64 {
        for i in 0..64 {
            let p = field.sample_position(i, j);
            let near = c.nearest(Vec2::new(p.x, p.z));
            let target = road.height_at(near.distance_along);
            let (h0, h1) = (p.y, flat.sample(i, j).expect("sample"));
            let indent = 0.5 * road.width_at(near.distance_along) + edit.margin;
            // Past the ends the road height continues along the end slope.
            let at_end = near.distance_along < 0.01 || near.distance_along > road.length() - 0.01;
            if at_end {
                continue;
            }
            if near.distance < indent - 0.05 {
                assert!(
                    (h1 - target).abs() < 0.02,
                    "indent at ({i},{j}): {h1} vs {target}"
                );
            } else if near.distance > indent + 0.05 && near.distance < indent + edit.falloff - 0.05
            {
                let (lo, hi) = (h0.min(target), h0.max(target));
                assert!(
                    h1 >= lo - 5e-3 && h1 <= hi + 5e-3,
                    "falloff at ({i},{j}) d {}: {h1} outside [{lo}, {hi}]",
                    near.distance
                );
                seen_falloff += 1;
            }
        }
    }
    assert!(seen_falloff > 50);
}

#[test]
fn splat_mask_alpha_follows_the_distance_to_the_centreline() {
    let field = terrain(9, 64, 1.0, 0.0);
    let mut style = RoadStyle::new(8.0).expect("style");
    style.edge_falloff = 2.0;
    let road =
        Road::new(gentle(&[(0.0, 0.3), (0.4, 0.7), (1.0, 0.5)]), style, &field).expect("road");
    let (w, h) = (256, 256);
    let mask = road.splat_mask(&field, w, h);
    assert_eq!(mask.edges().len(), (w * h) as usize);
    assert!(mask.edges().iter().all(|e| !e.is_nan()));
    let e = field.extent();
    let mut core = 0;
    for y in (0..h).step_by(3) {
        for x in (0..w).step_by(3) {
            let p = field.origin()
                + Vec2::new((x as f32 + 0.5) / w as f32, (y as f32 + 0.5) / h as f32) * e;
            let near = road.centreline().nearest(p);
            let want = road.alpha_at(near.distance_along, near.distance);
            let got = mask.alpha(x, y);
            assert!(
                (got - want).abs() < 0.02,
                "texel ({x},{y}): {got} vs {want}"
            );
            if want == 1.0 {
                core += 1;
            }
        }
    }
    assert!(core > 100);
}

#[test]
fn road_hits_report_distance_along_and_offset_across() {
    let field = terrain(3, 64, 1.0, 0.1);
    let mut style = RoadStyle::new(7.0).expect("style");
    style.tolerance = 0.02;
    let road = Road::new(
        gentle(&[(0.0, 0.1), (0.3, 0.5), (0.7, 0.4), (1.0, 0.9)]),
        style,
        &field,
    )
    .expect("road");
    let mesh = road.mesh(&field).expect("mesh");
    let surface = mesh.surface().expect("surface");
    let c = road.centreline();
    let mut hits = 0;
    for k in 0..4000 {
        let (a, b) = (
            (k as f32 * 0.6180339).fract(),
            (k as f32 * 0.7548776).fract(),
        );
        let x = 2.0 + a * 59.0;
        let z = 2.0 + b * 59.0;
        let ray = Ray::new(Vec3::new(x, 40.0, z + 5.0), Vec3::new(0.0, -1.0, -0.125));
        let Some(hit) = surface.cast_road(&ray) else {
            continue;
        };
        let p = Vec2::new(hit.hit.position.x, hit.hit.position.z);
        let near = c.nearest(p);
        let side = (p - near.point).dot(c.normal_at_distance(near.distance_along));
        if near.distance > 0.5 * road.width_at(near.distance_along) - 0.05 {
            continue; // the rim, where the nearest point may switch sides
        }
        assert!(
            (hit.along - near.distance_along).abs() < 0.02,
            "along {} vs {}",
            hit.along,
            near.distance_along
        );
        assert!(
            (hit.across.abs() - near.distance).abs() < 0.02,
            "across {} vs {}",
            hit.across,
            near.distance
        );
        if near.distance > 0.05 {
            assert_eq!(hit.across > 0.0, side > 0.0, "lane side");
        }
        hits += 1;
    }
    assert!(hits > 300, "{hits}");
    // Misses and invalid rays.
    assert!(
        surface
            .cast_road(&Ray::new(Vec3::new(-50.0, 40.0, -50.0), -Vec3::Y))
            .is_none()
    );
    assert!(surface.cast_road(&Ray::new(Vec3::NAN, -Vec3::Y)).is_none());
    let _ = field.height(0.0, 0.0);
}

/// A case the generator once found: a steep grade round a tight bend, where
/// the fit cannot come within 3 cm (3.3 cm, against a documented limit of
/// 4.1 cm), and the property leaves it out by that limit.
#[test]
fn a_fit_past_the_documented_limit_is_left_out_by_it() {
    let pts = [
        (0.672_005_8, 0.859_122_46),
        (0.474_114_54, 0.242_132_48),
        (0.283_730_2, 0.086_833),
    ];
    let width = 8.522_442;
    let field = terrain(99_474_421_901_374, 64, 1.0, 0.032_372_743);
    let mut style = RoadStyle::new(width).expect("style");
    style.lift = 0.0;
    style.tolerance = 0.03;
    style.cross_segments = 2;
    style.max_segment = 20.0;
    let road = Road::new(gentle(&pts), style.clone(), &field).expect("road");
    let limit = fit_limit(&road, width);
    assert!(limit > style.tolerance, "limit {limit}");
    let flat = road.flatten(&field, &TerrainEdit::flatten(&field, 6.0));
    let mut level = style;
    level.banking = Banking::Level;
    let mesh = Road::new(road.centreline().clone(), level, &field)
        .expect("road")
        .mesh(&flat)
        .expect("mesh");
    let (worst, _) = conformity(&mesh, &flat, 0.0, 0.125);
    // Past the tolerance, but within the documented limit.
    assert!(
        worst > 0.03 && worst <= limit,
        "worst {worst}, limit {limit}"
    );
}
