//! The road's height profile: the terrain under the centreline, smoothed.

use glam::Vec2;

use super::{RoadError, RoadStyle};
use crate::spline::Spline;
use crate::terrain::Terrain;

/// Most samples in a profile; longer roads sample more coarsely.
const MAX_PROFILE: usize = 1 << 16;

/// Heights at `s = k · step` for `k = 0..=n`, smoothed by a moving average.
#[derive(Clone, Debug)]
pub(crate) struct Profile {
    heights: Vec<f32>,
    step: f32,
    closed: bool,
}

impl Profile {
    /// Samples `terrain` along `centreline` every quarter unit (or coarser on
    /// very long roads), checking that the centreline and both edges stay on
    /// the terrain.
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "sample counts: float → usize saturates (NaN → 0) and is clamped into 2..=MAX_PROFILE or capped at n right after"
    )]
    pub(crate) fn sample(
        centreline: &Spline<Vec2>,
        style: &RoadStyle,
        terrain: &impl Terrain,
    ) -> Result<Self, RoadError> {
        let length = centreline.length();
        let n = ((length / 0.25).ceil() as usize).clamp(2, MAX_PROFILE);
        let step = length / n as f32;
        let mut raw = Vec::with_capacity(n + 1);
        for k in 0..=n {
            let s = k as f32 * step;
            let c = centreline.position_at_distance(s);
            let normal = centreline.normal_at_distance(s);
            let half = 0.5 * style.width.at(s);
            // A width that f32 cannot resolve next to the coordinates would
            // collapse every cross-section to a point.
            if !(half > 1e-5 * (1.0 + c.abs().max_element())) {
                return Err(RoadError::BadWidth);
            }
            for p in [c, c + normal * half, c - normal * half] {
                if !terrain.contains(p.x, p.y) || !p.is_finite() {
                    return Err(RoadError::OutsideTerrain { distance: s });
                }
            }
            let h = terrain.height(c.x, c.y);
            if !h.is_finite() {
                return Err(RoadError::NonFiniteTerrain);
            }
            raw.push(f64::from(h));
        }
        let closed = centreline.is_closed();
        let half_window = if step > 0.0 {
            ((0.5 * style.height_smoothing / step).round() as usize).min(n)
        } else {
            0
        };
        let limit = curvature_limit(style, terrain);
        Ok(Self {
            heights: smooth_to_limit(&raw, half_window, closed, step, limit),
            step,
            closed,
        })
    }

    /// The smoothed height at arc length `s`, continued past the ends of
    /// an open road along its end slopes (beds the road's ends in without a
    /// kink); closed roads wrap.
    pub(crate) fn at_extended(&self, s: f32) -> f32 {
        let n = self.heights.len().saturating_sub(1);
        if self.closed || n == 0 || !(self.step > 0.0) || s.is_nan() {
            return self.at(s);
        }
        let total = n as f32 * self.step;
        let end = |k0: usize, k1: usize, h: f32, ds: f32| {
            let slope = (self.heights[k1] - self.heights[k0]) / self.step;
            h + slope * ds
        };
        if s < 0.0 {
            end(0, 1, self.heights[0], s)
        } else if s > total {
            end(n - 1, n, self.heights[n], s - total)
        } else {
            self.at(s)
        }
    }

    /// The smoothed height at arc length `s` (linear between samples;
    /// clamped on open roads, wrapped on closed ones).
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "s is wrapped or clamped into 0..=total first (NaN → 0), so the floor is a sample index, capped at n - 1"
    )]
    pub(crate) fn at(&self, s: f32) -> f32 {
        let n = self.heights.len().saturating_sub(1);
        if n == 0 || !(self.step > 0.0) {
            return self.heights.first().copied().unwrap_or(0.0);
        }
        let total = n as f32 * self.step;
        let s = if s.is_nan() { 0.0 } else { s };
        let s = if self.closed {
            s.rem_euclid(total)
        } else {
            s.clamp(0.0, total)
        };
        let x = s / self.step;
        let k = (x.floor() as usize).min(n - 1);
        let f = x - k as f32;
        let (a, b) = (self.heights[k], self.heights[k + 1]);
        a + (b - a) * f
    }
}

