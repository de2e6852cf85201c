//! `Label`: static text with wrapping, alignment, ellipsis, colour and size.

use std::sync::Arc;

use diegetic::render::{TextOverflow, TextWrap};
use diegetic::{
    AccessCtx, BoxConstraints, CachedText, Color, LayoutCtx, PaintCtx, Size, TextAlign, TextStyle,
    Widget,
};

use crate::Theme;

use super::visual;

/// A block of text. Wraps at word boundaries within the width it is given
/// (unless [`Label::single_line`]), aligned with [`Label::with_align`], and
/// optionally cut with "…" ([`Label::with_ellipsis`]). Not interactive: the
/// pointer falls through to what is behind it.
///
/// The label's size is its measured text (texels), clamped to the layout
/// constraints; text shorter than the rect is centred vertically.
///
/// ```
/// use diegetic::{Color, TextAlign};
/// use diegetic_widgets::Label;
///
/// let title = Label::new("MISSION LOG")
///     .with_size(30.0)
///     .with_color(Color::from_rgb_u32(0x39ff9c))
///     .with_align(TextAlign::Center);
/// assert_eq!(title.text(), "MISSION LOG");
/// ```
#[derive(Debug)]
pub struct Label {
    text: CachedText,
    theme: Arc<Theme>,
    size: Option<f32>,
    color: Option<Color>,
    align: TextAlign,
    wrap: bool,
    max_lines: Option<u32>,
    ellipsis: bool,
    enabled: bool,
}

impl Label {
    /// A label showing `text` in the default (dark) theme's body size and colour.
    pub fn new(text: impl Into<String>) -> Self {
        let mut l = Self {
            text: CachedText::new(text, TextStyle::default()),
            theme: Theme::shared_default(),
            size: None,
            color: None,
            align: TextAlign::Start,
            wrap: true,
            max_lines: None,
            ellipsis: false,
            enabled: true,
        };
        l.sync_style();
        l
    }

    /// Builder: the theme (body font size and text colour unless overridden).
    /// A [`Theme`], or an `Arc<Theme>` shared with other widgets.
    pub fn with_theme(mut self, theme: impl Into<Arc<Theme>>) -> Self {
        let theme = theme.into();
        self.theme = theme;
        self.sync_style();
        self
    }

    /// Builder: font size in texels (em height).
    pub fn with_size(mut self, size: f32) -> Self {
        self.size = Some(size);
        self.sync_style();
        self
    }

    /// Builder: text colour (instead of the theme's text colour).
    pub fn with_color(mut self, color: Color) -> Self {
        self.color = Some(color);
        self
    }

    /// Builder: horizontal alignment of the lines within the label's width.
    pub fn with_align(mut self, align: TextAlign) -> Self {
        self.align = align;
        self.sync_style();
        self
    }

    /// Builder: no word wrapping (explicit `'\n'` still breaks lines).
    pub fn single_line(mut self) -> Self {
        self.wrap = false;
        self.sync_style();
        self
    }

    /// Builder: keep at most `lines` lines (0 is treated as 1).
    pub fn with_max_lines(mut self, lines: u32) -> Self {
        self.max_lines = Some(lines.max(1));
        self.sync_style();
        self
    }

    /// Builder: end text that does not fit (the width for a single line, or
    /// [`Label::with_max_lines`]) with "…".
    pub fn with_ellipsis(mut self) -> Self {
        self.ellipsis = true;
        self.sync_style();
        self
    }

    /// Builder: enabled (default) or disabled (drawn in the theme's disabled colour).
    pub fn enabled(mut self, enabled: bool) -> Self {
        self.enabled = enabled;
        self
    }

    /// The text shown.
    pub fn text(&self) -> &str {
        self.text.text()
    }

    /// Replaces the text (change it through `Ui::widget_mut(id)?.downcast_mut::<Label>()`,
    /// which requests layout and paint).
    pub fn set_text(&mut self, text: &str) {
        self.text.set_text(text);
    }

    /// Replaces the font size in texels (em height); like
    /// [`Label::set_text`], change it through `Ui::widget_mut`.
    pub fn set_size(&mut self, size: f32) {
        self.size = Some(size);
        self.sync_style();
    }

    /// Replaces the text colour.
    pub fn set_color(&mut self, color: Color) {
        self.color = Some(color);
    }

    /// Enables or disables (dims) the label.
    pub fn set_enabled(&mut self, enabled: bool) {
        self.enabled = enabled;
    }

    /// Whether the label is enabled (its own flag).
    pub fn is_enabled(&self) -> bool {
        self.enabled
    }

    /// Whether the last layout had to cut the text (max lines or ellipsis).
    pub fn is_truncated(&self) -> bool {
        self.text.current_layout().is_some_and(|l| l.is_truncated())
    }

    fn sync_style(&mut self) {
        let style = TextStyle::sized(self.size.unwrap_or(self.theme.font_size))
            .with_align(self.align)
            .with_wrap(if self.wrap {
                TextWrap::Word
            } else {
                TextWrap::None
            })
            .with_max_lines(self.max_lines)
            .with_overflow(if self.ellipsis {
                TextOverflow::Ellipsis
            } else {
                TextOverflow::Clip
            });
        self.text.set_style(style);
    }

    /// The width text is laid out in: the rect width when it is bounded.
    fn wrap_width(width: f32) -> f32 {
        if width.is_finite() {
            width
        } else {
            f32::INFINITY
        }
    }
}

impl Widget for Label {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        let measured = visual::measure(cx, &mut self.text, Self::wrap_width(bc.max.width));
        bc.constrain(measured)
    }

    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let rect = cx.rect();
        let disabled = !self.enabled || cx.is_disabled();
        let color = match (disabled, self.color) {
            (true, _) => self.theme.disabled,
            (false, Some(c)) => c,
            (false, None) => self.theme.text,
        };
        let p = cx.painter();
        let layout = self
            .text
            .layout(p.text_system(), Self::wrap_width(rect.width()));
        let y = rect.min.y + ((rect.height() - layout.size().height) / 2.0).max(0.0);
        p.push_clip(rect);
        p.draw_text(layout, diegetic::glam::Vec2::new(rect.min.x, y), color);
        p.pop_clip();
    }

    fn accessibility_role(&self) -> diegetic::accesskit::Role {
        diegetic::accesskit::Role::Label
    }

    fn accessibility(&mut self, _cx: &mut AccessCtx<'_>, node: &mut diegetic::accesskit::Node) {
        // AccessKit wants a label's text content in `value`, not `label`.
        node.set_value(self.text.text());
        if !self.enabled {
            node.set_disabled();
        }
    }

    // Pointer-transparent (display only): a press on it reaches what lies below.
    fn accepts_pointer(&self) -> bool {
        false
    }
}
