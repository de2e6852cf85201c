//! Every focusable node of the standard widgets has a name, as a screen
//! reader (an `accesskit_consumer` tree) computes it: controls name
//! themselves from their text or `with_label`, and any widget can be named
//! from outside (`WidgetMut::set_accessible_label`) or after another widget
//! (`WidgetMut::set_labelled_by`).

#![allow(clippy::unwrap_used, reason = "tests fail loudly on purpose")]

use crate::a11y_support;

use a11y_support::Screen;
use accesskit::Action as AkAction;
use accesskit_consumer::NodeRef;
use diegetic::testing::Harness;
use diegetic::{Size, TreeError, Ui, WidgetId};
use diegetic_widgets::{
    Button, Checkbox, Column, CurvedLabel, Dropdown, Image, Label, ProgressBar, Row, ScrollView,
    Slider, TextInput, Toggle,
};

/// Every node of the consumer tree that offers the Focus action, with its
/// computed name.
fn focusable_names(screen: &Screen) -> Vec<(accesskit::Role, Option<String>)> {
    let mut out = Vec::new();
    let mut stack: Vec<NodeRef<'_>> = vec![screen.tree.state().root()];
    while let Some(n) = stack.pop() {
        if n.data().supports_action(AkAction::Focus) {
            out.push((n.role(), n.label()));
        }
        stack.extend(n.children());
    }
    out
}

fn name_of(screen: &Screen, w: WidgetId) -> Option<String> {
    screen.node(w).and_then(|n| n.label())
}

struct Ids {
    volume: WidgetId,
    brightness_label: WidgetId,
    brightness: WidgetId,
    name: WidgetId,
    icon: WidgetId,
    subtitles: WidgetId,
    colour: WidgetId,
}

/// One of every standard widget, named the ways a user would name them.
fn every_widget() -> (Harness, Ids) {
    let mut ui = Ui::new(Size::new(480.0, 720.0));
    let col = ui.set_root(Column::new());
    ui.add_child(col, Label::new("Settings")).unwrap();
    ui.add_child(col, Button::new("Apply")).unwrap();
    let icon = ui
        .add_child(col, Button::new("").with_label("Close"))
        .unwrap();
    let subtitles = ui.add_child(col, Checkbox::new("Subtitles")).unwrap();
    ui.add_child(col, Toggle::new("Vibration")).unwrap();
    let volume = ui
        .add_child(col, Slider::new(0.0..=1.0).with_label("Volume"))
        .unwrap();
    // A label beside an unnamed slider names it.
    let row = ui.add_child(col, Row::new()).unwrap();
    let brightness_label = ui.add_child(row, Label::new("Brightness")).unwrap();
    let brightness = ui.add_child(row, Slider::new(0.0..=1.0)).unwrap();
    ui.widget_mut(brightness)
        .unwrap()
        .set_labelled_by(Some(brightness_label))
        .unwrap();
    let colour = ui
        .add_child(
            col,
            Dropdown::new(["Red", "Green", "Blue"]).with_label("Colour"),
        )
        .unwrap();
    let name_label = ui.add_child(col, Label::new("Name")).unwrap();
    let name = ui.add_child(col, TextInput::new()).unwrap();
    ui.widget_mut(name)
        .unwrap()
        .set_labelled_by(Some(name_label))
        .unwrap();
    ui.add_child(col, TextInput::new().with_label("Callsign"))
        .unwrap();
    ui.add_child(col, ProgressBar::new(0.5).with_label("Download"))
        .unwrap();
    let pixels = diegetic::ImageData::from_straight_rgba(2, 2, &[255; 16]).unwrap();
    ui.add_child(col, Image::new(pixels)).unwrap();
    // Text around a dial, clickable (so focusable), and a plain one.
    let arc =
        || diegetic::render::ArcPath::new(diegetic::glam::Vec2::new(40.0, 40.0), 30.0, -3.0, 3.0);
    ui.add_child(col, CurvedLabel::new("MASTER", arc()).clickable())
        .unwrap();
    ui.add_child(col, CurvedLabel::new("RPM", arc())).unwrap();
    // Its keys are buttons (named by what they do), not focusable.
    ui.add_child(col, diegetic_widgets::VirtualKeyboard::new())
        .unwrap();
    let mut list = Column::new();
    for i in 0..10 {
        list = list.with_child(Label::new(format!("Line {i}")));
    }
    ui.add_child(col, ScrollView::new(list)).unwrap();
    let h = Harness::from_ui(ui);
    let ids = Ids {
        volume,
        brightness_label,
        brightness,
        name,
        icon,
        subtitles,
        colour,
    };
    (h, ids)
}

