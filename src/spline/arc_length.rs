//! Arc length of a spline: its total, points by distance, evenly spaced
//! samples (the table behind them is `arc_table`).

use super::curve::Spline;
use super::point::SplinePoint;
use super::segment::Loc;

impl<P: SplinePoint> Spline<P> {
    /// Total arc length, in the points' units.
    #[expect(
        clippy::cast_possible_truncation,
        reason = "f64 → f32 rounds to nearest; construction refuses a spline whose length is not finite in f32"
    )]
    pub fn length(&self) -> f32 {
        self.table.total() as f32
    }

    /// Applies the distance rules of the type docs: clamp on open splines,
    /// wrap on closed ones, NaN → 0.
    pub(crate) fn wrap_distance(&self, s: f64) -> f64 {
        let total = self.table.total();
        if s.is_nan() {
            0.0
        } else if self.is_closed() {
            if s.is_finite() && total > 0.0 {
                s.rem_euclid(total)
            } else {
                0.0
            }
        } else {
            s.clamp(0.0, total)
        }
    }

    pub(crate) fn loc_at_distance(&self, s: f64) -> Loc {
        self.table.locate(&self.wide, self.wrap_distance(s))
    }

    /// The global parameter `t` at arc length `s` from the start (inverse of
    /// [`distance_at_param`](Self::distance_at_param)), in `[0, n]`. Where
    /// the curve stands still for a while (coincident control points), every
    /// parameter of the stretch is at the same distance; the one returned is
    /// at the stretch's end.
    #[expect(
        clippy::cast_possible_truncation,
        reason = "f64 → f32 rounds a parameter in 0..=segment count, which fits f32"
    )]
    pub fn param_at_distance(&self, s: f32) -> f32 {
        self.param_of(self.loc_at_distance(s as f64)) as f32
    }

    /// The point at arc length `s`.
    pub fn position_at_distance(&self, s: f32) -> P {
        let l = self.loc_at_distance(s as f64);
        P::from_dvec3(self.wide[l.seg].position(l.x))
    }

    /// The unit tangent (direction of travel) at arc length `s`; see
    /// [`tangent`](Self::tangent) for where the curve stops.
    pub fn tangent_at_distance(&self, s: f32) -> P {
        P::from_dvec3(self.unit_tangent(self.loc_at_distance(s as f64)))
    }

    /// Arc length from the start to parameter `t`.
    #[expect(
        clippy::cast_possible_truncation,
        reason = "f64 → f32 rounds a distance in 0..=length, and the length is finite in f32"
    )]
    pub fn distance_at_param(&self, t: f32) -> f32 {
        self.table.distance_at(&self.wide, self.locate(t as f64)) as f32
    }

    /// Evenly spaced points by arc length: `(s, point)` for `s = 0, spacing,
    /// 2·spacing, …` below the length, then the end (`s = length`) once, so
    /// the last gap may be shorter; on a closed loop the end is the start
    /// again. A NaN, infinite or non-positive spacing yields only the start
    /// and the end; spacing is raised so there are at most 2²⁰ samples.
    /// Never allocates.
    pub fn samples_by_distance(&self, spacing: f32) -> DistanceSamples<'_, P> {
        let total = self.table.total();
        let spacing = spacing as f64;
        let spacing = if spacing.is_finite() && spacing > 0.0 {
            spacing.max(total / MAX_SAMPLES as f64)
        } else {
            f64::INFINITY
        };
        DistanceSamples {
            spline: self,
            spacing,
            k: 0,
            done: false,
        }
    }
}

/// Most samples [`Spline::samples_by_distance`] yields (2²⁰).
pub const MAX_SAMPLES: usize = 1 << 20;

/// Iterator of [`Spline::samples_by_distance`]: `(arc length, point)`.
#[derive(Clone, Debug)]
pub struct DistanceSamples<'a, P> {
    spline: &'a Spline<P>,
    spacing: f64,
    k: u64,
    done: bool,
}

impl<P: SplinePoint> Iterator for DistanceSamples<'_, P> {
    type Item = (f32, P);

    #[expect(
        clippy::cast_possible_truncation,
        reason = "f64 → f32 rounds a distance in 0..=length, and the length is finite in f32"
    )]
    fn next(&mut self) -> Option<(f32, P)> {
        if self.done {
            return None;
        }
        let total = self.spline.table.total();
        // (k = 0 first: 0 · ∞ would be NaN.)
        let s = if self.k == 0 {
            0.0
        } else {
            self.k as f64 * self.spacing
        };
        let (s, l) = if s < total || self.k == 0 {
            self.k += 1;
            (
                s.min(total),
                self.spline.table.locate(&self.spline.wide, s.min(total)),
            )
        } else {
            self.done = true;
            let last = self.spline.wide.len() - 1;
            (total, Loc { seg: last, x: 1.0 })
        };
        Some((
            s as f32,
            P::from_dvec3(self.spline.wide[l.seg].position(l.x)),
        ))
    }
}
