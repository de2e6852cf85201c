//! TextInput through the harness: typing, editing keys, word jumps,
//! selection by keyboard and by pointer drag, clipboard hooks, placeholder,
//! max length, caret scrolling, multi-byte text, disabled state, golden.

#![allow(clippy::unwrap_used, reason = "tests fail loudly on purpose")]

use crate::common;

use common::{Place, check_golden, inside};
use diegetic::glam::Vec2;
use diegetic::testing::Harness;
use diegetic::{Action, Key, Modifiers, PointerId, Rect, Size, WidgetId, accesskit};
use diegetic_widgets::{MemoryClipboard, TextInput};

const FIELD: Rect = Rect {
    min: Vec2::new(10.0, 10.0),
    max: Vec2::new(250.0, 46.0),
};

fn setup(input: TextInput) -> (Harness, WidgetId) {
    let mut h = Harness::new(Size::new(260.0, 60.0), Place::new().at(FIELD, input));
    let id = h.ui().children(h.root().unwrap())[0];
    h.click_widget(id).unwrap();
    (h, id)
}

fn ti(h: &Harness, id: WidgetId) -> &TextInput {
    h.ui().widget::<TextInput>(id).unwrap()
}

fn changes(h: &mut Harness) -> Vec<String> {
    h.take_actions()
        .into_iter()
        .filter_map(|a| match a.action {
            Action::TextChanged(s) => Some(s),
            _ => None,
        })
        .collect()
}

const SHIFT: Modifiers = Modifiers::SHIFT;
const CTRL: Modifiers = Modifiers::CTRL;
const CTRL_SHIFT: Modifiers = Modifiers {
    shift: true,
    ctrl: true,
    alt: false,
};

#[test]
fn typing_and_editing_keys() {
    let (mut h, id) = setup(TextInput::new());
    assert_eq!(h.focused(), Some(id), "a click focuses the field");
    h.type_text("hello");
    h.type_text(" world");
    assert_eq!(ti(&h, id).text(), "hello world");
    assert_eq!(changes(&mut h), vec!["hello", "hello world"]);
    h.key(Key::Backspace);
    assert_eq!(ti(&h, id).text(), "hello worl");
    h.key(Key::Home);
    h.key(Key::Delete);
    assert_eq!(ti(&h, id).text(), "ello worl");
    h.key(Key::ArrowRight);
    h.type_text("L");
    assert_eq!(ti(&h, id).text(), "eLllo worl");
    h.key(Key::End);
    h.type_text("d");
    assert_eq!(ti(&h, id).text(), "eLllo world");
    assert_eq!(changes(&mut h).len(), 4);
    // Keys that change nothing emit nothing.
    h.key(Key::Delete);
    h.key(Key::ArrowRight);
    assert!(changes(&mut h).is_empty());
    h.key(Key::Enter);
    assert_eq!(
        h.pop_action().map(|a| a.action),
        Some(Action::Submitted("eLllo world".into()))
    );
    // Newlines and control characters never enter a single-line field.
    h.type_text("\n\t!");
    assert_eq!(ti(&h, id).text(), "eLllo world!");
}

#[test]
fn word_jumps_and_word_deletion() {
    let (mut h, id) = setup(TextInput::with_text("alpha beta, gamma"));
    h.key(Key::End);
    h.key_with(Key::ArrowLeft, CTRL);
    assert_eq!(ti(&h, id).editor().caret(), 12, "start of gamma");
    h.key_with(Key::ArrowLeft, CTRL);
    assert_eq!(ti(&h, id).editor().caret(), 10, "before the comma");
    h.key_with(Key::Backspace, CTRL);
    assert_eq!(ti(&h, id).text(), "alpha , gamma");
    h.key(Key::Home);
    h.key_with(Key::Delete, CTRL);
    assert_eq!(ti(&h, id).text(), ", gamma");
}

#[test]
fn keyboard_selection_and_replacement() {
    let (mut h, id) = setup(TextInput::with_text("abcdef"));
    h.key_with(Key::ArrowLeft, SHIFT);
    h.key_with(Key::ArrowLeft, SHIFT);
    assert_eq!(ti(&h, id).editor().selected_text(), "ef");
    h.type_text("X");
    assert_eq!(ti(&h, id).text(), "abcdX");
    h.key_with(Key::Home, SHIFT);
    assert_eq!(ti(&h, id).editor().selected_text(), "abcdX");
    h.key(Key::ArrowRight);
    assert_eq!(ti(&h, id).editor().caret(), 5, "Right collapses to the end");
    h.key_with(Key::ArrowLeft, CTRL_SHIFT);
    assert_eq!(ti(&h, id).editor().selected_text(), "abcdX");
    h.key_with(Key::Character('a'), CTRL);
    h.key(Key::Backspace);
    assert_eq!(ti(&h, id).text(), "");
}

