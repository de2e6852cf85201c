//! The look shared by the controls: interaction state → colours, the focus
//! ring, texel snapping and text placement. Lengths are canvas texels.

use diegetic::glam::Vec2;
use diegetic::{CachedText, Color, LayoutCtx, PaintCtx, Painter, Rect, Size};

use crate::Theme;

/// Space kept free around a control's body for the focus ring, texels. The
/// ring is drawn inside the widget rect (damage tracking uses that rect), so
/// every control reserves it whether focused or not and focusing never
/// shifts the layout.
pub(crate) fn ring_space(theme: &Theme) -> f32 {
    (theme.focus_width + 1.0).max(0.0).ceil()
}

/// How a control looks right now.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Look {
    pub hovered: bool,
    /// Pressed by a pointer that is still over it (dragging off shows the
    /// normal look, telling the user that releasing there will not click).
    pub pressed: bool,
    pub focused: bool,
    pub disabled: bool,
}

impl Look {
    /// The look from the paint context and the control's own enabled flag.
    pub(crate) fn of(cx: &PaintCtx<'_>, enabled: bool) -> Self {
        let disabled = !enabled || cx.is_disabled();
        Self {
            hovered: !disabled && cx.is_hovered(),
            pressed: !disabled && cx.is_pressed() && cx.is_hovered(),
            focused: !disabled && cx.is_focused(),
            disabled,
        }
    }

    /// Body fill of a raised control.
    pub(crate) fn fill(&self, theme: &Theme) -> Color {
        if self.disabled {
            theme.surface.with_opacity(0.45)
        } else if self.pressed {
            // Pressed reads as "lit": the accent glows through the body.
            mix(theme.surface_pressed, theme.accent, 0.28)
        } else if self.hovered {
            theme.surface_hover
        } else {
            theme.surface
        }
    }

    /// Body outline of a raised control.
    pub(crate) fn border(&self, theme: &Theme) -> Color {
        if self.disabled {
            theme.disabled
        } else if self.pressed || self.hovered {
            theme.accent
        } else {
            theme.border
        }
    }

    /// Text colour on a raised control.
    pub(crate) fn text(&self, theme: &Theme) -> Color {
        if self.disabled {
            theme.disabled
        } else {
            theme.text
        }
    }

    /// The accent (checked boxes, slider fill), dimmed when disabled.
    pub(crate) fn accent(&self, theme: &Theme) -> Color {
        if self.disabled {
            theme.disabled
        } else {
            theme.accent
        }
    }
}

/// `a` blended towards `b` by `t` in `0.0..=1.0` (per sRGB channel, alpha too).
pub(crate) fn mix(a: Color, b: Color, t: f32) -> Color {
    let t = t.clamp(0.0, 1.0);
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "a blend of two u8 values by t in 0..=1 stays in 0..=255"
    )]
    let l = |x: u8, y: u8| (f32::from(x) + (f32::from(y) - f32::from(x)) * t).round() as u8;
    Color::rgba(l(a.r, b.r), l(a.g, b.g), l(a.b, b.b), l(a.a, b.a))
}

/// `rect` with its edges rounded to whole texels, so fills are crisp.
pub(crate) fn snap(rect: Rect) -> Rect {
    Rect::from_min_max(rect.min.round(), rect.max.round())
}

/// `rect` shrunk by `amount` on every side (never inverted).
pub(crate) fn inset(rect: Rect, amount: f32) -> Rect {
    let a = amount
        .min(rect.width() / 2.0)
        .min(rect.height() / 2.0)
        .max(0.0);
    Rect::from_min_max(rect.min + Vec2::splat(a), rect.max - Vec2::splat(a))
}

/// Draws the keyboard focus ring along the inside of `rect` (the widget rect).
pub(crate) fn focus_ring(p: &mut Painter<'_>, rect: Rect, radius: f32, theme: &Theme) {
    p.stroke_rounded_rect(
        snap(rect),
        radius + ring_space(theme),
        theme.focus_width,
        theme.focus_ring,
    );
}

/// A raised control body: fill plus outline (e.g. from [`Fade::colors`]),
/// snapped to texels.
pub(crate) fn body(p: &mut Painter<'_>, rect: Rect, (fill, border): (Color, Color), theme: &Theme) {
    let r = snap(rect);
    p.fill_rounded_rect(r, theme.radius, fill);
    p.stroke_rounded_rect(r, theme.radius, theme.border_width, border);
}

