//! The keyboard tray of the `vr_panel` example: a flat panel within arm's
//! reach, below the curved one, holding a name field and a
//! `VirtualKeyboard`. The right index fingertip pokes it (no laser): it
//! touches the name field, types "Ava" key by key (Shift, a, v, a) and
//! pokes "Done".

use std::error::Error;

use diegetic::glam::{Vec2, Vec3};
use diegetic::{
    Action, Panel, PointerId, PokePhase, QuadSurface, ShapeError, Size, SurfacePoint, Ui, WidgetId,
};
use diegetic_widgets::{Button, Column, CrossAxisAlignment, TextInput, Theme, VirtualKeyboard};

/// The tray's centre, metres: a little below and in front of the chest.
pub const CENTER: Vec3 = Vec3::new(0.0, 1.08, -0.4);
/// The tray's size, metres.
pub const SIZE: Vec2 = Vec2::new(0.48, 0.27);
/// Texels per metre of the tray.
const TEXELS_PER_METRE: f32 = 1400.0;
/// The tray leans back towards the user by this many degrees from upright.
const TILT_DEG: f32 = 40.0;

/// The tray surface: a quad facing the user, tilted back like a lectern.
pub fn surface() -> Result<QuadSurface, ShapeError> {
    let t = TILT_DEG.to_radians();
    // Up along the tray leans away from the user (towards −z).
    let up = Vec3::new(0.0, t.cos(), -t.sin());
    QuadSurface::from_center(CENTER, Vec3::X, up, SIZE.x, SIZE.y)
}

/// Canvas size of the tray, texels.
pub fn canvas() -> Size {
    Size::new(
        (SIZE.x * TEXELS_PER_METRE).round(),
        (SIZE.y * TEXELS_PER_METRE).round(),
    )
}

/// Ids on the tray.
pub struct Tray {
    pub name: WidgetId,
    pub keyboard: WidgetId,
    pub done: WidgetId,
}

/// The tray's UI.
pub fn build(theme: &Theme) -> Result<(Ui, Tray), Box<dyn Error>> {
    let theme = Theme {
        font_size: 22.0,
        control_height: 52.0,
        ..theme.clone()
    };
    let mut ui = Ui::new(canvas());
    ui.set_background(theme.background);
    let root = ui.set_root(
        Column::new()
            .gap(10.0)
            .padding(diegetic::Insets::uniform(14.0))
            .cross_alignment(CrossAxisAlignment::Stretch),
    );
    let name = ui.add_child(
        root,
        TextInput::new()
            .with_placeholder("Player name")
            .with_label("Player name")
            .with_theme(theme.clone()),
    )?;
    let keyboard = ui.add_child(root, VirtualKeyboard::new().with_theme(theme.clone()))?;
    let done = ui.add_child(root, Button::new("Done").with_theme(theme))?;
    Ok((
        ui,
        Tray {
            name,
            keyboard,
            done,
        },
    ))
}

/// What poking the tray did.
pub struct Typing {
    /// The name field's text at the end.
    pub name: String,
    /// Widgets that emitted `Clicked` (the keys and "Done"), in order.
    pub clicked: Vec<WidgetId>,
    /// Presses seen (phase turned `Pressed`), one per key poked.
    pub presses: usize,
    /// The fingertip's last position, metres.
    pub fingertip: Vec3,
    /// Whether focus stayed on the name field through the typing.
    pub focus_kept: bool,
}

/// The finger pokes the tray: the name field, Shift, a, v, a, then "Done".
pub fn poke_name(panel: &mut Panel, tray: &Tray) -> Result<Typing, Box<dyn Error>> {
    let finger = PointerId(4);
    let keys: Vec<WidgetId> = {
        let kb = panel
            .ui()
            .widget::<VirtualKeyboard>(tray.keyboard)
            .ok_or("no keyboard")?;
        ["Shift", "a", "v", "a"]
            .iter()
            .map(|n| kb.key_named(n).ok_or_else(|| format!("no key {n}")))
            .collect::<Result<_, _>>()?
    };
    let mut targets = vec![tray.name];
    // After Shift the "a" key is named "A"; its widget is the same.
    targets.extend(keys);
    targets.push(tray.done);
    let mut typing = Typing {
        name: String::new(),
        clicked: Vec::new(),
        presses: 0,
        fingertip: Vec3::ZERO,
        focus_kept: true,
    };
    for (i, &target) in targets.iter().enumerate() {
        let at = surface_point(panel, target)?;
        let normal = at.normal.normalize();
        // Approach from 6 cm, touch 2 mm in, withdraw to 4 cm.
        for d in [0.06, 0.03, 0.012, 0.004, -0.002, 0.004, 0.02, 0.04] {
            let tip = at.position + normal * d;
            let out = panel.pointer_poke(finger, tip);
            if out.phase == PokePhase::Pressed && d < 0.0 {
                typing.presses += 1;
            }
            typing.fingertip = tip;
            panel.advance(1.0 / 72.0);
        }
        typing.clicked.extend(
            panel
                .ui_mut()
                .drain_actions()
                .filter(|a| a.action == Action::Clicked)
                .map(|a| a.widget),
        );
        if i > 0 && target != tray.done && panel.ui().focused() != Some(tray.name) {
            typing.focus_kept = false;
        }
    }
    typing.name = panel
        .ui()
        .widget::<TextInput>(tray.name)
        .map(|t| t.text().to_owned())
        .ok_or("no name field")?;
    Ok(typing)
}

/// The world point at the centre of widget `id` on the tray.
fn surface_point(panel: &Panel, id: WidgetId) -> Result<SurfacePoint, Box<dyn Error>> {
    let c = panel.ui().rect(id).ok_or("widget has no rect")?.center();
    panel
        .texel_to_world(c)
        .ok_or_else(|| "the tray does not carry that texel".into())
}
