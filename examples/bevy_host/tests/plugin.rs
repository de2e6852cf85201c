//! The plugin in a real headless Bevy `App` (no window, no GPU):
//! `MinimalPlugins` plus the asset, mesh, image, transform and visibility
//! plugins it needs. Pointers are `DiegeticPointer` entities whose rays are
//! cast by Bevy's mesh picking against a curved mesh (a tessellated
//! spherical cap), and a game system collects `DiegeticAction`s.

use bevy::asset::AssetPlugin;
use bevy::camera::visibility::VisibilityPlugin;
use bevy::image::ImagePlugin;
use bevy::mesh::MeshPlugin;
use bevy::prelude::*;
use bevy::transform::TransformPlugin;
use diegetic::panel::Contact;
use diegetic::surface::UvIndex;
use diegetic::{Action, PointerId, Size, SphereCapSurface, Ui, WidgetId};
use diegetic_bevy::{
    DiegeticAction, DiegeticPanel, DiegeticPlugin, DiegeticPointer, DiegeticPointerEvent,
    DiegeticUploadStats, convert,
};
use diegetic_widgets::{Button, Column, CrossAxisAlignment, Slider, TextInput};

/// Canvas size, texels.
const CANVAS: (f32, f32) = (320.0, 240.0);

/// The curved screen: 2 × 1.5 world units on its projection plane, bulging
/// 0.25 towards +Z, tessellated 24 × 24 (mesh space).
struct Screen {
    positions: Vec<diegetic::glam::Vec3>,
    uvs: Vec<diegetic::glam::Vec2>,
    indices: Vec<u32>,
}

impl Screen {
    fn new() -> Self {
        let cap = SphereCapSurface::from_bulge(2.0, 1.5, 0.25).expect("cap");
        let (positions, uvs, indices) = cap.tessellate(24);
        Self {
            positions,
            uvs,
            indices,
        }
    }

    fn mesh(&self) -> Mesh {
        convert::mesh_from_triangles(&self.positions, &self.uvs, &self.indices)
    }

    /// The mesh-space point carrying canvas texel `texel` (on the mesh's
    /// triangles, not the analytic cap), computed independently of the plugin.
    fn point_of_texel(&self, texel: diegetic::glam::Vec2) -> diegetic::glam::Vec3 {
        let uv = texel / diegetic::glam::Vec2::new(CANVAS.0, CANVAS.1);
        UvIndex::new(&self.uvs, &self.indices)
            .expect("index")
            .locate(uv, &self.positions)
            .expect("on the mesh")
            .position
    }
}

/// Ids of the test UI's widgets.
#[derive(Clone, Copy, Debug)]
struct Widgets {
    play: WidgetId,
    quit: WidgetId,
    left: WidgetId,
    right: WidgetId,
    name: WidgetId,
}

fn ui() -> (Ui, Widgets) {
    let mut ui = Ui::new(Size::new(CANVAS.0, CANVAS.1));
    let root = ui.set_root(
        Column::new()
            .gap(12.0)
            .padding(diegetic::Insets::symmetric(20.0, 20.0))
            .cross_alignment(CrossAxisAlignment::Stretch),
    );
    let play = ui.add_child(root, Button::new("PLAY")).expect("play");
    let quit = ui.add_child(root, Button::new("QUIT")).expect("quit");
    let left = ui
        .add_child(root, Slider::new(0.0..=1.0).with_value(0.5))
        .expect("left");
    let right = ui
        .add_child(root, Slider::new(0.0..=1.0).with_value(0.5))
        .expect("right");
    let name = ui.add_child(root, TextInput::new()).expect("name");
    (
        ui,
        Widgets {
            play,
            quit,
            left,
            right,
            name,
        },
    )
}

/// What the game system saw.
#[derive(Resource, Default)]
struct Seen(Vec<DiegeticAction>);

fn collect(mut actions: MessageReader<DiegeticAction>, mut seen: ResMut<Seen>) {
    seen.0.extend(actions.read().cloned());
}

/// Pointer outcomes of the last frame.
#[derive(Resource, Default)]
struct Outcomes(Vec<DiegeticPointerEvent>);

fn outcomes(mut events: MessageReader<DiegeticPointerEvent>, mut out: ResMut<Outcomes>) {
    out.0.clear();
    out.0.extend(events.read().copied());
}

