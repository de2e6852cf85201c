//! The animation pass through a real `Ui`: only widgets that asked get
//! `on_anim_frame`, once per request, with `dt` clamped; nothing animating
//! means no walk and no allocation; cancelling or removing the animator ends
//! `is_animating` at once; `request_paint_rect` damages just that part and
//! stays exact; `Panel::advance` drives it too.

#![allow(clippy::unwrap_used, reason = "tests fail loudly on purpose")]

use crate::alloc_counter::allocations;
use crate::common::Shared;

use diegetic::glam::Vec3;
use diegetic::render::Canvas;
use diegetic::{
    AnimCtx, BoxConstraints, Color, EventCtx, LayoutCtx, PaintCtx, Panel, PixelRect, PointerButton,
    PointerEvent, PointerEventKind, PointerId, PointerInput, PopupOptions, QuadSurface, Rect, Size,
    Ui, Widget, WidgetId,
};

/// Counts frames and records `dt`; a click asks for `frames` more frames,
/// and each frame moves a small square inside it (`request_paint_rect`).
struct Ticker {
    seen: Shared<Vec<f32>>,
    /// Frames still wanted after the current one.
    left: u32,
    frames: u32,
    /// Position of the moving square, texels from the widget's left.
    x: f32,
    cancel_on_key: bool,
}

const SQUARE: f32 = 4.0;

impl Ticker {
    fn new(seen: &Shared<Vec<f32>>, frames: u32) -> Self {
        Self {
            seen: seen.clone(),
            left: 0,
            frames,
            x: 0.0,
            cancel_on_key: false,
        }
    }
    fn square(&self) -> Rect {
        Rect::new(self.x, 2.0, SQUARE, SQUARE)
    }
}

impl Widget for Ticker {
    fn layout(&mut self, _cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        bc.constrain(Size::new(40.0, 10.0))
    }
    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let r = cx.rect();
        cx.painter().fill_rect(r, Color::rgb(20, 30, 40));
        let sq = self.square().translate(r.min);
        cx.painter().fill_rect(sq, Color::rgb(250, 200, 60));
    }
    fn on_pointer(&mut self, cx: &mut EventCtx<'_>, event: &PointerEvent) {
        if let PointerEventKind::Click(PointerButton::Primary) = event.kind {
            self.left = self.frames;
            cx.request_anim_frame();
            cx.set_handled();
        }
    }
    fn on_key(&mut self, cx: &mut EventCtx<'_>, _event: &diegetic::KeyEvent) {
        if self.cancel_on_key {
            self.left = 0;
            cx.cancel_anim_frame();
        }
    }
    fn accepts_focus(&self) -> bool {
        true
    }
    fn on_anim_frame(&mut self, cx: &mut AnimCtx<'_>, dt: f32) {
        self.seen.borrow_mut().push(dt);
        let old = self.square();
        self.x = (self.x + 3.0) % 36.0;
        cx.request_paint_rect(old.union(&self.square()));
        if self.left > 0 {
            self.left -= 1;
            cx.request_anim_frame();
        }
    }
}

/// A container at fixed rects that never asks for frames (and would say so).
struct Holder {
    kids: Vec<Rect>,
    frames: Shared<Vec<f32>>,
}

impl Widget for Holder {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        for (c, r) in cx.children().into_iter().zip(self.kids.clone()) {
            cx.layout_child(c, BoxConstraints::tight(r.size()));
            cx.place_child(c, r.min);
        }
        bc.max
    }
    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let r = cx.rect();
        cx.painter().fill_rect(r, Color::rgb(8, 8, 12));
    }
    fn accepts_pointer(&self) -> bool {
        false
    }
    fn on_anim_frame(&mut self, _cx: &mut AnimCtx<'_>, dt: f32) {
        self.frames.borrow_mut().push(dt);
    }
}

struct Setup {
    ui: Ui,
    tickers: Vec<WidgetId>,
    seen: Shared<Vec<f32>>,
    holder_frames: Shared<Vec<f32>>,
}

fn setup(frames: u32) -> Setup {
    let seen = Shared::new(Vec::new());
    let holder_frames = Shared::new(Vec::new());
    let mut ui = Ui::new(Size::new(120.0, 40.0));
    let root = ui.set_root(Holder {
        kids: vec![
            Rect::new(10.0, 10.0, 40.0, 10.0),
            Rect::new(60.0, 10.0, 40.0, 10.0),
        ],
        frames: holder_frames.clone(),
    });
    let tickers = (0..2)
        .map(|_| ui.add_child(root, Ticker::new(&seen, frames)).unwrap())
        .collect();
    ui.render();
    Setup {
        ui,
        tickers,
        seen,
        holder_frames,
    }
}

fn click(ui: &mut Ui, id: WidgetId) {
    let c = ui.rect(id).unwrap().center();
    ui.pointer_event(
        PointerId::MOUSE,
        PointerInput::Down(PointerButton::Primary),
        c,
    );
    ui.pointer_event(
        PointerId::MOUSE,
        PointerInput::Up(PointerButton::Primary),
        c,
    );
}

fn exact(ui: &mut Ui) -> Vec<PixelRect> {
    let damage = ui.render().to_vec();
    let mut full = Canvas::new(1, 1).unwrap();
    ui.render_full_into(&mut full);
    assert!(full.pixels() == ui.canvas().pixels(), "partial != full");
    damage
}

