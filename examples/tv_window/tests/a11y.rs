//! The windowed host's accessibility tree, as a screen reader's
//! `accesskit_consumer` tree sees it while the tour's input is replayed
//! (headless: the same `TvApp` the window feeds, the updates it hands the
//! adapter): the menu's buttons are there, named, with window-pixel bounds
//! inside the window around where the camera shows them.

use accesskit::Role;
use accesskit_consumer::{NodeRef, Tree, TreeChangeHandler};
use diegetic_tv_window::app::TvApp;
use diegetic_tv_window::script::{Command, run_headless, tour};

struct Quiet;

impl TreeChangeHandler for Quiet {
    fn node_added(&mut self, _: &NodeRef) {}
    fn node_updated(&mut self, _: &NodeRef, _: &NodeRef) {}
    fn focus_moved(&mut self, _: Option<&NodeRef>, _: Option<&NodeRef>) {}
    fn node_removed(&mut self, _: &NodeRef) {}
}

/// (label, window bounds) of every button in the tree.
fn buttons(tree: &Tree) -> Vec<(String, accesskit::Rect)> {
    let mut out = Vec::new();
    let mut stack = vec![tree.state().root()];
    while let Some(n) = stack.pop() {
        if n.role() == Role::Button {
            out.push((
                n.label().unwrap_or_default(),
                n.bounding_box().expect("a button without bounds"),
            ));
        }
        stack.extend(n.children());
    }
    out
}

fn bounds_of<'a>(list: &'a [(String, accesskit::Rect)], name: &str) -> &'a accesskit::Rect {
    &list
        .iter()
        .find(|(l, _)| l == name)
        .unwrap_or_else(|| panic!("no button {name:?} in {list:?}"))
        .1
}

#[test]
fn the_tour_through_a_screen_reader_finds_the_buttons_where_the_window_shows_them() {
    let (w, h) = (800, 600);
    let commands = tour(w, h, None).expect("tour");
    let mut app = TvApp::new(w, h).expect("app");
    let first = app.accessibility_update(true).expect("the first update");
    let mut tree = Tree::new(first, true);
    let mut clicked_continue = None;
    for c in &commands {
        run_headless(&mut app, c);
        if let Some(u) = app.accessibility_update(false) {
            tree.update_and_process_changes(u, &mut Quiet);
        }
        if let (Command::Click(p), None) = (c, clicked_continue) {
            clicked_continue = Some(*p);
        }
    }
    let list = buttons(&tree);
    for name in ["NEW GAME", "CONTINUE", "QUIT"] {
        let b = bounds_of(&list, name);
        assert!(
            b.x0 >= 0.0 && b.y0 >= 0.0 && b.x1 <= f64::from(w) && b.y1 <= f64::from(h),
            "{name} bounds {b:?} outside the {w}×{h} window"
        );
        assert!(
            b.x1 - b.x0 > 50.0 && b.y1 - b.y0 > 10.0,
            "{name} bounds {b:?} too small"
        );
    }
    // The tour's first click was on CONTINUE, in window pixels: the screen
    // reader's box for CONTINUE holds it, and no other button's does.
    let p = clicked_continue.expect("the tour clicks");
    let holds =
        |b: &accesskit::Rect| b.contains(accesskit::Point::new(f64::from(p.x), f64::from(p.y)));
    assert!(
        holds(bounds_of(&list, "CONTINUE")),
        "{p} not in CONTINUE {list:?}"
    );
    assert!(!holds(bounds_of(&list, "NEW GAME")) && !holds(bounds_of(&list, "QUIT")));

    // Dollying the camera closer moves every box: the next update is whole
    // and the boxes grow.
    let before = *bounds_of(&list, "CONTINUE");
    app.wheel(3.0);
    run_headless(&mut app, &Command::Wait(1));
    let u = app
        .accessibility_update(false)
        .expect("a camera move updates the bounds");
    assert!(u.tree.is_some(), "a camera move sends the whole tree");
    tree.update_and_process_changes(u, &mut Quiet);
    let after = *bounds_of(&buttons(&tree), "CONTINUE");
    assert!(
        after.width() > before.width() * 1.2,
        "CONTINUE {before:?} → {after:?} after dollying closer"
    );
}

#[test]
fn a_screen_reader_click_reaches_the_button() {
    let mut app = TvApp::new(640, 480).expect("app");
    let _ = app.accessibility_update(true);
    let id = app.menu().quit;
    let handled = app.accessibility_action(accesskit::ActionRequest {
        action: accesskit::Action::Click,
        target_tree: accesskit::TreeId::ROOT,
        target_node: diegetic::a11y::node_id(id),
        data: None,
    });
    assert!(handled);
    let frame = app.frame(1.0 / 60.0);
    assert_eq!(frame.actions, ["Clicked QUIT"]);
}