/// The most vertical curvature (1/m, i.e. 1 / the radius of the vertical
/// curve) a profile may have so that a bilinear grid of the terrain's
/// spacing `h` can carry the level road within its tolerance after
/// [`Road::flatten`](super::Road::flatten): a bilinear cell misses a surface
/// of curvature `c` by up to `c·h²/8`, and the mesh may itself leave the
/// profile by half the tolerance, so `c ≤ 3·tolerance / h²` leaves a margin.
/// `None` when the terrain does not say its spacing.
fn curvature_limit(style: &RoadStyle, terrain: &impl Terrain) -> Option<f64> {
    let h = f64::from(terrain.detail_spacing()?);
    let tol = f64::from(style.tolerance.max(1e-4));
    let c = 3.0 * tol / (h * h);
    (c.is_finite() && c > 0.0).then_some(c)
}

/// How many times the smoothing window may grow (by half each time) to
/// bring the profile under its curvature limit; the window also stops
/// growing at the profile's length.
const MAX_WIDENINGS: usize = 32;

/// The moving average of [`smooth`], its window widened until the largest
/// second difference of the result is within `limit` (1/m) — a road's
/// vertical curves, like real road design's minimum crest and sag radius.
fn smooth_to_limit(
    raw: &[f64],
    half: usize,
    closed: bool,
    step: f32,
    limit: Option<f64>,
) -> Vec<f32> {
    let mut half = half;
    let mut out = smooth(raw, half, closed);
    let Some(limit) = limit else {
        return out;
    };
    let step = f64::from(step);
    let widest = raw.len();
    for _ in 0..MAX_WIDENINGS {
        if max_curvature(&out, step) <= limit || half >= widest {
            break;
        }
        half = (half + half / 2 + 1).min(widest);
        out = smooth(raw, half, closed);
    }
    out
}

/// The largest |second difference| / step² of `heights`, 1/m.
fn max_curvature(heights: &[f32], step: f64) -> f64 {
    if !(step > 0.0) {
        return 0.0;
    }
    heights
        .windows(3)
        .map(|w| {
            let (a, b, c) = (f64::from(w[0]), f64::from(w[1]), f64::from(w[2]));
            ((a - 2.0 * b + c) / (step * step)).abs()
        })
        .fold(0.0, f64::max)
}

/// A moving average over `2·half + 1` samples: wrapped on closed loops
/// (where the last sample repeats the first); on open roads the samples are
/// continued past each end by point reflection through the end sample, so
/// the average keeps the end height and a straight grade unchanged and adds
/// no bend at the ends.
#[expect(
    clippy::cast_possible_truncation,
    clippy::cast_possible_wrap,
    clippy::cast_sign_loss,
    reason = "at most MAX_PROFILE + 1 samples, so counts and indices convert to isize, and an index goes back to usize only where it is non-negative; f64 → f32 rounds averages of f32 heights (a reflection past an open end leaves f32 only for heights near f32::MAX, where ±inf is the rounding)"
)]
fn smooth(raw: &[f64], half: usize, closed: bool) -> Vec<f32> {
    let n = raw.len();
    if half == 0 || n < 3 {
        return raw.iter().map(|&h| h as f32).collect();
    }
    if closed {
        let m = n - 1; // distinct samples around the loop
        let half = half.min(m / 2);
        let mut out: Vec<f32> = (0..m)
            .map(|k| {
                let sum: f64 = (0..=2 * half).map(|d| raw[(k + m + d - half) % m]).sum();
                (sum / (2 * half + 1) as f64) as f32
            })
            .collect();
        out.push(out[0]);
        return out;
    }
    // Reflection beyond the ends reaches at most n − 1 samples out.
    let half = half.min(n - 1);
    let (first, last) = (raw[0], raw[n - 1]);
    let extended = |i: isize| -> f64 {
        let n = n as isize;
        if i < 0 {
            2.0 * first - raw[(-i) as usize]
        } else if i >= n {
            2.0 * last - raw[(2 * (n - 1) - i) as usize]
        } else {
            raw[i as usize]
        }
    };
    let h = half as isize;
    let mut prefix = Vec::with_capacity(n + 2 * half + 1);
    prefix.push(0.0f64);
    for i in -h..(n as isize + h) {
        let last = prefix.last().copied().unwrap_or(0.0);
        prefix.push(last + extended(i));
    }
    // prefix[j] sums extended(-h .. -h + j).
    (0..n)
        .map(|k| ((prefix[k + 2 * half + 1] - prefix[k]) / (2 * half + 1) as f64) as f32)
        .collect()
}
