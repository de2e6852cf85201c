//! The point of a spline nearest to a query point: the global minimum of the
//! distance, by per-segment bounding-box culling, depth-first
//! subdivision of the segments that may still hold a nearer point (branch
//! and bound on control-point boxes), and Newton polishing on flat pieces.

use glam::DVec3;

use super::bezier::CubicBezier;
use super::curve::{Loc, Spline};
use super::point::SplinePoint;

/// Pieces are subdivided until their control polygon is within this
/// fraction of the segment's size from their chord; the curve then stays
/// that close to the chord, so no minimum can hide in a piece.
const FLAT_REL: f64 = 1e-6;
/// Pieces narrower than this (in segment parameter) stop subdividing.
const MIN_WIDTH: f64 = 1.0 / (1u64 << 40) as f64;
/// Explicit stack for the depth-first subdivision: depth ≤ 40 keeps at
/// most 41 entries.
const STACK: usize = 48;

/// The answer of [`Spline::nearest`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Nearest<P> {
    /// Global parameter of the nearest point.
    pub t: f32,
    /// Arc length from the start to the nearest point.
    pub distance_along: f32,
    /// The nearest point on the curve.
    pub point: P,
    /// Distance from the query point to `point` (the distance to the curve),
    /// in the points' units; saturates at `f32::MAX`.
    pub distance: f32,
}

/// Squared distance from `q` to the box `[lo, hi]` (0 inside).
fn box_distance2(lo: DVec3, hi: DVec3, q: DVec3) -> f64 {
    let d = (lo - q).max(q - hi).max(DVec3::ZERO);
    d.length_squared()
}

/// Distance from `p` to the segment `a–b`.
fn point_segment_distance(p: DVec3, a: DVec3, b: DVec3) -> f64 {
    let ab = b - a;
    let len2 = ab.length_squared();
    let h = if len2 > 0.0 {
        ((p - a).dot(ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (a + ab * h - p).length()
}

/// How far the piece's inner control points are from its chord: a bound on
/// how far the curve strays from the chord (convex hull property).
fn flatness(b: &CubicBezier<DVec3>) -> f64 {
    point_segment_distance(b.p1, b.p0, b.p3).max(point_segment_distance(b.p2, b.p0, b.p3))
}

/// Local minimum of the squared distance from `q` to `b` on `[lo, hi]`,
/// started from `x`: Newton on `g = (B − q)·B′`, clamped to the interval.
fn polish(b: &CubicBezier<DVec3>, q: DVec3, lo: f64, hi: f64, mut x: f64) -> f64 {
    for _ in 0..8 {
        let p = b.position(x) - q;
        let d1 = b.derivative(x);
        let g = p.dot(d1);
        let dg = d1.length_squared() + p.dot(b.second_derivative(x));
        if dg.is_nan() || dg <= 0.0 {
            break;
        }
        let next = (x - g / dg).clamp(lo, hi);
        if (next - x).abs() <= 1e-15 {
            return next;
        }
        x = next;
    }
    x
}

/// Branch and bound over one segment: depth-first subdivision, nearer half
/// first, skipping pieces whose control box is farther than the best so far;
/// flat pieces are resolved by projecting on the chord and polishing.
fn segment_nearest(b: &CubicBezier<DVec3>, q: DVec3, best_d2: &mut f64, best_x: &mut Option<f64>) {
    let flat_tol = FLAT_REL * super::curve::segment_size(b);
    let mut stack = [(*b, 0.0f64, 1.0f64); STACK];
    let mut len = 1;
    let mut consider = |x: f64, best_d2: &mut f64| {
        let d2 = (b.position(x) - q).length_squared();
        if d2 < *best_d2 {
            *best_d2 = d2;
            *best_x = Some(x);
        }
    };
    while len > 0 {
        len -= 1;
        let (piece, lo, hi) = stack[len];
        let (bl, bh) = piece.control_bounds();
        if box_distance2(bl, bh, q) >= *best_d2 {
            continue;
        }
        if flatness(&piece) <= flat_tol || hi - lo <= MIN_WIDTH || len + 2 > STACK {
            let chord = piece.p3 - piece.p0;
            let c2 = chord.length_squared();
            let u = if c2 > 0.0 {
                ((q - piece.p0).dot(chord) / c2).clamp(0.0, 1.0)
            } else {
                0.5
            };
            consider(polish(b, q, lo, hi, lo + (hi - lo) * u), best_d2);
            consider(lo, best_d2);
            consider(hi, best_d2);
            continue;
        }
        let (l, r) = piece.split(0.5);
        let mid = 0.5 * (lo + hi);
        let dl = {
            let (a, c) = l.control_bounds();
            box_distance2(a, c, q)
        };
        let dr = {
            let (a, c) = r.control_bounds();
            box_distance2(a, c, q)
        };
        let (near, far) = if dl <= dr {
            ((l, lo, mid), (r, mid, hi))
        } else {
            ((r, mid, hi), (l, lo, mid))
        };
        stack[len] = far;
        stack[len + 1] = near;
        len += 2;
    }
}

impl<P: SplinePoint> Spline<P> {
    /// The point of the curve nearest to `point` (the global minimum over the
    /// whole curve, not a local one), with its parameter, arc length and
    /// distance. Ties go to the smallest parameter found first. Never
    /// allocates. A NaN or infinite query point gives the start of the curve
    /// with `distance = f32::INFINITY`.
    pub fn nearest(&self, point: P) -> Nearest<P> {
        let q = point.to_dvec3();
        if !q.is_finite() {
            let p = self.wide[0].p0;
            return Nearest {
                t: 0.0,
                distance_along: 0.0,
                point: P::from_dvec3(p),
                distance: f32::INFINITY,
            };
        }
        let (loc, d2) = self.nearest_loc(q);
        let p = self.wide[loc.seg].position(loc.x);
        Nearest {
            t: self.param_of(loc) as f32,
            distance_along: self.table.distance_at(&self.wide, loc) as f32,
            point: P::from_dvec3(p),
            distance: (d2.sqrt() as f32).min(f32::MAX),
        }
    }

    /// Distance from `point` to the curve (see [`nearest`](Self::nearest)).
    pub fn distance_to(&self, point: P) -> f32 {
        self.nearest(point).distance
    }

    /// Nearest location to a finite `q` and its squared distance.
    pub(crate) fn nearest_loc(&self, q: DVec3) -> (Loc, f64) {
        let mut best = Loc { seg: 0, x: 0.0 };
        let mut best_d2 = f64::INFINITY;
        // Seed with the knots so the box test culls well from the start.
        for (i, b) in self.wide.iter().enumerate() {
            let d2 = (b.p0 - q).length_squared();
            if d2 < best_d2 {
                best_d2 = d2;
                best = Loc { seg: i, x: 0.0 };
            }
        }
        let last = self.wide.len() - 1;
        let d2 = (self.wide[last].p3 - q).length_squared();
        if d2 < best_d2 {
            best_d2 = d2;
            best = Loc { seg: last, x: 1.0 };
        }
        for (i, b) in self.wide.iter().enumerate() {
            let (lo, hi) = self.bounds[i];
            if box_distance2(lo, hi, q) >= best_d2 {
                continue;
            }
            let mut x = None;
            segment_nearest(b, q, &mut best_d2, &mut x);
            if let Some(x) = x {
                best = Loc { seg: i, x };
            }
        }
        (best, best_d2)
    }
}
