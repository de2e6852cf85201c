//! The contexts handed to widget methods. Fields are private so later passes
//! (text measuring, painting, accessibility) can add accessors without
//! breaking widgets.

use std::any::Any;

use glam::Vec2;

use super::layout::layout_widget;
use super::{Motion, Widget};
use crate::geom::{Rect, Size};
use crate::input::popup::{open_popup, owned_by};
use crate::input::state::UiState;
use crate::input::{Action, ActionEvent, KeyEvent, PointerId, PopupOptions};
use crate::layout::BoxConstraints;
use crate::render::{Painter, TextSystem};
use crate::tree::node::NodeState;
use crate::tree::{ChildIds, Deferred, Tree, TreeError, WidgetFlags, WidgetId, WidgetMut};

/// Given to [`Widget::on_insert`]: add the widget's initial children.
pub struct InsertCtx<'a> {
    pub(crate) tree: &'a mut Tree,
    pub(crate) id: WidgetId,
}

impl InsertCtx<'_> {
    /// The widget being inserted.
    pub fn id(&self) -> WidgetId {
        self.id
    }

    /// Appends a child (its own `on_insert` runs first) and returns its id.
    pub fn add_child(&mut self, widget: impl Widget) -> WidgetId {
        self.add_child_boxed(Box::new(widget))
    }

    /// [`InsertCtx::add_child`] for an already boxed widget.
    pub fn add_child_boxed(&mut self, widget: Box<dyn Widget>) -> WidgetId {
        // The parent was inserted just before this call; it cannot be stale.
        self.tree
            .insert(widget, Some(self.id), None)
            .unwrap_or(self.id)
    }

    /// Sends `message` to `target`'s [`Widget::on_message`], like
    /// [`EventCtx::send_message`] (e.g. a list item telling its owner its id).
    pub fn send_message(&mut self, target: WidgetId, message: impl Any + Send) {
        queue_message(self.tree, target, Box::new(message));
    }
}

fn queue_message(tree: &mut Tree, target: WidgetId, payload: Box<dyn Any + Send>) {
    tree.deferred
        .push_back(Deferred::Message { target, payload });
}

/// Given to [`Widget::layout`]: lay out and place children, in texels.
pub struct LayoutCtx<'a> {
    pub(crate) tree: &'a mut Tree,
    pub(crate) text: &'a TextSystem,
    pub(crate) id: WidgetId,
}

impl LayoutCtx<'_> {
    /// The widget being laid out.
    pub fn id(&self) -> WidgetId {
        self.id
    }

    /// The UI's fonts, for measuring text (e.g.
    /// [`CachedText::layout`](crate::CachedText::layout) with the width
    /// offered by the constraints).
    pub fn text(&self) -> &TextSystem {
        self.text
    }

    /// The widget's children in tree order (a copy, so children can be laid
    /// out while iterating).
    pub fn children(&self) -> ChildIds {
        ChildIds::from_slice(self.tree.children(self.id))
    }

    /// Lays out a child under `bc` and returns its size, texels. Cached: a
    /// child that did not ask for layout and gets the same constraints as last
    /// time is not called again. Returns zero for an id that is not a child.
    pub fn layout_child(&mut self, child: WidgetId, bc: BoxConstraints) -> Size {
        if self.tree.parent(child) != Some(self.id) {
            return Size::ZERO;
        }
        layout_widget(self.tree, self.text, child, bc)
    }

    /// Places a child's top-left corner at `origin`, texels relative to this
    /// widget's top-left corner (before this widget's scroll offset). A child
    /// that is never placed stays where it was last placed (initially 0,0).
    pub fn place_child(&mut self, child: WidgetId, origin: Vec2) {
        if self.tree.parent(child) != Some(self.id) || !origin.is_finite() {
            return;
        }
        if let Some(n) = self.tree.get_mut(child)
            && n.st.origin != origin
        {
            n.st.origin = origin;
            self.tree.note_moved(child);
        }
    }

    /// A child's size from its last layout, texels.
    pub fn child_size(&self, child: WidgetId) -> Size {
        self.tree.state(child).map_or(Size::ZERO, |s| s.size)
    }

    /// Whether a child's own visibility flag is set (hidden children keep their
    /// space unless the container chooses to skip them).
    pub fn is_child_visible(&self, child: WidgetId) -> bool {
        self.tree.state(child).is_some_and(|s| s.visible)
    }

    /// Clips this widget's descendants to its rect (painting and hit testing).
    pub fn set_clip(&mut self, clip: bool) {
        if let Ok(mut h) = WidgetMut::new(self.tree, self.id) {
            h.set_clip(clip);
        }
    }

    /// The current scroll offset (children are drawn moved by `-offset`), texels.
    pub fn scroll_offset(&self) -> Vec2 {
        self.tree
            .state(self.id)
            .map_or(Vec2::ZERO, |s| s.scroll_offset)
    }

    /// Sets the scroll offset (e.g. clamped after the content shrank).
    pub fn set_scroll_offset(&mut self, offset: Vec2) {
        if let Ok(mut h) = WidgetMut::new(self.tree, self.id) {
            h.set_scroll_offset(offset);
        }
    }
}

