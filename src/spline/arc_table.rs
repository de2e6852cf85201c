//! The arc-length table: adaptive Gauss–Legendre quadrature per segment into
//! a cumulative table of smooth pieces, and its inverse by Newton's method
//! with a bisection guard. All in f64.

use glam::DVec3;

use super::bezier::CubicBezier;
use super::segment::Loc;

/// 5-point Gauss–Legendre nodes and weights on `[-1, 1]`.
const GL_X: [f64; 5] = [
    -0.906_179_845_938_664,
    -0.538_469_310_105_683,
    0.0,
    0.538_469_310_105_683,
    0.906_179_845_938_664,
];
const GL_W: [f64; 5] = [
    0.236_926_885_056_189,
    0.478_628_670_499_366,
    0.568_888_888_888_889,
    0.478_628_670_499_366,
    0.236_926_885_056_189,
];

/// Relative tolerance per piece (against the segment's control-polygon length).
const REL_TOL: f64 = 1e-12;
/// Deepest bisection of a segment (pieces no narrower than 2⁻²⁴ of it):
/// only reached at cusps, where the speed has a kink.
const MAX_DEPTH: u32 = 24;
/// Most pieces per segment: a guard against input on which the tolerance
/// cannot be met (it is met with a few dozen on anything smooth).
const MAX_PIECES: usize = 2048;

/// Arc length of `b` over `[a, c]` by 5-point Gauss–Legendre.
pub(crate) fn gauss_length(b: &CubicBezier<DVec3>, a: f64, c: f64) -> f64 {
    let half = 0.5 * (c - a);
    let mid = 0.5 * (c + a);
    let mut sum = 0.0;
    for k in 0..5 {
        sum += GL_W[k] * b.derivative(mid + half * GL_X[k]).length();
    }
    sum * half
}

/// Parameters in `(0, 1)` of up to two local minima of the speed `|B′|`
/// (roots of `B′·B″`, a cubic, where it turns from negative to positive);
/// `2.0` marks "none". Found by sign changes on a 32-step grid and
/// bisection: two minima closer than a grid step are both shallow dips, not
/// kinks.
fn speed_minima(b: &CubicBezier<DVec3>) -> [f64; 2] {
    let h = |x: f64| b.derivative(x).dot(b.second_derivative(x));
    let mut out = [2.0; 2];
    let mut found = 0;
    const STEPS: usize = 32;
    let mut prev = h(0.0);
    for k in 1..=STEPS {
        let (lo0, hi0) = ((k - 1) as f64 / STEPS as f64, k as f64 / STEPS as f64);
        let cur = h(hi0);
        if prev < 0.0 && cur >= 0.0 && found < 2 {
            let (mut lo, mut hi) = (lo0, hi0);
            for _ in 0..60 {
                let m = 0.5 * (lo + hi);
                if h(m) < 0.0 {
                    lo = m;
                } else {
                    hi = m;
                }
            }
            let x = 0.5 * (lo + hi);
            if x > 0.0 && x < 1.0 {
                out[found] = x;
                found += 1;
            }
        }
        prev = cur;
    }
    out
}

/// One smooth piece `[x0, x1]` of segment `seg`, starting at arc length `s0`
/// from the start of the curve.
#[derive(Clone, Copy, Debug)]
struct Piece {
    seg: u32,
    x0: f64,
    x1: f64,
    s0: f64,
}

/// Cumulative arc-length table over all segments.
#[derive(Clone, Debug, Default)]
pub(crate) struct ArcTable {
    pieces: Vec<Piece>,
    /// Index of the first piece of each segment; one extra entry at the end.
    seg_first: Vec<u32>,
    total: f64,
}

