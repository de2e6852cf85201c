//! What a host sees and can feed: physics hits and UVs instead of rays, the
//! canvas placement in UV space (atlas rect, v-flip), per-pointer options,
//! texture size and the redraw flag.

use crate::panel_support;

use diegetic::glam::{Mat4, Quat, Vec2, Vec3};
use diegetic::panel::{Contact, Panel};
use diegetic::{
    CylinderFacing, CylinderSurface, MeshSurface, PointerButton, PointerId, PointerInput,
    PointerOptions, QuadSurface, Ray, Rect, Size, SurfaceRaycaster,
};
use panel_support::{boxes_at, button_grid, clicked, ray_to};

const DOWN: PointerInput = PointerInput::Down(PointerButton::Primary);
const UP: PointerInput = PointerInput::Up(PointerButton::Primary);

/// A tessellated cylinder placed with rotation + translation + scale.
fn mesh() -> MeshSurface {
    let cyl = CylinderSurface::new(2.0, 1.5, 1.2, CylinderFacing::Outward).expect("cylinder");
    let (positions, uvs, indices) = cyl.tessellate(64);
    let model = Mat4::from_scale_rotation_translation(
        Vec3::new(0.9, 1.3, 1.1),
        Quat::from_rotation_x(0.3),
        Vec3::new(1.0, 0.0, -2.0),
    );
    MeshSurface::new(&positions, &uvs, &indices)
        .and_then(|m| m.with_transform(model))
        .expect("mesh")
}

#[test]
fn physics_hits_and_uvs_feed_the_same_as_rays() {
    let canvas = Size::new(400.0, 300.0);
    let (ui, ids, rects) = button_grid(canvas, 4, 3, None);
    let mut panel = Panel::new(ui, mesh());
    // The host's "physics engine": its own copy of the collision mesh.
    let physics = mesh();
    for (id, rect) in ids.iter().zip(&rects) {
        let point = panel
            .surface()
            .locate(rect.center() / canvas.to_vec2())
            .expect("on mesh");
        let ray = ray_to(&point, 1.5, 0.2);
        let by_ray = panel.pointer_ray(PointerId::MOUSE, &ray, PointerInput::Move);

        // Physics reports a triangle index and barycentrics.
        let found = physics.cast(&ray).expect("physics hit");
        let hit = physics
            .hit_from_triangle(
                found.triangle.expect("mesh triangle"),
                found.barycentric,
                &ray,
            )
            .expect("valid triangle");
        let by_hit = panel.pointer_hit(PointerId::LEFT_HAND, &hit, PointerInput::Move);
        let by_uv = panel.pointer_uv(PointerId::RIGHT_HAND, hit.uv, PointerInput::Move);
        for out in [by_ray, by_hit, by_uv] {
            assert_eq!(out.contact, Contact::Canvas);
            assert_eq!(out.hovered, Some(*id));
            let t = out.texel.expect("texel");
            assert!(t.distance(rect.center()) < 0.01, "{t} vs {}", rect.center());
        }
        panel.pointer_hit(PointerId::LEFT_HAND, &hit, DOWN);
        panel.pointer_hit(PointerId::LEFT_HAND, &hit, UP);
        assert_eq!(clicked(&mut panel), vec![*id]);
    }
}

#[test]
fn a_captured_uv_pointer_extrapolates_past_the_edge() {
    let (ui, ids, _) = boxes_at(
        Size::new(100.0, 100.0),
        &[Rect::new(0.0, 0.0, 100.0, 100.0)],
        None,
    );
    let quad = QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::Y, 1.0, 1.0).expect("quad");
    let mut panel = Panel::new(ui, quad);
    let p = PointerId::MOUSE;
    panel.pointer_uv(p, Vec2::new(0.9, 0.5), DOWN);
    let out = panel.pointer_uv(p, Vec2::new(1.3, 0.5), PointerInput::Move);
    assert_eq!(
        (out.contact, out.texel),
        (Contact::PastEdge, Some(Vec2::new(130.0, 50.0)))
    );
    // And a ray that then misses extrapolates from the located UV's tangent plane.
    let out = panel.pointer_ray(
        p,
        &Ray::new(Vec3::new(1.5, 0.0, 1.0), -Vec3::Z),
        PointerInput::Move,
    );
    assert_eq!(out.contact, Contact::PastEdge);
    assert!(out.texel.expect("texel").distance(Vec2::new(200.0, 50.0)) < 1e-3);
    panel.pointer_uv(p, Vec2::new(2.0, 0.5), UP);
    assert_eq!(panel.ui().captured(p), None);
    assert!(clicked(&mut panel).is_empty(), "released far away");
    let _ = ids;
}

