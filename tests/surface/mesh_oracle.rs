//! `MeshSurface::cast` against a brute-force Möller–Trumbore over every
//! triangle, on generated meshes with non-unit, thin and degenerate triangles,
//! UV seams and non-identity transforms; rays from all around, grazing, from
//! inside and axis-aligned.

use diegetic::glam::{Mat4, Quat, Vec2, Vec3};
use diegetic::{MeshSurface, Ray, SurfaceRaycaster};

use crate::point_triangle::point_triangle_distance;

/// xorshift64*: deterministic, dependency-free.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn f(&mut self) -> f32 {
        (self.next() >> 40) as f32 / (1u64 << 24) as f32
    }
    fn range(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * self.f()
    }
    fn unit(&mut self) -> Vec3 {
        loop {
            let v = Vec3::new(
                self.range(-1., 1.),
                self.range(-1., 1.),
                self.range(-1., 1.),
            );
            let l = v.length();
            if l > 0.1 && l <= 1.0 {
                return v / l;
            }
        }
    }
}

struct TestMesh {
    name: &'static str,
    positions: Vec<Vec3>,
    uvs: Vec<Vec2>,
    indices: Vec<u32>,
    model: Mat4,
}

/// A bumpy UV sphere: seam at u = 0/1 (duplicated vertices, different UVs),
/// degenerate fans at the poles, thin slivers near them.
fn bumpy_sphere(rings: u32, segs: u32, radius: f32) -> (Vec<Vec3>, Vec<Vec2>, Vec<u32>) {
    let (mut p, mut uv, mut idx) = (vec![], vec![], vec![]);
    for j in 0..=rings {
        for i in 0..=segs {
            let (u, v) = (i as f32 / segs as f32, j as f32 / rings as f32);
            let (theta, phi) = (u * std::f32::consts::TAU, v * std::f32::consts::PI);
            let bump = 1.0 + 0.15 * (5.0 * theta).sin() * (3.0 * phi).sin();
            p.push(
                Vec3::new(phi.sin() * theta.cos(), phi.cos(), phi.sin() * theta.sin())
                    * radius
                    * bump,
            );
            uv.push(Vec2::new(u, v));
        }
    }
    let row = segs + 1;
    for j in 0..rings {
        for i in 0..segs {
            let a = j * row + i;
            idx.extend_from_slice(&[a, a + 1, a + row, a + 1, a + row + 1, a + row]);
        }
    }
    (p, uv, idx)
}

/// A triangle soup at many scales: tiny, huge, needles, exact degenerates and
/// overlapping, mirrored UVs.
fn soup(rng: &mut Rng, n: usize) -> (Vec<Vec3>, Vec<Vec2>, Vec<u32>) {
    let (mut p, mut uv, mut idx) = (vec![], vec![], vec![]);
    for k in 0..n {
        let c = Vec3::new(rng.range(-4., 4.), rng.range(-4., 4.), rng.range(-4., 4.));
        let scale = 10f32.powf(rng.range(-2.5, 0.7));
        let a = c + rng.unit() * scale;
        let b = c + rng.unit() * scale;
        let tri = match k % 7 {
            // Needle: third vertex almost on the segment ab.
            0 => [a, b, a.lerp(b, 0.3) + rng.unit() * scale * 1e-3],
            // Exactly repeated vertex.
            1 => [a, b, a],
            // Collinear.
            2 => [a, b, a + (b - a) * 2.0],
            _ => [a, b, c + rng.unit() * scale],
        };
        let base = p.len() as u32;
        p.extend_from_slice(&tri);
        for _ in 0..3 {
            uv.push(Vec2::new(rng.range(-1., 2.), rng.range(-1., 2.)));
        }
        idx.extend_from_slice(&[base, base + 1, base + 2]);
    }
    (p, uv, idx)
}

/// A height-field terrain grid (axis-aligned vertex columns, shared edges).
fn terrain(n: u32, size: f32) -> (Vec<Vec3>, Vec<Vec2>, Vec<u32>) {
    let (mut p, mut uv, mut idx) = (vec![], vec![], vec![]);
    for j in 0..=n {
        for i in 0..=n {
            let (u, v) = (i as f32 / n as f32, j as f32 / n as f32);
            let (x, z) = ((u - 0.5) * size, (v - 0.5) * size);
            let h = 0.3 * (x * 1.7).sin() * (z * 1.3).cos() + 0.05 * (x * 9.0).cos();
            p.push(Vec3::new(x, h, z));
            uv.push(Vec2::new(u, v));
        }
    }
    let row = n + 1;
    for j in 0..n {
        for i in 0..n {
            let a = j * row + i;
            idx.extend_from_slice(&[a, a + row, a + 1, a + 1, a + row, a + row + 1]);
        }
    }
    (p, uv, idx)
}

