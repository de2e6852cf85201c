//! Golden images of a small real UI rendered through `Ui::render`: a cockpit
//! panel with a title, buttons, a wrapped label, a gauge, a checkbox and an
//! open dropdown list (a popup on the same canvas). The second scene is an
//! incremental frame after hovering a button and opening the list.
//!
//! Bless with `DIEGETIC_BLESS=1 cargo test --workspace` (see
//! `diegetic::testing::golden`).

use diegetic::glam::Vec2;
use diegetic::render::TextWrap;
use diegetic::testing::Harness;
use diegetic::testing::golden::assert_golden;
use diegetic::{
    BoxConstraints, CachedText, Canvas, Color, EventCtx, LayoutCtx, PaintCtx, PointerEvent,
    PointerEventKind, PopupOptions, Rect, Size, TextAlign, TextStyle, Ui, Widget,
};

/// The committed reference PNG `tests/golden/<name>.png`.
fn golden(name: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("tests/golden/{name}.png"))
}

const PANEL: u32 = 0x17202a;
const EDGE: u32 = 0x3a4a5c;
const ACCENT: u32 = 0x3ddc97;
const TEXT: u32 = 0xe6edf3;
const DIM: u32 = 0x8b98a5;

/// Places children at fixed local rects and paints a rounded panel.
struct Panel {
    kids: Vec<Rect>,
    size: Size,
}

impl Widget for Panel {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        for (i, c) in cx.children().into_iter().enumerate() {
            let r = self.kids.get(i).copied().unwrap_or(Rect::ZERO);
            cx.layout_child(c, BoxConstraints::tight(r.size()));
            cx.place_child(c, r.min);
        }
        bc.constrain(self.size)
    }
    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let r = cx.rect();
        let p = cx.painter();
        p.fill_rounded_rect(r, 8.0, Color::from_rgb_u32(PANEL));
        p.stroke_rounded_rect(r, 8.0, 1.0, Color::from_rgb_u32(EDGE));
    }

    fn accepts_pointer(&self) -> bool {
        false
    }
}

struct Label {
    text: CachedText,
    color: u32,
}

impl Label {
    fn new(text: &str, style: TextStyle, color: u32) -> Self {
        Self {
            text: CachedText::new(text, style),
            color,
        }
    }
}

impl Widget for Label {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        let s = self.text.measure(cx.text(), bc.max.width);
        bc.constrain(s)
    }
    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let r = cx.rect();
        let layout = self.text.layout(cx.text(), r.width());
        cx.painter()
            .draw_text(layout, r.min, Color::from_rgb_u32(self.color));
    }

    fn accepts_pointer(&self) -> bool {
        false
    }
}

/// A button; when it is a dropdown, a click opens its list as a popup.
struct Button {
    text: CachedText,
    items: &'static [&'static str],
}

impl Button {
    fn new(text: &str) -> Self {
        Self {
            text: CachedText::new(text, TextStyle::sized(13.0).with_align(TextAlign::Center)),
            items: &[],
        }
    }
}

