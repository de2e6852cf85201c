//! Roads on terrain (the paper's Figs. 6–7): a procedural height field, a
//! winding road laid along a spline, the terrain flattened under it, and the
//! road blended into the ground with `Lerp(base, detail, alpha)` (eq. 12),
//! and its name written beside it with the curved-text layout.
//!
//! `cargo run --release --example roads` writes `target/roads/top.png` (the
//! Fig. 7 view from above) and `target/roads/low.png` (a low camera along
//! the road), then clicks the road with a ray and prints where along and
//! across it the click landed.
//!
//! The pictures are ray traced through the same surfaces that hit testing
//! uses: the `HeightField` itself and the road's `RoadSurface`. World units
//! are metres.

#[allow(
    dead_code,
    reason = "shared with other binaries; this one uses a subset"
)]
#[path = "../common/view.rs"]
mod view;

use diegetic::glam::{Vec2, Vec3};
use diegetic::render::PaintScratch;
use diegetic::render::{PathTextOptions, StartOffset, TextAnchor};
use diegetic::spline::Spline;
use diegetic::terrain::{
    HeightField, Road, RoadHit, RoadMesh, RoadStyle, RoadSurface, Terrain, TerrainEdit, lerp_rgba8,
};
use diegetic::{Canvas, Color, Ray, SurfaceRaycaster, TextStyle, TextSystem};
use view::Camera;

/// Terrain size in samples and metres per sample.
const SIZE: u32 = 256;
const SPACING: f32 = 1.0;

fn hills() -> HeightField {
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    let mut noise = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 40) as f32 / (1u64 << 24) as f32 - 0.5
    };
    HeightField::from_fn(SIZE, SIZE, SPACING, Vec2::ZERO, |x, z| {
        9.0 * (x * 0.021).sin() * (z * 0.017 + 0.6).cos()
            + 3.5 * (x * 0.055 + z * 0.04).sin()
            + 1.2 * (x * 0.13).cos() * (z * 0.11).sin()
            + 0.15 * noise()
    })
    .unwrap_or_else(|e| panic!("terrain: {e}"))
}

/// The centreline's points, world (x, z) metres.
const POINTS: [Vec2; 8] = [
    Vec2::new(18.0, 40.0),
    Vec2::new(70.0, 60.0),
    Vec2::new(110.0, 120.0),
    Vec2::new(90.0, 175.0),
    Vec2::new(140.0, 215.0),
    Vec2::new(200.0, 190.0),
    Vec2::new(225.0, 120.0),
    Vec2::new(236.0, 30.0),
];

/// The centreline through [`POINTS`] scaled by `scale` (1: world metres;
/// texels per metre: the base texture's texture space, where x = world x and
/// y = world z).
fn centreline(scale: f32) -> Spline<Vec2> {
    let pts = POINTS.map(|p| p * scale);
    Spline::catmull_rom(
        &pts,
        diegetic::spline::CatmullRom::Centripetal,
        diegetic::spline::Closure::Open,
    )
    .unwrap_or_else(|e| panic!("spline: {e}"))
}

/// A small RGBA8 texture, sampled bilinearly with wrap-around.
struct Tex {
    w: u32,
    h: u32,
    px: Vec<u8>,
}

impl Tex {
    fn new(w: u32, h: u32, f: impl Fn(u32, u32) -> [u8; 3]) -> Self {
        let mut px = Vec::with_capacity((w * h * 4) as usize);
        for y in 0..h {
            for x in 0..w {
                let [r, g, b] = f(x, y);
                px.extend_from_slice(&[r, g, b, 255]);
            }
        }
        Self { w, h, px }
    }

    fn texel(&self, x: i64, y: i64) -> [f32; 4] {
        let (x, y) = (
            x.rem_euclid(self.w as i64) as u32,
            y.rem_euclid(self.h as i64) as u32,
        );
        let i = ((y * self.w + x) * 4) as usize;
        [0, 1, 2, 3].map(|k| f32::from(self.px[i + k]))
    }

    /// Bilinear at `uv` (texture repeats), RGBA8.
    fn sample(&self, uv: Vec2) -> [u8; 4] {
        let x = uv.x * self.w as f32 - 0.5;
        let y = uv.y * self.h as f32 - 0.5;
        let (x0, y0) = (x.floor(), y.floor());
        let (fx, fy) = (x - x0, y - y0);
        let (x0, y0) = (x0 as i64, y0 as i64);
        let mut out = [0u8; 4];
        let (a, b, c, d) = (
            self.texel(x0, y0),
            self.texel(x0 + 1, y0),
            self.texel(x0, y0 + 1),
            self.texel(x0 + 1, y0 + 1),
        );
        for k in 0..4 {
            let top = a[k] + (b[k] - a[k]) * fx;
            let bottom = c[k] + (d[k] - c[k]) * fx;
            out[k] = (top + (bottom - top) * fy).round().clamp(0.0, 255.0) as u8;
        }
        out
    }
}

