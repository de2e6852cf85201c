//! The TV menu of `tv_window` in a Bevy scene: the game menu on the bulged
//! CRT screen (the screen's tessellated sphere cap is the Bevy mesh the
//! panel hit-tests through Bevy's mesh picking), the CRT effect per fragment
//! as a Bevy material, mouse picking, an orbit camera (right-drag orbits,
//! the wheel dollies), keys into the focused menu.
//!
//! ```text
//! cargo run --manifest-path examples/bevy_host/Cargo.toml --example bevy_tv
//! cargo run --manifest-path examples/bevy_host/Cargo.toml --example bevy_tv -- \
//!     --frames 30 --screenshot target/bevy_tv.png
//! ```
//!
//! `--frames N` runs N frames, printing each frame's upload, then exits
//! (after writing `--screenshot PATH`, a PNG of the window, when given).
//! `--hover` aims a scripted pointer at CONTINUE (for the picture; the
//! mouse works as well); `--own-surface` hit-tests the analytic sphere cap
//! instead of the mesh; `--size WxH` sets the window.

use std::error::Error;
use std::path::PathBuf;
use std::process::ExitCode;

use bevy::core_pipeline::tonemapping::Tonemapping;
use bevy::input::mouse::{AccumulatedMouseMotion, AccumulatedMouseScroll, MouseScrollUnit};
use bevy::prelude::*;
use bevy::render::RenderPlugin;
use bevy::render::view::screenshot::{Screenshot, ScreenshotCaptured, save_to_disk};
use bevy::window::{ExitCondition, WindowResolution};
use diegetic::{Action, Crt, Panel, PointerId};
use diegetic_bevy::{
    DiegeticAction, DiegeticPanel, DiegeticPlugin, DiegeticPointer, DiegeticUploadStats, PanelLook,
    PanelSurface, convert,
};

#[path = "../../common/menu.rs"]
#[allow(
    dead_code,
    reason = "shared with other examples; not every item is used here"
)]
mod menu;
#[path = "../../tv_menu/scene.rs"]
#[allow(
    dead_code,
    reason = "shared with other examples; not every item is used here"
)]
mod scene;

/// Command-line options.
#[derive(Resource, Clone, Debug)]
struct Options {
    frames: Option<u32>,
    screenshot: Option<PathBuf>,
    size: (u32, u32),
    hover: bool,
    own_surface: bool,
}

fn parse_args() -> Result<Options, Box<dyn Error>> {
    let mut o = Options {
        frames: None,
        screenshot: None,
        size: (960, 720),
        hover: false,
        own_surface: false,
    };
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = || args.next().ok_or_else(|| format!("{a} needs a value"));
        match a.as_str() {
            "--frames" => o.frames = Some(value()?.parse()?),
            "--screenshot" => o.screenshot = Some(PathBuf::from(value()?)),
            "--hover" => o.hover = true,
            "--own-surface" => o.own_surface = true,
            "--size" => {
                let v = value()?;
                let (w, h) = v.split_once('x').ok_or("--size takes WxH")?;
                o.size = (w.parse()?, h.parse()?);
                if o.size.0 == 0 || o.size.1 == 0 {
                    return Err("--size must not be 0".into());
                }
            }
            "--help" | "-h" => {
                println!(
                    "bevy_tv [--size WxH] [--frames N] [--screenshot PATH] [--hover] [--own-surface]"
                );
                std::process::exit(0);
            }
            other => return Err(format!("unknown argument {other}").into()),
        }
    }
    Ok(o)
}

/// The CRT look of the screen (as in `tv_window`).
fn effect() -> Crt {
    Crt {
        curvature: 0.12,
        ..Crt::subtle()
    }
}

/// The menu's widget ids, for naming actions.
#[derive(Resource, Clone, Copy, Debug)]
struct MenuIds(menu::Menu);

/// The screen entity.
#[derive(Resource, Clone, Copy, Debug)]
struct Screen(Entity);

/// The camera on a sphere around a target point.
#[derive(Component, Clone, Copy, Debug)]
struct Orbit {
    target: Vec3,
    yaw: f32,
    pitch: f32,
    distance: f32,
}

impl Orbit {
    fn looking(eye: Vec3, target: Vec3) -> Self {
        let d = eye - target;
        let distance = d.length();
        Self {
            target,
            yaw: d.x.atan2(d.z),
            pitch: (d.y / distance).asin(),
            distance,
        }
    }

    fn transform(&self) -> Transform {
        let dir = Vec3::new(
            self.yaw.sin() * self.pitch.cos(),
            self.pitch.sin(),
            self.yaw.cos() * self.pitch.cos(),
        );
        Transform::from_translation(self.target + dir * self.distance)
            .looking_at(self.target, Vec3::Y)
    }
}