impl Widget for Button {
    fn layout(&mut self, _cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        bc.max
    }
    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let r = cx.rect();
        let (bg, edge) = match (cx.is_hovered(), cx.is_active()) {
            (_, true) => (0x24594a, ACCENT),
            (true, _) => (0x2c3e50, ACCENT),
            _ => (0x1f2b38, EDGE),
        };
        // Leave room for the chevron on dropdowns.
        let room = if self.items.is_empty() { 0.0 } else { 18.0 };
        let layout = self.text.layout(cx.text(), r.width() - room);
        let y = r.min.y + (r.height() - layout.size().height) / 2.0;
        let p = cx.painter();
        p.fill_rounded_rect(r, 5.0, Color::from_rgb_u32(bg));
        p.stroke_rounded_rect(r, 5.0, 1.0, Color::from_rgb_u32(edge));
        p.draw_text(layout, Vec2::new(r.min.x, y), Color::from_rgb_u32(TEXT));
        if !self.items.is_empty() {
            // A chevron drawn as a path.
            let c = Vec2::new(r.max.x - 12.0, r.center().y);
            let mut pb = diegetic::render::PathBuilder::new();
            pb.move_to(c.x - 4.0, c.y - 2.0);
            pb.line_to(c.x + 4.0, c.y - 2.0);
            pb.line_to(c.x, c.y + 3.0);
            pb.close();
            if let Some(path) = pb.finish() {
                p.fill_path(
                    &path,
                    diegetic::render::FillRule::Winding,
                    Color::from_rgb_u32(ACCENT),
                );
            }
        }
    }
    fn on_pointer(&mut self, cx: &mut EventCtx<'_>, event: &PointerEvent) {
        if let PointerEventKind::Click(_) = event.kind
            && !self.items.is_empty()
        {
            let list = List::new(self.items);
            cx.open_popup(
                list,
                PopupOptions::anchored(cx.rect()).matching_anchor_width(),
            );
            cx.set_active(true);
            cx.set_handled();
        }
    }
    fn accepts_pointer(&self) -> bool {
        true
    }
}

/// A dropdown's list: one row per item, the second highlighted.
struct List {
    rows: Vec<CachedText>,
}

impl List {
    fn new(items: &[&str]) -> Self {
        Self {
            rows: items
                .iter()
                .map(|i| CachedText::new(*i, TextStyle::sized(13.0)))
                .collect(),
        }
    }
}

impl Widget for List {
    fn layout(&mut self, _cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        bc.constrain(Size::new(0.0, self.rows.len() as f32 * 22.0 + 6.0))
    }
    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let r = cx.rect();
        cx.painter().fill_rounded_rect(
            r.translate(Vec2::new(0.0, 2.0)),
            6.0,
            Color::rgba(0, 0, 0, 90),
        );
        cx.painter()
            .fill_rounded_rect(r, 6.0, Color::from_rgb_u32(0x22303e));
        cx.painter()
            .stroke_rounded_rect(r, 6.0, 1.0, Color::from_rgb_u32(ACCENT));
        for (i, row) in self.rows.iter_mut().enumerate() {
            let y = r.min.y + 3.0 + i as f32 * 22.0;
            let layout = row.layout(cx.painter().text_system(), r.width() - 16.0);
            let p = cx.painter();
            if i == 1 {
                p.fill_rect(
                    Rect::new(r.min.x + 3.0, y, r.width() - 6.0, 22.0),
                    Color::from_rgb_u32(0x2f6b57),
                );
            }
            p.draw_text(
                layout,
                Vec2::new(r.min.x + 8.0, y + 3.0),
                Color::from_rgb_u32(TEXT),
            );
        }
    }
    fn accepts_pointer(&self) -> bool {
        true
    }
}

/// A horizontal gauge with a rounded fill and a circular knob.
struct Gauge(f32);

impl Widget for Gauge {
    fn layout(&mut self, _cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        bc.max
    }
    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let r = cx.rect();
        let track = Rect::new(r.min.x, r.center().y - 3.0, r.width(), 6.0);
        let x = r.min.x + r.width() * self.0;
        let p = cx.painter();
        p.fill_rounded_rect(track, 3.0, Color::from_rgb_u32(0x2b3a48));
        p.fill_rounded_rect(
            Rect::new(track.min.x, track.min.y, x - track.min.x, 6.0),
            3.0,
            Color::from_rgb_u32(ACCENT),
        );
        p.fill_circle(Vec2::new(x, r.center().y), 7.0, Color::from_rgb_u32(TEXT));
    }

    fn accepts_pointer(&self) -> bool {
        false
    }
}

/// A checked checkbox.
struct Check;

