//! `Button`: a push button with text and an optional image.

use std::sync::Arc;

use super::press::Press;
use diegetic::glam::Vec2;
use diegetic::{
    AccessCtx, Action, AnimCtx, BoxConstraints, CachedText, EventCtx, ImageQuality, LayoutCtx,
    PaintCtx, PointerEvent, PointerEventKind, Rect, Size, StatusChange, TextStyle, Widget,
};

use crate::Theme;

use super::image::{ImageFit, fit_rect};
use super::visual::{self, Fade, Look};

/// A push button showing text and, optionally, an image left of it.
///
/// Emits [`Action::Clicked`] when a primary press that started on the button
/// is released over it (moving off and back on while held still counts, so
/// shaky XR lasers click reliably), and on activation of the focused button
/// (Enter, Space, gamepad confirm via `Ui::activate_focused`). Releasing
/// elsewhere does nothing.
///
/// Size: text (and image) plus the theme's padding, at least the theme's
/// `control_height` tall, clamped to the constraints. Lengths in texels.
///
/// ```
/// use diegetic::testing::Harness;
/// use diegetic::{Action, Size};
/// use diegetic_widgets::Button;
///
/// let mut h = Harness::new(Size::new(200.0, 60.0), Button::new("Start"));
/// let button = h.root().expect("root");
/// h.click_widget(button).expect("live");
/// assert_eq!(h.pop_action().map(|a| a.action), Some(Action::Clicked));
/// ```
#[derive(Debug)]
pub struct Button {
    label: CachedText,
    image: Option<Arc<diegetic::ImageData>>,
    image_size: Option<f32>,
    image_quality: ImageQuality,
    theme: Arc<Theme>,
    enabled: bool,
    /// Accessible name replacing the text (e.g. for an image-only button).
    access_label: Option<Box<str>>,
    /// The pointer whose press may turn into a click.
    press: Press,
    /// Hover / press colour transition.
    fade: Fade,
}

impl Button {
    /// A button labelled `text`, in the default (dark) theme.
    pub fn new(text: impl Into<String>) -> Self {
        let theme = Theme::shared_default();
        Self {
            label: CachedText::new(text, TextStyle::sized(theme.font_size)),
            image: None,
            image_size: None,
            image_quality: ImageQuality::Bilinear,
            theme,
            enabled: true,
            access_label: None,
            press: Press::default(),
            fade: Fade::default(),
        }
    }

    /// Builder: the theme.
    /// A [`Theme`], or an `Arc<Theme>` shared with other widgets.
    pub fn with_theme(mut self, theme: impl Into<Arc<Theme>>) -> Self {
        let theme = theme.into();
        self.label.set_style(TextStyle::sized(theme.font_size));
        self.theme = theme;
        self
    }

    /// Builder: an image (icon) shown left of the text, scaled to fit a square
    /// of [`Button::with_image_size`] texels (default: 1.3 × the font size).
    pub fn with_image(mut self, image: impl Into<Arc<diegetic::ImageData>>) -> Self {
        self.image = Some(image.into());
        self
    }

    /// Builder: the side of the image's square, texels.
    pub fn with_image_size(mut self, side: f32) -> Self {
        self.image_size = Some(side);
        self
    }

    /// Builder: how the image is sampled when scaled (default bilinear;
    /// [`ImageQuality::Nearest`] keeps pixel-art icons crisp).
    pub fn with_image_quality(mut self, quality: ImageQuality) -> Self {
        self.image_quality = quality;
        self
    }

    /// Builder: the accessible name (what a screen reader announces), when
    /// the text is not enough (default: the text).
    pub fn with_label(mut self, label: &str) -> Self {
        self.access_label = Some(label.into());
        self
    }

    /// Builder: enabled (default) or disabled.
    pub fn enabled(mut self, enabled: bool) -> Self {
        self.enabled = enabled;
        self
    }

    /// The label text.
    pub fn text(&self) -> &str {
        self.label.text()
    }

    /// Replaces the label text (through `downcast_mut`, which relays out).
    pub fn set_text(&mut self, text: &str) {
        self.label.set_text(text);
    }

    /// Replaces or removes the image.
    pub fn set_image(&mut self, image: Option<Arc<diegetic::ImageData>>) {
        self.image = image;
    }

    /// Enables or disables the button. A disabled button is not hit, not
    /// focusable, and ignores keys and activation; a press in progress is dropped.
    pub fn set_enabled(&mut self, enabled: bool) {
        self.enabled = enabled;
        if !enabled {
            self.press.clear();
        }
        // Enabling or disabling changes the look at once.
        self.fade = Fade::default();
    }

    /// Whether the button is enabled (its own flag; an ancestor may still be
    /// disabled through the tree).
    pub fn is_enabled(&self) -> bool {
        self.enabled
    }

    fn image_side(&self) -> f32 {
        match &self.image {
            Some(_) => self
                .image_size
                .unwrap_or(self.theme.font_size * 1.3)
                .max(0.0),
            None => 0.0,
        }
    }

    fn gap(&self) -> f32 {
        if self.image.is_some() && !self.label.text().is_empty() {
            (self.theme.padding * 0.7).round()
        } else {
            0.0
        }
    }

    fn radius(&self) -> f32 {
        self.theme.radius
    }

