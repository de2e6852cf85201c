//! Partial repaint is exact.
//!
//! Random UI trees (text of several sizes, rounded and overlapping shapes that
//! overflow their rects, images, clip containers with scrolling — some opaque
//! viewports whose whole-texel scrolls move pixels instead of repainting —, z-indices,
//! popups, text on arcs through `CurvedLabel`) and random sequences of changes (hover via pointer moves, presses,
//! text edits, moves, resizes, insert / remove, visibility, enabled, z-index,
//! reordering, scroll, popup open / close, canvas resize, background). After
//! every step, the canvas `Ui::render` updated incrementally must equal a full
//! repaint of the same state (`Ui::render_full_into`) byte for byte, and the
//! returned damage must cover every texel that changed.

use crate::host_texture::{HostTexture, Upload};
use diegetic::glam::Vec2;
use diegetic::render::{ArcPath, PathSide, PathTextOptions, StartOffset};
use diegetic::render::{FillRule, ImageData, ImageQuality, PathBuilder};
use diegetic::{
    BoxConstraints, CachedText, Canvas, Color, CornerRadii, EventCtx, LayoutCtx, PaintCtx,
    PixelRect, PointerButton, PointerId, PointerInput, PopupOptions, Rect, Size, StatusChange,
    TextAlign, TextStyle, Ui, Widget, WidgetId,
};
use diegetic_widgets::CurvedLabel;
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

#[derive(Clone, Debug)]
enum Kind {
    /// A rounded panel; may clip its children.
    Panel { radius: f32, clip: bool },
    /// Wrapped text at one of several sizes.
    Text { size: f32, text: String },
    /// A circle that overflows its rect (cut by the painter) plus a triangle,
    /// with paint bounds a few texels outside the rect.
    Blob { outset: f32 },
    /// A scaled image.
    Picture { smooth: bool },
    /// An opaque clipping viewport whose scrolls move its pixels
    /// (`Widget::scrolls_by_copy`).
    Viewport,
}

struct W {
    kind: Kind,
    hue: u8,
    /// Preferred size (used when the parent's constraints are loose: popups).
    size: Size,
    /// Children's rects relative to this widget, by child index.
    kids: Vec<Rect>,
    text: Option<CachedText>,
    image: ImageData,
    /// Toggled by clicks; changes the look (and requests paint).
    on: bool,
}

fn image() -> ImageData {
    let mut rgba = Vec::new();
    for y in 0..4u8 {
        for x in 0..4u8 {
            rgba.extend_from_slice(&[x * 60, y * 60, 200, 128 + x * 30]);
        }
    }
    ImageData::from_straight_rgba(4, 4, &rgba).expect("4x4 image")
}

impl W {
    fn new(kind: Kind, hue: u8, size: Size) -> Self {
        let text = match &kind {
            Kind::Text { size, text } => Some(CachedText::new(
                text.clone(),
                TextStyle::sized(*size).with_align(TextAlign::Center),
            )),
            _ => None,
        };
        Self {
            kind,
            hue,
            size,
            kids: Vec::new(),
            text,
            image: image(),
            on: false,
        }
    }

    fn color(&self, cx: &PaintCtx<'_>) -> Color {
        let mut c = Color::rgba(self.hue, 255 - self.hue, self.hue / 2 + 40, 200);
        if cx.is_hovered() {
            c = Color::rgba(250, 200, self.hue, 230);
        }
        if cx.is_pressed() || self.on {
            c = Color::rgba(self.hue / 3, 90, 250, 255);
        }
        if cx.is_disabled() {
            c = c.with_alpha(90);
        }
        c
    }
}

