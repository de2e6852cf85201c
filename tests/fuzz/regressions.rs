//! Regression tests for bugs the fuzz targets found (see `fuzz/README.md`);
//! each also has its input committed under `fuzz/corpus/<target>/regress-*`.

use diegetic::glam::{Vec2, Vec3};
use diegetic::{MeshSurface, Ray, SurfaceRaycaster};

fn quad(z: f32, half: f32) -> MeshSurface {
    let p = [
        Vec3::new(-half, half, z),
        Vec3::new(half, half, z),
        Vec3::new(-half, -half, z),
        Vec3::new(half, -half, z),
    ];
    let uv = [Vec2::ZERO, Vec2::X, Vec2::Y, Vec2::ONE];
    MeshSurface::new(&p, &uv, &[0, 2, 1, 1, 2, 3]).expect("valid quad")
}

/// `raycast`: obvhs's CWBVH child test raises box entry distances to 1e-4,
/// so hits nearer than that were culled — a laser touching a panel, or any
/// mesh modelled in small units, was missed.
#[test]
fn hits_closer_than_1e_minus_4_are_found() {
    for (half, gap) in [(1.0, 5e-5), (1.0, 1e-7), (1e-6, 1e-7), (1e-10, 1e-11)] {
        let mesh = quad(0.0, half);
        let hit = mesh
            .cast(&Ray::new(Vec3::new(0.0, 0.0, gap), -Vec3::Z))
            .unwrap_or_else(|| panic!("missed a quad of half size {half} at {gap}"));
        assert!((hit.distance - gap).abs() <= gap * 1e-5, "{}", hit.distance);
    }
}

/// `raycast`: obvhs's `Ray::new` clamps `1/dir` at `1/f32::EPSILON`, which
/// shrank the slab interval of near-axis-aligned rays and culled boxes they
/// enter: a ray almost along +z, crossing the plane x = 1e-3 one million
/// units away, missed the triangle there.
#[test]
fn near_axis_ray_far_away_is_found() {
    let p = [
        Vec3::new(1e-3, -1.0, 1e6 - 1.0),
        Vec3::new(1e-3, 1.0, 1e6 - 1.0),
        Vec3::new(1e-3, 0.0, 1e6 + 1.0),
    ];
    let mesh = MeshSurface::new(&p, &[Vec2::ZERO, Vec2::X, Vec2::Y], &[0, 1, 2]).expect("mesh");
    let hit = mesh
        .cast(&Ray::new(Vec3::ZERO, Vec3::new(1e-9, 0.0, 1.0)))
        .expect("the ray crosses the triangle at z = 1e6");
    assert!((hit.distance - 1e6).abs() < 10.0, "{}", hit.distance);
}

/// `raycast`: a ray from near `f32::MAX` through a scaling transform hit
/// with `distance == inf`; such hits are now misses (documented).
#[test]
fn hits_beyond_f32_range_are_misses() {
    let mesh = quad(0.0, 1.0)
        .with_transform(diegetic::glam::Mat4::from_scale(Vec3::splat(3.0)))
        .expect("invertible");
    let ray = Ray::new(Vec3::new(0.0, 0.0, -f32::MAX), Vec3::Z);
    if let Some(hit) = mesh.cast(&ray) {
        assert!(
            hit.distance.is_finite() && hit.position.is_finite(),
            "{hit:?}"
        );
    }
    assert!(
        mesh.cast(&Ray::new(Vec3::new(0.0, 0.0, 5.0), -Vec3::Z))
            .is_some()
    );
}

mod ui {
    use diegetic::glam::Vec2;
    use diegetic::{
        BoxConstraints, Color, EventCtx, LayoutCtx, PaintCtx, PointerId, PointerInput,
        PopupOptions, Rect, Size, StatusChange, Ui, Widget, WidgetId,
    };

    /// A row of 20×20 cells (the root) or one cell; a cell that loses its
    /// hover hides `next`.
    struct Cell {
        next: Option<WidgetId>,
    }

