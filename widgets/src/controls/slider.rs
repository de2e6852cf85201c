//! `Slider`: a value in a range, dragged along a horizontal or vertical track.

use std::sync::Arc;

use std::ops::RangeInclusive;

use diegetic::glam::Vec2;
use diegetic::{
    AccessCtx, Action, BoxConstraints, EventCtx, Key, KeyEvent, LayoutCtx, PaintCtx, PointerButton,
    PointerEvent, PointerEventKind, PointerId, Rect, Size, Widget,
};

use crate::Theme;

use super::visual::{self, Look};

/// The direction of a [`Slider`]'s track.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Orientation {
    /// Minimum at the left, maximum at the right.
    #[default]
    Horizontal,
    /// Minimum at the bottom, maximum at the top.
    Vertical,
}

/// Track length used when the constraints leave the long axis unbounded, texels.
const DEFAULT_LENGTH: f32 = 200.0;

/// How far the hover / drag halo reaches beyond the thumb, texels.
const HALO: f32 = 4.0;

/// A value in `min..=max` (the slider's own units), optionally snapped to
/// `min + k * step`, chosen by dragging a thumb along a track.
///
/// - **Pointer**: a press on the track jumps the value there and starts a
///   drag; a press on the thumb grabs it without jumping. The drag holds the
///   pointer capture, so it keeps following the pointer outside the slider
///   and outside the canvas (clamped to the range) until release. Each
///   pointer drags independently: two hands can move two sliders at once.
///   One slider follows one pointer: while a hand drags it, another hand's
///   press on it is ignored and not captured; the first hand keeps the drag.
/// - **Keys** (a gamepad d-pad mapped to arrow keys works the same): the
///   arrows along the track move one step (Right/Up increase), Page Up/Down
///   ten steps, Home/End go to min/max. Arrows across the track are left
///   unhandled, so focus navigation can leave the slider. Without a step, a
///   key step is 1/100 of the range.
/// - Emits [`Action::ValueChanged`] with the new value whenever the user
///   changes it (never for the same value twice, never for [`Slider::set_value`]).
///
/// ```
/// use diegetic_widgets::Slider;
///
/// let volume = Slider::new(0.0..=1.0).with_step(0.1).with_value(0.5);
/// assert_eq!(volume.value(), 0.5);
/// let pitch = Slider::new(-10.0..=10.0).vertical();
/// assert_eq!(pitch.value(), -10.0);
/// ```
#[derive(Debug)]
pub struct Slider {
    min: f32,
    max: f32,
    step: Option<f32>,
    value: f32,
    orientation: Orientation,
    length: Option<f32>,
    theme: Arc<Theme>,
    enabled: bool,
    /// Accessible name (a slider shows no text of its own).
    access_label: Option<String>,
    drag: Option<Drag>,
}

#[derive(Clone, Copy, Debug)]
struct Drag {
    pointer: PointerId,
    /// Pointer position minus thumb centre along the track at the press, so
    /// grabbing the thumb off-centre does not make it jump.
    grab: f32,
}

/// A finite `(min, max)` with `min <= max`; anything else falls back to `0..=1`.
fn sane_range(range: &RangeInclusive<f32>) -> (f32, f32) {
    let (a, b) = (*range.start(), *range.end());
    if !a.is_finite() || !b.is_finite() {
        return (0.0, 1.0);
    }
    let (lo, hi) = (a.min(b), a.max(b));
    // A span past f32::MAX would make every position along the track
    // `min + t * inf` (NaN at t = 0): keep within half the range each way.
    if (hi - lo).is_finite() {
        (lo, hi)
    } else {
        (lo.max(-HALF_MAX), hi.min(HALF_MAX))
    }
}

/// The widest half-range whose span still fits an `f32`.
const HALF_MAX: f32 = f32::MAX / 2.0;

impl Slider {
    /// A horizontal slider over `range` (a reversed range is swapped; a
    /// non-finite one becomes `0.0..=1.0`; one whose length overflows `f32`
    /// is narrowed to `±f32::MAX / 2`) with the value at its minimum.
    pub fn new(range: RangeInclusive<f32>) -> Self {
        let (min, max) = sane_range(&range);
        Self {
            min,
            max,
            step: None,
            value: min,
            orientation: Orientation::Horizontal,
            length: None,
            theme: Theme::shared_default(),
            enabled: true,
            access_label: None,
            drag: None,
        }
    }

    /// Builder: snap values to `min + k * step` (and `max`). Zero, negative or
    /// non-finite steps mean continuous.
    pub fn with_step(mut self, step: f32) -> Self {
        self.set_step(Some(step));
        self
    }

    /// Builder: the initial value (clamped and snapped).
    pub fn with_value(mut self, value: f32) -> Self {
        self.set_value(value);
        self
    }

