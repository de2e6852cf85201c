//! Label, Image and ProgressBar: layout a user would see, pointer
//! transparency, app-side updates.

#![allow(clippy::unwrap_used, reason = "tests fail loudly on purpose")]

use std::sync::Arc;

use diegetic::glam::Vec2;
use diegetic::testing::Harness;
use diegetic::{Action, Rect, Size, TextAlign, Widget};
use diegetic_widgets::{Button, Column, Image, ImageFit, Label, ProgressBar, Stack};

const LOREM: &str = "Reactor output nominal. Coolant pressure within limits. \
                     All decks report green.";

fn in_column(w: f32, child: impl Widget) -> (Harness, diegetic::WidgetId) {
    let h = Harness::new(Size::new(w, 400.0), Column::new().with_child(child));
    let id = h.ui().children(h.root().unwrap())[0];
    (h, id)
}

#[test]
fn label_wraps_to_the_width_and_single_line_does_not() {
    let (h, wide) = in_column(2000.0, Label::new(LOREM));
    let one_line = h.ui().rect(wide).unwrap();
    let (h, narrow) = in_column(150.0, Label::new(LOREM));
    let wrapped = h.ui().rect(narrow).unwrap();
    assert!(wrapped.width() <= 150.0);
    assert!(
        wrapped.height() >= 3.0 * one_line.height(),
        "{one_line:?} vs {wrapped:?}"
    );
    let (h, single) = in_column(150.0, Label::new(LOREM).single_line());
    let r = h.ui().rect(single).unwrap();
    assert_eq!(r.height(), one_line.height());
    assert_eq!(r.width(), 150.0, "clamped to the constraints");
}

#[test]
fn label_ellipsis_and_max_lines_truncate() {
    let (h, id) = in_column(150.0, Label::new(LOREM).single_line().with_ellipsis());
    assert!(h.ui().widget::<Label>(id).unwrap().is_truncated());
    let (h, id) = in_column(150.0, Label::new(LOREM).with_max_lines(2).with_ellipsis());
    let two = h.ui().rect(id).unwrap();
    assert!(h.ui().widget::<Label>(id).unwrap().is_truncated());
    let (h, one) = in_column(150.0, Label::new("x"));
    assert!((two.height() - 2.0 * h.ui().rect(one).unwrap().height()).abs() < 1.0);
    let (h, id) = in_column(2000.0, Label::new("short").with_ellipsis());
    assert!(!h.ui().widget::<Label>(id).unwrap().is_truncated());
}

#[test]
fn label_size_and_text_changes_relayout() {
    let (mut h, id) = in_column(400.0, Label::new("Score: 10"));
    let small = h.ui().rect(id).unwrap();
    h.ui_mut()
        .widget_mut(id)
        .unwrap()
        .downcast_mut::<Label>()
        .unwrap()
        .set_text("Score: 1 000 000");
    h.update();
    let longer = h.ui().rect(id).unwrap();
    assert!(longer.width() > small.width());
    let (h, big) = in_column(400.0, Label::new("Score: 10").with_size(36.0));
    assert!(h.ui().rect(big).unwrap().height() > small.height() * 1.8);
    // Alignment changes where lines go, not the measured size.
    let (h, c) = in_column(400.0, Label::new("Score: 10").with_align(TextAlign::Center));
    assert_eq!(h.ui().rect(c).unwrap().size(), small.size());
}

#[test]
fn label_and_image_let_the_pointer_through() {
    let img = diegetic::ImageData::from_straight_rgba(4, 4, &[200u8; 64]).unwrap();
    let mut h = Harness::new(
        Size::new(200.0, 100.0),
        Stack::new()
            .with_child(Button::new("behind"))
            .with_child(Label::new("overlay text"))
            .with_child(Image::new(img)),
    );
    let button = h.ui().children(h.root().unwrap())[0];
    h.click_at(Vec2::new(10.0, 10.0));
    assert_eq!(
        h.take_actions()
            .into_iter()
            .map(|a| (a.widget, a.action))
            .collect::<Vec<_>>(),
        vec![(button, Action::Clicked)]
    );
}

#[test]
fn image_takes_its_pixel_size_or_the_given_size() {
    let img =
        Arc::new(diegetic::ImageData::from_straight_rgba(30, 20, &[255u8; 30 * 20 * 4]).unwrap());
    let (h, id) = in_column(400.0, Image::new(img.clone()));
    assert_eq!(h.ui().rect(id).unwrap().size(), Size::new(30.0, 20.0));
    let (h, id) = in_column(400.0, Image::new(img).with_size(Size::new(64.0, 64.0)));
    assert_eq!(h.ui().rect(id).unwrap().size(), Size::new(64.0, 64.0));
}

#[test]
fn image_fit_modes_place_the_pixels() {
    let img = diegetic::ImageData::from_straight_rgba(200, 100, &[255u8; 200 * 100 * 4]).unwrap();
    let area = Rect::new(10.0, 10.0, 100.0, 100.0);
    let fit = |f| Image::new(img.clone()).with_fit(f).image_rect(area);
    assert_eq!(fit(ImageFit::Fill), area);
    assert_eq!(fit(ImageFit::Contain), Rect::new(10.0, 35.0, 100.0, 50.0));
    assert_eq!(fit(ImageFit::Cover), Rect::new(-40.0, 10.0, 200.0, 100.0));
    assert_eq!(fit(ImageFit::None), Rect::new(-40.0, 10.0, 200.0, 100.0));
    let small = diegetic::ImageData::from_straight_rgba(10, 10, &[255u8; 400]).unwrap();
    assert_eq!(
        Image::new(small).with_fit(ImageFit::None).image_rect(area),
        Rect::new(55.0, 55.0, 10.0, 10.0)
    );
    // Zero-sized images place nothing.
    let empty = diegetic::ImageData::from_straight_rgba(0, 0, &[]).unwrap();
    assert!(Image::new(empty).image_rect(area).is_empty());
}

#[test]
fn progress_bar_clamps_and_reports() {
    let mut p = ProgressBar::new(0.42);
    assert_eq!(p.progress(), 0.42);
    p.set_progress(-1.0);
    assert_eq!(p.progress(), 0.0);
    p.set_progress(f32::NAN);
    assert_eq!(p.progress(), 0.0);
    p.set_progress(7.0);
    assert_eq!(p.progress(), 1.0);
    let (mut h, id) = in_column(
        300.0,
        ProgressBar::new(0.5).caption(diegetic_widgets::ProgressCaption::Percentage),
    );
    let r = h.ui().rect(id).unwrap();
    assert_eq!(r.width(), 300.0, "fills the available width");
    h.ui_mut()
        .widget_mut(id)
        .unwrap()
        .downcast_mut::<ProgressBar>()
        .unwrap()
        .set_progress(0.9);
    assert!(h.ui().flags(id).unwrap().request_paint());
    h.update();
    assert_eq!(h.ui().widget::<ProgressBar>(id).unwrap().progress(), 0.9);
    assert_eq!(h.ui().hit_test(r.center()), None, "not interactive");
}

#[test]
fn accessibility_roles() {
    let img = diegetic::ImageData::from_straight_rgba(1, 1, &[0u8; 4]).unwrap();
    assert_eq!(
        Label::new("a").accessibility_role(),
        diegetic::accesskit::Role::Label
    );
    assert_eq!(
        Image::new(img).accessibility_role(),
        diegetic::accesskit::Role::Image
    );
    assert_eq!(
        ProgressBar::new(0.0).accessibility_role(),
        diegetic::accesskit::Role::ProgressIndicator
    );
}
