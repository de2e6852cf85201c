//! Box constraints and insets, in texels.

use glam::Vec2;

use crate::geom::Size;

/// The sizes a parent allows a child to take, texels: `min <= size <= max` on
/// each axis. `max` may be `f32::INFINITY` (unbounded); `min` is always finite.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoxConstraints {
    /// Smallest allowed size.
    pub min: Size,
    /// Largest allowed size (may be infinite).
    pub max: Size,
}

impl BoxConstraints {
    /// No limits: any size from zero to infinity.
    pub const UNBOUNDED: Self = Self {
        min: Size::ZERO,
        max: Size::new(f32::INFINITY, f32::INFINITY),
    };

    /// Constraints from bounds; sanitised so that `0 <= min <= max`, NaN
    /// becoming 0 (for `min`) or infinity (for `max`).
    pub fn new(min: Size, max: Size) -> Self {
        let fix_min = |v: f32| if v.is_finite() { v.max(0.0) } else { 0.0 };
        let fix_max = |v: f32, lo: f32| if v.is_nan() { f32::INFINITY } else { v.max(lo) };
        let min = Size::new(fix_min(min.width), fix_min(min.height));
        let max = Size::new(
            fix_max(max.width, min.width),
            fix_max(max.height, min.height),
        );
        Self { min, max }
    }

    /// Exactly `size`.
    pub fn tight(size: Size) -> Self {
        Self::new(size, size)
    }

    /// Anything from zero up to `max`.
    pub fn loose(max: Size) -> Self {
        Self::new(Size::ZERO, max)
    }

    /// The same maxima with the minima dropped to zero.
    pub fn loosen(&self) -> Self {
        Self::new(Size::ZERO, self.max)
    }

    /// Shrinks both bounds by `amount` texels per axis (for padding), never
    /// below zero.
    pub fn shrink(&self, amount: Vec2) -> Self {
        Self::new(
            Size::new(self.min.width - amount.x, self.min.height - amount.y),
            Size::new(self.max.width - amount.x, self.max.height - amount.y),
        )
    }

    /// The closest allowed size to `size`; NaN components become the minimum.
    pub fn constrain(&self, size: Size) -> Size {
        let c = |v: f32, lo: f32, hi: f32| if v.is_nan() { lo } else { v.max(lo).min(hi) };
        Size::new(
            c(size.width, self.min.width, self.max.width),
            c(size.height, self.min.height, self.max.height),
        )
    }

    /// True when only one width is allowed.
    pub fn is_width_tight(&self) -> bool {
        self.min.width >= self.max.width
    }

    /// True when only one height is allowed.
    pub fn is_height_tight(&self) -> bool {
        self.min.height >= self.max.height
    }

    /// True when `max.width` is finite.
    pub fn is_width_bounded(&self) -> bool {
        self.max.width.is_finite()
    }

    /// True when `max.height` is finite.
    pub fn is_height_bounded(&self) -> bool {
        self.max.height.is_finite()
    }
}

/// Space on each side of a rect, texels (padding, margins).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Insets {
    /// Left side.
    pub left: f32,
    /// Top side.
    pub top: f32,
    /// Right side.
    pub right: f32,
    /// Bottom side.
    pub bottom: f32,
}

impl Insets {
    /// No insets.
    pub const ZERO: Self = Self::uniform(0.0);

    /// The same inset on all four sides.
    pub const fn uniform(v: f32) -> Self {
        Self {
            left: v,
            top: v,
            right: v,
            bottom: v,
        }
    }

    /// `h` on left and right, `v` on top and bottom.
    pub const fn symmetric(h: f32, v: f32) -> Self {
        Self {
            left: h,
            top: v,
            right: h,
            bottom: v,
        }
    }

    /// Total horizontal and vertical inset `(left + right, top + bottom)`.
    pub fn total(&self) -> Vec2 {
        Vec2::new(self.left + self.right, self.top + self.bottom)
    }

    /// The top-left offset `(left, top)`.
    pub fn origin(&self) -> Vec2 {
        Vec2::new(self.left, self.top)
    }
}
