//! The [`Widget`] trait and the contexts its methods receive.

mod contexts;
mod layout;
mod motion;

use std::any::Any;

use glam::Vec2;

pub use contexts::{AccessCtx, AnimCtx, EventCtx, InsertCtx, LayoutCtx, PaintCtx};
pub(crate) use layout::layout_widget;
pub use motion::Motion;

use crate::a11y::AccessAction;
use crate::geom::{Rect, Size};
use crate::input::{KeyEvent, PointerEvent, StatusChange};
use crate::layout::BoxConstraints;

/// A retained UI element living in a [`Ui`](crate::Ui)'s tree.
///
/// Widgets are `Send`, so a [`Ui`](crate::Ui) (and a
/// [`Panel`](crate::Panel)) can move to another thread or live in an engine's
/// component storage.
///
/// The tree owns the widget; parents refer to children by
/// [`WidgetId`](crate::WidgetId) (see [`LayoutCtx::children`]). Every method
/// has a default except [`Widget::layout`]. Geometry is in canvas **texels**
/// (origin top-left, y down).
///
/// Passes run in this order: input events (as they arrive) → animation
/// ([`Ui::advance`](crate::Ui::advance): [`Widget::on_anim_frame`] of the
/// widgets that asked) → `update()` (layout of the widgets that asked, then
/// positions, clips, paint order and the hit index) → paint → accessibility.
///
/// # Example: a small toggle
///
/// ```
/// use diegetic::glam::Vec2;
/// use diegetic::testing::Harness;
/// use diegetic::{
///     Action, BoxConstraints, Color, EventCtx, LayoutCtx, PaintCtx, PointerEvent,
///     PointerEventKind, Size, Widget,
/// };
///
/// struct Toggle {
///     on: bool,
/// }
///
/// impl Widget for Toggle {
///     fn layout(&mut self, _cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
///         bc.constrain(Size::new(40.0, 20.0))
///     }
///
///     fn paint(&mut self, cx: &mut PaintCtx<'_>) {
///         let r = cx.rect();
///         let fill = match (self.on, cx.is_hovered()) {
///             (true, _) => Color::rgb(61, 220, 151),
///             (false, true) => Color::rgb(70, 80, 96),
///             (false, false) => Color::rgb(43, 49, 66),
///         };
///         // Canvas texels; clipped to the widget's rect and clips.
///         cx.painter().fill_rounded_rect(r, r.height() / 2.0, fill);
///     }
///
///     fn on_pointer(&mut self, cx: &mut EventCtx<'_>, event: &PointerEvent) {
///         if let PointerEventKind::Click(_) = event.kind {
///             self.on = !self.on;
///             cx.emit(Action::Toggled(self.on));
///             cx.request_paint();
///             cx.set_handled();
///         }
///     }
///
///     fn on_activate(&mut self, cx: &mut EventCtx<'_>) {
///         self.on = !self.on;
///         cx.emit(Action::Toggled(self.on));
///         cx.set_handled();
///     }
///
///     fn accepts_focus(&self) -> bool {
///         true
///     }
///
///     // Rounded ends: corners of the 40×20 rect do not count as hits.
///     fn hit_shape_contains(&self, local: Vec2, size: Size) -> bool {
///         diegetic::widget::rounded_rect_contains(local, size, size.height / 2.0)
///     }
/// }
///
/// let mut h = Harness::new(Size::new(100.0, 50.0), Toggle { on: false });
/// let toggle = h.ui().root().expect("root");
/// h.click_widget(toggle).expect("live widget");
/// let action = h.pop_action().expect("an action");
/// assert_eq!((action.widget, action.action), (toggle, Action::Toggled(true)));
/// // The corner of the rect is outside the rounded hit shape.
/// assert_eq!(h.ui().hit_test(Vec2::new(1.0, 1.0)), None);
/// // Rendering paints the "on" colour in the middle of the toggle.
/// h.render();
/// assert_eq!(h.canvas().pixel(20, 10), Some([61, 220, 151, 255]));
/// ```
pub trait Widget: Any + Send {
    /// Called once right after the widget enters the tree: add its initial
    /// children here (builders that collect children before insertion use this).
    fn on_insert(&mut self, cx: &mut InsertCtx<'_>) {
        let _ = cx;
    }

    /// Computes the widget's size within `bc` (texels) and lays out / places its
    /// children with [`LayoutCtx::layout_child`] and [`LayoutCtx::place_child`].
    /// The result is clamped to `bc`; non-finite sizes become 0.
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size;

