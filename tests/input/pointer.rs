//! Pointer routing: click synthesis, hover per pointer, capture, two pointers
//! at once, scroll bubbling, removal of widgets in use, bad input.

#![allow(clippy::unwrap_used, reason = "tests fail loudly on purpose")]

use crate::common;

use common::{Ev, Probe, clicks_of, events_of, log, r, v};
use diegetic::testing::Harness;
use diegetic::{
    Action, PointerButton, PointerEventKind, PointerId, PointerInput, PointerOptions, Size,
    StatusChange, WidgetId,
};

const L: PointerId = PointerId::LEFT_HAND;
const R: PointerId = PointerId::RIGHT_HAND;
const M: PointerId = PointerId::MOUSE;

/// Root 200×100 with two buttons: `a` at (10,10,40,20), `b` at (100,10,40,20).
fn two_buttons(log: &common::Log) -> (Harness, WidgetId, WidgetId) {
    let root = Probe::new("root", 200.0, 100.0)
        .children(&[r(10.0, 10.0, 40.0, 20.0), r(100.0, 10.0, 40.0, 20.0)])
        .logged(log);
    let mut h = Harness::new(Size::new(200.0, 100.0), root);
    let root = h.root().unwrap();
    let a = h
        .ui_mut()
        .add_child(root, Probe::button("a", 40.0, 20.0).logged(log))
        .unwrap();
    let b = h
        .ui_mut()
        .add_child(root, Probe::button("b", 40.0, 20.0).logged(log))
        .unwrap();
    h.update();
    (h, a, b)
}

fn moves_of(log: &common::Log, name: &str, pointer: PointerId) -> Vec<diegetic::glam::Vec2> {
    events_of(log, name)
        .into_iter()
        .filter_map(|e| match e {
            Ev::Pointer(p) if p.kind == PointerEventKind::Move && p.pointer == pointer => {
                Some(p.position)
            }
            _ => None,
        })
        .collect()
}

#[test]
fn click_is_synthesized_on_release_over_the_pressed_widget() {
    let lg = log();
    let (mut h, a, _) = two_buttons(&lg);
    h.click_widget(a).unwrap();
    assert_eq!(clicks_of(&lg, "a"), 1);
    let act = h.pop_action().unwrap();
    assert_eq!((act.widget, act.action), (a, Action::Clicked));
    // A small wobble within the threshold still clicks.
    h.mouse_down(v(30.0, 20.0));
    h.mouse_move(v(32.0, 22.0));
    h.mouse_up(v(31.0, 21.0));
    assert_eq!(clicks_of(&lg, "a"), 2);
}

#[test]
fn release_elsewhere_does_not_click() {
    let lg = log();
    let (mut h, a, b) = two_buttons(&lg);
    h.mouse_down(v(30.0, 20.0));
    assert_eq!(h.ui().pressed(M), Some(a));
    h.mouse_up(v(120.0, 20.0));
    assert_eq!(clicks_of(&lg, "a"), 0);
    assert_eq!(clicks_of(&lg, "b"), 0);
    assert!(h.pop_action().is_none());
    // The release went to the captured widget, not to `b`.
    assert!(events_of(&lg, "a").iter().any(
        |e| matches!(e, Ev::Pointer(p) if p.kind == PointerEventKind::Up(PointerButton::Primary))
    ));
    assert!(
        events_of(&lg, "b")
            .iter()
            .all(|e| !matches!(e, Ev::Pointer(p) if matches!(p.kind, PointerEventKind::Up(_))))
    );
    assert_eq!(h.ui().hovered(M), Some(b));
}

#[test]
fn drag_beyond_threshold_does_not_click_even_when_coming_back() {
    let lg = log();
    let (mut h, _, _) = two_buttons(&lg);
    h.mouse_down(v(20.0, 20.0));
    h.mouse_move(v(45.0, 20.0)); // 25 texels, still over `a`
    h.mouse_move(v(20.0, 20.0));
    h.mouse_up(v(20.0, 20.0));
    assert_eq!(clicks_of(&lg, "a"), 0);
    // A larger threshold makes the same gesture a click.
    h.ui_mut().set_pointer_options(
        M,
        PointerOptions {
            drag_threshold: 30.0,
            search_radius: 0.0,
        },
    );
    h.mouse_down(v(20.0, 20.0));
    h.mouse_move(v(45.0, 20.0));
    h.mouse_up(v(20.0, 20.0));
    assert_eq!(clicks_of(&lg, "a"), 1);
}

