//! [`Ui`]: one widget tree with its layout, hit testing and input routing —
//! the public API over the passes that do the work (see [`Ui::update`] for
//! their order).

mod a11y;
mod anim;
mod input;
mod render;
#[cfg(test)]
mod tests;

use glam::Vec2;

pub use crate::passes::LimitHits;
use crate::passes::UiCore;
pub use crate::passes::compose::{PaintItem, PaintIter, PaintOrder};

use crate::geom::{Rect, Size};
use crate::input::{ActionEvent, PointerId, PointerOptions, PopupInfo, PopupOptions};
use crate::tree::{TreeError, WidgetFlags, WidgetId, WidgetMut};
use crate::widget::Widget;

/// A retained UI: the widget tree of one canvas, its layout in texels, hit
/// testing, per-pointer input routing, keyboard focus, popups and the action
/// queue.
///
/// Typical frame: feed input ([`Ui::pointer_event`], [`Ui::key_event`],
/// [`Ui::text_event`]) → [`Ui::advance`] (animations, when
/// [`Ui::is_animating`]) → [`Ui::update`] (layout of what changed) → render →
/// drain actions ([`Ui::pop_action`]). Input methods call `update` first, so
/// events are always routed against current geometry.
pub struct Ui {
    /// The state every pass works on; `Ui` adds the public API (see
    /// `passes` for the passes themselves).
    core: UiCore,
}

fn sanitize_canvas(size: Size) -> Size {
    let max = crate::render::MAX_CANVAS_SIDE as f32;
    let f = |v: f32| {
        if v.is_finite() && v > 0.0 {
            v.min(max)
        } else {
            0.0
        }
    };
    Size::new(f(size.width), f(size.height))
}

impl Ui {
    /// An empty UI for a canvas of `canvas` texels. Non-finite or negative
    /// dimensions are treated as 0 (a zero-sized canvas is valid: nothing can
    /// be hit, layout gets zero constraints, rendering paints nothing);
    /// dimensions above [`MAX_CANVAS_SIDE`](crate::render::MAX_CANVAS_SIDE)
    /// are clamped to it. The pixel canvas ([`Ui::canvas`]) is
    /// `canvas` rounded up to whole texels, allocated at the first render.
    pub fn new(canvas: Size) -> Self {
        Self {
            core: UiCore::new(sanitize_canvas(canvas)),
        }
    }

    /// The canvas size, texels.
    pub fn canvas_size(&self) -> Size {
        self.core.st.canvas
    }

    /// Resizes the canvas (sanitised like [`Ui::new`]); the root is laid out
    /// again and popups are re-placed at the next update; the next render
    /// resizes the pixel canvas and repaints it whole.
    pub fn set_canvas_size(&mut self, size: Size) {
        let size = sanitize_canvas(size);
        if size != self.core.st.canvas {
            self.core.st.canvas = size;
            self.core.st.canvas_changed = true;
            self.core.replace_popups();
            self.core.tree.geometry_dirty = true;
        }
    }

    // ----- tree -------------------------------------------------------------

    /// Sets the base layer's root widget, removing the previous root's subtree.
    /// The root is laid out with tight constraints of the canvas size.
    pub fn set_root(&mut self, widget: impl Widget) -> WidgetId {
        self.set_root_boxed(Box::new(widget))
    }

    /// [`Ui::set_root`] for a boxed widget.
    pub fn set_root_boxed(&mut self, widget: Box<dyn Widget>) -> WidgetId {
        if let Some(old) = self.core.st.root.take() {
            let _ = self.core.tree.remove(old);
        }
        // A detached insert fails only when the arena is full (every slot
        // live or retired); slot `u32::MAX` is never issued, so the fallback
        // reads as a stale id everywhere.
        let id = self
            .core
            .tree
            .insert(widget, None, None)
            .unwrap_or(WidgetId::new(u32::MAX, u32::MAX));
        self.core.st.root = Some(id);
        self.core.prune();
        id
    }

    /// The base layer's root, if any.
    pub fn root(&self) -> Option<WidgetId> {
        self.core.root()
    }

    /// Whether `id` names a live widget.
    pub fn contains(&self, id: WidgetId) -> bool {
        self.core.tree.contains(id)
    }

    /// Number of live widgets (all layers).
    pub fn len(&self) -> usize {
        self.core.tree.len()
    }

    /// True when the tree holds no widget.
    pub fn is_empty(&self) -> bool {
        self.core.tree.len() == 0
    }

