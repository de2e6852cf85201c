//! `Ui`, `Panel` and every standard widget are `Send`, so an engine can keep
//! a panel in a component, or build and drive it on a worker thread. Checked
//! at compile time (this file does not build if one of them is not `Send`),
//! and once at run time by moving a live panel to another thread.

#![allow(clippy::unwrap_used, reason = "tests fail loudly on purpose")]

use diegetic::glam::Vec3;
use diegetic::render::TextSystem;
use diegetic::testing::Harness;
use diegetic::{
    Canvas, MeshSurface, Panel, PointerButton, PointerId, PointerInput, QuadSurface, Ray, Size,
    SurfaceRaycaster, Ui, Widget,
};
use diegetic_widgets::{
    Button, Checkbox, Column, CurvedLabel, Dropdown, Frame, Grid, Image, Label, MemoryClipboard,
    Padding, ProgressBar, Row, ScrollView, SizedBox, Slider, Stack, TextEditor, TextInput, Theme,
    Toggle, VirtualKeyboard,
};

const fn assert_send<T: Send + ?Sized>() {}

// Evaluated at compile time: a type that is not `Send` fails the build here.
const _: () = {
    assert_send::<Ui>();
    assert_send::<Panel>();
    assert_send::<Harness>();
    assert_send::<Canvas>();
    assert_send::<TextSystem>();
    assert_send::<Box<dyn Widget>>();
    assert_send::<Box<dyn SurfaceRaycaster + Send>>();
    assert_send::<MeshSurface>();
    assert_send::<QuadSurface>();
    assert_send::<diegetic::CylinderSurface>();
    assert_send::<diegetic::SphereCapSurface>();
    // Every standard widget.
    assert_send::<Button>();
    assert_send::<Checkbox>();
    assert_send::<Toggle>();
    assert_send::<Slider>();
    assert_send::<Label>();
    assert_send::<CurvedLabel>();
    assert_send::<Image>();
    assert_send::<ProgressBar>();
    assert_send::<VirtualKeyboard>();
    assert_send::<Dropdown>();
    assert_send::<TextInput>();
    assert_send::<TextEditor>();
    assert_send::<ScrollView>();
    assert_send::<Column>();
    assert_send::<Row>();
    assert_send::<Stack>();
    assert_send::<Padding>();
    assert_send::<Frame>();
    assert_send::<Grid>();
    assert_send::<SizedBox>();
    assert_send::<MemoryClipboard>();
    assert_send::<Theme>();
};

#[test]
fn a_panel_with_an_open_dropdown_moves_to_another_thread_and_keeps_working() {
    let mut ui = Ui::new(Size::new(256.0, 256.0));
    let root = ui.set_root(Column::new());
    let dd = ui
        .add_child(root, Dropdown::new(["One", "Two", "Three"]))
        .unwrap();
    ui.add_child(
        root,
        TextInput::new().with_clipboard(MemoryClipboard::new()),
    )
    .unwrap();
    let quad = QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::Y, 1.0, 1.0).unwrap();
    let mut panel = Panel::new(ui, quad);
    panel.update();
    let at = panel.widget_to_world(dd).unwrap().position;
    let eye = Vec3::new(0.0, 0.0, 2.0);
    let ray = Ray::new(eye, at - eye);
    panel.pointer_ray(
        PointerId::MOUSE,
        &ray,
        PointerInput::Down(PointerButton::Primary),
    );
    panel.pointer_ray(
        PointerId::MOUSE,
        &ray,
        PointerInput::Up(PointerButton::Primary),
    );
    assert_eq!(panel.ui().popups().count(), 1, "the list is open");
    let popups = std::thread::spawn(move || {
        panel.render();
        panel.ui().popups().count()
    })
    .join()
    .unwrap();
    assert_eq!(popups, 1, "the open list survived the move");
}
