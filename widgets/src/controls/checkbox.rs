//! `Checkbox` and `Toggle` (a switch): two-state controls with a text label.
//! They share behaviour ([`TwoState`]) and differ in their indicator.

use std::sync::Arc;

use super::press::Press;
use diegetic::glam::Vec2;
use diegetic::render::{FillRule, LineCap, LineJoin, Path, PathBuilder, Stroke};
use diegetic::{
    AccessCtx, Action, BoxConstraints, CachedText, EventCtx, LayoutCtx, PaintCtx, Painter,
    PointerEvent, Rect, Size, TextStyle, Widget,
};

use crate::Theme;

use super::visual::{self, Look};

/// State and input handling shared by [`Checkbox`] and [`Toggle`].
#[derive(Debug)]
struct TwoState {
    label: CachedText,
    checked: bool,
    theme: Arc<Theme>,
    enabled: bool,
    /// Accessible name replacing the text.
    access_label: Option<String>,
    press: Press,
}

impl TwoState {
    fn new(text: String) -> Self {
        let theme = Theme::shared_default();
        Self {
            label: CachedText::new(text, TextStyle::sized(theme.font_size)),
            checked: false,
            theme,
            enabled: true,
            access_label: None,
            press: Press::default(),
        }
    }

    fn set_theme(&mut self, theme: Arc<Theme>) {
        self.label.set_style(TextStyle::sized(theme.font_size));
        self.theme = theme;
    }

    fn set_enabled(&mut self, enabled: bool) {
        self.enabled = enabled;
        if !enabled {
            self.press.clear();
        }
    }

    fn gap(&self) -> f32 {
        (self.theme.spacing * 0.8).round()
    }

    /// Size for an indicator of `indicator` texels, with the label right of it.
    fn layout(&mut self, cx: &LayoutCtx<'_>, bc: BoxConstraints, indicator: Size) -> Size {
        let ring = visual::ring_space(&self.theme);
        let text = if self.label.text().is_empty() {
            Size::ZERO
        } else {
            visual::measure(cx, &mut self.label, f32::INFINITY)
        };
        let gap = if text.width > 0.0 { self.gap() } else { 0.0 };
        let pad = (self.theme.padding * 0.5).round();
        let w = indicator.width + gap + text.width + 2.0 * (ring + pad);
        let h = (indicator.height.max(text.height) + 2.0 * ring).max(self.theme.control_height);
        bc.constrain(Size::new(w.ceil(), h.ceil()))
    }

    /// The indicator's rect for a widget at `rect`: left, centred vertically.
    fn indicator_rect(&self, rect: Rect, indicator: Size) -> Rect {
        let x = rect.min.x + visual::ring_space(&self.theme) + (self.theme.padding * 0.5).round();
        let y = rect.center().y - indicator.height / 2.0;
        visual::snap(Rect::new(x, y, indicator.width, indicator.height))
    }

    /// Paints the label and focus ring (the indicator is the caller's).
    fn paint_label(&mut self, p: &mut Painter<'_>, rect: Rect, indicator: Rect, look: Look) {
        if look.hovered && !look.disabled {
            // A faint row highlight tells the whole row is clickable.
            p.fill_rounded_rect(
                visual::snap(visual::inset(rect, visual::ring_space(&self.theme))),
                self.theme.radius,
                self.theme.surface_hover.with_opacity(0.6),
            );
        }
        let x = indicator.max.x + self.gap();
        let color = look.text(&self.theme);
        visual::text_left(p, &mut self.label, x, rect, color);
        if look.focused {
            visual::focus_ring(p, rect, self.theme.radius, &self.theme);
        }
    }

    fn toggle(&mut self, cx: &mut EventCtx<'_>) {
        self.checked = !self.checked;
        cx.emit(Action::Toggled(self.checked));
        cx.request_paint();
        cx.request_accessibility();
    }

    fn on_pointer(&mut self, cx: &mut EventCtx<'_>, event: &PointerEvent) {
        if !self.enabled {
            return;
        }
        let inside = Rect::from_origin_size(Vec2::ZERO, cx.size()).contains(event.local);
        if self.press.on_pointer(cx, event, inside) {
            self.toggle(cx);
        }
    }

    fn on_activate(&mut self, cx: &mut EventCtx<'_>) {
        if self.enabled {
            self.toggle(cx);
            cx.set_handled();
        }
    }