    /// Points the colour fade at the look the button now has; `pressed`
    /// says whether a press continues after this event.
    fn retarget(&mut self, cx: &mut EventCtx<'_>, pressed: bool) {
        let hovered = self.enabled && cx.is_hovered();
        let next = Look {
            hovered,
            pressed: hovered && pressed,
            focused: false,
            disabled: !self.enabled,
        };
        if self.fade.retarget(next, &self.theme, cx.motion()) {
            cx.request_anim_frame();
        }
    }

    /// Whether the hover / press colour fade is still running (it runs only
    /// with [`Motion::Animated`](diegetic::Motion::Animated), for
    /// [`FADE_SECONDS`](crate::controls::FADE_SECONDS)).
    pub fn is_fading(&self) -> bool {
        self.fade.is_running()
    }
}

impl Widget for Button {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        let text = if self.label.text().is_empty() {
            Size::ZERO
        } else {
            visual::measure(cx, &mut self.label, f32::INFINITY)
        };
        let side = self.image_side();
        let ring = visual::ring_space(&self.theme);
        let pad = self.theme.padding;
        let content_w = side + self.gap() + text.width;
        let content_h = side.max(text.height);
        let w = (content_w + 2.0 * (pad * 1.6 + ring)).ceil();
        let h = (content_h + 2.0 * (pad * 0.6 + ring))
            .max(self.theme.control_height)
            .ceil();
        bc.constrain(Size::new(w, h))
    }

    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let look = Look::of(cx, self.enabled);
        let rect = cx.rect();
        let body = visual::inset(rect, visual::ring_space(&self.theme));
        let side = self.image_side();
        let gap = self.gap();
        let theme = &self.theme;
        let colors = self.fade.colors(look, theme);
        let p = cx.painter();
        visual::body(p, body, colors, theme);
        // Centre image + text as one row inside the body; a pressed button
        // sinks by one texel.
        let sink = if look.pressed { 1.0 } else { 0.0 };
        let text_size = if self.label.text().is_empty() {
            Size::ZERO
        } else {
            self.label.measure(p.text_system(), f32::INFINITY)
        };
        let row_w = side + gap + text_size.width;
        let x0 = (body.center().x - row_w / 2.0).round();
        let cy = body.center().y + sink;
        p.push_clip(body);
        if let Some(img) = &self.image {
            let square = Rect::new(x0, (cy - side / 2.0).round(), side, side);
            let dest = fit_rect(img.width(), img.height(), square, ImageFit::Contain);
            let opacity = if look.disabled { 0.4 } else { 1.0 };
            p.draw_image_with_opacity(img, dest, self.image_quality, opacity);
        }
        if text_size.width > 0.0 {
            let text_rect = Rect::from_min_max(
                Vec2::new(x0 + side + gap, body.min.y + sink),
                Vec2::new(body.max.x, body.max.y + sink),
            );
            visual::text_left(
                p,
                &mut self.label,
                text_rect.min.x,
                text_rect,
                look.text(theme),
            );
        }
        p.pop_clip();
        if look.focused {
            visual::focus_ring(p, rect, self.radius(), theme);
        }
    }

    fn on_pointer(&mut self, cx: &mut EventCtx<'_>, event: &PointerEvent) {
        if !self.enabled {
            return;
        }
        let size = cx.size();
        let inside = Rect::from_origin_size(Vec2::ZERO, size).contains(event.local)
            && self.hit_shape_contains(event.local, size);
        let clicked = self.press.on_pointer(cx, event, inside);
        match event.kind {
            PointerEventKind::Down(_) => self.retarget(cx, cx.is_pressed()),
            // The core ends the press after this handler.
            PointerEventKind::Up(_) | PointerEventKind::Cancel => self.retarget(cx, false),
            _ => {}
        }
        if clicked {
            cx.emit(Action::Clicked);
        }
    }

    fn on_status(&mut self, cx: &mut EventCtx<'_>, status: &StatusChange) {
        if let StatusChange::Hovered { .. } = status {
            self.retarget(cx, cx.is_pressed());
        }
    }

    fn on_anim_frame(&mut self, cx: &mut AnimCtx<'_>, dt: f32) {
        if !self.fade.is_running() {
            return;
        }
        if self.fade.advance(dt, cx.motion()) {
            cx.request_anim_frame();
        }
        cx.request_paint();
    }

    fn on_activate(&mut self, cx: &mut EventCtx<'_>) {
        if self.enabled {
            cx.emit(Action::Clicked);
            cx.set_handled();
        }
    }

    fn accepts_pointer(&self) -> bool {
        self.enabled
    }

    fn accepts_focus(&self) -> bool {
        self.enabled
    }

    fn hit_shape_contains(&self, local: Vec2, size: Size) -> bool {
        diegetic::widget::rounded_rect_contains(local, size, self.radius())
    }

    fn accessibility_role(&self) -> diegetic::accesskit::Role {
        diegetic::accesskit::Role::Button
    }

    fn accessibility(&mut self, _cx: &mut AccessCtx<'_>, node: &mut diegetic::accesskit::Node) {
        node.set_label(self.access_label.as_deref().unwrap_or(self.label.text()));
        if self.enabled {
            node.add_action(diegetic::accesskit::Action::Click);
        } else {
            node.set_disabled();
        }
    }
}
