//! Rounded boxes row by row, kept between paints: a page of buttons of one
//! size works out the antialiased rim of one button, and a repainted
//! button (hover) works out nothing.
//!
//! # Why a translated box has the same bytes
//!
//! [`RoundedBox`] coverage is a chain of `f32` operations on the differences
//! `px - cx`, `py - cy` (pixel centre minus box centre), the half sizes and
//! the radii. When every edge of the box (and of a stroke's inner box) is a
//! multiple of 1/256 texel under 2^14 in magnitude, the centre is a
//! multiple of 1/512 and every such difference needs at most 24 significant
//! bits: each is exact. So a box moved by whole texels feeds the same
//! numbers into the rest of the chain and gets the same coverage at the
//! same texel of its bounds, to the bit.
//!
//! Which texels of a row are worked out one by one and which take the
//! row's plain middle coverage is decided, for such a box, from its edges
//! relative to its bounds ([`RoundedBox::row_from`]), so that too is the
//! same wherever the box lands. Such a box is always painted this way,
//! cached or not, so a texel never depends on what the cache held. Boxes
//! outside the condition (an animated, fractional position, or rims too
//! large to keep) are painted as before, from canvas coordinates.

use super::shape::RoundedBox;

/// Shapes (a box and, for a stroke, its inner box) kept.
const SLOTS: usize = 8;
/// Rows and columns of the largest box kept.
const MAX_SIDE: usize = 4096;
/// Rim bytes a shape may need at most to be kept: beyond it (a tall pill
/// with huge radii) the shape is painted without the cache.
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

/// One row of a shape: texels `0..l` of the bounds take the bytes from
/// `start` in [`Entry::bytes`], `l..r` the coverage `mid`, `r..width` the
/// bytes after the first `l`.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(crate) struct Band {
    start: u32,
    l: u16,
    r: u16,
    mid: u8,
}

#[derive(Clone, Copy)]
enum Row {
    NotYet,
    /// The row of pixel centres misses the shape.
    Empty,
    Ready(Band),
}

struct Entry {
    key: Key,
    width: usize,
    rows: Vec<Row>,
    bytes: Vec<u8>,
}

/// Rounded-box rows by shape, a few shapes at a time (round robin). Its
/// storage is reused when a shape replaces another, so a steady frame
/// allocates nothing.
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

/// What a row is made of, worked out by the painter for a new row.
pub(crate) struct RowPlan {
    /// Texels from the bounds' left edge that are worked out one by one.
    pub l: usize,
    /// Where the right run of such texels starts (`>= l`).
    pub r: usize,
    /// The coverage byte of the texels in between.
    pub mid: u8,
}

/// One row of a shape, ready to paint.
pub(crate) struct ShapeRow<'a> {
    /// Coverage of texels `0..left.len()` of the bounds.
    pub left: &'a [u8],
    /// Coverage of texels `left.len()..right_from`.
    pub mid: u8,
    pub right_from: usize,
    /// Coverage of texels `right_from..width`.
    pub right: &'a [u8],
    /// Equal for two rows of the shape with the same coverage (where its
    /// bytes start, and its plan).
    pub id: Band,
}

/// The rows of one shape while it is painted.
pub(crate) struct ShapeRows<'a> {
    entry: &'a mut Entry,
}

impl ShapeCache {
    /// The rows of the box whose bounds start at texel `(x, y)`,
    /// `width × height` texels: `None` when the box is outside the
    /// condition of the module docs (paint it from canvas coordinates).
    /// `rim` bounds the texels of a row that are worked out one by one.
    pub(crate) fn rows(
        &mut self,
        outer: &RoundedBox,
        inner: Option<&RoundedBox>,
        (x, y): (i32, i32),
        (width, height): (usize, usize),
        rim: usize,
    ) -> Option<ShapeRows<'_>> {
        if width > MAX_SIDE
            || height > MAX_SIDE
            || width.min(rim).saturating_mul(height) > MAX_BYTES
        {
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
            None if self.entries.len() < SLOTS => {
                self.entries.push(Entry {
                    key,
                    width,
                    rows: vec![Row::NotYet; height],
                    bytes: Vec::new(),
                });
                self.entries.len() - 1
            }
            None => {
                // The oldest shape's storage, reused.
                let i = self.next % SLOTS;
                self.next = i + 1;
                let e = self.entries.get_mut(i)?;
                e.key = key;
                e.width = width;
                e.rows.clear();
                e.rows.resize(height, Row::NotYet);
                e.bytes.clear();
                i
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
            .map(|e| e.bytes.capacity() + e.rows.capacity() * std::mem::size_of::<Row>())
            .sum()
    }
}

impl ShapeRows<'_> {
    /// Row `j` (from the bounds' top): `plan` says what it is made of and
    /// `cov` gives the coverage byte of texel `i` of the bounds, both
    /// called only for a row not seen before. `None` when the row misses
    /// the shape.
    #[inline]
    pub(crate) fn row(
        &mut self,
        j: usize,
        plan: impl FnOnce() -> Option<RowPlan>,
        cov: impl Fn(usize) -> u8,
    ) -> Option<ShapeRow<'_>> {
        let e = &mut *self.entry;
        let w = e.width;
        let band = match *e.rows.get(j)? {
            Row::Empty => return None,
            Row::Ready(band) => band,
            Row::NotYet => {
                let Some(p) = plan() else {
                    *e.rows.get_mut(j)? = Row::Empty;
                    return None;
                };
                let l = p.l.min(w);
                let r = p.r.clamp(l, w);
                let (l16, r16) = (u16::try_from(l).ok()?, u16::try_from(r).ok()?);
                let fresh = e.bytes.len();
                let n = l + (w - r);
                e.bytes.extend((0..l).chain(r..w).map(&cov));
                // The straight rows of a tall box are all alike: they
                // share the bytes of the row above (and so its identity).
                let above = match j.checked_sub(1).and_then(|k| e.rows.get(k)) {
                    Some(&Row::Ready(a)) => Some(a),
                    _ => None,
                };
                let start = match above {
                    Some(a)
                        if (a.l, a.r, a.mid) == (l16, r16, p.mid)
                            && e.bytes.get(a.start as usize..a.start as usize + n)
                                == e.bytes.get(fresh..fresh + n) =>
                    {
                        e.bytes.truncate(fresh);
                        a.start
                    }
                    _ => u32::try_from(fresh).ok()?,
                };
                let band = Band {
                    start,
                    l: l16,
                    r: r16,
                    mid: p.mid,
                };
                *e.rows.get_mut(j)? = Row::Ready(band);
                band
            }
        };
        let start = band.start as usize;
        let (l, r) = (usize::from(band.l), usize::from(band.r));
        let bytes = e.bytes.get(start..start + l + (w - r))?;
        let (left, right) = bytes.split_at(l);
        Some(ShapeRow {
            left,
            mid: band.mid,
            right_from: r,
            right,
            id: band,
        })
    }
}
