//! Test-local widgets and aiming helpers shared by the `panel_*` tests.
#![allow(
    dead_code,
    reason = "shared by several test binaries; each uses a subset"
)]

#[path = "../support/shared.rs"]
mod shared;
use shared::Shared;

use diegetic::glam::{Vec2, Vec3};
use diegetic::panel::Panel;
use diegetic::{
    Action, BoxConstraints, EventCtx, LayoutCtx, PointerEvent, PointerEventKind, PointerId,
    PointerInput, Ray, Rect, Size, StatusChange, SurfacePoint, SurfaceRaycaster, Ui, Widget,
    WidgetId,
};

/// Hover changes seen by widgets: (widget name, pointer, hovered).
pub type HoverLog = Shared<Vec<(&'static str, PointerId, bool)>>;

pub fn hover_log() -> HoverLog {
    Shared::new(Vec::new())
}

/// A pointer-transparent container placing its children at fixed rects.
pub struct Board {
    pub rects: Vec<Rect>,
}

impl Widget for Board {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        for (i, c) in cx.children().into_iter().enumerate() {
            let r = self.rects.get(i).copied().unwrap_or(Rect::ZERO);
            cx.layout_child(c, BoxConstraints::tight(r.size()));
            cx.place_child(c, r.min);
        }
        bc.max
    }

    fn accepts_pointer(&self) -> bool {
        false
    }
}

/// A clickable box: emits `Action::Clicked` on clicks, logs hover changes.
pub struct ClickBox {
    pub name: &'static str,
    pub log: Option<HoverLog>,
}

impl Widget for ClickBox {
    fn layout(&mut self, _cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        bc.max
    }

    fn on_pointer(&mut self, cx: &mut EventCtx<'_>, event: &PointerEvent) {
        match event.kind {
            PointerEventKind::Down(_) => cx.set_handled(),
            PointerEventKind::Click(_) => {
                cx.emit(Action::Clicked);
                cx.set_handled();
            }
            _ => {}
        }
    }

    fn on_status(&mut self, _cx: &mut EventCtx<'_>, status: &StatusChange) {
        if let (Some(log), StatusChange::Hovered { pointer, hovered }) = (&self.log, status) {
            log.borrow_mut().push((self.name, *pointer, *hovered));
        }
    }

    fn accepts_pointer(&self) -> bool {
        true
    }
}

/// A slider-like widget with an unbounded track: pressing captures the
/// pointer (implicitly), and every Down / captured Move emits
/// `ValueChanged(x)` with the pointer's canvas x in texels — so a value that
/// keeps growing past the canvas width proves the drag kept following.
pub struct DragBar;

impl Widget for DragBar {
    fn layout(&mut self, _cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        bc.max
    }

    fn on_pointer(&mut self, cx: &mut EventCtx<'_>, event: &PointerEvent) {
        match event.kind {
            PointerEventKind::Down(_) => {
                cx.emit(Action::ValueChanged(event.position.x));
                cx.set_handled();
            }
            PointerEventKind::Move if cx.has_capture() => {
                cx.emit(Action::ValueChanged(event.position.x));
                cx.set_handled();
            }
            _ => {}
        }
    }

    fn accepts_pointer(&self) -> bool {
        true
    }
}

/// A `cols × rows` grid of touching `ClickBox`es filling the canvas.
/// Returns the Ui, the box ids (row-major) and their rects.
pub fn button_grid(
    canvas: Size,
    cols: usize,
    rows: usize,
    log: Option<&HoverLog>,
) -> (Ui, Vec<WidgetId>, Vec<Rect>) {
    let (w, h) = (canvas.width / cols as f32, canvas.height / rows as f32);
    let mut rects = Vec::new();
    for r in 0..rows {
        for c in 0..cols {
            rects.push(Rect::new(c as f32 * w, r as f32 * h, w, h));
        }
    }
    boxes_at(canvas, &rects, log)
}

/// `ClickBox`es at the given rects (names are not tracked: all "box").
pub fn boxes_at(
    canvas: Size,
    rects: &[Rect],
    log: Option<&HoverLog>,
) -> (Ui, Vec<WidgetId>, Vec<Rect>) {
    let mut ui = Ui::new(canvas);
    let root = ui.set_root(Board {
        rects: rects.to_vec(),
    });
    let ids = rects
        .iter()
        .map(|_| {
            ui.add_child(
                root,
                ClickBox {
                    name: "box",
                    log: log.cloned(),
                },
            )
            .expect("live root")
        })
        .collect();
    ui.update();
    (ui, ids, rects.to_vec())
}

/// A ray towards `point` from a camera `distance` in front of it along its
/// normal, tilted sideways by `tilt` (world units along the u tangent), so the
/// ray is oblique.
pub fn ray_to(point: &SurfacePoint, distance: f32, tilt: f32) -> Ray {
    let camera = point.position + point.normal * distance + point.dpdu.normalize_or_zero() * tilt;
    Ray::new(camera, point.position - camera)
}

/// The world point showing canvas texel `texel` on `surface` under the
/// default full-square mapping of a `canvas` (computed independently of the
/// panel: texel → uv → locate).
pub fn locate_texel(surface: &dyn SurfaceRaycaster, canvas: Size, texel: Vec2) -> SurfacePoint {
    let uv = texel / canvas.to_vec2();
    surface
        .locate(uv)
        .unwrap_or_else(|| panic!("surface carries uv {uv:?}"))
}

/// Down + Up along `ray`, returning the widgets that emitted `Clicked`.
pub fn click(panel: &mut Panel, pointer: PointerId, ray: &Ray) -> Vec<WidgetId> {
    panel.pointer_ray(pointer, ray, PointerInput::Move);
    panel.pointer_ray(
        pointer,
        ray,
        PointerInput::Down(diegetic::PointerButton::Primary),
    );
    panel.pointer_ray(
        pointer,
        ray,
        PointerInput::Up(diegetic::PointerButton::Primary),
    );
    clicked(panel)
}

/// Drains the panel's actions and returns the widgets that emitted `Clicked`.
pub fn clicked(panel: &mut Panel) -> Vec<WidgetId> {
    panel
        .ui_mut()
        .drain_actions()
        .filter(|a| a.action == Action::Clicked)
        .map(|a| a.widget)
        .collect()
}

/// Drains the panel's actions and returns the `ValueChanged` values.
pub fn values(panel: &mut Panel) -> Vec<f32> {
    panel
        .ui_mut()
        .drain_actions()
        .filter_map(|a| match a.action {
            Action::ValueChanged(v) => Some(v),
            _ => None,
        })
        .collect()
}

/// Rotates `dir` about `axis` by `angle` radians.
pub fn rotate(dir: Vec3, axis: Vec3, angle: f32) -> Vec3 {
    diegetic::glam::Quat::from_axis_angle(axis.normalize(), angle) * dir
}