/// Given to event handlers ([`Widget::on_pointer`], [`Widget::on_key`], …):
/// change own state, request passes, steer input, emit actions.
///
/// A handler changes its own widget and what it owns — its subtree and the
/// popups it opened — directly ([`EventCtx::add_child`],
/// [`EventCtx::widget_mut`], removing a descendant). Everything that reaches
/// further waits in one queue for the mutate pass, which applies it in the
/// order asked once the handlers of the event returned, before the input call
/// returns: messages ([`EventCtx::send_message`]), edits of other widgets
/// ([`EventCtx::mutate_later`]), removals of this widget, an ancestor or any
/// other widget ([`EventCtx::remove`]), focus and popup-close requests. So no
/// handler sees the tree change under it mid-event.
pub struct EventCtx<'a> {
    pub(crate) tree: &'a mut Tree,
    pub(crate) state: &'a mut UiState,
    pub(crate) text: &'a TextSystem,
    pub(crate) id: WidgetId,
    pub(crate) pointer: Option<PointerId>,
    pub(crate) handled: bool,
}

impl EventCtx<'_> {
    /// The UI's fonts, e.g. to map a pointer x to a caret position with the
    /// widget's [`TextLayout`](crate::TextLayout).
    pub fn text(&self) -> &TextSystem {
        self.text
    }

    /// The canvas size, texels.
    pub fn canvas_size(&self) -> Size {
        self.state.canvas
    }

    /// The pointer of the current event, if it is a pointer event.
    pub fn pointer(&self) -> Option<PointerId> {
        self.pointer
    }

    /// Stops bubbling: ancestors will not see this event, and the `Ui` reports
    /// it as consumed.
    pub fn set_handled(&mut self) {
        self.handled = true;
    }

    /// Whether [`EventCtx::set_handled`] was called for this event.
    pub fn is_handled(&self) -> bool {
        self.handled
    }

    /// Withdraws this widget's pending animation-frame request (e.g. a caret
    /// that stops blinking on focus loss), so
    /// [`Ui::is_animating`](crate::Ui::is_animating) turns false at once when
    /// nothing else animates.
    pub fn cancel_anim_frame(&mut self) {
        self.tree.cancel_anim(self.id);
    }

    /// Routes the current pointer to this widget until it is released or
    /// cancelled, wherever it goes (also outside the canvas). A press captures
    /// the pressed widget implicitly; call this from an ancestor to take the
    /// capture and the press over, while the button is held: during the
    /// `Down` bubble (the press is then the ancestor's from the start, its
    /// `Click` included), or during a `Move` (e.g. a scroll view once a drag
    /// passes its threshold; that press then clicks nothing). Either way the
    /// widget that held the capture hears `Cancel` (bubbling up to, not
    /// including, this widget), so a button under a scrolling finger drops
    /// its press. Applied when the handler returns; the last request of an
    /// event wins. Ignored from other events, and during a `Move` of a
    /// pointer that is not pressed.
    pub fn capture_pointer(&mut self) {
        self.request_capture(Some(self.id));
    }

    /// Gives up the capture of the current pointer, during its `Down` or a
    /// `Move` while pressed (hover follows the pointer again; the press ends
    /// and produces no click). When another widget held the capture, it
    /// hears `Cancel`.
    pub fn release_pointer(&mut self) {
        self.request_capture(None);
    }

    fn request_capture(&mut self, to: Option<WidgetId>) {
        if let Some(pointer) = self.pointer {
            self.state.pending.capture = Some(crate::input::state::CaptureRequest {
                pointer,
                to,
                by: self.id,
            });
        }
    }

    /// Where the current pointer's press began, canvas texels, while its
    /// button is held (whichever widget it pressed). Lets an ancestor such as a
    /// scroll view turn a drag that started on a child into scrolling, even
    /// when the child handled the `Down`. `None` when not pressed.
    pub fn press_origin(&self) -> Option<Vec2> {
        self.pointer
            .and_then(|p| self.state.pointer(p))
            .and_then(|p| p.press.map(|pr| pr.origin))
    }

    /// Whether the current pointer is captured by this widget.
    pub fn has_capture(&self) -> bool {
        self.pointer.is_some_and(|p| self.has_capture_of(p))
    }

    /// Whether `pointer` (any pointer, not only the current event's) is
    /// captured by this widget: e.g. a slider dragged by one hand checks
    /// that this drag is still live before it ignores another hand's press.
    pub fn has_capture_of(&self, pointer: PointerId) -> bool {
        self.state
            .pointer(pointer)
            .is_some_and(|p| p.capture == Some(self.id))
    }

    /// Asks for keyboard focus (applied after the handler returns).
    pub fn request_focus(&mut self) {
        self.tree.queue_focus(Some(self.id));
    }

    /// Sends a key event to the focused widget, as if the host had called
    /// [`Ui::key_event`](crate::Ui::key_event) right after this input call:
    /// the same routing (bubbling, Tab / Enter / Escape / arrows when
    /// unhandled). For on-surface keyboards; combine with
    /// [`Widget::keeps_focus_on_press`](crate::Widget::keeps_focus_on_press)
    /// so pressing the keyboard does not take the focus away. At most 64
    /// events per input call are fed; more are dropped.
    pub fn send_key(&mut self, event: KeyEvent) {
        self.state.inject_key(event);
    }

    /// Sends typed text to the focused widget, as if the host had called
    /// [`Ui::text_event`](crate::Ui::text_event) right after this input
    /// call (see [`send_key`](Self::send_key)). Empty text is ignored.
    pub fn send_text(&mut self, text: &str) {
        self.state.inject_text(text);
    }

    /// Gives up keyboard focus if this widget has it.
    pub fn resign_focus(&mut self) {
        if self.state.focus == Some(self.id) {
            self.tree.queue_focus(None);
        }
    }

    /// Marks the widget "active" (e.g. a dropdown while its list is open);
    /// visible to painting as [`PaintCtx::is_active`].
    pub fn set_active(&mut self, active: bool) {
        if let Some(n) = self.tree.get_mut(self.id)
            && n.st.active != active
        {
            n.st.active = active;
            // Painting reads `active` from the widget's state: a repaint is
            // all it takes, no compose.
            self.tree.mark(self.id, WidgetFlags::REQUEST_PAINT);
        }
    }

    /// Sends `message` (any `Send` value) to `target`'s
    /// [`Widget::on_message`]. Delivery happens after this handler returns,
    /// before the input call that ran it returns, in the order sent;
    /// messages to removed widgets are dropped. Widgets that cooperate (a
    /// dropdown and its popup list) talk this way instead of sharing state.
    pub fn send_message(&mut self, target: WidgetId, message: impl Any + Send) {
        queue_message(self.tree, target, Box::new(message));
    }

    /// Queues an action for the app, tagged with this widget's id.
    pub fn emit(&mut self, action: Action) {
        self.state.actions.push_back(ActionEvent {
            widget: self.id,
            action,
        });
    }

    /// Opens a popup owned by this widget with `content` as its root, on a new
    /// layer above everything open. The content is inserted now (its id is
    /// returned and identifies the popup); it is laid out and placed inside the
    /// canvas (see [`place_popup`](crate::input::place_popup)) before the input call that ran this
    /// handler returns.
    pub fn open_popup(&mut self, content: impl Widget, options: PopupOptions) -> WidgetId {
        // Inserting a detached root cannot fail.
        let Ok(root) = self.tree.insert(Box::new(content), None, None) else {
            return WidgetId::new(u32::MAX, u32::MAX);
        };
        self.tree.geometry_dirty = true;
        open_popup(&mut self.state.popups, Some(self.id), root, options)
    }

    /// Closes a popup by its root id (after the handler returns). Unknown ids
    /// are ignored.
    pub fn close_popup(&mut self, root: WidgetId) {
        self.tree.deferred.push_back(Deferred::ClosePopup(root));
    }

    /// Closes every popup this widget opened.
    pub fn close_own_popups(&mut self) {
        let roots = owned_by(&self.state.popups, self.id).map(Deferred::ClosePopup);
        self.tree.deferred.extend(roots);
    }

    /// Root ids of the popups this widget opened that are still open.
    pub fn own_popups(&self) -> ChildIds {
        owned_by(&self.state.popups, self.id).collect()
    }

    /// The widget's children in tree order.
    pub fn children(&self) -> &[WidgetId] {
        self.tree.children(self.id)
    }

    /// Appends a child to this widget and returns its id.
    pub fn add_child(&mut self, widget: impl Widget) -> WidgetId {
        // This widget is live while its handler runs.
        self.tree
            .insert(Box::new(widget), Some(self.id), None)
            .unwrap_or(self.id)
    }

    /// Inserts a child at `index`.
    pub fn insert_child(
        &mut self,
        index: usize,
        widget: impl Widget,
    ) -> Result<WidgetId, TreeError> {
        self.tree
            .insert(Box::new(widget), Some(self.id), Some(index))
    }

    /// Removes a widget and its subtree — any widget, also this one or an
    /// ancestor. A descendant of this widget goes at once; any other removal
    /// is queued for the mutate pass (see [`EventCtx`]). A widget whose
    /// removal is queued hears no further events (the current one stops
    /// bubbling at it) and is gone when the input call returns.
    /// Errors: [`TreeError::StaleId`] for an id that is not live.
    pub fn remove(&mut self, id: WidgetId) -> Result<(), TreeError> {
        if !self.tree.contains(id) {
            return Err(TreeError::StaleId(id));
        }
        if id != self.id && self.owns(id) && self.tree.is_ancestor_or_self(self.id, id) {
            return self.tree.remove(id);
        }
        self.tree.deferred.push_back(Deferred::Remove(id));
        Ok(())
    }

    /// A handle on a widget this one owns: a descendant, or a widget in a
    /// popup it opened (this widget's own box is busy: use `self`).
    /// Errors: [`TreeError::StaleId`], [`TreeError::Busy`] for this widget,
    /// [`TreeError::NotOwned`] for any other widget — edit those with
    /// [`EventCtx::mutate_later`].
    pub fn widget_mut(&mut self, id: WidgetId) -> Result<WidgetMut<'_>, TreeError> {
        if id == self.id {
            return Err(TreeError::Busy(id));
        }
        if !self.tree.contains(id) {
            return Err(TreeError::StaleId(id));
        }
        if !self.owns(id) {
            return Err(TreeError::NotOwned(id));
        }
        WidgetMut::new(self.tree, id)
    }

    /// Edits any widget (`id`) once the handlers of this event returned:
    /// `edit` runs in the mutate pass with a [`WidgetMut`] on it, in the order
    /// asked among messages and removals, before the input call returns.
    /// Nothing happens if `id` is gone by then. E.g. hiding a sibling:
    /// `cx.mutate_later(other, |mut w| w.set_visible(false))`.
    pub fn mutate_later(
        &mut self,
        id: WidgetId,
        edit: impl FnOnce(WidgetMut<'_>) + Send + 'static,
    ) {
        self.tree.deferred.push_back(Deferred::Edit {
            target: id,
            edit: Box::new(edit),
        });
    }

    /// Whether `id` is below this widget in the logical tree: its parent
    /// chain, where a popup's root counts as a child of the popup's owner,
    /// reaches this widget.
    fn owns(&self, id: WidgetId) -> bool {
        let up = |c: WidgetId| {
            self.tree.parent(c).or_else(|| {
                self.state
                    .popups
                    .iter()
                    .find(|p| p.root == c)
                    .and_then(|p| p.owner)
            })
        };
        let mut cur = up(id);
        // Bounded by the number of widgets: popup owner links could in
        // principle form a loop through an app-opened popup.
        for _ in 0..self.tree.len() {
            match cur {
                Some(c) if c == self.id => return true,
                Some(c) => cur = up(c),
                None => return false,
            }
        }
        false
    }

    /// Another widget's rect in canvas texels, from the last update; `None`
    /// for stale ids and widgets not placed yet.
    pub fn widget_rect(&self, id: WidgetId) -> Option<Rect> {
        self.tree.state(id).filter(|s| s.placed).map(|s| s.abs_rect)
    }

    /// Scrolls this widget's children to `offset` texels (no relayout; paint is
    /// requested). Non-finite offsets are ignored.
    pub fn set_scroll_offset(&mut self, offset: Vec2) {
        if let Ok(mut h) = WidgetMut::new(self.tree, self.id) {
            h.set_scroll_offset(offset);
        }
    }
}