impl Widget for W {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        for (i, c) in cx.children().into_iter().enumerate() {
            let r = self.kids.get(i).copied().unwrap_or(Rect::ZERO);
            cx.layout_child(c, BoxConstraints::tight(r.size()));
            cx.place_child(c, r.min);
        }
        match self.kind {
            Kind::Panel { clip, .. } => cx.set_clip(clip),
            Kind::Viewport => cx.set_clip(true),
            _ => {}
        }
        let size = bc.constrain(self.size);
        if let Some(t) = &mut self.text {
            // Measuring in layout warms the layout cache paint then reuses.
            let _ = t.measure(cx.text(), size.width);
        }
        size
    }

    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let r = cx.rect();
        let color = self.color(cx);
        match &self.kind {
            Kind::Panel { radius, .. } => {
                let radius = *radius;
                let p = cx.painter();
                p.fill_rounded_rect(r, radius, color);
                p.stroke_rounded_rect(r, radius, 1.5, Color::rgb(230, 230, 240));
            }
            Kind::Text { .. } => {
                let w = r.width();
                if let Some(t) = &mut self.text {
                    let layout = t.layout(cx.text(), w);
                    let p = cx.painter();
                    p.fill_rect(r, Color::rgba(0, 0, 0, 60));
                    p.draw_text(layout, r.min, color);
                }
            }
            Kind::Blob { outset } => {
                let o = *outset;
                let p = cx.painter();
                // Deliberately larger than the paint bounds: the painter cuts it.
                p.fill_circle(r.center(), r.width().max(r.height()) * 0.5 + o + 4.0, color);
                let mut pb = PathBuilder::new();
                pb.move_to(r.min.x - o, r.max.y + o);
                pb.line_to(r.center().x, r.min.y - o);
                pb.line_to(r.max.x + o, r.max.y);
                pb.close();
                if let Some(path) = pb.finish() {
                    p.fill_path(&path, FillRule::Winding, Color::rgba(20, 20, 20, 150));
                }
                p.push_clip(r);
                p.fill_rounded_rect(
                    r.inflate(-1.0),
                    CornerRadii::all(3.0),
                    Color::rgba(255, 255, 255, 70),
                );
                p.pop_clip();
            }
            Kind::Viewport => {
                cx.painter()
                    .fill_rect(r, Color::rgb(self.hue, 70, 255 - self.hue));
            }
            Kind::Picture { smooth } => {
                let q = if *smooth {
                    ImageQuality::Bilinear
                } else {
                    ImageQuality::Nearest
                };
                cx.painter().draw_image(&self.image, r, q);
            }
        }
    }

    fn paint_bounds(&self, rect: Rect) -> Rect {
        match self.kind {
            // State-dependent bounds (like a focus ring): a click grows them
            // without any geometry change.
            Kind::Blob { outset } => rect.inflate(if self.on { outset + 2.5 } else { outset }),
            _ => rect,
        }
    }

    fn on_pointer(&mut self, cx: &mut EventCtx<'_>, event: &diegetic::PointerEvent) {
        if let diegetic::PointerEventKind::Click(_) = event.kind {
            self.on = !self.on;
            cx.request_paint();
            cx.set_handled();
        }
    }

    fn on_status(&mut self, _cx: &mut EventCtx<'_>, _status: &StatusChange) {}

    fn accepts_pointer(&self) -> bool {
        !matches!(self.kind, Kind::Panel { .. } | Kind::Viewport)
    }

    fn scrolls_by_copy(&self) -> bool {
        matches!(self.kind, Kind::Viewport)
    }
}

#[derive(Clone, Debug)]
enum Op {
    Insert {
        parent: u8,
        kind: u8,
        rect: (i16, i16, u8, u8),
        hue: u8,
        param: u8,
    },
    Remove(u8),
    Move(u8, i8, i8),
    Resize(u8, u8, u8),
    Hover(u16, u16),
    Click(u16, u16),
    Leave,
    EditText(u8, u8),
    Visible(u8, bool),
    Enabled(u8, bool),
    ZIndex(u8, i8),
    Reorder(u8, u8, u8),
    Scroll(u8, i8, i8),
    OpenPopup(u16, u16, u8, u8, u8),
    ClosePopup,
    CanvasResize(u8, u8),
    Background(u8),
    /// Inserts a clipping panel holding a small unclipped panel holding a
    /// picture larger than the clip: moving the picture changes its texels
    /// while its clipped bounds stay the same.
    Nest(u8, u8),
    Nothing,
}

fn insert() -> impl Strategy<Value = Op> {
    (
        any::<u8>(),
        0u8..5,
        (-10i16..100, -10i16..80, 1u8..60, 1u8..40),
        any::<u8>(),
        any::<u8>(),
    )
        .prop_map(|(parent, kind, rect, hue, param)| Op::Insert {
            parent,
            kind,
            rect,
            hue,
            param,
        })
}

