//! The scripted session of the `vr_panel` example, shared with its test
//! (`tests/examples/vr_panel.rs`): a curved settings panel around a VR user,
//! two hand lasers dragging their own sliders at the same time (one past the
//! panel's edge), then a gaze pointer dwell-clicking a button, then the
//! right hand clicking the caption that curves over the master-level dial
//! (a `CurvedLabel`: hit on its text band, not on the dial inside it).

use std::error::Error;
use std::path::{Path, PathBuf};

use diegetic::glam::{Vec2, Vec3};
use diegetic::{
    Action, ActionEvent, Contact, DwellOptions, DwellStatus, Insets, Panel, PixelRect,
    PointerButton, PointerId, PointerInput, Ray, Size, Ui, WidgetId,
};
use diegetic_widgets::{
    Button, Column, CrossAxisAlignment, CurvedLabel, Label, Row, Slider, Theme,
};

// `super::`, not `crate::`: the tests include this file as a module of their
// own (`tests/examples/`), beside the modules it names.
use super::gauge::{self, Gauge};
use super::keyboard::{self, Tray, Typing};
use super::scene;
use super::view::{self, Camera, Marker, Material, Object, Texture};

/// Where the music slider starts and where the left hand drags it.
pub const MUSIC_START: f32 = 0.6;
/// See [`MUSIC_START`].
pub const MUSIC_TARGET: f32 = 0.15;
/// Where the effects slider starts; the right hand drags it past its maximum
/// and on beyond the panel's right edge.
pub const EFFECTS_START: f32 = 0.4;
/// How far past the panel's right edge the right hand ends, in UV (u = 1 is
/// the edge).
pub const PAST_EDGE_U: f32 = 1.07;
/// Dwell time of the gaze pointer, seconds.
pub const DWELL_SECONDS: f32 = 0.8;
/// Frame time of the gaze phase, seconds.
pub const GAZE_DT: f32 = 0.2;
/// Gaze frames: twice the dwell time, so the gaze keeps resting after the click.
pub const GAZE_STEPS: usize = 8;
/// Interleaved drag moves per hand.
pub const DRAG_STEPS: usize = 10;

/// Ids of the panel's widgets.
pub struct Vr {
    /// "Music" slider, dragged by the left hand.
    pub music: WidgetId,
    /// "Effects" slider, dragged by the right hand.
    pub effects: WidgetId,
    /// "Recenter" button.
    pub recenter: WidgetId,
    /// "Resume" button, dwell-clicked by the gaze.
    pub resume: WidgetId,
    /// "Quit" button.
    pub quit: WidgetId,
    /// Status line the app rewrites from the actions.
    pub status: WidgetId,
    /// The master-level dial (the mean of both sliders).
    pub gauge: WidgetId,
    /// "MASTER", curving over the dial; clickable.
    pub caption: WidgetId,
}

impl Vr {
    /// A readable name of one of the panel's widgets.
    pub fn name_of(&self, id: WidgetId) -> Option<&'static str> {
        [
            (self.music, "Slider \"Music\""),
            (self.effects, "Slider \"Effects\""),
            (self.recenter, "Button \"Recenter\""),
            (self.resume, "Button \"Resume\""),
            (self.quit, "Button \"Quit\""),
            (self.status, "Label (status)"),
            (self.gauge, "Gauge (master level)"),
            (self.caption, "CurvedLabel \"MASTER\""),
        ]
        .iter()
        .find(|(w, _)| *w == id)
        .map(|(_, n)| *n)
    }
}

/// The dark theme, scaled up for reading at arm's length in a headset.
fn vr_theme() -> Theme {
    Theme {
        font_size: 26.0,
        title_size: 44.0,
        control_height: 58.0,
        radius: 12.0,
        padding: 14.0,
        border_width: 2.0,
        focus_width: 3.0,
        ..Theme::dark()
    }
}

