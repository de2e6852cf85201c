//! `Ui::render` end to end: painter hookup, damage of hover / moves /
//! removals, paint bounds, idle frames, text measuring in layout.

use diegetic::glam::Vec2;
use diegetic::testing::Harness;
use diegetic::{
    BoxConstraints, CachedText, Canvas, Color, LayoutCtx, PaintCtx, PixelRect, Rect, Size,
    TextStyle, Ui, Widget,
};

/// A panel that places its children at fixed rects.
struct Panel {
    kids: Vec<Rect>,
}

impl Widget for Panel {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        for (i, c) in cx.children().into_iter().enumerate() {
            let r = self.kids.get(i).copied().unwrap_or(Rect::ZERO);
            cx.layout_child(c, BoxConstraints::tight(r.size()));
            cx.place_child(c, r.min);
        }
        bc.max
    }
    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let r = cx.rect();
        cx.painter().fill_rect(r, Color::rgb(10, 20, 30));
    }

    fn accepts_pointer(&self) -> bool {
        false
    }
}

/// A button: fill changes on hover; draws a ring 2 texels outside its rect.
struct Button {
    label: CachedText,
}

impl Widget for Button {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        let s = self.label.measure(cx.text(), bc.max.width);
        bc.constrain(Size::new(s.width + 8.0, s.height + 4.0))
    }
    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let r = cx.rect();
        let fill = if cx.is_hovered() {
            Color::rgb(200, 80, 40)
        } else {
            Color::rgb(60, 60, 90)
        };
        let layout = self.label.layout(cx.text(), r.width() - 8.0);
        let p = cx.painter();
        p.stroke_rounded_rect(r.inflate(2.0), 5.0, 1.0, Color::WHITE);
        p.fill_rounded_rect(r, 3.0, fill);
        p.draw_text(layout, r.min + Vec2::new(4.0, 2.0), Color::WHITE);
    }
    fn paint_bounds(&self, rect: Rect) -> Rect {
        rect.inflate(2.0)
    }
    fn accepts_pointer(&self) -> bool {
        true
    }
}

fn button(text: &str) -> Button {
    Button {
        label: CachedText::new(text, TextStyle::sized(12.0)),
    }
}

fn full(ui: &mut Ui) -> Canvas {
    let mut c = Canvas::default();
    ui.render_full_into(&mut c);
    c
}

#[test]
fn hover_damages_only_the_button_and_matches_a_full_repaint() {
    let mut ui = Ui::new(Size::new(120.0, 60.0));
    ui.set_background(Color::rgb(1, 2, 3));
    let root = ui.set_root(Panel {
        kids: vec![
            Rect::new(10.0, 10.0, 50.0, 20.0),
            Rect::new(70.0, 10.0, 40.0, 20.0),
        ],
    });
    let a = ui.add_child(root, button("Ok")).expect("child");
    ui.add_child(root, button("No")).expect("child");
    let mut h = Harness::from_ui(ui);
    assert_eq!(h.render(), vec![PixelRect::new(0, 0, 120, 60)]);
    assert!(h.render().is_empty(), "idle");
    h.hover_widget(diegetic::PointerId::MOUSE, a).expect("live");
    let d = h.render();
    assert_eq!(
        d,
        vec![PixelRect::new(8, 8, 54, 24)],
        "button bounds incl. ring"
    );
    let reference = full(h.ui_mut());
    assert_eq!(h.canvas().pixels(), reference.pixels());
    // The ring outside the rect was painted (paint_bounds widened the clip).
    assert_eq!(h.canvas().pixel(8, 20), Some([255, 255, 255, 255]));
}

#[test]
fn canvas_follows_the_ui_size() {
    let mut ui = Ui::new(Size::new(30.5, 20.0));
    ui.set_root(Panel { kids: vec![] });
    assert!(ui.canvas().is_empty(), "allocated at the first render");
    ui.render();
    assert_eq!((ui.canvas().width(), ui.canvas().height()), (31, 20));
    ui.set_canvas_size(Size::new(8.0, 9.0));
    assert_eq!(ui.render(), &[PixelRect::new(0, 0, 8, 9)]);
    assert_eq!(ui.canvas().pixel(7, 8), Some([10, 20, 30, 255]));
    ui.set_canvas_size(Size::new(0.0, 9.0));
    assert!(ui.render().is_empty());
    assert!(ui.canvas().is_empty());
}

/// A full-canvas fill that says it is opaque (`Widget::opaque_rect`);
/// `draw` off, it paints nothing while still saying so.
struct Shutter {
    draw: bool,
    opaque: bool,
}

impl Widget for Shutter {
    fn layout(&mut self, _cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        bc.max
    }
    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        if self.draw {
            let r = cx.rect();
            cx.painter().fill_rect(r, Color::rgb(200, 30, 40));
        }
    }
    fn opaque_rect(&self, rect: Rect) -> Option<Rect> {
        self.opaque.then_some(rect)
    }
}

/// The repaint does not clear under a widget that says it covers its rect
/// opaquely: one that then paints nothing leaves the old texels (what the
/// contract warns of), and one that does not say so gets the background.
#[test]
fn no_background_clear_under_an_opaque_widget() {
    let red = [200, 30, 40, 255];
    for opaque in [true, false] {
        let mut ui = Ui::new(Size::new(300.0, 300.0));
        ui.set_background(Color::rgb(0, 0, 255));
        let root = ui.set_root(Shutter { draw: true, opaque });
        ui.render();
        let at = |ui: &Ui| ui.canvas().pixels()[(150 * 300 + 150) * 4..][..4].to_vec();
        assert_eq!(at(&ui), red);
        {
            let mut w = ui.widget_mut(root).expect("root");
            w.downcast_mut::<Shutter>().expect("shutter").draw = false;
            w.request_paint();
        }
        let repainted = ui.render().to_vec();
        assert!(!repainted.is_empty(), "the widget was repainted");
        let want = if opaque { red } else { [0, 0, 255, 255] };
        assert_eq!(at(&ui), want, "opaque {opaque}");
    }
}