fn op() -> impl Strategy<Value = Op> {
    prop_oneof![
        4 => insert(),
        1 => (any::<u8>(), any::<u8>()).prop_map(|(i, hue)| Op::Nest(i, hue)),
        1 => any::<u8>().prop_map(Op::Remove),
        2 => (any::<u8>(), -12i8..12, -12i8..12).prop_map(|(i, x, y)| Op::Move(i, x, y)),
        1 => (any::<u8>(), 1u8..60, 1u8..40).prop_map(|(i, w, h)| Op::Resize(i, w, h)),
        3 => (0u16..400, 0u16..320).prop_map(|(x, y)| Op::Hover(x, y)),
        1 => (0u16..400, 0u16..320).prop_map(|(x, y)| Op::Click(x, y)),
        1 => Just(Op::Leave),
        2 => (any::<u8>(), any::<u8>()).prop_map(|(i, t)| Op::EditText(i, t)),
        1 => (any::<u8>(), any::<bool>()).prop_map(|(i, v)| Op::Visible(i, v)),
        1 => (any::<u8>(), any::<bool>()).prop_map(|(i, v)| Op::Enabled(i, v)),
        1 => (any::<u8>(), -2i8..3).prop_map(|(i, z)| Op::ZIndex(i, z)),
        1 => (any::<u8>(), any::<u8>(), any::<u8>()).prop_map(|(i, a, b)| Op::Reorder(i, a, b)),
        4 => (any::<u8>(), -8i8..8, -8i8..8).prop_map(|(i, x, y)| Op::Scroll(i, x, y)),
        1 => (0u16..400, 0u16..320, 8u8..50, 8u8..40, any::<u8>())
            .prop_map(|(x, y, w, h, hue)| Op::OpenPopup(x, y, w, h, hue)),
        1 => Just(Op::ClosePopup),
        1 => (40u8..110, 30u8..90).prop_map(|(w, h)| Op::CanvasResize(w, h)),
        1 => any::<u8>().prop_map(Op::Background),
        1 => Just(Op::Nothing),
    ]
}

/// Text on an arc, clickable (so hover and focus repaint it), its glyphs
/// overflowing the rect (cut by the painter's clip).
fn curved_label(hue: u8, param: u8) -> CurvedLabel {
    let arc = ArcPath::new(
        Vec2::new(20.0, 24.0 + f32::from(param % 8)),
        14.0 + f32::from(param % 16),
        -std::f32::consts::PI + f32::from(hue) * 0.01,
        if param.is_multiple_of(2) { 3.0 } else { -3.0 },
    );
    let options = PathTextOptions::default()
        .with_start_offset(StartOffset::Texels(f32::from(param % 5) * 1.25))
        .with_side(if param.is_multiple_of(3) {
            PathSide::Right
        } else {
            PathSide::Left
        });
    CurvedLabel::new(WORDS[param as usize % WORDS.len()], arc)
        .with_options(options)
        .with_font_size([8.0, 11.0, 14.5][param as usize % 3])
        .with_color(Color::rgba(hue, 220, 255 - hue, 230))
        .clickable()
}

const WORDS: &[&str] = &[
    "Go",
    "AVAWAY",
    "Settings",
    "Hi there, pilot",
    "Volume 11",
    "ÿé",
    "",
    // Shaped and bidirectional: joined Arabic, Hebrew with a number,
    // Latin ligatures, combining marks.
    "ابدأ اللعبة",
    "שלב 12 מתוך",
    "fine office",
    "e\u{301}a\u{308}",
];

/// Test-side model: which widgets exist (ids may go stale through removals).
struct World {
    ui: Ui,
    ids: Vec<WidgetId>,
}

impl World {
    /// Applies the `build` inserts, then adds an opaque viewport over a
    /// picture larger than it, to scroll.
    fn populate(&mut self, build: &[Op]) {
        for op in build {
            self.apply(op);
        }
        let seed = build.len() as u8;
        self.apply(&Op::Nest(seed.wrapping_mul(37), 2 * seed + 1));
    }

    /// A 100×80 UI whose root is a plain panel.
    fn new(copy: diegetic::ScrollCopy) -> Self {
        let mut ui = Ui::new(Size::new(100.0, 80.0));
        ui.set_scroll_copy(copy);
        let root = ui.set_root(W::new(
            Kind::Panel {
                radius: 0.0,
                clip: false,
            },
            30,
            Size::new(100.0, 80.0),
        ));
        Self {
            ui,
            ids: vec![root],
        }
    }

    fn live(&self, i: u8) -> Option<WidgetId> {
        let live: Vec<WidgetId> = self
            .ids
            .iter()
            .copied()
            .filter(|id| self.ui.contains(*id))
            .collect();
        if live.is_empty() {
            None
        } else {
            Some(live[i as usize % live.len()])
        }
    }