    fn accessibility(&self, node: &mut diegetic::accesskit::Node) {
        node.set_label(self.access_label.as_deref().unwrap_or(self.label.text()));
        node.set_toggled(if self.checked {
            diegetic::accesskit::Toggled::True
        } else {
            diegetic::accesskit::Toggled::False
        });
        if self.enabled {
            node.add_action(diegetic::accesskit::Action::Click);
        } else {
            node.set_disabled();
        }
    }
}

macro_rules! two_state_api {
    ($ty:ident) => {
        impl $ty {
            /// Builder: the theme.
            /// A [`Theme`], or an `Arc<Theme>` shared with other widgets.
            pub fn with_theme(mut self, theme: impl Into<Arc<Theme>>) -> $ty {
                self.0.set_theme(theme.into());
                self
            }

            /// Builder: the initial state (no action is emitted).
            pub fn checked(mut self, checked: bool) -> $ty {
                self.0.checked = checked;
                self
            }

            /// Builder: the accessible name (what a screen reader
            /// announces), when the text is not enough (default: the text).
            pub fn with_label(mut self, label: &str) -> $ty {
                self.0.access_label = Some(label.to_owned());
                self
            }

            /// Builder: enabled (default) or disabled.
            pub fn enabled(mut self, enabled: bool) -> $ty {
                self.0.set_enabled(enabled);
                self
            }

            /// Whether it is on.
            pub fn is_checked(&self) -> bool {
                self.0.checked
            }

            /// Sets the state from the app (through `downcast_mut`, which
            /// repaints); emits no action — actions report what the user did.
            pub fn set_checked(&mut self, checked: bool) {
                self.0.checked = checked;
            }

            /// The label text.
            pub fn text(&self) -> &str {
                self.0.label.text()
            }

            /// Replaces the label text.
            pub fn set_text(&mut self, text: &str) {
                self.0.label.set_text(text);
            }

            /// Enables or disables it (a disabled control is not hit, not
            /// focusable and ignores keys and activation).
            pub fn set_enabled(&mut self, enabled: bool) {
                self.0.set_enabled(enabled);
            }

            /// Whether it is enabled (its own flag).
            pub fn is_enabled(&self) -> bool {
                self.0.enabled
            }
        }
    };
}

/// The [`Widget`] methods that [`Checkbox`] and [`Toggle`] forward to their
/// [`TwoState`] unchanged (input, focus, accessibility), so the two controls
/// cannot drift apart; `$role` is the accesskit role.
macro_rules! two_state_widget {
    ($role:ident) => {
        fn on_pointer(&mut self, cx: &mut EventCtx<'_>, event: &PointerEvent) {
            self.0.on_pointer(cx, event);
        }

        fn on_activate(&mut self, cx: &mut EventCtx<'_>) {
            self.0.on_activate(cx);
        }

        fn accepts_pointer(&self) -> bool {
            self.0.enabled
        }

        fn accepts_focus(&self) -> bool {
            self.0.enabled
        }

        fn accessibility_role(&self) -> diegetic::accesskit::Role {
            diegetic::accesskit::Role::$role
        }

        fn accessibility(&mut self, _cx: &mut AccessCtx<'_>, node: &mut diegetic::accesskit::Node) {
            self.0.accessibility(node);
        }
    };
}

/// A check box with a text label right of it. Clicking anywhere on the row
/// (press and release over it), Enter, Space or gamepad confirm flips it and
/// emits [`Action::Toggled`] with the new state.
///
/// ```
/// use diegetic::testing::Harness;
/// use diegetic::{Action, Size};
/// use diegetic_widgets::Checkbox;
///
/// let mut h = Harness::new(Size::new(200.0, 40.0), Checkbox::new("Subtitles"));
/// let cb = h.root().expect("root");
/// h.click_widget(cb).expect("live");
/// assert_eq!(h.pop_action().map(|a| a.action), Some(Action::Toggled(true)));
/// assert!(h.ui().widget::<Checkbox>(cb).is_some_and(|c| c.is_checked()));
/// ```
#[derive(Debug)]
pub struct Checkbox(TwoState, TickOutline);

/// The tick's stroked outline for the indicator rect it was built for, kept
/// between paints: stroking allocates, and a hovered check box repaints on
/// every frame of its fade.
#[derive(Debug, Default)]
struct TickOutline(Option<(Rect, Path)>);

impl TickOutline {
    /// The outline for an indicator at `ind` (canvas texels), stroked again
    /// only when the indicator moved or changed size.
    fn outline(&mut self, ind: Rect) -> Option<&Path> {
        if self.0.as_ref().is_none_or(|(at, _)| *at != ind) {
            self.0 = Self::stroke(ind).map(|path| (ind, path));
        }
        self.0.as_ref().map(|(_, path)| path)
    }

