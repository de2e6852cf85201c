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

#[cfg(test)]
mod tests {
    use glam::{Vec2, Vec3};

    use super::{derive_frame, has_frame};
    use crate::surface::{QuadSurface, SurfacePoint, SurfaceRaycaster};

    fn quad() -> QuadSurface {
        QuadSurface::new(
            Vec3::ZERO,
            Vec3::new(4.0, 0.0, 0.0),
            Vec3::new(0.0, -2.0, 0.5),
        )
        .expect("quad")
    }

    fn without_frame(p: SurfacePoint, fill: Vec3) -> SurfacePoint {
        SurfacePoint {
            dpdu: fill,
            dpdv: fill,
            ..p
        }
    }

    #[test]
    fn missing_or_non_finite_frames_are_rebuilt_from_locate() {
        let q = quad();
        for uv in [
            Vec2::new(0.3, 0.6),
            Vec2::new(1.0, 0.5),
            Vec2::new(0.0, 1.0),
        ] {
            let p = q.locate(uv).expect("on the quad");
            assert!(has_frame(&p));
            for fill in [Vec3::ZERO, Vec3::NAN, Vec3::INFINITY] {
                let broken = without_frame(p, fill);
                assert!(!has_frame(&broken));
                // At the border only one side locates: one-sided differences.
                let fixed = derive_frame(&broken, |uv| q.locate(uv)).expect("derived");
                assert!((fixed.dpdu - p.dpdu).length() < 1e-3, "{uv:?}: {fixed:?}");
                assert!((fixed.dpdv - p.dpdv).length() < 1e-3, "{uv:?}: {fixed:?}");
                assert_eq!(fixed.position, p.position);
            }
        }
    }

    #[test]
    fn without_locate_there_is_no_frame() {
        let p = quad().locate(Vec2::splat(0.5)).expect("on the quad");
        let broken = without_frame(p, Vec3::ZERO);
        assert_eq!(derive_frame(&broken, |_| None), None);
        let nan_uv = SurfacePoint {
            uv: Vec2::NAN,
            ..broken
        };
        assert_eq!(derive_frame(&nan_uv, |uv| quad().locate(uv)), None);
    }
}