    /// Like `live`, but among widgets with at least `n` children when any
    /// (subtree-wide changes only show with descendants).
    fn live_parent(&self, i: u8, n: usize) -> Option<WidgetId> {
        let live: Vec<WidgetId> = self
            .ids
            .iter()
            .copied()
            .filter(|id| self.ui.contains(*id) && self.ui.children(*id).len() >= n)
            .collect();
        if live.is_empty() {
            self.live(i)
        } else {
            Some(live[i as usize % live.len()])
        }
    }

    fn add(&mut self, parent: WidgetId, rect: Rect, w: impl Widget) -> Option<WidgetId> {
        let index = self.ui.children(parent).len();
        if let Ok(mut h) = self.ui.widget_mut(parent)
            && let Some(pw) = h.downcast_mut::<W>()
        {
            pw.kids.resize(index, Rect::ZERO);
            pw.kids.push(rect);
        }
        let id = self.ui.add_child(parent, w).ok()?;
        self.ids.push(id);
        Some(id)
    }

    /// Edits the parent's rect for `id` (child rects live in the parent).
    fn edit_rect(&mut self, id: WidgetId, f: impl FnOnce(&mut Rect)) {
        let Some(parent) = self.ui.parent(id) else {
            return;
        };
        let Some(index) = self.ui.children(parent).iter().position(|c| *c == id) else {
            return;
        };
        if let Ok(mut h) = self.ui.widget_mut(parent)
            && let Some(w) = h.downcast_mut::<W>()
            && let Some(r) = w.kids.get_mut(index)
        {
            f(r);
        }
    }

