//! Small geometry types shared by layout, hit testing and rendering.
//!
//! Everything here is in **texture space**: origin at the top-left of the
//! canvas, x to the right, y down, units are texels (canvas pixels). Points are
//! [`glam::Vec2`].

use glam::Vec2;

/// A width and height in texels. Never negative once produced by layout.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Size {
    /// Width in texels.
    pub width: f32,
    /// Height in texels.
    pub height: f32,
}

impl Size {
    /// The empty size.
    pub const ZERO: Self = Self {
        width: 0.0,
        height: 0.0,
    };

    /// A size of `width × height` texels.
    pub const fn new(width: f32, height: f32) -> Self {
        Self { width, height }
    }

    /// The size as a vector `(width, height)`.
    pub fn to_vec2(self) -> Vec2 {
        Vec2::new(self.width, self.height)
    }
}

/// An axis-aligned rectangle in texels, stored as its min (top-left) and max
/// (bottom-right) corners. `min` is inclusive and `max` exclusive for
/// containment, so rects that share an edge never both contain a point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Rect {
    /// Top-left corner, texels.
    pub min: Vec2,
    /// Bottom-right corner, texels.
    pub max: Vec2,
}

impl Rect {
    /// The empty rect at the origin.
    pub const ZERO: Self = Self {
        min: Vec2::ZERO,
        max: Vec2::ZERO,
    };

    /// A rect from its top-left corner and size, texels.
    pub fn new(x: f32, y: f32, width: f32, height: f32) -> Self {
        Self {
            min: Vec2::new(x, y),
            max: Vec2::new(x + width, y + height),
        }
    }

    /// A rect from two corners, texels.
    pub fn from_min_max(min: Vec2, max: Vec2) -> Self {
        Self { min, max }
    }

    /// A rect from its top-left corner and a [`Size`].
    pub fn from_origin_size(origin: Vec2, size: Size) -> Self {
        Self {
            min: origin,
            max: origin + size.to_vec2(),
        }
    }

    /// Width in texels (negative for an inverted rect).
    pub fn width(&self) -> f32 {
        self.max.x - self.min.x
    }

    /// Height in texels (negative for an inverted rect).
    pub fn height(&self) -> f32 {
        self.max.y - self.min.y
    }

    /// The size of the rect.
    pub fn size(&self) -> Size {
        Size::new(self.width(), self.height())
    }

    /// The centre point, texels.
    pub fn center(&self) -> Vec2 {
        (self.min + self.max) * 0.5
    }

    /// Area in square texels; 0 for empty or inverted rects.
    pub fn area(&self) -> f32 {
        if self.is_empty() {
            0.0
        } else {
            self.width() * self.height()
        }
    }

    /// True when the rect has no area (zero, negative or NaN extent).
    pub fn is_empty(&self) -> bool {
        !(self.max.x > self.min.x && self.max.y > self.min.y)
    }

    /// True when `p` lies inside: `min <= p < max` on both axes.
    pub fn contains(&self, p: Vec2) -> bool {
        p.x >= self.min.x && p.y >= self.min.y && p.x < self.max.x && p.y < self.max.y
    }

    /// The overlap of two rects (may be empty).
    pub fn intersect(&self, other: &Self) -> Self {
        Self {
            min: self.min.max(other.min),
            max: self.max.min(other.max),
        }
    }

    /// True when the two rects share some area.
    pub fn intersects(&self, other: &Self) -> bool {
        !self.intersect(other).is_empty()
    }

    /// The smallest rect containing both; an empty operand is ignored.
    pub fn union(&self, other: &Self) -> Self {
        if self.is_empty() {
            return *other;
        }
        if other.is_empty() {
            return *self;
        }
        Self {
            min: self.min.min(other.min),
            max: self.max.max(other.max),
        }
    }

    /// The rect moved by `offset` texels.
    pub fn translate(&self, offset: Vec2) -> Self {
        Self {
            min: self.min + offset,
            max: self.max + offset,
        }
    }

    /// The rect grown by `amount` texels on every side (shrunk when negative).
    pub fn inflate(&self, amount: f32) -> Self {
        Self {
            min: self.min - Vec2::splat(amount),
            max: self.max + Vec2::splat(amount),
        }
    }

    /// The smallest rect with integer corners that contains this one.
    pub fn round_out(&self) -> Self {
        Self {
            min: self.min.floor(),
            max: self.max.ceil(),
        }
    }

    /// Distance from `p` to the nearest point of the rect; 0 inside.
    pub fn distance_to(&self, p: Vec2) -> f32 {
        let d = (self.min - p).max(p - self.max).max(Vec2::ZERO);
        d.length()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn containment_is_half_open() {
        let r = Rect::new(0.0, 0.0, 10.0, 10.0);
        assert!(r.contains(Vec2::new(0.0, 0.0)));
        assert!(!r.contains(Vec2::new(10.0, 5.0)));
        assert!(!Rect::new(0.0, 0.0, f32::NAN, 1.0).contains(Vec2::ZERO));
    }

    #[test]
    fn union_ignores_empty() {
        let a = Rect::new(1.0, 1.0, 2.0, 2.0);
        assert_eq!(a.union(&Rect::ZERO), a);
        assert_eq!(Rect::ZERO.union(&a), a);
        assert_eq!(a.distance_to(Vec2::new(6.0, 3.0)), 3.0);
    }
}
