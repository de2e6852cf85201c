//! The orbit camera: yaw / pitch / distance around a target, a perspective
//! projection with wgpu's 0..1 depth, and rays through window pixels.
//!
//! World units are metres, window positions physical pixels with the origin
//! at the top-left corner (winit's cursor positions).

use diegetic::Ray;
use diegetic::glam::{Mat4, Vec2, Vec3, Vec4};

/// A camera orbiting `target`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Orbit {
    /// The point looked at, world units.
    pub target: Vec3,
    /// Rotation about +Y, radians (0 = looking down −Z from +Z).
    pub yaw: f32,
    /// Elevation, radians (positive = above the target).
    pub pitch: f32,
    /// Eye-to-target distance, world units.
    pub distance: f32,
    /// Vertical field of view, radians.
    pub fov_y: f32,
}

/// Closest and farthest distance the wheel dollies to, metres.
const DISTANCE_RANGE: (f32, f32) = (0.35, 6.0);
/// Pitch limit, radians: never straight up or down (the basis would flip).
const PITCH_LIMIT: f32 = 1.45;

impl Orbit {
    /// The camera that looks from `eye` at `target`.
    pub fn looking(eye: Vec3, target: Vec3, fov_y: f32) -> Self {
        let d = eye - target;
        let distance = d.length().max(1e-3);
        Self {
            target,
            yaw: d.x.atan2(d.z),
            pitch: (d.y / distance).clamp(-1.0, 1.0).asin(),
            distance,
            fov_y,
        }
    }

    /// Eye position, world units.
    pub fn eye(&self) -> Vec3 {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        self.target + Vec3::new(sy * cp, sp, cy * cp) * self.distance
    }

    /// Turns by a cursor drag of `delta` window pixels (right = orbit
    /// right, down = look from higher up).
    pub fn drag(&mut self, delta: Vec2) {
        self.yaw -= delta.x * 0.006;
        self.pitch = (self.pitch + delta.y * 0.006).clamp(-PITCH_LIMIT, PITCH_LIMIT);
    }

    /// Dollies by `lines` wheel notches (positive = closer).
    pub fn dolly(&mut self, lines: f32) {
        if lines.is_finite() {
            self.distance =
                (self.distance * 0.9f32.powf(lines)).clamp(DISTANCE_RANGE.0, DISTANCE_RANGE.1);
        }
    }

    /// World → view.
    pub fn view(&self) -> Mat4 {
        let eye = self.eye();
        let f = (self.target - eye).normalize_or(Vec3::NEG_Z);
        let s = f.cross(Vec3::Y).normalize_or(Vec3::X);
        let u = s.cross(f);
        Mat4::from_cols(
            Vec4::new(s.x, u.x, -f.x, 0.0),
            Vec4::new(s.y, u.y, -f.y, 0.0),
            Vec4::new(s.z, u.z, -f.z, 0.0),
            Vec4::new(-s.dot(eye), -u.dot(eye), f.dot(eye), 1.0),
        )
    }

    /// View → clip for a `size` (pixels) viewport, depth 0..1 (wgpu).
    pub fn projection(&self, size: Vec2) -> Mat4 {
        let aspect = (size.x / size.y.max(1.0)).max(1e-3);
        let (near, far) = (0.02, 40.0);
        let h = 1.0 / (self.fov_y * 0.5).tan();
        let r = far / (near - far);
        Mat4::from_cols(
            Vec4::new(h / aspect, 0.0, 0.0, 0.0),
            Vec4::new(0.0, h, 0.0, 0.0),
            Vec4::new(0.0, 0.0, r, -1.0),
            Vec4::new(0.0, 0.0, r * near, 0.0),
        )
    }

    /// World → clip.
    pub fn view_proj(&self, size: Vec2) -> Mat4 {
        self.projection(size) * self.view()
    }

    /// The ray from the eye through window position `p` (pixels) of a
    /// `size` viewport.
    pub fn ray(&self, p: Vec2, size: Vec2) -> Ray {
        let ndc = Vec2::new(
            2.0 * p.x / size.x.max(1.0) - 1.0,
            1.0 - 2.0 * p.y / size.y.max(1.0),
        );
        let inv = self.view_proj(size).inverse();
        let far = inv.project_point3(ndc.extend(1.0));
        let eye = self.eye();
        Ray::new(eye, far - eye)
    }
}