#[test]
fn no_standard_widget_is_an_unnamed_focusable_node() {
    let (mut h, ids) = every_widget();
    // Open the dropdown so its list and items are in the tree as well.
    h.click_widget(ids.colour).unwrap();
    assert_eq!(h.ui().popups().count(), 1);
    let mut screen = Screen::new(h.ui_mut());
    let focusable = focusable_names(&screen);
    assert!(
        focusable.len() >= 9,
        "every control is focusable: {focusable:?}"
    );
    for (role, name) in &focusable {
        assert!(
            name.as_deref().is_some_and(|n| !n.is_empty()),
            "unnamed focusable {role:?} node"
        );
    }
    assert_eq!(name_of(&screen, ids.volume).as_deref(), Some("Volume"));
    assert_eq!(
        name_of(&screen, ids.brightness).as_deref(),
        Some("Brightness"),
        "named after the label beside it"
    );
    assert_eq!(name_of(&screen, ids.name).as_deref(), Some("Name"));
    assert_eq!(name_of(&screen, ids.icon).as_deref(), Some("Close"));
    assert_eq!(name_of(&screen, ids.colour).as_deref(), Some("Colour"));
    assert_eq!(
        name_of(&screen, ids.subtitles).as_deref(),
        Some("Subtitles")
    );
    // The list's options are named by their text.
    let dd = h.ui().widget::<Dropdown>(ids.colour).unwrap();
    let names: Vec<_> = dd
        .list_items()
        .iter()
        .map(|i| name_of(&screen, *i))
        .collect();
    assert_eq!(
        names,
        vec![
            Some("Red".to_owned()),
            Some("Green".to_owned()),
            Some("Blue".to_owned())
        ]
    );
    screen.sync(h.ui_mut());
}

#[test]
fn a_name_set_from_outside_replaces_the_widgets_own_and_can_be_taken_back() {
    let (mut h, ids) = every_widget();
    let mut screen = Screen::new(h.ui_mut());
    h.ui_mut()
        .widget_mut(ids.subtitles)
        .unwrap()
        .set_accessible_label(Some("Show subtitles"));
    assert_eq!(screen.sync(h.ui_mut()), Some(1), "only that node is resent");
    assert_eq!(
        name_of(&screen, ids.subtitles).as_deref(),
        Some("Show subtitles")
    );
    // An explicit label also wins over a labelling widget.
    h.ui_mut()
        .widget_mut(ids.brightness)
        .unwrap()
        .set_accessible_label(Some("Screen brightness"));
    screen.sync(h.ui_mut());
    assert_eq!(
        name_of(&screen, ids.brightness).as_deref(),
        Some("Screen brightness")
    );
    for id in [ids.subtitles, ids.brightness] {
        h.ui_mut()
            .widget_mut(id)
            .unwrap()
            .set_accessible_label(None);
    }
    screen.sync(h.ui_mut());
    assert_eq!(
        name_of(&screen, ids.subtitles).as_deref(),
        Some("Subtitles")
    );
    assert_eq!(
        name_of(&screen, ids.brightness).as_deref(),
        Some("Brightness")
    );
    // Setting the same name again sends nothing.
    h.ui_mut()
        .widget_mut(ids.subtitles)
        .unwrap()
        .set_accessible_label(None);
    assert_eq!(screen.sync(h.ui_mut()), None);
}

#[test]
fn a_labelled_by_link_follows_the_label_text_and_ends_with_the_label() {
    let (mut h, ids) = every_widget();
    let mut screen = Screen::new(h.ui_mut());
    h.ui_mut()
        .widget_mut(ids.brightness_label)
        .unwrap()
        .downcast_mut::<Label>()
        .unwrap()
        .set_text("Gamma");
    screen.sync(h.ui_mut());
    assert_eq!(name_of(&screen, ids.brightness).as_deref(), Some("Gamma"));
    // Removing the label must not leave a dangling reference in the
    // screen reader's tree (accesskit_consumer panics on one).
    h.ui_mut().remove(ids.brightness_label).unwrap();
    screen.sync(h.ui_mut());
    assert_eq!(name_of(&screen, ids.brightness), None);
    assert!(
        screen
            .node(ids.brightness)
            .unwrap()
            .data()
            .labelled_by()
            .is_empty()
    );
    // A stale labelling widget is refused and changes nothing.
    let stale = ids.brightness_label;
    assert_eq!(
        h.ui_mut()
            .widget_mut(ids.volume)
            .unwrap()
            .set_labelled_by(Some(stale)),
        Err(TreeError::StaleId(stale))
    );
    assert_eq!(screen.sync(h.ui_mut()), None);
    assert_eq!(name_of(&screen, ids.volume).as_deref(), Some("Volume"));
}