    /// Draws the widget with [`PaintCtx::painter`] (canvas texels). Children
    /// are painted after (above) it by the render pass; a widget never paints
    /// its children itself.
    ///
    /// The painter is clipped to the widget's paint bounds
    /// ([`Widget::paint_bounds`] of its rect, by default the rect itself) ∩ its
    /// effective clip ∩ the damage rect being repainted: anything drawn outside
    /// is cut. That is what makes partial repaint exact.
    ///
    /// Paint only from the widget's own state and the context's flags
    /// (hover, press, focus, …): after changing that state, call
    /// `request_paint` (hover / press / focus / active changes request it
    /// automatically). Painting is called only for the damaged regions, and
    /// possibly several times per frame.
    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let _ = cx;
    }

    /// The rect the widget may paint into, canvas texels, given its layout
    /// `rect` (canvas texels). Default: `rect`. Override to draw a little
    /// outside, e.g. `rect.inflate(3.0)` for a focus ring or shadow. It is
    /// re-evaluated at every geometry change and every paint request (old and
    /// new bounds are both damaged), so it may depend on the widget's state.
    fn paint_bounds(&self, rect: Rect) -> Rect {
        rect
    }

    /// A rect (canvas texels) that [`paint`](Self::paint) covers with opaque
    /// pixels whatever lies beneath, given the widget's layout `rect`
    /// (canvas texels): every texel inside it gets alpha 255 from this
    /// widget's own painting (not its children's). A repaint then skips
    /// clearing the background there, since the widget overwrites it.
    /// Default `None`.
    ///
    /// Return a rect inside what you fill with an opaque colour: `rect`
    /// for an opaque `fill_rect` of it, `rect` inset by the radius for a
    /// rounded one. A rect that is not covered shows stale pixels from an
    /// earlier frame where the background would have been.
    fn opaque_rect(&self, rect: Rect) -> Option<Rect> {
        let _ = rect;
        None
    }

    /// Whether scrolling this widget (`set_scroll_offset`) may move the
    /// pixels already drawn inside it instead of repainting them: the canvas
    /// region is copied by the scroll delta and only the strip that came into
    /// view, and whatever did not move with the content (e.g. scrollbars),
    /// is repainted. A bar across the view (children painted after the
    /// content, not scrolling with it) keeps its column out of the copy
    /// when no scrolled child paints there: only what changed in it (the
    /// thumb) is repainted. Only for whole-texel deltas; other scrolls repaint as
    /// usual. Default `false`.
    ///
    /// Return `true` only if all of these hold, or the canvas will show
    /// stale pixels: `paint` fills the whole rect with one **opaque** colour
    /// and draws nothing else; [`paint_bounds`](Self::paint_bounds) contains
    /// the rect; the widget clips its children
    /// ([`LayoutCtx::set_clip`](crate::LayoutCtx::set_clip)); and what it
    /// paints does not depend on its scroll offset or layout. (A relayout it
    /// asks for while scrolling, e.g. to move scrollbars, does not prevent
    /// the copy; a paint request does: the widget is then repainted whole.)
    fn scrolls_by_copy(&self) -> bool {
        false
    }

    /// A pointer event. It goes to the target (the captured widget, or the one
    /// under the pointer) and bubbles to ancestors until one calls
    /// [`EventCtx::set_handled`].
    fn on_pointer(&mut self, cx: &mut EventCtx<'_>, event: &PointerEvent) {
        let _ = (cx, event);
    }

    /// A key event: to the focused widget first, bubbling to its ancestors.
    /// Unhandled keys get default behaviour (Tab focus order, Enter/Space
    /// activate, Escape closes the topmost popup, arrows navigate).
    fn on_key(&mut self, cx: &mut EventCtx<'_>, event: &KeyEvent) {
        let _ = (cx, event);
    }

    /// Typed text for the focused widget, bubbling like key events.
    fn on_text(&mut self, cx: &mut EventCtx<'_>, text: &str) {
        let _ = (cx, text);
    }

    /// The focused widget's default action: Enter / Space, a gamepad "A", or
    /// [`Ui::activate_focused`](crate::Ui::activate_focused). Call
    /// [`EventCtx::set_handled`] when it did something.
    fn on_activate(&mut self, cx: &mut EventCtx<'_>) {
        let _ = cx;
    }

    /// A message another widget (or this one) sent with
    /// [`EventCtx::send_message`] or [`InsertCtx::send_message`]; downcast it
    /// to the types the widget understands and ignore the rest.
    fn on_message(&mut self, cx: &mut EventCtx<'_>, message: &dyn Any) {
        let _ = (cx, message);
    }

    /// An animation frame: `dt` seconds passed (finite, `0.0..=`
    /// [`Ui::MAX_FRAME_TIME`](crate::Ui::MAX_FRAME_TIME)), given by the
    /// host's [`Ui::advance`](crate::Ui::advance). Called only for widgets
    /// that asked with `request_anim_frame` (on [`EventCtx`],
    /// [`LayoutCtx`], [`AnimCtx`] or a `WidgetMut`), once per request: call
    /// [`AnimCtx::request_anim_frame`] again to get the next frame, and
    /// request paint (or [`AnimCtx::request_paint_rect`] for a part) for
    /// what moved. Runs before layout and paint of the same frame, also for
    /// hidden widgets. Change only the widget's own state here; paint from
    /// that state so a full repaint draws the same frame.
    fn on_anim_frame(&mut self, cx: &mut AnimCtx<'_>, dt: f32) {
        let _ = (cx, dt);
    }

    /// Hover / focus / popup status changes (see [`StatusChange`]).
    fn on_status(&mut self, cx: &mut EventCtx<'_>, status: &StatusChange) {
        let _ = (cx, status);
    }

    /// Whether the widget can be the target of pointer input (hit testing,
    /// hover, press, [`Widget::on_pointer`]). Default `true`, so a widget
    /// that implements `on_pointer` gets pointer events with nothing else to
    /// declare; unhandled events bubble to its ancestors. Return `false` for
    /// pointer-transparent widgets (layout containers, labels, decorations)
    /// so hits fall through to what lies below them.
    fn accepts_pointer(&self) -> bool {
        true
    }

    /// Whether the widget takes keyboard focus (Tab order, navigation).
    fn accepts_focus(&self) -> bool {
        false
    }

    /// An input-method composition step (see [`ImeEvent`](crate::ImeEvent)),
    /// sent to the focused widget and bubbling like text. The default
    /// treats a commit as typed text ([`Widget::on_text`]) and ignores the
    /// rest; a text field shows the composition at its caret.
    fn on_ime(&mut self, cx: &mut EventCtx<'_>, event: &crate::input::ImeEvent) {
        if let crate::input::ImeEvent::Commit(text) = event {
            self.on_text(cx, text);
        }
    }

    /// Where the text cursor is, canvas texels, for a widget laid out at
    /// `rect` (canvas texels): the host places the IME's candidate window
    /// there ([`Ui::ime_cursor_area`](crate::Ui::ime_cursor_area)). `None`
    /// (the default) for widgets without a text cursor.
    fn ime_cursor_area(&self, rect: Rect) -> Option<Rect> {
        let _ = rect;
        None
    }

    /// Whether a press on this widget (or on a descendant that takes no
    /// focus) leaves keyboard focus where it is. By default a press moves
    /// focus to the nearest focusable widget under the pointer, or clears
    /// it; an on-surface keyboard returns `true`, so typing on it keeps the
    /// focus in the text field it types into (see
    /// [`EventCtx::send_key`]).
    fn keeps_focus_on_press(&self) -> bool {
        false
    }

    /// The hit shape: whether `local` (texels from the widget's top-left; always
    /// inside its `size` rect and its clips when called) hits the widget. The
    /// default is the whole rect; override for rounded corners or curves.
    fn hit_shape_contains(&self, local: Vec2, size: Size) -> bool {
        let _ = (local, size);
        true
    }

    /// The AccessKit role of the widget's node.
    fn accessibility_role(&self) -> accesskit::Role {
        accesskit::Role::GenericContainer
    }

    /// Fills the widget's AccessKit node (label, value, actions, …). Bounds,
    /// children and focus are filled by the accessibility pass.
    fn accessibility(&mut self, cx: &mut AccessCtx<'_>, node: &mut accesskit::Node) {
        let _ = (cx, node);
    }

    /// An assistive-technology request (see [`AccessAction`]), routed by
    /// [`Ui::accessibility_action`](crate::Ui::accessibility_action). Respond
    /// as to the equivalent pointer / keyboard input (same actions emitted)
    /// and call [`EventCtx::set_handled`] when it did something. The default
    /// handles `Click` with [`Widget::on_activate`], `Focus` by requesting
    /// focus (when [`Widget::accepts_focus`]) and `Blur` by resigning it.
    fn on_access_action(&mut self, cx: &mut EventCtx<'_>, action: &AccessAction) {
        match action {
            AccessAction::Click => self.on_activate(cx),
            AccessAction::Focus if self.accepts_focus() => {
                cx.request_focus();
                cx.set_handled();
            }
            AccessAction::Blur if cx.is_focused() => {
                cx.resign_focus();
                cx.set_handled();
            }
            _ => {}
        }
    }

    /// A short name for debugging output.
    fn type_name(&self) -> &'static str {
        std::any::type_name::<Self>()
    }
}

/// The widget's [`Widget::type_name`], so containers holding boxed widgets
/// can derive `Debug`.
impl std::fmt::Debug for dyn Widget {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.type_name())
    }
}

/// Whether `local` lies inside a `size` rect with corners rounded by `radius`
/// texels — a helper for [`Widget::hit_shape_contains`].
pub fn rounded_rect_contains(local: Vec2, size: Size, radius: f32) -> bool {
    let r = radius.max(0.0).min(size.width / 2.0).min(size.height / 2.0);
    if !(local.x >= 0.0 && local.y >= 0.0 && local.x < size.width && local.y < size.height) {
        return false;
    }
    if r <= 0.0 {
        return true;
    }
    // Distance to the inner rect shrunk by r.
    let inner_min = Vec2::splat(r);
    let inner_max = Vec2::new(size.width - r, size.height - r);
    let d = (inner_min - local).max(local - inner_max).max(Vec2::ZERO);
    d.length_squared() <= r * r
}
