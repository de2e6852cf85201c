//! `CurvedLabel`: text laid along a curve (a spline, an arc around a dial).

use std::sync::Arc;

use diegetic::glam::Vec2;
use diegetic::render::{PathTextLayout, PathTextOptions, TextPath};
use diegetic::{
    AccessCtx, Action, BoxConstraints, Color, EventCtx, LayoutCtx, PaintCtx, PointerEvent, Size,
    TextStyle, Widget,
};

use crate::Theme;

use super::press::Press;

/// Extra texels around the text's band that still count as a hit: kind to
/// jittery XR lasers, small enough not to steal clicks from neighbours.
const HIT_PAD: f32 = 2.0;

/// Text along a path, inside the widget's rect.
///
/// The path is given in **widget-local texels** (origin at the widget's
/// top-left, y down) through the [`TextPath`] trait: an
/// [`ArcPath`](diegetic::render::ArcPath) around a dial,
/// a `diegetic::spline::Spline<Vec2>`, or any curve of your own. The glyphs
/// follow it with SVG `textPath` semantics ([`PathTextOptions`]: offset,
/// anchor, stretch, side, spacing), drawn from outlines so they stay crisp
/// at every angle. Drawing is clipped to the rect.
///
/// By default a label is not interactive. [`CurvedLabel::clickable`] makes it
/// a target: its hit shape is the band the text occupies along the path (the
/// glyphs' advance cells from descent to ascent, plus 2 texels), not the
/// rect, so a curved caption over a dial does not block the dial's centre.
/// A press released inside the band emits [`Action::Clicked`], as does
/// activation when focused.
///
/// Accessibility: like [`Label`](crate::Label), a plain curved label is role
/// `Label` with its text as the value (AccessKit reads a label's text from its
/// value). A clickable one is role `Button`, named by its text, with the click
/// action. A clickable label with no text takes no focus and no pointer: a
/// keyboard or screen-reader user never lands on an invisible, nameless stop.
///
/// Size: [`CurvedLabel::with_size`], or else the extent of the text's ink
/// from the widget's origin, clamped to the constraints.
///
/// ```
/// use diegetic::glam::Vec2;
/// use diegetic::render::{ArcPath, PathTextOptions, StartOffset, TextAnchor};
/// use diegetic::testing::Harness;
/// use diegetic::{Action, Size};
/// use diegetic_widgets::CurvedLabel;
///
/// // Centred across the top of a dial of radius 60 in a 160 × 100 rect.
/// let arc = ArcPath::new(Vec2::new(80.0, 80.0), 60.0, -std::f32::consts::PI, std::f32::consts::PI);
/// let label = CurvedLabel::new("THROTTLE", arc)
///     .with_options(
///         PathTextOptions::default()
///             .with_anchor(TextAnchor::Middle)
///             .with_start_offset(StartOffset::Fraction(0.5)),
///     )
///     .with_size(Size::new(160.0, 100.0))
///     .clickable();
/// let mut h = Harness::new(Size::new(160.0, 100.0), label);
/// // The top of the arc is text; the dial's centre is not.
/// h.click_at(Vec2::new(80.0, 14.0));
/// assert_eq!(h.pop_action().map(|a| a.action), Some(Action::Clicked));
/// assert_eq!(h.ui().hit_test(Vec2::new(80.0, 70.0)), None);
/// ```
pub struct CurvedLabel {
    text: String,
    path: Arc<dyn TextPath + Send + Sync>,
    options: PathTextOptions,
    theme: Arc<Theme>,
    font_size: Option<f32>,
    color: Option<Color>,
    size: Option<Size>,
    clickable: bool,
    enabled: bool,
    press: Press,
    /// Laid out in widget-local texels; `None` after any change.
    layout: Option<PathTextLayout>,
}

/// Every field but the path, which is any `TextPath`.
impl std::fmt::Debug for CurvedLabel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CurvedLabel")
            .field("text", &self.text)
            .field("options", &self.options)
            .field("theme", &self.theme)
            .field("font_size", &self.font_size)
            .field("color", &self.color)
            .field("size", &self.size)
            .field("clickable", &self.clickable)
            .field("enabled", &self.enabled)
            .field("press", &self.press)
            .field("layout", &self.layout)
            .finish_non_exhaustive()
    }
}

impl CurvedLabel {
    /// A label showing `text` along `path` (widget-local texels), in the
    /// default theme's body size and colour.
    pub fn new(text: impl Into<String>, path: impl TextPath + Send + Sync + 'static) -> Self {
        Self {
            text: text.into(),
            path: Arc::new(path),
            options: PathTextOptions::default(),
            theme: Theme::shared_default(),
            font_size: None,
            color: None,
            size: None,
            clickable: false,
            enabled: true,
            press: Press::default(),
            layout: None,
        }
    }

    /// Builder: how the text follows the path (offset, anchor, method, side, spacing).
    pub fn with_options(mut self, options: PathTextOptions) -> Self {
        self.options = options;
        self
    }

    /// Builder: the theme (font size and colours unless overridden).
    /// A [`Theme`], or an `Arc<Theme>` shared with other widgets.
    pub fn with_theme(mut self, theme: impl Into<Arc<Theme>>) -> Self {
        let theme = theme.into();
        self.theme = theme;
        self
    }

