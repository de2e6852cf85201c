//! The animation pass: time given by the host reaches the widgets that asked
//! for it, before layout and paint of the same frame.
//!
//! Requests follow the flag scheme: `request_anim_frame` on the widget,
//! `needs_anim` merged up to the root. The pass visits only subtrees whose
//! root needs it and clears both bits as it goes (a widget that wants the
//! next frame asks again from its handler), so a UI where nothing animates
//! costs two flag reads per frame and no walk.

use super::Ui;
use crate::WidgetId;
use crate::tree::WidgetFlags;
use crate::widget::{AnimCtx, Motion};

/// Reused traversal buffer, so frames after the first allocate nothing.
#[derive(Default)]
pub(super) struct AnimPass {
    stack: Vec<WidgetId>,
}

/// `dt` as the pass hands it to widgets: NaN and negative values are 0,
/// anything above [`Ui::MAX_FRAME_TIME`] (also infinity) is that cap.
fn clamp_dt(dt: f32) -> f32 {
    if dt.is_nan() || dt <= 0.0 {
        0.0
    } else {
        dt.min(Ui::MAX_FRAME_TIME)
    }
}

impl Ui {
    /// The longest time step one [`Ui::advance`] hands to widgets, seconds.
    /// A longer stall (a loading screen, a breakpoint) finishes short
    /// transitions and moves blinking on by at most this, instead of handing
    /// widgets a step their arithmetic may not expect.
    pub const MAX_FRAME_TIME: f32 = 1.0;

    /// Moves animations on by `dt` seconds (the host's frame time): runs
    /// [`Widget::on_anim_frame`](crate::Widget::on_anim_frame) of every widget that
    /// requested a frame, and only those. Call it before rendering the frame
    /// (see [`Ui::update`] for the whole frame order). NaN and negative `dt`
    /// count as 0; values above [`Ui::MAX_FRAME_TIME`] (infinity too) count
    /// as that. Deterministic: the same sequence of `dt` gives the same
    /// pixels (the library reads no clock).
    ///
    /// When nothing animates ([`Ui::is_animating`] is false) this reads two
    /// flags and returns: no walk, no allocation.
    pub fn advance(&mut self, dt: f32) {
        if !self.is_animating() {
            return;
        }
        let dt = clamp_dt(dt);
        let Ui { tree, st, anim, .. } = self;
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
                    state: &*st,
                    id,
                };
                w.on_anim_frame(&mut cx, dt);
            }
            tree.put_widget(id, w);
        }
    }

    /// Whether any widget asked for an animation frame: while true, the host
    /// should keep calling [`Ui::advance`] (and render) every frame; when
    /// false it can stop ticking until input or an edit changes something.
    pub fn is_animating(&self) -> bool {
        self.st
            .root
            .into_iter()
            .chain(self.st.popups.iter().map(|p| p.root))
            .any(|r| self.tree.state(r).is_some_and(|s| s.flags.needs_anim()))
    }

    /// Whether the standard widgets animate (default [`Motion::Instant`]).
    pub fn motion(&self) -> Motion {
        self.tree.motion
    }

    /// Chooses whether widgets animate (see [`Motion`]). On a change every
    /// widget gets one zero-length [`Widget::on_anim_frame`](crate::Widget::on_anim_frame)
    /// right away to adopt it: with [`Motion::Instant`] running animations
    /// settle at their end state, with [`Motion::Animated`] a focused text
    /// field starts blinking and an indeterminate bar starts moving.
    pub fn set_motion(&mut self, motion: Motion) {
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
