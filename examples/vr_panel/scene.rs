//! The VR room: a user standing on the floor with a curved settings panel
//! wrapped around them at arm's length. World units are metres, y up; the
//! user stands at the origin facing −Z.

use diegetic::glam::{Mat4, Vec2, Vec3};
use diegetic::{CylinderFacing, CylinderSurface, QuadSurface, ShapeError};

/// Radius of the panel's cylinder around the user, metres.
pub const RADIUS: f32 = 1.2;
/// Angle the panel spans around the user, degrees.
pub const ARC_DEG: f32 = 100.0;
/// Height of the panel, metres.
pub const HEIGHT: f32 = 0.6;
/// Height of the panel's centre above the floor, metres (a little below the
/// eyes, where a standing user looks comfortably).
pub const CENTER_Y: f32 = 1.45;

/// The head (eye) position: the origin of the gaze ray.
pub const HEAD: Vec3 = Vec3::new(0.0, 1.6, 0.0);
/// The left controller, held at the left of the body, forward and low.
pub const LEFT_HAND: Vec3 = Vec3::new(-0.24, 1.15, -0.32);
/// The right controller.
pub const RIGHT_HAND: Vec3 = Vec3::new(0.24, 1.15, -0.32);

/// Texels per metre of panel: the canvas is the panel's unrolled size at
/// this density.
const TEXELS_PER_METRE: f32 = 640.0;

/// Canvas size in texels: the arc length by the height, at
/// [`TEXELS_PER_METRE`], so texels are square on the panel.
pub fn canvas_size() -> (u32, u32) {
    let arc = RADIUS * ARC_DEG.to_radians();
    (
        (arc * TEXELS_PER_METRE).round() as u32,
        (HEIGHT * TEXELS_PER_METRE).round() as u32,
    )
}

fn placement() -> Mat4 {
    // The cylinder's axis runs through the user, so every point of the panel
    // is at the same distance from the head.
    Mat4::from_translation(Vec3::new(0.0, CENTER_Y, 0.0))
}

/// The panel surface: the inside of the cylinder, front side only (the user
/// never sees its back).
pub fn panel_surface() -> Result<CylinderSurface, ShapeError> {
    CylinderSurface::new(RADIUS, ARC_DEG.to_radians(), HEIGHT, CylinderFacing::Inward)?
        .with_hit_faces(diegetic::HitFaces::FrontOnly)
        .with_transform(placement())
}

/// The world point at `uv` of the panel's cylinder — also for UVs outside
/// `[0,1]²`, where the panel does not extend: aim points past its edge.
/// Same parameterization as [`CylinderSurface`] (Inward).
pub fn cylinder_point(uv: Vec2) -> Vec3 {
    let phi = (uv.x - 0.5) * ARC_DEG.to_radians();
    let local = Vec3::new(
        RADIUS * phi.sin(),
        (0.5 - uv.y) * HEIGHT,
        -RADIUS * phi.cos(),
    );
    placement().transform_point3(local)
}

/// The floor, for the picture only, with its linear RGB colour.
pub fn floor() -> Result<(QuadSurface, Vec3), ShapeError> {
    let quad = QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::NEG_Z, 60.0, 60.0)?;
    Ok((quad, Vec3::new(0.018, 0.02, 0.026)))
}