    /// Appends a child to `parent`.
    pub fn add_child(
        &mut self,
        parent: WidgetId,
        widget: impl Widget,
    ) -> Result<WidgetId, TreeError> {
        self.core.tree.insert(Box::new(widget), Some(parent), None)
    }

    /// Inserts a child of `parent` at `index` (0 = first).
    pub fn insert_child(
        &mut self,
        parent: WidgetId,
        index: usize,
        widget: impl Widget,
    ) -> Result<WidgetId, TreeError> {
        self.core
            .tree
            .insert(Box::new(widget), Some(parent), Some(index))
    }

    /// Removes a widget and its whole subtree (also a root or a popup root,
    /// which closes the popup). Hover, press, capture and focus on removed
    /// widgets are dropped; popups they opened are closed.
    pub fn remove(&mut self, id: WidgetId) -> Result<(), TreeError> {
        self.core.tree.remove(id)?;
        if self.core.st.root == Some(id) {
            self.core.st.root = None;
        }
        self.core.prune();
        Ok(())
    }

    /// Moves `id` (not a root) under `new_parent` at `index` (end when `None`).
    pub fn reparent(
        &mut self,
        id: WidgetId,
        new_parent: WidgetId,
        index: Option<usize>,
    ) -> Result<(), TreeError> {
        self.core.tree.reparent(id, new_parent, index)
    }

    /// Moves `parent`'s child at index `from` to index `to`.
    pub fn move_child(
        &mut self,
        parent: WidgetId,
        from: usize,
        to: usize,
    ) -> Result<(), TreeError> {
        self.core.tree.move_child(parent, from, to)
    }