/// Builds the settings UI on the panel's canvas.
pub fn build_ui() -> Result<(Ui, Vr), Box<dyn Error>> {
    let theme = vr_theme();
    let (w, h) = scene::canvas_size();
    let mut ui = Ui::new(Size::new(w as f32, h as f32));
    ui.set_background(theme.background);
    let root = ui.set_root(
        Column::new()
            .gap(20.0)
            .padding(Insets::symmetric(80.0, 24.0))
            .cross_alignment(CrossAxisAlignment::Stretch),
    );
    ui.add_child(
        root,
        Label::new("SETTINGS")
            .with_theme(theme.clone())
            .with_size(theme.title_size)
            .with_color(theme.accent),
    )?;
    let sliders = ui.add_child(root, Row::new().gap(60.0))?;
    let slider = |ui: &mut Ui, text: &str, value: f32| -> Result<WidgetId, Box<dyn Error>> {
        let col = ui.add_child(
            sliders,
            Column::new()
                .gap(8.0)
                .cross_alignment(CrossAxisAlignment::Stretch),
        )?;
        set_flex(ui, sliders, col)?;
        ui.add_child(col, Label::new(text).with_theme(theme.clone()))?;
        Ok(ui.add_child(
            col,
            Slider::new(0.0..=1.0)
                .with_step(0.05)
                .with_value(value)
                .with_theme(theme.clone()),
        )?)
    };
    let music = slider(&mut ui, "Music  (left hand)", MUSIC_START)?;
    // The dial between the sliders keeps the Effects slider at the right
    // edge, where the right hand drags it past the panel's end.
    let level = (MUSIC_START + EFFECTS_START) / 2.0;
    let gauge = ui.add_child(sliders, Gauge::new(level, theme.clone()))?;
    let caption = ui.add_child(gauge, gauge::caption(&theme))?;
    let effects = slider(&mut ui, "Effects  (right hand)", EFFECTS_START)?;
    let buttons = ui.add_child(root, Row::new().gap(40.0))?;
    let button = |ui: &mut Ui, text: &str| -> Result<WidgetId, Box<dyn Error>> {
        let id = ui.add_child(buttons, Button::new(text).with_theme(theme.clone()))?;
        set_flex(ui, buttons, id)?;
        Ok(id)
    };
    let recenter = button(&mut ui, "Recenter")?;
    let resume = button(&mut ui, "Resume")?;
    let quit = button(&mut ui, "Quit")?;
    let status = ui.add_child(
        root,
        Label::new("Point with either hand; look at a button to press it.")
            .with_theme(theme.clone())
            .with_color(theme.text_dim),
    )?;
    Ok((
        ui,
        Vr {
            music,
            effects,
            recenter,
            resume,
            quit,
            status,
            gauge,
            caption,
        },
    ))
}

fn set_flex(ui: &mut Ui, row: WidgetId, child: WidgetId) -> Result<(), Box<dyn Error>> {
    let mut row = ui.widget_mut(row)?;
    if let Some(r) = row.downcast_mut::<Row>() {
        r.set_flex(child, 1.0);
    }
    Ok(())
}

/// A readable name of a pointer.
pub fn pointer_name(p: PointerId) -> &'static str {
    match p {
        PointerId::LEFT_HAND => "left hand",
        PointerId::RIGHT_HAND => "right hand",
        PointerId::GAZE => "gaze",
        _ => "other",
    }
}

/// One pointer sample of the script (or the first frame), as printed.
pub struct Step {
    /// The pointer that moved (`None` for the first frame).
    pub pointer: Option<PointerId>,
    /// What the script did.
    pub name: String,
    /// The canvas texel the ray was aimed at (outside the canvas past the edge).
    pub aimed: Option<Vec2>,
    /// How the sample met the panel.
    pub contact: Option<Contact>,
    /// The canvas texel the panel delivered the input at.
    pub texel: Option<Vec2>,
    /// The widget the pointer hovers afterwards.
    pub hovered: Option<WidgetId>,
    /// The widget that has captured the pointer afterwards.
    pub captured: Option<WidgetId>,
    /// Actions the UI emitted during the step.
    pub actions: Vec<ActionEvent>,
    /// The pointer's dwell, when it has one.
    pub dwell: Option<DwellStatus>,
    /// Damage rects repainted for the step's frame.
    pub damage: Vec<PixelRect>,
}

