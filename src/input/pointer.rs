//! Per-pointer routing state: hover, press, capture, options.

use glam::Vec2;

use super::{PointerButton, PointerId};
use crate::tree::WidgetId;

/// Per-pointer tuning, set with [`Ui::set_pointer_options`](crate::Ui::set_pointer_options).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointerOptions {
    /// How far (texels, from the press position) the pointer may travel while
    /// pressed and still produce a click. Default 4.
    pub drag_threshold: f32,
    /// When nothing is directly under the pointer, target the nearest
    /// pointer-accepting widget within this many texels (0 disables; useful for
    /// jittery XR lasers). Default 0.
    pub search_radius: f32,
}

impl Default for PointerOptions {
    fn default() -> Self {
        Self {
            drag_threshold: 4.0,
            search_radius: 0.0,
        }
    }
}

#[derive(Clone, Copy, Debug)]
pub(crate) struct Press {
    pub widget: WidgetId,
    pub button: PointerButton,
    pub origin: Vec2,
    /// Moved beyond the drag threshold at some point: no click any more.
    pub dragged: bool,
}

#[derive(Clone, Debug)]
pub(crate) struct PointerState {
    pub id: PointerId,
    pub options: PointerOptions,
    pub hovered: Option<WidgetId>,
    pub capture: Option<WidgetId>,
    pub press: Option<Press>,
    pub position: Option<Vec2>,
    /// Presses in the current quick series (double-, triple-click), and the
    /// UI time, position and button of the last press.
    pub clicks: u32,
    pub last_down: Option<(f64, Vec2, crate::input::PointerButton)>,
}

impl PointerState {
    pub(crate) fn new(id: PointerId) -> Self {
        Self {
            id,
            options: PointerOptions::default(),
            hovered: None,
            capture: None,
            press: None,
            position: None,
            clicks: 0,
            last_down: None,
        }
    }
}