/// Given to [`Widget::paint`]: the painter, positioned and clipped for this
/// widget, and what the widget needs to decide how it looks.
pub struct PaintCtx<'a> {
    pub(crate) tree: &'a Tree,
    pub(crate) state: &'a UiState,
    pub(crate) id: WidgetId,
    /// Computed by the paint pass for this paint (see [`PaintCtx::paint_bounds`]).
    pub(crate) bounds: Rect,
    pub(crate) painter: &'a mut Painter<'a>,
}

impl<'a> PaintCtx<'a> {
    /// The painter for this widget. Coordinates are canvas texels (the same
    /// space as [`PaintCtx::rect`]); drawing is clipped to the widget's paint
    /// bounds ([`Widget::paint_bounds`]) ∩ its effective clip (ancestors'
    /// clips ∩ canvas) ∩ the damage rect being repainted. Clips the widget
    /// pushes nest inside that and cannot widen it.
    pub fn painter(&mut self) -> &mut Painter<'a> {
        self.painter
    }
    /// The UI's fonts (also reachable through the painter), e.g. for
    /// [`CachedText::layout`](crate::CachedText::layout).
    pub fn text(&self) -> &TextSystem {
        self.painter.text_system()
    }
    /// Where the widget may paint, canvas texels: [`Widget::paint_bounds`] of
    /// its rect ∩ its effective clip.
    pub fn paint_bounds(&self) -> Rect {
        self.bounds
    }
    /// The effective clip (intersection of ancestor clips and the canvas), texels.
    pub fn clip_rect(&self) -> Rect {
        self.node().map_or(Rect::ZERO, |s| s.clip_rect)
    }
    /// Its layer (0 = base, popups above).
    pub fn layer(&self) -> u16 {
        self.node().map_or(0, |s| s.layer)
    }
}

