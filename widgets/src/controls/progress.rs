//! `ProgressBar`: how much of a task is done.

use std::sync::Arc;

use diegetic::render::TextAlign;
use diegetic::{
    AccessCtx, AnimCtx, BoxConstraints, CachedText, LayoutCtx, PaintCtx, Rect, Size, TextStyle,
    Widget,
};

use crate::Theme;

use super::visual;

/// Default width when the constraints leave it unbounded, texels.
const DEFAULT_WIDTH: f32 = 200.0;
/// One sweep of the indeterminate segment across the bar, seconds.
pub const INDETERMINATE_PERIOD: f32 = 1.6;
/// The indeterminate segment's length as a fraction of the bar.
const SEGMENT: f32 = 0.3;
/// Where a still (not animating) indeterminate segment sits: mid-sweep, so
/// it reads as "busy" rather than "empty".
const STILL_PHASE: f32 = 0.5;

/// What a [`ProgressBar`] writes on itself.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum ProgressCaption {
    /// Nothing: the bar alone.
    #[default]
    None,
    /// The percentage, e.g. "42%", centred on the bar (not while indeterminate).
    Percentage,
}

/// A horizontal bar filled to a fraction in `0.0..=1.0`, optionally with the
/// percentage written on it; or, while the amount is unknown
/// ([`ProgressBar::indeterminate`]), a segment sweeping across it (moving
/// with [`Motion::Animated`](diegetic::Motion::Animated), one sweep per
/// [`INDETERMINATE_PERIOD`] seconds; still mid-bar otherwise). Not
/// interactive. A hidden indeterminate bar keeps sweeping (and keeps
/// [`Ui::is_animating`](diegetic::Ui::is_animating) true) without painting;
/// give it a value or remove it to stop.
///
/// Size: the available width (200 texels when unbounded) × a thin bar, or
/// `control_height` tall with the percentage shown; clamped to the constraints.
///
/// ```
/// use diegetic_widgets::{ProgressBar, ProgressCaption};
///
/// let mut loading = ProgressBar::new(0.25).caption(ProgressCaption::Percentage);
/// loading.set_progress(2.0);
/// assert_eq!(loading.progress(), 1.0);
/// ```
#[derive(Debug)]
pub struct ProgressBar {
    progress: f32,
    show_percentage: bool,
    /// Accessible name (what is progressing).
    access_label: Option<String>,
    caption: CachedText,
    theme: Arc<Theme>,
    width: Option<f32>,
    /// Sweep phase in `0.0..1.0` while indeterminate; `None`: determinate.
    sweep: Option<f32>,
    /// An animation frame is pending (the sweep is moving).
    sweeping: bool,
}

impl ProgressBar {
    /// A bar at `progress` (clamped to `0.0..=1.0`; NaN is 0).
    pub fn new(progress: f32) -> Self {
        let theme = Theme::shared_default();
        let mut bar = Self {
            progress: 0.0,
            show_percentage: false,
            caption: CachedText::new("", Self::caption_style(&theme)),
            theme,
            width: None,
            access_label: None,
            sweep: None,
            sweeping: false,
        };
        bar.set_progress(progress);
        bar
    }

    /// A bar for a task of unknown length: a segment sweeps across it.
    pub fn indeterminate() -> Self {
        let mut bar = Self::new(0.0);
        bar.set_indeterminate();
        bar
    }

    /// Switches to the indeterminate look (until the next
    /// [`ProgressBar::set_progress`]). Through `downcast_mut` this relays
    /// out, which starts the sweep.
    pub fn set_indeterminate(&mut self) {
        if self.sweep.is_none() {
            self.sweep = Some(STILL_PHASE);
        }
    }

    /// Whether the amount is unknown (see [`ProgressBar::indeterminate`]).
    pub fn is_indeterminate(&self) -> bool {
        self.sweep.is_some()
    }

    /// The moving segment for a bar at `bar` (canvas texels), cut to it.
    fn segment(&self, bar: Rect, phase: f32) -> Rect {
        let len = (bar.width() * SEGMENT).round();
        let x = (bar.min.x - len + (bar.width() + len) * phase).round();
        Rect::new(x, bar.min.y, len, bar.height()).intersect(&bar)
    }

    fn caption_style(theme: &Theme) -> TextStyle {
        TextStyle::sized((theme.font_size * 0.8).round()).with_align(TextAlign::Center)
    }

    /// Builder: what is written on the bar — nothing (the default) or the
    /// percentage ("42%") centred on it.
    pub fn caption(mut self, caption: ProgressCaption) -> Self {
        self.show_percentage = caption == ProgressCaption::Percentage;
        self
    }

    /// Builder: the theme.
    /// A [`Theme`], or an `Arc<Theme>` shared with other widgets.
    pub fn with_theme(mut self, theme: impl Into<Arc<Theme>>) -> Self {
        let theme = theme.into();
        self.caption.set_style(Self::caption_style(&theme));
        self.theme = theme;
        self
    }

