//! A panel that moves: `Panel::set_transform` places the surface in the world
//! every frame without rebuilding it. Clicks land on the widget seen at the
//! moved position, exactly as on a surface built in place; a captured drag
//! keeps its canvas position when panel and hand move together, also past the
//! surface's edge.

use crate::panel_support;

use diegetic::glam::{Mat4, Quat, Vec2, Vec3};
use diegetic::panel::{Contact, Panel};
use diegetic::{
    MeshSurface, PointerButton, PointerId, PointerInput, QuadSurface, Ray, Rect, ShapeError, Size,
    SurfaceRaycaster, Ui,
};
use panel_support::{Board, DragBar, button_grid, click, ray_to, values};

const CANVAS: Size = Size::new(240.0, 120.0);

/// A bent strip (a quarter cylinder as 32 × 4 quads), UVs over `[0,1]²`.
fn bent_strip() -> (Vec<Vec3>, Vec<Vec2>, Vec<u32>) {
    let (cols, rows) = (32u32, 4u32);
    let (mut p, mut uv, mut idx) = (vec![], vec![], vec![]);
    for j in 0..=rows {
        for i in 0..=cols {
            let (u, v) = (i as f32 / cols as f32, j as f32 / rows as f32);
            let a = (u - 0.5) * std::f32::consts::FRAC_PI_2;
            p.push(Vec3::new(2.0 * a.sin(), 0.5 - v, 2.0 * a.cos() - 2.0));
            uv.push(Vec2::new(u, v));
        }
    }
    for j in 0..rows {
        for i in 0..cols {
            let a = j * (cols + 1) + i;
            let b = a + cols + 1;
            idx.extend_from_slice(&[a, b, a + 1, a + 1, b, b + 1]);
        }
    }
    (p, uv, idx)
}

/// Frames of a carried object: rotation, non-uniform scale, translation.
fn frames() -> Vec<Mat4> {
    (0..6)
        .map(|k| {
            let t = k as f32;
            Mat4::from_scale_rotation_translation(
                Vec3::new(1.0 + 0.2 * t, 1.3, 0.8),
                Quat::from_euler(diegetic::glam::EulerRot::YXZ, 0.4 * t, -0.2 * t, 0.1),
                Vec3::new(3.0 * t - 4.0, 1.5, -2.0 * t),
            )
        })
        .collect()
}

#[test]
fn a_moved_panel_hits_like_a_surface_built_in_place() {
    let (p, uv, idx) = bent_strip();
    let mesh = MeshSurface::new(&p, &uv, &idx).expect("mesh");
    let (ui, ids, rects) = button_grid(CANVAS, 4, 2, None);
    let mut panel = Panel::new(ui, mesh);
    for model in frames() {
        panel.set_transform(model).expect("invertible");
        assert_eq!(panel.transform(), model);
        let placed = MeshSurface::new(&p, &uv, &idx)
            .and_then(|m| m.with_transform(model))
            .expect("mesh");
        for (id, rect) in ids.iter().zip(&rects) {
            // Aim at the widget as the moved panel shows it (texel → world),
            // a little off its centre, which lies on a mesh edge (both
            // triangles there are right, with different normals).
            let texel = rect.center() + Vec2::new(3.1, 2.3);
            let seen = panel.texel_to_world(texel).expect("visible");
            let want = placed.locate(texel / CANVAS.to_vec2()).expect("uv");
            assert!(
                (seen.position - want.position).length() < 1e-4 * (1.0 + want.position.length()),
                "texel_to_world moves with the panel: {seen:?} vs {want:?}"
            );
            let ray = ray_to(&seen, 3.0, 0.7);
            let ours = panel.cast(&ray).expect("hits the moved panel");
            let reference = placed.cast(&ray).expect("hits the surface built in place");
            assert!((ours.distance - reference.distance).abs() < 1e-4 * reference.distance);
            assert!((ours.uv - reference.uv).length() < 1e-5);
            assert!((ours.normal - reference.normal).length() < 1e-4);
            assert_eq!(ours.triangle, reference.triangle);
            assert_eq!(ours.front_face, reference.front_face);
            assert_eq!(click(&mut panel, PointerId::RIGHT_HAND, &ray), vec![*id]);
        }
    }
}