#[test]
fn hover_enter_and_leave_are_per_pointer() {
    let lg = log();
    let (mut h, a, b) = two_buttons(&lg);
    h.pointer_move(M, v(20.0, 20.0));
    h.pointer_move(L, v(110.0, 20.0));
    h.pointer_move(R, v(30.0, 15.0));
    assert_eq!(h.ui().hovered(M), Some(a));
    assert_eq!(h.ui().hovered(L), Some(b));
    assert_eq!(h.ui().hovered(R), Some(a));
    h.pointer_move(M, v(70.0, 60.0)); // over nothing that accepts
    assert_eq!(h.ui().hovered(M), None);
    assert_eq!(h.ui().hovered(R), Some(a), "the right hand still hovers a");
    h.pointer_leave(L);
    assert_eq!(h.ui().hovered(L), None);
    let hov = |name: &str| -> Vec<(PointerId, bool)> {
        events_of(&lg, name)
            .into_iter()
            .filter_map(|e| match e {
                Ev::Status(StatusChange::Hovered { pointer, hovered }) => Some((pointer, hovered)),
                _ => None,
            })
            .collect()
    };
    assert_eq!(hov("a"), vec![(M, true), (R, true), (M, false)]);
    assert_eq!(hov("b"), vec![(L, true), (L, false)]);
}

#[test]
fn capture_follows_the_pointer_outside_the_widget_and_the_canvas() {
    let lg = log();
    let (mut h, a, b) = two_buttons(&lg);
    h.mouse_down(v(20.0, 20.0));
    assert_eq!(h.ui().captured(M), Some(a));
    for p in [v(120.0, 20.0), v(-50.0, -30.0), v(500.0, 900.0)] {
        h.mouse_move(p);
    }
    assert_eq!(
        moves_of(&lg, "a", M)[1..],
        [v(120.0, 20.0), v(-50.0, -30.0), v(500.0, 900.0)]
    );
    assert!(
        moves_of(&lg, "b", M).is_empty(),
        "b never sees the captured pointer"
    );
    // While captured elsewhere, nothing else is hovered.
    assert_eq!(h.ui().hovered(M), None);
    h.mouse_up(v(-50.0, -30.0));
    assert_eq!(h.ui().captured(M), None);
    assert_eq!(clicks_of(&lg, "a"), 0);
    let ups: Vec<_> = events_of(&lg, "a")
        .into_iter()
        .filter_map(|e| match e {
            Ev::Pointer(p) if matches!(p.kind, PointerEventKind::Up(_)) => {
                Some((p.position, p.local))
            }
            _ => None,
        })
        .collect();
    assert_eq!(ups, vec![(v(-50.0, -30.0), v(-60.0, -40.0))]);
    assert!(events_of(&lg, "b").is_empty(), "{b:?} saw nothing");
}

#[test]
fn leave_keeps_the_capture_and_cancel_ends_the_press_without_click() {
    let lg = log();
    let (mut h, a, _) = two_buttons(&lg);
    h.mouse_down(v(20.0, 20.0));
    h.pointer_leave(M);
    assert_eq!(h.ui().captured(M), Some(a));
    h.mouse_move(v(21.0, 20.0));
    assert_eq!(moves_of(&lg, "a", M).last(), Some(&v(21.0, 20.0)));
    h.pointer_cancel(M);
    assert_eq!(h.ui().captured(M), None);
    assert_eq!(h.ui().pressed(M), None);
    assert!(
        events_of(&lg, "a")
            .iter()
            .any(|e| matches!(e, Ev::Pointer(p) if p.kind == PointerEventKind::Cancel))
    );
    h.mouse_up(v(20.0, 20.0));
    assert_eq!(clicks_of(&lg, "a"), 0);
}