fn meshes(rng: &mut Rng) -> Vec<TestMesh> {
    let (p, uv, i) = bumpy_sphere(18, 28, 1.7);
    let (p2, uv2, i2) = soup(rng, 700);
    let (p3, uv3, i3) = terrain(20, 6.0);
    vec![
        TestMesh {
            name: "sphere (identity)",
            positions: p.clone(),
            uvs: uv.clone(),
            indices: i.clone(),
            model: Mat4::IDENTITY,
        },
        TestMesh {
            name: "sphere (non-uniform scale, rotated, moved)",
            positions: p,
            uvs: uv,
            indices: i,
            model: Mat4::from_scale_rotation_translation(
                Vec3::new(2.5, 0.4, 1.3),
                Quat::from_euler(diegetic::glam::EulerRot::XYZ, 0.3, -1.1, 0.7),
                Vec3::new(3.0, -2.0, 10.0),
            ),
        },
        TestMesh {
            name: "soup",
            positions: p2,
            uvs: uv2,
            indices: i2,
            model: Mat4::IDENTITY,
        },
        TestMesh {
            name: "terrain (mirrored, scaled)",
            positions: p3,
            uvs: uv3,
            indices: i3,
            model: Mat4::from_translation(Vec3::new(-1.0, 0.5, 2.0))
                * Mat4::from_scale(Vec3::new(-0.5, 3.0, 0.8)),
        },
    ]
}

/// The oracle's own Möller–Trumbore (textbook, scalar glam::Vec3).
fn mt(o: Vec3, d: Vec3, a: Vec3, b: Vec3, c: Vec3) -> Option<(f32, f32, f32)> {
    let e1 = b - a;
    let e2 = c - a;
    // Degenerate rule documented on MeshSurface: sin(angle) < 1e-6.
    if e1
        .cross(e2)
        .length()
        .partial_cmp(&(1e-6 * e1.length() * e2.length()))
        != Some(std::cmp::Ordering::Greater)
    {
        return None;
    }
    let p = d.cross(e2);
    let det = e1.dot(p);
    if det == 0.0 {
        return None;
    }
    let inv = 1.0 / det;
    let s = o - a;
    let u = s.dot(p) * inv;
    if !(0.0..=1.0).contains(&u) {
        return None;
    }
    let q = s.cross(e1);
    let v = d.dot(q) * inv;
    if v < 0.0 || u + v > 1.0 {
        return None;
    }
    let t = e2.dot(q) * inv;
    (t >= 0.0).then_some((t, u, v))
}

struct OracleHit {
    distance: f32,
    tri: u32,
    uv: Vec2,
    /// Smallest barycentric weight: near 0 means near an edge.
    edge: f32,
}

fn oracle_tri(m: &TestMesh, o: Vec3, d: Vec3, len: f32, t: u32) -> Option<OracleHit> {
    let i = |k: u32| m.indices[(t * 3 + k) as usize] as usize;
    let (a, b, c) = (m.positions[i(0)], m.positions[i(1)], m.positions[i(2)]);
    let (tt, u, v) = mt(o, d, a, b, c)?;
    let w = 1.0 - u - v;
    Some(OracleHit {
        distance: tt / len,
        tri: t,
        uv: m.uvs[i(0)] * w + m.uvs[i(1)] * u + m.uvs[i(2)] * v,
        edge: w.min(u).min(v),
    })
}

fn oracle(m: &TestMesh, inv: Mat4, ray: &Ray) -> (Option<OracleHit>, Vec3, Vec3, f32) {
    let o = inv.transform_point3(ray.origin());
    let d0 = inv.transform_vector3(ray.direction());
    let len = d0.length();
    let d = d0 / len;
    let mut best: Option<OracleHit> = None;
    for t in 0..(m.indices.len() / 3) as u32 {
        if let Some(h) = oracle_tri(m, o, d, len, t) {
            if best.as_ref().is_none_or(|b| h.distance < b.distance) {
                best = Some(h);
            }
        }
    }
    (best, o, d, len)
}