    /// Builder: the accessible name (what a screen reader announces): what is
    /// progressing ("Download").
    pub fn with_label(mut self, label: &str) -> Self {
        self.access_label = Some(label.to_owned());
        self
    }

    /// Builder: the preferred width, texels.
    pub fn with_width(mut self, width: f32) -> Self {
        self.width = Some(width).filter(|w| w.is_finite() && *w >= 0.0);
        self
    }

    /// The fraction done, `0.0..=1.0`.
    pub fn progress(&self) -> f32 {
        self.progress
    }

    /// Sets the fraction done (clamped; NaN is 0), leaving the indeterminate
    /// look. Through `downcast_mut` this repaints.
    pub fn set_progress(&mut self, progress: f32) {
        self.sweep = None;
        self.progress = if progress.is_nan() {
            0.0
        } else {
            progress.clamp(0.0, 1.0)
        };
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "progress is clamped to 0..=1 above, so the percentage is 0..=100"
        )]
        let pct = format!("{}%", (self.progress * 100.0).round() as u32);
        self.caption.set_text(&pct);
    }

    fn bar_height(&self) -> f32 {
        if self.show_percentage {
            self.theme.control_height * 0.7
        } else {
            (self.theme.control_height * 0.3).max(4.0)
        }
        .round()
    }
}

impl Widget for ProgressBar {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        // Layout runs after insertion and after every edit: start sweeping.
        if self.sweep.is_some() && !self.sweeping && cx.motion().is_animated() {
            self.sweeping = true;
            cx.request_anim_frame();
        }
        let w = self.width.unwrap_or(if bc.max.width.is_finite() {
            bc.max.width
        } else {
            DEFAULT_WIDTH
        });
        bc.constrain(Size::new(w, self.bar_height()))
    }

    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let rect = cx.rect();
        let disabled = cx.is_disabled();
        let t = &self.theme;
        let h = self.bar_height().min(rect.height());
        let bar = visual::snap(Rect::new(
            rect.min.x,
            rect.center().y - h / 2.0,
            rect.width(),
            h,
        ));
        let r = (h / 2.0).min(t.radius);
        let fill_w = (bar.width() * self.progress).round();
        let accent = if disabled { t.disabled } else { t.accent };
        let p = cx.painter();
        p.fill_rounded_rect(bar, r, t.surface);
        if let Some(phase) = self.sweep {
            let seg = self.segment(bar, phase);
            if !seg.is_empty() {
                p.with_clip(seg, |p| p.fill_rounded_rect(bar, r, accent));
            }
        } else if fill_w > 0.0 {
            let fill = Rect::new(bar.min.x, bar.min.y, fill_w, bar.height());
            p.with_clip(fill, |p| p.fill_rounded_rect(bar, r, accent));
        }
        p.stroke_rounded_rect(
            bar,
            r,
            t.border_width,
            if disabled { t.disabled } else { t.border },
        );
        if self.show_percentage && self.sweep.is_none() {
            let text_color = if disabled { t.disabled } else { t.text };
            // The caption reads in the text colour over the track and in the
            // on-accent colour over the filled part.
            let fill = Rect::new(bar.min.x, bar.min.y, fill_w, bar.height());
            let rest = Rect::from_min_max(
                diegetic::glam::Vec2::new(bar.min.x + fill_w, bar.min.y),
                bar.max,
            );
            p.with_clip(rest, |p| {
                visual::text_centered(p, &mut self.caption, bar, text_color)
            });
            let on_fill = if disabled { t.surface } else { t.on_accent };
            p.with_clip(fill, |p| {
                visual::text_centered(p, &mut self.caption, bar, on_fill)
            });
        }
    }

    fn on_anim_frame(&mut self, cx: &mut AnimCtx<'_>, dt: f32) {
        self.sweeping = false;
        let Some(phase) = self.sweep else { return };
        if !cx.motion().is_animated() {
            if phase != STILL_PHASE {
                self.sweep = Some(STILL_PHASE);
                cx.request_paint();
            }
            return;
        }
        let next = (phase + dt / INDETERMINATE_PERIOD).fract();
        self.sweep = Some(if next.is_finite() { next } else { 0.0 });
        cx.request_paint();
        self.sweeping = true;
        cx.request_anim_frame();
    }

    fn accessibility_role(&self) -> diegetic::accesskit::Role {
        diegetic::accesskit::Role::ProgressIndicator
    }

    fn accessibility(&mut self, _cx: &mut AccessCtx<'_>, node: &mut diegetic::accesskit::Node) {
        if let Some(l) = &self.access_label {
            node.set_label(l.as_str());
        }
        // No value while indeterminate: assistive technology then announces
        // a busy indicator rather than "0%".
        if self.sweep.is_none() {
            node.set_numeric_value(f64::from(self.progress));
            node.set_min_numeric_value(0.0);
            node.set_max_numeric_value(1.0);
            node.set_value(self.caption.text());
        }
    }

    // Pointer-transparent (display only): a press on it reaches what lies below.
    fn accepts_pointer(&self) -> bool {
        false
    }
}