/// Frames run so far, for `--frames`.
#[derive(Resource, Default)]
struct FrameCounter(u32);

fn run() -> Result<(), Box<dyn Error>> {
    let options = parse_args()?;
    let (w, h) = options.size;
    // Scripted runs compile pipelines before drawing with them, so frame N
    // shows the whole scene on any machine (asynchronously, lavapipe in a
    // debug build needs about a hundred frames before anything appears).
    let sync_pipelines = options.frames.is_some();
    let exit = App::new()
        .add_plugins(
            DefaultPlugins
                .set(WindowPlugin {
                    primary_window: Some(Window {
                        title: "diegetic · bevy_tv".into(),
                        resolution: WindowResolution::new(w, h),
                        ..default()
                    }),
                    exit_condition: ExitCondition::OnPrimaryClosed,
                    ..default()
                })
                .set(RenderPlugin {
                    synchronous_pipeline_compilation: sync_pipelines,
                    ..default()
                }),
        )
        .add_plugins(DiegeticPlugin)
        .insert_resource(ClearColor(Color::srgb(0.05, 0.05, 0.06)))
        .insert_resource(options)
        .init_resource::<FrameCounter>()
        .add_systems(Startup, setup)
        .add_systems(Update, (orbit, actions, scripted))
        .run();
    match exit {
        AppExit::Success => Ok(()),
        AppExit::Error(code) => Err(format!("the app exited with code {code}").into()),
    }
}

fn quad_mesh(q: &diegetic::QuadSurface) -> Mesh {
    let (p, uv, i) = q.tessellate(1);
    convert::mesh_from_triangles(&p, &uv, &i)
}

fn setup(
    mut commands: Commands,
    mut meshes: ResMut<Assets<Mesh>>,
    mut materials: ResMut<Assets<StandardMaterial>>,
    options: Res<Options>,
) {
    let built = (|| -> Result<_, Box<dyn Error>> {
        let (ui, ids) = menu::build_menu()?;
        Ok((ui, ids, scene::screen()?, scene::cabinet()?))
    })();
    let (ui, ids, screen, cabinet) = match built {
        Ok(b) => b,
        Err(e) => {
            error!("bevy_tv: cannot build the scene: {e}");
            commands.write_message(AppExit::error());
            return;
        }
    };
    // The screen: the same sphere cap the windowed host hit-tests
    // analytically, as a Bevy mesh fine enough that the difference is far
    // below a texel.
    let (p, uv, i) = screen.tessellate(64);
    let screen_mesh = meshes.add(convert::mesh_from_triangles(&p, &uv, &i));
    let panel = Panel::new(ui, screen).with_effect(effect());
    let surface = if options.own_surface {
        PanelSurface::Own
    } else {
        PanelSurface::FromMesh
    };
    let entity = commands
        .spawn((
            Mesh3d(screen_mesh),
            DiegeticPanel::new(panel)
                .with_surface(surface)
                .with_look(PanelLook::Crt),
            Transform::IDENTITY,
        ))
        .id();
    commands.insert_resource(Screen(entity));
    commands.insert_resource(MenuIds(ids));

    let matte = |c: diegetic::glam::Vec3| StandardMaterial {
        base_color: Color::linear_rgb(c.x, c.y, c.z),
        perceptual_roughness: 0.8,
        // The cabinet's quads are seen from both sides while orbiting.
        cull_mode: None,
        double_sided: true,
        ..default()
    };
    for (quad, color) in &cabinet.quads {
        commands.spawn((
            Mesh3d(meshes.add(quad_mesh(quad))),
            MeshMaterial3d(materials.add(matte(*color))),
        ));
    }
    for (knob, color) in &cabinet.knobs {
        let (p, uv, i) = knob.tessellate(16);
        commands.spawn((
            Mesh3d(meshes.add(convert::mesh_from_triangles(&p, &uv, &i))),
            MeshMaterial3d(materials.add(matte(*color))),
        ));
    }
    commands.spawn((
        DirectionalLight {
            illuminance: 2500.0,
            ..default()
        },
        Transform::from_xyz(1.0, 2.0, 1.5).looking_at(Vec3::ZERO, Vec3::Y),
    ));
    commands.insert_resource(GlobalAmbientLight {
        color: Color::WHITE,
        brightness: 120.0,
        ..default()
    });
    let orbit = Orbit::looking(Vec3::new(0.42, 0.2, 1.25), Vec3::new(0.0, -0.03, 0.0));
    commands.spawn((
        Camera3d::default(),
        Projection::Perspective(PerspectiveProjection {
            fov: 38f32.to_radians(),
            ..default()
        }),
        // The UI's colours are authored for display as they are: no
        // tone curve (and no LUT feature to build).
        Tonemapping::None,
        orbit.transform(),
        orbit,
    ));
    if options.hover {
        commands.spawn(DiegeticPointer::new(PointerId(9)));
    }
}