fn random_ray(rng: &mut Rng, center: Vec3, radius: f32) -> Ray {
    match rng.next() % 5 {
        // From all around towards the mesh's bounding sphere.
        0 | 1 => {
            let o = center + rng.unit() * radius * rng.range(1.5, 4.0);
            let target = center + rng.unit() * radius * rng.f();
            Ray::new(o, target - o)
        }
        // Grazing: aimed at the silhouette of the bounding sphere.
        2 => {
            let o = center + rng.unit() * radius * 3.0;
            let to = (center - o).normalize();
            let side = to.any_orthonormal_vector();
            let side = Quat::from_axis_angle(to, rng.range(0.0, std::f32::consts::TAU)) * side;
            let target = center + side * radius * rng.range(0.8, 1.02);
            Ray::new(o, target - o)
        }
        // From inside, any direction.
        3 => Ray::new(center + rng.unit() * radius * rng.f(), rng.unit()),
        // Axis-aligned directions.
        _ => {
            let mut d = Vec3::ZERO;
            d[(rng.next() % 3) as usize] = if rng.next().is_multiple_of(2) {
                1.0
            } else {
                -1.0
            };
            Ray::new(center + rng.unit() * radius * rng.range(0.0, 2.0), d)
        }
    }
}

#[test]
fn mesh_cast_matches_brute_force_moller_trumbore() {
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let rays_per_mesh = 26_000;
    let mut total = 0usize;
    let mut hits = 0usize;
    let mut edge_disagreements = 0usize;
    for m in meshes(&mut rng) {
        let surface = MeshSurface::new(&m.positions, &m.uvs, &m.indices)
            .and_then(|s| s.with_transform(m.model))
            .expect("valid mesh");
        let inv = m.model.inverse();
        // World-space bounding sphere for ray generation.
        let world: Vec<Vec3> = m
            .positions
            .iter()
            .map(|p| m.model.transform_point3(*p))
            .collect();
        let center = world.iter().copied().sum::<Vec3>() / world.len() as f32;
        let radius = world.iter().map(|p| p.distance(center)).fold(0.0, f32::max);
        for _ in 0..rays_per_mesh {
            let ray = random_ray(&mut rng, center, radius);
            total += 1;
            let ours = surface.cast(&ray);
            let (expected, o, d, len) = oracle(&m, inv, &ray);
            match (&ours, &expected) {
                (None, None) => {}
                (Some(h), Some(e)) => {
                    hits += 1;
                    let tol = 1e-4 * e.distance.max(1e-3);
                    let tri = h.triangle.expect("mesh hits carry a triangle");
                    if tri != e.tri
                        && oracle_tri(&m, o, d, len, tri).is_none()
                        && h.barycentric.min_element() < 1e-3
                    {
                        // Ours caught an edge of a nearer triangle (watertight
                        // slack) that the strict oracle rounds away.
                        edge_disagreements += 1;
                        continue;
                    }
                    assert!(
                        (h.distance - e.distance).abs() <= tol,
                        "{}: distance {} vs oracle {} for {ray:?}",
                        m.name,
                        h.distance,
                        e.distance
                    );
                    let tri = h.triangle.expect("mesh hits carry a triangle");
                    // On an exact tie (shared edge, overlapping triangles) the
                    // oracle must agree that our triangle is hit at that distance.
                    // On a tie (shared edge, overlapping triangles) ours may
                    // pick another triangle at the same distance; on a shared
                    // edge the oracle's strict test may even miss ours.
                    let expected_uv = if tri == e.tri {
                        oracle_tri(&m, o, d, len, tri)
                            .expect("oracle's own triangle")
                            .uv
                    } else if let Some(mine) = oracle_tri(&m, o, d, len, tri) {
                        assert!(
                            (mine.distance - e.distance).abs() <= tol,
                            "{}: triangle {tri} vs oracle {} is no tie",
                            m.name,
                            e.tri
                        );
                        mine.uv
                    } else {
                        assert!(
                            h.barycentric.min_element() < 1e-3,
                            "{}: ours hit triangle {tri} away from its edges, the oracle misses it",
                            m.name
                        );
                        edge_disagreements += 1;
                        let i = |k: u32| m.indices[(tri * 3 + k) as usize] as usize;
                        let b = h.barycentric;
                        m.uvs[i(0)] * b.x + m.uvs[i(1)] * b.y + m.uvs[i(2)] * b.z
                    };
                    assert!(
                        (h.uv - expected_uv).abs().max_element() <= 1e-4,
                        "{}: uv {} vs oracle {}",
                        m.name,
                        h.uv,
                        expected_uv
                    );
                    let pos = ray.at(h.distance);
                    assert!(
                        pos.distance(h.position) <= 1e-3 * (1.0 + h.distance),
                        "{}: position {} off the ray ({pos})",
                        m.name,
                        h.position
                    );
                }
                (Some(h), None) => {
                    // Only acceptable within rounding of a triangle edge.
                    let b = h.barycentric;
                    // (ours grows triangles by their rounding bound: watertight)
                    assert!(
                        b.min_element() < 1e-3,
                        "{}: ours hit {h:?}, oracle missed {ray:?}",
                        m.name
                    );
                    edge_disagreements += 1;
                }
                (None, Some(e)) => {
                    assert!(
                        e.edge < 1e-4,
                        "{}: oracle hit triangle {} at {} (edge weight {}), ours missed {ray:?}",
                        m.name,
                        e.tri,
                        e.distance,
                        e.edge
                    );
                    edge_disagreements += 1;
                }
            }
        }
    }
    eprintln!(
        "{total} rays, {hits} agreeing hits, {edge_disagreements} edge-rounding disagreements"
    );
    assert!(total >= 100_000);
    assert!(
        hits > total / 4,
        "too few hits to mean anything: {hits}/{total}"
    );
    assert!(
        edge_disagreements * 1000 <= total,
        "{edge_disagreements} edge disagreements in {total} rays"
    );
}

