//! Per-triangle precomputation and our own Möller–Trumbore intersection.
//!
//! obvhs 0.4's `Triangle::compute_barycentric` divides by the normalised
//! normal and so is wrong whenever `|e1 × e2| != 1`; barycentrics here come
//! straight out of Möller–Trumbore, which needs no normal at all.

use glam::{Vec2, Vec3, Vec3A, Vec4};

/// Upper bound of the watertightness slack on barycentrics (dimensionless).
const MAX_SLACK: f32 = 1e-3;

/// One triangle as a cast needs it, in one 64-byte cache line: a vertex and
/// two edges for the intersection test (mesh space), plus its UVs and
/// original index, so reporting a hit touches no other memory. The `w`
/// lanes of the three geometry vectors carry `uv0.x`, `uv0.y` and `uv1.x`
/// (Möller–Trumbore only reads `xyz`); the index rides in `rest.w` as `f32`
/// bits, a lane no arithmetic touches (small indices are subnormal floats,
/// which some CPUs compute on slowly).
#[derive(Clone, Copy, Debug)]
#[repr(C, align(64))]
pub(crate) struct RtTri {
    v0: Vec4,
    e1: Vec4,
    e2: Vec4,
    /// `(uv1.y, uv2.x, uv2.y, index bits)`.
    rest: Vec4,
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
    /// Corners `p` (mesh space) with their UVs `uv`; `id` is the triangle's
    /// index in the mesh.
    pub(crate) fn new(p: [Vec3; 3], uv: [Vec2; 3], id: u32) -> Self {
        let [a, b, c] = p;
        Self {
            v0: a.extend(uv[0].x),
            e1: (b - a).extend(uv[0].y),
            e2: (c - a).extend(uv[1].x),
            rest: Vec4::new(uv[1].y, uv[2].x, uv[2].y, f32::from_bits(id)),
        }
    }

    /// The triangle's index in the mesh.
    #[inline]
    pub(crate) fn id(&self) -> u32 {
        self.rest.w.to_bits()
    }

    /// Mesh-space corners as stored (`v0`, `v0 + e1`, `v0 + e2`).
    #[inline]
    pub(crate) fn corners(&self) -> [Vec3; 3] {
        let a = self.v0.truncate();
        [a, a + self.e1.truncate(), a + self.e2.truncate()]
    }

    /// The corners' UVs.
    #[inline]
    pub(crate) fn uvs(&self) -> [Vec2; 3] {
        [
            Vec2::new(self.v0.w, self.e1.w),
            Vec2::new(self.e2.w, self.rest.x),
            Vec2::new(self.rest.y, self.rest.z),
        ]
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
        let (v0, e1, e2) = (
            Vec3A::from_vec4(self.v0),
            Vec3A::from_vec4(self.e1),
            Vec3A::from_vec4(self.e2),
        );
        let pvec = dir.cross(e2);
        let det = e1.dot(pvec);
        // det = -dir · (e1 × e2): positive when the ray meets the front face.
        let front = det > 0.0;
        if det == 0.0 || (!two_sided && !front) {
            return None;
        }
        let inv_det = 1.0 / det;
        let tvec = origin - v0;
        let u = tvec.dot(pvec) * inv_det;
        // Negated comparisons also reject NaN.
        if !(-MAX_SLACK..=1.0 + MAX_SLACK).contains(&u) {
            return None;
        }
        let qvec = tvec.cross(e1);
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
        let t = e2.dot(qvec) * inv_det;
        if !(t >= 0.0 && t < t_max) {
            return None;
        }
        Some(TriHit { t, u, v, front })
    }
}