impl Step {
    /// Repainted texels / canvas texels.
    pub fn damage_fraction(&self) -> f32 {
        let (w, h) = scene::canvas_size();
        let area: u64 = self.damage.iter().map(PixelRect::area).sum();
        area as f32 / (w * h) as f32
    }
}

/// Everything the session produced.
pub struct Report {
    /// The ids of the panel's widgets.
    pub vr: Vr,
    /// The steps in order.
    pub steps: Vec<Step>,
    /// PNGs written (empty without an output folder).
    pub images: Vec<PathBuf>,
    /// The final panel, for inspection.
    pub panel: Panel,
    /// What the fingertip typed on the keyboard tray.
    pub typing: Typing,
    /// The tray's widgets.
    pub tray: Tray,
}

impl Report {
    /// A slider's final value.
    pub fn slider_value(&self, id: WidgetId) -> Option<f32> {
        self.panel.ui().widget::<Slider>(id).map(Slider::value)
    }
}

/// The third-person camera of the picture: behind the user's right
/// shoulder, a little above the head.
pub fn camera() -> Camera {
    Camera {
        eye: Vec3::new(0.42, 1.85, 0.62),
        target: Vec3::new(-0.04, 1.36, -1.0),
        fov_y: 52f32.to_radians(),
    }
}

/// The camera of the keyboard picture: over the user's right shoulder,
/// looking down at the tray in front of the chest.
pub fn keyboard_camera() -> Camera {
    Camera {
        eye: Vec3::new(0.1, 1.5, 0.02),
        target: Vec3::new(0.0, 1.1, -0.42),
        fov_y: 48f32.to_radians(),
    }
}

/// Where a pointer's ray starts.
pub fn origin_of(p: PointerId) -> Vec3 {
    match p {
        PointerId::LEFT_HAND => scene::LEFT_HAND,
        PointerId::RIGHT_HAND => scene::RIGHT_HAND,
        _ => scene::HEAD,
    }
}

/// The last ray of a pointer, for the picture.
#[derive(Clone, Copy)]
struct Beam {
    from: Vec3,
    to: Vec3,
    /// Whether `to` is on the panel (a hit) or in the void past its edge.
    on_panel: bool,
}

struct Session {
    panel: Panel,
    vr: Vr,
    steps: Vec<Step>,
    images: Vec<PathBuf>,
    out: Option<PathBuf>,
    beams: [Option<Beam>; 3],
    /// The keyboard tray, once it is shown, and the fingertip poking it.
    tray: Option<Panel>,
    fingertip: Option<Vec3>,
}

fn beam_slot(p: PointerId) -> usize {
    match p {
        PointerId::LEFT_HAND => 0,
        PointerId::RIGHT_HAND => 1,
        _ => 2,
    }
}

impl Session {
    fn thumb_at(&self, slider: WidgetId, value: f32) -> Result<Vec2, Box<dyn Error>> {
        let ui = self.panel.ui();
        let rect = ui.rect(slider).ok_or("slider has no rect")?;
        let (min, max) = ui
            .widget::<Slider>(slider)
            .map(|s| s.thumb_travel(rect))
            .ok_or("not a slider")?;
        Ok(min.lerp(max, value))
    }

    /// A canvas texel on the caption's middle glyph, 5 texels above its
    /// baseline (inside the letter's band).
    fn caption_point(&self) -> Result<Vec2, Box<dyn Error>> {
        let ui = self.panel.ui();
        let rect = ui.rect(self.vr.caption).ok_or("caption has no rect")?;
        let layout = ui
            .widget::<CurvedLabel>(self.vr.caption)
            .and_then(CurvedLabel::path_layout)
            .ok_or("caption not laid out")?;
        let g = layout
            .glyphs()
            .get(layout.glyphs().len() / 2)
            .ok_or("caption has no glyphs")?;
        Ok(rect.min + g.position + g.up() * 5.0)
    }