#[test]
fn transformed_mesh_matches_pre_transformed_mesh() {
    // The transform path must equal baking the transform into the vertices
    // (checked away from edges, where rounding cannot flip the outcome).
    let mut rng = Rng(7);
    let (p, uv, i) = bumpy_sphere(12, 20, 1.0);
    let model = Mat4::from_scale_rotation_translation(
        Vec3::new(3.0, 0.5, 1.5),
        Quat::from_rotation_y(0.8),
        Vec3::new(1.0, 2.0, -3.0),
    );
    let placed = MeshSurface::new(&p, &uv, &i)
        .and_then(|s| s.with_transform(model))
        .expect("mesh");
    let world: Vec<Vec3> = p.iter().map(|x| model.transform_point3(*x)).collect();
    let baked = MeshSurface::new(&world, &uv, &i).expect("mesh");
    let mut compared = 0;
    for _ in 0..5000 {
        let ray = random_ray(&mut rng, Vec3::new(1.0, 2.0, -3.0), 3.0);
        match (placed.cast(&ray), baked.cast(&ray)) {
            (Some(a), Some(b)) => {
                if a.triangle != b.triangle {
                    continue;
                }
                compared += 1;
                assert!((a.distance - b.distance).abs() <= 1e-4 * b.distance.max(1.0));
                assert!((a.uv - b.uv).length() <= 1e-4);
                assert!(a.position.distance(b.position) <= 1e-4 * b.distance.max(1.0));
                // Normals: inverse-transpose vs the baked geometric normal.
                assert!(
                    a.normal.dot(b.normal) > 0.9999,
                    "{} vs {}",
                    a.normal,
                    b.normal
                );
                assert!((a.dpdu - b.dpdu).length() <= 1e-3 * b.dpdu.length().max(1.0));
                assert_eq!(a.front_face, b.front_face);
            }
            (None, None) => {}
            (a, b) => {
                let edge = a.or(b).map_or(1.0, |h| h.barycentric.min_element());
                assert!(
                    edge < 1e-4,
                    "hit/miss disagree away from edges: {a:?} {b:?}"
                );
            }
        }
    }
    assert!(compared > 1000);
}

