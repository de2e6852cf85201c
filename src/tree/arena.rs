//! The generational arena holding every widget of one `Ui`.

use super::node::{ChildIds, Node, NodeChildren, NodeState};
use super::{TreeError, WidgetFlags, WidgetId};
use crate::geom::Rect;
use crate::render::CacheLimits;
use crate::widget::{InsertCtx, Widget};

#[derive(Default)]
struct Slot {
    generation: u32,
    node: Option<Node>,
}

/// The widget arena: slots with generations, a free list, parent/child links.
///
/// Ids are never reused. Removing a widget bumps its slot's generation; a
/// slot whose generation reaches `u32::MAX` is retired when that widget is
/// removed (it never returns to the free list), so after 2³² insert/remove
/// cycles of one slot a stale id still names nothing. New slots are created
/// only when the free list is empty, up to [`MAX_SLOTS`]; past that, insert
/// fails with [`TreeError::ArenaFull`] and the tree is unchanged. Memory is
/// one slot per widget alive at the busiest moment (slots are not freed).
///
/// Structural edits keep three things right: the flags (a parent is asked to
/// lay out again when its children change), the damage list (the last visible
/// rect of removed widgets), and `geometry_dirty` (the paint order and hit index
/// must be rebuilt). Edits that only move widgets list them in `moved` instead
/// (the compose pass then walks from those alone).
pub(crate) struct Tree {
    slots: Vec<Slot>,
    free: Vec<u32>,
    len: usize,
    /// Texel rects whose pixels changed for reasons the renderer cannot see in
    /// the flags (moved, resized, hidden or removed widgets, closed popups).
    pub damage: DamageList,
    /// The tree's structure changed (insert, remove, reparent, reorder,
    /// z-index, visibility, enabled, clip flag, popups, canvas): the compose
    /// pass rebuilds the paint order and hit index from scratch.
    pub geometry_dirty: bool,
    /// Widgets whose own origin, size, scroll offset or layout changed since
    /// the last compose while the structure did not (see [`Tree::note_moved`]):
    /// the compose pass re-walks only from these. Unordered, may repeat.
    pub moved: Vec<WidgetId>,
    /// Widgets whose scroll offset changed since the last compose, with the
    /// offset they had then (the first change counts). The compose pass
    /// decides from it whether a scroll moves pixels already drawn
    /// (`Widget::scrolls_by_copy`) or repaints the widget. A side list: few
    /// widgets scroll in any one frame.
    pub scrolled: smallvec::SmallVec<[(WidgetId, glam::Vec2); 2]>,
    /// Widgets were removed since input state was last pruned of stale ids.
    pub removed_since_prune: bool,
    /// What handlers deferred to the mutate pass (messages, edits of widgets
    /// they do not own, removals), in the order asked.
    pub deferred: std::collections::VecDeque<Deferred>,
    /// Accessible names set from outside, by widget. A side table rather
    /// than a `NodeState` field: few widgets have one, and the passes that
    /// walk every node stay as compact as before.
    pub access_names: std::collections::HashMap<WidgetId, AccessName>,
    /// Whether widgets animate (`Ui::set_motion`); here so every context
    /// (layout included) can read it.
    pub motion: crate::widget::Motion,
    /// Partial repaints asked for since the last render (`request_paint_rect`):
    /// per widget, the union of its rects, texels relative to its rect's
    /// top-left. A side list rather than a `NodeState` field: few widgets
    /// (a blinking caret) ask, so nodes stay compact and clearing is O(1).
    /// At most `paint_parts_limit` entries (see `mark_paint_rect`).
    pub paint_parts: smallvec::SmallVec<[(WidgetId, Rect); 2]>,
    /// [`CacheLimits::paint_parts`](crate::render::CacheLimits::paint_parts).
    pub paint_parts_limit: usize,
    /// Slots the arena may create: [`MAX_SLOTS`]; lowered by tests only.
    slot_limit: u32,
}

