//! Closest approach between a ray and a 3D spline, and the ray–tube query
//! built on it (picking a cable, rail or road centre line with a controller
//! ray).

use glam::{DVec3, Vec3};

use super::bezier::CubicBezier;
use super::curve::Spline;
use super::segment::{Loc, segment_size};

/// Pieces are subdivided until their control points lie within this
/// fraction of the segment's size of their centre.
const TIGHT_REL: f64 = 1e-6;
/// Deepest subdivision of a segment.
const MAX_DEPTH: u32 = 40;
/// Explicit stack: at most one entry more than the depth.
const STACK: usize = 48;
/// Most pieces examined per segment. Only a curve at an almost constant
/// distance from the ray over a long stretch (an arc around it) gets near
/// this; there every candidate is about as close as the best.
const BUDGET: usize = 4096;
/// Tree walk stack: two entries per level.
const TREE_STACK: usize = 130;

/// The answer of [`Spline::closest_to_ray`]: where the ray passes nearest
/// to the curve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RayApproach {
    /// Global parameter of the curve point nearest to the ray.
    pub t: f32,
    /// That curve point, in world space.
    pub point: Vec3,
    /// Distance along the (normalised) ray to the point of the ray nearest
    /// to `point`, in world units (0 when the curve is nearest to the origin).
    pub ray_distance: f32,
    /// Distance between the ray and the curve there, in world units.
    pub distance: f32,
}

/// A ray with unit direction, in f64.
#[derive(Clone, Copy)]
struct Ray {
    origin: DVec3,
    dir: DVec3,
}

impl Ray {
    /// (distance along the ray, squared distance) of the ray point nearest to `p`.
    fn nearest(&self, p: DVec3) -> (f64, f64) {
        let w = p - self.origin;
        let s = w.dot(self.dir).max(0.0);
        (s, (w - self.dir * s).length_squared())
    }

    /// Lower bound on the squared distance from the ray to anything within
    /// `radius` of `center` (the distance to a ray is 1-Lipschitz).
    fn sphere_bound2(&self, center: DVec3, radius: f64) -> f64 {
        let d = (self.nearest(center).1.sqrt() - radius).max(0.0);
        d * d
    }
}

/// Squared distance between the segment `a + u·e` (`u ∈ [0, 1]`) and the
/// ray: the convex minimum is interior or on one of the faces `u = 0`,
/// `u = 1`, `s = 0`, each a clamped projection.
fn segment_ray_distance2(a: DVec3, e: DVec3, ray: &Ray) -> f64 {
    let d = ray.dir;
    let w0 = a - ray.origin;
    let (aa, b, dd, ee) = (e.dot(e), e.dot(d), e.dot(w0), d.dot(w0));
    let denom = aa - b * b;
    let mut best = ray.nearest(a).1.min(ray.nearest(a + e).1);
    if aa > 0.0 {
        let u = ((-w0).dot(e) / aa).clamp(0.0, 1.0);
        best = best.min((w0 + e * u).length_squared());
    }
    if denom > 1e-12 * aa {
        let u = (b * ee - dd) / denom;
        let s = (aa * ee - b * dd) / denom;
        if (0.0..=1.0).contains(&u) && s >= 0.0 {
            best = best.min((w0 + e * u - d * s).length_squared());
        }
    }
    best
}