    fn center(&self, id: WidgetId) -> Result<Vec2, Box<dyn Error>> {
        Ok(self
            .panel
            .ui()
            .rect(id)
            .ok_or("widget has no rect")?
            .center())
    }

    /// Sends one sample of `pointer`, its ray aimed from its origin at canvas
    /// texel `texel` (which may lie outside the canvas, past the panel's
    /// edge), renders the frame and records the step.
    fn send(
        &mut self,
        pointer: PointerId,
        name: &str,
        texel: Vec2,
        input: PointerInput,
        dt: f32,
    ) -> Result<(), Box<dyn Error>> {
        let (w, h) = scene::canvas_size();
        let aim = scene::cylinder_point(texel / Vec2::new(w as f32, h as f32));
        let from = origin_of(pointer);
        let out = self
            .panel
            .pointer_ray(pointer, &Ray::new(from, aim - from), input);
        self.beams[beam_slot(pointer)] = Some(Beam {
            from,
            to: out.hit.map_or(aim, |h| h.position),
            on_panel: out.hit.is_some(),
        });
        let mut actions: Vec<ActionEvent> = Vec::new();
        // Dwell clicks land in the Ui's action queue like any other click.
        self.panel.advance(dt);
        actions.extend(self.panel.ui_mut().drain_actions());
        self.react(&actions)?;
        self.panel.update();
        let damage = self.panel.render().rects().to_vec();
        let ui = self.panel.ui();
        self.steps.push(Step {
            pointer: Some(pointer),
            name: name.to_string(),
            aimed: Some(texel),
            contact: Some(out.contact),
            texel: out.texel,
            hovered: ui.hovered(pointer),
            captured: ui.captured(pointer),
            actions,
            dwell: self.panel.dwell_status(pointer),
            damage,
        });
        Ok(())
    }

    /// The app's side: the status line follows the actions.
    fn react(&mut self, actions: &[ActionEvent]) -> Result<(), Box<dyn Error>> {
        let mut text = None;
        for a in actions {
            text = match a.action {
                Action::ValueChanged(_) => Some(format!(
                    "Music {:.0} %   ·   Effects {:.0} %",
                    self.value(self.vr.music) * 100.0,
                    self.value(self.vr.effects) * 100.0
                )),
                Action::Clicked => {
                    let ui = self.panel.ui();
                    ui.widget::<Button>(a.widget)
                        .map(|b| b.text())
                        .or_else(|| ui.widget::<CurvedLabel>(a.widget).map(|c| c.text()))
                        .map(|t| format!("\"{t}\" pressed"))
                }
                _ => text,
            };
        }
        if actions
            .iter()
            .any(|a| matches!(a.action, Action::ValueChanged(_)))
        {
            let level = (self.value(self.vr.music) + self.value(self.vr.effects)) / 2.0;
            let mut g = self.panel.ui_mut().widget_mut(self.vr.gauge)?;
            if let Some(g) = g.downcast_mut::<Gauge>() {
                g.set_level(level);
            }
        }
        if let Some(t) = text {
            let mut status = self.panel.ui_mut().widget_mut(self.vr.status)?;
            if let Some(l) = status.downcast_mut::<Label>() {
                l.set_text(&t);
            }
        }
        Ok(())
    }

    fn value(&self, id: WidgetId) -> f32 {
        self.panel
            .ui()
            .widget::<Slider>(id)
            .map_or(f32::NAN, Slider::value)
    }

