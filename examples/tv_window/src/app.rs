//! Everything of the windowed host that is not the window or the GPU: the
//! menu panel on the TV's screen, the orbit camera, window input mapped to
//! rays and keys, the frame step and the accessibility tree in window
//! pixels. `main.rs` feeds it from winit, `render.rs` draws what it holds,
//! and the tests drive it headless.

use std::error::Error;

use accesskit::{ActionRequest, TreeUpdate};
use diegetic::a11y::bounds::{project_to_window, rect_to_accesskit};
use diegetic::a11y::{ROOT_NODE_ID, widget_id};
use diegetic::effects::CrtUniforms;
use diegetic::glam::{Mat4, Vec2};
use diegetic::{
    Action, ActionEvent, Canvas, Crt, Key, KeyEvent, Modifiers, Panel, PixelRect, PointerButton,
    PointerId, PointerInput, Rect, WidgetId,
};
use diegetic_widgets::Dropdown;

use crate::menu::{Menu, RESOLUTIONS, build_menu};
use crate::orbit::Orbit;
use crate::scene;

/// The mouse, as the panel sees it.
const MOUSE: PointerId = PointerId::MOUSE;

/// A mouse button the host distinguishes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Button {
    /// Clicks and drags in the UI.
    Left,
    /// Orbits the camera while held.
    Right,
}

/// What one frame changed: the canvas damage (texels, uploaded by the
/// renderer) and the actions the UI emitted, described for printing.
#[derive(Debug, Default)]
pub struct Frame {
    /// Repainted canvas rectangles, texels.
    pub damage: Vec<PixelRect>,
    /// One line per action, e.g. `Clicked CONTINUE`.
    pub actions: Vec<String>,
}

/// The TV menu host without a window.
pub struct TvApp {
    panel: Panel,
    menu: Menu,
    orbit: Orbit,
    viewport: Vec2,
    cursor: Option<Vec2>,
    orbiting: bool,
    modifiers: Modifiers,
    time: f32,
    /// The camera or the window changed since the last accessibility
    /// update: every node's window bounds are stale.
    a11y_moved: bool,
}

impl std::fmt::Debug for TvApp {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("TvApp")
            .field("orbit", &self.orbit)
            .field("viewport", &self.viewport)
            .finish_non_exhaustive()
    }
}

/// The CRT look of the screen (as in the `tv_menu` example).
pub fn effect() -> Crt {
    Crt {
        curvature: 0.12,
        ..Crt::subtle()
    }
}

impl TvApp {
    /// The menu on the TV, seen from the `tv_menu` example's camera, in a
    /// `width × height` pixel window.
    pub fn new(width: u32, height: u32) -> Result<Self, Box<dyn Error>> {
        let (ui, menu) = build_menu()?;
        let panel = Panel::new(ui, scene::screen()?).with_effect(effect());
        Ok(Self {
            panel,
            menu,
            orbit: Orbit::looking(
                diegetic::glam::Vec3::new(0.42, 0.2, 1.25),
                diegetic::glam::Vec3::new(0.0, -0.03, 0.0),
                38f32.to_radians(),
            ),
            viewport: Vec2::new(width.max(1) as f32, height.max(1) as f32),
            cursor: None,
            orbiting: false,
            modifiers: Modifiers::NONE,
            time: 0.0,
            a11y_moved: true,
        })
    }

    /// The panel (UI, screen surface, effect).
    pub fn panel(&self) -> &Panel {
        &self.panel
    }

    /// The ids of the menu's widgets.
    pub fn menu(&self) -> &Menu {
        &self.menu
    }

    /// The camera.
    pub fn orbit(&self) -> &Orbit {
        &self.orbit
    }

    /// Window size, pixels.
    pub fn viewport(&self) -> Vec2 {
        self.viewport
    }

    /// World → clip of the current camera and window.
    pub fn view_proj(&self) -> Mat4 {
        self.orbit.view_proj(self.viewport)
    }

    /// The window was resized to `width × height` pixels.
    pub fn resize(&mut self, width: u32, height: u32) {
        self.viewport = Vec2::new(width.max(1) as f32, height.max(1) as f32);
        self.a11y_moved = true;
    }

    /// The cursor moved to `p` (window pixels). With the right button held
    /// it orbits the camera; otherwise its ray moves the UI pointer.
    pub fn cursor_moved(&mut self, p: Vec2) {
        let last = self.cursor.replace(p);
        if self.orbiting {
            if let Some(last) = last {
                self.orbit.drag(p - last);
                self.a11y_moved = true;
            }
            return;
        }
        self.send(PointerInput::Move);
    }

    /// The cursor left the window.
    pub fn cursor_left(&mut self) {
        self.cursor = None;
        self.panel.pointer_leave(MOUSE);
    }

    /// A mouse button went down or up.
    pub fn mouse_button(&mut self, button: Button, pressed: bool) {
        match button {
            Button::Right => self.orbiting = pressed,
            Button::Left => self.send(if pressed {
                PointerInput::Down(PointerButton::Primary)
            } else {
                PointerInput::Up(PointerButton::Primary)
            }),
        }
    }

    /// The wheel turned by `lines` notches (positive = away from the user,
    /// which dollies closer).
    pub fn wheel(&mut self, lines: f32) {
        self.orbit.dolly(lines);
        self.a11y_moved = true;
    }

    /// The modifier keys held now.
    pub fn set_modifiers(&mut self, modifiers: Modifiers) {
        self.modifiers = modifiers;
    }

    /// A key went down (`pressed`) or up; goes to the focused widget (Tab
    /// moves the focus).
    pub fn key(&mut self, key: Key, pressed: bool, repeat: bool) {
        let event = if pressed {
            KeyEvent::press(key)
        } else {
            KeyEvent::release(key)
        };
        let event = KeyEvent {
            repeat,
            ..event.with_modifiers(self.modifiers)
        };
        self.panel.ui_mut().key_event(event);
    }

