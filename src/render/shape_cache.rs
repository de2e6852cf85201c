//! The edge coverage of rounded boxes, kept between paints: a page of
//! buttons of one size computes the antialiased rim of one button, and a
//! repainted button (hover) computes nothing.
//!
//! # Why a translated box has the same coverage bytes
//!
//! [`RoundedBox`] coverage is a chain of `f32` operations on the differences
//! `px - cx`, `py - cy` (pixel centre minus box centre), the half sizes and
//! the radii. When every edge of the box is a multiple of 1/256 texel and
//! under 2^14 in magnitude, the centre is a multiple of 1/512 and every
//! such difference needs at most 24 significant bits: each is exact. So a
//! box moved by whole texels feeds the same numbers into the rest of the
//! chain and gets the same coverage at the same relative texel, to the
//! bit. Boxes outside that condition (an animated, fractional position)
//! are painted without the cache.
//!
//! Which texels of a row are computed and which are the row's plain `mid`
//! is decided at paint time as before (`RoundedBox::row`, whose
//! `x0 + radius` may round differently after a move): the cache holds one
//! texel more on each side than the box it was built from needed, and a
//! texel it does not hold is computed.

use super::shape::RoundedBox;

/// Boxes (shape and, for a stroke, its inner box) kept.
const SLOTS: usize = 8;
/// Rows and columns of the largest box kept.
const MAX_SIDE: usize = 4096;
/// Coverage bytes kept per box at most; rows past it are computed.
const MAX_BYTES: usize = 64 * 1024;

/// A box's edges relative to the whole texel its bounds start at, in
/// 1/256 texel, and its radii's bits.
#[derive(Clone, Copy, PartialEq, Eq)]
struct Geometry {
    edges: [i32; 4],
    radii: [u32; 4],
}

#[derive(Clone, Copy, PartialEq, Eq)]
struct Key {
    outer: Geometry,
    inner: Option<Geometry>,
}

/// Where one row's coverage is kept in [`Entry::bytes`]: `left` texels
/// from the bounds' left edge, then the texels from `right_from` to the
/// bounds' right edge.
#[derive(Clone, Copy)]
struct Band {
    start: u32,
    left: u16,
    right_from: u16,
}

/// A row not computed yet.
const NOT_YET: Band = Band {
    start: u32::MAX,
    left: 0,
    right_from: 0,
};

struct Entry {
    key: Key,
    width: usize,
    rows: Vec<Band>,
    bytes: Vec<u8>,
}

/// Rounded-box edge coverage by shape, a few shapes at a time (round
/// robin). Its storage is reused when a shape replaces another, so a
/// steady frame allocates nothing.
#[derive(Default)]
pub(crate) struct ShapeCache {
    entries: Vec<Entry>,
    next: usize,
}

/// `v` in 1/256 texel from `base` (a whole texel), when `v` is a multiple
/// of 1/256 under 2^14 in magnitude (see the module docs).
#[expect(
    clippy::cast_possible_truncation,
    reason = "checked: an integer below 2^22 in magnitude"
)]
fn units(v: f32, base: f32) -> Option<i32> {
    let s = v * 256.0;
    (v.abs() < 16384.0 && s == s.trunc()).then_some(((v - base) * 256.0) as i32)
}

fn geometry(b: &RoundedBox, x: f32, y: f32) -> Option<Geometry> {
    Some(Geometry {
        edges: [
            units(b.x0, x)?,
            units(b.y0, y)?,
            units(b.x1, x)?,
            units(b.y1, y)?,
        ],
        radii: b.radii_bits(),
    })
}

/// The cached rows of one box while it is painted.
pub(crate) struct ShapeRows<'a> {
    entry: &'a mut Entry,
}

