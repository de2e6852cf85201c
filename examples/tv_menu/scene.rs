//! The old TV: a bulged CRT screen (the interactive surface) in a wooden
//! cabinet with two knobs, standing on a table. World units are metres; the
//! screen's apex is the origin and it faces +Z.

use diegetic::glam::{Mat4, Vec3};
use diegetic::{QuadSurface, ShapeError, SphereCapSurface};

/// Screen width and height on the projection plane, metres (4:3).
pub const SCREEN_W: f32 = 0.64;
/// See [`SCREEN_W`].
pub const SCREEN_H: f32 = 0.48;
/// How far the glass bulges in front of its corners, metres.
pub const BULGE: f32 = 0.05;

/// Everything but the screen, for the picture only (the panel owns the screen).
#[derive(Debug)]
pub struct Cabinet {
    /// Matte quads of the cabinet and the table.
    pub quads: Vec<(QuadSurface, Vec3)>,
    /// The knobs (small caps).
    pub knobs: Vec<(SphereCapSurface, Vec3)>,
}

/// The screen surface the panel hit-tests against.
pub fn screen() -> Result<SphereCapSurface, ShapeError> {
    SphereCapSurface::from_bulge(SCREEN_W, SCREEN_H, BULGE)
}

/// The cabinet around the screen.
pub fn cabinet() -> Result<Cabinet, ShapeError> {
    let wood = Vec3::new(0.20, 0.085, 0.035);
    let dark = Vec3::new(0.025, 0.022, 0.02);
    let table = Vec3::new(0.11, 0.075, 0.05);
    let front_z = -BULGE;
    let (w, h, depth) = (0.86, 0.70, 0.55);
    let cy = -0.045; // more cabinet below the screen, for the knobs
    let (top, bottom) = (cy + h / 2.0, cy - h / 2.0);
    let back_z = front_z - depth;
    let mid_z = front_z - depth / 2.0;
    let quads = vec![
        // Dark bezel right around the glass, then the wooden front.
        (
            QuadSurface::from_center(
                Vec3::new(0.0, 0.0, front_z + 0.002),
                Vec3::X,
                Vec3::Y,
                SCREEN_W + 0.05,
                SCREEN_H + 0.05,
            )?,
            dark,
        ),
        (
            QuadSurface::from_center(Vec3::new(0.0, cy, front_z), Vec3::X, Vec3::Y, w, h)?,
            wood,
        ),
        (
            QuadSurface::from_center(Vec3::new(0.0, top, mid_z), Vec3::X, Vec3::NEG_Z, w, depth)?,
            wood * 1.1,
        ),
        (
            QuadSurface::from_center(Vec3::new(0.0, bottom, mid_z), Vec3::X, Vec3::Z, w, depth)?,
            wood,
        ),
        (
            QuadSurface::from_center(
                Vec3::new(w / 2.0, cy, mid_z),
                Vec3::NEG_Z,
                Vec3::Y,
                depth,
                h,
            )?,
            wood * 0.9,
        ),
        (
            QuadSurface::from_center(Vec3::new(-w / 2.0, cy, mid_z), Vec3::Z, Vec3::Y, depth, h)?,
            wood * 0.9,
        ),
        (
            QuadSurface::from_center(Vec3::new(0.0, cy, back_z), Vec3::NEG_X, Vec3::Y, w, h)?,
            wood * 0.6,
        ),
        // The table top under the TV.
        (
            QuadSurface::from_center(
                Vec3::new(0.0, bottom - 0.001, -0.2),
                Vec3::X,
                Vec3::NEG_Z,
                3.0,
                1.6,
            )?,
            table,
        ),
    ];
    let knob = |x: f32| -> Result<(SphereCapSurface, Vec3), ShapeError> {
        let cap = SphereCapSurface::from_bulge(0.06, 0.06, 0.022)?.with_transform(
            Mat4::from_translation(Vec3::new(x, bottom + 0.055, front_z + 0.022)),
        )?;
        Ok((cap, Vec3::new(0.5, 0.45, 0.38)))
    };
    Ok(Cabinet {
        quads,
        knobs: vec![knob(0.25)?, knob(0.34)?],
    })
}
