//! Roads on terrain: conformity, triangle orientation, UVs and alpha, over
//! random terrains and splines; tight bends; bad input.

use crate::support::{bad_triangles, conformity, spline, terrain};
use diegetic::glam::Vec2;
use diegetic::spline::Spline;
use diegetic::terrain::{Banking, Road, RoadError, RoadMesh, RoadStyle, Terrain, Width};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

/// The road's centre polyline length (3D, draped like the mesh) from the
/// start to `s`, by dense sampling (1 cm).
fn draped_length(road: &Road, terrain: &impl Terrain, mesh: &RoadMesh, s_end: f32) -> f32 {
    let c = road.centreline();
    let lift = road.style().lift;
    let y = |s: f32| {
        let p = c.position_at_distance(s);
        let ground = match road.style().banking {
            Banking::FollowTerrain => terrain.height(p.x, p.y),
            Banking::Level => road.height_at(s),
        };
        ground + lift
    };
    let _ = mesh;
    let n = ((s_end / 0.01).ceil() as usize).max(1);
    let mut len = 0.0f64;
    let mut prev = {
        let p = c.position_at_distance(0.0);
        diegetic::glam::Vec3::new(p.x, y(0.0), p.y)
    };
    for k in 1..=n {
        let s = s_end * k as f32 / n as f32;
        let p = c.position_at_distance(s);
        let q = diegetic::glam::Vec3::new(p.x, y(s), p.y);
        len += f64::from(prev.distance(q));
        prev = q;
    }
    len as f32
}

fn check_uvs_and_alpha(
    road: &Road,
    terrain: &impl Terrain,
    mesh: &RoadMesh,
) -> Result<(), TestCaseError> {
    let per_row = mesh.columns as usize + 1;
    let scale = road.style().texture_scale;
    let mut prev_v = -1.0f32;
    for r in 0..mesh.rows() {
        let row = r * per_row..(r + 1) * per_row;
        let v = mesh.uvs[row.start].y;
        // One v per cross-section, growing along the road.
        for k in row.clone() {
            prop_assert_eq!(mesh.uvs[k].y, v);
        }
        // Non-decreasing: fan sections at a cusp share the centre.
        prop_assert!(v >= prev_v);
        prev_v = v;
        let s = mesh.distances[row.start];
        // Sparse check of v ∝ draped arc length (every 7th row and the last).
        if (r % 7 == 0 || r + 1 == mesh.rows()) && s > 1.0 {
            let want = draped_length(road, terrain, mesh, s) / scale;
            prop_assert!((v - want).abs() <= 0.005 * want, "row {r}: v {v} vs {want}");
        }
        let half = 0.5 * road.width_at(s);
        let falloff = road.style().edge_falloff.min(half);
        for k in row {
            let u = mesh.uvs[k].x;
            let nominal = half * (1.0 - 2.0 * u);
            let a = mesh.alphas[k];
            if u == 0.0 || u == 1.0 {
                prop_assert_eq!(a, 0.0, "outer edge");
            }
            if nominal.abs() <= half - falloff {
                prop_assert_eq!(a, 1.0, "core");
            }
            prop_assert!((0.0..=1.0).contains(&a));
        }
    }
    Ok(())
}

fn points_strategy() -> impl Strategy<Value = Vec<(f32, f32)>> {
    prop::collection::vec((0.0f32..1.0, 0.0f32..1.0), 2..6)
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 24,
        // Past failures are kept next to this file; by default proptest
        // would keep them in tests/proptest-regressions/, apart from it.
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::default()
    })]

    #[test]
    fn draped_roads_conform_face_up_and_map_uvs_by_length(
        seed in any::<u64>(),
        pts in points_strategy(),
        width in 2.0f32..12.0,
        coarse in any::<bool>(),
        roughness in 0.0f32..0.3,
    ) {
        let spacing = 1.0;
        let field = terrain(seed, 64, spacing, roughness);
        let centre = spline(&pts, 63.0, 8.0);
        let mut style = RoadStyle::new(width).expect("style");
        style.tolerance = 0.05;
        style.width = Width::keyed(&[(0.0, width), (40.0, width * 0.6), (80.0, width)]).expect("w");
        if coarse {
            style.max_segment = 50.0;
            style.cross_segments = 1;
        }
        let road = match Road::new(centre, style.clone(), &field) {
            // The natural spline may swing out of the field: a typed error.
            Err(RoadError::OutsideTerrain { .. }) => return Err(TestCaseError::reject("outside")),
            r => r.expect("road"),
        };
        // Control points a few centimetres apart make a road too short for
        // the conformity sampling below to see a hundred points of.
        if road.centreline().length() < 4.0 {
            return Err(TestCaseError::reject("too short to sample"));
        }
        let mesh = road.mesh(&field).expect("mesh");
        let (bad, smallest) = bad_triangles(&mesh);
        prop_assert_eq!(bad, 0, "flipped or degenerate triangles (smallest {})", smallest);
        let (worst, n) = conformity(&mesh, &field, style.lift, 0.125);
        prop_assert!(n > 100);
        prop_assert!(worst <= style.tolerance, "road leaves the terrain by {worst}");
        check_uvs_and_alpha(&road, &field, &mesh)?;
    }
}

