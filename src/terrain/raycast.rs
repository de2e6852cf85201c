//! Exact ray casts against a [`HeightField`]'s bilinear surface.
//!
//! The ray is clipped to the field's bounding box, then walks the grid cells
//! it crosses in order (a 2D DDA over x and z). Inside a cell the height is
//! `h(s, t) = h00 + a·s + b·t + c·s·t` and the ray's `s`, `t` and `y` are
//! linear in the ray parameter, so `y − h` is a quadratic in it: its first
//! root inside the cell's parameter interval is the hit. The first cell with
//! a root ends the walk. Cell arithmetic runs in f64 so grazing rays and far
//! origins keep their accuracy.

use glam::{DVec3, Vec2, Vec3};

use super::{HeightField, Terrain};
use crate::surface::{Ray, SurfaceHit, SurfacePoint, SurfaceRaycaster};

impl HeightField {
    /// The ray parameter (world distance along the unit direction) of the
    /// first crossing of the bilinear surface, `None` on a miss.
    /// Also returns the hit's cell-local position (cell `(i, j)`, `s`, `u` in
    /// `[0, 1]`), which stays exact where the world position would round
    /// off the field (tiny cells, far origins).
    pub(crate) fn cast_distance(&self, ray: &Ray) -> Option<(f64, u32, u32, f64, f64)> {
        if !ray.is_valid() {
            return None;
        }
        let sp = f64::from(self.spacing());
        let o = ray.origin().as_dvec3();
        let d = ray.direction().as_dvec3();
        // Grid space: x and z in cells from sample (0, 0), y in world units.
        let go = DVec3::new(
            (o.x - f64::from(self.origin().x)) / sp,
            o.y,
            (o.z - f64::from(self.origin().y)) / sp,
        );
        let gd = DVec3::new(d.x / sp, d.y, d.z / sp);
        let (lo, hi) = self.height_range();
        let max = DVec3::new(
            f64::from(self.columns() - 1),
            f64::from(hi),
            f64::from(self.rows() - 1),
        );
        let min = DVec3::new(0.0, f64::from(lo), 0.0);
        let (t_in, t_out) = clip_box(go, gd, min, max)?;

        let cols = self.columns() - 2;
        let rows = self.rows() - 2;
        let start = go + gd * t_in;
        // The entry point lies on the clipped box up to rounding: floored at
        // 0 (NaN too), saturated by the cast and capped at the last cell.
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "see above"
        )]
        let (mut i, mut j) = (
            (start.x.floor().max(0.0) as u32).min(cols),
            (start.z.floor().max(0.0) as u32).min(rows),
        );
        let step_i: i64 = if gd.x > 0.0 { 1 } else { -1 };
        let step_j: i64 = if gd.z > 0.0 { 1 } else { -1 };
        // Parameter of the next x / z cell boundary, and per cell.
        let next_boundary = |p: f64, cell: u32, dir: f64| {
            if dir > 0.0 {
                (f64::from(cell) + 1.0 - p) / dir
            } else if dir < 0.0 {
                (f64::from(cell) - p) / dir
            } else {
                f64::INFINITY
            }
        };
        let mut t_next_x = t_in + next_boundary(start.x, i, gd.x);
        let mut t_next_z = t_in + next_boundary(start.z, j, gd.z);
        let dt_x = if gd.x != 0.0 {
            1.0 / gd.x.abs()
        } else {
            f64::INFINITY
        };
        let dt_z = if gd.z != 0.0 {
            1.0 / gd.z.abs()
        } else {
            f64::INFINITY
        };

        let mut t0 = t_in;
        // Each step enters a new cell; no ray crosses more than this many.
        let budget = u64::from(self.columns()) + u64::from(self.rows()) + 4;
        for _ in 0..budget {
            let t1 = t_next_x.min(t_next_z).min(t_out);
            if let Some(t) = self.cell_root(i, j, go, gd, t0, t1) {
                let s = (go.x + gd.x * t - f64::from(i)).clamp(0.0, 1.0);
                let u = (go.z + gd.z * t - f64::from(j)).clamp(0.0, 1.0);
                return Some((t, i, j, s, u));
            }
            if t1 >= t_out {
                return None;
            }
            t0 = t1;
            if t_next_x <= t_next_z {
                match u32::try_from(i64::from(i) + step_i) {
                    Ok(ni) if ni <= cols => i = ni,
                    _ => return None,
                }
                t_next_x += dt_x;
            } else {
                match u32::try_from(i64::from(j) + step_j) {
                    Ok(nj) if nj <= rows => j = nj,
                    _ => return None,
                }
                t_next_z += dt_z;
            }
        }
        None
    }

    /// The first root of `y(t) − h(t)` in `[t0, t1]` inside cell `(i, j)`.
    fn cell_root(&self, i: u32, j: u32, go: DVec3, gd: DVec3, t0: f64, t1: f64) -> Option<f64> {
        let [h00, h10, h01, h11] = self.corners(i, j).map(f64::from);
        // The bilinear patch lies within its corners' height range: a ray
        // wholly above or below it over the cell cannot cross it.
        let (ya, yb) = (go.y + gd.y * t0, go.y + gd.y * t1);
        let (lo, hi) = (
            h00.min(h10).min(h01).min(h11),
            h00.max(h10).max(h01).max(h11),
        );
        let slack = 1e-9 * (1.0 + lo.abs().max(hi.abs()));
        if ya.min(yb) > hi + slack || ya.max(yb) < lo - slack {
            return None;
        }
        let (a, b, c) = (h10 - h00, h01 - h00, h00 - h10 - h01 + h11);
        // Cell-local s(t) = s0 + sd·t, u(t) = u0 + ud·t (z direction).
        let (s0, sd) = (go.x - f64::from(i), gd.x);
        let (u0, ud) = (go.z - f64::from(j), gd.z);
        let qa = -c * sd * ud;
        let qb = gd.y - a * sd - b * ud - c * (s0 * ud + u0 * sd);
        let qc = go.y - h00 - a * s0 - b * u0 - c * s0 * u0;
        let f = |t: f64| (qa * t + qb) * t + qc;
        // Slack for the interval ends: roots on a shared cell boundary are
        // found by one of the two cells.
        let eps = 1e-9 * (1.0 + t1.abs());
        let inside = |t: f64| t >= t0 - eps && t <= t1 + eps && t >= 0.0;
        let mut best: Option<f64> = None;
        let mut take = |t: f64| {
            if t.is_finite() && inside(t) && best.is_none_or(|b| t < b) {
                best = Some(t.max(0.0));
            }
        };
        let scale = qa.abs() * (t0.abs() + t1.abs() + 1.0);
        if qa == 0.0 || scale < 1e-12 * qb.abs() {
            if qb != 0.0 {
                take(-qc / qb);
            } else if qc == 0.0 {
                take(t0);
            }
        } else {
            let disc = qb * qb - 4.0 * qa * qc;
            if disc >= 0.0 {
                // Stable form: no cancellation between qb and the root.
                let q = -0.5 * (qb + qb.signum() * disc.sqrt());
                if q != 0.0 {
                    take(qc / q);
                }
                take(q / qa);
            }
        }
        // A ray starting exactly on the surface hits at its origin.
        if best.is_none() && f(t0) == 0.0 {
            best = Some(t0.max(0.0));
        }
        // One Newton step polishes the root in the cell's own polynomial.
        best.map(|t| {
            let df = 2.0 * qa * t + qb;
            if df != 0.0 {
                let r = t - f(t) / df;
                if inside(r) { r.max(0.0) } else { t }
            } else {
                t
            }
        })
    }

    /// The surface point at world `(x, z)` (inside the field), with UVs over
    /// the whole field and the exact tangent frame of the bilinear surface.
    pub(crate) fn point_at(&self, x: f32, z: f32) -> SurfacePoint {
        let e = self.extent();
        let origin = self.origin();
        let g = self.gradient(x, z);
        SurfacePoint {
            position: Vec3::new(x, self.height(x, z), z),
            normal: self.normal(x, z),
            // Clamped: on a field narrower than f32 resolves at its
            // coordinates, `x` and `z` round by a good part of the extent.
            uv: Vec2::new((x - origin.x) / e.x, (z - origin.y) / e.y).clamp(Vec2::ZERO, Vec2::ONE),
            dpdu: Vec3::new(e.x, e.x * g.x, 0.0),
            dpdv: Vec3::new(0.0, e.y * g.y, e.y),
            triangle: None,
            barycentric: Vec3::ZERO,
        }
    }
}

