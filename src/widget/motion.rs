//! [`Motion`]: whether the standard widgets animate.

/// Whether widgets move on their own over time (caret blink, hover fades,
/// indeterminate progress, gliding scrolls), set with
/// [`Ui::set_motion`](crate::Ui::set_motion) and read by widgets through
/// their contexts (e.g. [`EventCtx::motion`](crate::EventCtx::motion)).
///
/// The host drives time: with [`Motion::Animated`] it calls
/// [`Ui::advance`](crate::Ui::advance) each frame while
/// [`Ui::is_animating`](crate::Ui::is_animating) says so. The default is
/// [`Motion::Instant`], so a host that never advances time never sees a
/// widget stuck half-way through a transition.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Motion {
    /// Every state change shows at once; the standard widgets request no
    /// animation frames (a steady caret, a still indeterminate bar, scrolls
    /// that jump). Also the setting for users who ask for reduced motion.
    #[default]
    Instant,
    /// The standard widgets animate, driven by the host's
    /// [`Ui::advance`](crate::Ui::advance).
    Animated,
}

impl Motion {
    /// True for [`Motion::Animated`].
    pub fn is_animated(self) -> bool {
        self == Self::Animated
    }
}
