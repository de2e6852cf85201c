//! `HeightField`: construction errors, bilinear sampling, normals, PNG height
//! maps, and exact ray casts checked against a brute-force marcher.

use diegetic::glam::{Vec2, Vec3};
use diegetic::terrain::{HeightField, Terrain, TerrainError};
use diegetic::{Ray, SurfaceRaycaster};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

fn field(columns: u32, rows: u32, spacing: f32, seed: u64) -> HeightField {
    let mut s = seed | 1;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 40) as f32 / (1u64 << 24) as f32
    };
    let heights: Vec<f32> = (0..columns * rows).map(|_| next() * 4.0 - 2.0).collect();
    HeightField::new(columns, rows, spacing, Vec2::new(-3.0, 5.0), &heights).expect("field")
}

#[test]
fn bad_input_is_a_typed_error() {
    let o = Vec2::ZERO;
    assert_eq!(
        HeightField::new(0, 0, 1.0, o, &[]),
        Err(TerrainError::TooSmall {
            columns: 0,
            rows: 0
        })
    );
    assert_eq!(
        HeightField::new(1, 5, 1.0, o, &[0.0; 5]),
        Err(TerrainError::TooSmall {
            columns: 1,
            rows: 5
        })
    );
    assert_eq!(
        HeightField::new(2, 2, 1.0, o, &[0.0; 3]),
        Err(TerrainError::LengthMismatch {
            expected: 4,
            actual: 3
        })
    );
    assert_eq!(
        HeightField::new(2, 2, 1.0, o, &[0.0, 1.0, f32::NAN, 0.0]),
        Err(TerrainError::NonFiniteHeight { index: 2 })
    );
    for spacing in [0.0, -1.0, f32::NAN, f32::INFINITY] {
        assert_eq!(
            HeightField::new(2, 2, spacing, o, &[0.0; 4]),
            Err(TerrainError::BadGeometry)
        );
    }
    assert_eq!(
        HeightField::new(2, 2, 1.0, Vec2::new(f32::NAN, 0.0), &[0.0; 4]),
        Err(TerrainError::BadGeometry)
    );
    assert_eq!(
        HeightField::new(4, 4, f32::MAX, o, &[0.0; 16]),
        Err(TerrainError::BadGeometry)
    );
    assert!(matches!(
        HeightField::from_png(b"not a png", 1.0, o, 0.0, 1.0),
        Err(TerrainError::Png(_))
    ));
}

#[test]
fn sampling_is_bilinear_and_exact_at_samples() {
    let f = field(7, 5, 2.0, 9);
    for j in 0..5 {
        for i in 0..7 {
            let p = f.sample_position(i, j);
            assert_eq!(f.height(p.x, p.z), p.y);
        }
    }
    // Cell centre: the mean of its four corners.
    let (a, b, c, d) = (
        f.sample_position(2, 1),
        f.sample_position(3, 1),
        f.sample_position(2, 2),
        f.sample_position(3, 2),
    );
    let centre = (a + d) * 0.5;
    let mean = (a.y + b.y + c.y + d.y) / 4.0;
    assert!((f.height(centre.x, centre.z) - mean).abs() < 1e-5);
    // Outside the field the border continues.
    let corner = f.sample_position(0, 0);
    assert_eq!(f.height(corner.x - 50.0, corner.z - 50.0), corner.y);
    assert!(f.height(f32::NAN, 0.0).is_nan());
}

#[test]
fn normals_are_central_differences() {
    // A plane y = 0.5 x − 0.25 z: every normal is the plane's.
    let f = HeightField::from_fn(9, 9, 0.5, Vec2::ZERO, |x, z| 0.5 * x - 0.25 * z).expect("f");
    let want = Vec3::new(-0.5, 1.0, 0.25).normalize();
    for (x, z) in [(1.0, 1.0), (2.3, 0.7), (3.0, 3.9)] {
        assert!((f.normal(x, z) - want).length() < 1e-5, "{x} {z}");
    }
    // A bump: the normal at a grid point is the central difference of the samples.
    let g = field(6, 6, 1.0, 3);
    let p = g.sample_position(2, 3);
    let h = |i, j| g.sample(i, j).expect("in range");
    let n = Vec3::new(-(h(3, 3) - h(1, 3)) / 2.0, 1.0, -(h(2, 4) - h(2, 2)) / 2.0).normalize();
    assert!((g.normal(p.x, p.z) - n).length() < 1e-5);
}

