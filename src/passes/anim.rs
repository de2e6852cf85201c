//! The animation pass: time given by the host reaches the widgets that asked
//! for it, before layout and paint of the same frame.
//!
//! Requests follow the flag scheme: `request_anim_frame` on the widget,
//! `needs_anim` merged up to the root. The pass visits only subtrees whose
//! root needs it and clears both bits as it goes (a widget that wants the
//! next frame asks again from its handler), so a UI where nothing animates
//! costs two flag reads per frame and no walk.

use super::UiCore;
use crate::tree::WidgetFlags;
use crate::tree::WidgetId;
use crate::widget::{AnimCtx, Motion};

/// The longest time step one `Ui::advance` hands to widgets, seconds (see
/// [`Ui::MAX_FRAME_TIME`](crate::Ui::MAX_FRAME_TIME)).
pub(crate) const MAX_FRAME_TIME: f32 = 1.0;

/// Reused traversal buffer, so frames after the first allocate nothing.
#[derive(Default)]
pub(crate) struct AnimPass {
    stack: Vec<WidgetId>,
}

/// `dt` as the pass hands it to widgets: NaN and negative values are 0,
/// anything above [`MAX_FRAME_TIME`] (also infinity) is that cap.
fn clamp_dt(dt: f32) -> f32 {
    if dt.is_nan() || dt <= 0.0 {
        0.0
    } else {
        dt.min(MAX_FRAME_TIME)
    }
}

impl UiCore {
    /// The work of [`Ui::advance`](crate::Ui::advance).
    pub(crate) fn advance(&mut self, dt: f32) {
        // UI time runs whether or not anything animates (multi-click
        // counting reads it); one step is capped like the frames.
        let step = f64::from(clamp_dt(dt));
        self.st.clock = Some(self.st.clock.unwrap_or(0.0) + step);
        if !self.is_animating() {
            return;
        }
        let dt = clamp_dt(dt);
        let Self { tree, st, anim, .. } = self;
        anim.stack.clear();
        let roots = st.root.into_iter().chain(st.popups.iter().map(|p| p.root));
        for r in roots {
            if tree.state(r).is_some_and(|s| s.flags.needs_anim()) {
                anim.stack.push(r);
            }
        }
        // Reversed so roots run in paint order (base first), children in
        // tree order: a fixed order keeps scripted runs identical.
        anim.stack.reverse();
        while let Some(id) = anim.stack.pop() {
            let Some(node) = tree.get_mut(id) else {
                continue;
            };
            if !node.st.flags.needs_anim() {
                continue;
            }
            let requested = node.st.flags.request_anim_frame();
            node.st.flags.remove(WidgetFlags::ANIM);
            // Pushed last to first, so they pop in tree order.
            for i in (0..node.children.len()).rev() {
                let c = tree.children(id)[i];
                if tree.state(c).is_some_and(|s| s.flags.needs_anim()) {
                    anim.stack.push(c);
                }
            }
            if !requested {
                continue;
            }
            let Some(mut w) = tree.take_widget(id) else {
                continue;
            };
            {
                let mut cx = AnimCtx {
                    tree: &mut *tree,
                    state: &mut *st,
                    id,
                };
                w.on_anim_frame(&mut cx, dt);
            }
            tree.put_widget(id, w);
        }
        // Key repeat of an on-surface keyboard arrives from its frames.
        self.feed_injected();
    }

    /// The work of [`Ui::is_animating`](crate::Ui::is_animating).
    pub(crate) fn is_animating(&self) -> bool {
        self.st
            .root
            .into_iter()
            .chain(self.st.popups.iter().map(|p| p.root))
            .any(|r| self.tree.state(r).is_some_and(|s| s.flags.needs_anim()))
    }

    /// The work of [`Ui::set_motion`](crate::Ui::set_motion).
    pub(crate) fn set_motion(&mut self, motion: Motion) {
        if self.tree.motion == motion {
            return;
        }
        self.tree.motion = motion;
        let roots: smallvec::SmallVec<[WidgetId; 4]> = self
            .st
            .root
            .into_iter()
            .chain(self.st.popups.iter().map(|p| p.root))
            .collect();
        for r in roots {
            self.tree.mark_subtree(r, WidgetFlags::REQUEST_ANIM);
        }
        self.advance(0.0);
    }
}