    /// The tick, in box-relative fractions so it scales with the font.
    fn stroke(ind: Rect) -> Option<Path> {
        let (w, h) = (ind.width(), ind.height());
        let at = |fx: f32, fy: f32| (ind.min.x + fx * w, ind.min.y + fy * h);
        let mut pb = PathBuilder::new();
        let (x, y) = at(0.24, 0.52);
        pb.move_to(x, y);
        let (x, y) = at(0.43, 0.71);
        pb.line_to(x, y);
        let (x, y) = at(0.77, 0.31);
        pb.line_to(x, y);
        let stroke = Stroke {
            width: (w * 0.14).max(1.5),
            line_cap: LineCap::Round,
            line_join: LineJoin::Round,
            ..Stroke::default()
        };
        // What `Painter::stroke_path` does, kept instead of redone.
        pb.finish()?.stroke(&stroke, 1.0)
    }
}

impl Checkbox {
    /// An unchecked check box labelled `text`.
    pub fn new(text: impl Into<String>) -> Self {
        Self(TwoState::new(text.into()), TickOutline::default())
    }

    fn indicator(&self) -> Size {
        let s = (self.0.theme.font_size + 4.0).round();
        Size::new(s, s)
    }
}

two_state_api!(Checkbox);

impl Widget for Checkbox {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        let ind = self.indicator();
        self.0.layout(cx, bc, ind)
    }

    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let look = Look::of(cx, self.0.enabled);
        let rect = cx.rect();
        let ind = self.0.indicator_rect(rect, self.indicator());
        let p = cx.painter();
        self.0.paint_label(p, rect, ind, look);
        let t = &self.0.theme;
        let radius = (t.radius * 0.6).round();
        if self.0.checked {
            p.fill_rounded_rect(ind, radius, look.accent(t));
            let tick = if look.disabled {
                t.surface
            } else {
                t.on_accent
            };
            if let Some(outline) = self.1.outline(ind) {
                p.fill_path(outline, FillRule::Winding, tick);
            }
        } else {
            p.fill_rounded_rect(ind, radius, look.fill(t));
        }
        if !self.0.checked || look.hovered || look.pressed {
            let border = if self.0.checked && !look.disabled {
                t.text
            } else {
                look.border(t)
            };
            p.stroke_rounded_rect(ind, radius, t.border_width.max(1.5), border);
        }
        if look.pressed {
            p.fill_rounded_rect(ind, radius, t.on_accent.with_opacity(0.25));
        }
    }

    two_state_widget!(CheckBox);
}

/// A switch (pill track with a sliding knob) with a text label right of it.
/// Behaves like [`Checkbox`]: click, Enter, Space or gamepad confirm flips it
/// and emits [`Action::Toggled`] with the new state.
#[derive(Debug)]
pub struct Toggle(TwoState);

impl Toggle {
    /// An "off" switch labelled `text`.
    pub fn new(text: impl Into<String>) -> Self {
        Self(TwoState::new(text.into()))
    }

    fn indicator(&self) -> Size {
        let h = (self.0.theme.font_size + 4.0).round();
        Size::new((h * 1.9).round(), h)
    }
}

two_state_api!(Toggle);

impl Widget for Toggle {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        let ind = self.indicator();
        self.0.layout(cx, bc, ind)
    }

    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let look = Look::of(cx, self.0.enabled);
        let rect = cx.rect();
        let track = self.0.indicator_rect(rect, self.indicator());
        let p = cx.painter();
        self.0.paint_label(p, rect, track, look);
        let t = &self.0.theme;
        let r = track.height() / 2.0;
        let on = self.0.checked;
        if on {
            p.fill_rounded_rect(track, r, look.accent(t));
        } else {
            p.fill_rounded_rect(track, r, look.fill(t));
            p.stroke_rounded_rect(track, r, t.border_width.max(1.5), look.border(t));
        }
        let knob_r = r - 3.0;
        let cx_knob = if on { track.max.x - r } else { track.min.x + r };
        let knob = if look.disabled && on {
            t.surface
        } else if look.disabled {
            t.disabled
        } else if on {
            t.on_accent
        } else if look.hovered || look.pressed {
            t.accent
        } else {
            t.text_dim
        };
        let grow = if look.pressed { 1.0 } else { 0.0 };
        p.fill_circle(Vec2::new(cx_knob, track.center().y), knob_r + grow, knob);
    }

    two_state_widget!(Switch);
}
