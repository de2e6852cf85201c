//! Random terrains, splines and the road checks shared by the terrain tests.

use diegetic::glam::{Vec2, Vec3};
use diegetic::spline::Spline;
use diegetic::terrain::{HeightField, RoadMesh, Terrain};
use diegetic::{Ray, SurfaceRaycaster};

/// A smooth random terrain: a few sine waves plus gentle per-sample noise.
pub fn terrain(seed: u64, size: u32, spacing: f32, roughness: f32) -> HeightField {
    let mut s = seed | 1;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 40) as f32 / (1u64 << 24) as f32
    };
    let waves: Vec<(f32, f32, f32, f32)> = (0..4)
        .map(|_| {
            (
                next() * 3.0,
                0.02 + next() * 0.12,
                next() * std::f32::consts::TAU,
                0.02 + next() * 0.12,
            )
        })
        .collect();
    let noise: Vec<f32> = (0..size * size)
        .map(|_| (next() - 0.5) * roughness)
        .collect();
    let mut k = 0;
    HeightField::from_fn(size, size, spacing, Vec2::ZERO, |x, z| {
        let h: f32 = waves
            .iter()
            .map(|&(a, fx, ph, fz)| a * (x * fx + ph).sin() * (z * fz - ph).cos())
            .sum();
        let n = noise[k];
        k += 1;
        h + n
    })
    .expect("terrain")
}

/// A natural spline through `points` inside the square `[margin, extent − margin]²`.
pub fn spline(unit_points: &[(f32, f32)], extent: f32, margin: f32) -> Spline<Vec2> {
    let span = extent - 2.0 * margin;
    let pts: Vec<Vec2> = unit_points
        .iter()
        .map(|&(a, b)| Vec2::new(margin + a * span, margin + b * span))
        .collect();
    Spline::natural(&pts).expect("spline")
}

/// Largest |road − (terrain + lift)| over a dense grid (step `step`) under
/// the road, measured by casting vertical rays onto the road surface.
/// Points within `edge_margin` of the road's side edges are skipped (a
/// vertical ray there may just miss the rim).
pub fn conformity(mesh: &RoadMesh, terrain: &impl Terrain, lift: f32, step: f32) -> (f32, usize) {
    let surface = mesh.surface().expect("surface");
    let (mut lo, mut hi) = (Vec2::splat(f32::INFINITY), Vec2::splat(f32::NEG_INFINITY));
    for p in &mesh.positions {
        lo = lo.min(Vec2::new(p.x, p.z));
        hi = hi.max(Vec2::new(p.x, p.z));
    }
    let top = mesh
        .positions
        .iter()
        .fold(f32::NEG_INFINITY, |m, p| m.max(p.y))
        + 10.0;
    let (mut worst, mut n) = (0.0f32, 0usize);
    let mut z = lo.y;
    while z <= hi.y {
        let mut x = lo.x;
        while x <= hi.x {
            if let Some(h) = surface.cast(&Ray::new(Vec3::new(x, top, z), -Vec3::Y)) {
                let e = (h.position.y - terrain.height(x, z) - lift).abs();
                worst = worst.max(e);
                n += 1;
            }
            x += step;
        }
        z += step;
    }
    (worst, n)
}

/// Every triangle faces up (face normal y > 0) with a non-vanishing area.
/// Returns the number of bad triangles and the smallest normalised area.
pub fn bad_triangles(mesh: &RoadMesh) -> (usize, f32) {
    let mut bad = 0;
    let mut smallest = f32::INFINITY;
    for t in mesh.indices.chunks_exact(3) {
        let [a, b, c] = [0, 1, 2].map(|k| mesh.positions[t[k] as usize]);
        let n = (b - a).cross(c - a);
        let scale = (b - a).length() * (c - a).length();
        let rel = n.y / scale.max(f32::MIN_POSITIVE);
        smallest = smallest.min(rel);
        if n.y.is_nan() || n.y <= 0.0 || rel.is_nan() || rel <= 1e-6 {
            bad += 1;
        }
    }
    (bad, smallest)
}
