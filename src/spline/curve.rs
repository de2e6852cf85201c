//! [`Spline`]: the piecewise cubic every construction produces, its parameter
//! conventions and evaluation by parameter.

use glam::DVec3;

use super::arc_table::ArcTable;
use super::bezier::CubicBezier;
use super::error::SplineError;
use super::point::SplinePoint;
use super::segment::{Loc, segment_size};
use super::segment_tree::SegmentTree;

/// Whether a curve's end joins its start.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Closure {
    /// The curve runs from the first point to the last.
    Open,
    /// One more segment joins the last point back to the first; parameters
    /// and distances wrap around.
    Closed,
}

/// A piecewise cubic curve (the seed paper's eq. 8) stored as cubic Bezier
/// segments, with an arc-length table built at construction so that no query
/// allocates.
///
/// **Parameter:** the global parameter `t` runs over `[0, n]` for `n`
/// segments; segment `i` covers `[i, i + 1]` with its local Bezier parameter
/// `x = t − i`. Open splines clamp `t` to `[0, n]`; closed splines wrap it
/// modulo `n`. A NaN parameter means `0`; an infinite one clamps to the
/// nearer end on an open spline and means `0` on a closed one.
///
/// **Distance:** the arc length `s` is in the points' units (texels in
/// texture space, world units in the world). Open splines clamp `s` to
/// `[0, length]`; closed splines wrap it modulo `length`; NaN means `0` and
/// infinities follow the parameter rule.
///
/// Every constructor rejects NaN / infinite input with
/// [`SplineError::NonFinite`] and so never produces a NaN from a finite query.
/// What each construction guarantees at the joints (C0, G1, C1, C2) is stated
/// on the constructor.
#[derive(Clone, Debug)]
pub struct Spline<P> {
    segments: Vec<CubicBezier<P>>,
    /// The same segments in f64 (exact copies), for every computation.
    pub(crate) wide: Vec<CubicBezier<DVec3>>,
    /// Control-point boxes of segment ranges, for nearest-point culling.
    pub(crate) tree: SegmentTree,
    pub(crate) table: ArcTable,
    closed: bool,
}

impl<P: SplinePoint> Spline<P> {
    /// A spline from Bezier segments as given, open (C0 or better, as the
    /// segments are). Each segment must start where the previous one ends:
    /// gaps up to `1e-5` relative to the coordinates' size are closed by
    /// moving the later segment's start, larger ones are
    /// [`SplineError::Disconnected`].
    pub fn from_segments(segments: Vec<CubicBezier<P>>) -> Result<Self, SplineError> {
        Self::segments_checked(segments, false)
    }

    /// Like [`from_segments`](Self::from_segments), but closed: the last
    /// segment must also end where the first one starts (same tolerance).
    pub fn closed_from_segments(segments: Vec<CubicBezier<P>>) -> Result<Self, SplineError> {
        Self::segments_checked(segments, true)
    }

    fn segments_checked(
        mut segments: Vec<CubicBezier<P>>,
        closed: bool,
    ) -> Result<Self, SplineError> {
        if segments.is_empty() {
            return Err(SplineError::TooFewPoints);
        }
        if !segments.iter().all(CubicBezier::is_finite) {
            return Err(SplineError::NonFinite);
        }
        let joints = if closed {
            segments.len()
        } else {
            segments.len() - 1
        };
        for j in 0..joints {
            let next = (j + 1) % segments.len();
            let end = segments[j].p3;
            let start = segments[next].p0;
            let (e, s) = (end.to_dvec3(), start.to_dvec3());
            let scale = e.abs().max(s.abs()).max_element().max(1.0);
            if (e - s).abs().max_element() > 1e-5 * scale {
                return Err(SplineError::Disconnected);
            }
            segments[next].p0 = end;
        }
        Self::build(segments, closed)
    }

