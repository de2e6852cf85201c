//! Where a surface UV lands on the canvas: the mapping to texels, through the
//! CRT warp when the panel has an effect in its input path.
//!
//! Two texel positions are involved. The **displayed texel** is the point of
//! the tube face (the surface UV run through the canvas mapping, so the UV
//! sub-rectangle and UV origin are honoured); the **canvas texel** is the point
//! of the UI canvas the eye sees there. Without effect they are equal. The
//! warp works in canvas-local UV (`displayed texel / canvas size`), which is
//! the surface UV itself for the default full-square mapping.

use glam::Vec2;

use super::Panel;

/// The result of mapping one surface UV.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Landing {
    /// The canvas is shown there.
    Canvas {
        /// Displayed texel (tube face), texture space.
        displayed: Vec2,
        /// Canvas texel the eye sees there, texture space.
        texel: Vec2,
    },
    /// The surface carries no visible canvas there: outside the canvas's UV
    /// rectangle, or on the effect's black border. `displayed` is the
    /// extrapolated displayed texel (for captured pointers), `None` when the
    /// mapping is unusable (zero-sized canvas, empty UV rect, non-finite UV).
    Off {
        /// Extrapolated displayed texel, texture space.
        displayed: Option<Vec2>,
    },
}

impl Panel {
    /// Maps a surface UV (UV space) to the canvas.
    pub(crate) fn land(&self, uv: Vec2) -> Landing {
        let mapping = self.mapping();
        let Some(displayed) = mapping.uv_to_texel_extrapolated(uv) else {
            return Landing::Off { displayed: None };
        };
        let size = mapping.size();
        let on_canvas = displayed.x >= 0.0
            && displayed.y >= 0.0
            && displayed.x <= size.x
            && displayed.y <= size.y;
        if !on_canvas {
            return Landing::Off {
                displayed: Some(displayed),
            };
        }
        let texel = match self.input_frame() {
            Some(frame) => match frame.warp(displayed / size) {
                Some(canvas_uv) => canvas_uv * size,
                None => {
                    return Landing::Off {
                        displayed: Some(displayed),
                    };
                }
            },
            None => displayed,
        };
        if texel.is_finite() {
            Landing::Canvas { displayed, texel }
        } else {
            Landing::Off { displayed: None }
        }
    }

    /// The displayed texel at which the eye sees canvas texel `texel` (the
    /// continuous inverse of [`land`](Self::land)): `texel` itself without
    /// effect; `None` when the effect shows that point nowhere.
    pub(crate) fn displayed_texel_of(&self, texel: Vec2) -> Option<Vec2> {
        if !texel.is_finite() {
            return None;
        }
        match self.input_frame() {
            Some(frame) => {
                let size = self.mapping().size();
                if !(size.x > 0.0 && size.y > 0.0) {
                    return None;
                }
                frame.unwarp(texel / size).map(|d| d * size)
            }
            None => Some(texel),
        }
    }
}
