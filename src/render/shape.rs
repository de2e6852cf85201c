//! Analytic coverage of rounded rectangles (and circles, which are rounded
//! squares): a signed-distance ramp evaluated at pixel centres in **canvas
//! texel coordinates**. Pure functions of canvas position, so the result never
//! depends on which target buffer is being painted.

/// Corner radii in texels, clockwise from top-left.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CornerRadii {
    /// Top-left radius, texels.
    pub top_left: f32,
    /// Top-right radius, texels.
    pub top_right: f32,
    /// Bottom-right radius, texels.
    pub bottom_right: f32,
    /// Bottom-left radius, texels.
    pub bottom_left: f32,
}

impl CornerRadii {
    /// The same radius on every corner.
    pub const fn all(r: f32) -> Self {
        Self {
            top_left: r,
            top_right: r,
            bottom_right: r,
            bottom_left: r,
        }
    }
}

impl From<f32> for CornerRadii {
    fn from(r: f32) -> Self {
        Self::all(r)
    }
}

/// A rounded box ready for coverage queries.
#[derive(Clone, Copy, Debug)]
pub(crate) struct RoundedBox {
    pub x0: f32,
    pub y0: f32,
    pub x1: f32,
    pub y1: f32,
    cx: f32,
    cy: f32,
    bx: f32,
    by: f32,
    /// tl, tr, br, bl, each clamped to `0..=min(bx, by)`.
    r: [f32; 4],
}

/// One row of a rounded box: pixel centres `px < left_end` or `px >= right_start`
/// need [`RoundedBox::coverage`]; those in between all have coverage `mid`.
pub(crate) struct RowSpans {
    pub left_end: f32,
    pub right_start: f32,
    pub mid: f32,
}

impl RowSpans {
    /// The row of a ring: this row of the outer box less `inner`, the inner
    /// box's row (`None` where the inner box misses the row).
    pub(super) fn minus(self, inner: Option<&Self>) -> Self {
        match inner {
            Some(ir) => Self {
                left_end: self.left_end.max(ir.left_end),
                right_start: self.right_start.min(ir.right_start),
                mid: (self.mid - ir.mid).max(0.0),
            },
            None => self,
        }
    }
}

fn sane_radius(r: f32, max: f32) -> f32 {
    if r.is_nan() { 0.0 } else { r.clamp(0.0, max) }
}

impl RoundedBox {
    /// `None` for empty, inverted or non-finite boxes.
    pub(super) fn new(x0: f32, y0: f32, x1: f32, y1: f32, radii: CornerRadii) -> Option<Self> {
        if !(x0.is_finite() && y0.is_finite() && x1.is_finite() && y1.is_finite()) {
            return None;
        }
        if !(x1 > x0 && y1 > y0) {
            return None;
        }
        let bx = (x1 - x0) * 0.5;
        let by = (y1 - y0) * 0.5;
        let max = bx.min(by);
        Some(Self {
            x0,
            y0,
            x1,
            y1,
            cx: x0 + bx,
            cy: y0 + by,
            bx,
            by,
            r: [
                sane_radius(radii.top_left, max),
                sane_radius(radii.top_right, max),
                sane_radius(radii.bottom_right, max),
                sane_radius(radii.bottom_left, max),
            ],
        })
    }

    /// The largest of the four radii (as clamped), texels.
    pub(super) fn max_radius(&self) -> f32 {
        self.r.iter().copied().fold(0.0, f32::max)
    }

    /// The bits of the four radii (tl, tr, br, bl), as clamped.
    pub(super) fn radii_bits(&self) -> [u32; 4] {
        self.r.map(f32::to_bits)
    }

    /// Signed distance from `(px, py)` to the outline (negative inside), texels.
    #[inline]
    pub(super) fn signed_distance(&self, px: f32, py: f32) -> f32 {
        let r = if px > self.cx {
            if py > self.cy { self.r[2] } else { self.r[1] }
        } else if py > self.cy {
            self.r[3]
        } else {
            self.r[0]
        };
        let qx = (px - self.cx).abs() - self.bx + r;
        let qy = (py - self.cy).abs() - self.by + r;
        let outside = (qx.max(0.0) * qx.max(0.0) + qy.max(0.0) * qy.max(0.0)).sqrt();
        qx.max(qy).min(0.0) + outside - r
    }

    /// Area coverage estimate of the pixel centred at `(px, py)`, `0.0..=1.0`.
    #[inline]
    pub(super) fn coverage(&self, px: f32, py: f32) -> f32 {
        (0.5 - self.signed_distance(px, py)).clamp(0.0, 1.0)
    }