#[test]
fn clipboard_copy_cut_paste_through_the_hook() {
    let clip = MemoryClipboard::new();
    let (mut h, id) = setup(TextInput::with_text("copy me").with_clipboard(clip.clone()));
    h.key_with(Key::ArrowLeft, CTRL_SHIFT);
    h.key_with(Key::Character('c'), CTRL);
    assert_eq!(clip.contents(), "me");
    assert_eq!(ti(&h, id).text(), "copy me");
    h.key_with(Key::Character('a'), CTRL);
    h.key_with(Key::Character('x'), CTRL);
    assert_eq!(clip.contents(), "copy me");
    assert_eq!(ti(&h, id).text(), "");
    h.key_with(Key::Character('v'), CTRL);
    h.key_with(Key::Character('v'), CTRL);
    assert_eq!(ti(&h, id).text(), "copy mecopy me");
    assert_eq!(changes(&mut h), vec!["", "copy me", "copy mecopy me"]);
    // Lines pasted into the one-line field run on as words.
    diegetic_widgets::Clipboard::set(&mut clip.clone(), "John\nSmith\r\nJr");
    h.key_with(Key::Character('a'), CTRL);
    h.key_with(Key::Character('v'), CTRL);
    assert_eq!(ti(&h, id).text(), "John Smith Jr");
}

#[test]
fn cut_without_a_clipboard_keeps_the_text() {
    // The default field has no clipboard: a cut would only delete.
    let (mut h, id) = setup(TextInput::with_text("secret password"));
    h.key_with(Key::Character('a'), CTRL);
    h.key_with(Key::Character('x'), CTRL);
    assert_eq!(ti(&h, id).text(), "secret password");
    assert!(changes(&mut h).is_empty());
    // Typing still replaces the selection, as always.
    h.type_text("new");
    assert_eq!(ti(&h, id).text(), "new");
}

#[test]
fn altgr_letters_type_instead_of_running_shortcuts() {
    // Windows reports AltGr as Ctrl+Alt: AltGr+A is Polish ą, AltGr+V, C and
    // X type too. The character arrives as text; the key must not select,
    // paste or cut.
    let clip = MemoryClipboard::new();
    diegetic_widgets::Clipboard::set(&mut clip.clone(), "pasted");
    let (mut h, id) = setup(TextInput::with_text("Zażółć gęślą").with_clipboard(clip.clone()));
    let altgr = Modifiers {
        shift: false,
        ctrl: true,
        alt: true,
    };
    for (c, typed) in [('a', "ą"), ('v', "@"), ('x', "»")] {
        h.key_with(Key::Character(c), altgr);
        h.type_text(typed);
    }
    assert_eq!(ti(&h, id).text(), "Zażółć gęśląą@»");
    assert_eq!(clip.contents(), "pasted");
}

#[test]
fn max_length_counts_chars() {
    let (mut h, id) = setup(TextInput::new().with_max_chars(5));
    h.type_text("日本語テキスト");
    assert_eq!(ti(&h, id).text(), "日本語テキ");
    h.type_text("x");
    assert_eq!(ti(&h, id).text(), "日本語テキ", "full: typing is ignored");
    h.key_with(Key::ArrowLeft, SHIFT);
    h.type_text("yz");
    assert_eq!(
        ti(&h, id).text(),
        "日本語テy",
        "replacing a selection keeps the limit"
    );
}