#[test]
fn two_pointers_drag_two_widgets_at_the_same_time() {
    let lg = log();
    let (mut h, a, b) = two_buttons(&lg);
    h.pointer_down(L, v(20.0, 20.0));
    h.pointer_down(R, v(110.0, 20.0));
    assert_eq!(h.ui().captured(L), Some(a));
    assert_eq!(h.ui().captured(R), Some(b));
    for i in 1..=5 {
        let t = i as f32 * 10.0;
        h.pointer_move(L, v(20.0 + t, 20.0 + t));
        h.pointer_move(R, v(110.0 - t, 20.0 + t));
    }
    assert_eq!(moves_of(&lg, "a", R), vec![], "a never sees the right hand");
    assert_eq!(moves_of(&lg, "b", L), vec![], "b never sees the left hand");
    assert_eq!(moves_of(&lg, "a", L).last(), Some(&v(70.0, 70.0)));
    assert_eq!(moves_of(&lg, "b", R).last(), Some(&v(60.0, 70.0)));
    // Releasing one hand leaves the other's drag intact.
    h.pointer_up(L, v(70.0, 70.0));
    assert_eq!(h.ui().captured(L), None);
    assert_eq!(h.ui().captured(R), Some(b));
    h.pointer_move(R, v(0.0, 0.0));
    assert_eq!(moves_of(&lg, "b", R).last(), Some(&v(0.0, 0.0)));
    h.pointer_up(R, v(0.0, 0.0));
    assert_eq!(clicks_of(&lg, "a") + clicks_of(&lg, "b"), 0);
    // Simultaneous clicks on both by different hands both register.
    h.pointer_down(L, v(20.0, 20.0));
    h.pointer_down(R, v(110.0, 20.0));
    h.pointer_up(R, v(110.0, 20.0));
    h.pointer_up(L, v(20.0, 20.0));
    assert_eq!((clicks_of(&lg, "a"), clicks_of(&lg, "b")), (1, 1));
}

#[test]
fn scroll_bubbles_to_the_innermost_scrollable() {
    let lg = log();
    let outer = Probe::new("outer", 200.0, 100.0)
        .children(&[r(10.0, 10.0, 100.0, 80.0)])
        .logged(&lg);
    let mut h = Harness::new(Size::new(200.0, 100.0), outer);
    let outer = h.root().unwrap();
    let mut inner = Probe::new("inner", 100.0, 80.0)
        .children(&[r(10.0, 10.0, 30.0, 20.0)])
        .logged(&lg);
    inner.pointer = true;
    inner.handle_scroll = true;
    let inner = h.ui_mut().add_child(outer, inner).unwrap();
    let button = h
        .ui_mut()
        .add_child(inner, Probe::button("button", 30.0, 20.0).logged(&lg))
        .unwrap();
    h.ui_mut()
        .widget_mut(outer)
        .unwrap()
        .downcast_mut::<Probe>()
        .unwrap()
        .handle_scroll = true;
    h.update();
    let scrolls = |name: &str| {
        events_of(&lg, name)
            .iter()
            .filter(
                |e| matches!(e, Ev::Pointer(p) if matches!(p.kind, PointerEventKind::Scroll(_))),
            )
            .count()
    };
    // Over the button: the button does not scroll, the inner scrollable does.
    assert!(h.scroll_at(h.center_of(button).unwrap(), v(0.0, 10.0)));
    assert_eq!(
        (scrolls("button"), scrolls("inner"), scrolls("outer")),
        (1, 1, 0)
    );
    // When the inner one cannot scroll (does not handle), it bubbles further.
    h.ui_mut()
        .widget_mut(inner)
        .unwrap()
        .downcast_mut::<Probe>()
        .unwrap()
        .handle_scroll = false;
    assert!(h.scroll_at(h.center_of(button).unwrap(), v(0.0, 10.0)));
    assert_eq!(
        (scrolls("button"), scrolls("inner"), scrolls("outer")),
        (2, 2, 1)
    );
}

#[test]
fn search_radius_targets_the_nearest_widget() {
    let lg = log();
    let (mut h, a, b) = two_buttons(&lg);
    let near_a = v(55.0, 20.0); // 5 texels right of a
    assert_eq!(h.ui().hit_test_with_radius(near_a, 8.0), Some(a));
    h.click_at(near_a);
    assert_eq!(clicks_of(&lg, "a"), 0);
    h.ui_mut().set_pointer_options(
        M,
        PointerOptions {
            drag_threshold: 4.0,
            search_radius: 8.0,
        },
    );
    h.click_at(near_a);
    assert_eq!(clicks_of(&lg, "a"), 1);
    assert_eq!(h.ui().hit_test_with_radius(v(92.0, 20.0), 10.0), Some(b));
    assert_eq!(h.ui().hit_test_with_radius(v(75.0, 20.0), 10.0), None);
}

