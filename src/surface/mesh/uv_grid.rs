//! A uniform grid over UV space for `locate` (UV → triangle).

use glam::Vec2;

/// Barycentric slack for UVs on shared edges and at the UV border, so a UV
/// exactly on an edge is found despite rounding.
const EDGE_SLACK: f32 = 1e-6;

/// Cells hold the triangles whose UV bounding box overlaps them, in ascending
/// triangle order (CSR layout: `items[starts[c]..starts[c + 1]]`).
#[derive(Clone, Debug)]
pub(crate) struct UvGrid {
    min: Vec2,
    /// Cells per UV unit on each axis.
    scale: Vec2,
    nx: u32,
    ny: u32,
    starts: Vec<u32>,
    items: Vec<u32>,
}

/// Barycentric weights of `p` in the UV triangle `(a, b, c)`; `None` when the
/// UV triangle has no area.
pub(crate) fn uv_barycentric(p: Vec2, a: Vec2, b: Vec2, c: Vec2) -> Option<[f32; 3]> {
    let ab = b - a;
    let ac = c - a;
    let det = ab.perp_dot(ac);
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let ap = p - a;
    let l1 = ap.perp_dot(ac) / det;
    let l2 = ab.perp_dot(ap) / det;
    Some([1.0 - l1 - l2, l1, l2])
}

/// True when the weights describe a point inside the closed triangle (with slack).
pub(crate) fn inside(l: [f32; 3]) -> bool {
    l.iter().all(|&x| x >= -EDGE_SLACK)
}

impl UvGrid {
    /// `uv_tris` are the UV corners of each triangle; `None` entries (UV- or
    /// 3D-degenerate triangles) are never located.
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "grid sides: float → u32 saturates (NaN → 0) and is clamped into 1..=4096 right after; triangle numbers: validation (`validate::triangles`) refuses more than u32::MAX triangles"
    )]
    pub(crate) fn build(uv_tris: &[Option<[Vec2; 3]>]) -> Self {
        let mut lo = Vec2::splat(f32::INFINITY);
        let mut hi = Vec2::splat(f32::NEG_INFINITY);
        let mut count = 0usize;
        for t in uv_tris.iter().flatten() {
            for p in t {
                lo = lo.min(*p);
                hi = hi.max(*p);
            }
            count += 1;
        }
        if count == 0 {
            return Self {
                min: Vec2::ZERO,
                scale: Vec2::ZERO,
                nx: 0,
                ny: 0,
                starts: vec![0],
                items: Vec::new(),
            };
        }
        let size = (hi - lo).max(Vec2::splat(f32::MIN_POSITIVE));
        // Aim for about one triangle per cell, then coarsen while large UV
        // triangles would make the cell lists blow up (bounded memory).
        let aspect = (size.x / size.y).clamp(1e-3, 1e3);
        let mut target = (count as f32).max(1.0);
        let (mut nx, mut ny);
        loop {
            nx = ((target * aspect).sqrt().ceil() as u32).clamp(1, 4096);
            ny = ((target / aspect).sqrt().ceil() as u32).clamp(1, 4096);
            let scale = Vec2::new(nx as f32, ny as f32) / size;
            let entries: u64 = uv_tris
                .iter()
                .flatten()
                .map(|t| {
                    let (x0, y0, x1, y1) = cell_span(t, lo, scale, nx, ny);
                    u64::from(x1 - x0 + 1) * u64::from(y1 - y0 + 1)
                })
                .sum();
            if entries <= 8 * count as u64 + 4096 || (nx == 1 && ny == 1) {
                break;
            }
            target /= 4.0;
        }
        let scale = Vec2::new(nx as f32, ny as f32) / size;
        let cells = (nx * ny) as usize;
        let mut counts = vec![0u32; cells + 1];
        for t in uv_tris.iter().flatten() {
            let (x0, y0, x1, y1) = cell_span(t, lo, scale, nx, ny);
            for y in y0..=y1 {
                for x in x0..=x1 {
                    if let Some(c) = counts.get_mut((y * nx + x) as usize + 1) {
                        *c += 1;
                    }
                }
            }
        }
        for i in 1..counts.len() {
            counts[i] += counts[i - 1];
        }
        let starts = counts;
        let mut fill: Vec<u32> = starts.clone();
        let mut items = vec![0u32; starts.last().copied().unwrap_or(0) as usize];
        for (i, t) in uv_tris.iter().enumerate() {
            let Some(t) = t else { continue };
            let (x0, y0, x1, y1) = cell_span(t, lo, scale, nx, ny);
            for y in y0..=y1 {
                for x in x0..=x1 {
                    let cell = (y * nx + x) as usize;
                    if let Some(f) = fill.get_mut(cell) {
                        if let Some(slot) = items.get_mut(*f as usize) {
                            *slot = i as u32;
                        }
                        *f += 1;
                    }
                }
            }
        }
        Self {
            min: lo,
            scale,
            nx,
            ny,
            starts,
            items,
        }
    }

    /// Candidate triangles for `uv`, ascending; empty outside the grid.
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "the grid position is finite and within the slack of 0..=side here; floored at 0, truncated (= floor) and capped at side - 1"
    )]
    pub(crate) fn candidates(&self, uv: Vec2) -> &[u32] {
        if self.nx == 0 || !uv.is_finite() {
            return &[];
        }
        let g = (uv - self.min) * self.scale;
        // Allow a hair outside the bounds so border UVs are still found.
        let slack = 1e-4;
        if g.x < -slack
            || g.y < -slack
            || g.x > self.nx as f32 + slack
            || g.y > self.ny as f32 + slack
        {
            return &[];
        }
        let x = (g.x.max(0.0) as u32).min(self.nx - 1);
        let y = (g.y.max(0.0) as u32).min(self.ny - 1);
        let cell = (y * self.nx + x) as usize;
        match (self.starts.get(cell), self.starts.get(cell + 1)) {
            (Some(&a), Some(&b)) => self.items.get(a as usize..b as usize).unwrap_or(&[]),
            _ => &[],
        }
    }
}

/// The inclusive cell range covered by a triangle's UV bounding box, grown by
/// the edge slack so border points fall in every cell that may claim them.
#[expect(
    clippy::cast_possible_truncation,
    clippy::cast_sign_loss,
    reason = "floored at 0 (NaN too), saturated by the cast and capped at side - 1"
)]
fn cell_span(t: &[Vec2; 3], lo: Vec2, scale: Vec2, nx: u32, ny: u32) -> (u32, u32, u32, u32) {
    let tmin = t[0].min(t[1]).min(t[2]);
    let tmax = t[0].max(t[1]).max(t[2]);
    let slack = (tmax - tmin) * EDGE_SLACK * 4.0;
    let a = (tmin - slack - lo) * scale;
    let b = (tmax + slack - lo) * scale;
    // Truncation is floor here: negatives (and NaN) clamp to 0 first, and
    // `as` saturates large values. (`floor` is a libm call on baseline
    // x86-64 and was a tenth of the build.)
    let clamp = |v: f32, n: u32| (v.max(0.0) as u32).min(n - 1);
    (
        clamp(a.x, nx),
        clamp(a.y, ny),
        clamp(b.x, nx),
        clamp(b.y, ny),
    )
}