#[test]
fn pointer_drag_selects_and_click_places_the_caret() {
    let (mut h, id) = setup(TextInput::with_text("héllo wörld"));
    let left = FIELD.min.x + 10.0; // theme padding: the text starts here
    // Drag from the text start to far right: everything is selected.
    let y = FIELD.center().y;
    h.drag(
        PointerId::MOUSE,
        Vec2::new(left - 2.0, y),
        Vec2::new(FIELD.max.x - 2.0, y),
        6,
    );
    assert_eq!(ti(&h, id).editor().selected_text(), "héllo wörld");
    // Drag back from the end to the middle: a suffix is selected, ending on a
    // char boundary.
    let mid = left + 40.0;
    h.drag(
        PointerId::MOUSE,
        Vec2::new(FIELD.max.x - 2.0, y),
        Vec2::new(mid, y),
        6,
    );
    let e = ti(&h, id).editor();
    let sel = e.selected_text().to_owned();
    assert!(
        !sel.is_empty() && sel.len() < "héllo wörld".len(),
        "{sel:?}"
    );
    assert!("héllo wörld".ends_with(&sel));
    assert!(
        ti(&h, id)
            .text()
            .is_char_boundary(ti(&h, id).editor().caret())
    );
    // A drag past the field's left edge (captured) selects to the start.
    h.drag(
        PointerId::MOUSE,
        Vec2::new(mid, y),
        Vec2::new(-50.0, y + 30.0),
        6,
    );
    assert_eq!(ti(&h, id).editor().selection().start, 0);
    // A plain click collapses the selection at the pointer.
    h.click_at(Vec2::new(left + 1.0, y));
    assert!(!ti(&h, id).editor().has_selection());
    assert_eq!(ti(&h, id).editor().caret(), 0);
    assert!(
        changes(&mut h).is_empty(),
        "selection alone is no text change"
    );
}

#[test]
fn long_text_scrolls_to_keep_the_caret_visible() {
    let (mut h, id) = setup(TextInput::new());
    h.type_text(&"ÆØÅ scrolling text ".repeat(6));
    let field = h.ui().rect(id).unwrap();
    let caret = ti(&h, id).caret_rect(field);
    assert!(ti(&h, id).scroll_x() > 0.0, "scrolled");
    assert!(inside(caret, field), "caret {caret:?} inside {field:?}");
    h.key(Key::Home);
    assert_eq!(ti(&h, id).scroll_x(), 0.0);
    assert!(inside(ti(&h, id).caret_rect(field), field));
    for _ in 0..40 {
        h.key_with(Key::ArrowRight, CTRL);
        let c = ti(&h, id).caret_rect(field);
        assert!(inside(c, field), "after a word jump: {c:?}");
    }
}

#[test]
fn multibyte_text_never_splits_a_character() {
    let (mut h, id) = setup(TextInput::new());
    // `e` + combining acute, a flag (two regional indicators), a ZWJ family.
    let s = "añ日🚀e\u{301}🇺🇸👩\u{200D}👧z";
    h.type_text(s);
    // One Left per visible character: 8 from the end reach the start.
    for _ in 0..7 {
        h.key(Key::ArrowLeft);
        let e = ti(&h, id).editor();
        assert!(ti(&h, id).text().is_char_boundary(e.caret()));
        assert_ne!(e.caret(), 0, "fewer steps than characters");
    }
    h.key(Key::ArrowLeft);
    assert_eq!(ti(&h, id).editor().caret(), 0);
    h.key(Key::Delete);
    assert_eq!(ti(&h, id).text(), "ñ日🚀e\u{301}🇺🇸👩\u{200D}👧z");
    h.key(Key::End);
    h.key(Key::Backspace);
    h.key(Key::Backspace);
    assert_eq!(
        ti(&h, id).text(),
        "ñ日🚀e\u{301}🇺🇸",
        "the family goes as one"
    );
    h.key(Key::Backspace);
    assert_eq!(ti(&h, id).text(), "ñ日🚀e\u{301}", "the flag goes as one");
    h.key(Key::ArrowLeft);
    h.key_with(Key::ArrowLeft, SHIFT);
    assert_eq!(ti(&h, id).editor().selected_text(), "🚀");
    h.type_text("€");
    assert_eq!(ti(&h, id).text(), "ñ日€e\u{301}");
    // A combining mark typed after a letter joins it: one Backspace removes both.
    h.key(Key::End);
    h.type_text("o\u{308}");
    assert_eq!(ti(&h, id).text(), "ñ日€e\u{301}o\u{308}");
    h.key(Key::Backspace);
    assert_eq!(ti(&h, id).text(), "ñ日€e\u{301}");
}

