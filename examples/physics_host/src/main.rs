//! A `SurfaceRaycaster` over a physics engine's triangle mesh (parry3d's
//! `TriMesh`, the collider Rapier uses) with its own UV buffer — what a host
//! with its own physics writes — checked by the conformance kit and driving a
//! panel, a drag past the edge of the curved screen included.
//!
//! The recipe:
//! - `cast`: let the engine find the triangle and the point, turn the point
//!   into barycentrics ([`triangle_barycentric`]) and fill the whole hit with
//!   [`triangle_hit`] (UV, normal, `dpdu`/`dpdv`, distance in world units);
//! - `locate`: a [`UvIndex`] built once from the UV and index buffers;
//! - `diegetic::testing::check_raycaster` in the host's test suite.
//!
//! Run with `cargo run -p diegetic-physics-host`.

use diegetic::glam::{Quat, Vec2, Vec3};
use diegetic::surface::{UvIndex, triangle_barycentric, triangle_hit};
use diegetic::testing::{CheckOptions, check_raycaster};
use diegetic::{
    Action, Contact, CylinderFacing, CylinderSurface, Panel, PointerButton, PointerId,
    PointerInput, Ray, Size, SurfaceHit, SurfacePoint, SurfaceRaycaster, Ui,
};
use diegetic_widgets::Slider;
use parry3d::query::RayCast;

/// The engine's collider plus the render mesh's UVs, world space.
#[derive(Debug)]
pub struct ParrySurface {
    collider: parry3d::shape::TriMesh,
    positions: Vec<Vec3>,
    uvs: Vec<Vec2>,
    triangles: Vec<[u32; 3]>,
    uv_index: UvIndex,
}

impl ParrySurface {
    /// From the render mesh's buffers: positions (world space), one UV per
    /// position, three indices per triangle.
    pub fn new(positions: Vec<Vec3>, uvs: Vec<Vec2>, indices: &[u32]) -> Result<Self, String> {
        let uv_index = UvIndex::new(&uvs, indices).map_err(|e| e.to_string())?;
        let triangles: Vec<[u32; 3]> = indices
            .chunks_exact(3)
            .map(|c| [c[0], c[1], c[2]])
            .collect();
        let vertices = positions.iter().map(|p| to_parry(*p)).collect();
        let collider = parry3d::shape::TriMesh::new(vertices, triangles.clone())
            .map_err(|e| format!("parry3d rejected the mesh: {e:?}"))?;
        Ok(Self {
            collider,
            positions,
            uvs,
            triangles,
            uv_index,
        })
    }
}

fn to_parry(v: Vec3) -> parry3d::math::Vector {
    parry3d::math::Vector::new(v.x, v.y, v.z)
}

impl SurfaceRaycaster for ParrySurface {
    fn cast(&self, ray: &Ray) -> Option<SurfaceHit> {
        // An invalid ray (NaN from a lost tracker) would reach parry as NaN.
        if !ray.is_valid() {
            return None;
        }
        let engine_ray =
            parry3d::query::Ray::new(to_parry(ray.origin()), to_parry(ray.direction()));
        let found = self
            .collider
            .cast_local_ray_and_get_normal(&engine_ray, f32::MAX, false)?;
        let triangle = found.subshape;
        let ids = *self.triangles.get(triangle as usize)?;
        let corners = ids.map(|i| self.positions[i as usize]);
        let uvs = ids.map(|i| self.uvs[i as usize]);
        let weights = triangle_barycentric(corners, ray.at(found.time_of_impact))?;
        let mut hit = triangle_hit(corners, uvs, weights, ray)?;
        hit.triangle = Some(triangle);
        Some(hit)
    }

    fn locate(&self, uv: Vec2) -> Option<SurfacePoint> {
        self.uv_index.locate(uv, &self.positions)
    }
}

/// What the scripted session saw.
#[derive(Debug)]
pub struct Summary {
    /// The conformance report, printed.
    pub report: String,
    /// Slider value and contact after each move of the drag.
    pub drag: Vec<(f32, Contact)>,
}

/// A curved screen wrapped around the viewer: 1.2 rad of a radius-2 cylinder,
/// 0.6 high, seen from its axis.
pub fn screen() -> Result<ParrySurface, String> {
    let shape =
        CylinderSurface::new(2.0, 1.2, 0.6, CylinderFacing::Inward).map_err(|e| e.to_string())?;
    let (positions, uvs, indices) = shape.tessellate(32);
    ParrySurface::new(positions, uvs, &indices)
}

/// Checks the surface with the kit, then drags a slider across the screen
/// and past both of its edges.
pub fn run() -> Result<Summary, String> {
    let surface = screen()?;
    let report = check_raycaster(&surface, &CheckOptions::default());
    if !report.is_ok() {
        return Err(format!(
            "the raycaster fails the conformance kit:\n{report}"
        ));
    }

    let mut ui = Ui::new(Size::new(512.0, 128.0));
    ui.set_root(Slider::new(0.0..=1.0).with_value(0.5));
    let mut panel = Panel::new(ui, surface);
    panel.update();

    // The viewer at the cylinder's axis turns their hand by `yaw` radians
    // (positive: to the right); the screen spans ±0.6 rad.
    let hand = PointerId::RIGHT_HAND;
    let aim = |yaw: f32| Ray::new(Vec3::ZERO, Quat::from_rotation_y(-yaw) * -Vec3::Z);
    let down = panel.pointer_ray(hand, &aim(0.0), PointerInput::Down(PointerButton::Primary));
    if down.contact != Contact::Canvas {
        return Err(format!("the press missed the screen: {down:?}"));
    }
    let mut value = 0.5;
    let mut drag = Vec::new();
    // Right past the edge, back across the screen, left past the other edge.
    let yaws = (1..=10)
        .map(|i| 0.08 * i as f32)
        .chain((0..=20).map(|i| 0.8 - 0.08 * i as f32));
    for yaw in yaws {
        let out = panel.pointer_ray(hand, &aim(yaw), PointerInput::Move);
        for a in panel.ui_mut().drain_actions() {
            if let Action::ValueChanged(v) = a.action {
                value = v;
            }
        }
        drag.push((value, out.contact));
    }
    panel.pointer_ray(hand, &aim(-0.8), PointerInput::Up(PointerButton::Primary));

    let past = drag.iter().filter(|(_, c)| *c == Contact::PastEdge).count();
    let held = drag.iter().filter(|(_, c)| *c == Contact::Held).count();
    let max = drag.iter().map(|d| d.0).fold(0.0, f32::max);
    let last = drag.last().map_or(f32::NAN, |d| d.0);
    if past < 6 || held > 0 || max != 1.0 || last != 0.0 {
        return Err(format!(
            "the drag did not follow past the edges ({past} past the edge, {held} held, \
             max {max}, last {last}): {drag:?}"
        ));
    }
    Ok(Summary {
        report: report.to_string(),
        drag,
    })
}

fn main() {
    match run() {
        Ok(summary) => {
            print!("{}", summary.report);
            for (value, contact) in &summary.drag {
                println!("slider {value:.3}  {contact:?}");
            }
        }
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1);
        }
    }
}
