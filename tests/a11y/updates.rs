//! The accessibility tree of the core `Ui`, consumed the way a screen reader
//! consumes it (`accesskit_consumer`), with test-local widgets.

use crate::alloc_counter;
use alloc_counter::allocations;

use crate::a11y_support;

use a11y_support::local::{Btn, Column, Combo, Num, Scroller, Text};
use a11y_support::{Screen, check_tree};
use accesskit::{
    Action as AkAction, ActionData, ActionRequest, Node, NodeId, Role, TreeId, TreeUpdate,
};
use accesskit_consumer::Tree;
use diegetic::a11y::{ROOT_NODE_ID, graft_node, node_id, subtree_id};
use diegetic::glam::{Affine2, Vec2};
use diegetic::testing::Harness;
use diegetic::{Action, Size, Ui, WidgetId};

struct Scene {
    ui: Ui,
    col: WidgetId,
    label: WidgetId,
    ok: WidgetId,
    combo: WidgetId,
    num: WidgetId,
}

fn scene() -> Scene {
    let mut ui = Ui::new(Size::new(200.0, 200.0));
    let col = ui.set_root(Column { child_h: 20.0 });
    let label = ui.add_child(col, Text("Hello".into())).expect("live");
    let ok = ui.add_child(col, Btn("OK")).expect("live");
    let combo = ui
        .add_child(
            col,
            Combo {
                items: vec!["Red", "Green", "Blue"],
                open: None,
            },
        )
        .expect("live");
    let num = ui.add_child(col, Num(5.0)).expect("live");
    Scene {
        ui,
        col,
        label,
        ok,
        combo,
        num,
    }
}

fn request(ui: &Ui, action: AkAction, target: WidgetId, data: Option<ActionData>) -> ActionRequest {
    ActionRequest {
        action,
        target_tree: ui.accessibility_tree_id(),
        target_node: node_id(target),
        data,
    }
}

fn set_text(ui: &mut Ui, id: WidgetId, text: &str) {
    let mut w = ui.widget_mut(id).expect("live");
    w.downcast_mut::<Text>().expect("a Text").0 = text.into();
}

#[test]
fn first_update_is_complete_and_idle_sends_nothing() {
    let mut s = scene();
    let screen = Screen::new(&mut s.ui);
    let state = screen.tree.state();
    assert_eq!(state.root().role(), Role::Pane);
    assert_eq!(state.toolkit_name(), "diegetic");
    let ok = screen.node(s.ok).expect("button node");
    assert_eq!(
        (ok.role(), ok.label().as_deref()),
        (Role::Button, Some("OK"))
    );
    assert_eq!(
        screen.node(s.label).and_then(|n| n.value()).as_deref(),
        Some("Hello")
    );
    assert!(s.ui.accessibility_update().is_none());
    assert!(s.ui.accessibility_update().is_none());
}

#[test]
fn idle_update_allocates_nothing() {
    let mut s = scene();
    let mut screen = Screen::new(&mut s.ui);
    s.ui.set_focus(Some(s.ok)).expect("focusable");
    screen.sync(&mut s.ui);
    let before = allocations();
    for _ in 0..100 {
        assert!(s.ui.accessibility_update().is_none());
    }
    assert_eq!(allocations() - before, 0);
}

#[test]
fn one_label_change_sends_at_most_three_nodes() {
    let mut s = scene();
    let mut screen = Screen::new(&mut s.ui);
    set_text(&mut s.ui, s.label, "World"); // same width: nothing else moves
    let n = screen.sync(&mut s.ui).expect("an update");
    assert!(n <= 3, "{n} nodes");
    assert_eq!(
        screen.node(s.label).and_then(|n| n.value()).as_deref(),
        Some("World")
    );
    // A longer text changes the label's bounds (its own node) but nothing else.
    set_text(&mut s.ui, s.label, "A much longer text");
    let n = screen.sync(&mut s.ui).expect("an update");
    assert!(n <= 3, "{n} nodes");
    assert!(s.ui.accessibility_update().is_none());
}