#[test]
fn disabled_input_ignores_pointer_keyboard_and_gamepad() {
    let mut h = Harness::new(
        Size::new(260.0, 60.0),
        Place::new().at(FIELD, TextInput::with_text("locked")),
    );
    let id = h.ui().children(h.root().unwrap())[0];
    h.ui_mut().widget_mut(id).unwrap().set_enabled(false);
    h.update();
    h.click_widget(id).unwrap();
    assert_eq!(h.focused(), None);
    assert!(h.ui_mut().set_focus(Some(id)).is_err());
    h.tab();
    assert_eq!(h.focused(), None);
    h.type_text("x");
    h.key(Key::Backspace);
    h.key(Key::Enter);
    assert!(!h.ui_mut().activate_focused());
    h.drag(PointerId::MOUSE, FIELD.min, FIELD.center(), 4);
    assert_eq!(ti(&h, id).text(), "locked");
    assert!(!ti(&h, id).editor().has_selection());
    assert!(h.take_actions().is_empty());
    // A screen reader is not offered edits the field would refuse.
    let node = |h: &mut Harness| {
        let snap = h.ui_mut().accessibility_snapshot();
        let n = diegetic::a11y::node_id(id);
        snap.nodes.into_iter().find(|(k, _)| *k == n).unwrap().1
    };
    let n = node(&mut h);
    assert!(n.is_disabled());
    assert!(!n.supports_action(accesskit::Action::SetValue));
    assert!(!n.supports_action(accesskit::Action::ReplaceSelectedText));
    h.ui_mut().widget_mut(id).unwrap().set_enabled(true);
    h.update();
    assert!(node(&mut h).supports_action(accesskit::Action::SetValue));
}

#[test]
fn accessibility_role_is_text_input() {
    let (h, id) = setup(TextInput::new());
    assert_eq!(
        h.ui().widget_dyn(id).unwrap().accessibility_role(),
        accesskit::Role::TextInput
    );
}

#[test]
fn golden_text_input_states() {
    let fields = [
        Rect::new(16.0, 16.0, 260.0, 36.0),
        Rect::new(16.0, 64.0, 260.0, 36.0),
        Rect::new(16.0, 112.0, 260.0, 36.0),
        Rect::new(16.0, 160.0, 260.0, 36.0),
    ];
    let mut h = Harness::new(
        Size::new(292.0, 212.0),
        Place::new()
            .at(fields[0], TextInput::new().with_placeholder("Callsign…"))
            .at(fields[1], TextInput::with_text("Nostromo"))
            .at(fields[2], TextInput::with_text("Weyland-Yutani Corp."))
            .at(fields[3], TextInput::with_text("Disabled field")),
    );
    let kids = h.ui().children(h.root().unwrap()).to_vec();
    h.ui_mut().widget_mut(kids[3]).unwrap().set_enabled(false);
    // Selection in an unfocused field, then focus (caret) in another.
    h.ui_mut().set_focus(Some(kids[2])).unwrap();
    h.key_with(Key::ArrowLeft, CTRL_SHIFT);
    h.key_with(Key::ArrowLeft, CTRL_SHIFT);
    h.click_widget(kids[1]).unwrap();
    h.key(Key::End);
    check_golden("text_input", &mut h);
    // Focused empty field with the placeholder and caret.
    h.click_widget(kids[0]).unwrap();
    check_golden("text_input_focused_empty", &mut h);
}

/// Double-click selects the word under the pointer, triple-click the line;
/// presses farther apart in time (UI time, `advance`) are single clicks.
#[test]
fn double_click_selects_a_word_and_triple_click_the_line() {
    use diegetic::testing::Harness;
    use diegetic::{PointerId, Size};
    use diegetic_widgets::TextInput;
    let mut h = Harness::new(
        Size::new(400.0, 60.0),
        TextInput::with_text("hello big world"),
    );
    let id = h.root().unwrap();
    h.advance(0.0);
    let field = |h: &Harness| {
        h.ui()
            .widget::<TextInput>(id)
            .unwrap()
            .editor()
            .selected_text()
            .to_owned()
    };
    // A point inside "big": the caret rect of byte 7 in the field.
    h.ui_mut()
        .widget_mut(id)
        .unwrap()
        .downcast_mut::<TextInput>()
        .unwrap()
        .set_selection(7, 7);
    h.update();
    let rect = h.ui().rect(id).unwrap();
    let x = h
        .ui()
        .widget::<TextInput>(id)
        .unwrap()
        .caret_rect(rect)
        .min
        .x;
    let at = diegetic::glam::Vec2::new(x, rect.center().y);
    let click = |h: &mut Harness| {
        h.pointer_down(PointerId::MOUSE, at);
        h.pointer_up(PointerId::MOUSE, at);
        h.advance(0.1);
    };
    click(&mut h);
    assert_eq!(field(&h), "", "one click places the caret");
    click(&mut h);
    assert_eq!(field(&h), "big", "double-click: the word");
    click(&mut h);
    assert_eq!(field(&h), "hello big world", "triple-click: the line");
    // After a pause the series starts over.
    h.advance(1.0);
    click(&mut h);
    assert_eq!(field(&h), "");
}

