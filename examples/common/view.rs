//! A tiny software ray tracer for the examples: it casts one ray per sample
//! through the same [`SurfaceRaycaster`]s that the panels hit-test with, so
//! the picture shows exactly the surface that receives the clicks.
//!
//! World units are metres; the camera looks down its own −Z like OpenGL.

use diegetic::glam::{Vec2, Vec3};
use diegetic::{Ray, SurfaceRaycaster};

/// A pinhole camera.
pub struct Camera {
    /// Eye position, world units.
    pub eye: Vec3,
    /// The point the camera looks at, world units.
    pub target: Vec3,
    /// Vertical field of view, radians.
    pub fov_y: f32,
}

impl Camera {
    fn basis(&self) -> (Vec3, Vec3, Vec3) {
        let forward = (self.target - self.eye).normalize_or(Vec3::NEG_Z);
        let right = forward.cross(Vec3::Y).normalize_or(Vec3::X);
        let up = right.cross(forward);
        (forward, right, up)
    }

    /// The ray through image position `(px, py)` (pixels, origin top-left) of
    /// a `width × height` image.
    pub fn ray(&self, px: f32, py: f32, width: u32, height: u32) -> Ray {
        let (forward, right, up) = self.basis();
        let aspect = width as f32 / height.max(1) as f32;
        let t = (self.fov_y * 0.5).tan();
        let x = (2.0 * px / width as f32 - 1.0) * t * aspect;
        let y = (1.0 - 2.0 * py / height as f32) * t;
        Ray::new(self.eye, forward + right * x + up * y)
    }

    /// The ray from the eye through the world point `p`.
    pub fn ray_to(&self, p: Vec3) -> Ray {
        Ray::new(self.eye, p - self.eye)
    }

    /// Projects a world point to image pixels, `None` behind the camera.
    pub fn project(&self, p: Vec3, width: u32, height: u32) -> Option<Vec2> {
        let (forward, right, up) = self.basis();
        let d = p - self.eye;
        let z = d.dot(forward);
        if z <= 1e-6 {
            return None;
        }
        let aspect = width as f32 / height.max(1) as f32;
        let t = (self.fov_y * 0.5).tan();
        let x = d.dot(right) / (z * t * aspect);
        let y = d.dot(up) / (z * t);
        Some(Vec2::new(
            (x + 1.0) * 0.5 * width as f32,
            (1.0 - y) * 0.5 * height as f32,
        ))
    }
}

/// An RGBA8 image (straight alpha is irrelevant here: everything is opaque).
pub struct Texture<'a> {
    /// Row-major RGBA8 pixels, stride `width * 4`.
    pub pixels: &'a [u8],
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
}

impl Texture<'_> {
    /// Bilinear sample at `uv` (top-left origin), linear RGB in 0..1.
    fn sample(&self, uv: Vec2) -> Vec3 {
        if self.width == 0 || self.height == 0 {
            return Vec3::ZERO;
        }
        let x = (uv.x * self.width as f32 - 0.5).clamp(0.0, (self.width - 1) as f32);
        let y = (uv.y * self.height as f32 - 0.5).clamp(0.0, (self.height - 1) as f32);
        let (x0, y0) = (x.floor() as u32, y.floor() as u32);
        let (x1, y1) = ((x0 + 1).min(self.width - 1), (y0 + 1).min(self.height - 1));
        let (fx, fy) = (x - x0 as f32, y - y0 as f32);
        let px = |x: u32, y: u32| {
            let i = ((y * self.width + x) * 4) as usize;
            self.pixels
                .get(i..i + 3)
                .map(|p| Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32) / 255.0)
                .unwrap_or(Vec3::ZERO)
        };
        let top = px(x0, y0).lerp(px(x1, y0), fx);
        let bottom = px(x0, y1).lerp(px(x1, y1), fx);
        srgb_to_linear(top.lerp(bottom, fy))
    }
}

fn srgb_to_linear(c: Vec3) -> Vec3 {
    c.map(|v| {
        if v <= 0.04045 {
            v / 12.92
        } else {
            ((v + 0.055) / 1.055).powf(2.4)
        }
    })
}

fn linear_to_srgb_u8(v: f32) -> u8 {
    let v = v.clamp(0.0, 1.0);
    let s = if v <= 0.003_130_8 {
        v * 12.92
    } else {
        1.055 * v.powf(1.0 / 2.4) - 0.055
    };
    (s * 255.0 + 0.5) as u8
}

/// How a surface looks.
pub enum Material<'a> {
    /// Diffuse plastic/wood of a linear RGB colour.
    Matte(Vec3),
    /// A glowing screen showing `texture` at the hit UV, under glass.
    Screen(Texture<'a>),
}