impl Widget for Check {
    fn layout(&mut self, _cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        bc.max
    }
    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let r = cx.rect();
        let p = cx.painter();
        p.fill_rounded_rect(r, 3.0, Color::from_rgb_u32(ACCENT));
        let mut pb = diegetic::render::PathBuilder::new();
        pb.move_to(r.min.x + 3.5, r.center().y);
        pb.line_to(r.min.x + 6.5, r.max.y - 4.0);
        pb.line_to(r.max.x - 3.0, r.min.y + 4.0);
        if let Some(path) = pb.finish() {
            let stroke = diegetic::render::Stroke {
                width: 2.0,
                ..Default::default()
            };
            p.stroke_path(&path, &stroke, Color::from_rgb_u32(PANEL));
        }
    }

    fn accepts_pointer(&self) -> bool {
        false
    }
}

fn scene() -> (Harness, diegetic::WidgetId, diegetic::WidgetId) {
    let mut ui = Ui::new(Size::new(240.0, 180.0));
    ui.set_background(Color::from_rgb_u32(0x0b1016));
    let root = ui.set_root(Panel {
        size: Size::new(240.0, 180.0),
        kids: vec![Rect::new(8.0, 8.0, 224.0, 164.0)],
    });
    let panel = ui
        .add_child(
            root,
            Panel {
                size: Size::ZERO,
                kids: vec![
                    Rect::new(12.0, 10.0, 200.0, 20.0),
                    Rect::new(12.0, 36.0, 200.0, 34.0),
                    Rect::new(12.0, 78.0, 96.0, 26.0),
                    Rect::new(116.0, 78.0, 96.0, 26.0),
                    Rect::new(12.0, 114.0, 150.0, 16.0),
                    Rect::new(176.0, 113.0, 18.0, 18.0),
                    Rect::new(12.0, 136.0, 200.0, 16.0),
                ],
            },
        )
        .expect("panel");
    ui.add_child(
        panel,
        Label::new("FLIGHT SYSTEMS", TextStyle::sized(16.0), ACCENT),
    )
    .expect("title");
    ui.add_child(
        panel,
        Label::new(
            "Avionics nominal. Yaw trim AV-7 engaged; Tokyo waypoint ahead.",
            TextStyle::sized(11.0).with_wrap(TextWrap::Word),
            DIM,
        ),
    )
    .expect("label");
    let engage = ui.add_child(panel, Button::new("Engage")).expect("button");
    let mut mode = Button::new("Mode: Auto");
    mode.items = &["Manual", "Auto", "Hold"];
    let mode = ui.add_child(panel, mode).expect("dropdown");
    ui.add_child(panel, Gauge(0.62)).expect("gauge");
    ui.add_child(panel, Check).expect("check");
    ui.add_child(
        panel,
        Label::new(
            "Thrust 62 %",
            TextStyle::sized(11.0).with_align(TextAlign::End),
            TEXT,
        ),
    )
    .expect("caption");
    (Harness::from_ui(ui), engage, mode)
}

fn reference(h: &mut Harness) -> Canvas {
    let mut c = Canvas::default();
    h.ui_mut().render_full_into(&mut c);
    c
}

#[test]
fn cockpit_panel() {
    let (mut h, _, _) = scene();
    h.render();
    assert_golden(h.canvas(), golden("ui_panel"));
}

#[test]
fn cockpit_panel_hover_and_open_dropdown_incrementally() {
    let (mut h, engage, mode) = scene();
    h.render();
    h.click_widget(mode).expect("dropdown");
    h.hover_widget(diegetic::PointerId::LEFT_HAND, engage)
        .expect("button");
    let damage = h.render();
    assert!(!damage.is_empty());
    let area: u64 = damage.iter().map(|r| r.area()).sum();
    assert!(area < 240 * 180 / 2, "only the changed parts: {damage:?}");
    let full = reference(&mut h);
    assert_eq!(h.canvas().pixels(), full.pixels(), "incremental == full");
    assert_golden(h.canvas(), golden("ui_panel_open"));
}