fn encode_gray16(w: u32, h: u32, values: &[u16]) -> Vec<u8> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, w, h);
        enc.set_color(png::ColorType::Grayscale);
        enc.set_depth(png::BitDepth::Sixteen);
        let mut wr = enc.write_header().expect("header");
        let bytes: Vec<u8> = values.iter().flat_map(|v| v.to_be_bytes()).collect();
        wr.write_image_data(&bytes).expect("data");
    }
    out
}

#[test]
fn sixteen_bit_png_keeps_every_bit() {
    let (w, h) = (5u32, 3u32);
    let values: Vec<u16> = (0..w * h).map(|k| (k * 4099 + 1) as u16).collect();
    let bytes = encode_gray16(w, h, &values);
    let f = HeightField::from_png(&bytes, 2.0, Vec2::new(1.0, 1.0), -100.0, 555.35).expect("png");
    assert_eq!((f.columns(), f.rows()), (w, h));
    for j in 0..h {
        for i in 0..w {
            let v = values[(j * w + i) as usize];
            let want = -100.0 + 655.35 * (f32::from(v) / 65535.0);
            let got = f.sample(i, j).expect("sample");
            assert!((got - want).abs() < 1e-4, "({i},{j}) {got} vs {want}");
        }
    }
    // Neighbouring 16-bit levels stay distinct (8 bits would merge them).
    let two = encode_gray16(2, 2, &[1000, 1001, 1002, 1003]);
    let f = HeightField::from_png(&two, 1.0, Vec2::ZERO, 0.0, 65535.0).expect("png");
    assert_eq!(f.heights(), &[1000.0, 1001.0, 1002.0, 1003.0]);
    // Colour images are refused.
    let mut rgb = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut rgb, 1, 1);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        enc.write_header()
            .expect("header")
            .write_image_data(&[1, 2, 3])
            .expect("data");
    }
    assert!(matches!(
        HeightField::from_png(&rgb, 1.0, Vec2::ZERO, 0.0, 1.0),
        Err(TerrainError::Png(_))
    ));
}

