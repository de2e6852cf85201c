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
    /// `None` for non-finite input, a zero-sized canvas, a point the effect
    /// shows nowhere, or a UV the surface does not carry.
    pub fn texel_to_world(&self, texel: Vec2) -> Option<SurfacePoint> {
        let displayed = self.displayed_texel_of(texel)?;
        let uv = self.mapping().texel_to_uv(displayed)?;
        self.surface_locate(uv)
    }

    /// [`texel_to_world`](Self::texel_to_world) at the centre of a widget's
    /// rect (as of the last update); `None` for stale ids and for widgets no
    /// update has placed yet (never the canvas corner as if it were real).
    pub fn widget_to_world(&self, widget: WidgetId) -> Option<SurfacePoint> {
        self.texel_to_world(self.ui.rect(widget)?.center())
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