#[test]
fn hairpin_tighter_than_half_the_width_never_folds() {
    let field = terrain(7, 64, 1.0, 0.1);
    // A U-turn of radius ~2 for a road 12 wide.
    let pts = [
        Vec2::new(10.0, 10.0),
        Vec2::new(30.0, 30.0),
        Vec2::new(32.0, 34.0),
        Vec2::new(28.0, 34.0),
        Vec2::new(12.0, 50.0),
    ];
    let centre = Spline::natural(&pts).expect("spline");
    let min_radius = (0..1000)
        .map(|k| {
            1.0 / centre
                .curvature_at_distance(centre.length() * k as f32 / 1000.0)
                .abs()
        })
        .fold(f32::INFINITY, f32::min);
    assert!(
        min_radius < 3.0,
        "the test needs a tight bend ({min_radius})"
    );
    for banking in [Banking::FollowTerrain, Banking::Level] {
        let mut style = RoadStyle::new(12.0).expect("style");
        style.banking = banking;
        style.tolerance = 0.05;
        let road = Road::new(centre.clone(), style, &field).expect("road");
        let mesh = road.mesh(&field).expect("mesh");
        let (bad, smallest) = bad_triangles(&mesh);
        assert_eq!(bad, 0, "{banking:?}: smallest {smallest}");
    }
}

#[test]
fn bad_input_is_a_typed_error() {
    let field = terrain(1, 32, 1.0, 0.0);
    let inside = Spline::natural(&[Vec2::new(5.0, 5.0), Vec2::new(25.0, 20.0)]).expect("s");
    for w in [0.0, -3.0, f32::NAN, f32::INFINITY] {
        assert_eq!(RoadStyle::new(w).map(|_| ()), Err(RoadError::BadWidth));
        assert_eq!(
            Width::keyed(&[(0.0, 4.0), (5.0, w)]).map(|_| ()),
            Err(RoadError::BadWidth)
        );
    }
    assert_eq!(Width::keyed(&[]).map(|_| ()), Err(RoadError::BadWidth));
    assert_eq!(
        Width::keyed(&[(5.0, 1.0), (1.0, 1.0)]).map(|_| ()),
        Err(RoadError::BadWidth)
    );
    let mut style = RoadStyle::new(4.0).expect("style");
    style.tolerance = 0.0;
    assert_eq!(
        Road::new(inside.clone(), style, &field).map(|_| ()),
        Err(RoadError::BadStyle("tolerance"))
    );
    let mut style = RoadStyle::new(4.0).expect("style");
    style.texture_scale = f32::NAN;
    assert_eq!(
        Road::new(inside.clone(), style, &field).map(|_| ()),
        Err(RoadError::BadStyle("texture_scale"))
    );
    // Outside the field, or an edge hanging over its border.
    let outside = Spline::natural(&[Vec2::new(5.0, 5.0), Vec2::new(60.0, 20.0)]).expect("s");
    assert!(matches!(
        Road::new(outside, RoadStyle::new(4.0).expect("style"), &field),
        Err(RoadError::OutsideTerrain { .. })
    ));
    let hanging = Spline::natural(&[Vec2::new(1.0, 5.0), Vec2::new(1.0, 20.0)]).expect("s");
    assert!(matches!(
        Road::new(hanging, RoadStyle::new(4.0).expect("style"), &field),
        Err(RoadError::OutsideTerrain { .. })
    ));
}