/// Brute force: dense steps of `spacing / 64` along the part of the ray over
/// the field (both ends included), the crossing bisected to full precision.
/// Returns the distance.
fn march(f: &HeightField, ray: &Ray, t_max: f32) -> Option<f32> {
    let (o, d) = (ray.origin(), ray.direction());
    let (lo, hi) = (f.origin(), f.origin() + f.extent());
    let (mut ta, mut tb) = (0.0f32, t_max);
    for (o, d, lo, hi) in [(o.x, d.x, lo.x, hi.x), (o.z, d.z, lo.y, hi.y)] {
        if d == 0.0 {
            if o < lo || o > hi {
                return None;
            }
            continue;
        }
        let (a, b) = ((lo - o) / d, (hi - o) / d);
        ta = ta.max(a.min(b));
        tb = tb.min(a.max(b));
    }
    if ta > tb {
        return None;
    }
    let g = |t: f32| {
        let p = ray.at(t);
        p.y - f.height(p.x, p.z)
    };
    let step = f.spacing() / 64.0;
    let n = ((tb - ta) / step).ceil().max(1.0) as usize;
    let mut prev: Option<(f32, f32)> = None;
    for k in 0..=n {
        let t = if k == n { tb } else { ta + k as f32 * step };
        let v = g(t);
        if v == 0.0 {
            return Some(t);
        }
        if let Some((pt, pv)) = prev
            && pv.signum() != v.signum()
        {
            let (mut lo, mut hi, mut vlo) = (pt, t, pv);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                let vm = g(mid);
                if vm.signum() == vlo.signum() {
                    lo = mid;
                    vlo = vm;
                } else {
                    hi = mid;
                }
            }
            return Some(0.5 * (lo + hi));
        }
        prev = Some((t, v));
    }
    None
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 256,
        // Past failures are kept next to this file; by default proptest
        // would keep them in tests/proptest-regressions/, apart from it.
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::default()
    })]

    /// Exact casts agree with the marcher on hit/miss and position within
    /// 1e-3 × the cell size. Rays whose crossing is too shallow for the
    /// marcher's step (two roots within one step) are the marcher's blind
    /// spot, so rays come from above or below at a real angle.
    #[test]
    fn cast_matches_brute_force_marcher(
        seed in any::<u64>(),
        cols in 2u32..12,
        rows in 2u32..12,
        spacing in 0.25f32..4.0,
        from in (0.0f32..1.0, 0.0f32..1.0, 3.0f32..12.0),
        to in (-0.2f32..1.2, -0.2f32..1.2),
        below in any::<bool>(),
    ) {
        let f = field(cols, rows, spacing, seed);
        let o2 = f.origin();
        let e = f.extent();
        let y = if below { -from.2 } else { from.2 };
        let origin = Vec3::new(o2.x + from.0 * e.x, y, o2.y + from.1 * e.y);
        let target = Vec3::new(o2.x + to.0 * e.x, 0.0, o2.y + to.1 * e.y);
        let ray = Ray::new(origin, target - origin);
        let reach = (e.length() + 30.0) * 2.0;
        let exact = f.cast(&ray);
        let brute = march(&f, &ray, reach);
        // The marcher's blind spot: a crossing pair (in and out again)
        // within one of its steps. The exact cast may report it; then the
        // ray must touch the surface there and leave it within the step.
        let g = |t: f32| { let p = ray.at(t); p.y - f.height(p.x, p.z) };
        let step = spacing / 64.0;
        let blind = |t: f32| g(t - step).signum() == g(t + step).signum();
        let brute = match (exact, brute) {
            (Some(h), b) if b.is_none_or(|t| t > h.distance + step) && blind(h.distance) => {
                prop_assert!((h.position.y - f.height(h.position.x, h.position.z)).abs() <= 1e-3 * spacing);
                Some(h.distance)
            }
            _ => brute,
        };
        match (exact, brute) {
            (None, None) => {}
            (Some(h), Some(t)) => {
                let tol = 1e-3 * spacing;
                prop_assert!((h.position - ray.at(t)).length() <= tol,
                    "exact {:?} vs marched {:?}", h.position, ray.at(t));
                prop_assert!((h.position.y - f.height(h.position.x, h.position.z)).abs() <= tol);
                prop_assert_eq!(h.front_face, !below);
            }
            (a, b) => prop_assert!(false, "exact {a:?} vs marched {b:?}"),
        }
    }

    /// Horizontal and near-horizontal rays skimming the field: every exact
    /// hit lies on the surface, and the marcher finds nothing closer.
    #[test]
    fn grazing_casts_land_on_the_surface(
        seed in any::<u64>(),
        spacing in 0.5f32..2.0,
        y in -2.0f32..2.0,
        dy in -0.05f32..0.05,
        angle in 0.0f32..std::f32::consts::TAU,
    ) {
        let f = field(10, 10, spacing, seed);
        let c = f.origin() + f.extent() * 0.5;
        let dir = Vec3::new(angle.cos(), dy, angle.sin());
        let origin = Vec3::new(c.x, y, c.y) - dir * f.extent().length();
        let ray = Ray::new(origin, dir);
        if let Some(h) = f.cast(&ray) {
            prop_assert!((h.position.y - f.height(h.position.x, h.position.z)).abs() <= 1e-3 * spacing);
            if let Some(t) = march(&f, &ray, h.distance) {
                prop_assert!(t >= h.distance - 1e-3 * spacing, "marcher found {t} < {}", h.distance);
            }
        }
    }
}

#[test]
fn vertical_rays_hit_the_sampled_height_and_report_the_frame() {
    let f = field(9, 7, 1.5, 42);
    let e = f.extent();
    for k in 0..50 {
        let (a, b) = ((k as f32 * 0.137).fract(), (k as f32 * 0.291).fract());
        let p = f.origin() + Vec2::new(a, b) * e;
        let hit = f
            .cast(&Ray::new(Vec3::new(p.x, 10.0, p.y), -Vec3::Y))
            .expect("hit");
        assert!((hit.position.y - f.height(p.x, p.y)).abs() < 1e-5);
        assert!((hit.uv - Vec2::new(a, b)).length() < 1e-5);
        assert!(hit.front_face);
        // dpdv × dpdu is the upward (front) side, and the frame matches a
        // finite difference of locate().
        assert!(hit.dpdv.cross(hit.dpdu).y > 0.0);
        let du = 1e-3;
        let q = f.locate(hit.uv + Vec2::new(du, 0.0)).expect("inside");
        let fd = (q.position - f.locate(hit.uv).expect("inside").position) / du;
        if a + du < 1.0 && ((a * 8.0).fract() - 0.0).abs() > 0.01 {
            assert!(
                (fd - hit.dpdu).length() < 0.02 * hit.dpdu.length(),
                "{fd} vs {}",
                hit.dpdu
            );
        }
    }
    // Off the field, invalid rays, pointing away: misses.
    let o = f.origin();
    assert!(
        f.cast(&Ray::new(Vec3::new(o.x - 1.0, 10.0, o.y), -Vec3::Y))
            .is_none()
    );
    assert!(
        f.cast(&Ray::new(Vec3::new(o.x + 1.0, 10.0, o.y + 1.0), Vec3::Y))
            .is_none()
    );
    assert!(f.cast(&Ray::new(Vec3::NAN, -Vec3::Y)).is_none());
    assert!(f.locate(Vec2::new(1.5, 0.5)).is_none());
    assert!(f.locate(Vec2::NAN).is_none());
}

