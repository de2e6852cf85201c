//! A round "master level" gauge with its caption curving over the dial: a
//! `CurvedLabel` on an arc, clickable through the hand rays like any widget
//! on the panel (its hit shape is the text band, not the rect).

use std::f32::consts::PI;

use diegetic::glam::Vec2;
use diegetic::render::{ArcPath, PathBuilder, PathTextOptions, StartOffset, Stroke, TextAnchor};
use diegetic::{BoxConstraints, Color, LayoutCtx, PaintCtx, Size, TextStyle, Widget};
use diegetic_widgets::{CurvedLabel, Theme};

/// The gauge's size, texels: as tall as a slider with its label.
pub const SIZE: Size = Size::new(170.0, 92.0);
/// The dial's centre in the gauge, texels from its top-left.
pub const CENTER: Vec2 = Vec2::new(85.0, 60.0);
/// The dial ring's radius, texels.
pub const RING: f32 = 30.0;
/// The caption's baseline radius, texels.
pub const CAPTION_RADIUS: f32 = 38.0;
/// The caption.
pub const CAPTION: &str = "MASTER";

/// The caption: centred over the top of the dial, upright, outside the ring.
pub fn caption(theme: &Theme) -> CurvedLabel {
    CurvedLabel::new(CAPTION, ArcPath::new(CENTER, CAPTION_RADIUS, -PI, PI))
        .with_options(
            PathTextOptions::default()
                .with_anchor(TextAnchor::Middle)
                .with_start_offset(StartOffset::Fraction(0.5))
                .with_letter_spacing(2.5),
        )
        .with_font_size(18.0)
        .with_theme(theme.clone())
        .with_size(SIZE)
        .clickable()
}

/// The dial: a ring, a needle at the level and the level in per cent. Its
/// child is the caption, laid over the whole gauge.
pub struct Gauge {
    level: f32,
    theme: Theme,
}

impl Gauge {
    /// A gauge showing `level` in `0..=1`.
    pub fn new(level: f32, theme: Theme) -> Self {
        Self { level, theme }
    }

    /// Sets the level (through `widget_mut`, which repaints the gauge).
    pub fn set_level(&mut self, level: f32) {
        self.level = level.clamp(0.0, 1.0);
    }
}

/// The needle's angle for a level: a 270° sweep with the gap at the bottom.
fn needle_angle(level: f32) -> f32 {
    (135.0 + 270.0 * level).to_radians()
}

impl Widget for Gauge {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        for c in cx.children() {
            cx.layout_child(c, BoxConstraints::tight(SIZE));
            cx.place_child(c, Vec2::ZERO);
        }
        bc.constrain(SIZE)
    }

    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let c = cx.rect().min + CENTER;
        let percent = format!("{:.0}", self.level * 100.0);
        let text = cx
            .text()
            .layout(&percent, &TextStyle::sized(16.0), f32::INFINITY);
        let p = cx.painter();
        p.fill_circle(c, RING, self.theme.surface);
        p.stroke_circle(c, RING, 2.0, self.theme.border);
        let mut arc = PathBuilder::new();
        let steps = 48;
        for i in 0..=steps {
            let a = needle_angle(self.level * i as f32 / steps as f32);
            let q = c + Vec2::from_angle(a) * (RING - 5.0);
            if i == 0 {
                arc.move_to(q.x, q.y);
            } else {
                arc.line_to(q.x, q.y);
            }
        }
        let stroke = Stroke {
            width: 4.0,
            ..Stroke::default()
        };
        if let Some(path) = arc.finish() {
            p.stroke_path(&path, &stroke, self.theme.accent);
        }
        let tip = c + Vec2::from_angle(needle_angle(self.level)) * (RING - 5.0);
        p.fill_circle(tip, 4.0, Color::WHITE);
        let size = text.size();
        p.draw_text(
            &text,
            c - Vec2::new(size.width, size.height) / 2.0,
            self.theme.text,
        );
    }
}
