//! The scripted session of the `tv_menu` example, shared with its test
//! (`tests/examples/tv_menu.rs`): a game menu on a bulged CRT screen, driven
//! only by 3D rays from a camera, through the CRT effect.

use std::error::Error;
use std::path::{Path, PathBuf};

use diegetic::effects::{CanvasRef, render_cpu};
use diegetic::glam::{Vec2, Vec3};
use diegetic::{
    Action, ActionEvent, Crt, Key, KeyEvent, Panel, PixelRect, PointerButton, PointerId,
    PointerInput, Ray, WidgetId,
};
use diegetic_widgets::{Dropdown, Slider};

// `super::`, not `crate::`: the tests include this file as a module of their
// own (`tests/examples/`), beside the modules it names.
use super::menu::{CANVAS, Menu, build_menu};
use super::scene;
use super::view::{self, Camera, Marker, Material, Object, Texture};

/// One step of the script, as printed by the example.
pub struct Step {
    /// What the script did.
    pub name: String,
    /// The canvas texel the script aimed its last ray at (where that texel
    /// is displayed through the effect).
    pub aimed: Option<Vec2>,
    /// The canvas texel the panel computed from that ray's hit: what the UI
    /// received.
    pub texel: Option<Vec2>,
    /// Type name of the widget under the pointer, if any.
    pub hit: Option<&'static str>,
    /// Actions the UI emitted during the step.
    pub actions: Vec<ActionEvent>,
    /// Damage rects repainted for the step's frame.
    pub damage: Vec<PixelRect>,
}

impl Step {
    /// Repainted texels / canvas texels.
    pub fn damage_fraction(&self) -> f32 {
        let area: u64 = self
            .damage
            .iter()
            .map(|r| u64::from(r.width) * u64::from(r.height))
            .sum();
        area as f32 / (CANVAS.0 * CANVAS.1) as f32
    }
}

/// Everything the session produced.
pub struct Report {
    /// The ids of the menu's widgets.
    pub menu: Menu,
    /// The steps in order.
    pub steps: Vec<Step>,
    /// PNGs written (empty without an output folder).
    pub images: Vec<PathBuf>,
    /// The final UI, for inspection.
    pub panel: Panel,
}

/// Where the camera stands: in front of the TV, a little to the right and above.
pub fn camera() -> Camera {
    Camera {
        eye: Vec3::new(0.42, 0.2, 1.25),
        target: Vec3::new(0.0, -0.03, 0.0),
        fov_y: 38f32.to_radians(),
    }
}

/// The CRT look of the example: curvature, scanlines, a little noise.
pub fn effect() -> Crt {
    Crt {
        curvature: 0.12,
        ..Crt::subtle()
    }
}

struct Session {
    panel: Panel,
    camera: Camera,
    time: f32,
    steps: Vec<Step>,
    images: Vec<PathBuf>,
    out: Option<PathBuf>,
    last_hit: Option<Vec3>,
    last_texel: Option<Vec2>,
}

const POINTER: PointerId = PointerId::MOUSE;

/// The snapshot that also becomes `docs/tv_menu.png` in the README.
const README_SHOT: &str = "2_dropdown_open";

impl Session {
    /// The ray from the eye to where `texel` (canvas texels) is *displayed*.
    fn ray_at(&self, texel: Vec2) -> Option<Ray> {
        let p = self.panel.texel_to_world(texel)?;
        Some(self.camera.ray_to(p.position))
    }

    fn center(&self, id: WidgetId) -> Result<Vec2, Box<dyn Error>> {
        let rect = self.panel.ui().rect(id).ok_or("widget has no rect")?;
        Ok(rect.center())
    }

    /// Sends one ray event aimed at `texel`.
    fn send(&mut self, texel: Vec2, input: PointerInput) -> Result<(), Box<dyn Error>> {
        let ray = self.ray_at(texel).ok_or("texel is not on the screen")?;
        let out = self.panel.pointer_ray(POINTER, &ray, input);
        if let Some(hit) = out.hit {
            self.last_hit = Some(hit.position);
        }
        self.last_texel = out.texel;
        Ok(())
    }