/// Given to [`Widget::on_anim_frame`]: the widget's own state and requests
/// only (no input steering, tree edits or actions).
pub struct AnimCtx<'a> {
    pub(crate) tree: &'a mut Tree,
    pub(crate) state: &'a mut UiState,
    pub(crate) id: WidgetId,
}

impl AnimCtx<'_> {
    /// [`EventCtx::send_key`] from an animation frame (key repeat of an
    /// on-surface keyboard); fed when [`Ui::advance`](crate::Ui::advance)
    /// has run every frame callback.
    pub fn send_key(&mut self, event: KeyEvent) {
        self.state.inject_key(event);
    }

    /// [`EventCtx::send_text`] from an animation frame.
    pub fn send_text(&mut self, text: &str) {
        self.state.inject_text(text);
    }
}

/// Given to [`Widget::accessibility`]; the accessibility pass fills it out.
pub struct AccessCtx<'a> {
    pub(crate) tree: &'a Tree,
    pub(crate) state: &'a UiState,
    pub(crate) id: WidgetId,
}

impl AccessCtx<'_> {
    /// Its children in tree order.
    pub fn children(&self) -> &[WidgetId] {
        self.tree.children(self.id)
    }
}

/// The requests a widget makes about itself, written once for every context
/// that may make them: each sets a `REQUEST_*` flag on the widget, merged up
/// the tree and cleared by the pass that owns it.
macro_rules! paint_and_anim_requests {
    ($($ctx:ident),+) => {$(
        impl $ctx<'_> {
            /// Asks for this widget to be repainted (whole).
            pub fn request_paint(&mut self) {
                self.tree.mark(self.id, WidgetFlags::REQUEST_PAINT);
            }
            /// Asks for one [`Widget::on_anim_frame`] at the next
            /// [`Ui::advance`](crate::Ui::advance) (each request gives one
            /// frame; ask again from the frame to keep animating).
            pub fn request_anim_frame(&mut self) {
                self.tree.mark(self.id, WidgetFlags::REQUEST_ANIM);
            }
            /// Whether widgets animate (see [`Motion`]).
            pub fn motion(&self) -> Motion {
                self.tree.motion
            }
        }
    )+};
}