#[test]
fn removing_widgets_in_use_from_outside_leaves_no_dangling_state() {
    let lg = log();
    let (mut h, a, b) = two_buttons(&lg);
    h.pointer_move(M, v(20.0, 20.0)); // hover a
    h.pointer_down(L, v(110.0, 20.0)); // press + capture + focus b
    assert_eq!(h.focused(), Some(b));
    h.ui_mut().remove(a).unwrap();
    h.ui_mut().remove(b).unwrap();
    assert_eq!(h.ui().hovered(M), None);
    assert_eq!(h.ui().captured(L), None);
    assert_eq!(h.ui().pressed(L), None);
    assert_eq!(h.focused(), None);
    // Input keeps working.
    h.pointer_move(L, v(115.0, 25.0));
    h.pointer_up(L, v(115.0, 25.0));
    h.click_at(v(20.0, 20.0));
    h.tab();
    assert_eq!(clicks_of(&lg, "a") + clicks_of(&lg, "b"), 0);
}

#[test]
fn a_widget_can_remove_itself_from_its_own_handlers() {
    for when in ["down", "move", "up", "click", "hover"] {
        let lg = log();
        let (mut h, a, b) = two_buttons(&lg);
        let root = h.root().unwrap();
        let when_c = when;
        let hooked = Probe::button("self", 40.0, 20.0)
            .logged(&lg)
            .hook(move |cx, ev| {
                let fire = match ev {
                    Ev::Pointer(p) => matches!(
                        (when_c, p.kind),
                        ("down", PointerEventKind::Down(_))
                            | ("move", PointerEventKind::Move)
                            | ("up", PointerEventKind::Up(_))
                            | ("click", PointerEventKind::Click(_))
                    ),
                    Ev::Status(StatusChange::Hovered { hovered: true, .. }) => when_c == "hover",
                    _ => false,
                };
                if fire {
                    let id = cx.id();
                    cx.remove(id).unwrap();
                }
            });
        let me = h.ui_mut().add_child(root, hooked).unwrap();
        h.ui_mut()
            .widget_mut(root)
            .unwrap()
            .downcast_mut::<Probe>()
            .unwrap()
            .child_rects
            .push(r(10.0, 60.0, 40.0, 20.0));
        h.update();
        assert!(h.ui().contains(me), "{when}");
        h.pointer_move(M, v(20.0, 70.0));
        h.pointer_down(M, v(20.0, 70.0));
        h.pointer_move(M, v(21.0, 71.0));
        h.pointer_up(M, v(21.0, 71.0));
        h.pointer_move(M, v(20.0, 70.0));
        assert!(!h.ui().contains(me), "{when}: removed itself");
        assert_eq!(h.ui().hovered(M), None, "{when}");
        assert_eq!(h.ui().captured(M), None, "{when}");
        assert_eq!(h.ui().pressed(M), None, "{when}");
        assert_eq!(h.focused(), None, "{when}");
        // The rest of the UI still works.
        h.click_widget(b).unwrap();
        h.click_widget(a).unwrap();
        assert_eq!((clicks_of(&lg, "a"), clicks_of(&lg, "b")), (1, 1), "{when}");
    }
}

#[test]
fn a_handler_can_remove_its_parent_while_the_event_bubbles() {
    let lg = log();
    let (mut h, a, _) = two_buttons(&lg);
    // a's child removes a (its parent) on Down; bubbling must stop cleanly.
    h.ui_mut()
        .widget_mut(a)
        .unwrap()
        .downcast_mut::<Probe>()
        .unwrap()
        .child_rects = vec![r(0.0, 0.0, 40.0, 20.0)];
    let parent_id = a;
    let mut remover = Probe::new("remover", 40.0, 20.0).hook(move |cx, ev| {
        if matches!(ev, Ev::Pointer(p) if matches!(p.kind, PointerEventKind::Down(_))) {
            cx.remove(parent_id).unwrap();
        }
    });
    remover.pointer = true;
    let rm = h.ui_mut().add_child(a, remover).unwrap();
    h.update();
    assert_eq!(h.ui().hit_test(v(20.0, 20.0)), Some(rm));
    h.mouse_down(v(20.0, 20.0));
    assert!(!h.ui().contains(a) && !h.ui().contains(rm));
    assert_eq!(h.ui().captured(M), None);
    h.mouse_up(v(20.0, 20.0));
    assert_eq!(clicks_of(&lg, "a"), 0);
}

