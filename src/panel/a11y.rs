//! Accessibility for a panel in a 3D scene: window-space bounds of its
//! widgets as a camera sees them, and the affine texel → window transform
//! that best fits that view (see [`crate::a11y::bounds`] for the math).

use glam::{Affine2, Mat4, Vec2};

use super::Panel;
use crate::a11y::bounds::{
    EDGE_SAMPLES, TexelToWorld, fit_affine, panel_window_rect, project_to_window,
};
use crate::geom::Rect;
use crate::surface::SurfacePoint;
use crate::tree::WidgetId;

impl TexelToWorld for Panel {
    fn texel_to_world(&self, texel: Vec2) -> Option<SurfacePoint> {
        Self::texel_to_world(self, texel)
    }
}

impl Panel {
    /// A widget's window-space bounds in pixels, as a screen reader should
    /// highlight it: [`panel_window_rect`] of its layout rect with
    /// [`EDGE_SAMPLES`] samples per edge. `None` for stale ids and widgets the
    /// camera cannot see.
    pub fn accessibility_window_bounds(
        &self,
        widget: WidgetId,
        view_proj: Mat4,
        viewport: Vec2,
    ) -> Option<Rect> {
        let rect = self.ui().rect(widget)?;
        panel_window_rect(self, rect, view_proj, viewport, EDGE_SAMPLES)
    }

    /// The affine texel → window-pixel transform that best fits (least
    /// squares over a 5×5 grid of canvas points) how the camera sees this
    /// panel; pass it to
    /// [`Ui::set_accessibility_transform`](crate::Ui::set_accessibility_transform)
    /// each time the camera or the panel moves. Exact for a flat panel under
    /// an affine (orthographic or distant) view; an approximation for curved
    /// surfaces and strong perspective, where
    /// [`Panel::accessibility_window_bounds`] gives the exact box of a single
    /// widget. `None` when fewer than 3 grid points are visible, they are
    /// collinear, or the panel is seen edge-on (the fit would map it onto a
    /// line, which has no inverse).
    pub fn fit_accessibility_transform(&self, view_proj: Mat4, viewport: Vec2) -> Option<Affine2> {
        let size = self.ui().canvas_size().to_vec2();
        let mut pairs = [(Vec2::ZERO, Vec2::ZERO); 25];
        let mut count = 0;
        for j in 0..5 {
            for i in 0..5 {
                let t = Vec2::new(i as f32, j as f32) / 4.0;
                let texel = (size * t).min(size - Vec2::splat(1e-3)).max(Vec2::ZERO);
                let Some(sp) = self.texel_to_world(texel) else {
                    continue;
                };
                if let Some(w) = project_to_window(sp.position, view_proj, viewport) {
                    pairs[count] = (texel, w);
                    count += 1;
                }
            }
        }
        fit_affine(&pairs[..count])
    }
}