paint_and_anim_requests!(LayoutCtx, EventCtx, AnimCtx);

/// The requests a widget makes from outside layout (an event or an
/// animation frame), written once for both contexts.
macro_rules! state_change_requests {
    ($($ctx:ident),+) => {$(
        impl $ctx<'_> {
            /// Asks for a repaint of `local` only (texels relative to the
            /// widget's top-left, cut to its paint bounds), e.g. a caret: the
            /// damage is that rect, not the whole widget. Only what changed
            /// inside `local` may differ from the last paint, and the widget's
            /// paint bounds must not change (request a whole repaint then).
            /// Empty or non-finite rects are ignored.
            pub fn request_paint_rect(&mut self, local: Rect) {
                self.tree.mark_paint_rect(self.id, local);
            }
            /// Asks for this widget to be laid out (and repainted) again,
            /// e.g. a label whose text changed or a scroll view moving its
            /// content.
            pub fn request_layout(&mut self) {
                self.tree.mark_layout(self.id);
            }
            /// Asks for this widget's accessibility node to be rebuilt.
            pub fn request_accessibility(&mut self) {
                self.tree.mark(self.id, WidgetFlags::REQUEST_ACCESSIBILITY);
            }
        }
    )+};
}

state_change_requests!(EventCtx, AnimCtx);

