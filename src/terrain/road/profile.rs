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
    pub(crate) fn sample(
        centreline: &Spline<Vec2>,
        style: &RoadStyle,
        terrain: &impl Terrain,
    ) -> Result<Profile, RoadError> {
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
        Ok(Profile {
            heights: smooth(&raw, half_window, closed),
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

/// A moving average over `2·half + 1` samples (truncated at open ends,
/// wrapped on closed loops, where the last sample repeats the first).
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
    let mut prefix = Vec::with_capacity(n + 1);
    prefix.push(0.0f64);
    for &h in raw {
        let last = prefix.last().copied().unwrap_or(0.0);
        prefix.push(last + h);
    }
    (0..n)
        .map(|k| {
            let lo = k.saturating_sub(half);
            let hi = (k + half).min(n - 1);
            ((prefix[hi + 1] - prefix[lo]) / (hi - lo + 1) as f64) as f32
        })
        .collect()
}