#[test]
fn click_action_emits_the_same_action_as_a_pointer_click() {
    let mut s = scene();
    let mut screen = Screen::new(&mut s.ui);
    let mut h = Harness::from_ui(s.ui);
    h.click_widget(s.ok).expect("live");
    let by_pointer = h.take_actions();
    let mut ui = h.into_ui();
    let r = request(&ui, AkAction::Click, s.ok, None);
    assert!(ui.accessibility_action(r));
    let by_at: Vec<_> = ui.drain_actions().collect();
    assert_eq!(by_pointer, by_at);
    assert_eq!(by_at.len(), 1);
    assert_eq!(by_at[0].action, Action::Clicked);
    screen.sync(&mut ui);
}

#[test]
fn focus_action_moves_focus_and_the_update_reports_it() {
    let mut s = scene();
    let mut screen = Screen::new(&mut s.ui);
    assert_eq!(screen.focus(), ROOT_NODE_ID);
    let r = request(&s.ui, AkAction::Focus, s.ok, None);
    assert!(s.ui.accessibility_action(r));
    assert_eq!(s.ui.focused(), Some(s.ok));
    screen.sync(&mut s.ui);
    assert_eq!(screen.focus(), node_id(s.ok));
    // A label does not take focus.
    let r = request(&s.ui, AkAction::Focus, s.label, None);
    assert!(!s.ui.accessibility_action(r));
    let r = request(&s.ui, AkAction::Blur, s.ok, None);
    assert!(s.ui.accessibility_action(r));
    screen.sync(&mut s.ui);
    assert_eq!(screen.focus(), ROOT_NODE_ID);
}

#[test]
fn expand_opens_the_list_as_children_of_the_owner() {
    let mut s = scene();
    let mut screen = Screen::new(&mut s.ui);
    let r = request(&s.ui, AkAction::Expand, s.combo, None);
    assert!(s.ui.accessibility_action(r));
    screen.sync(&mut s.ui);
    let list = s.ui.popups().next().expect("open").root;
    let combo = screen.node(s.combo).expect("combo");
    assert_eq!(combo.data().is_expanded(), Some(true));
    let kids: Vec<_> = combo.children().map(|c| c.locate().0).collect();
    assert_eq!(kids, vec![node_id(list)]);
    let labels: Vec<_> = screen
        .node(list)
        .expect("list")
        .children()
        .map(|c| c.label().unwrap_or_default())
        .collect();
    assert_eq!(labels, ["Red", "Green", "Blue"]);
    // Clicking an option through AT works like any button.
    let green = s.ui.children(list)[1];
    assert!(s.ui.accessibility_action(request(&s.ui, AkAction::Click, green, None)));
    assert_eq!(
        s.ui.pop_action().map(|a| (a.widget, a.action)),
        Some((green, Action::Clicked))
    );
    // Collapse closes it: the options leave the tree.
    assert!(s.ui.accessibility_action(request(&s.ui, AkAction::Collapse, s.combo, None)));
    screen.sync(&mut s.ui);
    assert!(screen.node(list).is_none());
    assert_eq!(
        screen.node(s.combo).and_then(|c| c.data().is_expanded()),
        Some(false)
    );
    assert_eq!(screen.node(s.combo).map(|c| c.children().count()), Some(0));
    // Expanding twice in a row: the second is not handled.
    assert!(s.ui.accessibility_action(request(&s.ui, AkAction::Expand, s.combo, None)));
    assert!(
        !s.ui
            .accessibility_action(request(&s.ui, AkAction::Expand, s.combo, None))
    );
    screen.sync(&mut s.ui);
    // Escape closes it the keyboard way; the tree follows.
    s.ui.close_topmost_popup();
    screen.sync(&mut s.ui);
    assert_eq!(screen.node(s.combo).map(|c| c.children().count()), Some(0));
}

#[test]
fn ownerless_popups_hang_off_the_root() {
    let mut s = scene();
    let mut screen = Screen::new(&mut s.ui);
    let tip =
        s.ui.open_popup(
            None,
            Text("tip".into()),
            diegetic::PopupOptions::anchored(diegetic::Rect::new(0.0, 0.0, 10.0, 10.0)),
        )
        .expect("opens");
    screen.sync(&mut s.ui);
    let kids: Vec<_> = screen
        .tree
        .state()
        .root()
        .children()
        .map(|c| c.locate().0)
        .collect();
    assert_eq!(kids, vec![node_id(s.col), node_id(tip)]);
    s.ui.close_popup(tip);
    screen.sync(&mut s.ui);
    assert_eq!(screen.tree.state().root().children().count(), 1);
}