    fn click(&mut self, texel: Vec2) -> Result<(), Box<dyn Error>> {
        self.send(texel, PointerInput::Move)?;
        self.send(texel, PointerInput::Down(PointerButton::Primary))?;
        self.send(texel, PointerInput::Up(PointerButton::Primary))
    }

    /// Ends a step: renders, records what happened, advances effect time.
    fn finish(&mut self, name: &str, aimed: Option<Vec2>) {
        self.panel.update();
        let damage = self.panel.render().rects().to_vec();
        let actions: Vec<ActionEvent> = self.panel.ui_mut().drain_actions().collect();
        let hit = self
            .panel
            .ui()
            .hovered(POINTER)
            .and_then(|id| self.panel.ui().widget_dyn(id))
            .map(|w| w.type_name());
        let texel = aimed.and(self.last_texel);
        self.steps.push(Step {
            name: name.to_string(),
            aimed,
            texel,
            hit,
            actions,
            damage,
        });
        self.time += 0.4;
        self.panel.set_effect_time(self.time);
    }

    fn snapshot(&mut self, tag: &str) -> Result<(), Box<dyn Error>> {
        let Some(dir) = self.out.clone() else {
            return Ok(());
        };
        let canvas = self.panel.ui().canvas();
        let (w, h) = (canvas.width(), canvas.height());
        let ui_path = dir.join(format!("ui_{tag}.png"));
        std::fs::create_dir_all(&dir)?;
        canvas.save_png(&ui_path)?;
        let frame = self.panel.effect_frame().ok_or("the panel has no effect")?;
        let mut shown = vec![0u8; canvas.pixels().len()];
        render_cpu(
            &frame,
            CanvasRef::new(canvas.pixels(), w, h)?,
            &mut shown,
            w,
            h,
        )?;
        let screen = scene::screen()?;
        let cabinet = scene::cabinet()?;
        let mut objects = vec![Object {
            surface: &screen,
            material: Material::Screen(Texture {
                pixels: &shown,
                width: w,
                height: h,
            }),
        }];
        for (q, c) in &cabinet.quads {
            objects.push(Object {
                surface: q,
                material: Material::Matte(*c),
            });
        }
        for (k, c) in &cabinet.knobs {
            objects.push(Object {
                surface: k,
                material: Material::Matte(*c),
            });
        }
        let markers: Vec<Marker> = self
            .last_hit
            .map(|p| Marker {
                position: p,
                color: [255, 70, 60],
                radius: 3.5,
            })
            .into_iter()
            .collect();
        let (vw, vh) = (800, 600);
        let img = view::render(&objects, &self.camera, &markers, vw, vh, 2);
        let view_path = dir.join(format!("view_{tag}.png"));
        view::save_png(&view_path, &img, vw, vh)?;
        self.images.push(ui_path);
        self.images.push(view_path);
        if tag == README_SHOT {
            // The README's picture: the same view, small enough to commit.
            let (rw, rh) = (480, 360);
            let img = view::render(&objects, &self.camera, &markers, rw, rh, 3);
            let path = dir.join("readme.png");
            view::save_png(&path, &img, rw, rh)?;
            self.images.push(path);
        }
        Ok(())
    }
}

