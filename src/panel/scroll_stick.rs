//! Continuous scrolling from a held thumbstick (or any analogue axis).
//!
//! The host reports the stick's deflection whenever it changes
//! ([`Panel::set_scroll_stick`]); every [`Panel::advance`] turns it into a
//! scroll of `speed × response × boost × dt` texels at the pointer's
//! position (or the focused widget's centre), so a held stick scrolls
//! smoothly at any frame rate and speeds up the longer it is held.

use glam::Vec2;

use super::Panel;
use crate::input::{PointerId, PointerInput};

/// How a thumbstick scrolls. Speeds are texels per second.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScrollStickOptions {
    /// Scroll speed at full deflection, before acceleration.
    pub speed: f32,
    /// Deflections below this (0..1) do nothing: sticks rarely rest at 0.
    pub dead_zone: f32,
    /// The speed grows by this factor per second the stick is held.
    pub acceleration: f32,
    /// The growth stops at this multiple of `speed`.
    pub max_boost: f32,
}

impl Default for ScrollStickOptions {
    fn default() -> Self {
        Self {
            speed: 600.0,
            dead_zone: 0.15,
            acceleration: 1.5,
            max_boost: 4.0,
        }
    }
}

/// One pointer's stick.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct ScrollStick {
    deflection: Vec2,
    /// Seconds the stick has been out of its dead zone.
    held: f32,
    options: Option<ScrollStickOptions>,
}

impl ScrollStick {
    fn options(&self) -> ScrollStickOptions {
        self.options.unwrap_or_default()
    }

    /// The scroll delta (texels, `PointerInput::Scroll` convention) for a
    /// step of `dt` seconds, advancing the hold time.
    fn step(&mut self, dt: f32) -> Option<Vec2> {
        let o = self.options();
        let amount = self.deflection.length().min(1.0);
        let dead = o.dead_zone.clamp(0.0, 0.99);
        // NaN deflections were cleaned on the way in; `<=` also stops on NaN
        // through `is_nan`.
        if amount <= dead || amount.is_nan() {
            self.held = 0.0;
            return None;
        }
        // Past the dead zone, a quadratic response: small tilts are fine.
        let r = (amount - dead) / (1.0 - dead);
        let boost = (1.0 + o.acceleration.max(0.0) * self.held).min(o.max_boost.max(1.0));
        self.held += dt;
        let dir = self.deflection / self.deflection.length();
        // Stick y is up; pushing up moves the view towards the top, which is
        // a negative scroll delta.
        let delta = Vec2::new(dir.x, -dir.y) * (o.speed.max(0.0) * r * r * boost * dt);
        (delta.is_finite() && delta != Vec2::ZERO).then_some(delta)
    }
}

impl Panel {
    /// The current deflection of `pointer`'s scroll stick: x right, y up,
    /// each in −1..1 (values are clamped; NaN counts as 0). Pushing up
    /// scrolls towards the top of a list, right towards its right end. The
    /// scrolling itself happens in [`advance`](Self::advance), at the
    /// pointer's position on the canvas, or — for a gamepad with no pointer
    /// there — at the centre of the focused widget. `Vec2::ZERO` stops it.
    pub fn set_scroll_stick(&mut self, pointer: PointerId, deflection: Vec2) {
        let clean = |x: f32| {
            if x.is_finite() {
                x.clamp(-1.0, 1.0)
            } else {
                0.0
            }
        };
        let t = self.track_mut(pointer);
        t.scroll_stick.deflection = Vec2::new(clean(deflection.x), clean(deflection.y));
    }

    /// Sets how `pointer`'s stick scrolls (see [`ScrollStickOptions`]).
    pub fn set_scroll_stick_options(&mut self, pointer: PointerId, options: ScrollStickOptions) {
        self.track_mut(pointer).scroll_stick.options = Some(options);
    }

    /// How `pointer`'s stick scrolls (the defaults until set).
    pub fn scroll_stick_options(&self, pointer: PointerId) -> ScrollStickOptions {
        self.track(pointer)
            .map(|t| t.scroll_stick.options())
            .unwrap_or_default()
    }

    /// Whether any stick is held out of its dead zone (the host should keep
    /// calling [`advance`](Self::advance) every frame while it is).
    pub fn is_stick_scrolling(&self) -> bool {
        self.pointers.iter().any(|t| {
            let s = &t.scroll_stick;
            s.deflection.length().min(1.0) > s.options().dead_zone.clamp(0.0, 0.99)
        })
    }

    /// One `advance` step of every held stick.
    pub(crate) fn advance_scroll_sticks(&mut self, dt: f32) {
        for i in 0..self.pointers.len() {
            let id = self.pointers[i].id;
            let Some(delta) = self.pointers[i].scroll_stick.step(dt) else {
                continue;
            };
            let at = self.ui.pointer_position(id).or_else(|| {
                let focus = self.ui.focused()?;
                Some(self.ui.rect(focus)?.center())
            });
            if let Some(pos) = at {
                self.ui.pointer_event(id, PointerInput::Scroll(delta), pos);
            }
        }
    }
}
