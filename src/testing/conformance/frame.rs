//! The surface's true local frame at a sample, from finite differences of
//! `locate`, and the checks of a reported frame and normal against it.

use glam::{Vec2, Vec3};

use super::{Kit, Property};
use crate::surface::SurfacePoint;

/// Finite-difference steps, as fractions of the UV region.
const FD_STEPS: [f32; 2] = [1e-3, 1e-4];

/// The surface's true local frame at a sample, from finite differences.
#[derive(Clone, Copy)]
pub(super) struct Frame {
    /// Candidates for ∂p/∂u and ∂p/∂v (central, forward, backward at each step).
    pub(super) du: [Option<Vec3>; 6],
    pub(super) dv: [Option<Vec3>; 6],
    /// Mean of |∂p/∂u| and |∂p/∂v|, world units per UV unit.
    pub(super) size: f32,
}

impl Frame {
    /// The first candidate that exists (central before one-sided, larger
    /// step first).
    pub(super) fn first(c: &[Option<Vec3>; 6]) -> Option<Vec3> {
        c.iter().flatten().next().copied()
    }
}

impl Kit<'_> {
    /// The finite-difference frame of `locate` at `uv`; `None` when `locate`
    /// answers nowhere around it (a failure if `expected`).
    pub(super) fn frame(&mut self, uv: Vec2, p: &SurfacePoint, expected: bool) -> Option<Frame> {
        let span = self.o.uv_max - self.o.uv_min;
        let mut du = [None; 6];
        let mut dv = [None; 6];
        for (k, step) in FD_STEPS.iter().enumerate() {
            for (axis, out) in [(Vec2::X, &mut du), (Vec2::Y, &mut dv)] {
                let h = step * (axis * span).max_element();
                let plus = self.locate(uv + axis * h).map(|q| q.position);
                let minus = self.locate(uv - axis * h).map(|q| q.position);
                let base = p.position;
                out[3 * k] = plus.zip(minus).map(|(a, b)| (a - b) / (2.0 * h));
                out[3 * k + 1] = plus.map(|a| (a - base) / h);
                out[3 * k + 2] = minus.map(|b| (base - b) / h);
            }
        }
        let (Some(a), Some(b)) = (Frame::first(&du), Frame::first(&dv)) else {
            if !expected {
                return None;
            }
            self.report.fail(Property::LocateMissing, || {
                format!("locate answers at {uv:?} but not around it: no finite differences")
            });
            return None;
        };
        let size = 0.5 * (a.length() + b.length());
        if !(size > 0.0 && size.is_finite()) {
            self.report.fail(Property::NonFinite, || {
                format!("finite differences of locate around {uv:?} are {a:?}, {b:?}")
            });
            return None;
        }
        Some(Frame { du, dv, size })
    }

    /// `dpdu` / `dpdv` against the finite differences, then the normal: unit,
    /// perpendicular to the surface, on the documented side.
    pub(super) fn check_frame(&mut self, what: &str, p: &SurfacePoint, frame: &Frame) {
        let tol = self.o.derivative_tolerance;
        let du_ok = matches_any(p.dpdu, &frame.du, tol);
        let dv_ok = matches_any(p.dpdv, &frame.dv, tol);
        if !du_ok {
            let fd = Frame::first(&frame.du).unwrap_or(Vec3::ZERO);
            self.report.fail(Property::Dpdu, || {
                format!(
                    "{what}: dpdu {:?}, finite differences of locate give {fd:?}",
                    p.dpdu
                )
            });
        }
        if !dv_ok {
            let fd = Frame::first(&frame.dv).unwrap_or(Vec3::ZERO);
            self.report.fail(Property::Dpdv, || {
                format!(
                    "{what}: dpdv {:?}, finite differences of locate give {fd:?}",
                    p.dpdv
                )
            });
        }
        let len = p.normal.length();
        if !((len - 1.0).abs() <= 1e-3) {
            self.report.fail(Property::NormalUnit, || {
                format!("{what}: normal {:?} has length {len}", p.normal)
            });
        }
        // Judge the normal against the reported frame where it is right,
        // the finite differences otherwise.
        let u = if du_ok {
            p.dpdu
        } else {
            Frame::first(&frame.du).unwrap_or(Vec3::ZERO)
        };
        let v = if dv_ok {
            p.dpdv
        } else {
            Frame::first(&frame.dv).unwrap_or(Vec3::ZERO)
        };
        let n = p.normal.normalize_or_zero();
        if !self.o.shading_normals {
            let off = n
                .dot(u.normalize_or_zero())
                .abs()
                .max(n.dot(v.normalize_or_zero()).abs());
            if !(off <= 0.02) {
                self.report.fail(Property::NormalPerpendicular, || {
                    format!(
                        "{what}: normal {:?} is {:.1}° off the surface's perpendicular",
                        p.normal,
                        off.asin().to_degrees()
                    )
                });
            }
        }
        if self.o.unmirrored && !(n.dot(v.cross(u)) > 0.0) {
            self.report.fail(Property::Orientation, || {
                format!(
                    "{what}: normal {:?} points against dpdv × dpdu = {:?}",
                    p.normal,
                    v.cross(u)
                )
            });
        }
    }
}

/// The unit normal test rays approach along: the reported one when usable,
/// else the finite-difference one (oriented like the reported one, if any).
pub(super) fn facing_normal(p: &SurfacePoint, frame: &Frame) -> Option<Vec3> {
    let n = p.normal.normalize_or_zero();
    if n != Vec3::ZERO && n.is_finite() {
        return Some(n);
    }
    let (u, v) = (Frame::first(&frame.du)?, Frame::first(&frame.dv)?);
    let n = v.cross(u).normalize_or_zero();
    (n != Vec3::ZERO).then_some(n)
}

/// Whether `v` matches any finite-difference candidate within relative `tol`.
fn matches_any(v: Vec3, candidates: &[Option<Vec3>; 6], tol: f32) -> bool {
    v.is_finite()
        && candidates.iter().flatten().any(|c| {
            let scale = c.length().max(v.length());
            (v - *c).length() <= tol * scale && scale > 0.0
        })
}
