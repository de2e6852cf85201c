//! Bezier paths edited knot by knot, with per-knot tangent modes (the
//! editing model of vector drawing tools and game-engine spline editors).

use glam::DVec3;

use super::bezier::CubicBezier;
use super::curve::{Closure, Spline};
use super::error::SplineError;
use super::point::SplinePoint;

/// How a [`BezierKnot`]'s two handles relate.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TangentMode {
    /// Both handles as given: a corner is allowed. **C0**.
    Broken,
    /// The out handle as given; the in handle keeps its own length but points
    /// exactly opposite. **G1** (where both handles are non-zero).
    Aligned,
    /// The in handle is the negated out handle. **C1**.
    Mirrored,
    /// Both handles computed from the neighbouring knots: along
    /// `next − previous`, each one third of its own chord long; the ends of
    /// an open path point one third of the way to their neighbour. **G1**
    /// (C1 where the two neighbouring chords are equally long); the given
    /// handles are ignored.
    Auto,
}

/// One knot of a Bezier path. Handles are offsets from `position` (same
/// units); the out handle is the segment's first control point minus the
/// knot, the in handle the previous segment's second control point minus the
/// knot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BezierKnot<P> {
    /// Where the curve passes.
    pub position: P,
    /// Offset of the incoming control point.
    pub in_handle: P,
    /// Offset of the outgoing control point.
    pub out_handle: P,
    /// How the handles relate (and so the continuity at this knot).
    pub mode: TangentMode,
}

impl<P: SplinePoint> BezierKnot<P> {
    /// A knot whose handles are computed ([`TangentMode::Auto`]).
    pub fn auto(position: P) -> Self {
        let zero = P::from_dvec3(DVec3::ZERO);
        Self {
            position,
            in_handle: zero,
            out_handle: zero,
            mode: TangentMode::Auto,
        }
    }

    /// A smooth knot with mirrored handles (`in = −out`).
    pub fn mirrored(position: P, out_handle: P) -> Self {
        Self {
            position,
            in_handle: out_handle * -1.0,
            out_handle,
            mode: TangentMode::Mirrored,
        }
    }
}

impl<P: SplinePoint> Spline<P> {
    /// A Bezier path through `knots` (segment `i` from knot `i` to `i + 1`,
    /// plus one from the last back to the first when closed). The continuity
    /// at each knot is its [`TangentMode`]'s; an open path's end knots only
    /// use their out / in handle. Needs 2 knots; coincident knots and zero
    /// handles are allowed.
    pub fn bezier_path(knots: &[BezierKnot<P>], closure: Closure) -> Result<Self, SplineError> {
        let finite = knots.iter().all(|k| {
            k.position.is_finite_point()
                && k.in_handle.is_finite_point()
                && k.out_handle.is_finite_point()
        });
        if !finite {
            return Err(SplineError::NonFinite);
        }
        let n = knots.len();
        if n < 2 {
            return Err(SplineError::TooFewPoints);
        }
        let closed = closure == Closure::Closed;
        let pos: Vec<DVec3> = knots.iter().map(|k| k.position.to_dvec3()).collect();
        let handles: Vec<(DVec3, DVec3)> = (0..n)
            .map(|i| {
                let k = &knots[i];
                let (inh, outh) = (k.in_handle.to_dvec3(), k.out_handle.to_dvec3());
                match k.mode {
                    TangentMode::Broken => (inh, outh),
                    TangentMode::Mirrored => (-outh, outh),
                    TangentMode::Aligned => match outh.try_normalize() {
                        Some(dir) => (-dir * inh.length(), outh),
                        None => (inh, outh),
                    },
                    TangentMode::Auto => {
                        let prev = if i > 0 {
                            Some(pos[i - 1])
                        } else if closed {
                            Some(pos[n - 1])
                        } else {
                            None
                        };
                        let next = if i + 1 < n {
                            Some(pos[i + 1])
                        } else if closed {
                            Some(pos[0])
                        } else {
                            None
                        };
                        auto_handles(prev, pos[i], next)
                    }
                }
            })
            .collect();
        let count = if closed { n } else { n - 1 };
        let segments = (0..count)
            .map(|i| {
                let j = (i + 1) % n;
                CubicBezier::new(
                    knots[i].position,
                    P::from_dvec3(pos[i] + handles[i].1),
                    P::from_dvec3(pos[j] + handles[j].0),
                    knots[j].position,
                )
            })
            .collect();
        Self::build(segments, closed)
    }
}

/// (in, out) handles of an auto-smooth knot.
fn auto_handles(prev: Option<DVec3>, here: DVec3, next: Option<DVec3>) -> (DVec3, DVec3) {
    match (prev, next) {
        (Some(a), Some(b)) => {
            let (la, lb) = ((here - a).length(), (b - here).length());
            match (b - a).try_normalize() {
                Some(dir) => (-dir * (la / 3.0), dir * (lb / 3.0)),
                // Back where it came from: head along the outgoing chord.
                None => match (b - here).try_normalize() {
                    Some(dir) => (-dir * (la / 3.0), dir * (lb / 3.0)),
                    None => (DVec3::ZERO, DVec3::ZERO),
                },
            }
        }
        (None, Some(b)) => (DVec3::ZERO, (b - here) / 3.0),
        (Some(a), None) => ((a - here) / 3.0, DVec3::ZERO),
        (None, None) => (DVec3::ZERO, DVec3::ZERO),
    }
}
