//! Geometry is current when an input call returns: the list a click opens
//! has its rects at once, through `Panel` and `Ui` alike, with no extra
//! `update()`; and geometry getters of a widget nothing has placed yet say
//! `None` instead of reporting the canvas corner.

#![allow(clippy::unwrap_used, reason = "tests fail loudly on purpose")]

use diegetic::glam::{Mat4, Vec2, Vec3, Vec4};
use diegetic::panel::Panel;
use diegetic::{
    Key, KeyEvent, PointerButton, PointerId, PointerInput, QuadSurface, Ray, Rect, Size, Ui,
    WidgetId,
};
use diegetic_widgets::{Button, Column, Dropdown, Label};

const DOWN: PointerInput = PointerInput::Down(PointerButton::Primary);
const UP: PointerInput = PointerInput::Up(PointerButton::Primary);

fn panel_with_dropdown() -> (Panel, WidgetId) {
    let mut ui = Ui::new(Size::new(320.0, 320.0));
    let col = ui.set_root(Column::new());
    ui.add_child(col, Label::new("Resolution")).unwrap();
    let dd = ui
        .add_child(col, Dropdown::new(["640×480", "1280×720", "1920×1080"]))
        .unwrap();
    let quad = QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::Y, 1.0, 1.0).unwrap();
    let mut panel = Panel::new(ui, quad);
    panel.update();
    (panel, dd)
}

fn ray_at(panel: &Panel, widget: WidgetId) -> Ray {
    let eye = Vec3::new(0.1, -0.2, 1.5);
    let at = panel.widget_to_world(widget).unwrap().position;
    Ray::new(eye, at - eye)
}

fn items(panel: &Panel, dd: WidgetId) -> Vec<WidgetId> {
    panel.ui().widget::<Dropdown>(dd).unwrap().list_items()
}

fn assert_placed(panel: &Panel, items: &[WidgetId]) {
    assert_eq!(items.len(), 3, "every item is known");
    let popup = panel.ui().popups().last().unwrap().rect;
    for &item in items {
        let r = panel.ui().rect(item).expect("item placed");
        assert!(!r.is_empty(), "item rect {r:?} is not empty");
        assert!(
            popup.contains(r.center()),
            "item {r:?} lies inside the popup {popup:?}"
        );
        let world = panel.widget_to_world(item).expect("item on the surface");
        assert!(world.position.is_finite());
    }
}

#[test]
fn the_click_that_opens_a_dropdown_leaves_its_items_placed_through_the_panel() {
    let (mut panel, dd) = panel_with_dropdown();
    let ray = ray_at(&panel, dd);
    panel.pointer_ray(PointerId::MOUSE, &ray, DOWN);
    panel.pointer_ray(PointerId::MOUSE, &ray, UP);
    // No update() between the click and the queries.
    let items = items(&panel, dd);
    assert_placed(&panel, &items);
    // The second item is where the ray to it chooses it.
    let pick = ray_at(&panel, items[1]);
    panel.pointer_ray(PointerId::MOUSE, &pick, DOWN);
    panel.pointer_ray(PointerId::MOUSE, &pick, UP);
    let dropdown = panel.ui().widget::<Dropdown>(dd).unwrap();
    assert_eq!(dropdown.selected(), Some(1));
    assert!(!dropdown.is_open());
}

#[test]
fn a_key_that_opens_a_dropdown_leaves_its_items_placed_through_the_ui() {
    let (mut panel, dd) = panel_with_dropdown();
    let ui = panel.ui_mut();
    ui.set_focus(Some(dd)).unwrap();
    ui.key_event(KeyEvent::press(Key::ArrowDown));
    let items = items(&panel, dd);
    assert_placed(&panel, &items);
}

