//! Pointers and keys into panels.
//!
//! Every pointer (the mouse, each [`DiegeticPointer`]) is one world-space
//! ray per frame plus button transitions. Routing, per pointer:
//!
//! - **Engaged** (a widget of some panel holds its press or capture): all
//!   its input goes to that panel. Where its ray still meets the panel's
//!   mesh, Bevy's ray cast (filtered to that entity, so an occluder cannot
//!   steal a drag) gives the hit for [`Panel::pointer_hit`]; where it does
//!   not, [`Panel::pointer_ray`] extrapolates past the edge.
//! - **Free**: the nearest hit of Bevy's ray cast over the whole scene; if
//!   that entity is a panel, its hit goes in, otherwise (nothing, or an
//!   occluder) the pointer hovers no panel. Panels with their own surface
//!   ([`PanelSurface::Own`]) compete by the distance of their own cast.
//!   The panel the pointer hovered before gets a `Leave` when it changes.

use bevy::camera::RenderTarget;
use bevy::ecs::system::SystemParam;
use bevy::input::ButtonState;
use bevy::input::keyboard::{Key as BevyKey, KeyboardInput};
use bevy::input::mouse::{MouseScrollUnit, MouseWheel};
use bevy::picking::mesh_picking::ray_cast::{MeshRayCast, MeshRayCastSettings, RayCastVisibility};
use bevy::platform::collections::HashMap;
use bevy::prelude::*;
use bevy::window::{PrimaryWindow, WindowRef};
use diegetic::{Key, KeyEvent, Modifiers, PointerButton, PointerId, PointerInput, PointerOutcome};

use crate::{DiegeticPanel, PanelSurface, convert};

/// An extra pointer — an XR hand's laser, a gamepad cursor, a scripted test
/// pointer: put it on any entity and set its ray and button every frame.
///
/// The mouse is [`PointerId::MOUSE`] (see [`DiegeticMouse`]); give every
/// other pointer its own id ([`PointerId::LEFT_HAND`], `PointerId(7)`…):
/// each id has its own hover, press and capture in every panel.
#[derive(Component, Clone, Debug)]
pub struct DiegeticPointer {
    /// Which pointer this is.
    pub id: PointerId,
    /// The pointer's ray this frame, world space; `None` when it points
    /// nowhere (tracking lost): its hover is left, and a release without a
    /// ray cancels the press (no click).
    pub ray: Option<Ray3d>,
    /// Whether its primary button (trigger, pinch) is held.
    pub pressed: bool,
    /// Scroll to deliver this frame, canvas texels (positive y moves the
    /// view down); cleared by the plugin once sent.
    pub scroll: Vec2,
    was_pressed: bool,
}

impl DiegeticPointer {
    /// A pointer with id `id`, no ray yet, not pressed.
    pub fn new(id: PointerId) -> Self {
        Self {
            id,
            ray: None,
            pressed: false,
            scroll: Vec2::ZERO,
            was_pressed: false,
        }
    }

    /// The pointer with its ray from `origin` along `direction` (world space).
    pub fn with_ray(mut self, origin: Vec3, direction: Vec3) -> Self {
        self.ray = Dir3::new(direction).ok().map(|d| Ray3d::new(origin, d));
        self
    }

    /// Points from `origin` along `direction` (world space); a zero or
    /// non-finite direction points nowhere.
    pub fn aim(&mut self, origin: Vec3, direction: Vec3) {
        self.ray = Dir3::new(direction).ok().map(|d| Ray3d::new(origin, d));
    }
}

/// The mouse as a pointer: the primary window's cursor, cast from a camera.
#[derive(Resource, Clone, Debug)]
pub struct DiegeticMouse {
    /// Whether the mouse drives panels at all.
    pub enabled: bool,
    /// The camera whose view the cursor is in; `None`: the first active
    /// camera rendering to the primary window.
    pub camera: Option<Entity>,
    /// The button that clicks and drags.
    pub button: MouseButton,
    /// Canvas texels scrolled per wheel line.
    pub texels_per_line: f32,
    /// The state last frame, for the button's transitions.
    was_pressed: bool,
}

impl Default for DiegeticMouse {
    fn default() -> Self {
        Self {
            enabled: true,
            camera: None,
            button: MouseButton::Left,
            texels_per_line: 40.0,
            was_pressed: false,
        }
    }
}