/// The caret and pointer mapping in shaped, bidirectional text: Hebrew
/// reads from the right, so the caret after typing is at the left end; Left
/// moves on through the text; a click on the right half of the first
/// letter puts the caret before it; Backspace deletes one grapheme (a base
/// with its combining mark).
#[test]
fn hebrew_and_combining_marks_edit_in_reading_order() {
    use diegetic_widgets::text_input::{byte_at_x, caret_x};
    let (mut h, id) = setup(TextInput::new());
    h.type_text("שלום");
    let field = ti(&h, id);
    let layout = h.ui().text().layout(
        field.text(),
        &diegetic::TextStyle::sized(16.0),
        f32::INFINITY,
    );
    let end = caret_x(&layout, field.text().len());
    let start = caret_x(&layout, 0);
    assert!(
        end < start,
        "the end of Hebrew text is on the left: {end} vs {start}"
    );
    // Each character boundary is left of the one before it.
    let xs: Vec<f32> = (0..=4).map(|i| caret_x(&layout, i * 2)).collect();
    assert!(xs.windows(2).all(|w| w[1] < w[0]), "{xs:?}");
    // The first letter (rightmost): its right half is before it.
    let first = layout.glyphs().iter().find(|g| g.byte == 0).unwrap();
    assert!(first.rtl);
    assert_eq!(byte_at_x(&layout, 8, first.pen_x + first.advance * 0.9), 0);
    assert_eq!(byte_at_x(&layout, 8, first.pen_x + first.advance * 0.1), 2);
    // Home, then Left (reading order: forward) twice, then a typed letter
    // lands after the second Hebrew letter.
    h.key(Key::Home);
    h.key(Key::ArrowLeft);
    h.key(Key::ArrowLeft);
    h.type_text("x");
    assert_eq!(ti(&h, id).text(), "שלxום");
    // A base with a combining acute is one grapheme for Backspace.
    let (mut h, id) = setup(TextInput::new());
    h.type_text("ae\u{301}");
    h.key(Key::Backspace);
    assert_eq!(ti(&h, id).text(), "a");
}

/// A ligature ("fi" in DejaVu Sans is one glyph) still takes a caret
/// between its letters: the cluster's width is shared by its characters.
#[test]
fn a_caret_between_the_letters_of_a_ligature() {
    use diegetic_widgets::text_input::caret_x;
    let ts = diegetic::TextSystem::new();
    let layout = ts.layout("fi", &diegetic::TextStyle::sized(32.0), f32::INFINITY);
    assert_eq!(layout.glyphs().len(), 1, "one ligature glyph");
    let (a, b, c) = (
        caret_x(&layout, 0),
        caret_x(&layout, 1),
        caret_x(&layout, 2),
    );
    assert!(a < b && b < c, "{a} {b} {c}");
}

/// A selection from English into Hebrew is two boxes: "b " on the left of
/// the Hebrew word, "ש" at its right end, nothing over the rest.
#[test]
fn a_selection_across_directions_is_one_box_per_visual_run() {
    use diegetic_widgets::text_input::selection_spans;
    let ts = diegetic::TextSystem::new();
    let text = "ab שלום cd";
    let l = ts.layout(text, &diegetic::TextStyle::sized(16.0), f32::INFINITY);
    let shin = text.find('ש').unwrap();
    let spans = selection_spans(&l, 1..shin + 'ש'.len_utf8());
    assert_eq!(spans.len(), 2, "{spans:?}");
    let x = |byte: usize| {
        l.glyphs()
            .iter()
            .find(|g| g.byte as usize == byte)
            .unwrap()
            .pen_x
    };
    assert!(
        spans[0].0 <= x(1) && x(1) < spans[0].1,
        "b in the first box"
    );
    assert!(
        spans[1].0 <= x(shin) && x(shin) < spans[1].1,
        "ש in the second"
    );
    // The letters between (לום) are not covered.
    let lamed = text.find('ל').unwrap();
    assert!(!spans.iter().any(|s| s.0 <= x(lamed) && x(lamed) < s.1));
    // Everything selected is one box.
    assert_eq!(selection_spans(&l, 0..text.len()).len(), 1);
}