    /// For a row of pixel centres at `py` between the corner bands and wholly
    /// inside vertically (`row(py)` gives `mid == 1` and no corner columns):
    /// `Some(py > cy)`, the half it is in. Every such row in the same half has
    /// the same [`RoundedBox::coverage`] at each `px`, to the byte after
    /// `coverage_u8`: with `qy <= 0` the distance is `qx - r` where `qx >= 0`
    /// and `max(qx, qy) - r` otherwise, and where `qy` is the larger the
    /// coverage is at least `1 - ulp`, which rounds to 255 whatever the row.
    pub(super) fn straight_full_row(&self, py: f32) -> Option<bool> {
        let dy = (py - self.cy).abs() - self.by;
        let lower = py > self.cy;
        let (rl, rr) = if lower {
            (self.r[3], self.r[2])
        } else {
            (self.r[0], self.r[1])
        };
        (dy <= -0.5 && dy + rl <= 0.0 && dy + rr <= 0.0).then_some(lower)
    }

    /// [`RoundedBox::row`] with `left_end` and `right_start` measured from
    /// `base` (a whole texel), computed from the edges' distances to it: for
    /// a box whose edges are exact in those distances (see
    /// `shape_cache`), the same numbers wherever the box lies.
    pub(super) fn row_from(&self, py: f32, base: f32) -> Option<RowSpans> {
        self.spans(py, self.x0 - base, self.x1 - base)
    }

    /// The row of pixel centres at `py`, or `None` when the row is outside.
    pub(super) fn row(&self, py: f32) -> Option<RowSpans> {
        self.spans(py, self.x0, self.x1)
    }

    /// [`RoundedBox::row`] with the left and right edges given (as
    /// distances from some origin).
    fn spans(&self, py: f32, x0: f32, x1: f32) -> Option<RowSpans> {
        let dy = (py - self.cy).abs() - self.by;
        if dy >= 0.5 {
            return None;
        }
        let (rl, rr) = if py > self.cy {
            (self.r[3], self.r[2])
        } else {
            (self.r[0], self.r[1])
        };
        // Outside a corner's band (qy <= 0) the distance is the plain box
        // distance, so only the edge column needs per-pixel work.
        let band = |r: f32| if dy + r > 0.0 { r } else { 0.0 };
        let (rl, rr) = (band(rl), band(rr));
        // Outside the corner columns the rounded box distance is the box
        // distance, and the vertical part dominates wherever coverage < 1
        // (see the module docs); one extra texel keeps the edge AA exact.
        Some(RowSpans {
            left_end: x0 + rl + 1.0,
            right_start: x1 - rr - 1.0,
            mid: (0.5 - dy).clamp(0.0, 1.0),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn row_spans_agree_with_per_pixel_coverage() {
        let b = RoundedBox::new(
            3.3,
            2.6,
            40.2,
            21.7,
            CornerRadii {
                top_left: 6.0,
                top_right: 0.0,
                bottom_right: 9.5,
                bottom_left: 2.0,
            },
        )
        .expect("box");
        for y in 0..26 {
            let py = y as f32 + 0.5;
            let row = b.row(py);
            for x in 0..45 {
                let px = x as f32 + 0.5;
                let exact = b.coverage(px, py);
                let fast = match &row {
                    None => 0.0,
                    Some(r) if px < r.left_end || px >= r.right_start => exact,
                    Some(r) => r.mid,
                };
                assert!((exact - fast).abs() < 1e-5, "({x},{y}) {exact} vs {fast}");
            }
        }
    }

    /// Every straight, fully covered row of a half has the same coverage
    /// byte at every column as the first such row (what `paint_rounded`
    /// reuses), over boxes with fractional edges, mixed radii (zero, small,
    /// a pill's half width) and sizes from 1 texel.
    #[test]
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "a random number in 0..4 picks the kind of radius"
    )]
    fn straight_rows_share_their_coverage_bytes() {
        let byte = crate::render::blend::coverage_u8;
        let mut checked = 0;
        let mut seed = 0x9e37_79b9_u32;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            (seed >> 8) as f32 / 16_777_216.0
        };
        for _ in 0..400 {
            let x0 = next() * 20.0 - 2.0;
            let y0 = next() * 20.0 - 2.0;
            let w = 0.3 + next() * 40.0;
            let h = 0.3 + next() * 300.0;
            let mut radius = || match (next() * 4.0) as u32 {
                0 => 0.0,
                1 => next() * 0.7,
                2 => w.min(h) * 0.5,
                _ => next() * 12.0,
            };
            let radii = CornerRadii {
                top_left: radius(),
                top_right: radius(),
                bottom_right: radius(),
                bottom_left: radius(),
            };
            let Some(b) = RoundedBox::new(x0, y0, x0 + w, y0 + h, radii) else {
                continue;
            };
            let mut first: [Option<Vec<u32>>; 2] = [None, None];
            for y in -3..320 {
                let py = y as f32 + 0.5;
                let Some(half) = b.straight_full_row(py) else {
                    continue;
                };
                let row: Vec<u32> = (-4..50)
                    .map(|x| byte(b.coverage(x as f32 + 0.5, py)))
                    .collect();
                match &first[usize::from(half)] {
                    Some(f) => {
                        assert_eq!(f, &row, "{b:?} row {y}");
                        checked += 1;
                    }
                    None => first[usize::from(half)] = Some(row),
                }
            }
        }
        assert!(checked > 10_000, "only {checked} rows compared");
    }
}