/// The panel entity keys and text go to: the one last clicked (a click on
/// no panel clears it); set it from game code to move the focus.
#[derive(Resource, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct DiegeticFocus(pub Option<Entity>);

/// What one pointer input did on a panel, for cursors, haptics and sounds.
#[derive(Message, Clone, Copy, Debug, PartialEq)]
pub struct DiegeticPointerEvent {
    /// The panel entity.
    pub entity: Entity,
    /// The pointer.
    pub pointer: PointerId,
    /// What was sent.
    pub input: PointerInput,
    /// What it did (contact, world hit, canvas texel, hovered widget).
    pub outcome: PointerOutcome,
}

/// The panel each pointer hovered last frame (to send `Leave` when it changes).
#[derive(Resource, Debug, Default)]
pub(crate) struct PointerRouting {
    hover: HashMap<PointerId, Entity>,
    /// The mouse's sample for this frame, made by `mouse_pointer`.
    mouse: Option<Sample>,
}

/// One pointer's frame: its ray and what to send.
#[derive(Debug, Clone)]
struct Sample {
    id: PointerId,
    ray: Option<Ray3d>,
    inputs: Vec<PointerInput>,
}

impl Sample {
    fn new(id: PointerId, ray: Option<Ray3d>, pressed: bool, was: bool, scroll: Vec2) -> Self {
        let mut inputs = vec![PointerInput::Move];
        if pressed && !was {
            inputs.push(PointerInput::Down(PointerButton::Primary));
        }
        if !pressed && was {
            inputs.push(PointerInput::Up(PointerButton::Primary));
        }
        if scroll != Vec2::ZERO && scroll.is_finite() {
            inputs.push(PointerInput::Scroll(convert::vec2(scroll)));
        }
        Self { id, ray, inputs }
    }
}

/// Makes the mouse's sample: cursor → camera ray, button transitions, wheel.
pub(crate) fn mouse_pointer(
    mut mouse: ResMut<DiegeticMouse>,
    mut routing: ResMut<PointerRouting>,
    windows: Query<(Entity, &Window), With<PrimaryWindow>>,
    cameras: Query<(Entity, &Camera, &GlobalTransform, Option<&RenderTarget>)>,
    buttons: Option<Res<ButtonInput<MouseButton>>>,
    mut wheel: MessageReader<MouseWheel>,
) {
    routing.mouse = None;
    let scroll_lines: f32 = wheel
        .read()
        .map(|w| match w.unit {
            MouseScrollUnit::Line => w.y,
            MouseScrollUnit::Pixel => w.y / 40.0,
        })
        .sum();
    if !mouse.enabled {
        return;
    }
    let Ok((window_entity, window)) = windows.single() else {
        return;
    };
    let on_window = |t: Option<&RenderTarget>| match t {
        // A camera without a target renders to the primary window.
        None | Some(RenderTarget::Window(WindowRef::Primary)) => true,
        Some(RenderTarget::Window(WindowRef::Entity(w))) => *w == window_entity,
        Some(_) => false,
    };
    let camera = match mouse.camera {
        Some(e) => cameras.get(e).ok(),
        None => cameras
            .iter()
            .find(|(_, c, _, t)| c.is_active && on_window(*t)),
    };
    let pressed = buttons.is_some_and(|b| b.pressed(mouse.button));
    let ray = camera.and_then(|(_, c, t, _)| {
        let cursor = window.cursor_position()?;
        c.viewport_to_world(t, cursor).ok()
    });
    // Wheel away from the user scrolls the content up (the view down is
    // positive y in diegetic).
    let scroll = Vec2::new(0.0, -scroll_lines * mouse.texels_per_line);
    routing.mouse = Some(Sample::new(
        diegetic::PointerId::MOUSE,
        ray,
        pressed,
        mouse.was_pressed,
        scroll,
    ));
    mouse.was_pressed = pressed;
}