/// How far the piece's inner control points are from its chord (the curve
/// stays that close to the chord).
fn flatness(b: &CubicBezier<DVec3>) -> f64 {
    let e = b.p3 - b.p0;
    let dist = |p: DVec3| {
        let l2 = e.length_squared();
        let u = if l2 > 0.0 {
            ((p - b.p0).dot(e) / l2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (b.p0 + e * u - p).length()
    };
    dist(b.p1).max(dist(b.p2))
}

/// Whether the piece never moves backward along its chord.
fn monotone(b: &CubicBezier<DVec3>) -> bool {
    let e = b.p3 - b.p0;
    e.length_squared() > 0.0
        && (b.p1 - b.p0).dot(e) >= 0.0
        && (b.p2 - b.p1).dot(e) >= 0.0
        && (b.p3 - b.p2).dot(e) >= 0.0
}

/// Lower bound on the squared ray distance of anything in the piece: the
/// larger of the bounding-sphere and the chord-less-flatness bounds.
fn lower_bound2(piece: &CubicBezier<DVec3>, flat: f64, ray: &Ray) -> f64 {
    let (c, r) = piece_sphere(piece);
    let chord = (segment_ray_distance2(piece.p0, piece.p3 - piece.p0, ray).sqrt() - flat).max(0.0);
    ray.sphere_bound2(c, r).max(chord * chord)
}

/// Minimum of the ray distance over `[lo, hi]` of a flat piece that never
/// moves backward along its chord: there the distance is (up to the
/// flatness) a convex function of the position along the chord, hence
/// unimodal in the parameter; golden-section search.
fn golden(b: &CubicBezier<DVec3>, ray: &Ray, mut lo: f64, mut hi: f64) -> (f64, f64) {
    const INV_PHI: f64 = 0.618_033_988_749_894_8;
    let f = |x: f64| ray.nearest(b.position(x)).1;
    let mut x1 = hi - (hi - lo) * INV_PHI;
    let mut x2 = lo + (hi - lo) * INV_PHI;
    let (mut f1, mut f2) = (f(x1), f(x2));
    for _ in 0..60 {
        if hi - lo <= 1e-14 {
            break;
        }
        if f1 <= f2 {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - (hi - lo) * INV_PHI;
            f1 = f(x1);
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + (hi - lo) * INV_PHI;
            f2 = f(x2);
        }
    }
    if f1 <= f2 { (x1, f1) } else { (x2, f2) }
}

fn piece_sphere(b: &CubicBezier<DVec3>) -> (DVec3, f64) {
    let c = (b.p0 + b.p1 + b.p2 + b.p3) * 0.25;
    let r = [b.p0, b.p1, b.p2, b.p3]
        .iter()
        .map(|p| (*p - c).length())
        .fold(0.0, f64::max);
    (c, r)
}

/// Branch and bound over one segment; updates the best (squared distance,
/// local parameter). Pieces that cannot improve on the best by more than
/// the tolerance are skipped; flat monotone pieces are searched directly.
fn segment_closest(b: &CubicBezier<DVec3>, ray: &Ray, best: &mut (f64, Option<f64>)) {
    let tight = TIGHT_REL * segment_size(b);
    let mut stack = [(*b, 0.0f64, 1.0f64, 0u32); STACK];
    let mut len = 1;
    let beats = |lb2: f64, best2: f64| {
        let gap = best2.sqrt() - tight;
        gap > 0.0 && lb2 < gap * gap
    };
    let mut budget = BUDGET;
    while len > 0 && budget > 0 {
        len -= 1;
        budget -= 1;
        let (piece, lo, hi, depth) = stack[len];
        let flat = flatness(&piece);
        if !beats(lower_bound2(&piece, flat, ray), best.0) {
            continue;
        }
        let (x, d2) = if flat <= tight && monotone(&piece) {
            golden(b, ray, lo, hi)
        } else {
            let mid = 0.5 * (lo + hi);
            (mid, ray.nearest(b.position(mid)).1)
        };
        // Every piece tried offers a candidate, so `best` is always a real
        // distance and tightens as the walk goes deeper.
        if d2 < best.0 {
            *best = (d2, Some(x));
        }
        let (_, r) = piece_sphere(&piece);
        if flat <= tight && monotone(&piece) || r <= tight || depth >= MAX_DEPTH || len + 2 > STACK
        {
            continue;
        }
        let (l, rr) = piece.split(0.5);
        let mid = 0.5 * (lo + hi);
        let dl = lower_bound2(&l, flatness(&l), ray);
        let dr = lower_bound2(&rr, flatness(&rr), ray);
        let (near, far) = if dl <= dr {
            ((l, lo, mid), (rr, mid, hi))
        } else {
            ((rr, mid, hi), (l, lo, mid))
        };
        stack[len] = (far.0, far.1, far.2, depth + 1);
        stack[len + 1] = (near.0, near.1, near.2, depth + 1);
        len += 2;
    }
}

impl Spline<Vec3> {
    /// Where the ray `origin + s·dir` (`s ≥ 0`) passes closest to the curve:
    /// the global minimum of the distance between them, to about 10⁻⁶ of a
    /// segment's size. `dir` need not be unit length; distances are in world
    /// units along the normalised direction. `None` for a NaN / infinite
    /// origin or a zero / non-finite direction. Never allocates.
    #[expect(
        clippy::cast_possible_truncation,
        reason = "f64 → f32 rounds a parameter in 0..=segment count; the two distances are capped at f32::MAX"
    )]
    pub fn closest_to_ray(&self, origin: Vec3, dir: Vec3) -> Option<RayApproach> {
        let o = origin.as_dvec3();
        let d = dir.as_dvec3().try_normalize()?;
        if !o.is_finite() {
            return None;
        }
        let ray = Ray { origin: o, dir: d };
        let mut best_loc = Loc { seg: 0, x: 0.0 };
        let mut best = (ray.nearest(self.wide[0].p0).1, None);
        let levels = &self.tree.levels;
        let mut stack = [(0usize, 0usize, 0.0f64); TREE_STACK];
        stack[0] = (levels.len() - 1, 0, 0.0);
        let mut len = 1;
        let bound =
            |(lo, hi): (DVec3, DVec3)| ray.sphere_bound2((lo + hi) * 0.5, (hi - lo).length() * 0.5);
        while len > 0 {
            len -= 1;
            let (level, i, lb) = stack[len];
            if lb >= best.0 {
                continue;
            }
            if level == 0 {
                best.1 = None;
                segment_closest(&self.wide[i], &ray, &mut best);
                if let Some(x) = best.1 {
                    best_loc = Loc { seg: i, x };
                }
                continue;
            }
            let below = &levels[level - 1];
            let (a, b) = (2 * i, 2 * i + 1);
            let da = bound(below[a]);
            if b < below.len() {
                let db = bound(below[b]);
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
        let p = self.wide[best_loc.seg].position(best_loc.x);
        let (s, d2) = ray.nearest(p);
        Some(RayApproach {
            t: self.param_of(best_loc) as f32,
            point: p.as_vec3(),
            ray_distance: (s as f32).min(f32::MAX),
            distance: (d2.sqrt() as f32).min(f32::MAX),
        })
    }

    /// The ray–tube query: [`closest_to_ray`](Self::closest_to_ray) if the
    /// ray passes within `radius` (world units) of the curve — it hits a tube
    /// of that radius around it — else `None` (also for a NaN or negative
    /// radius).
    pub fn ray_tube(&self, origin: Vec3, dir: Vec3, radius: f32) -> Option<RayApproach> {
        if radius.is_nan() || radius < 0.0 {
            return None;
        }
        self.closest_to_ray(origin, dir)
            .filter(|a| a.distance <= radius)
    }
}