    fn snapshot(&mut self, tag: &str) -> Result<(), Box<dyn Error>> {
        let Some(dir) = self.out.clone() else {
            return Ok(());
        };
        std::fs::create_dir_all(&dir)?;
        let canvas = self.panel.canvas();
        let ui_path = dir.join(format!("ui_{tag}.png"));
        canvas.save_png(&ui_path)?;
        let (floor, floor_color) = scene::floor()?;
        let mut objects = vec![
            Object {
                surface: self.panel.surface(),
                material: Material::Screen(Texture {
                    pixels: canvas.pixels(),
                    width: canvas.width(),
                    height: canvas.height(),
                }),
            },
            Object {
                surface: &floor,
                material: Material::Matte(floor_color),
            },
        ];
        if let Some(tray) = &self.tray {
            let c = tray.canvas();
            tray.canvas()
                .save_png(dir.join(format!("ui_{tag}_tray.png")))?;
            objects.push(Object {
                surface: tray.surface(),
                material: Material::Screen(Texture {
                    pixels: c.pixels(),
                    width: c.width(),
                    height: c.height(),
                }),
            });
        }
        let mut markers = self.markers();
        if let Some(tip) = self.fingertip {
            // The fingertip, and the finger back towards the hand.
            let hand = scene::RIGHT_HAND;
            for i in 0..12 {
                markers.push(Marker {
                    position: tip.lerp(hand, i as f32 / 24.0),
                    color: [230, 190, 160],
                    radius: 5.0 - i as f32 * 0.15,
                });
            }
        }
        let cam = if self.tray.is_some() {
            keyboard_camera()
        } else {
            camera()
        };
        let (vw, vh) = (960, 540);
        let img = view::render(&objects, &cam, &markers, vw, vh, 2);
        let view_path = dir.join(format!("view_{tag}.png"));
        view::save_png(&view_path, &img, vw, vh)?;
        self.images.push(ui_path);
        self.images.push(view_path);
        Ok(())
    }

    /// Laser beams as dotted lines, hit dots, and the gaze's dwell progress
    /// as a ring on the panel around its hit.
    fn markers(&self) -> Vec<Marker> {
        const COLORS: [[u8; 3]; 3] = [[80, 160, 255], [255, 150, 50], [90, 255, 120]];
        let mut out = Vec::new();
        for (beam, color) in self.beams.iter().zip(COLORS) {
            let Some(b) = beam else { continue };
            let n = ((b.to - b.from).length() / 0.02) as usize;
            let dim = color.map(|c| (c as f32 * 0.6) as u8);
            for i in 0..n {
                out.push(Marker {
                    position: b.from.lerp(b.to, i as f32 / n as f32),
                    color: dim,
                    radius: 1.2,
                });
            }
            out.push(Marker {
                position: b.from,
                color,
                radius: 4.0,
            });
            if b.on_panel {
                out.push(Marker {
                    position: b.to,
                    color,
                    radius: 5.0,
                });
            }
        }
        let gaze = PointerId::GAZE;
        if let (Some(status), Some(center)) = (
            self.panel.dwell_status(gaze),
            self.panel.ui().pointer_position(gaze),
        ) {
            let segments = (status.progress * 48.0).round() as usize;
            for i in 0..segments {
                let a = i as f32 / 48.0 * std::f32::consts::TAU - std::f32::consts::FRAC_PI_2;
                let t = center + Vec2::new(a.cos(), a.sin()) * 34.0;
                if let Some(p) = self.panel.texel_to_world(t) {
                    out.push(Marker {
                        position: p.position,
                        color: COLORS[2],
                        radius: 3.0,
                    });
                }
            }
        }
        out
    }
}