/// Everything routing touches.
#[derive(SystemParam)]
pub(crate) struct Router<'w, 's> {
    panels: Query<'w, 's, (Entity, &'static mut DiegeticPanel)>,
    ray_cast: MeshRayCast<'w, 's>,
    focus: ResMut<'w, DiegeticFocus>,
    events: MessageWriter<'w, DiegeticPointerEvent>,
}

pub(crate) fn route_pointers(
    mut routing: ResMut<PointerRouting>,
    mut pointers: Query<&mut DiegeticPointer>,
    mut router: Router,
) {
    let mut samples: Vec<Sample> = routing.mouse.take().into_iter().collect();
    for mut p in &mut pointers {
        let scroll = std::mem::take(&mut p.scroll);
        samples.push(Sample::new(p.id, p.ray, p.pressed, p.was_pressed, scroll));
        p.was_pressed = p.pressed;
    }
    for sample in samples {
        route(&mut routing, &mut router, &sample);
    }
}

/// Where a pointer's ray lands this frame.
enum Target {
    /// A mesh panel, with Bevy's hit (triangle index, barycentrics).
    Mesh(Entity, Option<(usize, Vec3)>),
    /// A panel cast through its own surface (or a mesh panel whose ray left
    /// the mesh): [`Panel::pointer_ray`].
    Ray(Entity),
}

impl Target {
    fn entity(&self) -> Entity {
        match self {
            Self::Mesh(e, _) | Self::Ray(e) => *e,
        }
    }
}

fn route(routing: &mut PointerRouting, router: &mut Router, sample: &Sample) {
    let id = sample.id;
    let engaged = router
        .panels
        .iter()
        .find(|(_, dp)| {
            let panel = dp.panel();
            panel.ui().pressed(id).is_some() || panel.ui().captured(id).is_some()
        })
        .map(|(e, dp)| (e, dp.surface_kind()));

    let Some(ray) = sample.ray else {
        // Pointing nowhere: leave the hovered panel; a release cancels.
        let ends = sample
            .inputs
            .iter()
            .any(|i| matches!(i, PointerInput::Up(_)));
        if let Some((e, _)) = engaged
            && ends
            && let Ok((_, mut dp)) = router.panels.get_mut(e)
        {
            dp.panel_mut().pointer_cancel(id);
        }
        if let Some(e) = routing.hover.remove(&id)
            && let Ok((_, mut dp)) = router.panels.get_mut(e)
        {
            dp.panel_mut().pointer_leave(id);
        }
        return;
    };
    let world_ray = convert::ray(ray);
    let target = match engaged {
        Some((e, PanelSurface::FromMesh)) => {
            let only = |x: Entity| x == e;
            let settings = MeshRayCastSettings::default()
                .with_visibility(RayCastVisibility::Any)
                .with_filter(&only);
            let hit = router
                .ray_cast
                .cast_ray(ray, &settings)
                .first()
                .and_then(|(_, h)| Some((h.triangle_index?, h.barycentric_coords)));
            Some(match hit {
                Some(h) => Target::Mesh(e, Some(h)),
                None => Target::Ray(e),
            })
        }
        Some((e, PanelSurface::Own)) => Some(Target::Ray(e)),
        None => free_target(router, ray, &world_ray),
    };

    let target_entity = target.as_ref().map(Target::entity);
    let old = if let Some(e) = target_entity {
        routing.hover.insert(id, e)
    } else {
        routing.hover.remove(&id)
    };
    if let Some(old) = old
        && Some(old) != target_entity
        && let Ok((_, mut dp)) = router.panels.get_mut(old)
    {
        dp.panel_mut().pointer_leave(id);
    }

    let downs = sample
        .inputs
        .iter()
        .any(|i| matches!(i, PointerInput::Down(_)));
    if downs {
        router.focus.0 = target_entity;
    }
    let Some(target) = target else {
        return;
    };
    let Ok((entity, mut dp)) = router.panels.get_mut(target.entity()) else {
        return;
    };
    let hit = match target {
        Target::Mesh(_, Some((triangle, bary))) => dp.hit_from_triangle(triangle, bary, &world_ray),
        _ => None,
    };
    for &input in &sample.inputs {
        let outcome = match &hit {
            Some(h) => dp.panel_mut().pointer_hit(id, h, input),
            None => dp.panel_mut().pointer_ray(id, &world_ray, input),
        };
        router.events.write(DiegeticPointerEvent {
            entity,
            pointer: id,
            input,
            outcome,
        });
    }
}

/// The nearest thing a free pointer's ray meets, if it is a panel.
fn free_target(router: &mut Router, ray: Ray3d, world_ray: &diegetic::Ray) -> Option<Target> {
    // Own-surface panels are hit through their own surface; their drawn
    // meshes must not occlude it.
    let own: Vec<(Entity, f32)> = router
        .panels
        .iter()
        .filter(|(_, dp)| dp.surface_kind() == PanelSurface::Own && dp.is_attached())
        .filter_map(|(e, dp)| Some((e, dp.panel().cast(world_ray)?.distance)))
        .collect();
    let own_entities: Vec<Entity> = router
        .panels
        .iter()
        .filter(|(_, dp)| dp.surface_kind() == PanelSurface::Own)
        .map(|(e, _)| e)
        .collect();
    let not_own = |e: Entity| !own_entities.contains(&e);
    let settings = MeshRayCastSettings::default()
        .with_visibility(RayCastVisibility::Visible)
        .with_filter(&not_own);
    let nearest_mesh = router
        .ray_cast
        .cast_ray(ray, &settings)
        .first()
        .map(|(e, h)| (*e, h.distance, h.triangle_index, h.barycentric_coords));
    let nearest_own = own.iter().copied().min_by(|a, b| a.1.total_cmp(&b.1));
    match (nearest_mesh, nearest_own) {
        (Some((_, dm, _, _)), Some((e, d))) if d < dm => Some(Target::Ray(e)),
        (None, Some((e, _))) => Some(Target::Ray(e)),
        (Some((e, _, tri, bary)), _) => {
            let (_, dp) = router.panels.get(e).ok()?;
            (dp.is_attached() && dp.surface_kind() == PanelSurface::FromMesh)
                .then(|| Target::Mesh(e, tri.map(|t| (t, bary))))
        }
        (None, None) => None,
    }
}

/// Diegetic's key for a Bevy logical key; `None` for keys diegetic's
/// widgets do not use (function keys, modifiers alone…).
pub fn key_of(key: &BevyKey) -> Option<Key> {
    Some(match key {
        BevyKey::Enter => Key::Enter,
        BevyKey::Space => Key::Space,
        BevyKey::Escape => Key::Escape,
        BevyKey::Tab => Key::Tab,
        BevyKey::ArrowUp => Key::ArrowUp,
        BevyKey::ArrowDown => Key::ArrowDown,
        BevyKey::ArrowLeft => Key::ArrowLeft,
        BevyKey::ArrowRight => Key::ArrowRight,
        BevyKey::Home => Key::Home,
        BevyKey::End => Key::End,
        BevyKey::Backspace => Key::Backspace,
        BevyKey::Delete => Key::Delete,
        BevyKey::PageUp => Key::PageUp,
        BevyKey::PageDown => Key::PageDown,
        BevyKey::Character(s) => Key::Character(s.chars().next()?),
        _ => return None,
    })
}

/// Keys and typed text into the focused panel.
pub(crate) fn keyboard(
    mut keys: MessageReader<KeyboardInput>,
    held: Option<Res<ButtonInput<KeyCode>>>,
    focus: Res<DiegeticFocus>,
    mut panels: Query<&mut DiegeticPanel>,
) {
    let Some(mut dp) = focus.0.and_then(|e| panels.get_mut(e).ok()) else {
        keys.clear();
        return;
    };
    let modifiers = held.map_or(Modifiers::NONE, |h| Modifiers {
        shift: h.any_pressed([KeyCode::ShiftLeft, KeyCode::ShiftRight]),
        // Cmd on macOS plays Ctrl's role for the text field's shortcuts.
        ctrl: h.any_pressed([
            KeyCode::ControlLeft,
            KeyCode::ControlRight,
            KeyCode::SuperLeft,
            KeyCode::SuperRight,
        ]),
        alt: h.any_pressed([KeyCode::AltLeft, KeyCode::AltRight]),
    });
    for k in keys.read() {
        let pressed = k.state == ButtonState::Pressed;
        if let Some(key) = key_of(&k.logical_key) {
            let event = if pressed {
                KeyEvent::press(key)
            } else {
                KeyEvent::release(key)
            };
            let event = KeyEvent {
                repeat: k.repeat,
                ..event.with_modifiers(modifiers)
            };
            dp.panel_mut().ui_mut().key_event(event);
        }
        // Printable text only: Enter, Tab and Backspace arrive as keys.
        if pressed
            && let Some(text) = k.text.as_deref()
            && text.chars().all(|c| !c.is_control())
        {
            dp.panel_mut().ui_mut().text_event(text);
        }
    }
}