#[test]
fn set_value_increment_decrement_emit_value_changed() {
    let mut s = scene();
    let mut screen = Screen::new(&mut s.ui);
    let set = request(
        &s.ui,
        AkAction::SetValue,
        s.num,
        Some(ActionData::NumericValue(7.5)),
    );
    assert!(s.ui.accessibility_action(set));
    let inc = request(&s.ui, AkAction::Increment, s.num, None);
    assert!(s.ui.accessibility_action(inc));
    let txt = request(
        &s.ui,
        AkAction::SetValue,
        s.num,
        Some(ActionData::Value("2".into())),
    );
    assert!(s.ui.accessibility_action(txt));
    let dec = request(&s.ui, AkAction::Decrement, s.num, None);
    assert!(s.ui.accessibility_action(dec));
    let got: Vec<_> = s.ui.drain_actions().map(|a| a.action).collect();
    assert_eq!(got, [7.5, 8.5, 2.0, 1.0].map(Action::ValueChanged).to_vec());
    screen.sync(&mut s.ui);
    assert_eq!(
        screen.node(s.num).and_then(|n| n.numeric_value()),
        Some(1.0)
    );
}

#[test]
fn bad_requests_are_harmless_no_ops() {
    let mut s = scene();
    let mut screen = Screen::new(&mut s.ui);
    // Another tree, the synthetic root, a stale id, missing data, unrouted action.
    let mut other = request(&s.ui, AkAction::Click, s.ok, None);
    other.target_tree = subtree_id(9);
    assert!(!s.ui.accessibility_action(other));
    let root = ActionRequest {
        action: AkAction::Click,
        target_tree: TreeId::ROOT,
        target_node: ROOT_NODE_ID,
        data: None,
    };
    assert!(!s.ui.accessibility_action(root));
    let gone = s.ui.add_child(s.col, Btn("gone")).expect("live");
    s.ui.remove(gone).expect("live");
    assert!(
        !s.ui
            .accessibility_action(request(&s.ui, AkAction::Click, gone, None))
    );
    assert!(
        !s.ui
            .accessibility_action(request(&s.ui, AkAction::SetValue, s.num, None))
    );
    assert!(
        !s.ui
            .accessibility_action(request(&s.ui, AkAction::ShowContextMenu, s.ok, None))
    );
    let junk = ActionRequest {
        action: AkAction::Click,
        target_tree: TreeId::ROOT,
        target_node: NodeId(0xdead_beef_dead_beef),
        data: None,
    };
    assert!(!s.ui.accessibility_action(junk));
    // Disabled (through an ancestor) and hidden widgets refuse actions.
    s.ui.widget_mut(s.col).expect("live").set_enabled(false);
    assert!(
        !s.ui
            .accessibility_action(request(&s.ui, AkAction::Click, s.ok, None))
    );
    s.ui.widget_mut(s.col).expect("live").set_enabled(true);
    s.ui.widget_mut(s.ok).expect("live").set_visible(false);
    assert!(
        !s.ui
            .accessibility_action(request(&s.ui, AkAction::Click, s.ok, None))
    );
    assert_eq!(s.ui.pop_action(), None);
    screen.sync(&mut s.ui);
}

