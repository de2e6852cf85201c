//! temp probe
mod scene;
#[path = "../common/view.rs"]
mod view;
use diegetic::effects::{CanvasRef, render_cpu};
use diegetic::glam::{Vec2, Vec3};
use diegetic::{Crt, Size};
fn main() {
    let (cw, ch) = (320u32, 240u32);
    let mut canvas = vec![0u8; (cw * ch * 4) as usize];
    for y in 0..ch {
        for x in 0..cw {
            let i = ((y * cw + x) * 4) as usize;
            canvas[i] = (x * 255 / cw) as u8;
            canvas[i + 1] = (y * 255 / ch) as u8;
            canvas[i + 2] = if (x / 20 + y / 20) % 2 == 0 { 200 } else { 40 };
            canvas[i + 3] = 255;
        }
    }
    let crt = Crt::subtle();
    let frame = crt.frame(0.5, Size::new(cw as f32, ch as f32));
    let mut shown = vec![0u8; canvas.len()];
    render_cpu(
        &frame,
        CanvasRef::new(&canvas, cw, ch).unwrap(),
        &mut shown,
        cw,
        ch,
    )
    .unwrap();
    let screen = scene::screen().unwrap();
    let cab = scene::cabinet().unwrap();
    let mut objects = vec![view::Object {
        surface: &screen,
        material: view::Material::Screen(view::Texture {
            pixels: &shown,
            width: cw,
            height: ch,
        }),
    }];
    for (q, c) in &cab.quads {
        objects.push(view::Object {
            surface: q,
            material: view::Material::Matte(*c),
        });
    }
    for (q, c) in &cab.knobs {
        objects.push(view::Object {
            surface: q,
            material: view::Material::Matte(*c),
        });
    }
    let cam = view::Camera {
        eye: Vec3::new(0.45, 0.22, 1.3),
        target: Vec3::new(0.0, -0.03, 0.0),
        fov_y: 40f32.to_radians(),
    };
    let t = std::time::Instant::now();
    let img = view::render(
        &objects,
        &cam,
        &[view::Marker {
            position: Vec3::ZERO,
            color: [255, 40, 40],
            radius: 4.0,
        }],
        640,
        480,
        2,
    );
    println!("{:?}", t.elapsed());
    view::save_png(std::path::Path::new("target/tv_probe.png"), &img, 640, 480).unwrap();
    let _ = Vec2::ZERO;
}
