//! The animation entry points of a [`Ui`]; the work is the animation pass
//! (`passes::anim`).

use super::Ui;
use crate::widget::Motion;

impl Ui {
    /// The longest time step one [`Ui::advance`] hands to widgets, seconds.
    /// A longer stall (a loading screen, a breakpoint) finishes short
    /// transitions and moves blinking on by at most this, instead of handing
    /// widgets a step their arithmetic may not expect.
    pub const MAX_FRAME_TIME: f32 = crate::passes::anim::MAX_FRAME_TIME;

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
        self.core.advance(dt)
    }

    /// Whether any widget asked for an animation frame: while true, the host
    /// should keep calling [`Ui::advance`] (and render) every frame; when
    /// false it can stop ticking until input or an edit changes something.
    pub fn is_animating(&self) -> bool {
        self.core.is_animating()
    }

    /// Whether the standard widgets animate (default [`Motion::Instant`]).
    pub fn motion(&self) -> Motion {
        self.core.tree.motion
    }

    /// Chooses whether widgets animate (see [`Motion`]). On a change every
    /// widget gets one zero-length [`Widget::on_anim_frame`](crate::Widget::on_anim_frame)
    /// right away to adopt it: with [`Motion::Instant`] running animations
    /// settle at their end state, with [`Motion::Animated`] a focused text
    /// field starts blinking and an indeterminate bar starts moving.
    pub fn set_motion(&mut self, motion: Motion) {
        self.core.set_motion(motion)
    }
}
