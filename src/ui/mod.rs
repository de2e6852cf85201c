//! [`Ui`]: one widget tree with its layout, hit testing and input routing.

mod a11y;
mod anim;
mod geometry;
mod render;
mod routing;
pub(crate) mod state;
#[cfg(test)]
mod tests;

use glam::Vec2;

use geometry::Geometry;
pub use geometry::PaintItem;
use state::UiState;

use crate::geom::{Rect, Size};
use crate::input::{ActionEvent, PointerId, PointerOptions, PopupInfo, PopupOptions};
use crate::layout::BoxConstraints;
use crate::layout::pass::layout_widget;
use crate::tree::{Tree, TreeError, WidgetFlags, WidgetId, WidgetMut};
use crate::widget::{EventCtx, Widget};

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
    tree: Tree,
    st: UiState,
    geo: Geometry,
    a11y: crate::a11y::AccessState,
    gfx: render::Gfx,
    anim: anim::AnimPass,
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
    pub fn new(canvas: Size) -> Ui {
        Ui {
            tree: Tree::default(),
            st: UiState::new(sanitize_canvas(canvas)),
            geo: Geometry::default(),
            a11y: crate::a11y::AccessState::default(),
            gfx: render::Gfx::new(),
            anim: anim::AnimPass::default(),
        }
    }

    /// The canvas size, texels.
    pub fn canvas_size(&self) -> Size {
        self.st.canvas
    }

    /// Resizes the canvas (sanitised like [`Ui::new`]); the root is laid out
    /// again and popups are re-placed at the next update; the next render
    /// resizes the pixel canvas and repaints it whole.
    pub fn set_canvas_size(&mut self, size: Size) {
        let size = sanitize_canvas(size);
        if size != self.st.canvas {
            self.st.canvas = size;
            self.st.canvas_changed = true;
            for p in &mut self.st.popups {
                p.dirty = true;
            }
            self.tree.geometry_dirty = true;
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
        if let Some(old) = self.st.root.take() {
            let _ = self.tree.remove(old);
        }
        // A detached insert fails only when the arena is full (every slot
        // live or retired); slot `u32::MAX` is never issued, so the fallback
        // reads as a stale id everywhere.
        let id = self
            .tree
            .insert(widget, None, None)
            .unwrap_or(WidgetId::new(u32::MAX, u32::MAX));
        self.st.root = Some(id);
        self.prune();
        id
    }

    /// The base layer's root, if any.
    pub fn root(&self) -> Option<WidgetId> {
        self.st.root.filter(|r| self.tree.contains(*r))
    }

    /// Whether `id` names a live widget.
    pub fn contains(&self, id: WidgetId) -> bool {
        self.tree.contains(id)
    }

    /// Number of live widgets (all layers).
    pub fn len(&self) -> usize {
        self.tree.len()
    }

    /// True when the tree holds no widget.
    pub fn is_empty(&self) -> bool {
        self.tree.len() == 0
    }

    /// Appends a child to `parent`.
    pub fn add_child(
        &mut self,
        parent: WidgetId,
        widget: impl Widget,
    ) -> Result<WidgetId, TreeError> {
        self.tree.insert(Box::new(widget), Some(parent), None)
    }

    /// Inserts a child of `parent` at `index` (0 = first).
    pub fn insert_child(
        &mut self,
        parent: WidgetId,
        index: usize,
        widget: impl Widget,
    ) -> Result<WidgetId, TreeError> {
        self.tree
            .insert(Box::new(widget), Some(parent), Some(index))
    }

    /// Removes a widget and its whole subtree (also a root or a popup root,
    /// which closes the popup). Hover, press, capture and focus on removed
    /// widgets are dropped; popups they opened are closed.
    pub fn remove(&mut self, id: WidgetId) -> Result<(), TreeError> {
        self.tree.remove(id)?;
        if self.st.root == Some(id) {
            self.st.root = None;
        }
        self.prune();
        Ok(())
    }

    /// Moves `id` (not a root) under `new_parent` at `index` (end when `None`).
    pub fn reparent(
        &mut self,
        id: WidgetId,
        new_parent: WidgetId,
        index: Option<usize>,
    ) -> Result<(), TreeError> {
        self.tree.reparent(id, new_parent, index)
    }

    /// Moves `parent`'s child at index `from` to index `to`.
    pub fn move_child(
        &mut self,
        parent: WidgetId,
        from: usize,
        to: usize,
    ) -> Result<(), TreeError> {
        self.tree.move_child(parent, from, to)
    }

    /// A handle to change a widget (properties, children, the widget itself).
    pub fn widget_mut(&mut self, id: WidgetId) -> Result<WidgetMut<'_>, TreeError> {
        WidgetMut::new(&mut self.tree, id)
    }

    /// Read access to a widget of concrete type `W`.
    pub fn widget<W: Widget>(&self, id: WidgetId) -> Option<&W> {
        let w = self.tree.widget(id)?;
        (w as &dyn std::any::Any).downcast_ref::<W>()
    }

    /// Read access to any widget.
    pub fn widget_dyn(&self, id: WidgetId) -> Option<&dyn Widget> {
        self.tree.widget(id)
    }

    /// The parent of `id` (`None` for roots and stale ids).
    pub fn parent(&self, id: WidgetId) -> Option<WidgetId> {
        self.tree.parent(id)
    }

    /// The children of `id` in tree order (empty for stale ids).
    pub fn children(&self, id: WidgetId) -> &[WidgetId] {
        self.tree.children(id)
    }

    /// The widget's layout rect in canvas texels, as of the last update.
    /// `None` for stale ids and for widgets no update has placed yet (added
    /// since the last update or input call): never a made-up rect at the
    /// canvas corner.
    pub fn rect(&self, id: WidgetId) -> Option<Rect> {
        self.tree.state(id).filter(|s| s.placed).map(|s| s.abs_rect)
    }

    /// The widget's effective clip (intersection of its ancestors' clips and
    /// the canvas), canvas texels, as of the last update; `None` like
    /// [`Ui::rect`].
    pub fn clip_rect(&self, id: WidgetId) -> Option<Rect> {
        self.tree
            .state(id)
            .filter(|s| s.placed)
            .map(|s| s.clip_rect)
    }

    /// Whether the widget and all its ancestors are visible (last update).
    pub fn is_visible(&self, id: WidgetId) -> bool {
        self.tree.state(id).is_some_and(|s| s.eff_visible)
    }

    /// Whether the widget and all its ancestors are enabled (last update).
    pub fn is_enabled(&self, id: WidgetId) -> bool {
        self.tree.state(id).is_some_and(|s| s.eff_enabled)
    }

    /// The widget's layer: 0 for the base tree, `i + 1` for the `i`-th open popup.
    pub fn layer(&self, id: WidgetId) -> Option<u16> {
        self.tree.state(id).map(|s| s.layer)
    }

    /// The widget's invalidation flags.
    pub fn flags(&self, id: WidgetId) -> Option<WidgetFlags> {
        self.tree.state(id).map(|s| s.flags)
    }

    /// Whether anything needs repainting.
    pub fn needs_paint(&self) -> bool {
        self.st
            .root
            .into_iter()
            .chain(self.st.popups.iter().map(|p| p.root))
            .any(|r| self.tree.state(r).is_some_and(|s| s.flags.needs_paint()))
            || !self.tree.damage.is_empty()
    }

    /// Takes the texel rects whose pixels changed for geometric reasons since
    /// the last call: old and new paint bounds of moved / resized / shown /
    /// hidden widgets, removed widgets and closed popups (clipped to their
    /// clips). Widgets that only requested paint are found through their
    /// flags. [`Ui::render`] consumes this itself; call it only when driving
    /// your own renderer.
    pub fn drain_damage(&mut self) -> std::vec::Drain<'_, Rect> {
        self.tree.damage.drain(..)
    }

    /// Visible widgets in paint order (back to front: layer, then z-index among
    /// siblings, then tree order) — the exact reverse of hit-test order.
    pub fn paint_order(&self) -> &[PaintItem] {
        &self.geo.items
    }

    // ----- passes ------------------------------------------------------------

    /// Brings layout, positions, clips, the paint order and the hit index up to
    /// date. Only widgets that asked for layout (and their ancestors) run
    /// [`Widget::layout`]. Does nothing (and allocates nothing) when nothing
    /// changed.
    ///
    /// # Frame order
    ///
    /// 1. **Input** ([`Ui::pointer_event`], [`Ui::key_event`], …): handlers
    ///    run as events arrive, against current geometry.
    /// 2. **Animation** ([`Ui::advance`]`(dt)`, time from the host): the
    ///    widgets that requested a frame run
    ///    [`Widget::on_anim_frame`]; nothing is
    ///    walked when nothing animates.
    /// 3. **Update** (this method): layout of what asked, then compose
    ///    (absolute rects, clips, paint order, hit index, geometric damage).
    /// 4. **Paint** ([`Ui::render`], which runs this update first): only the
    ///    damaged rects.
    /// 5. **Accessibility** ([`Ui::accessibility_update`]): the nodes that
    ///    changed.
    pub fn update(&mut self) {
        for _ in 0..4 {
            self.prune();
            self.layout_roots();
            if !self.tree.geometry_dirty {
                break;
            }
            self.geo.rebuild(&mut self.tree, &self.st);
            self.validate_interaction();
        }
        // Handlers run by the last validation (status changes) may have edited
        // the tree again. Bring geometry up to date once more without running
        // handlers, so painting and hit testing never see a stale paint order
        // (a render would otherwise differ from a full repaint, whose own
        // update brings the tree up to date first); hover / focus validation
        // catches up at the next update.
        if self.tree.geometry_dirty {
            self.prune();
            self.layout_roots();
            self.geo.rebuild(&mut self.tree, &self.st);
        }
    }

    fn layout_roots(&mut self) {
        let canvas = self.st.canvas;
        if let Some(root) = self.root() {
            layout_widget(
                &mut self.tree,
                &self.gfx.text,
                root,
                BoxConstraints::tight(canvas),
            );
        }
        for i in 0..self.st.popups.len() {
            let p = &self.st.popups[i];
            let (root, opts) = (p.root, p.options);
            let min_w = if opts.match_anchor_width && opts.anchor.width().is_finite() {
                opts.anchor.width().max(0.0).min(canvas.width)
            } else {
                0.0
            };
            let bc = BoxConstraints::new(Size::new(min_w, 0.0), canvas);
            let size = layout_widget(&mut self.tree, &self.gfx.text, root, bc);
            let rect = crate::input::place_popup(opts.anchor, size, canvas);
            let p = &mut self.st.popups[i];
            if p.dirty || p.rect != rect {
                p.dirty = false;
                p.rect = rect;
                if let Some(n) = self.tree.get_mut(root) {
                    n.st.origin = rect.min;
                    n.st.size = rect.size();
                }
                self.tree.geometry_dirty = true;
            }
        }
        self.st.canvas_changed = false;
    }

    /// Drops stale ids from input state and closes popups whose root or owner
    /// is gone.
    fn prune(&mut self) {
        while self.tree.removed_since_prune {
            self.tree.removed_since_prune = false;
            let tree = &self.tree;
            if self.st.root.is_some_and(|r| !tree.contains(r)) {
                self.st.root = None;
            }
            let alive = |id: Option<WidgetId>| id.filter(|i| tree.contains(*i));
            for p in &mut self.st.pointers {
                p.hovered = alive(p.hovered);
                p.capture = alive(p.capture);
                if p.press.is_some_and(|pr| !tree.contains(pr.widget)) {
                    p.press = None;
                }
            }
            self.st.focus = alive(self.st.focus);
            self.tree.prune_access_names();
            let tree = &self.tree;
            let mut orphaned = smallvec::SmallVec::<[WidgetId; 2]>::new();
            let mut gone = smallvec::SmallVec::<[crate::geom::Rect; 2]>::new();
            self.st.popups.retain(|p| {
                if !tree.contains(p.root) {
                    if !p.rect.is_empty() {
                        gone.push(p.rect);
                    }
                    return false;
                }
                if p.owner.is_some_and(|o| !tree.contains(o)) {
                    orphaned.push(p.root);
                }
                true
            });
            self.tree.damage.extend(gone);
            for root in orphaned {
                // Removing sets `removed_since_prune` again, so the loop runs
                // until nothing refers to a dead widget.
                let _ = self.tree.remove(root);
            }
        }
    }

    /// Focus, hover and capture may not stay on hidden or disabled widgets.
    fn validate_interaction(&mut self) {
        if let Some(f) = self.st.focus
            && !self.can_focus(f)
        {
            self.set_focus_internal(None);
        }
        let tree = &self.tree;
        let usable = |id: WidgetId| {
            tree.state(id)
                .is_some_and(|s| s.eff_visible && s.eff_enabled)
        };
        let mut lost_hover = smallvec::SmallVec::<[(PointerId, WidgetId); 2]>::new();
        for p in &mut self.st.pointers {
            if let Some(h) = p.hovered
                && !usable(h)
            {
                lost_hover.push((p.id, h));
            }
            if p.capture.is_some_and(|c| !usable(c)) {
                p.capture = None;
                p.press = None;
            }
        }
        // A popup belongs to its owner's interaction: a dropdown disabled or
        // hidden while its list is open must not keep accepting choices.
        let orphaned: smallvec::SmallVec<[WidgetId; 2]> = self
            .st
            .popups
            .iter()
            .filter(|p| p.owner.is_some_and(|o| !usable(o)))
            .map(|p| p.root)
            .collect();
        for (p, _) in lost_hover {
            self.set_hover(p, None);
        }
        for root in orphaned {
            self.close_popup_now(root);
        }
        self.process_pending();
    }

    /// True when `id` accepts focus and it and its ancestors are visible and enabled.
    fn can_focus(&self, id: WidgetId) -> bool {
        if !self.tree.widget(id).is_some_and(|w| w.accepts_focus()) {
            return false;
        }
        let mut cur = Some(id);
        while let Some(c) = cur {
            match self.tree.state(c) {
                Some(s) if s.visible && s.enabled => cur = self.tree.parent(c),
                _ => return false,
            }
        }
        true
    }

    // ----- hit testing -------------------------------------------------------

    /// The frontmost visible, enabled, pointer-accepting widget whose hit shape
    /// contains `point` (canvas texels) and whose every ancestor clip (and the
    /// canvas) contains it. Order: layer, then z-index among siblings, then
    /// tree order (later is in front). Uses the geometry of the last update;
    /// non-finite points hit nothing. Allocation-free.
    pub fn hit_test(&self, point: Vec2) -> Option<WidgetId> {
        self.geo.hit.hit(&self.tree, point).map(|e| e.id)
    }

    /// Like [`Ui::hit_test`]; when nothing is directly under `point`, the
    /// pointer-accepting widget whose visible rect is nearest within `radius`
    /// texels (ties go to the one in front).
    pub fn hit_test_with_radius(&self, point: Vec2, radius: f32) -> Option<WidgetId> {
        self.geo
            .hit
            .hit_radius(&self.tree, point, radius)
            .map(|e| e.id)
    }

    /// Every widget [`Ui::hit_test`] would accept at `point`, front to back.
    pub fn hit_test_all(&self, point: Vec2) -> Vec<WidgetId> {
        let mut out = Vec::new();
        self.geo.hit.hit_all(&self.tree, point, &mut out);
        out
    }

    /// [`Ui::hit_test_all`] into a reused buffer (cleared first).
    pub fn hit_test_all_into(&self, point: Vec2, out: &mut Vec<WidgetId>) {
        out.clear();
        self.geo.hit.hit_all(&self.tree, point, out);
    }

    // ----- pointers ------------------------------------------------------------

    /// Sets per-pointer options (drag threshold, search radius). Non-finite or
    /// negative values are treated as 0.
    pub fn set_pointer_options(&mut self, pointer: PointerId, options: PointerOptions) {
        let f = |v: f32| if v.is_finite() && v > 0.0 { v } else { 0.0 };
        self.st.pointer_mut(pointer).options = PointerOptions {
            drag_threshold: f(options.drag_threshold),
            search_radius: f(options.search_radius),
        };
    }

    /// The options of a pointer (defaults for one never seen).
    pub fn pointer_options(&self, pointer: PointerId) -> PointerOptions {
        self.st
            .pointer(pointer)
            .map(|p| p.options)
            .unwrap_or_default()
    }

    // The queries below filter by liveness: a widget removed through a
    // `WidgetMut` handle (`remove_child`) is only pruned from the input state
    // at the next update or input, and a stale id must never be reported.

    /// The widget a pointer hovers.
    pub fn hovered(&self, pointer: PointerId) -> Option<WidgetId> {
        self.live(self.st.pointer(pointer).and_then(|p| p.hovered))
    }

    /// The widget holding a pointer's capture.
    pub fn captured(&self, pointer: PointerId) -> Option<WidgetId> {
        self.live(self.st.pointer(pointer).and_then(|p| p.capture))
    }

    /// The widget a pointer is pressing (it gets the click on release).
    pub fn pressed(&self, pointer: PointerId) -> Option<WidgetId> {
        self.live(
            self.st
                .pointer(pointer)
                .and_then(|p| p.press.map(|pr| pr.widget)),
        )
    }

    fn live(&self, id: Option<WidgetId>) -> Option<WidgetId> {
        id.filter(|i| self.tree.contains(*i))
    }

    /// The last position of a pointer, canvas texels (`None` after `Leave`).
    pub fn pointer_position(&self, pointer: PointerId) -> Option<Vec2> {
        self.st.pointer(pointer).and_then(|p| p.position)
    }

    // ----- focus ------------------------------------------------------------------

    /// The widget with keyboard focus.
    pub fn focused(&self) -> Option<WidgetId> {
        self.st.focus.filter(|f| self.tree.contains(*f))
    }

    /// Focuses a widget (`None` clears focus). Errors for stale ids and for
    /// widgets that are hidden, disabled or do not accept focus.
    pub fn set_focus(&mut self, id: Option<WidgetId>) -> Result<(), TreeError> {
        if let Some(id) = id {
            if !self.tree.contains(id) {
                return Err(TreeError::StaleId(id));
            }
            if !self.can_focus(id) {
                return Err(TreeError::NotFocusable(id));
            }
        }
        self.set_focus_internal(id);
        self.process_pending();
        Ok(())
    }

    // ----- popups ---------------------------------------------------------------

    /// Opens a popup with `content` as its root on a new topmost layer, placed
    /// at the next update (see [`place_popup`](crate::input::place_popup); until then its rects
    /// are `None`). A popup a widget opens from an input handler
    /// ([`EventCtx::open_popup`]) is placed before that input call returns. `owner` (if any) is told
    /// when it closes and closing follows it when it is removed.
    pub fn open_popup(
        &mut self,
        owner: Option<WidgetId>,
        content: impl Widget,
        options: PopupOptions,
    ) -> Result<WidgetId, TreeError> {
        if let Some(o) = owner
            && !self.tree.contains(o)
        {
            return Err(TreeError::StaleId(o));
        }
        Ok(crate::widget::open_popup(
            &mut self.tree,
            &mut self.st,
            owner,
            Box::new(content),
            options,
        ))
    }

    /// Closes a popup by its root id; false when no such popup is open.
    pub fn close_popup(&mut self, root: WidgetId) -> bool {
        let closed = self.close_popup_now(root);
        self.process_pending();
        closed
    }

    /// Closes the topmost popup; false when none is open.
    pub fn close_topmost_popup(&mut self) -> bool {
        let closed = self.close_topmost_inner();
        self.process_pending();
        closed
    }

    /// The open popups, bottom to top. A popup whose root or owner was just
    /// removed through a `WidgetMut` handle is closing (at the next update)
    /// and is not listed.
    pub fn popups(&self) -> impl Iterator<Item = PopupInfo> + '_ {
        let tree = &self.tree;
        self.st
            .popups
            .iter()
            .enumerate()
            .filter(move |(_, p)| tree.contains(p.root) && p.owner.is_none_or(|o| tree.contains(o)))
            .map(|(i, p)| PopupInfo {
                root: p.root,
                owner: p.owner,
                layer: (i + 1).min(u16::MAX as usize) as u16,
                rect: p.rect,
                close: p.options.close,
            })
    }

    // ----- actions -----------------------------------------------------------------

    /// The oldest queued action, if any.
    pub fn pop_action(&mut self) -> Option<ActionEvent> {
        self.st.actions.pop_front()
    }

    /// Every queued action, oldest first.
    pub fn drain_actions(&mut self) -> impl Iterator<Item = ActionEvent> + '_ {
        self.st.actions.drain(..)
    }

    // ----- painting (driven by the render pass) -------------------------------------

    /// Runs a handler on one widget with an event context; returns whether it
    /// set `handled`, or `None` if the widget is gone or busy.
    fn with_event_ctx(
        &mut self,
        id: WidgetId,
        pointer: Option<PointerId>,
        f: impl FnOnce(&mut dyn Widget, &mut EventCtx<'_>),
    ) -> Option<bool> {
        let mut w = self.tree.take_widget(id)?;
        let handled = {
            let mut cx = EventCtx {
                tree: &mut self.tree,
                state: &mut self.st,
                text: &self.gfx.text,
                id,
                pointer,
                handled: false,
            };
            f(&mut *w, &mut cx);
            cx.handled
        };
        self.tree.put_widget(id, w);
        Some(handled)
    }
}

impl std::fmt::Debug for Ui {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Ui")
            .field("canvas", &self.st.canvas)
            .field("widgets", &self.tree.len())
            .field("root", &self.st.root)
            .field("focus", &self.st.focus)
            .field("popups", &self.st.popups.len())
            .finish()
    }
}