struct World {
    app: App,
    screen: Screen,
    panel: Entity,
    widgets: Widgets,
}

fn app() -> App {
    let mut app = App::new();
    app.add_plugins((
        MinimalPlugins,
        AssetPlugin::default(),
        ImagePlugin::default(),
        MeshPlugin,
        TransformPlugin,
        VisibilityPlugin,
        DiegeticPlugin,
    ))
    .init_resource::<Seen>()
    .init_resource::<Outcomes>()
    // The game system reads actions in Update (those of the frame before);
    // the outcomes are read in Last, in the frame that made them.
    .add_systems(Update, collect)
    .add_systems(Last, outcomes);
    app
}

fn world(transform: Transform) -> World {
    world_with(transform, |panel| panel)
}

/// A world whose panel is made by `make` from the test UI's panel (on the
/// mesh, no effect).
fn world_with(transform: Transform, make: impl FnOnce(DiegeticPanel) -> DiegeticPanel) -> World {
    let mut app = app();
    let screen = Screen::new();
    let mesh = app
        .world_mut()
        .resource_mut::<Assets<Mesh>>()
        .add(screen.mesh());
    let (ui, widgets) = ui();
    let panel = app
        .world_mut()
        .spawn((Mesh3d(mesh), make(DiegeticPanel::from_ui(ui)), transform))
        .id();
    // Attach (surface, texture) and lay out.
    app.update();
    app.update();
    World {
        app,
        screen,
        panel,
        widgets,
    }
}

impl World {
    fn panel(&self) -> &DiegeticPanel {
        self.app
            .world()
            .get::<DiegeticPanel>(self.panel)
            .expect("panel")
    }

    fn model(&self) -> Mat4 {
        self.app
            .world()
            .get::<GlobalTransform>(self.panel)
            .expect("transform")
            .to_matrix()
    }

    /// The world point where canvas texel `texel` is on the mesh.
    fn world_point(&self, texel: diegetic::glam::Vec2) -> Vec3 {
        let p = convert::bevy_vec3(self.screen.point_of_texel(texel));
        self.model().transform_point3(p)
    }

    fn center(&self, widget: WidgetId) -> diegetic::glam::Vec2 {
        self.panel()
            .panel()
            .ui()
            .rect(widget)
            .expect("placed")
            .center()
    }

    /// A ray towards `target` from 3 units in front of it (along the
    /// panel's +Z) and slightly off-axis, so it meets the curve obliquely.
    fn aim_at(&mut self, pointer: Entity, target: Vec3) {
        let front = self.model().transform_vector3(Vec3::new(0.3, 0.2, 3.0));
        let mut p = self
            .app
            .world_mut()
            .get_mut::<DiegeticPointer>(pointer)
            .expect("pointer");
        p.aim(target + front, -front);
    }

    fn press(&mut self, pointer: Entity, pressed: bool) {
        self.app
            .world_mut()
            .get_mut::<DiegeticPointer>(pointer)
            .expect("pointer")
            .pressed = pressed;
    }

    fn pointer(&mut self, id: PointerId) -> Entity {
        self.app.world_mut().spawn(DiegeticPointer::new(id)).id()
    }

    fn frame(&mut self) {
        self.app.update();
    }

    fn seen(&self) -> &[DiegeticAction] {
        &self.app.world().resource::<Seen>().0
    }

    fn outcomes(&self) -> &[DiegeticPointerEvent] {
        &self.app.world().resource::<Outcomes>().0
    }

    fn stats(&self) -> DiegeticUploadStats {
        self.app.world().resource::<DiegeticUploadStats>().clone()
    }

    fn slider(&self, id: WidgetId) -> f32 {
        self.panel()
            .panel()
            .ui()
            .widget::<Slider>(id)
            .expect("slider")
            .value()
    }

    /// Clicks `target` (canvas texel) with `pointer`: aim, press, release.
    fn click(&mut self, pointer: Entity, texel: diegetic::glam::Vec2) {
        let p = self.world_point(texel);
        self.aim_at(pointer, p);
        self.frame();
        self.press(pointer, true);
        self.frame();
        self.press(pointer, false);
        self.frame();
        // The game system reads the messages of the frame before.
        self.frame();
    }
}

