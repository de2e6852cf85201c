//! End to end with the standard widgets: a scripted session (open the
//! dropdown, select, type, drag the slider, remove widgets), every update
//! applied to an `accesskit_consumer` tree and checked against the `Ui` after
//! each step; AccessKit actions give the same app actions as pointer / keys.

use crate::a11y_support;

use a11y_support::Screen;
use accesskit::{Action as AkAction, ActionData, ActionRequest, Role, Toggled};
use diegetic::a11y::node_id;
use diegetic::glam::Vec2;
use diegetic::testing::Harness;
use diegetic::{Action, PointerId, Size, Ui, WidgetId};
use diegetic_widgets::{
    Button, Checkbox, Column, Dropdown, Label, ProgressBar, ScrollView, Slider, TextInput,
};

struct Ids {
    col: WidgetId,
    title: WidgetId,
    go: WidgetId,
    opt: WidgetId,
    slider: WidgetId,
    colour: WidgetId,
    name: WidgetId,
    scroll: WidgetId,
}

fn ui() -> (Harness, Ids) {
    let mut ui = Ui::new(Size::new(320.0, 480.0));
    let col = ui.set_root(Column::new());
    let title = ui.add_child(col, Label::new("Settings")).expect("live");
    let go = ui.add_child(col, Button::new("Go")).expect("live");
    let opt = ui.add_child(col, Checkbox::new("Subtitles")).expect("live");
    let slider = Slider::new(0.0..=100.0)
        .with_step(1.0)
        .with_value(50.0)
        .with_length(200.0);
    let slider = ui.add_child(col, slider).expect("live");
    let colour = Dropdown::new(["Red", "Green", "Blue"]).with_label("Colour");
    let colour = ui.add_child(col, colour).expect("live");
    let name = TextInput::new().with_label("Name").with_width(200.0);
    let name = ui.add_child(col, name).expect("live");
    ui.add_child(col, ProgressBar::new(0.25)).expect("live");
    let mut list = Column::new();
    for i in 0..20 {
        list = list.with_child(Label::new(format!("Line {i}")));
    }
    let scroll = ui.add_child(col, ScrollView::new(list)).expect("live");
    (
        Harness::from_ui(ui),
        Ids {
            col,
            title,
            go,
            opt,
            slider,
            colour,
            name,
            scroll,
        },
    )
}

fn act(h: &mut Harness, action: AkAction, w: WidgetId, data: Option<ActionData>) -> bool {
    let r = req(h.ui(), action, w, data);
    h.ui_mut().accessibility_action(r)
}

fn req(ui: &Ui, action: AkAction, w: WidgetId, data: Option<ActionData>) -> ActionRequest {
    ActionRequest {
        action,
        target_tree: ui.accessibility_tree_id(),
        target_node: node_id(w),
        data,
    }
}

#[test]
fn every_widget_describes_itself() {
    let (mut h, ids) = ui();
    let screen = Screen::new(h.ui_mut());
    let n = |w| screen.node(w).expect("node");
    assert_eq!(
        (n(ids.title).role(), n(ids.title).value().as_deref()),
        (Role::Label, Some("Settings"))
    );
    assert_eq!(
        (n(ids.go).role(), n(ids.go).label().as_deref()),
        (Role::Button, Some("Go"))
    );
    assert!(n(ids.go).data().supports_action(AkAction::Click));
    assert!(n(ids.go).data().supports_action(AkAction::Focus));
    assert_eq!(n(ids.opt).role(), Role::CheckBox);
    assert_eq!(n(ids.opt).toggled(), Some(Toggled::False));
    let s = n(ids.slider);
    assert_eq!(s.role(), Role::Slider);
    assert_eq!(
        (
            s.numeric_value(),
            s.min_numeric_value(),
            s.max_numeric_value()
        ),
        (Some(50.0), Some(0.0), Some(100.0))
    );
    let d = n(ids.colour);
    assert_eq!(
        (d.role(), d.label().as_deref()),
        (Role::ComboBox, Some("Colour"))
    );
    assert_eq!(d.data().is_expanded(), Some(false));
    assert!(d.data().supports_action(AkAction::Expand));
    assert_eq!(
        (n(ids.name).role(), n(ids.name).label().as_deref()),
        (Role::TextInput, Some("Name"))
    );
    assert_eq!(n(ids.scroll).role(), Role::ScrollView);
    assert!(screen.tree.state().root().children().count() == 1);
}