    /// Text typed (already composed by the platform), for the focused field.
    pub fn text(&mut self, text: &str) {
        self.panel.ui_mut().text_event(text);
    }

    fn send(&mut self, input: PointerInput) {
        let Some(p) = self.cursor else {
            return;
        };
        let ray = self.orbit.ray(p, self.viewport);
        self.panel.pointer_ray(MOUSE, &ray, input);
    }

    /// Where canvas texel `texel` is seen in the window (through the effect
    /// warp, the screen's shape and the camera), pixels.
    pub fn window_point_of_texel(&self, texel: Vec2) -> Option<Vec2> {
        let p = self.panel.texel_to_world(texel)?;
        project_to_window(p.position, self.view_proj(), self.viewport)
    }

    /// Where the centre of `widget` is seen in the window, pixels; `None`
    /// for a widget not placed or not visible.
    pub fn window_point(&self, widget: WidgetId) -> Option<Vec2> {
        let rect = self.panel.ui().rect(widget)?;
        self.window_point_of_texel(rect.center())
    }

    /// The items of the resolution dropdown's open list (empty when closed).
    pub fn dropdown_items(&self) -> Vec<WidgetId> {
        self.panel
            .ui()
            .widget::<Dropdown>(self.menu.resolution)
            .map(Dropdown::list_items)
            .unwrap_or_default()
    }

    /// Advances time by `dt` seconds, updates and renders the UI: the damage
    /// to upload and the actions emitted.
    pub fn frame(&mut self, dt: f32) -> Frame {
        let dt = if dt.is_finite() {
            dt.clamp(0.0, 0.25)
        } else {
            0.0
        };
        self.time += dt;
        self.panel.ui_mut().advance(dt);
        self.panel.set_effect_time(self.time);
        self.panel.update();
        let damage = self.panel.render().rects().to_vec();
        let events: Vec<ActionEvent> = self.panel.ui_mut().drain_actions().collect();
        Frame {
            damage,
            actions: events.iter().map(|e| self.describe(e)).collect(),
        }
    }

    /// The UI canvas (premultiplied RGBA8, sRGB-encoded values).
    pub fn canvas(&self) -> &Canvas {
        self.panel.canvas()
    }

    /// The UI texture's size, texels (known before the first frame).
    pub fn canvas_size(&self) -> (u32, u32) {
        self.panel.texture_size()
    }

    /// The effect's uniforms for this frame (the screen shader's `u`).
    pub fn crt_uniforms(&self) -> Option<CrtUniforms> {
        let frame = self.panel.effect_frame()?;
        let (w, h) = self.panel.texture_size();
        Some(CrtUniforms::new(&frame, w, h))
    }

    fn name_of(&self, id: WidgetId) -> &'static str {
        let m = &self.menu;
        [
            (m.new_game, "NEW GAME"),
            (m.continue_, "CONTINUE"),
            (m.quit, "QUIT"),
            (m.resolution, "Resolution"),
            (m.scanlines, "Scanlines"),
            (m.volume, "Volume"),
            (m.name, "Name"),
        ]
        .iter()
        .find(|(w, _)| *w == id)
        .map_or("?", |(_, n)| n)
    }

    /// `Clicked CONTINUE`, `Selected 1280 × 720`, …
    fn describe(&self, e: &ActionEvent) -> String {
        let who = self.name_of(e.widget);
        match &e.action {
            Action::Clicked => format!("Clicked {who}"),
            Action::Toggled(on) => format!("Toggled {who} {on}"),
            Action::Selected(i) if e.widget == self.menu.resolution => format!(
                "Selected {who} {}",
                RESOLUTIONS.get(*i).copied().unwrap_or("?")
            ),
            Action::Selected(i) => format!("Selected {who} {i}"),
            Action::ValueChanged(v) => format!("ValueChanged {who} {v:.2}"),
            Action::TextChanged(t) => format!("TextChanged {who} {t:?}"),
            Action::Submitted(t) => format!("Submitted {who} {t:?}"),
            other => format!("{other:?} {who}"),
        }
    }

    /// The accessibility changes for the window's adapter, every node's
    /// bounds in **window pixels** (each widget's box as the camera sees it
    /// on the curved screen, [`Panel::accessibility_window_bounds`]); after
    /// a camera move or resize, and with `full`, the whole tree. `None` when
    /// nothing changed.
    pub fn accessibility_update(&mut self, full: bool) -> Option<TreeUpdate> {
        let mut update = if full || self.a11y_moved {
            self.a11y_moved = false;
            self.panel.ui_mut().accessibility_full_update()
        } else {
            self.panel.ui_mut().accessibility_update()?
        };
        let view_proj = self.view_proj();
        let whole = Rect::from_min_max(Vec2::ZERO, self.viewport);
        for (id, node) in &mut update.nodes {
            if *id == ROOT_NODE_ID {
                node.set_bounds(rect_to_accesskit(whole));
                node.clear_transform();
                continue;
            }
            let bounds = widget_id(*id).and_then(|w| {
                self.panel
                    .accessibility_window_bounds(w, view_proj, self.viewport)
            });
            match bounds {
                Some(b) => node.set_bounds(rect_to_accesskit(b)),
                None => node.clear_bounds(),
            }
            node.clear_transform();
        }
        Some(update)
    }

    /// An action from the screen reader (focus, click, set value…).
    pub fn accessibility_action(&mut self, request: ActionRequest) -> bool {
        self.panel.ui_mut().accessibility_action(request)
    }
}
