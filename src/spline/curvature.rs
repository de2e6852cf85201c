//! Planar (texture-space) curvature and normals.

use glam::{DVec3, Vec2};

use super::bezier::CubicBezier;
use super::curve::Spline;
use super::segment::{Loc, segment_size};

/// Signed curvature of a 2D segment (z ignored) at `x`, with the zero-speed
/// fallback of [`Spline::curvature`].
fn segment_curvature(b: &CubicBezier<DVec3>, x: f64) -> f64 {
    let size = segment_size(b);
    if size.is_nan() || size <= 0.0 {
        return 0.0;
    }
    let tiny = 1e-9 * size;
    let mut xx = x;
    for h in [0.0, 1e-6, 1e-4, 1e-2] {
        xx = if x < 0.5 { x + h } else { x - h };
        if b.derivative(xx).truncate().length() > tiny {
            break;
        }
    }
    let d1 = b.derivative(xx).truncate();
    let d2 = b.second_derivative(xx).truncate();
    let speed = d1.length();
    if speed.is_nan() || speed <= tiny {
        return 0.0;
    }
    let k = d1.perp_dot(d2) / (speed * speed * speed);
    if k.is_finite() { k } else { 0.0 }
}

/// A curvature in f32, kept finite as documented: one beyond f32 (only a
/// curve far smaller than a unit, next to a cusp, gets there) saturates at
/// ±`f32::MAX` instead of becoming ±inf.
#[expect(
    clippy::cast_possible_truncation,
    reason = "f64 → f32 rounds to nearest; the clamp turns the ±inf of an overflow back into the largest finite value"
)]
fn to_f32_finite(k: f64) -> f32 {
    (k as f32).clamp(-f32::MAX, f32::MAX)
}

impl Spline<Vec2> {
    /// Signed curvature at parameter `t`, in 1 / units (1 / radius of the
    /// osculating circle; 0 on straight stretches).
    ///
    /// Positive means the curve turns toward [`normal`](Self::normal_at_distance),
    /// the tangent rotated by +90° (`(x, y) → (−y, x)`): counter-clockwise
    /// in y-up maths, which in texture space (y down) is a turn to the
    /// right, clockwise on screen. Where the curve stops (zero speed) the
    /// curvature just beside `t` is reported; it is always finite.
    pub fn curvature(&self, t: f32) -> f32 {
        let l = self.locate(t as f64);
        to_f32_finite(segment_curvature(&self.wide[l.seg], l.x))
    }

    /// Signed curvature at arc length `s` (see [`curvature`](Self::curvature)).
    pub fn curvature_at_distance(&self, s: f32) -> f32 {
        let l = self.loc_at_distance(s as f64);
        to_f32_finite(segment_curvature(&self.wide[l.seg], l.x))
    }

    /// Unit normal at arc length `s`: the unit tangent rotated by +90°,
    /// `(−ty, tx)` (to the left of travel in y-up maths, to the right on
    /// screen in texture space). Always unit length.
    pub fn normal_at_distance(&self, s: f32) -> Vec2 {
        self.normal_at(self.loc_at_distance(s as f64))
    }

    /// Unit normal at parameter `t` (see [`normal_at_distance`](Self::normal_at_distance)).
    pub fn normal(&self, t: f32) -> Vec2 {
        self.normal_at(self.locate(t as f64))
    }

    fn normal_at(&self, l: Loc) -> Vec2 {
        let t = self.unit_tangent(l).truncate();
        glam::DVec2::new(-t.y, t.x).as_vec2()
    }
}