#[test]
fn click_matches_a_pointer_click() {
    let (mut h, ids) = ui();
    let mut screen = Screen::new(h.ui_mut());
    for w in [ids.go, ids.opt] {
        h.click_widget(w).expect("live");
        let by_pointer: Vec<_> = h
            .take_actions()
            .into_iter()
            .map(|a| (a.widget, a.action))
            .collect();
        assert!(!by_pointer.is_empty());
        screen.sync(h.ui_mut());
        // Undo a checkbox toggle so the AT click does the same thing again.
        if w == ids.opt {
            h.click_widget(w).expect("live");
            h.take_actions();
        }
        let r = req(h.ui(), AkAction::Click, w, None);
        assert!(h.ui_mut().accessibility_action(r));
        let by_at: Vec<_> = h
            .take_actions()
            .into_iter()
            .map(|a| (a.widget, a.action))
            .collect();
        assert_eq!(by_pointer, by_at, "widget {w:?}");
        screen.sync(h.ui_mut());
    }
    assert_eq!(
        screen.node(ids.opt).and_then(|n| n.toggled()),
        Some(Toggled::True)
    );
}

#[test]
fn expand_shows_the_options_as_children_and_click_selects() {
    let (mut h, ids) = ui();
    let mut screen = Screen::new(h.ui_mut());
    assert!(act(&mut h, AkAction::Expand, ids.colour, None));
    screen.sync(h.ui_mut());
    let d = screen.node(ids.colour).expect("node");
    assert_eq!(d.data().is_expanded(), Some(true));
    let list = d
        .children()
        .next()
        .expect("the list is a child of the dropdown");
    assert_eq!(list.role(), Role::ListBox);
    let mut options = Vec::new();
    let mut stack = vec![list];
    while let Some(n) = stack.pop() {
        if n.role() == Role::ListBoxOption {
            options.push((n.label().unwrap_or_default(), n.locate().0));
        }
        stack.extend(n.children());
    }
    options.sort_by_key(|o| o.0.clone());
    let labels: Vec<_> = options.iter().map(|o| o.0.as_str()).collect();
    assert_eq!(labels, ["Blue", "Green", "Red"]);
    let green = diegetic::a11y::widget_id(options[1].1).expect("a widget");
    let r = req(h.ui(), AkAction::Click, green, None);
    assert!(h.ui_mut().accessibility_action(r));
    assert_eq!(
        h.take_actions()
            .into_iter()
            .map(|a| a.action)
            .collect::<Vec<_>>(),
        [Action::Selected(1)]
    );
    screen.sync(h.ui_mut());
    let d = screen.node(ids.colour).expect("node");
    assert_eq!(
        (d.data().is_expanded(), d.value().as_deref()),
        (Some(false), Some("Green"))
    );
    assert_eq!(d.children().count(), 0);
    // Expand then Collapse: closed again, nothing selected.
    assert!(act(&mut h, AkAction::Expand, ids.colour, None));
    assert!(act(&mut h, AkAction::Collapse, ids.colour, None));
    assert!(h.take_actions().is_empty());
    screen.sync(h.ui_mut());
    assert_eq!(h.ui().popups().count(), 0);
}

#[test]
fn slider_and_text_actions_emit_what_the_user_would() {
    let (mut h, ids) = ui();
    let mut screen = Screen::new(h.ui_mut());
    let r = req(
        h.ui(),
        AkAction::SetValue,
        ids.slider,
        Some(ActionData::NumericValue(30.0)),
    );
    assert!(h.ui_mut().accessibility_action(r));
    assert!(act(&mut h, AkAction::Increment, ids.slider, None));
    assert!(act(&mut h, AkAction::Decrement, ids.slider, None));
    let got: Vec<_> = h.take_actions().into_iter().map(|a| a.action).collect();
    assert_eq!(got, [30.0, 31.0, 30.0].map(Action::ValueChanged).to_vec());
    screen.sync(h.ui_mut());
    assert_eq!(
        screen.node(ids.slider).and_then(|n| n.numeric_value()),
        Some(30.0)
    );
    // The keyboard does the same for one step.
    h.ui_mut().set_focus(Some(ids.slider)).expect("focusable");
    h.key(diegetic::Key::ArrowRight);
    assert_eq!(
        h.take_actions()
            .into_iter()
            .map(|a| a.action)
            .collect::<Vec<_>>(),
        [Action::ValueChanged(31.0)]
    );

    let r = req(
        h.ui(),
        AkAction::SetValue,
        ids.name,
        Some(ActionData::Value("Bob".into())),
    );
    assert!(h.ui_mut().accessibility_action(r));
    let r = req(
        h.ui(),
        AkAction::ReplaceSelectedText,
        ids.name,
        Some(ActionData::Value("!".into())),
    );
    assert!(h.ui_mut().accessibility_action(r));
    let got: Vec<_> = h.take_actions().into_iter().map(|a| a.action).collect();
    assert_eq!(
        got,
        [
            Action::TextChanged("Bob".into()),
            Action::TextChanged("Bob!".into())
        ]
    );
    screen.sync(h.ui_mut());
    assert_eq!(
        screen.node(ids.name).and_then(|n| n.value()).as_deref(),
        Some("Bob!")
    );
}

