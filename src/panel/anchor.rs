//! The inverse query, canvas texel → world: where on the surface the user
//! sees a point of the canvas, so a host can anchor a cursor dot, a tooltip or
//! a particle effect to a widget.

use glam::Vec2;

use super::Panel;
use crate::surface::SurfacePoint;
use crate::tree::WidgetId;

impl Panel {
    /// The surface point (world position, normal, tangent frame) where canvas
    /// texel `texel` (texture space) is *seen*: through the inverse of the
    /// effect warp when the effect is in the input path, then the canvas
    /// mapping, then [`SurfaceRaycaster::locate`](crate::SurfaceRaycaster::locate)
    /// and the panel's [transform](Panel::set_transform).
    ///
    /// `None` for non-finite input, a texel off the canvas (its UV would lie
    /// outside the panel's UV rect, on whatever else of an atlas carries
    /// it), a zero-sized canvas, a point the effect shows nowhere, or a UV
    /// the surface does not carry.
    pub fn texel_to_world(&self, texel: Vec2) -> Option<SurfacePoint> {
        let (w, h) = self.texture_size();
        let on_canvas = (0.0..=w as f32).contains(&texel.x) && (0.0..=h as f32).contains(&texel.y);
        if !on_canvas {
            return None;
        }
        let displayed = self.displayed_texel_of(texel)?;
        let uv = self.mapping().texel_to_uv(displayed)?;
        self.surface_locate(uv)
    }

    /// [`texel_to_world`](Self::texel_to_world) at the centre of the part of
    /// a widget that is shown (its rect within its clip, as of the last
    /// update: a ray aimed there hits the widget, also when a list has
    /// scrolled it half out of view); `None` for stale ids, for widgets no
    /// update has placed yet (never the canvas corner as if it were real)
    /// and for widgets clipped out of sight.
    pub fn widget_to_world(&self, widget: WidgetId) -> Option<SurfacePoint> {
        let rect = self.ui.rect(widget)?;
        let shown = rect.intersect(&self.ui.clip_rect(widget)?);
        // A widget of no size is still somewhere: its own point.
        let at = if rect.is_empty() {
            rect.center()
        } else if shown.is_empty() {
            return None;
        } else {
            shown.center()
        };
        self.texel_to_world(at)
    }

    /// Where the focused widget's text cursor is seen in the world (the
    /// middle of the bottom edge of [`Ui::ime_cursor_area`](crate::Ui::ime_cursor_area)),
    /// so a host can put the IME's candidate window next to it (project
    /// it with its camera for `Window::set_ime_cursor_area`). `None` when
    /// nothing focused has a text cursor, or the surface does not carry it.
    pub fn ime_cursor_world(&self) -> Option<SurfacePoint> {
        let area = self.ui.ime_cursor_area()?;
        self.texel_to_world(Vec2::new(area.center().x, area.max.y))
    }
}
