//! Per-triangle precomputation and our own Möller–Trumbore intersection.
//!
//! obvhs 0.4's `Triangle::compute_barycentric` divides by the normalised
//! normal and so is wrong whenever `|e1 × e2| != 1`; barycentrics here come
//! straight out of Möller–Trumbore, which needs no normal at all.

use glam::{Vec3, Vec3A};

/// Upper bound of the watertightness slack on barycentrics (dimensionless).
const MAX_SLACK: f32 = 1e-3;

/// A triangle as the intersection test wants it: one vertex and two edges,
/// mesh space.
#[derive(Clone, Copy, Debug)]
pub(crate) struct RtTri {
    pub(crate) v0: Vec3A,
    pub(crate) e1: Vec3A,
    pub(crate) e2: Vec3A,
}

/// A ray–triangle hit in mesh space.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct TriHit {
    /// Ray parameter along the (unit, mesh-space) direction.
    pub(crate) t: f32,
    /// Barycentric weight of vertex 1.
    pub(crate) u: f32,
    /// Barycentric weight of vertex 2.
    pub(crate) v: f32,
    /// The ray arrived from the counter-clockwise (front) side.
    pub(crate) front: bool,
}

impl RtTri {
    pub(crate) fn new(a: Vec3, b: Vec3, c: Vec3) -> RtTri {
        RtTri {
            v0: a.into(),
            e1: (b - a).into(),
            e2: (c - a).into(),
        }
    }

    /// Möller–Trumbore. Hits need `0 <= t < t_max` and barycentrics inside the
    /// closed triangle (grown by the rounding error bound, so meshes are watertight). `two_sided == false` rejects back faces.
    #[inline(always)]
    pub(crate) fn intersect(
        &self,
        origin: Vec3A,
        dir: Vec3A,
        t_max: f32,
        two_sided: bool,
    ) -> Option<TriHit> {
        let pvec = dir.cross(self.e2);
        let det = self.e1.dot(pvec);
        // det = -dir · (e1 × e2): positive when the ray meets the front face.
        let front = det > 0.0;
        if det == 0.0 || (!two_sided && !front) {
            return None;
        }
        let inv_det = 1.0 / det;
        let tvec = origin - self.v0;
        let u = tvec.dot(pvec) * inv_det;
        // Negated comparisons also reject NaN.
        if !(-MAX_SLACK..=1.0 + MAX_SLACK).contains(&u) {
            return None;
        }
        let qvec = tvec.cross(self.e1);
        let v = dir.dot(qvec) * inv_det;
        if !(u >= 0.0 && v >= 0.0 && u + v <= 1.0) {
            // Near miss: allow the barycentrics' rounding error bound
            // (|tvec|·|pvec| / |det|, likewise for v), so a ray through an
            // edge shared by two triangles cannot slip through the crack plain
            // Möller–Trumbore leaves there. Cheap L1 norms overestimate a
            // little, which only widens the (tiny) overlap.
            let l1 = |a: Vec3A| a.abs().element_sum();
            let slack =
                (f32::EPSILON * l1(tvec) * (l1(pvec) + l1(qvec)) * inv_det.abs()).min(MAX_SLACK);
            if !(u >= -slack && v >= -slack && u + v <= 1.0 + slack) {
                return None;
            }
        }
        let t = self.e2.dot(qvec) * inv_det;
        if !(t >= 0.0 && t < t_max) {
            return None;
        }
        Some(TriHit { t, u, v, front })
    }
}

/// Degenerate triangles (repeated or collinear vertices, or non-finite) never
/// hit. "Collinear" means the sine of the angle between the two edges from
/// `a` is below 1e-6: below that, f32 cannot tell the triangle from a line.
pub(crate) fn is_degenerate(a: Vec3, b: Vec3, c: Vec3) -> bool {
    let e1 = b - a;
    let e2 = c - a;
    let cross = e1.cross(e2).length();
    let scale = e1.length() * e2.length();
    !(cross > 1e-6 * scale) || !cross.is_finite() || !scale.is_finite()
}