#[test]
fn a_widget_not_placed_yet_has_no_rect_and_no_world_point() {
    let (mut panel, _) = panel_with_dropdown();
    let root = panel.ui().root().unwrap();
    let late = panel.ui_mut().add_child(root, Button::new("Late")).unwrap();
    assert_eq!(panel.ui().rect(late), None, "not placed: no rect");
    assert_eq!(panel.ui().clip_rect(late), None);
    assert!(
        panel.widget_to_world(late).is_none(),
        "not the canvas corner"
    );
    // 90° square perspective looking down -z from z = 2.
    let proj = Mat4::from_cols(
        Vec4::new(1.0, 0.0, 0.0, 0.0),
        Vec4::new(0.0, 1.0, 0.0, 0.0),
        Vec4::new(0.0, 0.0, -1.0, -1.0),
        Vec4::new(0.0, 0.0, -0.2, 0.0),
    );
    let view_proj = proj * Mat4::from_translation(Vec3::new(0.0, 0.0, -2.0));
    let viewport = Vec2::new(800.0, 800.0);
    assert_eq!(
        panel.accessibility_window_bounds(late, view_proj, viewport),
        None,
        "no screen-reader highlight for an unplaced widget"
    );
    // The canvas corner itself still maps to the surface.
    assert!(panel.texel_to_world(Vec2::ZERO).is_some());
    panel.update();
    let r = panel.ui().rect(late).unwrap();
    assert!(r.min.y > 0.0, "placed below the others: {r:?}");
    let world = panel.widget_to_world(late).unwrap();
    let bounds = panel
        .accessibility_window_bounds(late, view_proj, viewport)
        .unwrap();
    assert!(!bounds.is_empty());
    let corner = panel.texel_to_world(Vec2::ZERO).unwrap();
    assert!(world.position.distance(corner.position) > 1e-3);
    // A popup opened by the app (not by an input handler) is placed at the
    // next update; until then its root has no rect either.
    let popup = panel
        .ui_mut()
        .open_popup(
            None,
            Label::new("Toast"),
            diegetic::PopupOptions::anchored(Rect::new(10.0, 10.0, 50.0, 20.0)),
        )
        .unwrap();
    assert_eq!(panel.ui().rect(popup), None);
    assert!(panel.widget_to_world(popup).is_none());
    panel.update();
    assert!(panel.ui().rect(popup).is_some_and(|r| !r.is_empty()));
}

#[test]
fn a_ray_at_a_half_scrolled_widget_clicks_it_and_one_out_of_view_is_nowhere() {
    use diegetic::Action;
    use diegetic_widgets::{ScrollAxes, ScrollView};
    let mut ui = Ui::new(Size::new(200.0, 200.0));
    let mut col = Column::new().gap(4.0);
    for i in 0..12 {
        col = col.with_child(Button::new(format!("Item {i}")));
    }
    let sv = ui.set_root(ScrollView::new(col).with_axes(ScrollAxes::Vertical));
    let quad = QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::Y, 1.0, 1.0).unwrap();
    let mut panel = Panel::new(ui, quad);
    panel.update();
    let content = panel.ui().children(sv)[0];
    let items = panel.ui().children(content).to_vec();
    let scroll_to = |panel: &mut Panel, y: f32| {
        panel
            .ui_mut()
            .widget_mut(sv)
            .unwrap()
            .downcast_mut::<ScrollView>()
            .unwrap()
            .jump_to(Vec2::new(0.0, y));
        panel.update();
    };
    // Scroll so the first item is half above the view.
    let h = panel.ui().rect(items[0]).unwrap().height();
    scroll_to(&mut panel, h * 0.6);
    let r = panel.ui().rect(items[0]).unwrap();
    assert!(r.min.y < 0.0 && r.max.y > 0.0, "half out of view: {r:?}");
    let ray = ray_at(&panel, items[0]);
    panel.pointer_ray(PointerId::MOUSE, &ray, DOWN);
    panel.pointer_ray(PointerId::MOUSE, &ray, UP);
    let clicked: Vec<_> = panel.ui_mut().drain_actions().collect();
    assert!(
        clicked
            .iter()
            .any(|a| a.widget == items[0] && a.action == Action::Clicked),
        "{clicked:?}"
    );
    // Scrolled further, it is out of sight: no point to aim at.
    scroll_to(&mut panel, 3.0 * h);
    assert!(panel.widget_to_world(items[0]).is_none());
}