#[test]
fn non_finite_positions_are_ignored() {
    let lg = log();
    let (mut h, a, _) = two_buttons(&lg);
    h.mouse_down(v(20.0, 20.0));
    for p in [
        v(f32::NAN, 0.0),
        v(0.0, f32::INFINITY),
        v(f32::NEG_INFINITY, f32::NAN),
    ] {
        assert!(!h.ui_mut().pointer_event(M, PointerInput::Move, p));
        assert!(
            !h.ui_mut()
                .pointer_event(M, PointerInput::Up(PointerButton::Primary), p)
        );
        assert!(
            !h.ui_mut()
                .pointer_event(M, PointerInput::Scroll(p), v(20.0, 20.0))
        );
    }
    // The press survived the garbage and still clicks.
    assert_eq!(h.ui().captured(M), Some(a));
    h.mouse_up(v(20.0, 20.0));
    assert_eq!(clicks_of(&lg, "a"), 1);
    h.ui_mut().set_pointer_options(
        M,
        PointerOptions {
            drag_threshold: f32::NAN,
            search_radius: -3.0,
        },
    );
    assert_eq!(
        h.ui().pointer_options(M),
        PointerOptions {
            drag_threshold: 0.0,
            search_radius: 0.0
        }
    );
}

#[test]
fn disabled_and_hidden_widgets_get_no_pointer_input() {
    let lg = log();
    let (mut h, a, b) = two_buttons(&lg);
    h.ui_mut().widget_mut(a).unwrap().set_enabled(false);
    h.ui_mut().widget_mut(b).unwrap().set_visible(false);
    h.click_widget(a).unwrap();
    h.click_at(v(110.0, 20.0));
    assert_eq!(clicks_of(&lg, "a") + clicks_of(&lg, "b"), 0);
    // Disabling the hovered, pressed widget mid-press drops its state.
    h.ui_mut().widget_mut(a).unwrap().set_enabled(true);
    h.mouse_down(v(20.0, 20.0));
    assert_eq!(h.ui().captured(M), Some(a));
    h.ui_mut().widget_mut(a).unwrap().set_enabled(false);
    h.update();
    assert_eq!(h.ui().captured(M), None);
    assert_eq!(h.ui().hovered(M), None);
    assert_eq!(h.focused(), None);
    h.mouse_up(v(20.0, 20.0));
    assert_eq!(clicks_of(&lg, "a"), 0);
}

/// A capture taken away because its holder was hidden or disabled is
/// announced with `Cancel`, to the hidden or disabled widget itself (it
/// gets no other pointer input), and bubbles like a host's cancel.
#[test]
fn hiding_or_disabling_the_captured_widget_sends_it_cancel() {
    let cancels = |lg: &common::Log, name: &str| {
        events_of(lg, name)
            .iter()
            .filter(|e| matches!(e, Ev::Pointer(p) if p.kind == PointerEventKind::Cancel))
            .count()
    };
    for hide in [true, false] {
        let lg = log();
        let (mut h, a, _) = two_buttons(&lg);
        h.pointer_down(L, v(20.0, 20.0));
        assert_eq!(h.ui().captured(L), Some(a));
        if hide {
            h.ui_mut().widget_mut(a).unwrap().set_visible(false);
        } else {
            h.ui_mut().widget_mut(a).unwrap().set_enabled(false);
        }
        h.update();
        assert_eq!(h.ui().captured(L), None);
        assert_eq!(h.ui().pressed(L), None);
        assert_eq!(cancels(&lg, "a"), 1, "hide: {hide}");
        assert_eq!(cancels(&lg, "root"), 1, "bubbled to the root");
        // Usable again: nothing of the old press is left to end.
        if hide {
            h.ui_mut().widget_mut(a).unwrap().set_visible(true);
        } else {
            h.ui_mut().widget_mut(a).unwrap().set_enabled(true);
        }
        h.update();
        h.pointer_up(L, v(20.0, 20.0));
        h.update();
        assert_eq!(cancels(&lg, "a"), 1);
        assert_eq!(clicks_of(&lg, "a"), 0);
    }
}