    fn apply(&mut self, op: &Op) {
        let q = |v: i16| f32::from(v) * 0.75; // quarter-texel positions
        match op.clone() {
            Op::Insert {
                parent,
                kind,
                rect,
                hue,
                param,
            } => {
                let Some(parent) = self.live(parent) else {
                    return;
                };
                let r = Rect::new(
                    q(rect.0),
                    q(rect.1),
                    f32::from(rect.2),
                    f32::from(rect.3) * 0.5 + 1.0,
                );
                if kind == 4 {
                    self.add(parent, r, curved_label(hue, param));
                    return;
                }
                let kind = match kind {
                    0 if param % 3 == 2 => Kind::Viewport,
                    0 => Kind::Panel {
                        radius: f32::from(param % 12),
                        clip: param % 2 == 0,
                    },
                    1 => Kind::Text {
                        size: [8.0, 11.0, 14.5, 20.0][param as usize % 4],
                        text: WORDS[param as usize % WORDS.len()].to_string(),
                    },
                    2 => Kind::Blob {
                        outset: f32::from(param % 4) * 1.5,
                    },
                    _ => Kind::Picture {
                        smooth: param % 2 == 0,
                    },
                };
                self.add(parent, r, W::new(kind, hue, r.size()));
            }
            Op::Nest(i, hue) => {
                let Some(parent) = self.live(i) else {
                    return;
                };
                let outer = Rect::new(f32::from(hue % 40), f32::from(hue % 30), 30.0, 20.0);
                let clip = if hue % 2 == 1 {
                    Kind::Viewport
                } else {
                    Kind::Panel {
                        radius: 2.0,
                        clip: true,
                    }
                };
                let Some(a) = self.add(parent, outer, W::new(clip, hue, outer.size())) else {
                    return;
                };
                let small = Rect::new(10.0, 6.0, 8.0, 6.0);
                let plain = Kind::Panel {
                    radius: 0.0,
                    clip: false,
                };
                let Some(b) = self.add(a, small, W::new(plain, hue / 2, small.size())) else {
                    return;
                };
                let big = Rect::new(-16.0, -12.0, 50.0, 34.0);
                self.add(
                    b,
                    big,
                    W::new(Kind::Picture { smooth: true }, hue, big.size()),
                );
            }
            Op::Remove(i) => {
                if let Some(id) = self.live(i)
                    && self.ui.root() != Some(id)
                {
                    let _ = self.ui.remove(id);
                }
            }
            Op::Move(i, dx, dy) => {
                if let Some(id) = self.live(i) {
                    self.edit_rect(id, |r| {
                        *r = r.translate(Vec2::new(f32::from(dx) * 0.5, f32::from(dy) * 0.5))
                    });
                }
            }
            Op::Resize(i, w, h) => {
                if let Some(id) = self.live(i) {
                    self.edit_rect(id, |r| {
                        *r = Rect::new(r.min.x, r.min.y, f32::from(w), f32::from(h) * 0.75)
                    });
                }
            }
            Op::Hover(x, y) => {
                self.ui.pointer_event(
                    PointerId::MOUSE,
                    PointerInput::Move,
                    Vec2::new(f32::from(x) * 0.25, f32::from(y) * 0.25),
                );
            }
            Op::Click(x, y) => {
                let p = Vec2::new(f32::from(x) * 0.25, f32::from(y) * 0.25);
                self.ui
                    .pointer_event(PointerId::MOUSE, PointerInput::Move, p);
                self.ui.pointer_event(
                    PointerId::MOUSE,
                    PointerInput::Down(PointerButton::Primary),
                    p,
                );
                self.ui.pointer_event(
                    PointerId::MOUSE,
                    PointerInput::Up(PointerButton::Primary),
                    p,
                );
            }
            Op::Leave => {
                self.ui
                    .pointer_event(PointerId::MOUSE, PointerInput::Leave, Vec2::ZERO);
            }
            Op::EditText(i, t) => {
                if let Some(id) = self.live(i)
                    && let Ok(mut h) = self.ui.widget_mut(id)
                    && let Some(c) = h.downcast_mut::<CurvedLabel>()
                {
                    let mut s = c.text().to_string();
                    if t % 3 == 0 {
                        s.pop();
                    } else {
                        s.push(char::from(b'a' + t % 26));
                    }
                    c.set_text(&s);
                } else if let Some(id) = self.live(i)
                    && let Ok(mut h) = self.ui.widget_mut(id)
                    && let Some(w) = h.downcast_mut::<W>()
                    && let Some(text) = &mut w.text
                {
                    let mut s = text.text().to_string();
                    if t % 3 == 0 {
                        s.pop();
                    } else {
                        s.push(char::from(b'A' + t % 26));
                    }
                    text.set_text(&s);
                }
            }
            Op::Visible(i, v) => {
                if let Some(id) = self.live(i)
                    && let Ok(mut h) = self.ui.widget_mut(id)
                {
                    h.set_visible(v);
                }
            }
            Op::Enabled(i, v) => {
                if let Some(id) = self.live(i)
                    && let Ok(mut h) = self.ui.widget_mut(id)
                {
                    h.set_enabled(v);
                }
            }
            Op::ZIndex(i, z) => {
                if let Some(id) = self.live_parent(i, 1)
                    && let Ok(mut h) = self.ui.widget_mut(id)
                {
                    h.set_z_index(i32::from(z));
                }
            }
            Op::Reorder(i, a, b) => {
                if let Some(id) = self.live_parent(i, 2) {
                    let n = self.ui.children(id).len();
                    if n > 1 {
                        let (a, b) = (a as usize % n, b as usize % n);
                        // Keep each child's rect with it.
                        if let Ok(mut h) = self.ui.widget_mut(id)
                            && let Some(w) = h.downcast_mut::<W>()
                        {
                            w.kids.resize(n, Rect::ZERO);
                            let r = w.kids.remove(a);
                            w.kids.insert(b, r);
                        }
                        let _ = self.ui.move_child(id, a, b);
                    }
                }
            }
            Op::Scroll(i, x, y) => {
                // Half the scrolls go to an opaque viewport if there is one,
                // so scroll copies are common.
                let viewport = self.ids.iter().rev().copied().find(|&id| {
                    self.ui.contains(id)
                        && self
                            .ui
                            .widget::<W>(id)
                            .is_some_and(|w| matches!(w.kind, Kind::Viewport))
                });
                let target = if i & 1 == 1 {
                    viewport.or_else(|| self.live(i))
                } else {
                    self.live(i)
                };
                if let Some(id) = target
                    && let Ok(mut h) = self.ui.widget_mut(id)
                {
                    // Whole and fractional texels, and past the 30 × 20
                    // viewports `Nest` builds.
                    let x = f32::from(x) * if i & 0x60 == 0x60 { 1.5 } else { 1.0 };
                    let scale = if i & 0x90 == 0x90 { 9.0 } else { 1.0 };
                    h.set_scroll_offset(Vec2::new(x, f32::from(y)) * scale);
                }
            }
            Op::OpenPopup(x, y, w, h, hue) => {
                let anchor = Rect::new(f32::from(x) * 0.25, f32::from(y) * 0.25, 10.0, 6.0);
                let size = Size::new(f32::from(w), f32::from(h));
                let mut panel = W::new(
                    Kind::Panel {
                        radius: 4.0,
                        clip: false,
                    },
                    hue,
                    size,
                );
                panel.kids.push(Rect::new(2.0, 2.0, size.width - 4.0, 12.0));
                if let Ok(root) = self
                    .ui
                    .open_popup(None, panel, PopupOptions::anchored(anchor))
                {
                    self.ids.push(root);
                    let text = Kind::Text {
                        size: 11.0,
                        text: "Item".into(),
                    };
                    if let Ok(t) = self
                        .ui
                        .add_child(root, W::new(text, hue, Size::new(10.0, 10.0)))
                    {
                        self.ids.push(t);
                    }
                }
            }
            Op::ClosePopup => {
                self.ui.close_topmost_popup();
            }
            Op::CanvasResize(w, h) => {
                self.ui
                    .set_canvas_size(Size::new(f32::from(w), f32::from(h)));
            }
            Op::Background(c) => {
                self.ui
                    .set_background(Color::rgba(c, 40, 60, if c % 2 == 0 { 255 } else { 0 }));
            }
            Op::Nothing => {}
        }
    }
}

