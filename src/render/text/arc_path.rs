//! A circular arc (or full circle) as a [`TextPath`]: labels around dials
//! and gauges.

use std::f32::consts::TAU;

use glam::Vec2;

use super::on_path::TextPath;

/// A circular arc in texture space (texels, y down). Angles are radians
/// from the +x axis, increasing **clockwise on screen** (the y-down
/// convention); `-π/2` is the top of the circle.
///
/// With a positive sweep the arc runs clockwise on screen, so text on its
/// left side (the default) stands outside the circle, upright across the
/// top; with a negative sweep it runs counter-clockwise and left-side text
/// stands inside, upright across the bottom. A sweep of `±2π` or more is a
/// closed circle.
///
/// ```
/// use diegetic::glam::Vec2;
/// use diegetic::render::{ArcPath, TextPath};
///
/// // Across the top of a dial of radius 50, from 10 o'clock to 2 o'clock.
/// let top = ArcPath::new(Vec2::new(60.0, 60.0), 50.0, (-150f32).to_radians(), 120f32.to_radians());
/// let (p, t) = top.point_and_tangent(top.length() / 2.0);
/// assert!(p.abs_diff_eq(Vec2::new(60.0, 10.0), 1e-3));
/// assert!(t.abs_diff_eq(Vec2::X, 1e-5));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArcPath {
    /// Centre, texels.
    pub center: Vec2,
    /// Radius, texels (non-finite or non-positive: an empty path).
    pub radius: f32,
    /// Angle where the arc starts, radians.
    pub start_angle: f32,
    /// Signed angle swept, radians (positive: clockwise on screen).
    pub sweep: f32,
}

impl ArcPath {
    /// An arc of `radius` texels around `center` from `start_angle` through `sweep` radians.
    pub fn new(center: Vec2, radius: f32, start_angle: f32, sweep: f32) -> Self {
        Self {
            center,
            radius,
            start_angle,
            sweep,
        }
    }

    /// A full circle, clockwise on screen from `start_angle`.
    pub fn circle(center: Vec2, radius: f32, start_angle: f32) -> Self {
        Self::new(center, radius, start_angle, TAU)
    }

    fn valid(&self) -> bool {
        self.center.is_finite()
            && self.radius.is_finite()
            && self.radius > 0.0
            && self.start_angle.is_finite()
            && self.sweep.is_finite()
            && self.sweep != 0.0
    }

    fn sign(&self) -> f32 {
        if self.sweep < 0.0 { -1.0 } else { 1.0 }
    }
}

impl TextPath for ArcPath {
    fn length(&self) -> f32 {
        if self.valid() {
            self.sweep.abs().min(TAU) * self.radius
        } else {
            0.0
        }
    }

    fn is_closed(&self) -> bool {
        self.sweep.abs() >= TAU
    }

    fn point_and_tangent(&self, s: f32) -> (Vec2, Vec2) {
        let a = self.start_angle + self.sign() * s / self.radius;
        let (sin, cos) = a.sin_cos();
        (
            self.center + self.radius * Vec2::new(cos, sin),
            self.sign() * Vec2::new(-sin, cos),
        )
    }

    fn curvature_at_distance(&self, _s: f32) -> f32 {
        self.sign() / self.radius
    }
}