/// One object of the scene.
pub struct Object<'a> {
    /// Its geometry: the same raycaster the panel uses for input.
    pub surface: &'a dyn SurfaceRaycaster,
    /// Its look.
    pub material: Material<'a>,
}

/// A dot drawn on top of the picture at a world position (the pointer).
pub struct Marker {
    /// World position.
    pub position: Vec3,
    /// sRGB colour.
    pub color: [u8; 3],
    /// Radius in image pixels.
    pub radius: f32,
}

const LIGHT_DIR: Vec3 = Vec3::new(-0.4, 0.8, 0.6);

fn shade(objects: &[Object<'_>], ray: &Ray, py: f32, height: u32) -> Vec3 {
    let mut best: Option<(f32, usize, diegetic::SurfaceHit)> = None;
    for (i, o) in objects.iter().enumerate() {
        if let Some(hit) = o.surface.cast(ray) {
            if best.as_ref().is_none_or(|b| hit.distance < b.0) {
                best = Some((hit.distance, i, hit));
            }
        }
    }
    let Some((_, i, hit)) = best else {
        // A dim room: darker towards the floor.
        let t = py / height.max(1) as f32;
        return Vec3::new(0.030, 0.028, 0.035).lerp(Vec3::new(0.008, 0.007, 0.010), t);
    };
    let light = LIGHT_DIR.normalize();
    let mut n = hit.normal;
    if n.dot(ray.direction()) > 0.0 {
        n = -n;
    }
    match &objects[i].material {
        Material::Matte(albedo) => {
            let diffuse = n.dot(light).max(0.0);
            *albedo * (0.12 + 0.88 * diffuse)
        }
        Material::Screen(tex) => {
            let emitted = tex.sample(hit.uv);
            let r = ray.direction() - 2.0 * ray.direction().dot(n) * n;
            let spec = r.dot(light).max(0.0).powf(60.0) * 0.35;
            let sheen = (1.0 - n.dot(-ray.direction()).abs()).powf(3.0) * 0.05;
            emitted + Vec3::splat(spec + sheen)
        }
    }
}

/// Renders the scene seen by `camera` into an sRGB RGBA8 image of
/// `width × height` pixels, with `samples × samples` supersampling.
pub fn render(
    objects: &[Object<'_>],
    camera: &Camera,
    markers: &[Marker],
    width: u32,
    height: u32,
    samples: u32,
) -> Vec<u8> {
    let samples = samples.max(1);
    let mut out = vec![0u8; (width * height * 4) as usize];
    for y in 0..height {
        for x in 0..width {
            let mut acc = Vec3::ZERO;
            for sy in 0..samples {
                for sx in 0..samples {
                    let px = x as f32 + (sx as f32 + 0.5) / samples as f32;
                    let py = y as f32 + (sy as f32 + 0.5) / samples as f32;
                    acc += shade(objects, &camera.ray(px, py, width, height), py, height);
                }
            }
            let c = acc / (samples * samples) as f32;
            let i = ((y * width + x) * 4) as usize;
            out[i] = linear_to_srgb_u8(c.x);
            out[i + 1] = linear_to_srgb_u8(c.y);
            out[i + 2] = linear_to_srgb_u8(c.z);
            out[i + 3] = 255;
        }
    }
    for m in markers {
        let Some(c) = camera.project(m.position, width, height) else {
            continue;
        };
        let r = m.radius;
        let (x0, x1) = (
            (c.x - r - 1.0).max(0.0) as u32,
            (c.x + r + 1.0).min(width as f32) as u32,
        );
        let (y0, y1) = (
            (c.y - r - 1.0).max(0.0) as u32,
            (c.y + r + 1.0).min(height as f32) as u32,
        );
        for y in y0..y1 {
            for x in x0..x1 {
                let d = Vec2::new(x as f32 + 0.5, y as f32 + 0.5).distance(c);
                let a = (r + 0.5 - d).clamp(0.0, 1.0);
                let i = ((y * width + x) * 4) as usize;
                for k in 0..3 {
                    let v = out[i + k] as f32 * (1.0 - a) + m.color[k] as f32 * a;
                    out[i + k] = v as u8;
                }
            }
        }
    }
    out
}

/// Writes an RGBA8 image as a PNG.
pub fn save_png(
    path: &std::path::Path,
    rgba: &[u8],
    width: u32,
    height: u32,
) -> std::io::Result<()> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir)?;
    }
    let file = std::io::BufWriter::new(std::fs::File::create(path)?);
    let mut enc = png::Encoder::new(file, width, height);
    enc.set_color(png::ColorType::Rgba);
    enc.set_depth(png::BitDepth::Eight);
    let mut w = enc.write_header().map_err(std::io::Error::other)?;
    w.write_image_data(rgba).map_err(std::io::Error::other)?;
    Ok(())
}