    /// Builder: font size in texels.
    pub fn with_font_size(mut self, size: f32) -> Self {
        self.font_size = Some(size);
        self
    }

    /// Builder: text colour (instead of the theme's).
    pub fn with_color(mut self, color: Color) -> Self {
        self.color = Some(color);
        self
    }

    /// Builder: the preferred size, texels (default: the text's ink extent).
    pub fn with_size(mut self, size: Size) -> Self {
        self.size = Some(size);
        self
    }

    /// Builder: takes pointer hits on its text band and focus, and emits
    /// [`Action::Clicked`].
    pub fn clickable(mut self) -> Self {
        self.clickable = true;
        self
    }

    /// Builder: enabled (default) or disabled (drawn in the theme's disabled colour).
    pub fn enabled(mut self, enabled: bool) -> Self {
        self.enabled = enabled;
        self
    }

    /// The text shown.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// Replaces the text (through `Ui::widget_mut(id)?.downcast_mut::<CurvedLabel>()`,
    /// which requests layout and paint).
    pub fn set_text(&mut self, text: &str) {
        if self.text != text {
            self.text.clear();
            self.text.push_str(text);
            self.layout = None;
        }
    }

    /// Replaces the path (widget-local texels).
    pub fn set_path(&mut self, path: impl TextPath + Send + Sync + 'static) {
        self.path = Arc::new(path);
        self.layout = None;
    }

    /// Replaces the options.
    pub fn set_options(&mut self, options: PathTextOptions) {
        if self.options != options {
            self.options = options;
            self.layout = None;
        }
    }

    /// Replaces the text colour.
    pub fn set_color(&mut self, color: Color) {
        self.color = Some(color);
    }

    /// Enables or disables the label.
    pub fn set_enabled(&mut self, enabled: bool) {
        self.enabled = enabled;
        if !enabled {
            self.press.clear();
        }
    }

    /// The current layout in widget-local texels (after the first layout pass).
    pub fn path_layout(&self) -> Option<&PathTextLayout> {
        self.layout.as_ref()
    }

    fn style(&self) -> TextStyle {
        TextStyle::sized(self.font_size.unwrap_or(self.theme.font_size))
    }

    fn ensure_layout(&mut self, text: &diegetic::TextSystem) -> &PathTextLayout {
        if self.layout.is_none() {
            let style = self.style();
            self.layout = Some(text.layout_on_path(&self.text, &style, &*self.path, &self.options));
        }
        self.layout.get_or_insert_with(PathTextLayout::empty)
    }

    fn usable(&self) -> bool {
        self.clickable && self.enabled && !self.text.is_empty()
    }
}

impl Widget for CurvedLabel {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        let preferred = self.size;
        let ink = self.ensure_layout(cx.text()).ink_bounds();
        let size = preferred.unwrap_or(Size::new(ink.max.x.max(0.0), ink.max.y.max(0.0)));
        bc.constrain(size)
    }

    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let rect = cx.rect();
        let color = match (!self.enabled || cx.is_disabled(), self.color) {
            (true, _) => self.theme.disabled,
            (false, _) if self.usable() && (cx.is_hovered() || cx.is_focused()) => {
                self.theme.accent
            }
            (false, Some(c)) => c,
            (false, None) => self.theme.text,
        };
        let p = cx.painter();
        let layout = self.ensure_layout(p.text_system());
        p.push_clip(rect);
        p.draw_text_on_path(layout, rect.min, color);
        p.pop_clip();
    }

    fn on_pointer(&mut self, cx: &mut EventCtx<'_>, event: &PointerEvent) {
        if !self.usable() {
            return;
        }
        let local = event.local;
        let inside = self
            .layout
            .as_ref()
            .is_some_and(|l| l.band_contains(local, HIT_PAD));
        if self.press.on_pointer(cx, event, inside) {
            cx.emit(Action::Clicked);
        }
    }

    fn on_activate(&mut self, cx: &mut EventCtx<'_>) {
        if self.usable() {
            cx.emit(Action::Clicked);
            cx.set_handled();
        }
    }

    fn accepts_pointer(&self) -> bool {
        self.usable()
    }

    fn accepts_focus(&self) -> bool {
        self.usable()
    }

    fn hit_shape_contains(&self, local: Vec2, _size: Size) -> bool {
        self.layout
            .as_ref()
            .is_some_and(|l| l.band_contains(local, HIT_PAD))
    }

    fn accessibility_role(&self) -> diegetic::accesskit::Role {
        if self.clickable {
            diegetic::accesskit::Role::Button
        } else {
            diegetic::accesskit::Role::Label
        }
    }

    fn accessibility(&mut self, _cx: &mut AccessCtx<'_>, node: &mut diegetic::accesskit::Node) {
        if self.clickable {
            node.set_label(self.text.as_str());
        } else {
            node.set_value(self.text.as_str());
        }
        if self.usable() {
            node.add_action(diegetic::accesskit::Action::Click);
        }
        if !self.enabled {
            node.set_disabled();
        }
    }
}
