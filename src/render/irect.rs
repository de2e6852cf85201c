//! Integer texel rectangles used internally for regions and clips.

use crate::geom::Rect;

/// Half-open integer rect `[x0, x1) × [y0, y1)` in canvas texels.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct IRect {
    pub x0: i32,
    pub y0: i32,
    pub x1: i32,
    pub y1: i32,
}

/// Float → int with NaN → 0 and saturation, after `f` (floor / ceil / round).
#[inline]
#[expect(
    clippy::cast_possible_truncation,
    reason = "the saturating float → int conversion is the point of this helper"
)]
pub(crate) fn to_i32(v: f32) -> i32 {
    // `as` saturates and maps NaN to 0; the clamp keeps later +1s from overflowing.
    (v as i32).clamp(-(1 << 30), 1 << 30)
}

/// The texel distance `hi - lo` as an index, for `lo <= hi`: a texel inside a
/// clip against the clip's or the target's origin. Hot loops index rows with
/// it, so it is a plain cast; `lo > hi` is a caller bug (checked in debug).
#[inline(always)]
#[expect(
    clippy::cast_sign_loss,
    reason = "callers pass `lo <= hi` (a texel inside the clip, which lies inside the target, against the target's or clip's origin), so the difference is non-negative"
)]
pub(crate) fn offset(lo: i32, hi: i32) -> usize {
    debug_assert!(lo <= hi, "texel offset {lo} > {hi}");
    (hi - lo) as usize
}

impl IRect {
    pub(super) const EMPTY: Self = Self {
        x0: 0,
        y0: 0,
        x1: 0,
        y1: 0,
    };

    pub(super) fn new(x0: i32, y0: i32, x1: i32, y1: i32) -> Self {
        Self { x0, y0, x1, y1 }
    }

    pub(super) fn is_empty(&self) -> bool {
        self.x1 <= self.x0 || self.y1 <= self.y0
    }

    pub(super) fn intersect(&self, o: &Self) -> Self {
        let r = Self {
            x0: self.x0.max(o.x0),
            y0: self.y0.max(o.y0),
            x1: self.x1.min(o.x1),
            y1: self.y1.min(o.y1),
        };
        if r.is_empty() { Self::EMPTY } else { r }
    }

    /// The texels touched by `r` (floor of min, ceil of max); empty for NaN.
    pub(super) fn round_out(r: &Rect) -> Self {
        if r.is_empty() {
            return Self::EMPTY;
        }
        Self::new(
            to_i32(r.min.x.floor()),
            to_i32(r.min.y.floor()),
            to_i32(r.max.x.ceil()),
            to_i32(r.max.y.ceil()),
        )
    }

    /// `r` with edges rounded to the nearest texel (clip / scissor semantics).
    pub(super) fn round(r: &Rect) -> Self {
        if r.is_empty() {
            return Self::EMPTY;
        }
        let v = Self::new(
            to_i32(r.min.x.round()),
            to_i32(r.min.y.round()),
            to_i32(r.max.x.round()),
            to_i32(r.max.y.round()),
        );
        if v.is_empty() { Self::EMPTY } else { v }
    }

    pub(super) fn to_rect(self) -> Rect {
        Rect::new(
            self.x0 as f32,
            self.y0 as f32,
            (self.x1 - self.x0) as f32,
            (self.y1 - self.y0) as f32,
        )
    }
}