    /// Builder: a vertical slider (minimum at the bottom).
    pub fn vertical(mut self) -> Self {
        self.orientation = Orientation::Vertical;
        self
    }

    /// Builder: a horizontal slider (the default).
    pub fn horizontal(mut self) -> Self {
        self.orientation = Orientation::Horizontal;
        self
    }

    /// Builder: the slider's length along its track, texels (default: the
    /// available length, or 200 when unbounded).
    pub fn with_length(mut self, length: f32) -> Self {
        self.length = Some(length).filter(|l| l.is_finite() && *l >= 0.0);
        self
    }

    /// Builder: the theme.
    /// A [`Theme`], or an `Arc<Theme>` shared with other widgets.
    pub fn with_theme(mut self, theme: impl Into<Arc<Theme>>) -> Self {
        let theme = theme.into();
        self.theme = theme;
        self
    }

    /// Builder: the accessible name (what a screen reader announces): a slider
    /// shows no text, so without a name (this, or
    /// [`WidgetMut::set_labelled_by`](diegetic::WidgetMut::set_labelled_by)
    /// pointing at a label next to it) it is announced as an unnamed slider.
    pub fn with_label(mut self, label: &str) -> Self {
        self.access_label = Some(label.to_owned());
        self
    }

    /// Builder: enabled (default) or disabled.
    pub fn enabled(mut self, enabled: bool) -> Self {
        self.set_enabled(enabled);
        self
    }

    /// The current value, in `min..=max`.
    pub fn value(&self) -> f32 {
        self.value
    }

    /// Sets the value from the app (clamped and snapped; NaN is ignored).
    /// Through `Ui::widget_mut(id)?.downcast_mut::<Slider>()` this repaints.
    /// Emits no action.
    pub fn set_value(&mut self, value: f32) {
        if !value.is_nan() {
            self.value = self.snap(value);
        }
    }

    /// The range `min..=max`.
    pub fn range(&self) -> RangeInclusive<f32> {
        self.min..=self.max
    }

    /// Replaces the range (sanitised like [`Slider::new`]); the value is
    /// clamped and snapped into it.
    pub fn set_range(&mut self, range: RangeInclusive<f32>) {
        (self.min, self.max) = sane_range(&range);
        self.value = self.snap(self.value);
    }

    /// The step, if values snap.
    pub fn step(&self) -> Option<f32> {
        self.step
    }

    /// Sets or clears the step (see [`Slider::with_step`]); the value is re-snapped.
    pub fn set_step(&mut self, step: Option<f32>) {
        self.step = step.filter(|s| s.is_finite() && *s > 0.0);
        self.value = self.snap(self.value);
    }

    /// The track direction.
    pub fn orientation(&self) -> Orientation {
        self.orientation
    }

    /// Whether a pointer is dragging the thumb now.
    pub fn is_dragging(&self) -> bool {
        self.drag.is_some()
    }

    /// Where the thumb centre sits at the minimum and at the maximum value,
    /// for a slider laid out at `rect` (canvas texels; pass `Ui::rect(id)`).
    /// Values in between are linear along the segment; apps can use it to
    /// place tick marks or tooltips.
    pub fn thumb_travel(&self, rect: Rect) -> (Vec2, Vec2) {
        let (a, b) = self.travel(rect.size());
        let c = rect.center();
        match self.orientation {
            Orientation::Horizontal => (
                Vec2::new(rect.min.x + a, c.y),
                Vec2::new(rect.min.x + b, c.y),
            ),
            Orientation::Vertical => (
                Vec2::new(c.x, rect.min.y + a),
                Vec2::new(c.x, rect.min.y + b),
            ),
        }
    }

    /// Enables or disables the slider (a disabled slider is not hit, not
    /// focusable and ignores keys; a drag in progress ends).
    pub fn set_enabled(&mut self, enabled: bool) {
        self.enabled = enabled;
        if !enabled {
            self.drag = None;
        }
    }

    /// Whether it is enabled (its own flag).
    pub fn is_enabled(&self) -> bool {
        self.enabled
    }

    /// `value` clamped to the range and snapped to the step grid (or to
    /// `max`, when that is nearer than the last grid point below it).
    fn snap(&self, value: f32) -> f32 {
        let v = value.clamp(self.min, self.max);
        let Some(step) = self.step else {
            return v;
        };
        let k = ((v - self.min) / step).round();
        let grid = (self.min + k * step).clamp(self.min, self.max);
        if (self.max - v).abs() < (grid - v).abs() {
            self.max
        } else {
            grid
        }
    }

    fn key_step(&self) -> f32 {
        self.step.unwrap_or((self.max - self.min) / 100.0)
    }

    fn fraction(&self) -> f32 {
        let span = self.max - self.min;
        if span > 0.0 {
            ((self.value - self.min) / span).clamp(0.0, 1.0)
        } else {
            0.0
        }
    }

