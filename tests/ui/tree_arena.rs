//! The generational arena: stale ids, subtree removal, reparenting,
//! reordering, flag merging.

#![allow(clippy::unwrap_used, reason = "tests fail loudly on purpose")]

use crate::common;

use common::{Probe, r};
use diegetic::{Size, TreeError, Ui};

fn ui_with_root() -> (Ui, diegetic::WidgetId) {
    let mut ui = Ui::new(Size::new(100.0, 100.0));
    let root = ui.set_root(Probe::new("root", 100.0, 100.0));
    (ui, root)
}

#[test]
fn stale_id_is_rejected_after_slot_reuse() {
    let (mut ui, root) = ui_with_root();
    let a = ui.add_child(root, Probe::new("a", 1.0, 1.0)).unwrap();
    ui.remove(a).unwrap();
    let b = ui.add_child(root, Probe::new("b", 1.0, 1.0)).unwrap();
    // Same slot, new generation: the old id must not alias the new widget.
    assert_eq!(a.index(), b.index());
    assert_ne!(a, b);
    assert!(!ui.contains(a));
    assert!(ui.contains(b));
    assert_eq!(ui.remove(a), Err(TreeError::StaleId(a)));
    assert!(ui.widget_mut(a).is_err());
    assert!(ui.add_child(a, Probe::new("c", 1.0, 1.0)).is_err());
    assert_eq!(ui.rect(a), None);
    assert!(ui.widget::<Probe>(a).is_none());
    assert_eq!(ui.widget::<Probe>(b).map(|p| p.name), Some("b"));
    assert_eq!(ui.set_focus(Some(a)), Err(TreeError::StaleId(a)));
}

#[test]
fn removing_a_subtree_removes_every_descendant() {
    let (mut ui, root) = ui_with_root();
    let a = ui.add_child(root, Probe::new("a", 1.0, 1.0)).unwrap();
    let b = ui.add_child(a, Probe::new("b", 1.0, 1.0)).unwrap();
    let c = ui.add_child(b, Probe::new("c", 1.0, 1.0)).unwrap();
    let keep = ui.add_child(root, Probe::new("keep", 1.0, 1.0)).unwrap();
    assert_eq!(ui.len(), 5);
    ui.remove(a).unwrap();
    assert_eq!(ui.len(), 2);
    for id in [a, b, c] {
        assert!(!ui.contains(id));
    }
    assert_eq!(ui.children(root), &[keep]);
}

#[test]
fn reparent_and_reorder() {
    let (mut ui, root) = ui_with_root();
    let a = ui.add_child(root, Probe::new("a", 1.0, 1.0)).unwrap();
    let b = ui.add_child(root, Probe::new("b", 1.0, 1.0)).unwrap();
    let c = ui.add_child(a, Probe::new("c", 1.0, 1.0)).unwrap();
    ui.reparent(c, b, None).unwrap();
    assert_eq!(ui.parent(c), Some(b));
    assert!(ui.children(a).is_empty());
    assert_eq!(ui.children(b), &[c]);
    // No cycles, no moving roots.
    assert_eq!(ui.reparent(b, c, None), Err(TreeError::WouldCycle(b)));
    assert_eq!(ui.reparent(root, a, None), Err(TreeError::IsRoot(root)));
    assert!(matches!(
        ui.reparent(a, b, Some(5)),
        Err(TreeError::IndexOutOfRange { .. })
    ));
    ui.move_child(root, 1, 0).unwrap();
    assert_eq!(ui.children(root), &[b, a]);
    assert!(ui.move_child(root, 2, 0).is_err());
    let first = ui
        .insert_child(root, 0, Probe::new("first", 1.0, 1.0))
        .unwrap();
    assert_eq!(ui.children(root), &[first, b, a]);
    assert!(ui.insert_child(root, 9, Probe::new("x", 1.0, 1.0)).is_err());
    assert_eq!(ui.len(), 5);
}

#[test]
fn requests_merge_up_to_ancestors_and_passes_clear_them() {
    let (mut ui, root) = ui_with_root();
    let a = ui
        .add_child(
            root,
            Probe::new("a", 1.0, 1.0).children(&[r(0.0, 0.0, 1.0, 1.0)]),
        )
        .unwrap();
    let b = ui.add_child(a, Probe::new("b", 1.0, 1.0)).unwrap();
    let sibling = ui.add_child(root, Probe::new("s", 1.0, 1.0)).unwrap();
    ui.update();
    for id in [root, a, b, sibling] {
        assert!(!ui.flags(id).unwrap().needs_layout());
    }
    ui.widget_mut(b).unwrap().request_layout();
    let fb = ui.flags(b).unwrap();
    assert!(fb.request_layout() && fb.needs_layout());
    let fa = ui.flags(a).unwrap();
    assert!(!fa.request_layout() && fa.needs_layout());
    assert!(ui.flags(root).unwrap().needs_layout());
    assert!(!ui.flags(sibling).unwrap().needs_layout());
    ui.widget_mut(b).unwrap().request_paint();
    assert!(ui.flags(root).unwrap().needs_paint());
    ui.widget_mut(b).unwrap().request_accessibility();
    assert!(ui.flags(a).unwrap().needs_accessibility());
    ui.update();
    assert!(!ui.flags(root).unwrap().needs_layout());
    assert!(!ui.flags(b).unwrap().request_layout());
}

#[test]
fn downcast_through_the_handle_requests_layout() {
    let (mut ui, root) = ui_with_root();
    let a = ui.add_child(root, Probe::new("a", 1.0, 1.0)).unwrap();
    ui.update();
    {
        let mut h = ui.widget_mut(a).unwrap();
        assert!(h.downcast_mut::<diegetic_widgets::Column>().is_none());
        h.downcast_mut::<Probe>().unwrap().size = Size::new(5.0, 5.0);
    }
    assert!(ui.flags(a).unwrap().request_layout());
}

#[test]
fn replacing_the_root_removes_the_old_tree() {
    let (mut ui, root) = ui_with_root();
    let a = ui.add_child(root, Probe::new("a", 1.0, 1.0)).unwrap();
    let new_root = ui.set_root(Probe::new("root2", 10.0, 10.0));
    assert!(!ui.contains(root) && !ui.contains(a));
    assert_eq!(ui.root(), Some(new_root));
    assert_eq!(ui.len(), 1);
    ui.remove(new_root).unwrap();
    assert_eq!(ui.root(), None);
    ui.update();
    assert!(ui.paint_order().is_empty());
}
