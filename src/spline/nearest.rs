//! The point of a spline nearest to a query point: the global minimum of the
//! distance, by a walk over a tree of segment boxes (nearer boxes first),
//! branch-and-bound subdivision of the segments that may still hold a
//! nearer point, and Newton polishing on pieces with a single minimum.

use glam::DVec3;

use super::bezier::CubicBezier;
use super::curve::Spline;
use super::point::SplinePoint;
use super::segment::{Loc, segment_size};

/// Pieces are subdivided until their control polygon is within this
/// fraction of the segment's size from their chord; the curve then stays
/// that close to the chord, so no minimum can hide in a piece.
const FLAT_REL: f64 = 1e-6;
/// Flat enough also when within this fraction of the best distance so far
/// from the chord: a second minimum inside such a piece (possible only when
/// the query point sits beyond its centre of curvature) is shallower than
/// that.
const FLAT_DIST_REL: f64 = 1e-6;
/// Pieces narrower than this (in segment parameter) stop subdividing.
const MIN_WIDTH: f64 = 1.0 / (1u64 << 40) as f64;
/// Most pieces examined per segment. Only a curve at an almost constant
/// distance from the query over a long stretch (an arc around it) gets near
/// this; there every candidate is about as close as the best.
const BUDGET: usize = 4096;
/// Explicit stack for the depth-first subdivision: depth ≤ 40 keeps at
/// most 41 entries.
const STACK: usize = 48;

/// Stack for the tree walk: two entries per level, at most 64 levels.
const TREE_STACK: usize = 130;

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

/// `g(x) = (B(x) − q) · B′(x)`: half the derivative of the squared distance.
fn slope(b: &CubicBezier<DVec3>, q: DVec3, x: f64) -> f64 {
    (b.position(x) - q).dot(b.derivative(x))
}

/// Whether the squared distance from `q` is strictly convex along the
/// whole piece, so its only local minimum is the global one there:
/// `½ d²/dx² |B − q|² = |B′|² + (B − q)·B″ > 0`. The speed is bounded below
/// by `speed` (the hodograph's control vectors projected on the chord);
/// `(B − q)·B″`, a quartic, by the smallest of its Bernstein coefficients
/// (products of the cubic `B − q` and the linear `B″`), which knows the
/// sign: a point on the outside of a bend passes at any distance.
fn convex_distance(piece: &CubicBezier<DVec3>, q: DVec3, speed: Option<f64>) -> bool {
    let Some(m) = speed else {
        return false;
    };
    if m.is_nan() || m <= 0.0 {
        return false;
    }
    let (h0, h1, h2) = (
        piece.p1 - piece.p0,
        piece.p2 - piece.p1,
        piece.p3 - piece.p2,
    );
    let (b0, b1) = ((h1 - h0) * 6.0, (h2 - h1) * 6.0);
    let a = [piece.p0 - q, piece.p1 - q, piece.p2 - q, piece.p3 - q];
    let coefficients = [
        a[0].dot(b0),
        (3.0 * a[1].dot(b0) + a[0].dot(b1)) * 0.25,
        (a[2].dot(b0) + a[1].dot(b1)) * 0.5,
        (a[3].dot(b0) + 3.0 * a[2].dot(b1)) * 0.25,
        a[3].dot(b1),
    ];
    let lowest = coefficients.into_iter().fold(f64::INFINITY, f64::min);
    lowest > -0.9 * m * m
}

/// The interior minimum of the squared distance from `q` to `b` on
/// `[lo, hi]` if the slope brackets one (`g(lo) < 0 < g(hi)`): its root by
/// Newton with a bisection guard, started at `x`. The caller also checks
/// the ends (where a zero speed can make `g` vanish without a minimum).
fn polish(b: &CubicBezier<DVec3>, q: DVec3, mut lo: f64, mut hi: f64, mut x: f64) -> Option<f64> {
    let (g_lo, g_hi) = (slope(b, q, lo), slope(b, q, hi));
    // g = 0 at an end can be a zero speed (cusp), not a minimum: still search.
    if !(g_lo <= 0.0 && g_hi >= 0.0 && !(g_lo == 0.0 && g_hi == 0.0)) {
        return None;
    }
    for _ in 0..60 {
        let p = b.position(x) - q;
        let d1 = b.derivative(x);
        let g = p.dot(d1);
        if g < 0.0 {
            lo = x;
        } else if g > 0.0 {
            hi = x;
        } else {
            return Some(x);
        }
        let dg = d1.length_squared() + p.dot(b.second_derivative(x));
        let next = x - g / dg;
        let next = if dg > 0.0 && next > lo && next < hi {
            next
        } else {
            0.5 * (lo + hi)
        };
        if (next - x).abs() <= 1e-15 || hi - lo <= 1e-15 {
            return Some(next);
        }
        x = next;
    }
    Some(x)
}

