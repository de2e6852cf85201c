//! End-to-end: rays aimed at widgets on curved and transformed surfaces click
//! exactly those widgets, and rays just either side of a shared edge land on
//! that side.
//!
//! The aim is computed independently of the panel's mapping code: texel → uv
//! (`texel / canvas`) → `SurfaceRaycaster::locate` → a camera in front of the
//! point along its normal, tilted sideways so rays are oblique.

use crate::panel_support;

use diegetic::glam::{EulerRot, Mat4, Quat, Vec2, Vec3};
use diegetic::panel::{Contact, Panel};
use diegetic::{
    CylinderFacing, CylinderSurface, MeshSurface, PointerId, PointerInput, Size, SphereCapSurface,
    SurfaceRaycaster,
};
use panel_support::{button_grid, click, locate_texel, ray_to};

const CANVAS: Size = Size::new(480.0, 360.0);
/// How far either side of an edge the edge rays aim, texels.
const EDGE_EPS: f32 = 0.05;

fn sphere_cap() -> SphereCapSurface {
    let model = Mat4::from_rotation_translation(
        Quat::from_euler(EulerRot::YXZ, 0.4, -0.2, 0.1),
        Vec3::new(1.0, 1.5, -2.0),
    );
    SphereCapSurface::from_bulge(1.6, 1.2, 0.35)
        .and_then(|s| s.with_transform(model))
        .expect("valid cap")
}

fn cylinder() -> CylinderSurface {
    let model =
        Mat4::from_rotation_translation(Quat::from_rotation_y(0.7), Vec3::new(0.0, 1.6, 0.5));
    CylinderSurface::new(1.5, 1.4, 1.0, CylinderFacing::Inward)
        .and_then(|c| c.with_transform(model))
        .expect("valid cylinder")
}

/// An S-bent strip, 48×8 quads, placed with rotation + translation +
/// non-uniform scale.
fn bent_mesh() -> MeshSurface {
    let (su, sv) = (48u32, 8u32);
    let mut positions = Vec::new();
    let mut uvs = Vec::new();
    for j in 0..=sv {
        for i in 0..=su {
            let uv = Vec2::new(i as f32 / su as f32, j as f32 / sv as f32);
            let z = 0.25 * (std::f32::consts::TAU * uv.x).sin();
            positions.push(Vec3::new((uv.x - 0.5) * 2.0, 0.5 - uv.y, z));
            uvs.push(uv);
        }
    }
    let row = su + 1;
    let mut indices = Vec::new();
    for j in 0..sv {
        for i in 0..su {
            let p00 = j * row + i;
            let (p10, p01) = (p00 + 1, p00 + row);
            // Counter-clockwise seen from +z (the front: dpdv × dpdu).
            indices.extend_from_slice(&[p00, p01, p10, p10, p01, p00 + row + 1]);
        }
    }
    let model = Mat4::from_scale_rotation_translation(
        Vec3::new(1.5, 0.8, 1.2),
        Quat::from_euler(EulerRot::XYZ, 0.3, -0.8, 0.2),
        Vec3::new(-2.0, 1.0, -3.0),
    );
    MeshSurface::new(&positions, &uvs, &indices)
        .and_then(|m| m.with_transform(model))
        .expect("valid mesh")
}