/// Most slots an arena creates: slot indices are `0..u32::MAX`. Index
/// `u32::MAX` is never issued, so `WidgetId(u32::MAX, u32::MAX)` (raw id
/// `u64::MAX`, the accessibility root's node id) never names a widget.
pub(crate) const MAX_SLOTS: u32 = u32::MAX;

impl Default for Tree {
    fn default() -> Self {
        Self {
            slots: Vec::new(),
            free: Vec::new(),
            len: 0,
            damage: DamageList::default(),
            geometry_dirty: false,
            moved: Vec::new(),
            scrolled: smallvec::SmallVec::new(),
            removed_since_prune: false,
            deferred: std::collections::VecDeque::new(),
            access_names: std::collections::HashMap::new(),
            motion: crate::widget::Motion::default(),
            paint_parts: smallvec::SmallVec::new(),
            paint_parts_limit: CacheLimits::DEFAULT.paint_parts,
            slot_limit: MAX_SLOTS,
        }
    }
}

/// Pending geometric damage, at most `limit` rects: one more folds them all
/// into their bounding rect, so a UI that is never rendered keeps a bounded
/// list and the eventual repaint still covers every changed texel.
pub(crate) struct DamageList {
    rects: Vec<Rect>,
    limit: usize,
}

impl Default for DamageList {
    fn default() -> Self {
        Self {
            rects: Vec::new(),
            limit: CacheLimits::DEFAULT.damage_rects,
        }
    }
}

impl DamageList {
    pub(crate) fn push(&mut self, rect: Rect) {
        if self.rects.len() >= self.limit {
            let all = self
                .rects
                .drain(..)
                .fold(Rect::ZERO, |a, r| a.union(&r))
                .union(&rect);
            self.rects.push(all);
        } else {
            self.rects.push(rect);
        }
    }

    pub(crate) fn extend(&mut self, rects: impl IntoIterator<Item = Rect>) {
        for r in rects {
            self.push(r);
        }
    }

    pub(crate) fn drain(&mut self, range: std::ops::RangeFull) -> std::vec::Drain<'_, Rect> {
        self.rects.drain(range)
    }

    pub(crate) fn clear(&mut self) {
        self.rects.clear();
    }

    pub(crate) fn is_empty(&self) -> bool {
        self.rects.is_empty()
    }

    pub(crate) fn len(&self) -> usize {
        self.rects.len()
    }

    /// Sets the rect limit (at least 1), folding what is over it now; the
    /// storage shrinks to the new limit.
    pub(crate) fn set_limit(&mut self, limit: usize) {
        self.limit = limit.max(1);
        if self.rects.len() > self.limit {
            let all = self.rects.drain(..).fold(Rect::ZERO, |a, r| a.union(&r));
            self.rects.push(all);
        }
        self.rects.shrink_to(self.limit);
    }
}

/// An accessible name given to a widget from outside (`WidgetMut`).
#[derive(Debug, Default)]
pub(crate) struct AccessName {
    /// Replaces the widget's own label.
    pub label: Option<Box<str>>,
    /// The widget whose text names this one (AccessKit `labelled_by`).
    pub labelled_by: Option<WidgetId>,
}

impl AccessName {
    fn is_empty(&self) -> bool {
        self.label.is_none() && self.labelled_by.is_none()
    }
}