#[test]
fn structure_edits_keep_the_consumer_in_step() {
    let mut s = scene();
    let mut screen = Screen::new(&mut s.ui);
    // Insert at the front: everything below moves, so their bounds are resent.
    let first = s.ui.insert_child(s.col, 0, Btn("first")).expect("live");
    screen.sync(&mut s.ui);
    assert_eq!(
        screen.node(first).and_then(|n| n.label()).as_deref(),
        Some("first")
    );
    // Remove a widget: the parent's children shrink, the node goes.
    s.ui.remove(s.ok).expect("live");
    screen.sync(&mut s.ui);
    assert!(screen.node(s.ok).is_none());
    // Reorder and reparent.
    s.ui.move_child(s.col, 0, 2).expect("in range");
    screen.sync(&mut s.ui);
    let inner =
        s.ui.add_child(s.col, Column { child_h: 10.0 })
            .expect("live");
    s.ui.reparent(s.label, inner, None).expect("ok");
    screen.sync(&mut s.ui);
    // Hide: the widget's own node says hidden, the consumer's filter drops it.
    s.ui.widget_mut(inner).expect("live").set_visible(false);
    screen.sync(&mut s.ui);
    assert!(screen.node(inner).expect("kept").is_hidden());
    // Disable a container: every descendant reads as disabled.
    s.ui.widget_mut(s.col).expect("live").set_enabled(false);
    screen.sync(&mut s.ui);
    assert!(screen.node(s.num).expect("num").is_disabled());
    s.ui.widget_mut(s.col).expect("live").set_enabled(true);
    screen.sync(&mut s.ui);
    assert!(!screen.node(s.num).expect("num").is_disabled());
    // Hide a container: its focusable descendants lose the Focus action
    // (`sync` checks every node against a fresh build), and get it back.
    let focusable = |screen: &Screen| {
        screen
            .node(s.num)
            .expect("num")
            .data()
            .supports_action(AkAction::Focus)
    };
    assert!(focusable(&screen));
    s.ui.widget_mut(s.col).expect("live").set_visible(false);
    screen.sync(&mut s.ui);
    assert!(!focusable(&screen));
    s.ui.widget_mut(s.col).expect("live").set_visible(true);
    screen.sync(&mut s.ui);
    assert!(focusable(&screen));
    // Replace the root: the whole old tree goes away.
    let fresh = s.ui.set_root(Btn("alone"));
    screen.sync(&mut s.ui);
    assert!(screen.node(s.col).is_none());
    assert_eq!(screen.tree.state().root().children().count(), 1);
    assert!(screen.node(fresh).is_some());
    // Remove the root entirely.
    s.ui.remove(fresh).expect("live");
    screen.sync(&mut s.ui);
    assert_eq!(screen.tree.state().root().children().count(), 0);
}

#[test]
fn removing_a_focused_widget_moves_focus_to_the_root() {
    let mut s = scene();
    let mut screen = Screen::new(&mut s.ui);
    s.ui.set_focus(Some(s.combo)).expect("focusable");
    assert!(s.ui.accessibility_action(request(&s.ui, AkAction::Expand, s.combo, None)));
    screen.sync(&mut s.ui);
    assert_eq!(screen.focus(), node_id(s.combo));
    // Removing the owner closes its popup too.
    s.ui.remove(s.combo).expect("live");
    screen.sync(&mut s.ui);
    assert_eq!(screen.focus(), ROOT_NODE_ID);
    assert_eq!(s.ui.popups().count(), 0);
}

#[test]
fn host_transform_only_resends_the_root() {
    let mut s = scene();
    let mut screen = Screen::new(&mut s.ui);
    let t = Affine2::from_scale_angle_translation(Vec2::splat(2.0), 0.0, Vec2::new(100.0, 50.0));
    s.ui.set_accessibility_transform(Some(t));
    assert_eq!(screen.sync(&mut s.ui), Some(1));
    let ok = screen
        .node(s.ok)
        .expect("ok")
        .bounding_box()
        .expect("bounds");
    let r = s.ui.rect(s.ok).expect("live");
    assert_eq!(
        (ok.x0, ok.y0, ok.x1, ok.y1),
        (
            f64::from(100.0 + 2.0 * r.min.x),
            f64::from(50.0 + 2.0 * r.min.y),
            f64::from(100.0 + 2.0 * r.max.x),
            f64::from(50.0 + 2.0 * r.max.y)
        )
    );
    // Same transform again, and a non-finite one: nothing to send.
    s.ui.set_accessibility_transform(Some(t));
    s.ui.set_accessibility_transform(Some(Affine2::from_translation(Vec2::NAN)));
    assert!(s.ui.accessibility_update().is_none());
    s.ui.set_accessibility_name(Some("Console"));
    assert_eq!(screen.sync(&mut s.ui), Some(1));
    assert_eq!(
        screen.tree.state().root().label().as_deref(),
        Some("Console")
    );
    s.ui.set_canvas_size(Size::new(300.0, 200.0));
    screen.sync(&mut s.ui);
}

