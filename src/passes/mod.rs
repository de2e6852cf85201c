//! The passes that bring a [`Ui`](crate::Ui) up to date, one file each, over
//! the state they share ([`UiCore`]). ARCHITECTURE.md ("The order of work
//! inside a `Ui`") describes the order and the data each pass reads and
//! writes; [`UiCore::update`] is that order in code.
//!
//! | pass | file | runs | owns |
//! |---|---|---|---|
//! | event | `event` (+ `focus`) | per input call | routing, hover / press / capture / focus, bubbling |
//! | mutate | `mutate` | after every handler batch | deferred requests, messages, pruning of removed ids |
//! | layout | `layout` | update | `Widget::layout` of what asked; popup placement |
//! | compose | `compose` (+ `hit`) | update, when geometry changed | absolute rects, clips, effective flags, layers, paint order, hit index, geometric damage |
//! | update-status | `status` | update, after compose | focus / hover / capture off hidden or disabled widgets (`Cancel` to a capture's holder) |
//! | animation | `anim` | `Ui::advance` | `Widget::on_anim_frame` of what asked |
//! | paint | `paint` | `Ui::render` | damage collection, partial repaint |
//! | accessibility | `accessibility` | `Ui::accessibility_update` | incremental AccessKit updates |
//!
//! Popups take part in most of them; `popup` holds that part in one place.

pub(crate) mod accessibility;
pub(crate) mod anim;
pub(crate) mod compose;
pub(crate) mod event;
pub(crate) mod focus;
pub(crate) mod hit;
pub(crate) mod layout;
pub(crate) mod mutate;
pub(crate) mod paint;
pub(crate) mod popup;
pub(crate) mod status;

use glam::Vec2;

use crate::a11y::AccessState;
use crate::geom::Size;
use crate::input::PointerId;
use crate::input::pointer::PointerOptions;
use crate::input::state::UiState;
use crate::render::TextSystem;
use crate::tree::Tree;
use crate::tree::WidgetId;

/// How many layout → compose → update-status rounds one update runs while
/// status handlers keep changing the tree, before a last layout and compose
/// without handlers (so painting and hit testing never see a stale paint
/// order; status validation catches up at the next update).
pub(crate) const MAX_SETTLE_ROUNDS: usize = 4;

/// How many rounds of deferred requests and messages the mutate pass applies
/// before it leaves the rest for the next input call or update (two widgets
/// answering each other's messages would otherwise never stop).
pub(crate) const MAX_MESSAGE_ROUNDS: usize = 32;

/// How often the bounded loops of the passes ran out of rounds (see
/// [`Ui::limit_hits`](crate::Ui::limit_hits)). Either count growing means
/// widgets keep undoing each other's changes: the UI stays correct (geometry
/// is always composed before painting) but does more work than it should.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct LimitHits {
    /// Updates whose layout → compose → update-status rounds did not settle
    /// within their limit (4).
    pub settle: u32,
    /// Mutate passes that stopped with requests or messages still queued
    /// after their round limit (32).
    pub messages: u32,
}

/// Which bounded loop ran out of rounds.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Limit {
    Settle,
    Messages,
}

/// Everything the passes work on: the tree, the input state, the composed
/// geometry, and the resources of the paint, accessibility and animation
/// passes. A [`Ui`](crate::Ui) is this plus its public API.
pub(crate) struct UiCore {
    pub tree: Tree,
    pub st: UiState,
    pub geo: compose::Geometry,
    pub text: TextSystem,
    pub gfx: paint::Gfx,
    pub a11y: AccessState,
    pub anim: anim::AnimPass,
    pub limits: LimitHits,
}

impl UiCore {
    pub(crate) fn new(canvas: Size) -> Self {
        Self {
            tree: Tree::default(),
            st: UiState::new(canvas),
            geo: compose::Geometry::default(),
            text: TextSystem::new(),
            gfx: paint::Gfx::new(),
            a11y: AccessState::default(),
            anim: anim::AnimPass::default(),
            limits: LimitHits::default(),
        }
    }

    /// Brings layout, the composed geometry and interaction status up to
    /// date, in pass order:
    ///
    /// 1. mutate: prune ids of widgets removed since the last pass;
    /// 2. layout of what asked (and popup placement);
    /// 3. compose, when anything moved, appeared, disappeared or changed
    ///    flags (otherwise the update is done: nothing else can change) —
    ///    from the moved widgets only when the structure did not change;
    /// 4. update-status, whose handlers' requests go through the mutate
    ///    pass and may change the tree again — so 1–4 repeat, at most
    ///    [`MAX_SETTLE_ROUNDS`] times, then 1–3 run once more without
    ///    handlers if the tree is still changing.
    pub(crate) fn update(&mut self) {
        for _ in 0..MAX_SETTLE_ROUNDS {
            self.prune();
            self.layout_pass();
            if !self.tree.needs_compose() {
                return;
            }
            self.compose();
            self.update_status();
        }
        if self.tree.needs_compose() {
            self.note_limit(Limit::Settle);
            self.prune();
            self.layout_pass();
            self.compose();
        }
    }

    /// The compose pass (see `passes::compose`).
    fn compose(&mut self) {
        self.geo.compose(&mut self.tree, &self.st);
    }

    /// Counts a bounded loop running out of rounds; debug builds also say so
    /// on stderr, once per `Ui` and loop, to point at widgets that keep
    /// undoing each other.
    pub(crate) fn note_limit(&mut self, limit: Limit) {
        let count = match limit {
            Limit::Settle => &mut self.limits.settle,
            Limit::Messages => &mut self.limits.messages,
        };
        *count = count.saturating_add(1);
        #[cfg(debug_assertions)]
        if *count == 1 {
            eprintln!(
                "diegetic: {limit:?} loop hit its round limit (widgets keep changing each \
                 other; see Ui::limit_hits)"
            );
        }
    }

    /// The base layer's live root.
    pub(crate) fn root(&self) -> Option<WidgetId> {
        self.st.root.filter(|r| self.tree.contains(*r))
    }

    /// The live focused widget.
    pub(crate) fn focused(&self) -> Option<WidgetId> {
        self.st.focus.filter(|f| self.tree.contains(*f))
    }

    /// A pointer's options (defaults for one never seen).
    pub(crate) fn pointer_options(&self, pointer: PointerId) -> PointerOptions {
        self.st
            .pointer(pointer)
            .map(|p| p.options)
            .unwrap_or_default()
    }

    /// A widget's rect as of the last compose, `None` before it was placed.
    pub(crate) fn rect(&self, id: WidgetId) -> Option<crate::geom::Rect> {
        self.tree.state(id).filter(|s| s.placed).map(|s| s.abs_rect)
    }

    /// The routing position of a pointer, canvas texels.
    pub(crate) fn pointer_position(&self, pointer: PointerId) -> Option<Vec2> {
        self.st.pointer(pointer).and_then(|p| p.position)
    }
}