#[test]
fn a_ray_click_reaches_a_game_system() {
    let mut w = world(Transform::IDENTITY);
    assert!(w.panel().is_attached());
    let hand = w.pointer(PointerId::RIGHT_HAND);
    let quit = w.center(w.widgets.quit);
    w.click(hand, quit);
    let clicks: Vec<_> = w
        .seen()
        .iter()
        .filter(|a| a.action == Action::Clicked)
        .collect();
    assert_eq!(clicks.len(), 1, "{:?}", w.seen());
    assert_eq!(clicks[0].entity, w.panel);
    assert_eq!(clicks[0].widget, w.widgets.quit);
}

#[test]
fn hits_are_exact_on_the_curved_mesh_and_after_moving_it() {
    let placements = [
        Transform::IDENTITY,
        Transform::from_xyz(3.0, -1.0, -4.0)
            .with_rotation(Quat::from_euler(EulerRot::YXZ, 0.7, -0.3, 0.2))
            .with_scale(Vec3::new(1.5, 0.8, 1.2)),
    ];
    let mut w = world(placements[0]);
    let hand = w.pointer(PointerId::LEFT_HAND);
    for (i, t) in placements.iter().enumerate() {
        *w.app
            .world_mut()
            .get_mut::<Transform>(w.panel)
            .expect("transform") = *t;
        // Propagate the new transform before aiming at the moved mesh.
        w.frame();
        for texel in [
            diegetic::glam::Vec2::new(17.25, 31.5),
            diegetic::glam::Vec2::new(160.0, 120.0),
            diegetic::glam::Vec2::new(301.5, 222.75),
        ] {
            let p = w.world_point(texel);
            w.aim_at(hand, p);
            w.frame();
            let out = w
                .outcomes()
                .iter()
                .find(|o| o.pointer == PointerId::LEFT_HAND)
                .expect("an outcome")
                .outcome;
            assert_eq!(out.contact, Contact::Canvas, "placement {i}");
            let got = out.texel.expect("texel");
            assert!(
                (got - texel).length() < 2e-2,
                "placement {i}: aimed at {texel}, landed at {got}"
            );
        }
        let play = w.center(w.widgets.play);
        w.click(hand, play);
        let clicked = w
            .seen()
            .iter()
            .filter(|a| a.widget == w.widgets.play && a.action == Action::Clicked)
            .count();
        assert_eq!(clicked, i + 1, "placement {i}");
    }
}

#[test]
fn a_drag_continues_past_the_edge() {
    let mut w = world(Transform::from_xyz(0.0, 0.0, -2.0));
    let hand = w.pointer(PointerId::RIGHT_HAND);
    let start = w.center(w.widgets.left);
    let p = w.world_point(start);
    w.aim_at(hand, p);
    w.frame();
    w.press(hand, true);
    w.frame();
    // Sweep right, past the mesh's right edge into empty space.
    let right_edge = w.world_point(diegetic::glam::Vec2::new(CANVAS.0 - 0.5, start.y));
    for k in 1..=6 {
        let target = p + (right_edge - p) * (k as f32 * 0.4);
        w.aim_at(hand, target);
        w.frame();
    }
    let last = w
        .outcomes()
        .iter()
        .find(|o| o.input == diegetic::PointerInput::Move)
        .expect("outcome")
        .outcome;
    assert_eq!(last.contact, Contact::PastEdge, "{last:?}");
    assert!(last.texel.expect("texel").x > CANVAS.0, "{last:?}");
    assert_eq!(w.slider(w.widgets.left), 1.0);
    // Back inside, and released: the capture ends where the ray is.
    w.aim_at(hand, p);
    w.frame();
    assert!((w.slider(w.widgets.left) - 0.5).abs() < 0.05);
    w.press(hand, false);
    w.frame();
    let panel = w.panel().panel();
    assert_eq!(panel.ui().captured(PointerId::RIGHT_HAND), None);
    assert_eq!(panel.ui().pressed(PointerId::RIGHT_HAND), None);
}