    fn thumb_radius(&self) -> f32 {
        (self.theme.control_height * 0.3).round().max(4.0)
    }

    /// The thumb centre's travel in local texels along the track axis:
    /// `(at min, at max)`. Local x for horizontal, local y for vertical.
    fn travel(&self, size: Size) -> (f32, f32) {
        // Room for the hover halo and the focus ring at both ends.
        let inset = self.thumb_radius() + HALO + visual::ring_space(&self.theme);
        match self.orientation {
            Orientation::Horizontal => (inset, (size.width - inset).max(inset)),
            Orientation::Vertical => ((size.height - inset).max(inset), inset),
        }
    }

    fn along(&self, local: Vec2) -> f32 {
        match self.orientation {
            Orientation::Horizontal => local.x,
            Orientation::Vertical => local.y,
        }
    }

    fn thumb_along(&self, size: Size) -> f32 {
        let (a, b) = self.travel(size);
        a + (b - a) * self.fraction()
    }

    /// The (unsnapped) value under a local position along the track.
    fn value_at(&self, along: f32, size: Size) -> f32 {
        let (a, b) = self.travel(size);
        let t = if b != a {
            ((along - a) / (b - a)).clamp(0.0, 1.0)
        } else {
            0.0
        };
        self.min + t * (self.max - self.min)
    }

    /// Sets a user-chosen value; emits and repaints only when it changed.
    fn change(&mut self, cx: &mut EventCtx<'_>, value: f32) {
        let v = self.snap(value);
        if v != self.value {
            self.value = v;
            cx.emit(Action::ValueChanged(v));
            cx.request_paint();
            cx.request_accessibility();
        }
    }
}

