//! Containers through the public API only.

#![allow(clippy::unwrap_used, reason = "tests fail loudly on purpose")]

use diegetic::glam::Vec2;
use diegetic::{Insets, Rect, Size, Ui, WidgetId};
use diegetic_widgets::{
    Alignment, Column, CrossAxisAlignment, Frame, Grid, MainAxisAlignment, Padding, Row, SizedBox,
    Stack,
};

fn ui(w: f32, h: f32) -> Ui {
    Ui::new(Size::new(w, h))
}

fn kids(ui: &Ui, id: WidgetId) -> Vec<Rect> {
    ui.children(id)
        .iter()
        .map(|c| ui.rect(*c).unwrap())
        .collect()
}

#[test]
fn column_stacks_with_gap_padding_and_alignment() {
    let mut u = ui(100.0, 100.0);
    let col = u.set_root(
        Column::new()
            .gap(5.0)
            .padding(Insets::uniform(10.0))
            .cross_alignment(CrossAxisAlignment::Center)
            .with_child(SizedBox::new(20.0, 10.0))
            .with_child(SizedBox::new(40.0, 20.0)),
    );
    u.update();
    assert_eq!(
        kids(&u, col),
        vec![
            Rect::new(40.0, 10.0, 20.0, 10.0),
            Rect::new(30.0, 25.0, 40.0, 20.0)
        ]
    );
    assert_eq!(
        u.rect(col),
        Some(Rect::new(0.0, 0.0, 100.0, 100.0)),
        "root is tight to the canvas"
    );
}

#[test]
fn row_main_axis_alignments() {
    let cases = [
        (MainAxisAlignment::Start, [0.0, 20.0]),
        (MainAxisAlignment::Center, [30.0, 50.0]),
        (MainAxisAlignment::End, [60.0, 80.0]),
        (MainAxisAlignment::SpaceBetween, [0.0, 80.0]),
        (MainAxisAlignment::SpaceAround, [15.0, 65.0]),
        (MainAxisAlignment::SpaceEvenly, [20.0, 60.0]),
    ];
    for (align, xs) in cases {
        let mut u = ui(100.0, 50.0);
        let row = u.set_root(
            Row::new()
                .main_alignment(align)
                .with_child(SizedBox::new(20.0, 10.0))
                .with_child(SizedBox::new(20.0, 10.0)),
        );
        u.update();
        let got: Vec<f32> = kids(&u, row).iter().map(|r| r.min.x).collect();
        assert_eq!(got, xs, "{align:?}");
    }
}

#[test]
fn flex_children_share_the_spare_room_by_factor() {
    let mut u = ui(130.0, 40.0);
    let row = u.set_root(
        Row::new()
            .gap(5.0)
            .cross_alignment(CrossAxisAlignment::Stretch)
            .with_child(SizedBox::width(20.0))
            .with_flex_child(SizedBox::height(10.0), 1.0)
            .with_flex_child(SizedBox::height(10.0), 2.0),
    );
    u.update();
    // 130 - 20 - 2*5 = 100 spare: 1/3 and 2/3.
    let r = kids(&u, row);
    assert_eq!(r[0], Rect::new(0.0, 0.0, 20.0, 40.0), "stretched across");
    assert!((r[1].width() - 100.0 / 3.0).abs() < 1e-3);
    assert!((r[2].width() - 200.0 / 3.0).abs() < 1e-3);
    assert!((r[2].max.x - 130.0).abs() < 1e-3);
    // Factors can be changed later through the handle.
    let second = u.children(row)[1];
    u.widget_mut(row)
        .unwrap()
        .downcast_mut::<Row>()
        .unwrap()
        .set_flex(second, 0.0);
    u.update();
    assert_eq!(
        u.rect(second).unwrap().width(),
        0.0,
        "natural width of a height-only box"
    );
}

#[test]
fn stack_overlays_and_aligns() {
    let mut u = ui(100.0, 100.0);
    let root = u.set_root(
        Stack::new()
            .alignment(Alignment::CENTER)
            .with_child(SizedBox::new(60.0, 40.0))
            .with_child(SizedBox::new(20.0, 20.0)),
    );
    u.update();
    assert_eq!(
        kids(&u, root),
        vec![
            Rect::new(20.0, 30.0, 60.0, 40.0),
            Rect::new(40.0, 40.0, 20.0, 20.0)
        ]
    );
    // Later children are in front in paint order.
    let order: Vec<WidgetId> = u.paint_order().iter().map(|p| p.id()).collect();
    assert_eq!(order, vec![root, u.children(root)[0], u.children(root)[1]]);
}