/// An ancestor that takes the capture during a `Move` (a scroll container
/// once a drag passes its threshold) takes the press with it: the child
/// that held the capture hears `Cancel` (the ancestor does not: the Cancel
/// stops below it), loses its hover, and the release clicks nothing, not
/// even when it comes back to where it started.
#[test]
fn an_ancestor_taking_the_capture_mid_press_cancels_the_child() {
    let lg = log();
    let mut root = Probe::new("root", 200.0, 100.0)
        .children(&[r(10.0, 10.0, 40.0, 20.0)])
        .logged(&lg)
        .hook(|cx, ev| {
            let far = |p: &diegetic::PointerEvent| {
                cx.press_origin()
                    .is_some_and(|o| o.distance(p.position) > 10.0)
            };
            if let Ev::Pointer(p) = ev
                && p.kind == PointerEventKind::Move
                && !cx.has_capture()
                && far(p)
            {
                cx.capture_pointer();
                cx.set_handled();
            }
        });
    // Make the root a pointer target so it can be the capture's holder.
    root.pointer = true;
    let mut h = Harness::new(Size::new(200.0, 100.0), root);
    let root = h.root().unwrap();
    let a = h
        .ui_mut()
        .add_child(root, Probe::button("a", 40.0, 20.0).logged(&lg))
        .unwrap();
    h.update();
    // The drag threshold is larger than the ancestor's: without the takeover
    // the core would still click on a release near the start.
    h.ui_mut().set_pointer_options(
        L,
        PointerOptions {
            drag_threshold: 30.0,
            ..PointerOptions::default()
        },
    );
    h.pointer_down(L, v(20.0, 20.0));
    h.pointer_move(L, v(25.0, 20.0));
    assert_eq!(
        h.ui().captured(L),
        Some(a),
        "below the ancestor's threshold"
    );
    h.pointer_move(L, v(35.0, 20.0));
    assert_eq!(h.ui().captured(L), Some(root));
    assert_eq!(h.ui().pressed(L), Some(root));
    assert_eq!(h.ui().hovered(L), None, "only the holder may be hovered");
    let is_cancel = |e: &Ev| matches!(e, Ev::Pointer(p) if p.kind == PointerEventKind::Cancel);
    assert_eq!(
        events_of(&lg, "a").iter().filter(|e| is_cancel(e)).count(),
        1
    );
    assert!(!events_of(&lg, "root").iter().any(is_cancel));
    // Later moves go to the new holder only.
    let pointer_events = |lg: &common::Log| {
        events_of(lg, "a")
            .iter()
            .filter(|e| matches!(e, Ev::Pointer(_)))
            .count()
    };
    let seen = pointer_events(&lg);
    h.pointer_move(L, v(22.0, 20.0));
    h.pointer_up(L, v(20.0, 20.0));
    assert_eq!(pointer_events(&lg), seen, "the child heard no more");
    assert_eq!(clicks_of(&lg, "a") + clicks_of(&lg, "root"), 0);
    assert!(h.pop_action().is_none());
}

/// A third-party widget that implements `layout` and `on_pointer` and
/// declares nothing else.
struct Tally {
    clicks: u32,
}

impl diegetic::Widget for Tally {
    fn layout(&mut self, _cx: &mut diegetic::LayoutCtx<'_>, bc: diegetic::BoxConstraints) -> Size {
        bc.constrain(Size::new(40.0, 20.0))
    }

    fn on_pointer(&mut self, cx: &mut diegetic::EventCtx<'_>, event: &diegetic::PointerEvent) {
        if let PointerEventKind::Click(PointerButton::Primary) = event.kind {
            self.clicks += 1;
            cx.emit(Action::Clicked);
            cx.set_handled();
        }
    }
}

