//! IME composition in `TextInput` through `Ui::ime_event`: the composition
//! shows at the caret (pixels change, the text does not), a commit inserts
//! once, cancelling restores, the selection is replaced, and the cursor
//! area for the candidate window follows the composition's cursor.

#![allow(clippy::unwrap_used, reason = "tests fail loudly on purpose")]

use diegetic::testing::Harness;
use diegetic::{Action, ImeEvent, Size, WidgetId};
use diegetic_widgets::TextInput;

fn setup(text: &str) -> (Harness, WidgetId) {
    let mut h = Harness::new(Size::new(300.0, 60.0), TextInput::with_text(text));
    let id = h.root().unwrap();
    h.click_widget(id).unwrap();
    h.take_actions();
    (h, id)
}

fn pre(text: &str) -> ImeEvent {
    ImeEvent::Preedit {
        text: text.to_owned(),
        cursor: Some((text.len(), text.len())),
    }
}

fn field(h: &Harness, id: WidgetId) -> &TextInput {
    h.ui().widget::<TextInput>(id).unwrap()
}

fn changes(h: &mut Harness) -> Vec<String> {
    h.take_actions()
        .into_iter()
        .filter_map(|a| match a.action {
            Action::TextChanged(t) => Some(t),
            _ => None,
        })
        .collect()
}

#[test]
fn a_japanese_composition_commits_once() {
    let (mut h, id) = setup("");
    let mut last_x = f32::NEG_INFINITY;
    // Romaji as typed, then the kana it turns into (the default font has no
    // kana glyphs, so the cursor area is checked on the romaji steps).
    for step in ["n", "ni", "nih", "niho", "nihon", "にほん"] {
        assert!(h.ui_mut().ime_event(&pre(step)));
        assert_eq!(field(&h, id).text(), "", "nothing committed during {step}");
        assert_eq!(field(&h, id).composition(), Some(step));
        let area = h.ui().ime_cursor_area().expect("a cursor area");
        if step.is_ascii() {
            assert!(
                area.min.x > last_x,
                "the cursor area follows the composition"
            );
            last_x = area.min.x;
        }
    }
    assert!(changes(&mut h).is_empty(), "no TextChanged while composing");
    h.ui_mut().ime_event(&ImeEvent::Commit("日本".to_owned()));
    assert_eq!(field(&h, id).text(), "日本");
    assert!(!field(&h, id).is_composing());
    assert_eq!(changes(&mut h), vec!["日本".to_owned()]);
    assert_eq!(field(&h, id).editor().caret(), "日本".len());
}

#[test]
fn cancelling_a_composition_restores_text_and_pixels() {
    let (mut h, id) = setup("abc");
    let pixels = |h: &mut Harness| {
        h.render();
        h.ui().canvas().pixels().to_vec()
    };
    let before = pixels(&mut h);
    h.ui_mut().ime_event(&pre("ka"));
    let composing = pixels(&mut h);
    assert_ne!(before, composing, "the composition is drawn");
    assert_eq!(field(&h, id).text(), "abc");
    // An empty composition cancels.
    h.ui_mut().ime_event(&pre(""));
    assert!(!field(&h, id).is_composing());
    assert_eq!(field(&h, id).text(), "abc");
    assert_eq!(pixels(&mut h), before, "back to the same pixels");
    // So does turning the input method off mid-composition.
    h.ui_mut().ime_event(&pre("한"));
    h.ui_mut().ime_event(&ImeEvent::Disabled);
    assert_eq!(field(&h, id).text(), "abc");
    assert!(changes(&mut h).is_empty());
}

#[test]
fn a_composition_ends_when_the_field_loses_focus() {
    use diegetic::{Key, KeyEvent};
    let mut h = Harness::new(
        Size::new(300.0, 120.0),
        diegetic_widgets::Column::new()
            .with_child(TextInput::with_text("abc"))
            .with_child(TextInput::new()),
    );
    let kids = h.ui().children(h.root().unwrap()).to_vec();
    let (a, b) = (kids[0], kids[1]);
    h.click_widget(a).unwrap();
    h.ui_mut().ime_event(&pre("にほん"));
    assert!(field(&h, a).is_composing());
    // Tab away: the IME goes on with the next field, this one drops what it
    // showed (nothing inserted).
    h.ui_mut().key_event(KeyEvent::press(Key::Tab));
    h.update();
    assert_eq!(h.focused(), Some(b));
    assert!(!field(&h, a).is_composing());
    assert_eq!(field(&h, a).text(), "abc");
    h.ui_mut().ime_event(&ImeEvent::Commit("日本".to_owned()));
    assert_eq!(field(&h, b).text(), "日本");
    assert_eq!(field(&h, a).text(), "abc");
    // Back in `a`, a Backspace edits its own text: nothing composed is left.
    h.click_widget(a).unwrap();
    h.key(Key::End);
    h.key(Key::Backspace);
    assert_eq!(field(&h, a).text(), "ab");
    assert_eq!(field(&h, a).composition(), None);
}

#[test]
fn a_commit_replaces_the_selection() {
    let (mut h, id) = setup("hello");
    h.ui_mut()
        .widget_mut(id)
        .unwrap()
        .downcast_mut::<TextInput>()
        .unwrap()
        .set_selection(0, 5);
    h.ui_mut().ime_event(&pre("は"));
    assert_eq!(
        field(&h, id).text(),
        "hello",
        "shown in place of the selection only"
    );
    h.ui_mut().ime_event(&ImeEvent::Commit("ハロー".to_owned()));
    assert_eq!(field(&h, id).text(), "ハロー");
}

#[test]
fn the_cursor_inside_a_composition_moves_the_cursor_area() {
    let (mut h, _id) = setup("");
    let at = |h: &mut Harness, end: usize| {
        h.ui_mut().ime_event(&ImeEvent::Preedit {
            text: "日本語".to_owned(),
            cursor: Some((end, end)),
        });
        h.ui().ime_cursor_area().unwrap().min.x
    };
    let (one, three) = (at(&mut h, 3), at(&mut h, 9));
    assert!(three > one, "{one} < {three}");
    // A cursor off a char boundary is not trusted: hidden, no panic.
    let _ = at(&mut h, 4);
    // Typed text (a physical key) ends the composition and inserts.
    h.ui_mut().text_event("x");
    assert!(
        !h.ui()
            .widget::<TextInput>(h.root().unwrap())
            .unwrap()
            .is_composing()
    );
}

#[test]
fn a_panel_places_the_candidate_window_at_the_caret_in_the_world() {
    use diegetic::glam::Vec3;
    use diegetic::{Panel, QuadSurface};
    let mut ui = diegetic::Ui::new(Size::new(300.0, 60.0));
    let id = ui.set_root(TextInput::new());
    ui.set_focus(Some(id)).unwrap();
    let quad = QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::Y, 3.0, 0.6).unwrap();
    let mut panel = Panel::new(ui, quad);
    assert!(
        panel.ime_cursor_world().is_none(),
        "not placed before an update: no guess"
    );
    panel.update();
    let empty = panel.ime_cursor_world().expect("focused field");
    panel.ui_mut().ime_event(&pre("kana"));
    let composing = panel.ime_cursor_world().expect("still");
    assert!(
        composing.position.x > empty.position.x,
        "moves right with the composition"
    );
    let area = panel.ui().ime_cursor_area().unwrap();
    let rect = panel.ui().rect(id).unwrap();
    assert!(
        empty.position.y < 0.0,
        "below the field's middle: the caret's bottom edge ({area:?} in {rect:?}, {empty:?})"
    );
}