#[test]
fn huge_sizes_are_an_error_before_any_allocation() {
    let huge = HeightField::from_fn(u32::MAX, u32::MAX, 1.0, Vec2::ZERO, |_, _| 0.0);
    assert_eq!(
        huge.map(|_| ()),
        Err(TerrainError::TooLarge {
            columns: u32::MAX,
            rows: u32::MAX
        })
    );
    let wide = HeightField::from_fn(1 << 20, 1 << 10, 1.0, Vec2::ZERO, |_, _| 0.0);
    assert!(matches!(wide, Err(TerrainError::TooLarge { .. })));
}

/// `project` on a height field: no densely sampled surface point is
/// nearer, an interior answer is a foot point (offset along the exact
/// normal), the side and the limit are honoured.
#[test]
fn heightfield_project_finds_the_nearest_surface_point() {
    let field = HeightField::from_fn(12, 10, 0.5, Vec2::new(-2.0, 1.0), |x, z| {
        0.8 * (x * 1.3).sin() * (z * 0.9).cos() + 0.1 * x
    })
    .expect("field");
    let n = 600;
    let samples: Vec<Vec3> = (0..=n)
        .flat_map(|j| (0..=n).map(move |i| Vec2::new(i as f32 / n as f32, j as f32 / n as f32)))
        .filter_map(|uv| field.locate(uv).map(|p| p.position))
        .collect();
    let mut s = 0x1234_5678_9abc_def1u64;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 40) as f32 / (1u64 << 24) as f32
    };
    let (lo, hi) = (field.origin(), field.origin() + field.extent());
    for k in 0..300 {
        let q = Vec3::new(
            lo.x - 1.0 + next() * (hi.x - lo.x + 2.0),
            -2.0 + next() * 4.0,
            lo.y - 1.0 + next() * (hi.y - lo.y + 2.0),
        );
        let hit = field.project(q, f32::INFINITY).expect("an answer");
        let sampled = samples
            .iter()
            .map(|p| p.distance(q))
            .fold(f32::INFINITY, f32::min);
        assert!(
            hit.distance <= sampled + 1e-5,
            "{k}: at {q} {} vs sampled {sampled}",
            hit.distance
        );
        // Sampling at 1/600 of the field misses by at most its spacing.
        assert!(
            hit.distance >= sampled - 0.02,
            "{k}: at {q} {} vs sampled {sampled}",
            hit.distance
        );
        let n_exact = hit.dpdv.cross(hit.dpdu).normalize();
        let interior = hit.uv.min_element() > 1e-3 && hit.uv.max_element() < 1.0 - 1e-3;
        if interior && hit.distance > 1e-2 {
            let off = (q - hit.position).normalize();
            // Cell edges are creases of the surface: there the offset only
            // lies between the neighbouring cells' normals.
            let g = (Vec2::new(hit.position.x, hit.position.z) - lo) / field.spacing();
            let on_crease = (g.x - g.x.round()).abs() < 1e-3 || (g.y - g.y.round()).abs() < 1e-3;
            if !on_crease {
                assert!(
                    off.cross(n_exact).length() < 1e-3,
                    "{k}: at {q} not a foot point"
                );
            }
        }
        assert_eq!(hit.front_face, (q - hit.position).dot(n_exact) >= 0.0);
        assert!(field.project(q, hit.distance * 0.98 - 1e-4).is_none());
    }
    assert!(field.project(Vec3::NAN, 1.0).is_none());
    assert!(field.project(Vec3::ZERO, -1.0).is_none());
}