#[test]
fn atlas_rect_and_flipped_v_place_the_canvas() {
    let (ui, _, _) = boxes_at(
        Size::new(200.0, 100.0),
        &[Rect::new(0.0, 0.0, 200.0, 100.0)],
        None,
    );
    // Quad UV (0,0) top-left at (-1, 1), u along +x over 2, v along −y over 2.
    let quad = QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::Y, 2.0, 2.0).expect("quad");
    // The canvas sits in UV [0.5, 1] × [0.25, 0.75] with OpenGL-style v.
    let mut panel = Panel::new(ui, quad)
        .with_uv_rect(Vec2::new(0.5, 0.25), Vec2::new(1.0, 0.75))
        .with_uv_origin(diegetic::UvOrigin::BottomLeft);
    assert_eq!(panel.mapping().size(), Vec2::new(200.0, 100.0));
    // World (0.75, 0.25): uv (0.875, 0.375) → local (0.75, 0.25) → flipped y 0.75.
    let out = panel.pointer_ray(
        PointerId::MOUSE,
        &Ray::new(Vec3::new(0.75, 0.25, 1.0), -Vec3::Z),
        PointerInput::Move,
    );
    let t = out.texel.expect("on canvas");
    assert!(t.distance(Vec2::new(150.0, 75.0)) < 1e-3, "{t}");
    // The left half of the quad carries no canvas.
    let out = panel.pointer_ray(
        PointerId::MOUSE,
        &Ray::new(Vec3::new(-0.5, 0.0, 1.0), -Vec3::Z),
        PointerInput::Move,
    );
    assert_eq!(out.contact, Contact::OffCanvas);
    // The inverse query agrees.
    let p = panel
        .texel_to_world(Vec2::new(150.0, 75.0))
        .expect("on surface");
    assert!(p.position.distance(Vec3::new(0.75, 0.25, 0.0)) < 1e-5);
    // A texel off the canvas is nowhere, not on the rest of the atlas (its UV
    // would be in the quad's left half, which shows something else).
    for off in [
        Vec2::new(-10.0, 50.0),
        Vec2::new(210.0, 50.0),
        Vec2::new(50.0, -1.0),
    ] {
        assert!(panel.texel_to_world(off).is_none(), "{off}");
    }
    assert!(
        panel.texel_to_world(Vec2::new(200.0, 100.0)).is_some(),
        "the far corner is on it"
    );
    // The mapping follows the Ui's canvas size.
    panel.ui_mut().set_canvas_size(Size::new(400.0, 200.0));
    assert_eq!(panel.texture_size(), (400, 200));
    let out = panel.pointer_ray(
        PointerId::MOUSE,
        &Ray::new(Vec3::new(0.75, 0.25, 1.0), -Vec3::Z),
        PointerInput::Move,
    );
    assert!(
        out.texel
            .expect("on canvas")
            .distance(Vec2::new(300.0, 150.0))
            < 1e-3
    );
}

#[test]
fn search_radius_and_drag_threshold_are_per_pointer() {
    // One 20×20 button in the middle of a 100×100 canvas on a 1×1 quad.
    let (ui, ids, _) = boxes_at(
        Size::new(100.0, 100.0),
        &[Rect::new(40.0, 40.0, 20.0, 20.0)],
        None,
    );
    let quad = QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::Y, 1.0, 1.0).expect("quad");
    let mut panel = Panel::new(ui, quad);
    let at = |x: f32, y: f32| Ray::new(Vec3::new(x / 100.0 - 0.5, 0.5 - y / 100.0, 1.0), -Vec3::Z);
    let (laser, mouse) = (PointerId::RIGHT_HAND, PointerId::MOUSE);
    panel.set_pointer_options(
        laser,
        PointerOptions {
            drag_threshold: 10.0,
            search_radius: 5.0,
        },
    );
    assert_eq!(panel.pointer_options(laser).search_radius, 5.0);
    assert_eq!(panel.pointer_options(mouse), PointerOptions::default());

    // 3 texels left of the button: the laser still targets it, the mouse does not.
    assert_eq!(
        panel
            .pointer_ray(laser, &at(37.0, 50.0), PointerInput::Move)
            .hovered,
        Some(ids[0])
    );
    assert_eq!(
        panel
            .pointer_ray(mouse, &at(37.0, 50.0), PointerInput::Move)
            .hovered,
        None
    );

    // A 7-texel jitter during the press: still a click for the laser (threshold
    // 10), a drag for the mouse (default threshold 4).
    for p in [laser, mouse] {
        panel.pointer_ray(p, &at(50.0, 50.0), DOWN);
        panel.pointer_ray(p, &at(57.0, 50.0), PointerInput::Move);
        panel.pointer_ray(p, &at(57.0, 50.0), UP);
    }
    let clicks: Vec<_> = panel.ui_mut().drain_actions().collect();
    assert_eq!(clicks.len(), 1, "{clicks:?}");
}

#[test]
fn texture_size_and_redraw_flag() {
    let (ui, ids, _) = boxes_at(
        Size::new(128.5, 64.0),
        &[Rect::new(0.0, 0.0, 64.0, 64.0)],
        None,
    );
    let quad = QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::Y, 2.0, 1.0).expect("quad");
    let mut panel = Panel::new(ui, quad);
    assert_eq!(panel.texture_size(), (129, 64), "fractional sizes round up");
    assert!(panel.wants_redraw(), "never drawn yet");
    let out = panel.pointer_ray(
        PointerId::MOUSE,
        &Ray::new(Vec3::new(-0.5, 0.0, 1.0), -Vec3::Z),
        PointerInput::Move,
    );
    assert_eq!(out.hovered, Some(ids[0]));
    assert!(
        panel.ui().flags(ids[0]).expect("live").request_paint(),
        "hover asks for paint"
    );
    assert!(panel.wants_redraw());
}
