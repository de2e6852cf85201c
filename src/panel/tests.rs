//! Unit tests of the panel with a minimal in-crate widget (no widgets crate).

use glam::Vec3;

use super::Panel;
use crate::geom::Size;
use crate::input::{PointerId, PointerInput};
use crate::layout::BoxConstraints;
use crate::surface::{QuadSurface, Ray};
use crate::ui::Ui;
use crate::widget::{LayoutCtx, Widget};

struct Hoverable;

impl Widget for Hoverable {
    fn layout(&mut self, _cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        bc.max
    }
    fn accepts_pointer(&self) -> bool {
        true
    }
}

/// One host frame: lay out, repaint what changed (clearing the paint flags)
/// and take the damage.
fn drawn(panel: &mut Panel) {
    panel.update();
    assert!(
        !panel.render().is_empty(),
        "a redraw was wanted: something repaints"
    );
}

#[test]
fn wants_redraw_follows_paint_requests_and_not_idle_input() {
    let mut ui = Ui::new(Size::new(64.0, 64.0));
    ui.set_root(Hoverable);
    let quad = QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::Y, 1.0, 1.0).expect("quad");
    let mut panel = Panel::new(ui, quad);
    assert!(panel.wants_redraw(), "never drawn");
    drawn(&mut panel);
    assert!(!panel.wants_redraw());

    let on = Ray::new(Vec3::new(0.1, 0.1, 1.0), -Vec3::Z);
    panel.pointer_ray(PointerId::MOUSE, &on, PointerInput::Move);
    assert!(panel.wants_redraw(), "hover changed the look");
    drawn(&mut panel);

    // Moving within the same widget, or missing while away, changes nothing.
    let on2 = Ray::new(Vec3::new(-0.2, 0.1, 1.0), -Vec3::Z);
    panel.pointer_ray(PointerId::MOUSE, &on2, PointerInput::Move);
    assert!(!panel.wants_redraw());
    let off = Ray::new(Vec3::new(5.0, 0.0, 1.0), -Vec3::Z);
    panel.pointer_ray(PointerId::MOUSE, &off, PointerInput::Move);
    assert!(panel.wants_redraw(), "hover left");
    drawn(&mut panel);
    panel.pointer_ray(PointerId::MOUSE, &off, PointerInput::Move);
    assert!(!panel.wants_redraw());

    // The effect animating is the shader's business, not a canvas redraw.
    panel.set_effect(Some(crate::effects::Crt::broken_tv()));
    panel.set_effect_time(1.7);
    assert!(!panel.wants_redraw());

    // A layout request does count.
    panel.ui_mut().set_canvas_size(Size::new(32.0, 32.0));
    panel.update();
    assert!(panel.wants_redraw());
}