impl ShapeCache {
    /// The rows of the box with bounds starting at texel `(x, y)`,
    /// `width × height` texels: `None` when the box is outside the
    /// condition of the module docs or too large.
    pub(crate) fn rows(
        &mut self,
        outer: &RoundedBox,
        inner: Option<&RoundedBox>,
        (x, y): (i32, i32),
        (width, height): (usize, usize),
    ) -> Option<ShapeRows<'_>> {
        if width > MAX_SIDE || height > MAX_SIDE {
            return None;
        }
        #[expect(
            clippy::cast_precision_loss,
            reason = "whole texels under 2^14 in magnitude (checked by `units`) are exact"
        )]
        let (fx, fy) = (x as f32, y as f32);
        let key = Key {
            outer: geometry(outer, fx, fy)?,
            inner: match inner {
                Some(i) => Some(geometry(i, fx, fy)?),
                None => None,
            },
        };
        let i = match self.entries.iter().position(|e| e.key == key) {
            Some(i) => i,
            None => {
                let fresh = |e: &mut Entry| {
                    e.key = key;
                    e.width = width;
                    e.rows.clear();
                    e.rows.resize(height, NOT_YET);
                    e.bytes.clear();
                };
                if self.entries.len() < SLOTS {
                    self.entries.push(Entry {
                        key,
                        width,
                        rows: vec![NOT_YET; height],
                        bytes: Vec::new(),
                    });
                    self.entries.len() - 1
                } else {
                    let i = self.next % SLOTS;
                    self.next = i + 1;
                    fresh(self.entries.get_mut(i)?);
                    i
                }
            }
        };
        Some(ShapeRows {
            entry: self.entries.get_mut(i)?,
        })
    }

    /// Bytes held.
    pub(crate) fn bytes(&self) -> usize {
        self.entries
            .iter()
            .map(|e| e.bytes.capacity() + e.rows.capacity() * std::mem::size_of::<Band>())
            .sum()
    }
}

/// One row's cached coverage.
pub(crate) struct RowCoverage<'a> {
    left: &'a [u8],
    right_from: usize,
    right: &'a [u8],
}

impl RowCoverage<'_> {
    /// The coverage byte of the texel `i` texels from the bounds' left
    /// edge, when held.
    #[inline]
    pub(crate) fn get(&self, i: usize) -> Option<u32> {
        if i < self.left.len() {
            return self.left.get(i).map(|&c| u32::from(c));
        }
        i.checked_sub(self.right_from)
            .and_then(|k| self.right.get(k))
            .map(|&c| u32::from(c))
    }
}

impl ShapeRows<'_> {
    /// Row `j` (from the bounds' top), computing it first with `cov` (the
    /// coverage byte of texel `i` from the bounds' left edge) when it is
    /// new. `l` and `r` are where the row's plain middle starts and ends
    /// (texels from the left edge, unclipped); one texel more is kept on
    /// each side. `None` when the box's byte budget is spent.
    pub(crate) fn row(
        &mut self,
        j: usize,
        l: usize,
        r: usize,
        cov: impl Fn(usize) -> u32,
    ) -> Option<RowCoverage<'_>> {
        let e = &mut *self.entry;
        let w = e.width;
        let band = *e.rows.get(j)?;
        let band = if band.start == u32::MAX {
            let left = (l + 1).min(w);
            let right_from = r.saturating_sub(1).clamp(left, w);
            let n = left + (w - right_from);
            if e.bytes.len() + n > MAX_BYTES {
                return None;
            }
            let start = u32::try_from(e.bytes.len()).ok()?;
            #[expect(
                clippy::cast_possible_truncation,
                reason = "coverage bytes are at most 255"
            )]
            e.bytes
                .extend((0..left).chain(right_from..w).map(|i| cov(i) as u8));
            let band = Band {
                start,
                left: u16::try_from(left).ok()?,
                right_from: u16::try_from(right_from).ok()?,
            };
            *e.rows.get_mut(j)? = band;
            band
        } else {
            band
        };
        let start = band.start as usize;
        let left = usize::from(band.left);
        let right_from = usize::from(band.right_from);
        let bytes = e.bytes.get(start..start + left + (w - right_from))?;
        let (left, right) = bytes.split_at(left);
        Some(RowCoverage {
            left,
            right_from,
            right,
        })
    }
}