/// Right-drag orbits, the wheel dollies.
fn orbit(
    buttons: Res<ButtonInput<MouseButton>>,
    motion: Res<AccumulatedMouseMotion>,
    scroll: Res<AccumulatedMouseScroll>,
    mut cameras: Query<(&mut Orbit, &mut Transform)>,
) {
    for (mut o, mut t) in &mut cameras {
        if buttons.pressed(MouseButton::Right) {
            o.yaw -= motion.delta.x * 0.005;
            o.pitch = (o.pitch + motion.delta.y * 0.005).clamp(-1.4, 1.4);
        }
        let lines = match scroll.unit {
            MouseScrollUnit::Line => scroll.delta.y,
            MouseScrollUnit::Pixel => scroll.delta.y / 40.0,
        };
        o.distance = (o.distance * 0.9f32.powf(lines)).clamp(0.3, 6.0);
        *t = o.transform();
    }
}

/// Prints what the menu did; QUIT quits.
fn actions(
    mut actions: MessageReader<DiegeticAction>,
    ids: Option<Res<MenuIds>>,
    mut exit: MessageWriter<AppExit>,
) {
    let Some(ids) = ids else {
        return;
    };
    let m = ids.0;
    for a in actions.read() {
        let name = [
            (m.new_game, "NEW GAME"),
            (m.continue_, "CONTINUE"),
            (m.quit, "QUIT"),
            (m.resolution, "Resolution"),
            (m.scanlines, "Scanlines"),
            (m.volume, "Volume"),
            (m.name, "Name"),
        ]
        .iter()
        .find(|(w, _)| *w == a.widget)
        .map_or("?", |(_, n)| n);
        println!("action: {:?} {name}", a.action);
        if a.widget == m.quit && a.action == Action::Clicked {
            exit.write(AppExit::Success);
        }
    }
}

/// `--frames`, `--screenshot` and `--hover`.
#[expect(
    clippy::too_many_arguments,
    reason = "a Bevy system: each parameter is one resource it touches"
)]
fn scripted(
    mut commands: Commands,
    options: Res<Options>,
    mut counter: ResMut<FrameCounter>,
    stats: Res<DiegeticUploadStats>,
    screen: Option<Res<Screen>>,
    ids: Option<Res<MenuIds>>,
    panels: Query<&DiegeticPanel>,
    mut pointers: Query<&mut DiegeticPointer>,
    mut exit: MessageWriter<AppExit>,
) {
    let Some(frames) = options.frames else {
        return;
    };
    counter.0 += 1;
    println!(
        "frame {}: uploaded {} bytes in {} rects (total {}, written to the GPU {})",
        counter.0,
        stats.queued_last_frame,
        stats.rects_last_frame,
        stats.queued_total,
        stats.written_total()
    );
    if options.hover
        && let (Some(screen), Some(ids)) = (screen, ids)
        && let Ok(dp) = panels.get(screen.0)
    {
        // Aim from the camera's start position at CONTINUE's centre, where
        // the eye sees it through the warp.
        let target = {
            let panel = dp.panel();
            panel
                .ui()
                .rect(ids.0.continue_)
                .and_then(|r| panel.texel_to_world(r.center()))
                .map(|p| convert::bevy_vec3(p.position))
        };
        if let Some(target) = target {
            let eye = Vec3::new(0.42, 0.2, 1.25);
            for mut p in &mut pointers {
                p.aim(eye, target - eye);
            }
        }
    }
    if counter.0 == frames {
        match &options.screenshot {
            Some(path) => {
                if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty())
                    && let Err(e) = std::fs::create_dir_all(dir)
                {
                    error!("bevy_tv: cannot create {}: {e}", dir.display());
                }
                let shown = path.display().to_string();
                commands
                    .spawn(Screenshot::primary_window())
                    .observe(save_to_disk(path.clone()))
                    .observe(
                        move |_: On<ScreenshotCaptured>, mut exit: MessageWriter<AppExit>| {
                            println!("wrote {shown}");
                            exit.write(AppExit::Success);
                        },
                    );
            }
            None => {
                exit.write(AppExit::Success);
            }
        }
    }
    // A screenshot takes a few frames; give up if it never arrives.
    if counter.0 > frames + 120 {
        error!("bevy_tv: the screenshot never arrived");
        exit.write(AppExit::error());
    }
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("bevy_tv failed: {e}");
            ExitCode::FAILURE
        }
    }
}