/// Runs the whole scripted session. With `out`, PNGs of the UI texture and of
/// the 3D view are written there at key steps.
pub fn run(out: Option<&Path>) -> Result<Report, Box<dyn Error>> {
    let (ui, vr) = build_ui()?;
    let mut s = Session {
        panel: Panel::new(ui, scene::panel_surface()?),
        vr,
        steps: Vec::new(),
        images: Vec::new(),
        out: out.map(Path::to_path_buf),
        beams: [None; 3],
        tray: None,
        fingertip: None,
    };
    s.panel.update();
    let damage = s.panel.render().rects().to_vec();
    s.steps.push(Step {
        pointer: None,
        name: "first frame".into(),
        aimed: None,
        contact: None,
        texel: None,
        hovered: None,
        captured: None,
        actions: Vec::new(),
        dwell: None,
        damage,
    });

    let (left, right) = (PointerId::LEFT_HAND, PointerId::RIGHT_HAND);
    let (music, effects) = (s.vr.music, s.vr.effects);
    let grab = PointerInput::Down(PointerButton::Primary);
    let release = PointerInput::Up(PointerButton::Primary);

    // Both hands point at their thumbs and grab them.
    let l0 = s.thumb_at(music, MUSIC_START)?;
    let r0 = s.thumb_at(effects, EFFECTS_START)?;
    s.send(
        left,
        "point at the Music thumb",
        l0,
        PointerInput::Move,
        0.0,
    )?;
    s.send(
        right,
        "point at the Effects thumb",
        r0,
        PointerInput::Move,
        0.0,
    )?;
    s.send(left, "grab Music", l0, grab, 0.0)?;
    s.send(right, "grab Effects", r0, grab, 0.0)?;

    // Interleaved drags: the left hand to its target; the right hand to the
    // right, past the slider's end and on past the panel's edge.
    let l1 = s.thumb_at(music, MUSIC_TARGET)?;
    let (w, _) = scene::canvas_size();
    let r1 = Vec2::new(w as f32 * PAST_EDGE_U, r0.y);
    for i in 1..=DRAG_STEPS {
        let t = i as f32 / DRAG_STEPS as f32;
        s.send(left, "drag Music", l0.lerp(l1, t), PointerInput::Move, 0.0)?;
        s.send(
            right,
            "drag Effects",
            r0.lerp(r1, t),
            PointerInput::Move,
            0.0,
        )?;
        if i == DRAG_STEPS / 2 {
            s.snapshot("1_two_hands")?;
        }
    }
    s.snapshot("2_past_edge")?;
    s.send(left, "release Music", l1, release, 0.0)?;
    s.send(right, "release Effects past the edge", r1, release, 0.0)?;

    // The gaze rests on "Resume" with a little head jitter, frame by frame.
    s.panel
        .set_dwell(PointerId::GAZE, Some(DwellOptions::new(DWELL_SECONDS)));
    let c = s.center(s.vr.resume)?;
    for i in 0..GAZE_STEPS {
        let jitter = Vec2::new((i as f32 * 1.7).sin(), (i as f32 * 2.3).cos()) * 3.0;
        s.send(
            PointerId::GAZE,
            "gaze rests on Resume",
            c + jitter,
            PointerInput::Move,
            GAZE_DT,
        )?;
        if i == 1 {
            s.snapshot("3_dwell")?;
        }
    }
    s.snapshot("4_final")?;

    // The right hand clicks the caption over the dial: its ray aims at the
    // middle glyph, a little above the baseline, on the curved panel.
    let on_caption = s.caption_point()?;
    s.send(
        right,
        "point at the dial's centre",
        s.center(s.vr.gauge)? + Vec2::new(0.0, gauge::CENTER.y - gauge::SIZE.height / 2.0),
        PointerInput::Move,
        0.0,
    )?;
    s.send(
        right,
        "point at the curved caption",
        on_caption,
        PointerInput::Move,
        0.0,
    )?;
    s.send(right, "press on the caption", on_caption, grab, 0.0)?;
    s.send(right, "release on the caption", on_caption, release, 0.0)?;
    s.snapshot("5_caption")?;

    // The keyboard tray comes up within reach; the right index finger
    // pokes the name field, types "Ava" and pokes "Done" (no lasers).
    let (tray_ui, tray) = keyboard::build(&vr_theme())?;
    let mut tray_panel = Panel::new(tray_ui, keyboard::surface()?);
    tray_panel.update();
    let typing = keyboard::poke_name(&mut tray_panel, &tray)?;
    tray_panel.update();
    let _ = tray_panel.render();
    s.fingertip = Some(typing.fingertip);
    s.beams = [None; 3];
    s.tray = Some(tray_panel);
    s.snapshot("6_keyboard")?;

    Ok(Report {
        vr: s.vr,
        steps: s.steps,
        images: s.images,
        panel: s.panel,
        typing,
        tray,
    })
}
