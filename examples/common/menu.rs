//! The game menu of the examples — title, three buttons, a resolution
//! dropdown, a checkbox, a volume slider and a name field — shared by
//! `tv_menu` (and its test), `crt_steps` and `perf_report` (`benches/`) through `#[path]`.

use std::error::Error;

use diegetic::{Insets, Size, Ui, WidgetId};
use diegetic_widgets::{
    Button, Checkbox, Column, CrossAxisAlignment, Dropdown, Label, Row, Slider, TextInput, Theme,
};

/// Canvas size of the menu, texels (the screen is 4:3).
pub const CANVAS: (u32, u32) = (640, 480);

/// The resolutions offered by the dropdown.
pub const RESOLUTIONS: [&str; 5] = [
    "640 × 480",
    "800 × 600",
    "1024 × 768",
    "1280 × 720",
    "1920 × 1080",
];

/// Ids of the widgets the script aims at.
#[derive(Clone, Copy, Debug)]
pub struct Menu {
    /// "New game" button.
    pub new_game: WidgetId,
    /// "Continue" button.
    pub continue_: WidgetId,
    /// "Quit" button.
    pub quit: WidgetId,
    /// Resolution dropdown.
    pub resolution: WidgetId,
    /// Scanlines checkbox.
    pub scanlines: WidgetId,
    /// Volume slider.
    pub volume: WidgetId,
    /// Player name field.
    pub name: WidgetId,
}

/// Builds the menu UI on a [`CANVAS`]-sized canvas: title, three buttons, a
/// dropdown, a checkbox, a slider and a text field.
pub fn build_menu() -> Result<(Ui, Menu), Box<dyn Error>> {
    build_menu_sized(Size::new(CANVAS.0 as f32, CANVAS.1 as f32))
}

/// [`build_menu`] on a canvas of `size` texels; the column stretches to the
/// width, the controls keep their natural height.
pub fn build_menu_sized(size: Size) -> Result<(Ui, Menu), Box<dyn Error>> {
    let theme = Theme::dark();
    let mut ui = Ui::new(size);
    ui.set_background(theme.background);
    let root = ui.set_root(
        Column::new()
            .gap(10.0)
            .padding(Insets::symmetric(72.0, 34.0))
            .cross_alignment(CrossAxisAlignment::Stretch),
    );
    ui.add_child(
        root,
        Label::new("DIEGETIC")
            .with_size(44.0)
            .with_color(theme.accent),
    )?;
    ui.add_child(
        root,
        Label::new("an in-world menu on a curved CRT screen").with_color(theme.text_dim),
    )?;
    let new_game = ui.add_child(root, Button::new("NEW GAME"))?;
    let continue_ = ui.add_child(root, Button::new("CONTINUE"))?;
    let quit = ui.add_child(root, Button::new("QUIT"))?;
    let labelled = |ui: &mut Ui, text: &str| -> Result<WidgetId, Box<dyn Error>> {
        let row = ui.add_child(
            root,
            Row::new()
                .gap(12.0)
                .cross_alignment(CrossAxisAlignment::Center),
        )?;
        ui.add_child(
            row,
            diegetic_widgets::SizedBox::width(130.0).with_child(Label::new(text)),
        )?;
        Ok(row)
    };
    let row = labelled(&mut ui, "Resolution")?;
    let resolution = ui.add_child(row, Dropdown::new(RESOLUTIONS).with_selected(0))?;
    set_flex(&mut ui, row, resolution)?;
    let scanlines = ui.add_child(root, Checkbox::new("Scanlines").checked(true))?;
    let row = labelled(&mut ui, "Volume")?;
    let volume = ui.add_child(row, Slider::new(0.0..=1.0).with_step(0.05).with_value(0.3))?;
    set_flex(&mut ui, row, volume)?;
    let row = labelled(&mut ui, "Name")?;
    let name = ui.add_child(
        row,
        TextInput::new()
            .with_placeholder("Player one")
            .with_max_chars(16),
    )?;
    set_flex(&mut ui, row, name)?;
    Ok((
        ui,
        Menu {
            new_game,
            continue_,
            quit,
            resolution,
            scanlines,
            volume,
            name,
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