#[test]
fn two_pointers_drag_two_sliders_at_once() {
    let mut w = world(Transform::IDENTITY);
    let a = w.pointer(PointerId::LEFT_HAND);
    let b = w.pointer(PointerId::RIGHT_HAND);
    let (ca, cb) = (w.center(w.widgets.left), w.center(w.widgets.right));
    let (pa, pb) = (w.world_point(ca), w.world_point(cb));
    w.aim_at(a, pa);
    w.aim_at(b, pb);
    w.frame();
    w.press(a, true);
    w.press(b, true);
    w.frame();
    // Opposite directions, in the same frames.
    let rect = w.panel().panel().ui().rect(w.widgets.left).expect("rect");
    let (lo, hi) = (rect.min.x + 2.0, rect.max.x - 2.0);
    for k in 1..=4 {
        let t = k as f32 / 4.0;
        let ta = w.world_point(diegetic::glam::Vec2::new(ca.x + (lo - ca.x) * t, ca.y));
        let tb = w.world_point(diegetic::glam::Vec2::new(cb.x + (hi - cb.x) * t, cb.y));
        w.aim_at(a, ta);
        w.aim_at(b, tb);
        w.frame();
    }
    let (va, vb) = (w.slider(w.widgets.left), w.slider(w.widgets.right));
    assert!(va < 0.1, "left slider {va}");
    assert!(vb > 0.9, "right slider {vb}");
    w.press(a, false);
    w.press(b, false);
    w.frame();
    w.frame();
    let changed = |id| {
        w.seen()
            .iter()
            .any(|e| e.widget == id && matches!(e.action, Action::ValueChanged(_)))
    };
    assert!(changed(w.widgets.left) && changed(w.widgets.right));
}

#[test]
fn an_idle_frame_uploads_nothing() {
    let mut w = world(Transform::IDENTITY);
    let s = w.stats();
    // The first frame uploaded the whole canvas and its mip chain, once.
    let whole = (CANVAS.0 * CANVAS.1 * 4.0) as u64;
    let (cw, ch) = (CANVAS.0 as u32, CANVAS.1 as u32);
    let chain: u64 = (0..diegetic::render::mips::mip_level_count(cw, ch))
        .map(|l| {
            let (w, h) = diegetic::render::mips::mip_size(cw, ch, l);
            u64::from(w * h * 4)
        })
        .sum();
    assert_eq!(s.queued_total, chain, "{s:?}");
    assert_eq!(s.frames_with_uploads, 1, "{s:?}");
    // A pointer resting on a button: its hover repaints once, then nothing.
    let hand = w.pointer(PointerId::RIGHT_HAND);
    let p = w.world_point(w.center(w.widgets.play));
    w.aim_at(hand, p);
    w.frame();
    let hover = w.stats();
    assert!(hover.queued_last_frame > 0, "the hover repaint: {hover:?}");
    assert!(
        hover.queued_last_frame < whole / 4,
        "only the button's rect: {hover:?}"
    );
    for _ in 0..5 {
        w.frame();
        let s = w.stats();
        assert_eq!(s.queued_last_frame, 0, "{s:?}");
        assert_eq!(s.rects_last_frame, 0, "{s:?}");
    }
    assert_eq!(w.stats().queued_total, hover.queued_total);
}

/// The first text a panel's widget `id` reported in a `TextChanged`.
fn texts(w: &World, id: WidgetId) -> Vec<String> {
    w.seen()
        .iter()
        .filter(|a| a.widget == id)
        .filter_map(|a| match &a.action {
            Action::TextChanged(t) => Some(t.clone()),
            _ => None,
        })
        .collect()
}

