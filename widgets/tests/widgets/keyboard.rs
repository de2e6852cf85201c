//! The on-surface keyboard types into the focused widget through the same
//! key / text path as a physical keyboard, keeps the focus where it is,
//! shifts, locks caps, switches pages, repeats held keys and names every key
//! for a screen reader.

#![allow(clippy::unwrap_used, reason = "tests fail loudly on purpose")]

use diegetic::testing::Harness;
use diegetic::{PointerId, Size, WidgetId};
use diegetic_widgets::{
    Column, CrossAxisAlignment, KeyboardPage, ShiftState, TextInput, VirtualKeyboard,
};

fn setup() -> (Harness, WidgetId, WidgetId) {
    let col = Column::new()
        .cross_alignment(CrossAxisAlignment::Stretch)
        .with_child(TextInput::new().with_label("Name"))
        .with_child(VirtualKeyboard::new());
    let mut h = Harness::new(Size::new(420.0, 220.0), col);
    let root = h.root().unwrap();
    let kids = h.ui().children(root).to_vec();
    let (input, kb) = (kids[0], kids[1]);
    h.click_widget(input).unwrap();
    assert_eq!(h.focused(), Some(input));
    (h, input, kb)
}

fn key(h: &Harness, kb: WidgetId, name: &str) -> WidgetId {
    h.ui()
        .widget::<VirtualKeyboard>(kb)
        .unwrap()
        .key_named(name)
        .unwrap_or_else(|| panic!("no key named {name}"))
}

fn tap(h: &mut Harness, kb: WidgetId, name: &str) {
    let k = key(h, kb, name);
    h.click_widget(k).unwrap();
}

fn text(h: &Harness, input: WidgetId) -> String {
    h.ui().widget::<TextInput>(input).unwrap().text().to_owned()
}

#[test]
fn keys_type_into_the_focused_input_and_leave_focus_there() {
    let (mut h, input, kb) = setup();
    for k in ["h", "i", "Space", "t", "h", "e", "r", "e"] {
        tap(&mut h, kb, k);
        assert_eq!(h.focused(), Some(input), "focus kept after {k}");
    }
    assert_eq!(text(&h, input), "hi there");
    tap(&mut h, kb, "Backspace");
    tap(&mut h, kb, "Backspace");
    assert_eq!(text(&h, input), "hi the");
    // Arrows move the caret like physical ones: insert before "the".
    for _ in 0..3 {
        tap(&mut h, kb, "Left");
    }
    tap(&mut h, kb, "o");
    assert_eq!(text(&h, input), "hi othe");
    tap(&mut h, kb, "Right");
    tap(&mut h, kb, "x");
    assert_eq!(text(&h, input), "hi otxhe");
}

#[test]
fn shift_once_then_caps_lock_then_off() {
    let (mut h, input, kb) = setup();
    tap(&mut h, kb, "Shift");
    assert_eq!(
        h.ui().widget::<VirtualKeyboard>(kb).unwrap().shift(),
        ShiftState::Once
    );
    tap(&mut h, kb, "A");
    tap(&mut h, kb, "b");
    assert_eq!(text(&h, input), "Ab", "one-shot shift");
    tap(&mut h, kb, "Shift");
    tap(&mut h, kb, "Shift");
    assert_eq!(
        h.ui().widget::<VirtualKeyboard>(kb).unwrap().shift(),
        ShiftState::Locked
    );
    tap(&mut h, kb, "C");
    tap(&mut h, kb, "D");
    tap(&mut h, kb, "Caps Lock");
    tap(&mut h, kb, "e");
    assert_eq!(text(&h, input), "AbCDe");
}

#[test]
fn the_symbols_page_types_digits_and_switches_back() {
    let (mut h, input, kb) = setup();
    tap(&mut h, kb, "Symbols");
    assert_eq!(
        h.ui().widget::<VirtualKeyboard>(kb).unwrap().page(),
        KeyboardPage::Symbols
    );
    for k in ["4", "2", "@"] {
        tap(&mut h, kb, k);
    }
    tap(&mut h, kb, "Letters");
    tap(&mut h, kb, "z");
    assert_eq!(text(&h, input), "42@z");
    assert_eq!(h.focused(), Some(input));
}

#[test]
fn a_held_key_repeats_until_released() {
    let (mut h, input, kb) = setup();
    let k = key(&h, kb, "x");
    let at = h.center_of(k).unwrap();
    h.pointer_down(PointerId::MOUSE, at);
    assert_eq!(text(&h, input), "x", "types on press");
    // 0.5 s delay, then every 80 ms: at 1.0 s six more.
    for _ in 0..50 {
        h.advance(0.02);
    }
    let held = text(&h, input);
    assert!((6..=8).contains(&(held.len() - 1)), "repeated: {held:?}");
    h.pointer_up(PointerId::MOUSE, at);
    for _ in 0..50 {
        h.advance(0.02);
    }
    assert_eq!(text(&h, input), held, "released: no more");
    assert!(!h.ui().is_animating() || text(&h, input) == held);
}

#[test]
fn a_held_key_stops_when_the_pointer_slides_off_or_leaves() {
    let (mut h, input, kb) = setup();
    let k = key(&h, kb, "x");
    let at = h.center_of(k).unwrap();
    for off in [true, false] {
        h.pointer_down(PointerId::MOUSE, at);
        for _ in 0..40 {
            h.advance(0.02);
        }
        // A ray drifting off the held key, or off the panel.
        if off {
            h.pointer_move(PointerId::MOUSE, h.center_of(input).unwrap());
        } else {
            h.pointer_leave(PointerId::MOUSE);
        }
        let typed = text(&h, input);
        assert!(typed.len() > 1, "repeated while held: {typed:?}");
        for _ in 0..50 {
            h.advance(0.02);
        }
        assert_eq!(text(&h, input), typed, "no more once off the key");
        h.pointer_up(PointerId::MOUSE, at);
        assert_eq!(text(&h, input), typed, "the release types nothing");
    }
}

#[test]
fn every_key_is_a_named_button() {
    let (mut h, _input, kb) = setup();
    let keys = h
        .ui()
        .widget::<VirtualKeyboard>(kb)
        .unwrap()
        .keys()
        .to_vec();
    assert_eq!(keys.len(), 37);
    let tree = h.ui_mut().accessibility_snapshot();
    let names: Vec<String> = keys
        .iter()
        .map(|&k| {
            let id = diegetic::a11y::node_id(k);
            let (_, node) = tree.nodes.iter().find(|(n, _)| *n == id).expect("key node");
            assert_eq!(node.role(), diegetic::accesskit::Role::Button);
            node.label().unwrap_or_default().to_owned()
        })
        .collect();
    assert!(names.iter().all(|n| !n.is_empty()), "{names:?}");
    for want in [
        "q",
        "Backspace",
        "Enter",
        "Shift",
        "Space",
        "Symbols",
        "Left",
        "Right",
    ] {
        assert!(names.iter().any(|n| n == want), "{want} in {names:?}");
    }
}
