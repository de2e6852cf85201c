//! The point of a spline nearest to a query point: the global minimum of the
//! distance, by per-segment bounding-box culling, sign changes of the
//! distance's derivative on a sample grid, and safeguarded Newton polishing.

use glam::DVec3;

use super::bezier::CubicBezier;
use super::curve::{Loc, Spline};
use super::point::SplinePoint;

/// Samples per segment when bracketing minima. The squared distance to a
/// cubic has at most three local minima per segment; two of them can only
/// hide in one sample interval if they are both within 1/16 of the
/// segment's parameter range, where the sampled value bounds the miss.
const GRID: usize = 16;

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

/// `g(x) = (B(x) − q) · B′(x)`: half the derivative of the squared distance.
fn slope(b: &CubicBezier<DVec3>, q: DVec3, x: f64) -> f64 {
    (b.position(x) - q).dot(b.derivative(x))
}

/// The root of `g` in `[lo, hi]` with `g(lo) ≤ 0 ≤ g(hi)` (a local minimum
/// of the distance), by Newton with a bisection guard.
fn polish(b: &CubicBezier<DVec3>, q: DVec3, mut lo: f64, mut hi: f64) -> f64 {
    let mut x = 0.5 * (lo + hi);
    for _ in 0..50 {
        let p = b.position(x) - q;
        let d1 = b.derivative(x);
        let g = p.dot(d1);
        if g < 0.0 {
            lo = x;
        } else if g > 0.0 {
            hi = x;
        } else {
            return x;
        }
        let dg = d1.length_squared() + p.dot(b.second_derivative(x));
        let next = x - g / dg;
        let step = if dg > 0.0 && next > lo && next < hi {
            next
        } else {
            0.5 * (lo + hi)
        };
        if (step - x).abs() <= 1e-15 || hi - lo <= 1e-15 {
            return step;
        }
        x = step;
    }
    x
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
            let mut consider = |x: f64| {
                let d2 = (b.position(x) - q).length_squared();
                if d2 < best_d2 {
                    best_d2 = d2;
                    best = Loc { seg: i, x };
                }
            };
            let mut prev_x = 0.0;
            let mut prev_g = slope(b, q, 0.0);
            for k in 1..=GRID {
                let x = k as f64 / GRID as f64;
                let g = slope(b, q, x);
                if prev_g <= 0.0 && g >= 0.0 && !(prev_g == 0.0 && g == 0.0) {
                    consider(polish(b, q, prev_x, x));
                } else if prev_g == 0.0 && g == 0.0 {
                    consider(prev_x);
                }
                prev_x = x;
                prev_g = g;
            }
            // Ends of the segment are minima when the slope points outward.
            consider(0.0);
            consider(1.0);
        }
        (best, best_d2)
    }
}