fn check(world: &mut World, previous: &[u8], step: usize) -> Result<(), TestCaseError> {
    let damage: Vec<PixelRect> = world.ui.render().to_vec();
    let mut reference = Canvas::default();
    world.ui.render_full_into(&mut reference);
    let canvas = world.ui.canvas();
    prop_assert_eq!(
        (canvas.width(), canvas.height()),
        (reference.width(), reference.height())
    );
    let (w, h) = (canvas.width(), canvas.height());
    let same_size = previous.len() == canvas.pixels().len();
    for y in 0..h {
        for x in 0..w {
            let i = ((y * w + x) * 4) as usize;
            let got = &canvas.pixels()[i..i + 4];
            let want = &reference.pixels()[i..i + 4];
            prop_assert!(
                got == want,
                "step {step}: texel ({x},{y}) incremental {got:?} != full {want:?}; damage {damage:?}"
            );
            if same_size && &previous[i..i + 4] != got {
                prop_assert!(
                    damage.iter().any(|r| r.contains(x, y)),
                    "step {step}: texel ({x},{y}) changed outside the damage {damage:?}"
                );
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 500,
        // Past failures are kept next to this file; by default proptest
        // would keep them in tests/proptest-regressions/, apart from it.
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::default()
    })]

    #[test]
    fn incremental_repaint_equals_full_repaint(
        build in proptest::collection::vec(insert(), 2..10),
        ops in proptest::collection::vec(op(), 1..24),
    ) {
        let mut world = World::new(diegetic::ScrollCopy::Canvas);
        let mut previous = Vec::new();
        check(&mut world, &previous, 0)?;
        previous.extend_from_slice(world.ui.canvas().pixels());
        world.populate(&build);
        for (step, op) in ops.iter().enumerate() {
            world.apply(op);
            check(&mut world, &previous, step + 1)?;
            previous.clear();
            previous.extend_from_slice(world.ui.canvas().pixels());
            // An unchanged state renders nothing.
            prop_assert!(world.ui.render().is_empty(), "step {}: second render not idle", step + 1);
        }
    }

    /// Under `ScrollCopy::Host`, the same edits: a host texture that makes
    /// each `Damage::moved` itself and copies `Damage::rects` from the canvas
    /// (which skipped the moves) is a full repaint after every step.
    #[test]
    fn host_texture_equals_full_repaint_under_host_scroll_copy(
        build in proptest::collection::vec(insert(), 2..10),
        ops in proptest::collection::vec(op(), 1..24),
    ) {
        let mut world = World::new(diegetic::ScrollCopy::Host);
        let mut texture = HostTexture::default();
        host_step(&mut world, &mut texture, 0)?;
        world.populate(&build);
        for (step, op) in ops.iter().enumerate() {
            world.apply(op);
            host_step(&mut world, &mut texture, step + 1)?;
        }
    }
}

/// One frame of a host under `ScrollCopy::Host`: render, bring `texture`
/// up to date, compare it with a full repaint.
fn host_step(
    world: &mut World,
    texture: &mut HostTexture,
    step: usize,
) -> Result<(), TestCaseError> {
    let damage = world.ui.render_damage();
    texture.apply(&damage, Upload::Rects);
    let rects = damage.rects().to_vec();
    let mut reference = Canvas::default();
    world.ui.render_full_into(&mut reference);
    prop_assert!(
        texture.pixels[..] == reference.pixels()[..],
        "step {step}: host texture != full repaint; rects {rects:?}"
    );
    Ok(())
}