#[test]
fn the_road_is_hit_from_above_and_from_below() {
    let field = terrain(3, 32, 1.0, 0.0);
    let centre = spline(&[(0.1, 0.5), (0.5, 0.55), (0.9, 0.5)], 31.0, 2.0);
    let road = Road::new(centre, RoadStyle::new(4.0).expect("style"), &field).expect("road");
    let surface = road.mesh(&field).expect("mesh").surface().expect("surface");
    let mid = road.centreline().position_at_distance(road.length() * 0.5);
    let y = field.height(mid.x, mid.y);
    let from_above = diegetic::Ray::new(
        diegetic::glam::Vec3::new(mid.x, y + 10.0, mid.y),
        -diegetic::glam::Vec3::Y,
    );
    let from_below = diegetic::Ray::new(
        diegetic::glam::Vec3::new(mid.x, y - 10.0, mid.y),
        diegetic::glam::Vec3::Y,
    );
    let above = surface.cast_road(&from_above).expect("hit from above");
    let below = surface
        .cast_road(&from_below)
        .expect("two-sided: hit from below");
    assert!(above.hit.front_face);
    assert!(!below.hit.front_face);
    assert!((above.along - below.along).abs() < 1e-3);
    assert!((above.along - road.length() * 0.5).abs() < 0.05);
}

#[test]
fn a_width_step_is_sharp_and_still_follows_the_terrain() {
    use diegetic::terrain::{HeightField, STEP_RAMP_MIN};
    let field = HeightField::from_fn(101, 101, 1.0, Vec2::ZERO, |x, z| {
        3.0 * (x * 0.1).sin() * (z * 0.13).cos()
    })
    .expect("field");
    let centre = Spline::natural(&[Vec2::new(10.0, 50.0), Vec2::new(90.0, 50.0)]).expect("line");
    let mut style = RoadStyle::new(4.0).expect("style");
    // 10 m wide up to 40 m, 3 m after: the documented step.
    style.width = Width::keyed(&[(0.0, 10.0), (40.0, 10.0), (40.0, 3.0)]).expect("w");
    let road = Road::new(centre, style.clone(), &field).expect("road");
    let mesh = road.mesh(&field).expect("mesh");
    let (bad, smallest) = bad_triangles(&mesh);
    assert_eq!(
        bad, 0,
        "flipped or degenerate triangles (smallest {smallest})"
    );
    // Inside every triangle (the strips across the step too), as close to
    // the terrain as the tolerance asks.
    let mut worst = (0.0f32, 0.0f32);
    for t in mesh.indices.chunks_exact(3) {
        let [a, b, c] = [t[0], t[1], t[2]].map(|i| mesh.positions[i as usize]);
        for (wb, wc) in [(1.0 / 3.0, 1.0 / 3.0), (0.5, 0.0), (0.0, 0.5), (0.5, 0.5)] {
            let p = a * (1.0 - wb - wc) + b * wb + c * wc;
            let e = (p.y - field.height(p.x, p.z) - style.lift).abs();
            if e > worst.0 {
                worst = (e, mesh.distances[t[0] as usize]);
            }
        }
    }
    assert!(
        worst.0 <= style.tolerance,
        "{} off the terrain at s = {}",
        worst.0,
        worst.1
    );
    // And it reads as a step: full width up to 40 m, the new one from the
    // end of the ramp on.
    // `distances` is per vertex: a row's vertices share one.
    let per_row = mesh
        .distances
        .iter()
        .take_while(|&&d| d == mesh.distances[0])
        .count();
    for (row, d) in mesh
        .positions
        .chunks_exact(per_row)
        .zip(mesh.distances.iter().step_by(per_row))
    {
        let (first, last) = (row[0], row[per_row - 1]);
        let width = Vec2::new(first.x - last.x, first.z - last.z).length();
        if *d <= 40.0 {
            assert!((width - 10.0).abs() < 1e-3, "{width} at {d}");
        } else if *d >= 40.0 + STEP_RAMP_MIN {
            assert!((width - 3.0).abs() < 1e-3, "{width} at {d}");
        }
    }
}