/// `MeshSurface::project` against the nearest of all (world-space)
/// triangles, on the same meshes and transforms as the ray oracle: 0
/// disagreements over 10,000+ points near, on and far from the surface.
#[test]
fn mesh_project_matches_brute_force_nearest_triangle() {
    let mut rng = Rng(0x5eed_1234_abcd_0001);
    let mut checked = 0;
    let mut disagreements = Vec::new();
    for m in meshes(&mut rng) {
        let surface = MeshSurface::new(&m.positions, &m.uvs, &m.indices)
            .expect("mesh")
            .with_transform(m.model)
            .expect("transform");
        let world: Vec<Vec3> = m
            .positions
            .iter()
            .map(|&p| m.model.transform_point3(p))
            .collect();
        let tris: Vec<[Vec3; 3]> = m
            .indices
            .chunks_exact(3)
            .map(|t| [0, 1, 2].map(|k| world[t[k] as usize]))
            // Degenerate triangles are no candidates (rays never hit them):
            // repeated or collinear corners, an edge sine below 1e-6.
            .filter(|[a, b, c]| {
                let (e1, e2) = (*b - *a, *c - *a);
                e1.cross(e2).length() > 1e-6 * e1.length() * e2.length()
            })
            .collect();
        let (mut lo, mut hi) = (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY));
        for p in &world {
            lo = lo.min(*p);
            hi = hi.max(*p);
        }
        let (center, radius) = (0.5 * (lo + hi), 0.5 * (hi - lo).length());
        for k in 0..2600 {
            // Near the surface (a vertex nudged), inside the bounds, far out.
            let q = match k % 3 {
                0 => {
                    world[(rng.next() % world.len() as u64) as usize]
                        + rng.unit() * rng.range(0.0, 0.05) * radius
                }
                1 => center + rng.unit() * rng.range(0.0, 1.0) * radius,
                _ => center + rng.unit() * rng.range(1.0, 4.0) * radius,
            };
            let brute = tris
                .iter()
                .map(|[a, b, c]| {
                    point_triangle_distance(q.as_dvec3(), a.as_dvec3(), b.as_dvec3(), c.as_dvec3())
                        as f32
                })
                .fold(f32::INFINITY, f32::min);
            let Some(hit) = surface.project(q, f32::INFINITY) else {
                disagreements.push(format!("{}: no answer at {q}", m.name));
                continue;
            };
            let tol = 1e-5 * (1.0 + radius + q.distance(center));
            let consistent = (hit.position.distance(q) - hit.distance).abs() <= tol;
            if (hit.distance - brute).abs() > tol || !consistent {
                disagreements.push(format!(
                    "{}: at {q} project {} vs brute {brute}",
                    m.name, hit.distance
                ));
            }
            // A limit below the distance finds nothing; one above finds it.
            if surface.project(q, brute * 0.99 - tol).is_some()
                || surface.project(q, brute * 1.01 + tol).is_none()
            {
                disagreements.push(format!("{}: max_distance not honoured at {q}", m.name));
            }
            checked += 1;
        }
    }
    assert!(checked >= 10_000, "{checked}");
    assert!(
        disagreements.is_empty(),
        "{} of {checked}: {:?}",
        disagreements.len(),
        &disagreements[..disagreements.len().min(5)]
    );
}

/// What project reports besides the distance: the UV and frame of the
/// nearest point (as `locate` gives them), the side the point is on, and
/// `None` for bad input.
#[test]
fn mesh_project_reports_the_point_like_locate_and_its_side() {
    let (p, uv, i) = terrain(8, 4.0);
    let surface = MeshSurface::new(&p, &uv, &i).expect("mesh");
    let above = Vec3::new(0.3, 5.0, -0.2);
    let hit = surface.project(above, f32::INFINITY).expect("nearest");
    let at = surface.locate(hit.uv).expect("locate");
    assert!(at.position.distance(hit.position) < 1e-4);
    let below = hit.position - hit.normal * 0.5;
    let under = surface.project(below, f32::INFINITY).expect("nearest");
    assert_ne!(hit.front_face, under.front_face, "the two sides differ");
    assert!(surface.project(Vec3::NAN, 1.0).is_none());
    assert!(surface.project(above, f32::NAN).is_none());
    assert!(surface.project(above, -1.0).is_none());
    // So far out that the distance overflows f32: no answer rather than an
    // infinite one (a fuzz finding).
    let far = Vec3::new(3e38, -3e38, 3e38);
    assert!(
        surface
            .project(far, f32::INFINITY)
            .is_none_or(|h| h.distance.is_finite())
    );
}
