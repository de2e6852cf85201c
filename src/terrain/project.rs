//! The point of a [`HeightField`]'s bilinear surface nearest to a 3D point.
//!
//! Cells are visited in rings around the one under the point, each first
//! bounded by the distance to its box (footprint × corner height range); a
//! ring whose footprint is already farther than the best answer ends the
//! search. Inside a cell the four edges are straight segments (the height is
//! linear along each), so the boundary's nearest point is exact; an interior
//! minimum is found by descent (Newton steps on the exact derivatives of
//! `|P(s, t) − q|²` where convex, steepest descent elsewhere; f64) from the
//! best edge point, the point's own position and the cell's centre.

use glam::{DVec2, DVec3, Vec3};

use super::HeightField;
use crate::surface::SurfaceHit;

impl HeightField {
    /// The world `(x, z)` of the surface point nearest to `q`, when one lies
    /// within `limit` world units; also its distance.
    pub(crate) fn nearest_point(&self, q: Vec3, limit: f32) -> Option<(f64, f64, f64)> {
        let sp = f64::from(self.spacing());
        let origin = self.origin().as_dvec2();
        let q = q.as_dvec3();
        // Grid coordinates: x and z in cells from sample (0, 0).
        let g = DVec2::new((q.x - origin.x) / sp, (q.z - origin.y) / sp);
        let (cols, rows) = (i64::from(self.columns()) - 1, i64::from(self.rows()) - 1);
        // Finite (`q`, the origin and the spacing are): float → i64 saturates
        // and the clamp puts the cell in the field.
        #[expect(clippy::cast_possible_truncation, reason = "see above")]
        let (ci, cj) = (
            (g.x.floor() as i64).clamp(0, cols - 1),
            (g.y.floor() as i64).clamp(0, rows - 1),
        );
        let mut best: Option<(f64, f64, f64)> = None;
        let mut best_d2 = f64::from(limit) * f64::from(limit);
        let max_ring = cols.max(rows);
        for ring in 0..=max_ring {
            // Every cell of this ring is at least (ring − 1) cells away from
            // the point's nearest cell, and so (projection onto the field
            // does not bring points closer) from the point itself.
            let reach = (ring - 1).max(0) as f64 * sp;
            if reach * reach > best_d2 {
                break;
            }
            let (i0, i1, j0, j1) = (ci - ring, ci + ring, cj - ring, cj + ring);
            let mut visit = |i: i64, j: i64| {
                if i >= cols || j >= rows {
                    return;
                }
                let (Ok(i), Ok(j)) = (u32::try_from(i), u32::try_from(j)) else {
                    return;
                };
                let [h00, h10, h01, h11] = self.corners(i, j).map(f64::from);
                let lo = h00.min(h10).min(h01).min(h11);
                let hi = h00.max(h10).max(h01).max(h11);
                let dx = (f64::from(i) - g.x).max(g.x - f64::from(i + 1)).max(0.0) * sp;
                let dz = (f64::from(j) - g.y).max(g.y - f64::from(j + 1)).max(0.0) * sp;
                let dy = (lo - q.y).max(q.y - hi).max(0.0);
                if dx * dx + dy * dy + dz * dz > best_d2 {
                    return;
                }
                let cell = Cell {
                    sp,
                    h: [h00, h10, h01, h11],
                    q: DVec3::new((g.x - f64::from(i)) * sp, q.y, (g.y - f64::from(j)) * sp),
                };
                let (s, t, d2) = cell.nearest();
                if d2 < best_d2 || (best.is_none() && d2 <= best_d2) {
                    best_d2 = d2;
                    let x = origin.x + (f64::from(i) + s) * sp;
                    let z = origin.y + (f64::from(j) + t) * sp;
                    best = Some((x, z, d2.sqrt()));
                }
            };
            if ring == 0 {
                visit(ci, cj);
                continue;
            }
            for i in i0..=i1 {
                visit(i, j0);
                visit(i, j1);
            }
            for j in j0 + 1..j1 {
                visit(i0, j);
                visit(i1, j);
            }
        }
        best
    }

    /// [`SurfaceRaycaster::project`](crate::SurfaceRaycaster::project) for
    /// the field.
    pub(crate) fn project_point(&self, point: Vec3, max_distance: f32) -> Option<SurfaceHit> {
        if !point.is_finite() || !(max_distance >= 0.0) {
            return None;
        }
        let (x, z, _) = self.nearest_point(point, max_distance)?;
        // Rounding to f32 must not leave the field.
        #[expect(
            clippy::cast_possible_truncation,
            reason = "a point of the field, whose corners are finite in f32; clamped into it right after"
        )]
        let (x, z) = (x as f32, z as f32);
        let (lo, hi) = (self.origin(), self.origin() + self.extent());
        let (x, z) = (x.clamp(lo.x, hi.x), z.clamp(lo.y, hi.y));
        let p = self.point_at(x, z);
        let mut hit = SurfaceHit::projected(p, point);
        // The side follows the exact surface, as for casts.
        hit.front_face = (point - p.position).dot(p.dpdv.cross(p.dpdu)) >= 0.0;
        hit.answers_within(max_distance).then_some(hit)
    }
}