impl ArcTable {
    #[expect(
        clippy::cast_possible_truncation,
        reason = "segment and piece indices: at most 2048 pieces a segment, and 2³² segments or pieces (tens of bytes each) cannot be allocated, so every index fits u32"
    )]
    pub(crate) fn new(segments: &[CubicBezier<DVec3>]) -> Self {
        let mut table = Self {
            pieces: Vec::with_capacity(segments.len() * 8),
            seg_first: Vec::with_capacity(segments.len() + 1),
            total: 0.0,
        };
        for (i, b) in segments.iter().enumerate() {
            let first = table.pieces.len();
            table.seg_first.push(first as u32);
            let polygon = (b.p1 - b.p0).length() + (b.p2 - b.p1).length() + (b.p3 - b.p2).length();
            let tol = REL_TOL * polygon;
            // Start from quarters, so every piece is small enough for a
            // good Newton start when inverting, plus the speed's local
            // minima: at a cusp the speed has a kink, which quadrature only
            // resolves when it sits on a piece boundary.
            let mut cuts = [0.0, 0.25, 0.5, 0.75, 1.0, 2.0, 2.0];
            let minima = speed_minima(b);
            cuts[5] = minima[0];
            cuts[6] = minima[1];
            cuts.sort_by(f64::total_cmp);
            let mut a = 0.0;
            for &c in &cuts[1..] {
                if c > 1.0 || c - a <= 1e-9 {
                    continue;
                }
                let whole = gauss_length(b, a, c);
                table.refine(b, i as u32, a, c, whole, tol, 2, first);
                a = c;
            }
        }
        table.seg_first.push(table.pieces.len() as u32);
        table
    }

    #[allow(
        clippy::too_many_arguments,
        reason = "one step of a recursive subdivision: the curve, its span, the tolerance and the depth"
    )]
    fn refine(
        &mut self,
        b: &CubicBezier<DVec3>,
        seg: u32,
        a: f64,
        c: f64,
        whole: f64,
        tol: f64,
        depth: u32,
        first: usize,
    ) {
        let m = 0.5 * (a + c);
        let left = gauss_length(b, a, m);
        let right = gauss_length(b, m, c);
        if depth >= MAX_DEPTH
            || self.pieces.len() - first >= MAX_PIECES
            || (left + right - whole).abs() <= tol
        {
            self.push(seg, a, m, left);
            self.push(seg, m, c, right);
        } else {
            self.refine(b, seg, a, m, left, tol, depth + 1, first);
            self.refine(b, seg, m, c, right, tol, depth + 1, first);
        }
    }

    fn push(&mut self, seg: u32, x0: f64, x1: f64, len: f64) {
        self.pieces.push(Piece {
            seg,
            x0,
            x1,
            s0: self.total,
        });
        self.total += len;
    }

    pub(crate) fn total(&self) -> f64 {
        self.total
    }

    fn piece_end(&self, k: usize) -> f64 {
        self.pieces.get(k + 1).map_or(self.total, |p| p.s0)
    }

    /// Arc length from the curve's start to `l`.
    pub(crate) fn distance_at(&self, segments: &[CubicBezier<DVec3>], l: Loc) -> f64 {
        let first = self.seg_first[l.seg] as usize;
        let last = self.seg_first[l.seg + 1] as usize;
        let range = &self.pieces[first..last];
        let k = first + range.partition_point(|p| p.x0 <= l.x).saturating_sub(1);
        let p = self.pieces[k];
        (p.s0 + gauss_length(&segments[l.seg], p.x0, l.x)).clamp(p.s0, self.piece_end(k))
    }

    /// The location at arc length `s` in `[0, total]` from the start.
    pub(crate) fn locate(&self, segments: &[CubicBezier<DVec3>], s: f64) -> Loc {
        let k = self.pieces.partition_point(|p| p.s0 <= s).saturating_sub(1);
        let p = self.pieces[k];
        let b = &segments[p.seg as usize];
        let len = self.piece_end(k) - p.s0;
        let r = s - p.s0;
        let seg = p.seg as usize;
        if len.is_nan() || len <= 0.0 || r <= 0.0 {
            return Loc { seg, x: p.x0 };
        }
        if r >= len {
            return Loc { seg, x: p.x1 };
        }
        // Newton on f(x) = length(x0, x) − r, f′ = |B′(x)|, kept inside the
        // bracket [lo, hi] (f(lo) < 0 < f(hi)); a step leaving it bisects.
        let (mut lo, mut hi) = (p.x0, p.x1);
        let mut x = p.x0 + (p.x1 - p.x0) * (r / len);
        // Far below f32 resolution of any distance along the curve.
        let eps = 1e-11 * len.max(f64::MIN_POSITIVE);
        for _ in 0..40 {
            let f = gauss_length(b, p.x0, x) - r;
            if f.abs() <= eps {
                break;
            }
            if f < 0.0 {
                lo = x;
            } else {
                hi = x;
            }
            let speed = b.derivative(x).length();
            let next = x - f / speed;
            x = if speed > 0.0 && next > lo && next < hi {
                next
            } else {
                0.5 * (lo + hi)
            };
            if hi - lo <= 1e-15 {
                break;
            }
        }
        Loc { seg, x }
    }
}