impl Widget for Slider {
    fn layout(&mut self, _cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        let thick = self.theme.control_height;
        let long = |max: f32| {
            self.length
                .unwrap_or(if max.is_finite() { max } else { DEFAULT_LENGTH })
        };
        let size = match self.orientation {
            Orientation::Horizontal => Size::new(long(bc.max.width), thick),
            Orientation::Vertical => Size::new(thick, long(bc.max.height)),
        };
        bc.constrain(size)
    }

    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let look = Look::of(cx, self.enabled);
        let rect = cx.rect();
        let size = rect.size();
        let t = &self.theme;
        let (a, b) = self.travel(size);
        let thumb = self.thumb_along(size);
        let thick = (t.control_height * 0.16).round().max(2.0);
        let r = self.thumb_radius();
        let horizontal = self.orientation == Orientation::Horizontal;
        // Track and filled part as rects in local texels, then moved to the canvas.
        let (track, fill, centre) = if horizontal {
            let cy = size.height / 2.0;
            let y0 = (cy - thick / 2.0).round();
            (
                Rect::new(a, y0, b - a, thick),
                Rect::new(a, y0, thumb - a, thick),
                Vec2::new(thumb, cy),
            )
        } else {
            let cx_ = size.width / 2.0;
            let x0 = (cx_ - thick / 2.0).round();
            (
                Rect::new(x0, b, thick, a - b),
                Rect::new(x0, thumb, thick, a - thumb),
                Vec2::new(cx_, thumb),
            )
        };
        let origin = rect.min;
        let track = visual::snap(track.translate(origin));
        let fill = fill.translate(origin);
        let centre = centre + origin;
        let p = cx.painter();
        let track_color = if look.disabled {
            t.disabled.with_opacity(0.35)
        } else {
            t.border.with_opacity(0.55)
        };
        p.fill_rounded_rect(track, thick / 2.0, track_color);
        p.fill_rounded_rect(fill, thick / 2.0, look.accent(t));
        // Thumb: a disc ringed in the accent; a halo when hovered, lit while dragged.
        let active = !look.disabled && (look.pressed || self.drag.is_some());
        if look.hovered || active {
            let halo = if active { 0.35 } else { 0.22 };
            p.fill_circle(centre, r + HALO, t.accent.with_opacity(halo));
        }
        let (disc, ring) = if look.disabled {
            (t.surface, t.disabled)
        } else if active {
            (t.accent, t.accent)
        } else {
            (t.surface, t.accent)
        };
        p.fill_circle(centre, r, disc);
        p.stroke_circle(centre, r, 2.5, ring);
        if look.focused {
            visual::focus_ring(p, rect, t.radius, t);
        }
    }

    fn on_pointer(&mut self, cx: &mut EventCtx<'_>, event: &PointerEvent) {
        if !self.enabled {
            return;
        }
        let size = cx.size();
        match event.kind {
            // One drag at a time: while a hand drags the thumb, another
            // hand's press on the slider is ignored, and its implicit
            // capture given back, so the capture state says what the
            // slider does (the first hand keeps the drag; the second hand's
            // moves and release pass it by).
            PointerEventKind::Down(PointerButton::Primary)
                if self.drag.is_some_and(|d| {
                    d.pointer != event.pointer && cx.has_capture_of(d.pointer)
                }) =>
            {
                cx.release_pointer();
                cx.set_handled();
            }
            PointerEventKind::Down(PointerButton::Primary) => {
                let along = self.along(event.local);
                let thumb = self.thumb_along(size);
                let on_thumb = (along - thumb).abs() <= self.thumb_radius();
                let grab = if on_thumb { along - thumb } else { 0.0 };
                self.drag = Some(Drag {
                    pointer: event.pointer,
                    grab,
                });
                // The press captured the pointer implicitly; make sure the
                // capture is ours even if a child was the original target.
                cx.capture_pointer();
                if !on_thumb {
                    let v = self.value_at(along, size);
                    self.change(cx, v);
                }
                cx.request_paint();
                cx.set_handled();
            }
            PointerEventKind::Move => {
                // A drag whose capture is gone without an Up or Cancel
                // reaching the slider (its press ended by another button's
                // release) must not follow a merely hovering pointer.
                if self.drag.is_some_and(|d| d.pointer == event.pointer) && !cx.has_capture() {
                    self.drag = None;
                    cx.request_paint();
                }
                if let Some(d) = self.drag.filter(|d| d.pointer == event.pointer) {
                    let v = self.value_at(self.along(event.local) - d.grab, size);
                    self.change(cx, v);
                    cx.set_handled();
                }
            }
            PointerEventKind::Up(PointerButton::Primary) | PointerEventKind::Cancel
                if self.drag.is_some_and(|d| d.pointer == event.pointer) =>
            {
                self.drag = None;
                cx.request_paint();
                cx.set_handled();
            }
            _ => {}
        }
    }

    fn on_key(&mut self, cx: &mut EventCtx<'_>, event: &KeyEvent) {
        if !self.enabled || !event.is_press() {
            return;
        }
        let step = self.key_step();
        let horizontal = self.orientation == Orientation::Horizontal;
        let target = match event.key {
            Key::ArrowRight if horizontal => self.value + step,
            Key::ArrowLeft if horizontal => self.value - step,
            Key::ArrowUp if !horizontal => self.value + step,
            Key::ArrowDown if !horizontal => self.value - step,
            Key::PageUp => self.value + 10.0 * step,
            Key::PageDown => self.value - 10.0 * step,
            Key::Home => self.min,
            Key::End => self.max,
            _ => return,
        };
        self.change(cx, target);
        // Consumed even at the end of the range, so a held arrow does not
        // suddenly move focus to a neighbour.
        cx.set_handled();
    }

    fn accepts_pointer(&self) -> bool {
        self.enabled
    }

    fn accepts_focus(&self) -> bool {
        self.enabled
    }

    fn accessibility_role(&self) -> diegetic::accesskit::Role {
        diegetic::accesskit::Role::Slider
    }

    // Same path as the arrow keys and drags: `change` snaps, emits
    // `ValueChanged` only for a new value, repaints.
    fn on_access_action(&mut self, cx: &mut EventCtx<'_>, action: &diegetic::AccessAction) {
        use diegetic::AccessAction as A;
        if !self.enabled {
            return;
        }
        let target = match action {
            #[expect(
                clippy::cast_possible_truncation,
                reason = "finite (the core drops non-finite values); f64 → f32 rounds to nearest, beyond f32 it becomes ±inf, which `snap` clamps into the range"
            )]
            A::SetNumericValue(v) => *v as f32,
            A::SetValue(s) => match s.trim().parse::<f32>() {
                Ok(v) if v.is_finite() => v,
                _ => return,
            },
            A::Increment => self.value + self.key_step(),
            A::Decrement => self.value - self.key_step(),
            A::Focus => {
                cx.request_focus();
                cx.set_handled();
                return;
            }
            _ => return,
        };
        self.change(cx, target);
        cx.set_handled();
    }

    fn accessibility(&mut self, _cx: &mut AccessCtx<'_>, node: &mut diegetic::accesskit::Node) {
        if let Some(l) = &self.access_label {
            node.set_label(l.as_str());
        }
        node.set_numeric_value(f64::from(self.value));
        node.set_min_numeric_value(f64::from(self.min));
        node.set_max_numeric_value(f64::from(self.max));
        node.set_numeric_value_step(f64::from(self.key_step()));
        node.set_orientation(match self.orientation {
            Orientation::Horizontal => diegetic::accesskit::Orientation::Horizontal,
            Orientation::Vertical => diegetic::accesskit::Orientation::Vertical,
        });
        if self.enabled {
            node.add_action(diegetic::accesskit::Action::Increment);
            node.add_action(diegetic::accesskit::Action::Decrement);
            node.add_action(diegetic::accesskit::Action::SetValue);
        } else {
            node.set_disabled();
        }
    }
}