    impl Widget for Cell {
        fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
            for (i, c) in cx.children().into_iter().enumerate() {
                cx.layout_child(c, BoxConstraints::tight(Size::new(20.0, 20.0)));
                cx.place_child(c, Vec2::new(i as f32 * 20.0, 0.0));
            }
            bc.constrain(Size::new(20.0, 20.0))
        }
        fn paint(&mut self, cx: &mut PaintCtx<'_>) {
            let r = cx.rect();
            cx.painter().fill_rect(r, Color::rgb(200, 50, 50));
        }
        fn accepts_pointer(&self) -> bool {
            true
        }
        fn on_status(&mut self, cx: &mut EventCtx<'_>, status: &StatusChange) {
            if let (StatusChange::Hovered { hovered: false, .. }, Some(next)) = (status, self.next)
            {
                cx.mutate_later(next, |mut h| h.set_visible(false));
            }
        }
    }

    fn row(n: usize) -> (Ui, Vec<WidgetId>) {
        let mut ui = Ui::new(Size::new(20.0 * n as f32, 20.0));
        let root = ui.set_root(Cell { next: None });
        let cells: Vec<WidgetId> = (0..n)
            .map(|_| ui.add_child(root, Cell { next: None }).expect("live root"))
            .collect();
        for w in cells.windows(2) {
            ui.widget_mut(w[0])
                .expect("live")
                .downcast_mut::<Cell>()
                .expect("a cell")
                .next = Some(w[1]);
        }
        ui.update();
        (ui, cells)
    }

    /// `events`: a widget removed through a `WidgetMut` handle stayed
    /// reported as hovered / captured / pressed, and popups it owned stayed
    /// listed, until the next update.
    #[test]
    fn handle_removal_never_leaves_stale_ids() {
        let (mut ui, cells) = row(2);
        let p = PointerId::MOUSE;
        ui.pointer_event(p, PointerInput::Move, Vec2::new(5.0, 5.0));
        ui.pointer_event(
            p,
            PointerInput::Down(diegetic::PointerButton::Primary),
            Vec2::new(5.0, 5.0),
        );
        assert_eq!(ui.hovered(p), Some(cells[0]));
        let popup = ui
            .open_popup(
                Some(cells[0]),
                Cell { next: None },
                PopupOptions::anchored(Rect::ZERO),
            )
            .expect("live owner");
        let root = ui.root().expect("root");
        ui.widget_mut(root)
            .expect("live")
            .remove_child(cells[0])
            .expect("a child");
        assert_eq!(ui.hovered(p), None);
        assert_eq!(ui.captured(p), None);
        assert_eq!(ui.pressed(p), None);
        assert!(ui.popups().all(|i| i.root != popup));
        ui.update();
        assert!(
            !ui.contains(popup),
            "the orphaned popup closes at the update"
        );
    }

    /// Paints red, or green while active; a click makes it active.
    struct Toggle;

    impl Widget for Toggle {
        fn layout(&mut self, _cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
            bc.constrain(Size::new(20.0, 20.0))
        }
        fn paint(&mut self, cx: &mut PaintCtx<'_>) {
            let r = cx.rect();
            let c = if cx.is_active() {
                Color::rgb(0, 255, 0)
            } else {
                Color::rgb(255, 0, 0)
            };
            cx.painter().fill_rect(r, c);
        }
        fn accepts_pointer(&self) -> bool {
            true
        }
        fn on_pointer(&mut self, cx: &mut EventCtx<'_>, e: &diegetic::PointerEvent) {
            if let diegetic::PointerEventKind::Click(_) = e.kind {
                cx.set_active(true);
            }
        }
    }

    /// `damage`: `EventCtx::set_active` requested a repaint, but paint items
    /// snapshot `active` at the geometry rebuild, so the repaint still drew
    /// the inactive look (and a later full repaint the active one).
    #[test]
    fn set_active_repaints_with_the_new_state() {
        let mut ui = Ui::new(Size::new(20.0, 20.0));
        ui.set_root(Toggle);
        ui.render();
        let p = PointerId::MOUSE;
        let at = Vec2::new(5.0, 5.0);
        ui.pointer_event(p, PointerInput::Down(diegetic::PointerButton::Primary), at);
        ui.pointer_event(p, PointerInput::Up(diegetic::PointerButton::Primary), at);
        ui.render();
        let px = ui.canvas().pixel(5, 5).expect("inside");
        assert_eq!(px, [0, 255, 0, 255], "the active look after the click");
    }
}