/// Slab clipping of `o + t·d` against the box `[min, max]`, `t ≥ 0`.
fn clip_box(o: DVec3, d: DVec3, min: DVec3, max: DVec3) -> Option<(f64, f64)> {
    let mut t0 = 0.0f64;
    let mut t1 = f64::INFINITY;
    for k in 0..3 {
        let (o, d, lo, hi) = (o[k], d[k], min[k], max[k]);
        if d == 0.0 {
            if o < lo || o > hi {
                return None;
            }
            continue;
        }
        let (a, b) = ((lo - o) / d, (hi - o) / d);
        let (a, b) = if a < b { (a, b) } else { (b, a) };
        t0 = t0.max(a);
        t1 = t1.min(b);
        if t0 > t1 {
            return None;
        }
    }
    (t1.is_finite()).then_some((t0, t1))
}

impl SurfaceRaycaster for HeightField {
    /// The first crossing of the bilinear surface (from above or below: both
    /// sides hit; `front_face` is true where the ray crosses the exact surface
    /// downwards, i.e. from above). UV `(0, 0)` is sample
    /// `(0, 0)`, u runs along +x and v along +z to `(1, 1)` at the far
    /// corner, so the map reads unmirrored seen from above. The normal is
    /// [`Terrain::normal`] at the hit — a smooth shading normal (central
    /// differences of the samples), up to a few degrees off the bilinear
    /// patch's own perpendicular, so check a field with
    /// [`check_raycaster`](crate::testing::check_raycaster) using
    /// `CheckOptions { shading_normals: true, .. }`; `dpdu`/`dpdv` are the
    /// exact surface derivatives. A ray that only meets the clamped continuation outside
    /// the field misses.
    #[expect(
        clippy::cast_possible_truncation,
        reason = "f64 → f32 rounds; a position or distance beyond f32 becomes ±inf and is refused by the finiteness check below"
    )]
    fn cast(&self, ray: &Ray) -> Option<SurfaceHit> {
        let (t, i, j, s, u) = self.cast_distance(ray)?;
        let sp = f64::from(self.spacing());
        let x = (f64::from(self.origin().x) + (f64::from(i) + s) * sp) as f32;
        let z = (f64::from(self.origin().y) + (f64::from(j) + u) * sp) as f32;
        let distance = t as f32;
        if !x.is_finite() || !z.is_finite() || !distance.is_finite() {
            return None;
        }
        // The point on the surface (the ray passes through it up to
        // rounding), placed from the cell so it never rounds off the field.
        let point = self.point_at(x, z);
        if !point.position.is_finite() {
            return None;
        }
        let mut hit = SurfaceHit::from_point(point, ray, distance);
        // Facing follows the exact surface, not the smoothed normal (as a
        // mesh's facing follows its winding): from above is the front.
        hit.front_face = ray.direction().dot(point.dpdv.cross(point.dpdu)) < 0.0;
        Some(hit)
    }

    /// The point at `uv` (see [`cast`](Self::cast) for the UV layout);
    /// `None` outside `[0, 1]²` or for NaN.
    fn locate(&self, uv: Vec2) -> Option<SurfacePoint> {
        if !(0.0..=1.0).contains(&uv.x) || !(0.0..=1.0).contains(&uv.y) {
            return None;
        }
        let p = self.origin() + uv * self.extent();
        let mut point = self.point_at(p.x, p.y);
        point.uv = uv;
        Some(point)
    }

    /// The nearest point of the bilinear surface (every cell that could be
    /// nearer is solved: its edges exactly as segments, its interior by
    /// Newton descent in f64). `front_face`: `point` is above the exact
    /// surface. Only the field itself counts, not the clamped continuation
    /// past its edges.
    fn project(&self, point: Vec3, max_distance: f32) -> Option<SurfaceHit> {
        self.project_point(point, max_distance)
    }
}
