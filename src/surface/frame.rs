//! A tangent frame derived from `locate` by finite differences, for surface
//! points whose `dpdu` / `dpdv` are missing (zero or non-finite).

use glam::{Vec2, Vec3};

use super::SurfacePoint;

/// UV steps tried, largest first: large enough that f32 positions resolve the
/// difference, small enough to stay inside one triangle of a fine mesh.
const STEPS: [f32; 3] = [1e-3, 1e-4, 1e-2];

/// Whether `p`'s `dpdu` / `dpdv` span a plane (finite, non-parallel): what
/// extrapolating on its tangent plane needs.
pub(crate) fn has_frame(p: &SurfacePoint) -> bool {
    let n = p.dpdv.cross(p.dpdu);
    p.dpdu.is_finite() && p.dpdv.is_finite() && n.is_finite() && n != Vec3::ZERO
}

/// `point` with `dpdu` / `dpdv` replaced by finite differences of `locate`
/// around `point.uv` (one-sided where the surface ends, e.g. at its UV
/// border); `None` when `locate` does not answer around `point.uv` at any
/// step.
pub(crate) fn derive_frame(
    point: &SurfacePoint,
    locate: impl Fn(Vec2) -> Option<SurfacePoint>,
) -> Option<SurfacePoint> {
    let uv = point.uv;
    if !uv.is_finite() {
        return None;
    }
    let at = |d: Vec2| locate(uv + d).map(|p| p.position);
    for h in STEPS {
        let diff = |axis: Vec2| -> Option<Vec3> {
            let (plus, minus) = (at(axis * h), at(-axis * h));
            match (plus, minus) {
                (Some(a), Some(b)) => Some((a - b) / (2.0 * h)),
                (Some(a), None) => Some((a - locate(uv)?.position) / h),
                (None, Some(b)) => Some((locate(uv)?.position - b) / h),
                (None, None) => None,
            }
        };
        let (Some(dpdu), Some(dpdv)) = (diff(Vec2::X), diff(Vec2::Y)) else {
            continue;
        };
        let derived = SurfacePoint {
            dpdu,
            dpdv,
            ..*point
        };
        if has_frame(&derived) {
            return Some(derived);
        }
    }
    None
}