#[test]
fn nothing_animating_walks_nothing_and_allocates_nothing() {
    let mut s = setup(3);
    assert!(!s.ui.is_animating());
    let a0 = allocations();
    for _ in 0..100 {
        s.ui.advance(0.016);
        assert!(s.ui.render().is_empty());
    }
    assert_eq!(allocations() - a0, 0, "idle advance + render allocated");
    assert!(s.seen.borrow().is_empty() && s.holder_frames.borrow().is_empty());
}

#[test]
fn only_requesters_get_frames_once_per_request_with_clamped_dt() {
    let mut s = setup(6);
    click(&mut s.ui, s.tickers[1]);
    assert!(s.ui.is_animating());
    let script = [0.25, f32::NAN, -1.0, f32::INFINITY, 5.0, 0.0, 0.5, 0.1];
    for dt in script {
        s.ui.advance(dt);
        exact(&mut s.ui);
    }
    // 1 frame for the click's request + 6 re-requests, then it stops.
    assert_eq!(
        *s.seen.borrow(),
        vec![
            0.25,
            0.0,
            0.0,
            Ui::MAX_FRAME_TIME,
            Ui::MAX_FRAME_TIME,
            0.0,
            0.5
        ]
    );
    assert!(!s.ui.is_animating());
    assert!(
        s.holder_frames.borrow().is_empty(),
        "the ancestor of an animating widget did not ask and got no frame"
    );
}

#[test]
fn request_paint_rect_damages_only_that_part() {
    let mut s = setup(10);
    let t = s.tickers[0];
    click(&mut s.ui, t);
    exact(&mut s.ui);
    let field = s.ui.rect(t).unwrap();
    for i in 0..14 {
        let x = (3.0 * i as f32) % 36.0;
        s.ui.advance(0.016);
        let damage = exact(&mut s.ui);
        let old = Rect::new(x, 2.0, SQUARE, SQUARE);
        let new = Rect::new((x + 3.0) % 36.0, 2.0, SQUARE, SQUARE);
        let want = old.union(&new).translate(field.min);
        let whole = PixelRect::from_rect_clamped(want, 120, 40);
        if i <= 10 {
            assert_eq!(damage, vec![whole], "frame {i}: the square's rects only");
        } else {
            assert!(damage.is_empty(), "frame {i}: done animating");
        }
    }
}

#[test]
fn cancelling_or_removing_the_animator_stops_animating_at_once() {
    let mut s = setup(1000);
    for &t in &s.tickers {
        s.ui.widget_mut(t)
            .unwrap()
            .downcast_mut::<Ticker>()
            .unwrap()
            .cancel_on_key = true;
    }
    let [a, b] = [s.tickers[0], s.tickers[1]];
    click(&mut s.ui, a);
    click(&mut s.ui, b);
    s.ui.advance(0.1);
    assert!(s.ui.is_animating());
    s.ui.set_focus(Some(a)).unwrap();
    s.ui.key_event(diegetic::KeyEvent::press(diegetic::Key::Escape));
    assert!(s.ui.is_animating(), "b still animates");
    s.ui.remove(b).unwrap();
    assert!(!s.ui.is_animating(), "nothing left animating");
    let before = s.seen.borrow().len();
    s.ui.advance(0.1);
    assert_eq!(
        s.seen.borrow().len(),
        before,
        "no frame after cancel / removal"
    );
    exact(&mut s.ui);
}

#[test]
fn widgets_in_popups_animate_too() {
    let seen = Shared::new(Vec::new());
    let mut ui = Ui::new(Size::new(120.0, 80.0));
    ui.set_root(Holder {
        kids: vec![],
        frames: Shared::new(Vec::new()),
    });
    let pop = ui
        .open_popup(
            None,
            Ticker::new(&seen, 2),
            PopupOptions::anchored(Rect::new(10.0, 10.0, 40.0, 10.0)),
        )
        .unwrap();
    ui.render();
    ui.widget_mut(pop).unwrap().request_anim_frame();
    assert!(ui.is_animating());
    ui.advance(0.2);
    exact(&mut ui);
    assert_eq!(*seen.borrow(), vec![0.2]);
    assert!(!ui.is_animating());
}

#[test]
fn panel_advance_drives_the_ui_animations() {
    let seen = Shared::new(Vec::new());
    let mut ui = Ui::new(Size::new(40.0, 10.0));
    let t = ui.set_root(Ticker::new(&seen, 1));
    let quad = QuadSurface::from_center(Vec3::ZERO, Vec3::X, Vec3::Y, 1.0, 0.25).unwrap();
    let mut panel = Panel::new(ui, quad);
    panel.render();
    assert!(!panel.is_animating() && !panel.wants_redraw());
    panel.ui_mut().widget_mut(t).unwrap().request_anim_frame();
    assert!(panel.is_animating());
    panel.advance(0.05);
    assert!(panel.wants_redraw(), "the frame moved the square");
    assert!(!panel.render().rects().is_empty());
    assert!(!panel.wants_redraw());
    assert!(!panel.is_animating(), "one request, one frame");
    assert_eq!(*seen.borrow(), vec![0.05]);
}