#[test]
fn scroll_into_view_scrolls_the_container_and_resends_moved_bounds() {
    let mut ui = Ui::new(Size::new(100.0, 100.0));
    let outer = ui.set_root(Column { child_h: 40.0 });
    let sc = ui
        .add_child(outer, Scroller { height: 40.0 })
        .expect("live");
    let col = ui.add_child(sc, Column { child_h: 20.0 }).expect("live");
    let items: Vec<_> = (0..10)
        .map(|_| ui.add_child(col, Btn("x")).expect("live"))
        .collect();
    let mut screen = Screen::new(&mut ui);
    let r = request(&ui, AkAction::ScrollIntoView, items[7], None);
    assert!(ui.accessibility_action(r));
    ui.update();
    let rect = ui.rect(items[7]).expect("live");
    assert!(rect.min.y >= 0.0 && rect.max.y <= 40.0, "{rect:?}");
    screen.sync(&mut ui);
    // Already visible: nothing to do.
    assert!(!ui.accessibility_action(request(&ui, AkAction::ScrollIntoView, items[7], None)));
    assert!(ui.accessibility_update().is_none());
}

#[test]
fn full_update_and_snapshot_do_not_disturb_increments() {
    let mut s = scene();
    let mut screen = Screen::new(&mut s.ui);
    set_text(&mut s.ui, s.label, "Changed");
    let snap = s.ui.accessibility_snapshot();
    assert_eq!(snap.nodes.len(), s.ui.len() + 1);
    // The pending change is still sent.
    assert!(screen.sync(&mut s.ui).is_some());
    // A full update resends everything, then increments resume.
    let full = s.ui.accessibility_full_update();
    assert!(full.tree.is_some());
    assert_eq!(full.nodes.len(), s.ui.len() + 1);
    screen.apply(Some(full));
    screen.check(&mut s.ui);
    assert!(s.ui.accessibility_update().is_none());
}

#[test]
fn several_panels_graft_into_one_window_tree() {
    let (mut a, mut b) = (scene(), scene());
    let (ta, tb) = (subtree_id(1), subtree_id(2));
    a.ui.set_accessibility_tree_id(ta);
    b.ui.set_accessibility_tree_id(tb);
    assert_ne!(ta, tb);
    assert_ne!(ta, TreeId::ROOT);
    // The host's window tree: a root with one graft node per panel.
    let host_root = NodeId(1);
    let mut root = Node::new(Role::Window);
    root.set_children(vec![NodeId(2), NodeId(3)]);
    let host = TreeUpdate {
        nodes: vec![
            (host_root, root),
            (NodeId(2), graft_node(ta, Some("left panel"))),
            (NodeId(3), graft_node(tb, Some("right panel"))),
        ],
        tree: Some(accesskit::TreeInfo::new(host_root)),
        tree_id: TreeId::ROOT,
        focus: host_root,
    };
    let mut window = Tree::new(host, true);
    let mut ch = a11y_support::Changes::default();
    for ui in [&mut a.ui, &mut b.ui] {
        let u = ui.accessibility_update().expect("first");
        assert!(u.tree.is_some());
        window.update_and_process_changes(u, &mut ch);
    }
    check_tree(&window, ta, &mut a.ui);
    check_tree(&window, tb, &mut b.ui);
    // Same widget ids in both panels, told apart by their trees.
    assert_eq!(a.ok, b.ok);
    let graft_a = window
        .state()
        .node_by_tree_local_id(NodeId(2), TreeId::ROOT)
        .expect("graft");
    assert_eq!(
        graft_a.children().next().map(|c| c.locate()),
        Some((ROOT_NODE_ID, ta))
    );
    // Increments apply per panel.
    set_text(&mut b.ui, b.label, "Right");
    window.update_and_process_changes(b.ui.accessibility_update().expect("change"), &mut ch);
    assert!(a.ui.accessibility_update().is_none());
    let lb = window
        .state()
        .node_by_tree_local_id(node_id(b.label), tb)
        .expect("label");
    let la = window
        .state()
        .node_by_tree_local_id(node_id(a.label), ta)
        .expect("label");
    assert_eq!(
        (la.value().as_deref(), lb.value().as_deref()),
        (Some("Hello"), Some("Right"))
    );
    // Actions for panel b's tree do nothing in panel a.
    let r = request(&b.ui, AkAction::Click, b.ok, None);
    assert!(!a.ui.accessibility_action(r.clone()));
    assert!(b.ui.accessibility_action(r));
}