/// Runs the whole scripted session. With `out`, PNGs of the UI texture and of
/// the 3D view are written there at key steps.
pub fn run(out: Option<&Path>) -> Result<Report, Box<dyn Error>> {
    let (ui, menu) = build_menu()?;
    let panel = Panel::new(ui, scene::screen()?).with_effect(effect());
    let mut s = Session {
        panel,
        camera: camera(),
        time: 0.0,
        steps: Vec::new(),
        images: Vec::new(),
        out: out.map(Path::to_path_buf),
        last_hit: None,
        last_texel: None,
    };
    s.panel.set_effect_time(s.time);
    s.finish("first frame", None);

    let p = s.center(menu.new_game)?;
    s.send(p, PointerInput::Move)?;
    s.finish("hover NEW GAME", Some(p));
    s.snapshot("1_hover")?;

    let p = s.center(menu.continue_)?;
    s.click(p)?;
    s.finish("click CONTINUE", Some(p));

    let p = s.center(menu.resolution)?;
    s.click(p)?;
    s.finish("open the resolution dropdown", Some(p));

    let items = s
        .panel
        .ui()
        .widget::<Dropdown>(menu.resolution)
        .map(Dropdown::list_items)
        .unwrap_or_default();
    let item = *items.get(3).ok_or("the dropdown list did not open")?;
    let p = s.center(item)?;
    s.send(p, PointerInput::Move)?;
    s.finish("hover 1280 × 720 in the open list", Some(p));
    s.snapshot("2_dropdown_open")?;

    s.click(p)?;
    s.finish("pick 1280 × 720", Some(p));

    let p = s.center(menu.scanlines)?;
    s.click(p)?;
    s.finish("untick Scanlines", Some(p));

    // Drag the volume thumb from its value to the far right of the track.
    let track = s.panel.ui().rect(menu.volume).ok_or("no slider rect")?;
    let (min, max) = s
        .panel
        .ui()
        .widget::<Slider>(menu.volume)
        .map(|sl| sl.thumb_travel(track))
        .ok_or("no slider")?;
    let start = min.lerp(max, 0.3);
    s.send(start, PointerInput::Move)?;
    s.send(start, PointerInput::Down(PointerButton::Primary))?;
    s.finish("grab the volume thumb", Some(start));
    let target = min.lerp(max, 0.8);
    for i in 1..=8 {
        let p = start.lerp(target, i as f32 / 8.0);
        s.send(p, PointerInput::Move)?;
    }
    s.send(target, PointerInput::Up(PointerButton::Primary))?;
    s.finish("drag volume to 80 %", Some(target));

    let p = s.center(menu.name)?;
    s.click(p)?;
    s.panel.ui_mut().text_event("ADA");
    s.finish("click the name field and type ADA", Some(p));
    s.panel.ui_mut().key_event(KeyEvent::press(Key::Enter));
    s.finish("press Enter", Some(p));
    s.snapshot("3_final")?;

    Ok(Report {
        menu,
        steps: s.steps,
        images: s.images,
        panel: s.panel,
    })
}

/// What the session left the menu at, read back from the widgets and the
/// emitted actions.
#[derive(Debug, PartialEq)]
pub struct Summary {
    /// Labels of the buttons that emitted `Clicked`, in order.
    pub clicked: Vec<String>,
    /// Every `Selected` index the dropdown emitted.
    pub selected: Vec<usize>,
    /// The dropdown's final text.
    pub resolution: Option<String>,
    /// The last `Toggled` state of the checkbox.
    pub scanlines: Option<bool>,
    /// The last `ValueChanged` of the slider.
    pub volume: Option<f32>,
    /// The last `Submitted` text of the name field.
    pub name: Option<String>,
}

/// Summarises `report`.
pub fn summary(report: &Report) -> Summary {
    let ui = report.panel.ui();
    let m = &report.menu;
    let mut out = Summary {
        clicked: Vec::new(),
        selected: Vec::new(),
        resolution: ui
            .widget::<Dropdown>(m.resolution)
            .and_then(|d| d.selected_text().map(str::to_string)),
        scanlines: None,
        volume: None,
        name: None,
    };
    for a in report.steps.iter().flat_map(|s| &s.actions) {
        match &a.action {
            Action::Clicked => {
                let label = [
                    (m.new_game, "NEW GAME"),
                    (m.continue_, "CONTINUE"),
                    (m.quit, "QUIT"),
                ]
                .iter()
                .find(|(id, _)| *id == a.widget)
                .map_or("?", |(_, l)| l);
                out.clicked.push(label.to_string());
            }
            Action::Selected(i) if a.widget == m.resolution => out.selected.push(*i),
            Action::Toggled(on) if a.widget == m.scanlines => out.scanlines = Some(*on),
            Action::ValueChanged(v) if a.widget == m.volume => out.volume = Some(*v),
            Action::Submitted(t) if a.widget == m.name => out.name = Some(t.clone()),
            _ => {}
        }
    }
    out
}