#[test]
fn padding_and_frame_inset_their_child() {
    let mut u = ui(100.0, 100.0);
    let root = u.set_root(
        Column::new()
            .with_child(Padding::new(
                Insets::symmetric(5.0, 3.0),
                SizedBox::new(10.0, 10.0),
            ))
            .with_child(
                Frame::new()
                    .padding(Insets::uniform(2.0))
                    .min_size(Size::new(50.0, 30.0))
                    .overflow(diegetic_widgets::Overflow::Clip)
                    .pointer(diegetic_widgets::FramePointer::Block)
                    .with_child(SizedBox::new(80.0, 10.0)),
            ),
    );
    u.update();
    let pad = u.children(root)[0];
    let frame = u.children(root)[1];
    assert_eq!(u.rect(pad), Some(Rect::new(0.0, 0.0, 20.0, 16.0)));
    assert_eq!(kids(&u, pad), vec![Rect::new(5.0, 3.0, 10.0, 10.0)]);
    assert_eq!(u.rect(frame), Some(Rect::new(0.0, 16.0, 84.0, 30.0)));
    let inner = u.children(frame)[0];
    assert_eq!(
        u.clip_rect(inner),
        Some(Rect::new(0.0, 16.0, 84.0, 30.0)),
        "frame clips"
    );
    assert_eq!(
        u.hit_test(Vec2::new(50.0, 40.0)),
        Some(frame),
        "a blocking frame takes hits"
    );
    assert_eq!(
        u.hit_test(Vec2::new(5.0, 5.0)),
        None,
        "padding is transparent"
    );
}

#[test]
fn grid_places_cells_in_rows() {
    let mut u = ui(100.0, 100.0);
    let mut g = Grid::new(3).gaps(5.0, 4.0).padding(Insets::uniform(5.0));
    for h in [10.0, 20.0, 10.0, 5.0] {
        g = g.with_child(SizedBox::height(h));
    }
    let root = u.set_root(Column::new().with_child(g));
    u.update();
    let grid = u.children(root)[0];
    // Width 100 - 2*5 padding - 2*5 gaps = 80 -> 80/3 per column.
    let w = 80.0 / 3.0;
    let r = kids(&u, grid);
    assert_eq!(r[0].min, Vec2::new(5.0, 5.0));
    assert!((r[1].min.x - (5.0 + w + 5.0)).abs() < 1e-3);
    assert!(
        (r[0].width() - w).abs() < 1e-3,
        "cells get the column width"
    );
    assert_eq!(
        r[3].min,
        Vec2::new(5.0, 5.0 + 20.0 + 4.0),
        "second row below the tallest cell"
    );
    assert_eq!(u.rect(grid).unwrap().height(), 5.0 + 20.0 + 4.0 + 5.0 + 5.0);
    // Unbounded width: columns as wide as their widest child.
    let mut u = ui(500.0, 100.0);
    let row = u.set_root(
        Row::new().with_child(
            Grid::new(2)
                .with_child(SizedBox::new(10.0, 5.0))
                .with_child(SizedBox::new(30.0, 5.0))
                .with_child(SizedBox::new(25.0, 5.0)),
        ),
    );
    u.update();
    let grid = u.children(row)[0];
    let r = kids(&u, grid);
    assert_eq!((r[1].min.x, r[2].min), (25.0, Vec2::new(0.0, 5.0)));
    assert_eq!(u.rect(grid).unwrap().width(), 55.0);
}

#[test]
fn containers_survive_bad_sizes_and_empty_children() {
    let mut u = ui(0.0, 0.0);
    let root = u.set_root(
        Column::new()
            .gap(f32::NAN)
            .with_child(SizedBox::new(f32::NAN, f32::INFINITY))
            .with_flex_child(Row::new(), f32::INFINITY)
            .with_child(Grid::new(0))
            .with_child(Stack::new().sizing(diegetic_widgets::StackSizing::Expand)),
    );
    u.update();
    for c in u.children(root) {
        let r = u.rect(*c).unwrap();
        assert!(r.min.is_finite() && r.max.is_finite());
    }
}