/// Returns the largest texel error seen at widget centres.
fn widgets_are_hit_exactly(name: &str, surface: Box<dyn SurfaceRaycaster + Send>) -> f32 {
    let (ui, ids, rects) = button_grid(CANVAS, 4, 3, None);
    let mut panel = Panel::from_boxed(ui, surface);
    let p = PointerId::RIGHT_HAND;
    let mut max_err = 0.0f32;

    for (i, (id, rect)) in ids.iter().zip(&rects).enumerate() {
        let centre = rect.center();
        let point = locate_texel(panel.surface(), CANVAS, centre);
        let ray = ray_to(&point, 1.5, 0.3);
        let out = panel.pointer_ray(p, &ray, PointerInput::Move);
        assert_eq!(out.contact, Contact::Canvas, "{name}: button {i}");
        let texel = out.texel.expect("a texel on the canvas");
        max_err = max_err.max(texel.distance(centre));
        assert_eq!(out.hovered, Some(*id), "{name}: button {i} hovered");
        assert_eq!(
            click(&mut panel, p, &ray),
            vec![*id],
            "{name}: button {i} clicked"
        );
    }

    // Every shared edge, at three places along it, from both sides.
    let mut edges = 0;
    for (a, ra) in rects.iter().enumerate() {
        for (b, rb) in rects.iter().enumerate() {
            let vertical_edge = ra.max.x == rb.min.x && ra.min.y == rb.min.y;
            let horizontal_edge = ra.max.y == rb.min.y && ra.min.x == rb.min.x;
            if !vertical_edge && !horizontal_edge {
                continue;
            }
            for f in [0.25f32, 0.5, 0.75] {
                let (on_edge, across) = if vertical_edge {
                    (Vec2::new(ra.max.x, ra.min.y + f * ra.height()), Vec2::X)
                } else {
                    (Vec2::new(ra.min.x + f * ra.width(), ra.max.y), Vec2::Y)
                };
                for (texel, want) in [
                    (on_edge - across * EDGE_EPS, ids[a]),
                    (on_edge + across * EDGE_EPS, ids[b]),
                ] {
                    let ray = ray_to(&locate_texel(panel.surface(), CANVAS, texel), 1.5, -0.4);
                    let out = panel.pointer_ray(p, &ray, PointerInput::Move);
                    assert_eq!(
                        out.hovered,
                        Some(want),
                        "{name}: edge between {a} and {b} at {texel:?} (got texel {:?})",
                        out.texel
                    );
                    edges += 1;
                }
            }
        }
    }
    assert_eq!(
        edges,
        (3 * 3 + 4 * 2) * 3 * 2,
        "{name}: every shared edge tested"
    );
    eprintln!("{name}: max centre error {max_err} texels");
    max_err
}

#[test]
fn sphere_cap_rays_click_the_widgets_they_aim_at() {
    let err = widgets_are_hit_exactly("sphere cap", Box::new(sphere_cap()));
    assert!(err < 0.01, "centre error {err} texels");
}

#[test]
fn cylinder_rays_click_the_widgets_they_aim_at() {
    let err = widgets_are_hit_exactly("cylinder", Box::new(cylinder()));
    assert!(err < 0.01, "centre error {err} texels");
}

#[test]
fn transformed_mesh_rays_click_the_widgets_they_aim_at() {
    let err = widgets_are_hit_exactly("bent mesh", Box::new(bent_mesh()));
    assert!(err < 0.01, "centre error {err} texels");
}

#[test]
fn texel_to_world_returns_the_point_rays_hit() {
    for (name, surface) in [
        (
            "sphere cap",
            Box::new(sphere_cap()) as Box<dyn SurfaceRaycaster + Send>,
        ),
        ("cylinder", Box::new(cylinder())),
        ("bent mesh", Box::new(bent_mesh())),
    ] {
        let (ui, ids, _) = button_grid(CANVAS, 4, 3, None);
        let mut panel = Panel::from_boxed(ui, surface);
        for id in ids {
            let anchor = panel.widget_to_world(id).expect("widget on the surface");
            // A host putting a cursor dot there, then pointing at the dot:
            let out = panel.pointer_ray(
                PointerId::MOUSE,
                &ray_to(&anchor, 2.0, 0.0),
                PointerInput::Move,
            );
            assert_eq!(out.hovered, Some(id), "{name}");
            let hit = out.hit.expect("hit");
            assert!(hit.position.distance(anchor.position) < 1e-4, "{name}");
            // Widget centres can sit on a mesh edge, where the flat-shaded
            // normals of the two triangles differ slightly.
            assert!(hit.normal.dot(anchor.normal) > 0.99, "{name}");
        }
    }
}