#[test]
fn a_widget_that_only_implements_on_pointer_receives_pointer_events() {
    let root = Probe::new("root", 200.0, 100.0).children(&[r(50.0, 40.0, 40.0, 20.0)]);
    let mut h = Harness::new(Size::new(200.0, 100.0), root);
    let root = h.root().unwrap();
    let tally = h.ui_mut().add_child(root, Tally { clicks: 0 }).unwrap();
    h.update();
    assert_eq!(h.ui().hit_test(v(60.0, 50.0)), Some(tally));
    h.mouse_move(v(60.0, 50.0));
    assert_eq!(h.ui().hovered(M), Some(tally));
    h.click_widget(tally).unwrap();
    h.click_widget(tally).unwrap();
    assert_eq!(h.ui().widget::<Tally>(tally).unwrap().clicks, 2);
    let actions = h.take_actions();
    assert_eq!(actions.len(), 2);
    assert!(
        actions
            .iter()
            .all(|a| a.widget == tally && a.action == Action::Clicked)
    );
    // Outside it, the pointer-transparent root is not a target.
    assert_eq!(h.ui().hit_test(v(10.0, 10.0)), None);
}

/// Sends messages on click; records every message it receives.
struct Talker {
    peer: Option<WidgetId>,
    stale: Option<WidgetId>,
    got: Vec<String>,
}

#[derive(Debug)]
struct Ping(u32);

impl diegetic::Widget for Talker {
    fn layout(&mut self, _cx: &mut diegetic::LayoutCtx<'_>, bc: diegetic::BoxConstraints) -> Size {
        bc.constrain(Size::new(40.0, 20.0))
    }

    fn on_pointer(&mut self, cx: &mut diegetic::EventCtx<'_>, event: &diegetic::PointerEvent) {
        if let (PointerEventKind::Click(_), Some(peer)) = (event.kind, self.peer) {
            cx.send_message(peer, Ping(1));
            cx.send_message(peer, "not a Ping");
            if let Some(stale) = self.stale {
                cx.send_message(stale, Ping(99));
            }
            cx.send_message(peer, Ping(2));
            cx.set_handled();
        }
    }

    fn on_message(&mut self, cx: &mut diegetic::EventCtx<'_>, message: &dyn std::any::Any) {
        let Some(Ping(n)) = message.downcast_ref::<Ping>() else {
            return;
        };
        self.got.push(format!("ping {n}"));
        // Answer the first ping; the answer arrives within the same input call.
        if *n == 1
            && let Some(from) = self.peer
        {
            cx.send_message(from, Ping(10));
        }
    }
}

#[test]
fn messages_arrive_in_order_before_the_input_call_returns_and_never_at_removed_widgets() {
    let root = Probe::new("root", 200.0, 100.0)
        .children(&[r(10.0, 10.0, 40.0, 20.0), r(100.0, 10.0, 40.0, 20.0)]);
    let mut h = Harness::new(Size::new(200.0, 100.0), root);
    let root = h.root().unwrap();
    let talker = |peer| Talker {
        peer,
        stale: None,
        got: Vec::new(),
    };
    let a = h.ui_mut().add_child(root, talker(None)).unwrap();
    let b = h.ui_mut().add_child(root, talker(Some(a))).unwrap();
    let gone = h.ui_mut().add_child(root, talker(None)).unwrap();
    h.ui_mut().remove(gone).unwrap();
    {
        let mut w = h.ui_mut().widget_mut(a).unwrap();
        let t = w.downcast_mut::<Talker>().unwrap();
        t.peer = Some(b);
        t.stale = Some(gone);
    }
    h.update();
    let at = h.center_of(a).unwrap();
    // Straight through the Ui (no harness update afterwards).
    let ui = h.ui_mut();
    ui.pointer_event(M, PointerInput::Down(PointerButton::Primary), at);
    ui.pointer_event(M, PointerInput::Up(PointerButton::Primary), at);
    let got = |id| ui_got(h.ui(), id);
    assert_eq!(
        got(b),
        vec!["ping 1", "ping 2"],
        "in order, unknown types ignored"
    );
    assert_eq!(got(a), vec!["ping 10"], "the reply arrived too");
    assert!(!h.ui().contains(gone));
}

fn ui_got(ui: &diegetic::Ui, id: WidgetId) -> Vec<String> {
    ui.widget::<Talker>(id).unwrap().got.clone()
}