fn hash(x: u32, y: u32) -> f32 {
    let mut h = x.wrapping_mul(0x8da6_b343) ^ y.wrapping_mul(0xd816_3841);
    h ^= h >> 13;
    h = h.wrapping_mul(0x85eb_ca6b);
    h ^= h >> 16;
    (h & 0xffff) as f32 / 65535.0
}

/// Texels per metre of the base texture (1024² over the 256 m field).
const BASE_TEXELS_PER_M: f32 = 4.0;

/// The terrain's base texture over the whole field: meadow with patches,
/// and the road's name written beside it along its centreline (the
/// curved-text layout on the same spline, in the texture's texel space).
fn base_texture(name: &str, half_width: f32) -> Tex {
    let size = (SIZE as f32 * SPACING * BASE_TEXELS_PER_M) as u32;
    let mut tex = Tex::new(size, size, |x, y| {
        let (fx, fy) = (x as f32 * 0.5, y as f32 * 0.5);
        let patch = ((fx * 0.045).sin() * (fy * 0.037).cos() * 0.5 + 0.5) * 0.6;
        let grain = hash(x, y) * 0.25;
        let g = 0.35 + 0.3 * patch + grain * 0.4;
        [
            (70.0 + 60.0 * patch + 40.0 * grain) as u8,
            (110.0 + 80.0 * g) as u8,
            (40.0 + 30.0 * grain) as u8,
        ]
    });
    let mut ts = TextSystem::new();
    let mut scratch = PaintScratch::new();
    let Ok(mut canvas) = Canvas::new(size, size) else {
        return tex;
    };
    let path = centreline(BASE_TEXELS_PER_M);
    let style = TextStyle::sized(9.0 * BASE_TEXELS_PER_M);
    // On the grass to the road's left, clear of its edge blend.
    let options = PathTextOptions::default()
        .with_start_offset(StartOffset::Fraction(0.6))
        .with_anchor(TextAnchor::Middle)
        .with_baseline_shift((half_width + 1.5) * BASE_TEXELS_PER_M);
    let layout = ts.layout_on_path(name, &style, &path, &options);
    canvas
        .painter(&mut ts, &mut scratch.masks)
        .draw_text_on_path(&layout, Vec2::ZERO, Color::rgba(250, 245, 225, 235));
    // Premultiplied "over" onto the meadow.
    for (dst, src) in tex
        .px
        .chunks_exact_mut(4)
        .zip(canvas.pixels().chunks_exact(4))
    {
        let a = f32::from(src[3]) / 255.0;
        for k in 0..3 {
            dst[k] = (f32::from(src[k]) + f32::from(dst[k]) * (1.0 - a))
                .round()
                .min(255.0) as u8;
        }
    }
    tex
}

/// The road's detail texture in road UVs: asphalt with kerb lines and a
/// dashed centre line; one repeat is 7 m long (the texture scale), as wide
/// as the road. The edge lines sit inside the blend's falloff, on the core.
fn detail_texture() -> Tex {
    Tex::new(256, 256, |x, y| {
        let grain = hash(x / 2 + 1000, y / 2) * 30.0;
        let asphalt = [58.0 + grain, 58.0 + grain, 62.0 + grain];
        let edge_line = (46..=51).contains(&x) || (204..=209).contains(&x);
        let centre = (125..=130).contains(&x) && y < 144;
        if edge_line || centre {
            [232, 228, 210]
        } else {
            asphalt.map(|c| c as u8)
        }
    })
}

struct Scene<'a> {
    field: &'a HeightField,
    road: &'a RoadSurface,
    mesh: &'a RoadMesh,
    base: Tex,
    detail: Tex,
}