/// An edit deferred through `EventCtx::mutate_later`.
pub(crate) type DeferredEdit = Box<dyn FnOnce(super::WidgetMut<'_>) + Send>;

/// One entry of the deferred queue, applied by the mutate pass.
pub(crate) enum Deferred {
    /// A message for `target`'s `Widget::on_message`.
    Message {
        target: WidgetId,
        payload: Box<dyn std::any::Any + Send>,
    },
    /// An edit of `target` through a `WidgetMut`.
    Edit {
        target: WidgetId,
        edit: DeferredEdit,
    },
    /// The removal of `target` and its subtree.
    Remove(WidgetId),
    /// A focus change (`None`: nothing focused); a widget that cannot take
    /// focus when it is applied is not focused.
    Focus(Option<WidgetId>),
    /// Closing the popup rooted at this id (unknown ids are ignored).
    ClosePopup(WidgetId),
}

impl Tree {
    /// Queues a focus change, replacing any not yet applied: the last request
    /// wins, and no widget gains focus only to lose it in the same batch.
    pub(crate) fn queue_focus(&mut self, focus: Option<WidgetId>) {
        self.deferred.retain(|d| !matches!(d, Deferred::Focus(_)));
        self.deferred.push_back(Deferred::Focus(focus));
    }

    /// Whether a queued removal will take `id` (it or an ancestor): such a
    /// widget hears no more events, as if it were gone already.
    pub(crate) fn removal_queued(&self, id: WidgetId) -> bool {
        self.deferred.iter().any(|d| match d {
            Deferred::Remove(t) => self.is_ancestor_or_self(*t, id),
            _ => false,
        })
    }
}

impl Tree {
    pub(crate) fn len(&self) -> usize {
        self.len
    }

    pub(crate) fn contains(&self, id: WidgetId) -> bool {
        self.get(id).is_some()
    }

    pub(crate) fn get(&self, id: WidgetId) -> Option<&Node> {
        let slot = self.slots.get(id.index() as usize)?;
        if slot.generation != id.generation() {
            return None;
        }
        slot.node.as_ref()
    }

    pub(crate) fn get_mut(&mut self, id: WidgetId) -> Option<&mut Node> {
        let slot = self.slots.get_mut(id.index() as usize)?;
        if slot.generation != id.generation() {
            return None;
        }
        slot.node.as_mut()
    }

    pub(crate) fn state(&self, id: WidgetId) -> Option<&NodeState> {
        self.get(id).map(|n| &n.st)
    }

    /// Records that `id`'s origin, size or scroll offset changed, or that it
    /// was laid out again (its paint bounds may follow its state), without a
    /// structural change: the next compose re-walks from it. Past an eighth
    /// of the tree (at least 64) the incremental walk would not pay, so the
    /// whole geometry is marked for a rebuild instead.
    pub(crate) fn note_moved(&mut self, id: WidgetId) {
        if self.geometry_dirty {
            return;
        }
        if self.moved.len() >= (self.len / 8).max(64) {
            self.moved.clear();
            self.geometry_dirty = true;
            return;
        }
        self.moved.push(id);
    }

    /// Whether the compose pass has anything to do.
    pub(crate) fn needs_compose(&self) -> bool {
        self.geometry_dirty || !self.moved.is_empty()
    }

    pub(crate) fn parent(&self, id: WidgetId) -> Option<WidgetId> {
        self.get(id).and_then(|n| n.parent)
    }

    pub(crate) fn children(&self, id: WidgetId) -> &[WidgetId] {
        self.get(id).map_or(&[], |n| n.children.as_slice())
    }

    pub(crate) fn widget(&self, id: WidgetId) -> Option<&dyn Widget> {
        self.get(id).and_then(|n| n.widget.as_deref())
    }

    /// True when `ancestor` is `id` or one of its ancestors.
    pub(crate) fn is_ancestor_or_self(&self, ancestor: WidgetId, id: WidgetId) -> bool {
        let mut cur = Some(id);
        while let Some(c) = cur {
            if c == ancestor {
                return true;
            }
            cur = self.parent(c);
        }
        false
    }

    /// Takes the widget out of its slot while it runs (see [`Node::widget`]).
    pub(crate) fn take_widget(&mut self, id: WidgetId) -> Option<Box<dyn Widget>> {
        self.get_mut(id).and_then(|n| n.widget.take())
    }

    /// Puts a taken widget back. If its node was removed meanwhile (even if the
    /// slot was reused), the box is simply dropped.
    pub(crate) fn put_widget(&mut self, id: WidgetId, widget: Box<dyn Widget>) {
        if let Some(n) = self.get_mut(id) {
            n.widget = Some(widget);
        }
    }

    /// Sets `request` bits on `id` and the matching `needs_*` bits on it and
    /// every ancestor. Stale ids are ignored.
    pub(crate) fn mark(&mut self, id: WidgetId, request: u8) {
        let needs = WidgetFlags::needs_for(request);
        let Some(n) = self.get_mut(id) else { return };
        n.st.flags.insert(request | needs);
        if request & WidgetFlags::REQUEST_PAINT != 0 {
            n.st.paint_for_layout = false;
        }
        // Always walk to the root: a pass may leave `needs_*` set on a child it
        // skipped, so stopping at the first flagged ancestor is not safe.
        let mut cur = n.parent;
        while let Some(p) = cur {
            let Some(pn) = self.get_mut(p) else { break };
            pn.st.flags.insert(needs);
            cur = pn.parent;
        }
    }

    /// A widget's `request_layout`: layout and paint, remembering whether
    /// the paint request came with it alone (`NodeState::paint_for_layout`).
    pub(crate) fn mark_layout(&mut self, id: WidgetId) {
        let had_paint = self.state(id).is_some_and(|s| s.flags.request_paint());
        self.mark(id, WidgetFlags::REQUEST_LAYOUT | WidgetFlags::REQUEST_PAINT);
        if let Some(n) = self.get_mut(id) {
            n.st.paint_for_layout = !had_paint;
        }
    }

    /// Asks for a repaint of `local` (texels relative to `id`'s rect's
    /// top-left) only: the rect joins the widget's pending partial repaint
    /// and `needs_paint` is merged up, without `request_paint` (which would
    /// damage the whole widget). Empty or non-finite rects are ignored.
    pub(crate) fn mark_paint_rect(&mut self, id: WidgetId, local: Rect) {
        if local.is_empty() || !local.min.is_finite() || !local.max.is_finite() {
            return;
        }
        match self.paint_parts.iter_mut().find(|(w, _)| *w == id) {
            Some((_, r)) => *r = r.union(&local),
            None => {
                if self.paint_parts.len() >= self.paint_parts_limit {
                    // A whole repaint of each covers its part.
                    let parts = std::mem::take(&mut self.paint_parts);
                    for (w, _) in parts {
                        self.mark(w, WidgetFlags::REQUEST_PAINT);
                    }
                }
                self.paint_parts.push((id, local));
            }
        }
        let Some(n) = self.get_mut(id) else { return };
        let parent = n.parent;
        n.st.flags.insert(WidgetFlags::NEEDS_PAINT);
        let mut cur = parent;
        while let Some(p) = cur {
            let Some(pn) = self.get_mut(p) else { break };
            pn.st.flags.insert(WidgetFlags::NEEDS_PAINT);
            cur = pn.parent;
        }
    }

    /// Withdraws `id`'s animation-frame request and clears `needs_anim` on it
    /// and its ancestors where nothing below them still animates, so
    /// [`Ui::is_animating`](crate::Ui::is_animating) is exact right away.
    pub(crate) fn cancel_anim(&mut self, id: WidgetId) {
        let Some(n) = self.get_mut(id) else { return };
        n.st.flags.remove(WidgetFlags::REQUEST_ANIM);
        self.refresh_needs_anim(Some(id));
    }

    /// Recomputes `needs_anim` from `from` up to the root, stopping at the
    /// first widget whose value does not change (everything above it is
    /// then right too).
    fn refresh_needs_anim(&mut self, from: Option<WidgetId>) {
        let mut cur = from;
        while let Some(c) = cur {
            let Some(n) = self.get(c) else { break };
            let needs = n.st.flags.request_anim_frame()
                || n.children
                    .iter()
                    .any(|k| self.state(*k).is_some_and(|s| s.flags.needs_anim()));
            let parent = n.parent;
            if needs == n.st.flags.needs_anim() {
                break;
            }
            if let Some(n) = self.get_mut(c) {
                if needs {
                    n.st.flags.insert(WidgetFlags::NEEDS_ANIM);
                } else {
                    n.st.flags.remove(WidgetFlags::NEEDS_ANIM);
                }
            }
            cur = parent;
        }
    }

    /// [`Tree::mark`] for `id` and every descendant: for changes that alter how
    /// a whole subtree paints (its paint order among siblings, its enabled
    /// state) without moving it.
    pub(crate) fn mark_subtree(&mut self, id: WidgetId, request: u8) {
        self.mark(id, request);
        let bits = request | WidgetFlags::needs_for(request);
        let mut stack: ChildIds = ChildIds::from_slice(self.children(id));
        while let Some(c) = stack.pop() {
            if let Some(n) = self.get_mut(c) {
                n.st.flags.insert(bits);
                if bits & WidgetFlags::REQUEST_PAINT != 0 {
                    n.st.paint_for_layout = false;
                }
                stack.extend(n.children.iter().copied());
            }
        }
    }

    /// Inserts `widget` as a child of `parent` at `index` (end when `None`), or
    /// as a detached root when `parent` is `None`; then runs its `on_insert`.
    pub(crate) fn insert(
        &mut self,
        widget: Box<dyn Widget>,
        parent: Option<WidgetId>,
        index: Option<usize>,
    ) -> Result<WidgetId, TreeError> {
        if let Some(p) = parent {
            let pn = self.get(p).ok_or(TreeError::StaleId(p))?;
            let len = pn.children.len();
            if let Some(i) = index
                && i > len
            {
                return Err(TreeError::IndexOutOfRange { index: i, len });
            }
        }
        let node = Node {
            widget: None,
            parent,
            children: NodeChildren::new(),
            st: NodeState::default(),
        };
        let id = if let Some(index) = self.free.pop() {
            let slot = &mut self.slots[index as usize];
            slot.node = Some(node);
            WidgetId::new(index, slot.generation)
        } else {
            let index = u32::try_from(self.slots.len())
                .ok()
                .filter(|i| *i < self.slot_limit)
                .ok_or(TreeError::ArenaFull)?;
            self.slots.push(Slot {
                generation: 0,
                node: Some(node),
            });
            WidgetId::new(index, 0)
        };
        self.len += 1;
        if let Some(p) = parent
            && let Some(pn) = self.get_mut(p)
        {
            match index {
                Some(i) => pn.children.insert(i, id),
                None => pn.children.push(id),
            }
        }
        self.geometry_dirty = true;
        self.mark(
            id,
            WidgetFlags::LAYOUT | WidgetFlags::PAINT | WidgetFlags::ACCESSIBILITY,
        );
        if let Some(p) = parent {
            self.mark(
                p,
                WidgetFlags::REQUEST_LAYOUT | WidgetFlags::REQUEST_ACCESSIBILITY,
            );
        }
        let mut widget = widget;
        {
            let mut cx = InsertCtx { tree: self, id };
            widget.on_insert(&mut cx);
        }
        self.put_widget(id, widget);
        Ok(id)
    }

    /// Removes `id` and its whole subtree. Their last paint bounds go to the
    /// damage list; their ids become stale.
    pub(crate) fn remove(&mut self, id: WidgetId) -> Result<(), TreeError> {
        let node = self.get(id).ok_or(TreeError::StaleId(id))?;
        let (parent, animating) = (node.parent, node.st.flags.needs_anim());
        if let Some(p) = parent
            && let Some(pn) = self.get_mut(p)
        {
            pn.children.retain(|c| *c != id);
            self.mark(
                p,
                WidgetFlags::REQUEST_LAYOUT | WidgetFlags::REQUEST_ACCESSIBILITY,
            );
        }
        let mut stack = vec![id];
        while let Some(cur) = stack.pop() {
            let index = cur.index() as usize;
            let Some(slot) = self.slots.get_mut(index) else {
                continue;
            };
            if slot.generation != cur.generation() {
                continue;
            }
            let Some(node) = slot.node.take() else {
                continue;
            };
            // A retired slot (generation exhausted) never re-enters the free
            // list, so no id is ever issued twice.
            if let Some(next) = slot.generation.checked_add(1) {
                slot.generation = next;
                self.free.push(cur.index());
            }
            self.len -= 1;
            if !node.st.paint_bounds.is_empty() {
                self.damage.push(node.st.paint_bounds);
            }
            stack.extend(node.children.iter().copied());
        }
        if animating {
            // Whatever animated went with the subtree.
            self.refresh_needs_anim(parent);
        }
        self.geometry_dirty = true;
        self.removed_since_prune = true;
        Ok(())
    }

    /// Drops the names of removed widgets and `labelled_by` links to
    /// removed widgets (so none dangles in the accessibility tree); a widget
    /// that lost its labelling widget is described again.
    pub(crate) fn prune_access_names(&mut self) {
        if self.access_names.is_empty() {
            return;
        }
        let mut names = std::mem::take(&mut self.access_names);
        let mut relabel = ChildIds::new();
        names.retain(|id, name| {
            if !self.contains(*id) {
                return false;
            }
            if name.labelled_by.is_some_and(|by| !self.contains(by)) {
                name.labelled_by = None;
                relabel.push(*id);
            }
            !name.is_empty()
        });
        self.access_names = names;
        for id in relabel {
            self.mark(id, WidgetFlags::REQUEST_ACCESSIBILITY);
        }
    }

    /// Edits `id`'s accessible name with `f` (which says whether it changed);
    /// a change asks for the node to be described again.
    pub(crate) fn edit_access_name(
        &mut self,
        id: WidgetId,
        f: impl FnOnce(&mut AccessName) -> bool,
    ) {
        let name = self.access_names.entry(id).or_default();
        let changed = f(name);
        if name.is_empty() {
            self.access_names.remove(&id);
        }
        if changed {
            self.mark(id, WidgetFlags::REQUEST_ACCESSIBILITY);
        }
    }

    /// Moves `id` under `new_parent` at `index` (end when `None`).
    pub(crate) fn reparent(
        &mut self,
        id: WidgetId,
        new_parent: WidgetId,
        index: Option<usize>,
    ) -> Result<(), TreeError> {
        let old_parent = self.get(id).ok_or(TreeError::StaleId(id))?.parent;
        let np = self.get(new_parent).ok_or(TreeError::StaleId(new_parent))?;
        let Some(old_parent) = old_parent else {
            return Err(TreeError::IsRoot(id));
        };
        if self.is_ancestor_or_self(id, new_parent) {
            return Err(TreeError::WouldCycle(id));
        }
        let mut len = np.children.len();
        if old_parent == new_parent {
            len -= 1;
        }
        if let Some(i) = index
            && i > len
        {
            return Err(TreeError::IndexOutOfRange { index: i, len });
        }
        if let Some(op) = self.get_mut(old_parent) {
            op.children.retain(|c| *c != id);
        }
        if let Some(np) = self.get_mut(new_parent) {
            match index {
                Some(i) => np.children.insert(i, id),
                None => np.children.push(id),
            }
        }
        if let Some(n) = self.get_mut(id) {
            n.parent = Some(new_parent);
            // The new parent may give different constraints.
            n.st.layout_cache = None;
        }
        let req = WidgetFlags::REQUEST_LAYOUT | WidgetFlags::REQUEST_ACCESSIBILITY;
        self.mark(old_parent, req | WidgetFlags::REQUEST_PAINT);
        self.mark(new_parent, req);
        self.mark(id, WidgetFlags::REQUEST_LAYOUT);
        // Its paint order among its new siblings changed even where nothing moved.
        self.mark_subtree(id, WidgetFlags::REQUEST_PAINT);
        self.geometry_dirty = true;
        Ok(())
    }

    /// Moves the child at `from` to position `to` among `parent`'s children.
    pub(crate) fn move_child(
        &mut self,
        parent: WidgetId,
        from: usize,
        to: usize,
    ) -> Result<(), TreeError> {
        let pn = self.get_mut(parent).ok_or(TreeError::StaleId(parent))?;
        let len = pn.children.len();
        for i in [from, to] {
            if i >= len {
                return Err(TreeError::IndexOutOfRange { index: i, len });
            }
        }
        let c = pn.children.remove(from);
        pn.children.insert(to, c);
        // The moved child now paints above / below the siblings it passed.
        self.mark_subtree(c, WidgetFlags::REQUEST_PAINT);
        self.mark(
            parent,
            WidgetFlags::REQUEST_LAYOUT
                | WidgetFlags::REQUEST_PAINT
                | WidgetFlags::REQUEST_ACCESSIBILITY,
        );
        self.geometry_dirty = true;
        Ok(())
    }

    /// Clears the paint flags and pending partial repaints of every live
    /// widget (the render pass consumed them).
    pub(crate) fn clear_paint_requests(&mut self) {
        for slot in &mut self.slots {
            if let Some(n) = slot.node.as_mut() {
                n.st.flags.remove(WidgetFlags::PAINT);
            }
        }
        self.paint_parts.clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Size;
    use crate::layout::BoxConstraints;
    use crate::widget::LayoutCtx;

    struct Leaf;

    impl Widget for Leaf {
        fn layout(&mut self, _cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
            bc.constrain(Size::ZERO)
        }
    }

    fn leaf() -> Box<dyn Widget> {
        Box::new(Leaf)
    }

    /// Sets a free slot's generation to what `generation` insert / remove
    /// cycles would leave (billions of cycles, without running them).
    fn force_generation(tree: &mut Tree, slot: u32, generation: u32) {
        tree.slots[slot as usize].generation = generation;
    }

    #[test]
    fn a_slot_at_the_last_generation_is_retired_not_wrapped() {
        let mut tree = Tree::default();
        let root = tree.insert(leaf(), None, None).expect("root");
        let first = tree.insert(leaf(), Some(root), None).expect("child");
        tree.remove(first).expect("remove");
        // The slot is free; pretend it went through 2³² − 3 more cycles.
        force_generation(&mut tree, first.index(), u32::MAX - 2);
        let mut stale = vec![first];
        for expected in [u32::MAX - 2, u32::MAX - 1, u32::MAX] {
            let id = tree.insert(leaf(), Some(root), None).expect("insert");
            assert_eq!((id.index(), id.generation()), (first.index(), expected));
            for old in &stale {
                assert!(!tree.contains(*old), "{old:?} aliases {id:?}");
                assert_eq!(tree.remove(*old), Err(TreeError::StaleId(*old)));
            }
            tree.remove(id).expect("remove");
            stale.push(id);
        }
        // Generation u32::MAX was the slot's last: it is retired, so the
        // next widget gets a fresh slot and no old id (generation 0 of this
        // slot included) matches it.
        let next = tree.insert(leaf(), Some(root), None).expect("insert");
        assert_ne!(next.index(), first.index());
        for old in &stale {
            assert!(!tree.contains(*old));
            assert_ne!(old.to_raw(), next.to_raw());
        }
        assert!(!tree.free.contains(&first.index()));
        assert_eq!(tree.len(), 2);
    }

    #[test]
    fn a_full_arena_refuses_inserts_and_stays_intact() {
        let mut tree = Tree {
            slot_limit: 3,
            ..Tree::default()
        };
        let root = tree.insert(leaf(), None, None).expect("root");
        let a = tree.insert(leaf(), Some(root), None).expect("a");
        let b = tree.insert(leaf(), Some(root), None).expect("b");
        assert_eq!(
            tree.insert(leaf(), Some(root), None),
            Err(TreeError::ArenaFull)
        );
        assert_eq!(tree.insert(leaf(), None, None), Err(TreeError::ArenaFull));
        assert_eq!(tree.len(), 3);
        assert_eq!(tree.children(root), &[a, b]);
        // A removal frees a slot (generation bumped), which the next insert
        // reuses.
        tree.remove(a).expect("remove");
        let c = tree.insert(leaf(), Some(root), None).expect("c");
        assert_eq!(c.index(), a.index());
        assert!(!tree.contains(a) && tree.contains(c));
        // A retired slot does not come back: the arena is full for good
        // once every slot is live or retired.
        tree.remove(c).expect("remove");
        force_generation(&mut tree, c.index(), u32::MAX);
        tree.free.clear();
        assert_eq!(
            tree.insert(leaf(), Some(root), None),
            Err(TreeError::ArenaFull)
        );
    }
}