/// Measured size of `text` laid out within `max_width` texels (`INFINITY`:
/// one line per paragraph).
pub(crate) fn measure(cx: &LayoutCtx<'_>, text: &mut CachedText, max_width: f32) -> Size {
    text.measure(cx.text(), max_width)
}

/// Draws one-line `text` with its line box centred in `rect` (rounded to
/// whole texels by the painter so glyphs stay crisp). Returns the text rect.
pub(crate) fn text_centered(
    p: &mut Painter<'_>,
    text: &mut CachedText,
    rect: Rect,
    color: Color,
) -> Rect {
    let layout = text.layout(p.text_system(), f32::INFINITY);
    let size = layout.size();
    let origin = (rect.center() - size.to_vec2() / 2.0).round();
    p.draw_text(layout, origin, color);
    Rect::from_origin_size(origin, size)
}

/// Draws one-line `text` starting at `x`, its line box centred vertically in
/// `rect`, clipped to `rect`.
pub(crate) fn text_left(
    p: &mut Painter<'_>,
    text: &mut CachedText,
    x: f32,
    rect: Rect,
    color: Color,
) {
    let layout = text.layout(p.text_system(), f32::INFINITY);
    let size = layout.size();
    let origin = Vec2::new(x, rect.center().y - size.height / 2.0).round();
    p.push_clip(rect);
    p.draw_text(layout, origin, color);
    p.pop_clip();
}

/// How long a control's colours take to follow a hover / press change,
/// seconds (with [`Motion::Animated`](diegetic::Motion::Animated)).
pub const FADE_SECONDS: f32 = 0.12;

/// A raised control's body colours easing from one look to the next.
///
/// Events say where the look goes ([`Fade::retarget`]); the animation pass
/// moves time on ([`Fade::advance`]); paint mixes from the colours at the
/// start towards the colours of the look it sees *now*, so a settled fade
/// paints exactly the instant look, and a full repaint at any moment equals
/// the incremental one (both read the same state).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Fade {
    /// The look the last change went towards.
    target: Look,
    /// Fill and border when the running fade started.
    from: (Color, Color),
    /// Seconds into the running fade; `None`: settled.
    elapsed: Option<f32>,
}

/// Smoothstep: gentle start and end.
fn ease(t: f32) -> f32 {
    let t = t.clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

impl Fade {
    fn progress(&self) -> Option<f32> {
        self.elapsed.map(|e| ease(e / FADE_SECONDS))
    }

    /// Fill and border for the look `now` (what paint sees).
    pub(crate) fn colors(&self, now: Look, theme: &Theme) -> (Color, Color) {
        let to = (now.fill(theme), now.border(theme));
        match self.progress() {
            None => to,
            Some(t) => (mix(self.from.0, to.0, t), mix(self.from.1, to.1, t)),
        }
    }

    /// The look changes to `next` (from an event handler). Returns whether
    /// an animation frame must be requested (a fade started from rest).
    pub(crate) fn retarget(&mut self, next: Look, theme: &Theme, motion: diegetic::Motion) -> bool {
        let same =
            |a: Look, b: Look| a.fill(theme) == b.fill(theme) && a.border(theme) == b.border(theme);
        if same(next, self.target) {
            self.target = next;
            return false;
        }
        let current = self.colors(self.target, theme);
        let was_running = self.elapsed.is_some();
        self.target = next;
        if motion.is_animated() {
            self.from = current;
            self.elapsed = Some(0.0);
            !was_running
        } else {
            self.elapsed = None;
            false
        }
    }

    /// Moves the fade on by `dt` seconds. Returns whether it is still
    /// running (then the caller asks for the next frame); either way the
    /// caller repaints.
    pub(crate) fn advance(&mut self, dt: f32, motion: diegetic::Motion) -> bool {
        let Some(e) = self.elapsed else { return false };
        let e = e + dt;
        if !motion.is_animated() || e >= FADE_SECONDS || e.is_nan() {
            self.elapsed = None;
            return false;
        }
        self.elapsed = Some(e);
        true
    }

    /// Whether a fade is running.
    pub(crate) fn is_running(&self) -> bool {
        self.elapsed.is_some()
    }
}