/// Smallest projection of the hodograph's control vectors on the chord
/// direction, times 3: a lower bound on the speed along the chord, so
/// `≥ 0` means the piece never moves backward along it. `None` for a
/// zero chord.
fn chord_speed(piece: &CubicBezier<DVec3>) -> Option<f64> {
    let dir = (piece.p3 - piece.p0).try_normalize()?;
    let (h0, h1, h2) = (
        piece.p1 - piece.p0,
        piece.p2 - piece.p1,
        piece.p3 - piece.p2,
    );
    Some(3.0 * h0.dot(dir).min(h1.dot(dir)).min(h2.dot(dir)))
}

/// Branch and bound over one segment: depth-first subdivision, nearer half
/// first, skipping pieces that cannot hold a nearer point; a piece is
/// resolved directly once the distance along it is provably convex (one
/// minimum), or it is flat to within rounding and never moves backward
/// along its chord (one minimum up to rounding).
fn segment_nearest(b: &CubicBezier<DVec3>, q: DVec3, best_d2: &mut f64, best_x: &mut Option<f64>) {
    let flat_tol = FLAT_REL * segment_size(b);
    let mut stack = [(*b, 0.0f64, 1.0f64); STACK];
    let mut len = 1;
    let mut budget = BUDGET;
    while len > 0 && budget > 0 {
        len -= 1;
        budget -= 1;
        let (piece, lo, hi) = stack[len];
        if lower_bound2(&piece, q) >= *best_d2 {
            continue;
        }
        let speed = chord_speed(&piece);
        let tol = flat_tol.max(FLAT_DIST_REL * best_d2.sqrt());
        let monotone_flat = speed.is_some_and(|m| m >= 0.0) && flatness(&piece) <= tol;
        if convex_distance(&piece, q, speed)
            || monotone_flat
            || segment_size_of(&piece) <= flat_tol
            || hi - lo <= MIN_WIDTH
            || len + 2 > STACK
        {
            let chord = piece.p3 - piece.p0;
            let c2 = chord.length_squared();
            let u = if c2 > 0.0 {
                ((q - piece.p0).dot(chord) / c2).clamp(0.0, 1.0)
            } else {
                0.5
            };
            let inner = polish(b, q, lo, hi, lo + (hi - lo) * u);
            for x in [Some(lo), inner, Some(hi)].into_iter().flatten() {
                let d2 = (b.position(x) - q).length_squared();
                if d2 < *best_d2 {
                    *best_d2 = d2;
                    *best_x = Some(x);
                }
            }
            continue;
        }
        let (l, r) = piece.split(0.5);
        let mid = 0.5 * (lo + hi);
        let (dl, dr) = (lower_bound2(&l, q), lower_bound2(&r, q));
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

/// Size of a piece's control box (0 for a point).
fn segment_size_of(piece: &CubicBezier<DVec3>) -> f64 {
    let (lo, hi) = piece.control_bounds();
    (hi - lo).max_element()
}

/// A lower bound on the squared distance from `q` to the piece: the larger
/// of its control box's distance and its chord's distance less its flatness.
fn lower_bound2(piece: &CubicBezier<DVec3>, q: DVec3) -> f64 {
    let (lo, hi) = piece.control_bounds();
    let boxed = box_distance2(lo, hi, q);
    let chord = (point_segment_distance(q, piece.p0, piece.p3) - flatness(piece)).max(0.0);
    boxed.max(chord * chord)
}

impl<P: SplinePoint> Spline<P> {
    /// The point of the curve nearest to `point` (the global minimum over the
    /// whole curve, not a local one), with its parameter, arc length and
    /// distance. Of equally near points, the one found first is returned.
    /// Never allocates. A NaN or infinite query point gives the start of the curve
    /// with `distance = f32::INFINITY`.
    #[expect(
        clippy::cast_possible_truncation,
        reason = "f64 → f32 rounds a parameter in 0..=segment count and a distance in 0..=length (finite in f32); the distance to the point is capped at f32::MAX"
    )]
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
        let mut best_d2 = (self.wide[0].p0 - q).length_squared();
        let levels = &self.tree.levels;
        let top = levels.len() - 1;
        // Depth-first over the tree, nearer child first; each entry keeps
        // its box distance so a stale entry is skipped once `best` improves.
        let mut stack = [(0usize, 0usize, 0.0f64); TREE_STACK];
        stack[0] = (top, 0, 0.0);
        let mut len = 1;
        while len > 0 {
            len -= 1;
            let (level, i, lb) = stack[len];
            if lb >= best_d2 {
                continue;
            }
            if level == 0 {
                let mut x = None;
                segment_nearest(&self.wide[i], q, &mut best_d2, &mut x);
                if let Some(x) = x {
                    best = Loc { seg: i, x };
                }
                continue;
            }
            let below = &levels[level - 1];
            let (a, b) = (2 * i, 2 * i + 1);
            let da = box_distance2(below[a].0, below[a].1, q);
            if b < below.len() {
                let db = box_distance2(below[b].0, below[b].1, q);
                let (near, far) = if da <= db {
                    ((a, da), (b, db))
                } else {
                    ((b, db), (a, da))
                };
                stack[len] = (level - 1, far.0, far.1);
                stack[len + 1] = (level - 1, near.0, near.1);
                len += 2;
            } else {
                stack[len] = (level - 1, a, da);
                len += 1;
            }
        }
        (best, best_d2)
    }
}