/// One cell in local coordinates: `P(s, t) = (s·sp, h(s, t), t·sp)` with
/// `h` bilinear in the corner heights `[h00, h10, h01, h11]`, and the query
/// point `q` relative to the cell's corner (x, z) and in world y.
struct Cell {
    sp: f64,
    h: [f64; 4],
    q: DVec3,
}

impl Cell {
    fn point(&self, s: f64, t: f64) -> DVec3 {
        let [h00, h10, h01, h11] = self.h;
        let h = h00 + (h10 - h00) * s + (h01 - h00) * t + (h00 - h10 - h01 + h11) * s * t;
        DVec3::new(s * self.sp, h, t * self.sp)
    }

    fn d2(&self, s: f64, t: f64) -> f64 {
        self.point(s, t).distance_squared(self.q)
    }

    /// `(s, t, squared distance)` of the cell's point nearest to `q`.
    fn nearest(&self) -> (f64, f64, f64) {
        let mut best = (0.0, 0.0, self.d2(0.0, 0.0));
        let consider = |best: &mut (f64, f64, f64), s: f64, t: f64| {
            let d = self.d2(s, t);
            if d < best.2 {
                *best = (s, t, d);
            }
        };
        // The edges: straight segments.
        for (s0, t0, s1, t1) in [
            (0.0, 0.0, 1.0, 0.0),
            (0.0, 1.0, 1.0, 1.0),
            (0.0, 0.0, 0.0, 1.0),
            (1.0, 0.0, 1.0, 1.0),
        ] {
            let (a, b) = (self.point(s0, t0), self.point(s1, t1));
            let d = b - a;
            let f = ((self.q - a).dot(d) / d.length_squared()).clamp(0.0, 1.0);
            let f = if f.is_finite() { f } else { 0.0 };
            consider(&mut best, s0 + (s1 - s0) * f, t0 + (t1 - t0) * f);
        }
        // Interior minima, by descent from the best edge point, the
        // point's own position over the cell, and the cell's centre.
        let own = (
            (self.q.x / self.sp).clamp(0.0, 1.0),
            (self.q.z / self.sp).clamp(0.0, 1.0),
        );
        let edge = (best.0, best.1);
        for (s, t) in [edge, own, (0.5, 0.5)] {
            let (s, t) = self.descend(s, t);
            consider(&mut best, s, t);
        }
        best
    }

    /// Descent on `|P(s, t) − q|²` from `(s, t)` inside the cell: Newton
    /// steps on the exact derivatives where the Hessian is positive
    /// definite, steepest descent elsewhere, each halved until the distance
    /// falls, and clamped to the cell (a coordinate pushed against a side
    /// stays there while the other moves). Never ends above its start.
    fn descend(&self, mut s: f64, mut t: f64) -> (f64, f64) {
        let [h00, h10, h01, h11] = self.h;
        let (a, b, c) = (h10 - h00, h01 - h00, h00 - h10 - h01 + h11);
        let sp2 = self.sp * self.sp;
        let mut f = self.d2(s, t);
        for _ in 0..48 {
            let r = self.point(s, t) - self.q;
            let (hs, ht) = (a + c * t, b + c * s);
            let (gs, gt) = (r.x * self.sp + r.y * hs, r.z * self.sp + r.y * ht);
            let held = |x: f64, g: f64| (x <= 0.0 && g > 0.0) || (x >= 1.0 && g < 0.0);
            let (hold_s, hold_t) = (held(s, gs), held(t, gt));
            let (fss, ftt, fst) = (sp2 + hs * hs, sp2 + ht * ht, hs * ht + r.y * c);
            let det = fss * ftt - fst * fst;
            let (mut ds, mut dt) = match (hold_s, hold_t) {
                (true, true) => break,
                (true, false) => (0.0, -gt / ftt),
                (false, true) => (-gs / fss, 0.0),
                (false, false) if det > 0.0 && fss > 0.0 => {
                    (-(ftt * gs - fst * gt) / det, -(fss * gt - fst * gs) / det)
                }
                (false, false) => (-gs / fss, -gt / ftt),
            };
            if !ds.is_finite() || !dt.is_finite() {
                break;
            }
            let mut moved = false;
            for _ in 0..30 {
                let (ns, nt) = ((s + ds).clamp(0.0, 1.0), (t + dt).clamp(0.0, 1.0));
                let nf = self.d2(ns, nt);
                if nf < f {
                    (s, t, f, moved) = (ns, nt, nf, true);
                    break;
                }
                ds *= 0.5;
                dt *= 0.5;
            }
            if !moved || (ds.abs() < 1e-13 && dt.abs() < 1e-13) {
                break;
            }
        }
        (s, t)
    }
}
