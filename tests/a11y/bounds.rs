//! Window-space bounds of accessibility nodes for panels in a 3D scene: the
//! fitted host transform for a flat panel, and per-widget boxes that follow a
//! curved surface.

use crate::a11y_support;

use a11y_support::Screen;
use a11y_support::local::{Btn, Column};
use diegetic::a11y::bounds::panel_window_rect;
use diegetic::glam::{Affine2, Mat4, Vec2, Vec3, Vec4};
use diegetic::{CylinderFacing, CylinderSurface, Panel, QuadSurface, Rect, Size, Ui};

/// A right-handed perspective (90° vertical field of view, square) looking
/// down -z from `eye`.
fn camera(eye: Vec3) -> Mat4 {
    let proj = Mat4::from_cols(
        Vec4::new(1.0, 0.0, 0.0, 0.0),
        Vec4::new(0.0, 1.0, 0.0, 0.0),
        Vec4::new(0.0, 0.0, -1.0, -1.0),
        Vec4::new(0.0, 0.0, -0.2, 0.0),
    );
    proj * Mat4::from_translation(-eye)
}

fn close(a: Rect, b: Rect, tol: f32) -> bool {
    a.min.distance(b.min) <= tol && a.max.distance(b.max) <= tol
}

#[test]
fn flat_panel_fitted_transform_places_every_node() {
    let mut ui = Ui::new(Size::new(200.0, 100.0));
    let col = ui.set_root(Column { child_h: 20.0 });
    let ok = ui.add_child(col, Btn("OK")).expect("live");
    let quad = QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::Y, 2.0, 1.0).expect("quad");
    let mut panel = Panel::new(ui, quad);
    panel.update();
    // Identity view-projection: world x, y in [-1, 1] fill a 400×400 window.
    let (vp, viewport) = (Mat4::IDENTITY, Vec2::splat(400.0));
    let t = panel
        .fit_accessibility_transform(vp, viewport)
        .expect("visible");
    let expected =
        Affine2::from_scale_angle_translation(Vec2::splat(2.0), 0.0, Vec2::new(0.0, 100.0));
    assert!(t.abs_diff_eq(expected, 0.05), "{t:?}");
    let exact = panel
        .accessibility_window_bounds(ok, vp, viewport)
        .expect("visible");
    let r = panel.ui().rect(ok).expect("live");
    let mapped = Rect::from_min_max(t.transform_point2(r.min), t.transform_point2(r.max));
    assert!(close(exact, mapped, 0.05), "{exact:?} vs {mapped:?}");
    // The screen reader sees the same box through the root's transform.
    let ui = panel.ui_mut();
    ui.set_accessibility_transform(Some(t));
    let screen = Screen::new(ui);
    let b = screen
        .node(ok)
        .and_then(|n| n.bounding_box())
        .expect("bounds");
    let seen = Rect::from_min_max(
        Vec2::new(b.x0 as f32, b.y0 as f32),
        Vec2::new(b.x1 as f32, b.y1 as f32),
    );
    assert!(close(seen, exact, 0.05), "{seen:?} vs {exact:?}");
}

#[test]
fn curved_panel_box_follows_the_bulge() {
    let mut ui = Ui::new(Size::new(200.0, 100.0));
    ui.set_root(Btn("wide"));
    // An outward column: the middle of each edge is nearer the camera than
    // the corners, so it bulges past the corners' box on screen.
    let surf = CylinderSurface::new(
        1.0,
        std::f32::consts::FRAC_PI_2,
        1.0,
        CylinderFacing::Outward,
    )
    .expect("cylinder");
    let mut panel = Panel::new(ui, surf);
    panel.update();
    let vp = camera(Vec3::new(0.0, 0.0, 3.0));
    let viewport = Vec2::splat(400.0);
    let rect = Rect::new(0.0, 0.0, 200.0, 100.0);
    let sampled = panel_window_rect(&panel, rect, vp, viewport, 8).expect("visible");
    let corners = panel_window_rect(&panel, rect, vp, viewport, 1).expect("visible");
    let top_mid = panel
        .texel_to_world(Vec2::new(100.0, 0.0))
        .expect("on surface");
    let top_mid = diegetic::a11y::bounds::project_to_window(top_mid.position, vp, viewport)
        .expect("in front");
    assert!(
        sampled.min.y <= top_mid.y + 1e-3,
        "{sampled:?} misses {top_mid:?}"
    );
    assert!(
        corners.min.y > top_mid.y + 1.0,
        "corners alone would cut the bulge off"
    );
    // Every sampled point is inside the box; behind the camera yields nothing.
    assert!(sampled.min.x < 200.0 && sampled.max.x > 200.0);
    let behind = camera(Vec3::new(0.0, 0.0, -3.0));
    assert!(panel_window_rect(&panel, rect, behind, viewport, 8).is_none());
    assert!(
        panel_window_rect(&panel, Rect::new(f32::NAN, 0.0, 1.0, 1.0), vp, viewport, 8).is_none()
    );
    let root = panel.ui().root().expect("root");
    assert!(
        panel
            .accessibility_window_bounds(root, vp, viewport)
            .is_some()
    );
}