impl Scene<'_> {
    /// The ground's base colour at world (x, z): the base texture at the
    /// field's UV there.
    fn ground(&self, x: f32, z: f32) -> [u8; 4] {
        let e = self.field.extent();
        self.base.sample(Vec2::new(x / e.x, z / e.y))
    }

    fn alpha(&self, hit: &RoadHit) -> f32 {
        let t = hit.hit.triangle.unwrap_or(0) as usize * 3;
        let w = hit.hit.barycentric;
        let a = |k: usize| self.mesh.alphas[self.mesh.indices[t + k] as usize];
        a(0) * w.x + a(1) * w.y + a(2) * w.z
    }

    fn shade(&self, ray: &Ray) -> Vec3 {
        let terrain = self.field.cast(ray);
        let road = self.road.cast_road(ray);
        let light = Vec3::new(-0.45, 0.8, 0.4).normalize();
        let lit = |c: [u8; 4], n: Vec3| {
            let rgb = Vec3::new(f32::from(c[0]), f32::from(c[1]), f32::from(c[2])) / 255.0;
            let rgb = rgb.powf(2.2);
            rgb * (0.25 + 0.75 * n.dot(light).max(0.0))
        };
        match (terrain, road) {
            (t, Some(r)) if t.is_none_or(|t| r.hit.distance <= t.distance + 0.05) => {
                // Eq. 12 on the road: Lerp(base, detail, alpha).
                let p = r.hit.position;
                let c = lerp_rgba8(
                    self.ground(p.x, p.z),
                    self.detail.sample(r.hit.uv),
                    self.alpha(&r),
                );
                lit(c, r.hit.normal)
            }
            (Some(t), _) => lit(self.ground(t.position.x, t.position.z), t.normal),
            _ => {
                let up = ray.direction().y.max(0.0);
                Vec3::new(0.45, 0.62, 0.85).lerp(Vec3::new(0.2, 0.35, 0.7), up)
            }
        }
    }

    fn render(&self, camera: &Camera, w: u32, h: u32, samples: u32) -> Vec<u8> {
        let mut out = vec![0u8; (w * h * 4) as usize];
        for y in 0..h {
            for x in 0..w {
                let mut acc = Vec3::ZERO;
                for sy in 0..samples {
                    for sx in 0..samples {
                        let px = x as f32 + (sx as f32 + 0.5) / samples as f32;
                        let py = y as f32 + (sy as f32 + 0.5) / samples as f32;
                        acc += self.shade(&camera.ray(px, py, w, h));
                    }
                }
                let c = (acc / (samples * samples) as f32).powf(1.0 / 2.2);
                let i = ((y * w + x) * 4) as usize;
                out[i..i + 4].copy_from_slice(&[
                    (c.x.clamp(0.0, 1.0) * 255.0 + 0.5) as u8,
                    (c.y.clamp(0.0, 1.0) * 255.0 + 0.5) as u8,
                    (c.z.clamp(0.0, 1.0) * 255.0 + 0.5) as u8,
                    255,
                ]);
            }
        }
        out
    }
}

fn main() {
    let original = hills();
    let mut style = RoadStyle::new(7.0).unwrap_or_else(|e| panic!("style: {e}"));
    style.edge_falloff = 1.2;
    style.lift = 0.03;
    style.texture_scale = 7.0;
    style.tolerance = 0.02;
    style.height_smoothing = 30.0;
    let road = Road::new(centreline(1.0), style, &original).unwrap_or_else(|e| panic!("road: {e}"));
    // Bed the road in: a flat band at road height, easing back over 8 m.
    let field = road.flatten(&original, &TerrainEdit::flatten(&original, 8.0));
    let mesh = road.mesh(&field).unwrap_or_else(|e| panic!("mesh: {e}"));
    let surface = mesh.surface().unwrap_or_else(|e| panic!("surface: {e}"));
    println!(
        "road: {:.1} m long, {} cross-sections x {} quads, {} triangles",
        road.length(),
        mesh.rows(),
        mesh.columns,
        mesh.indices.len() / 3
    );
    let scene = Scene {
        field: &field,
        road: &surface,
        mesh: &mesh,
        base: base_texture("Meadow Road", 3.5),
        detail: detail_texture(),
    };

    let out = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/roads");
    let top = Camera {
        eye: Vec3::new(128.0, 260.0, 300.0),
        target: Vec3::new(128.0, 0.0, 128.0),
        fov_y: 0.75,
    };
    let s = 0.62 * road.length();
    let at = road.centreline().position_at_distance(s);
    let dir = road.centreline().tangent_at_distance(s);
    let ahead = road.centreline().position_at_distance(s + 40.0);
    let eye = at - dir * 14.0 + road.centreline().normal_at_distance(s) * 1.5;
    let low = Camera {
        eye: Vec3::new(eye.x, field.height(eye.x, eye.y) + 2.2, eye.y),
        target: Vec3::new(ahead.x, field.height(ahead.x, ahead.y) + 0.5, ahead.y),
        fov_y: 0.9,
    };
    // `top_small.png` is the README's picture (docs/roads.png).
    for (name, camera, w, h) in [
        ("top", &top, 960, 640),
        ("low", &low, 960, 540),
        ("top_small", &top, 480, 320),
    ] {
        let px = scene.render(camera, w, h, 2);
        let path = out.join(format!("{name}.png"));
        view::save_png(&path, &px, w, h).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        println!("wrote {}", path.display());
    }

    // A click: the ray through the image point where the low camera sees a
    // spot 12 m ahead, 1.8 m right of the centreline (the right lane).
    let s_click = s + 12.0;
    let spot = road.centreline().position_at_distance(s_click)
        + road.centreline().normal_at_distance(s_click) * 1.8;
    let spot3 = Vec3::new(spot.x, field.height(spot.x, spot.y), spot.y);
    let pixel = low
        .project(spot3, 960, 540)
        .unwrap_or(Vec2::new(480.0, 300.0));
    let ray = low.ray(pixel.x, pixel.y, 960, 540);
    match surface.cast_road(&ray) {
        Some(hit) => println!(
            "click at pixel ({:.0}, {:.0}) of low.png: {:.2} m along the road, {:+.2} m across ({} lane), {:.1} m away",
            pixel.x,
            pixel.y,
            hit.along,
            hit.across,
            if hit.across > 0.0 { "right" } else { "left" },
            hit.hit.distance
        ),
        None => println!(
            "click at pixel ({:.0}, {:.0}) missed the road",
            pixel.x, pixel.y
        ),
    }
}