/// The getters every context that knows its widget shares, written once:
/// identity, geometry from the last compose pass, and interaction state, all
/// read from the one place it lives (the tree's per-widget state and the
/// `Ui`'s input state), so no context can see a stale copy.
macro_rules! widget_state_getters {
    ($($ctx:ident),+) => {$(
        impl $ctx<'_> {
            /// The widget this context is for.
            pub fn id(&self) -> WidgetId {
                self.id
            }
            fn node(&self) -> Option<&NodeState> {
                self.tree.state(self.id)
            }
            /// Its layout rect in canvas texels, as of the last update
            /// ([`Rect::ZERO`] before the first).
            pub fn rect(&self) -> Rect {
                self.node().map_or(Rect::ZERO, |s| s.abs_rect)
            }
            /// Its size, texels.
            pub fn size(&self) -> Size {
                self.rect().size()
            }
            /// Whether any pointer hovers it.
            pub fn is_hovered(&self) -> bool {
                self.state.is_hovered(self.id)
            }
            /// Whether any pointer is pressing it.
            pub fn is_pressed(&self) -> bool {
                self.state.is_pressed(self.id)
            }
            /// Whether it has keyboard focus.
            pub fn is_focused(&self) -> bool {
                self.state.focus == Some(self.id)
            }
            /// Whether it marked itself active ([`EventCtx::set_active`]).
            pub fn is_active(&self) -> bool {
                self.node().is_some_and(|s| s.active)
            }
            /// Whether it or an ancestor is disabled (as of the last update).
            pub fn is_disabled(&self) -> bool {
                self.node().is_some_and(|s| !s.eff_enabled)
            }
            /// Whether it or an ancestor is hidden (as of the last update).
            pub fn is_hidden(&self) -> bool {
                self.node().is_some_and(|s| !s.eff_visible)
            }
            /// Its content's scroll offset (children are drawn moved by
            /// `-offset`), texels: the one value the compose pass uses, set
            /// by `set_scroll_offset` in layout or an event.
            pub fn scroll_offset(&self) -> Vec2 {
                self.node().map_or(Vec2::ZERO, |s| s.scroll_offset)
            }
        }
    )+};
}

widget_state_getters!(EventCtx, PaintCtx, AnimCtx, AccessCtx);

/// The contexts borrow the tree and the input state; their `Debug` shows the
/// widget they are for.
macro_rules! impl_context_debug {
    ($($ctx:ident),* $(,)?) => {$(
        impl std::fmt::Debug for $ctx<'_> {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.debug_struct(stringify!($ctx))
                    .field("id", &self.id)
                    .finish_non_exhaustive()
            }
        }
    )*};
}

impl_context_debug!(InsertCtx, LayoutCtx, EventCtx, PaintCtx, AnimCtx, AccessCtx);