#[test]
fn keys_and_text_go_to_the_clicked_panel() {
    use bevy::input::ButtonState;
    use bevy::input::keyboard::{Key, KeyboardInput};
    let mut w = world(Transform::IDENTITY);
    let hand = w.pointer(PointerId::RIGHT_HAND);
    let field = w.center(w.widgets.name);
    w.click(hand, field);
    assert_eq!(
        w.app.world().resource::<diegetic_bevy::DiegeticFocus>().0,
        Some(w.panel)
    );
    let key = |logical_key: Key, key_code: KeyCode, text: Option<&str>, state| KeyboardInput {
        key_code,
        logical_key,
        state,
        text: text.map(Into::into),
        repeat: false,
        window: Entity::PLACEHOLDER,
    };
    for (k, code, t) in [
        (Key::Character("h".into()), KeyCode::KeyH, Some("h")),
        (Key::Character("i".into()), KeyCode::KeyI, Some("i")),
        (Key::Backspace, KeyCode::Backspace, None),
        (Key::Character("o".into()), KeyCode::KeyO, Some("o")),
    ] {
        w.app
            .world_mut()
            .write_message(key(k.clone(), code, t, ButtonState::Pressed));
        w.app
            .world_mut()
            .write_message(key(k, code, None, ButtonState::Released));
        w.frame();
    }
    w.frame();
    assert_eq!(
        texts(&w, w.widgets.name),
        ["h", "hi", "h", "ho"].map(String::from)
    );
    // Without focus, keys go nowhere.
    w.app
        .world_mut()
        .resource_mut::<diegetic_bevy::DiegeticFocus>()
        .0 = None;
    w.app.world_mut().write_message(key(
        Key::Character("x".into()),
        KeyCode::KeyX,
        Some("x"),
        ButtonState::Pressed,
    ));
    w.frame();
    w.frame();
    assert_eq!(texts(&w, w.widgets.name).len(), 4);
}

#[test]
fn the_crt_warp_is_in_the_input_path() {
    let crt = diegetic::Crt {
        curvature: 0.3,
        ..diegetic::Crt::off()
    };
    let mut w = world_with(Transform::IDENTITY, |p| {
        let mut p = p.with_look(diegetic_bevy::PanelLook::Crt);
        p.panel_mut().set_effect(Some(crt));
        p
    });
    let hand = w.pointer(PointerId::RIGHT_HAND);
    // Near the left end of PLAY, where the barrel warp moves the picture
    // by a few texels: aim where the eye sees that texel, not where the
    // unwarped canvas has it.
    let rect = w.panel().panel().ui().rect(w.widgets.play).expect("placed");
    let texel = diegetic::glam::Vec2::new(rect.min.x + 6.0, rect.center().y);
    let seen = w
        .panel()
        .panel()
        .texel_to_world(texel)
        .map(|p| convert::bevy_vec3(p.position))
        .expect("on the screen");
    let unwarped = w.world_point(texel);
    // A texel is 2 / 320 world units wide.
    assert!(
        (seen - unwarped).length() > 2.0 * 2.0 / CANVAS.0,
        "the warp moves it: {seen} vs {unwarped}"
    );
    w.aim_at(hand, seen);
    w.frame();
    let out = w.outcomes().first().expect("outcome").outcome;
    let got = out.texel.expect("texel");
    assert!(
        (got - texel).length() < 0.05,
        "landed at {got}, aimed at {texel}"
    );
    w.press(hand, true);
    w.frame();
    w.press(hand, false);
    w.frame();
    w.frame();
    assert!(
        w.seen()
            .iter()
            .any(|a| a.widget == w.widgets.play && a.action == Action::Clicked)
    );
}

#[test]
fn an_own_surface_panel_is_hit_through_its_analytic_surface() {
    let mut app = app();
    let cap = SphereCapSurface::from_bulge(2.0, 1.5, 0.25).expect("cap");
    // A coarse drawn mesh: the analytic cap, not these triangles, is hit.
    let (p, uv, i) = cap.tessellate(4);
    let mesh = app
        .world_mut()
        .resource_mut::<Assets<Mesh>>()
        .add(convert::mesh_from_triangles(&p, &uv, &i));
    let (ui, widgets) = ui();
    let panel = diegetic::Panel::new(ui, cap);
    let entity = app
        .world_mut()
        .spawn((
            Mesh3d(mesh),
            DiegeticPanel::new(panel).with_surface(diegetic_bevy::PanelSurface::Own),
            Transform::from_xyz(0.5, 0.0, -1.0),
        ))
        .id();
    app.update();
    app.update();
    let (target, texel) = {
        let dp = app.world().get::<DiegeticPanel>(entity).expect("panel");
        let panel = dp.panel();
        let texel = panel.ui().rect(widgets.play).expect("placed").center();
        let p = panel.texel_to_world(texel).expect("on the cap").position;
        (convert::bevy_vec3(p), texel)
    };
    let origin = target + Vec3::new(0.2, 0.1, 2.0);
    app.world_mut()
        .spawn(DiegeticPointer::new(PointerId::GAZE).with_ray(origin, target - origin));
    app.update();
    let out = app
        .world()
        .resource::<Outcomes>()
        .0
        .first()
        .expect("outcome")
        .outcome;
    let got = out.texel.expect("texel");
    assert!(
        (got - texel).length() < 1e-2,
        "landed at {got}, aimed at {texel}"
    );
    assert_eq!(out.hovered, Some(widgets.play));
}