#[test]
fn a_drag_follows_the_hand_while_panel_and_hand_move_together() {
    let quad = QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::Y, 2.0, 1.0).expect("quad");
    let mut ui = Ui::new(CANVAS);
    let root = ui.set_root(Board {
        rects: vec![Rect::new(0.0, 40.0, 240.0, 40.0)],
    });
    ui.add_child(root, DragBar).expect("live root");
    let mut panel = Panel::new(ui, quad);
    let hand = PointerId::LEFT_HAND;
    let eye = Vec3::new(0.0, 0.0, 2.0);
    // Press at texel 60 (x = -0.5), then swing the ray past the right edge.
    let press = Ray::new(eye, Vec3::new(-0.5, 0.0, 0.0) - eye);
    let out = panel.pointer_ray(hand, &press, PointerInput::Down(PointerButton::Primary));
    assert_eq!(out.contact, Contact::Canvas);
    let past = Ray::new(eye, Vec3::new(1.5, 0.0, 0.0) - eye);
    let out = panel.pointer_ray(hand, &past, PointerInput::Move);
    assert_eq!(out.contact, Contact::PastEdge);
    let x_past = out.texel.expect("extrapolated").x;
    assert!(x_past > CANVAS.width, "{x_past}");
    values(&mut panel);

    // The player carries the panel; the hand keeps its pose relative to it.
    for model in frames() {
        panel.set_transform(model).expect("invertible");
        let moved = Ray::new(
            model.transform_point3(past.origin()),
            model.transform_vector3(past.direction()),
        );
        let out = panel.pointer_ray(hand, &moved, PointerInput::Move);
        assert_eq!(out.contact, Contact::PastEdge);
        let x = out.texel.expect("extrapolated").x;
        assert!((x - x_past).abs() < 1e-2, "{x} vs {x_past}");
        assert!(panel.ui().captured(hand).is_some(), "capture kept");
    }
    // Back onto the canvas in the last frame: the hit is in world space.
    let model = *frames().last().expect("frames");
    let on = Ray::new(
        model.transform_point3(eye),
        model.transform_vector3(Vec3::new(0.5, 0.0, 0.0) - eye),
    );
    let out = panel.pointer_ray(hand, &on, PointerInput::Move);
    assert_eq!(out.contact, Contact::Canvas);
    let hit = out.hit.expect("hit");
    assert!((hit.position - model.transform_point3(Vec3::new(0.5, 0.0, 0.0))).length() < 1e-4);
    assert!((out.texel.expect("texel").x - 180.0).abs() < 1e-2);
}

#[test]
fn invalid_transforms_are_refused_and_the_previous_one_kept() {
    let quad = QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::Y, 2.0, 1.0).expect("quad");
    let (ui, _, _) = button_grid(CANVAS, 2, 1, None);
    let mut panel = Panel::new(ui, quad);
    let good = Mat4::from_translation(Vec3::new(0.0, 0.0, -5.0));
    panel.set_transform(good).expect("invertible");
    for bad in [
        Mat4::ZERO,
        Mat4::from_scale(Vec3::new(1.0, 0.0, 1.0)),
        Mat4::from_translation(Vec3::new(f32::NAN, 0.0, 0.0)),
    ] {
        assert_eq!(panel.set_transform(bad), Err(ShapeError::InvalidTransform));
        assert_eq!(panel.transform(), good);
    }
    let hit = panel
        .cast(&Ray::new(Vec3::new(0.2, 0.1, 1.0), -Vec3::Z))
        .expect("hits at z = -5");
    assert!((hit.distance - 6.0).abs() < 1e-5);
    panel.set_transform(Mat4::IDENTITY).expect("identity");
    let hit = panel
        .cast(&Ray::new(Vec3::new(0.2, 0.1, 1.0), -Vec3::Z))
        .expect("hits at z = 0");
    assert!((hit.distance - 1.0).abs() < 1e-5);
}