    /// A handle to change a widget (properties, children, the widget itself).
    pub fn widget_mut(&mut self, id: WidgetId) -> Result<WidgetMut<'_>, TreeError> {
        WidgetMut::new(&mut self.core.tree, id)
    }

    /// Read access to a widget of concrete type `W`.
    pub fn widget<W: Widget>(&self, id: WidgetId) -> Option<&W> {
        let w = self.core.tree.widget(id)?;
        (w as &dyn std::any::Any).downcast_ref::<W>()
    }

    /// Read access to any widget.
    pub fn widget_dyn(&self, id: WidgetId) -> Option<&dyn Widget> {
        self.core.tree.widget(id)
    }

    /// The parent of `id` (`None` for roots and stale ids).
    pub fn parent(&self, id: WidgetId) -> Option<WidgetId> {
        self.core.tree.parent(id)
    }

    /// The children of `id` in tree order (empty for stale ids).
    pub fn children(&self, id: WidgetId) -> &[WidgetId] {
        self.core.tree.children(id)
    }

    /// The widget's layout rect in canvas texels, as of the last update.
    /// `None` for stale ids and for widgets no update has placed yet (added
    /// since the last update or input call): never a made-up rect at the
    /// canvas corner.
    pub fn rect(&self, id: WidgetId) -> Option<Rect> {
        self.core.rect(id)
    }

    /// The scroll offset of `id`'s content (children drawn moved by
    /// `-offset`, e.g. a `ScrollView`'s), texels; `None` for a widget not in
    /// the tree.
    pub fn scroll_offset(&self, id: WidgetId) -> Option<Vec2> {
        self.core.tree.state(id).map(|s| s.scroll_offset)
    }

    /// The widget's effective clip (intersection of its ancestors' clips and
    /// the canvas), canvas texels, as of the last update; `None` like
    /// [`Ui::rect`].
    pub fn clip_rect(&self, id: WidgetId) -> Option<Rect> {
        self.core
            .tree
            .state(id)
            .filter(|s| s.placed)
            .map(|s| s.clip_rect)
    }

    /// Whether the widget and all its ancestors are visible (last update).
    pub fn is_visible(&self, id: WidgetId) -> bool {
        self.core.tree.state(id).is_some_and(|s| s.eff_visible)
    }

    /// Whether the widget and all its ancestors are enabled (last update).
    pub fn is_enabled(&self, id: WidgetId) -> bool {
        self.core.tree.state(id).is_some_and(|s| s.eff_enabled)
    }

    /// The widget's layer: 0 for the base tree, `i + 1` for the `i`-th open popup.
    pub fn layer(&self, id: WidgetId) -> Option<u16> {
        self.core.tree.state(id).map(|s| s.layer)
    }

    /// The widget's invalidation flags.
    pub fn flags(&self, id: WidgetId) -> Option<WidgetFlags> {
        self.core.tree.state(id).map(|s| s.flags)
    }

    /// Whether anything needs repainting.
    pub fn needs_paint(&self) -> bool {
        self.core.needs_paint()
    }

    /// Takes the texel rects whose pixels changed for geometric reasons since
    /// the last call: old and new paint bounds of moved / resized / shown /
    /// hidden widgets, removed widgets and closed popups (clipped to their
    /// clips). Widgets that only requested paint are found through their
    /// flags. [`Ui::render`] consumes this itself; call it only when driving
    /// your own renderer (which does not move pixels: a pending scroll by
    /// copy is returned as the damage of the whole view).
    pub fn drain_damage(&mut self) -> std::vec::Drain<'_, Rect> {
        if let Some(s) = self.core.geo.pending_shift.take() {
            self.core.tree.damage.push(s.outer.to_rect());
        }
        self.core.tree.damage.drain(..)
    }

    /// Visible widgets in paint order (back to front: layer, then z-index among
    /// siblings, then tree order) — the exact reverse of hit-test order.
    pub fn paint_order(&self) -> PaintOrder<'_> {
        PaintOrder::new(&self.core.tree, &self.core.geo.items)
    }

    // ----- passes ------------------------------------------------------------

    /// Brings layout, positions, clips, the paint order and the hit index up to
    /// date. Only widgets that asked for layout (and their ancestors) run
    /// [`Widget::layout`]. Does nothing (and allocates nothing) when nothing
    /// changed.
    ///
    /// # Frame order
    ///
    /// 1. **Input** ([`Ui::pointer_event`], [`Ui::key_event`], …): the event
    ///    pass runs handlers as events arrive, against current geometry; the
    ///    mutate pass then applies what they asked of other widgets (focus,
    ///    popups, messages) and an update follows, before the call returns.
    /// 2. **Animation** ([`Ui::advance`]`(dt)`, time from the host): the
    ///    widgets that requested a frame run
    ///    [`Widget::on_anim_frame`]; nothing is
    ///    walked when nothing animates.
    /// 3. **Update** (this method): prune removed ids, layout of what asked
    ///    (popups placed), compose (absolute rects, clips, paint order, hit
    ///    index, geometric damage), then update-status (focus, hover and
    ///    capture leave hidden or disabled widgets; a widget that loses a
    ///    capture so hears `PointerEventKind::Cancel`). Status handlers may
    ///    change the tree again, so these rounds repeat while it keeps
    ///    changing, at most four times (see [`Ui::limit_hits`]); a last
    ///    layout and compose without handlers follows if it still changed.
    /// 4. **Paint** ([`Ui::render`], which runs this update first): only the
    ///    damaged rects.
    /// 5. **Accessibility** ([`Ui::accessibility_update`]): the nodes that
    ///    changed.
    pub fn update(&mut self) {
        self.core.update();
    }

    /// How often the bounded loops of the passes ran out of rounds since
    /// this `Ui` was made: updates whose status handlers kept changing the
    /// tree, and mutate passes whose widgets kept messaging each other. Zero
    /// in a well-behaved UI; debug builds also print a line the first time.
    pub fn limit_hits(&self) -> LimitHits {
        self.core.limits
    }

    // ----- hit testing -------------------------------------------------------

    /// The frontmost visible, enabled, pointer-accepting widget whose hit shape
    /// contains `point` (canvas texels) and whose every ancestor clip (and the
    /// canvas) contains it. Order: layer, then z-index among siblings, then
    /// tree order (later is in front). Uses the geometry of the last update;
    /// non-finite points hit nothing. Allocation-free.
    pub fn hit_test(&self, point: Vec2) -> Option<WidgetId> {
        self.core.geo.hit.hit(&self.core.tree, point).map(|e| e.id)
    }

    /// Like [`Ui::hit_test`]; when nothing is directly under `point`, the
    /// pointer-accepting widget whose visible rect is nearest within `radius`
    /// texels (ties go to the one in front).
    pub fn hit_test_with_radius(&self, point: Vec2, radius: f32) -> Option<WidgetId> {
        self.core
            .geo
            .hit
            .hit_radius(&self.core.tree, point, radius)
            .map(|e| e.id)
    }

    /// Every widget [`Ui::hit_test`] would accept at `point`, front to back.
    pub fn hit_test_all(&self, point: Vec2) -> Vec<WidgetId> {
        let mut out = Vec::new();
        self.core.geo.hit.hit_all(&self.core.tree, point, &mut out);
        out
    }

    /// [`Ui::hit_test_all`] into a reused buffer (cleared first).
    pub fn hit_test_all_into(&self, point: Vec2, out: &mut Vec<WidgetId>) {
        out.clear();
        self.core.geo.hit.hit_all(&self.core.tree, point, out);
    }

    // ----- pointers ------------------------------------------------------------

    /// Sets per-pointer options (drag threshold, search radius). Non-finite or
    /// negative values are treated as 0.
    pub fn set_pointer_options(&mut self, pointer: PointerId, options: PointerOptions) {
        let f = |v: f32| if v.is_finite() && v > 0.0 { v } else { 0.0 };
        self.core.st.pointer_mut(pointer).options = PointerOptions {
            drag_threshold: f(options.drag_threshold),
            search_radius: f(options.search_radius),
        };
    }

    /// The options of a pointer (defaults for one never seen).
    pub fn pointer_options(&self, pointer: PointerId) -> PointerOptions {
        self.core.pointer_options(pointer)
    }

    // The queries below filter by liveness: a widget removed through a
    // `WidgetMut` handle (`remove_child`) is only pruned from the input state
    // at the next update or input, and a stale id must never be reported.

    /// The widget a pointer hovers.
    pub fn hovered(&self, pointer: PointerId) -> Option<WidgetId> {
        self.live(self.core.st.pointer(pointer).and_then(|p| p.hovered))
    }

    /// The widget holding a pointer's capture.
    pub fn captured(&self, pointer: PointerId) -> Option<WidgetId> {
        self.live(self.core.st.pointer(pointer).and_then(|p| p.capture))
    }

    /// The widget a pointer is pressing (it gets the click on release).
    pub fn pressed(&self, pointer: PointerId) -> Option<WidgetId> {
        self.live(
            self.core
                .st
                .pointer(pointer)
                .and_then(|p| p.press.map(|pr| pr.widget)),
        )
    }

    fn live(&self, id: Option<WidgetId>) -> Option<WidgetId> {
        id.filter(|i| self.core.tree.contains(*i))
    }

    /// The last position of a pointer, canvas texels (`None` after `Leave`).
    pub fn pointer_position(&self, pointer: PointerId) -> Option<Vec2> {
        self.core.pointer_position(pointer)
    }

    // ----- focus ------------------------------------------------------------------

    /// The widget with keyboard focus.
    pub fn focused(&self) -> Option<WidgetId> {
        self.core.focused()
    }

    /// Focuses a widget (`None` clears focus). Errors for stale ids and for
    /// widgets that are hidden, disabled or do not accept focus.
    pub fn set_focus(&mut self, id: Option<WidgetId>) -> Result<(), TreeError> {
        self.core.set_focus(id)
    }

    // ----- popups ---------------------------------------------------------------

    /// Opens a popup with `content` as its root on a new topmost layer, placed
    /// at the next update (see [`place_popup`](crate::input::place_popup); until then its rects
    /// are `None`). A popup a widget opens from an input handler
    /// ([`EventCtx::open_popup`](crate::EventCtx::open_popup)) is placed before that input call returns. `owner` (if any) is told
    /// when it closes and closing follows it when it is removed.
    pub fn open_popup(
        &mut self,
        owner: Option<WidgetId>,
        content: impl Widget,
        options: PopupOptions,
    ) -> Result<WidgetId, TreeError> {
        self.core.open_popup(owner, Box::new(content), options)
    }

    /// Closes a popup by its root id; false when no such popup is open.
    pub fn close_popup(&mut self, root: WidgetId) -> bool {
        self.core.close_popup(root)
    }

    /// Closes the topmost popup; false when none is open.
    pub fn close_topmost_popup(&mut self) -> bool {
        self.core.close_topmost_popup()
    }

    /// The open popups, bottom to top. A popup whose root or owner was just
    /// removed through a `WidgetMut` handle is closing (at the next update)
    /// and is not listed.
    pub fn popups(&self) -> impl Iterator<Item = PopupInfo> + '_ {
        self.core.popups()
    }

    // ----- actions -----------------------------------------------------------------

    /// The oldest queued action, if any.
    pub fn pop_action(&mut self) -> Option<ActionEvent> {
        self.core.st.actions.pop_front()
    }

    /// Every queued action, oldest first.
    pub fn drain_actions(&mut self) -> impl Iterator<Item = ActionEvent> + '_ {
        self.core.st.actions.drain(..)
    }
}

impl std::fmt::Debug for Ui {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Ui")
            .field("canvas", &self.core.st.canvas)
            .field("widgets", &self.core.tree.len())
            .field("root", &self.core.st.root)
            .field("focus", &self.core.st.focus)
            .field("popups", &self.core.st.popups.len())
            .finish()
    }
}