#[test]
fn the_readme_lines_work_on_a_bevy_rectangle() {
    let mut app = app();
    let mut ui = Ui::new(Size::new(256.0, 128.0));
    let play = ui.set_root(Button::new("PLAY"));
    let mesh = app
        .world_mut()
        .resource_mut::<Assets<Mesh>>()
        .add(Rectangle::new(2.0, 1.0));
    let entity = app
        .world_mut()
        .spawn((Mesh3d(mesh), DiegeticPanel::from_ui(ui)))
        .id();
    app.update();
    let hand = app
        .world_mut()
        .spawn(
            DiegeticPointer::new(PointerId::RIGHT_HAND)
                .with_ray(Vec3::new(0.5, 0.25, 3.0), Vec3::NEG_Z),
        )
        .id();
    app.update();
    // Bevy's rectangle has UV (0, 0) at its top-left, as the panel assumes.
    let out = app
        .world()
        .resource::<Outcomes>()
        .0
        .first()
        .expect("outcome")
        .outcome;
    assert_eq!(out.texel, Some(diegetic::glam::Vec2::new(192.0, 32.0)));
    for pressed in [true, false] {
        app.world_mut()
            .get_mut::<DiegeticPointer>(hand)
            .expect("pointer")
            .pressed = pressed;
        app.update();
    }
    app.update();
    let seen = &app.world().resource::<Seen>().0;
    assert_eq!(
        seen.as_slice(),
        [DiegeticAction {
            entity,
            widget: play,
            action: Action::Clicked
        }]
    );
}

#[test]
fn the_crt_material_runs_the_shipped_math_unforked() {
    let source = diegetic_bevy::crt_shader_source();
    assert!(source.contains(diegetic::effects::CRT_WGSL_MATH));
    // The material declares only its bindings and entry point around it.
    assert_eq!(source.matches("fn warp(").count(), 1);
    assert_eq!(source.matches("struct CrtUniforms").count(), 1);
    // The uniform block has the size of the WGSL struct.
    assert_eq!(
        std::mem::size_of::<diegetic_bevy::CrtUniformBlock>(),
        diegetic::effects::CrtUniforms::SIZE
    );
}

#[test]
fn an_occluder_blocks_a_free_pointer_but_not_a_drag() {
    let mut w = world(Transform::IDENTITY);
    let hand = w.pointer(PointerId::RIGHT_HAND);
    let start = w.center(w.widgets.left);
    let p = w.world_point(start);
    w.aim_at(hand, p);
    w.frame();
    assert_eq!(w.outcomes().len(), 1, "hovering the slider");
    // A wall (no panel) between the pointer and the screen.
    let wall = w
        .app
        .world_mut()
        .resource_mut::<Assets<Mesh>>()
        .add(Rectangle::new(10.0, 10.0));
    let wall = w
        .app
        .world_mut()
        .spawn((Mesh3d(wall), Transform::from_xyz(0.0, 0.0, 1.0)))
        .id();
    w.frame();
    w.frame();
    assert!(w.outcomes().is_empty(), "the wall takes the ray");
    assert_eq!(w.panel().panel().ui().hovered(PointerId::RIGHT_HAND), None);
    // Without the wall, press; with it back, the drag still reaches the slider.
    w.app
        .world_mut()
        .entity_mut(wall)
        .insert(Visibility::Hidden);
    w.frame();
    w.press(hand, true);
    w.frame();
    w.app
        .world_mut()
        .entity_mut(wall)
        .insert(Visibility::Visible);
    let end = w.world_point(diegetic::glam::Vec2::new(CANVAS.0 - 25.0, start.y));
    w.aim_at(hand, end);
    w.frame();
    let out = w.outcomes().first().expect("the drag goes on").outcome;
    assert_eq!(out.contact, Contact::Canvas);
    assert!(w.slider(w.widgets.left) > 0.9);
}