#[test]
fn scripted_session_stays_in_step() {
    let (mut h, ids) = ui();
    let mut screen = Screen::new(h.ui_mut());
    // Open the dropdown with the pointer, choose with the keyboard.
    h.click_widget(ids.colour).expect("live");
    screen.sync(h.ui_mut());
    assert_eq!(
        screen.node(ids.colour).map(|n| n.children().count()),
        Some(1)
    );
    assert_eq!(screen.focus(), node_id(ids.colour));
    h.key(diegetic::Key::ArrowDown);
    screen.sync(h.ui_mut());
    h.key(diegetic::Key::Enter);
    screen.sync(h.ui_mut());
    assert_eq!(
        screen.node(ids.colour).and_then(|n| n.value()).as_deref(),
        h.ui()
            .widget::<Dropdown>(ids.colour)
            .and_then(|d| d.selected_text())
    );
    assert_eq!(
        screen.node(ids.colour).map(|n| n.children().count()),
        Some(0)
    );
    // Type into the text field.
    h.click_widget(ids.name).expect("live");
    screen.sync(h.ui_mut());
    assert_eq!(screen.focus(), node_id(ids.name));
    h.type_text("Ada");
    screen.sync(h.ui_mut());
    assert_eq!(
        screen.node(ids.name).and_then(|n| n.value()).as_deref(),
        Some("Ada")
    );
    // Drag the slider.
    let r = h.ui().rect(ids.slider).expect("live");
    h.drag(
        PointerId::MOUSE,
        r.center(),
        Vec2::new(r.max.x - 1.0, r.center().y),
        5,
    );
    screen.sync(h.ui_mut());
    let v = h.ui().widget::<Slider>(ids.slider).expect("slider").value();
    assert!(v > 50.0);
    assert_eq!(
        screen.node(ids.slider).and_then(|n| n.numeric_value()),
        Some(f64::from(v))
    );
    // Scroll the list: the lines' bounds follow.
    let sr = h.ui().rect(ids.scroll).expect("live");
    h.scroll_at(sr.center(), Vec2::new(0.0, 40.0));
    screen.sync(h.ui_mut());
    // Change one label: a small update.
    {
        let mut w = h.ui_mut().widget_mut(ids.title).expect("live");
        w.downcast_mut::<Label>()
            .expect("label")
            .set_text("Options!");
    }
    let n = screen.sync(h.ui_mut()).expect("an update");
    assert!(n <= 3, "{n} nodes");
    assert_eq!(
        screen.node(ids.title).and_then(|n| n.value()).as_deref(),
        Some("Options!")
    );
    // Remove widgets: the open dropdown (its list goes too) and the scroll view.
    h.click_widget(ids.colour).expect("live");
    screen.sync(h.ui_mut());
    h.ui_mut().remove(ids.colour).expect("live");
    screen.sync(h.ui_mut());
    assert!(screen.node(ids.colour).is_none());
    h.ui_mut().remove(ids.scroll).expect("live");
    h.ui_mut()
        .widget_mut(ids.go)
        .expect("live")
        .set_enabled(false);
    screen.sync(h.ui_mut());
    assert!(screen.node(ids.go).expect("go").is_disabled());
    assert!(!act(&mut h, AkAction::Click, ids.go, None));
    assert!(h.ui_mut().accessibility_update().is_none());
    assert_eq!(
        screen
            .tree
            .state()
            .root()
            .children()
            .next()
            .map(|c| c.locate().0),
        Some(node_id(ids.col))
    );
}