    /// Builds the f64 copies, bounds and arc-length table. `segments` are
    /// connected; non-finite control points here mean the construction
    /// overflowed.
    pub(crate) fn build(segments: Vec<CubicBezier<P>>, closed: bool) -> Result<Self, SplineError> {
        if segments.is_empty() {
            return Err(SplineError::TooFewPoints);
        }
        if !segments.iter().all(CubicBezier::is_finite) {
            return Err(SplineError::OutOfRange);
        }
        let wide: Vec<_> = segments.iter().map(CubicBezier::to_dvec3).collect();
        let tree = SegmentTree::new(&wide);
        let table = ArcTable::new(&wide);
        #[expect(
            clippy::cast_possible_truncation,
            reason = "the rounding to f32 is what is checked: a length beyond f32 becomes inf and is refused"
        )]
        let total = table.total() as f32;
        if !total.is_finite() {
            return Err(SplineError::OutOfRange);
        }
        Ok(Self {
            segments,
            wide,
            tree,
            table,
            closed,
        })
    }

    /// The Bezier segments, in order; segment `i` covers parameters `[i, i + 1]`.
    pub fn segments(&self) -> &[CubicBezier<P>] {
        &self.segments
    }

    /// Whether the curve is a closed loop (parameters and distances wrap).
    pub fn is_closed(&self) -> bool {
        self.closed
    }

    /// The parameter range's upper end: the number of segments.
    pub fn param_end(&self) -> f32 {
        self.segments.len() as f32
    }

    /// The point at parameter `t` (see the type docs for the range).
    pub fn position(&self, t: f32) -> P {
        let l = self.locate(t as f64);
        P::from_dvec3(self.wide[l.seg].position(l.x))
    }

    /// `dP/dt` at parameter `t`: units per unit of parameter. At a joint
    /// (integer `t`) the segment starting there is used (the last segment at
    /// the end of an open spline).
    pub fn derivative(&self, t: f32) -> P {
        let l = self.locate(t as f64);
        P::from_dvec3(self.wide[l.seg].derivative(l.x))
    }

    /// `d²P/dt²` at parameter `t` (same joint rule as [`derivative`](Self::derivative)).
    pub fn second_derivative(&self, t: f32) -> P {
        let l = self.locate(t as f64);
        P::from_dvec3(self.wide[l.seg].second_derivative(l.x))
    }

    /// The unit tangent at parameter `t`. Where the curve stops (zero
    /// derivative: a cusp, a zero tangent, a zero-length segment) this is the
    /// direction the curve moves in just next to `t`; a spline that is a
    /// single point has the +x axis.
    pub fn tangent(&self, t: f32) -> P {
        let l = self.locate(t as f64);
        P::from_dvec3(self.unit_tangent(l))
    }

    /// Maps a global parameter to (segment, local parameter), applying the
    /// clamp / wrap / NaN rules of the type docs.
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "t is clamped or wrapped into 0..=n first (NaN → 0), so the floor is a segment index, capped at n - 1"
    )]
    pub(crate) fn locate(&self, t: f64) -> Loc {
        let n = self.wide.len();
        let nf = n as f64;
        let t = if t.is_nan() {
            0.0
        } else if self.closed {
            if t.is_finite() { t.rem_euclid(nf) } else { 0.0 }
        } else {
            t.clamp(0.0, nf)
        };
        let seg = (t.floor() as usize).min(n - 1);
        Loc {
            seg,
            x: (t - seg as f64).clamp(0.0, 1.0),
        }
    }

    /// The global parameter of a location, in f64.
    pub(crate) fn param_of(&self, l: Loc) -> f64 {
        l.seg as f64 + l.x
    }

    /// Unit tangent with the fallbacks documented on [`tangent`](Self::tangent).
    pub(crate) fn unit_tangent(&self, l: Loc) -> DVec3 {
        if let Some(t) = segment_tangent(&self.wide[l.seg], l.x) {
            return t;
        }
        // A point segment: take the direction of the nearest segment that moves.
        let n = self.wide.len();
        for k in 1..n {
            let after = if self.closed || l.seg + k < n {
                Some((l.seg + k) % n)
            } else {
                None
            };
            if let Some(j) = after {
                if let Some(t) = segment_tangent(&self.wide[j], 0.0) {
                    return t;
                }
            }
            let before = if self.closed || l.seg >= k {
                Some((l.seg + n - k) % n)
            } else {
                None
            };
            if let Some(j) = before {
                if let Some(t) = segment_tangent(&self.wide[j], 1.0) {
                    return t;
                }
            }
        }
        DVec3::X
    }
}

/// Unit tangent of one segment at `x`, or `None` if the segment is a point.
fn segment_tangent(b: &CubicBezier<DVec3>, x: f64) -> Option<DVec3> {
    let size = segment_size(b);
    if size.is_nan() || size <= 0.0 {
        return None;
    }
    let tiny = 1e-9 * size;
    let d = b.derivative(x);
    if d.length() > tiny {
        return Some(d.normalize());
    }
    // Zero speed here: the direction of travel just beside x, toward the middle.
    for h in [1e-6, 1e-4, 1e-2, 0.25] {
        let xx = if x < 0.5 { x + h } else { x - h };
        let d = b.derivative(xx);
        if d.length() > tiny {
            return Some(d.normalize());
        }
    }
    [b.p3 - b.p0, b.p1 - b.p0, b.p2 - b.p0, b.p3 - b.p1]
        .into_iter()
        .find(|v| v.length() > 0.0)
        .map(DVec3::normalize)
}
