//! Bedding a road into a height field: flatten, raise or lower the terrain
//! under it, with an eased falloff back to the original terrain.

use glam::Vec2;

use super::Road;
use super::nearest_grid::Grid;
use crate::terrain::HeightField;

/// What the edit may do to the terrain under the road.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EditMode {
    /// Raise terrain below the road and lower terrain above it: the road's
    /// band ends up exactly at road height.
    Flatten,
    /// Only raise terrain that lies below the road (an embankment); terrain
    /// above the road stays.
    Raise,
    /// Only lower terrain that lies above the road (a cutting); terrain below
    /// the road stays.
    Lower,
}

/// How a road is bedded into the terrain. Lengths are world units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TerrainEdit {
    /// Flatten, raise or lower.
    pub mode: EditMode,
    /// The indent extends this far beyond each road edge at full strength,
    /// so every terrain cell the road touches is fully bedded (at least a
    /// cell diagonal is needed for that; the default is 1.5 cells).
    pub margin: f32,
    /// Beyond the indent, the edit fades back to the original terrain over
    /// this distance with a smoothstep ease.
    pub falloff: f32,
}

impl TerrainEdit {
    /// Flatten with a margin of 1.5 cells of `field` and a falloff of `falloff`.
    pub fn flatten(field: &HeightField, falloff: f32) -> Self {
        Self {
            mode: EditMode::Flatten,
            margin: 1.5 * field.spacing(),
            falloff,
        }
    }
}

/// A non-destructive edit layer: target heights and weights for a block of
/// samples of a height field, applied with [`HeightEdit::apply`].
#[derive(Clone, Debug, PartialEq)]
pub struct HeightEdit {
    mode: EditMode,
    /// First column and row of the block in the field.
    i0: u32,
    j0: u32,
    columns: u32,
    rows: u32,
    /// Road height per block sample (world y).
    target: Vec<f32>,
    /// Blend weight per block sample, 0..1.
    weight: Vec<f32>,
}

impl HeightEdit {
    /// The samples the edit touches: `(first column, first row, columns, rows)`.
    pub fn region(&self) -> (u32, u32, u32, u32) {
        (self.i0, self.j0, self.columns, self.rows)
    }

    /// A new field: `field` with the edit applied (the input is unchanged).
    /// `field` should be the one the edit was made for; samples outside it
    /// are ignored.
    #[expect(
        clippy::cast_possible_truncation,
        reason = "a blend between two f32 heights (weight in 0..1) lies between them, so f64 → f32 only rounds; an overflowed target is skipped below"
    )]
    pub fn apply(&self, field: &HeightField) -> HeightField {
        let mut heights = field.heights().to_vec();
        let cols = field.columns() as usize;
        for bj in 0..self.rows as usize {
            for bi in 0..self.columns as usize {
                let b = bj * self.columns as usize + bi;
                let (Some(&w), Some(&t)) = (self.weight.get(b), self.target.get(b)) else {
                    continue;
                };
                let k = (self.j0 as usize + bj) * cols + self.i0 as usize + bi;
                let Some(h) = heights.get_mut(k) else {
                    continue;
                };
                // In f64: heights near the f32 limit must not overflow.
                let (hd, td) = (f64::from(*h), f64::from(t));
                let delta = match self.mode {
                    EditMode::Flatten => td - hd,
                    EditMode::Raise => (td - hd).max(0.0),
                    EditMode::Lower => (td - hd).min(0.0),
                };
                // Full strength lands exactly on the road height, with no
                // rounding residue, so a road on the band needs no lift.
                let new = if w >= 1.0 && delta != 0.0 {
                    t
                } else {
                    (hd + delta * f64::from(w)) as f32
                };
                // A target that overflowed (far past a steep end) is skipped.
                if new.is_finite() && t.is_finite() {
                    *h = new;
                }
            }
        }
        HeightField::from_vec_unchecked(
            field.columns(),
            field.rows(),
            field.spacing(),
            field.origin(),
            heights,
        )
    }
}

/// Grows the covered samples (under the road) into the indent, one
/// 8-neighbourhood ring per step. A new sample continues the ribbon of its
/// covered neighbour (the one whose road is highest): its road height is
/// [`Road::height_at`] of the nearest centreline point within
/// [`Dilation::window`] of the neighbour's along — on an ordinary bend that
/// is the sample's own nearest point; inside a tight bend, where the nearest
/// point belongs to another part of the road, it stays on the neighbour's.
struct Dilation<'a> {
    grid: &'a Grid,
    /// The centreline as a fine polyline `(arc length, point)`.
    polyline: &'a [(f32, Vec2)],
    /// Arc length searched either side of the neighbour's along, world units.
    window: f32,
    /// Total length and whether the road is a loop (where along wraps).
    length: f32,
    closed: bool,
}

impl Dilation<'_> {
    fn run(
        &self,
        road: &Road,
        steps: usize,
        covered: &mut [bool],
        target: &mut [f32],
        weight: &[f32],
        along: &mut [f32],
    ) {
        let (w, h) = (self.grid.columns as usize, self.grid.rows as usize);
        for _ in 0..steps {
            let before = covered.to_vec();
            let mut changed = false;
            for j in 0..h {
                for i in 0..w {
                    let k = j * w + i;
                    // Only into the indent: the falloff keeps its easing.
                    if before[k] || weight[k] < 1.0 {
                        continue;
                    }
                    // The covered neighbour whose road is highest.
                    let mut best: Option<usize> = None;
                    for (di, dj) in [
                        (-1, -1),
                        (0, -1),
                        (1, -1),
                        (-1, 0),
                        (1, 0),
                        (-1, 1),
                        (0, 1),
                        (1, 1),
                    ] {
                        let (Some(x), Some(y)) =
                            (i.checked_add_signed(di), j.checked_add_signed(dj))
                        else {
                            continue;
                        };
                        if x >= w || y >= h {
                            continue;
                        }
                        let n = y * w + x;
                        if before[n] && best.is_none_or(|b| target[n] > target[b]) {
                            best = Some(n);
                        }
                    }
                    let Some(n) = best else { continue };
                    let q = self.grid.origin + Vec2::new(i as f32, j as f32) * self.grid.step;
                    let s = self.nearest_along_near(q, along[n]).unwrap_or(along[n]);
                    along[k] = s;
                    target[k] = road.profile.at_extended(s);
                    covered[k] = true;
                    changed = true;
                }
            }
            if !changed {
                break;
            }
        }
    }

    /// The arc length of the point of the polyline nearest to `q` among
    /// those within the window around `seed`. Beyond the ends of an open
    /// road it continues along the end chord (as [`Road::nearest_on_grid`]
    /// does). `None` when the window holds no chord.
    fn nearest_along_near(&self, q: Vec2, seed: f32) -> Option<f32> {
        let mut best: Option<(f32, f32)> = None;
        let mut search = |lo: f32, hi: f32, shift: f32| {
            let pl = self.polyline;
            let first = pl.partition_point(|&(s, _)| s < lo).saturating_sub(1);
            let last = pl
                .partition_point(|&(s, _)| s <= hi)
                .min(pl.len().saturating_sub(1));
            for c in first..last {
                let ((s0, p0), (s1, p1)) = (pl[c], pl[c + 1]);
                let d = p1 - p0;
                let len2 = d.length_squared();
                let free = if len2 > 0.0 {
                    (q - p0).dot(d) / len2
                } else {
                    0.0
                };
                let lambda = free.clamp(0.0, 1.0);
                let dist = q.distance_squared(p0 + d * lambda);
                let open_start = !self.closed && c == 0 && free < 0.0;
                let open_end = !self.closed && c + 2 == pl.len() && free > 1.0;
                let t = if open_start || open_end { free } else { lambda };
                if best.is_none_or(|(bd, _)| dist < bd) {
                    best = Some((dist, s0 + (s1 - s0) * t + shift));
                }
            }
        };
        let (lo, hi) = (seed - self.window, seed + self.window);
        search(lo, hi, 0.0);
        if self.closed && self.length > 0.0 {
            // The window may wrap past the loop's seam.
            search(lo + self.length, hi + self.length, -self.length);
            search(lo - self.length, hi - self.length, self.length);
        }
        best.map(|(_, s)| s)
    }
}

impl Road {
    /// The edit layer that beds this road into `field` (see [`TerrainEdit`]).
    ///
    /// Samples under the road get the height of the road's level surface
    /// there (the [`Banking::Level`](super::Banking::Level) mesh without lift,
    /// rasterised onto the grid, so the band follows the ribbon exactly, also
    /// on the inside of bends where another part of the centreline is
    /// nearer; where the ribbon overlaps itself, its highest part). Samples
    /// within the margin of the edges continue the ribbon outwards: the
    /// [`Road::height_at`] of their nearest centreline point on the same part
    /// of the road as their neighbour under it. The falloff eases back from
    /// there. A level or draped road meshed on the result conforms within its
    /// tolerance with no lift (the profile's vertical curvature is bounded for
    /// that, see [`RoadStyle::height_smoothing`](super::RoadStyle::height_smoothing)),
    /// except where two parts of the road come closer than
    /// their bands (a bend tighter than half the width plus the margin and
    /// a cell): the terrain between them cannot be at both heights; each
    /// sample takes the higher or nearer part, and the road may not conform
    /// there. NaN or negative margin and falloff count as 0.
    /// Parts of the road off the field are skipped.
    pub fn terrain_edit(&self, field: &HeightField, edit: &TerrainEdit) -> HeightEdit {
        let margin = if edit.margin > 0.0 { edit.margin } else { 0.0 };
        let falloff = if edit.falloff > 0.0 {
            edit.falloff
        } else {
            0.0
        };
        let half_max = 0.5 * self.style().width.max();
        let reach = half_max + margin + falloff;
        let sp = field.spacing();
        let grid = Grid {
            origin: field.origin(),
            step: glam::Vec2::splat(sp),
            columns: field.columns(),
            rows: field.rows(),
        };
        let chord = (0.25 * sp).min(0.5);
        let polyline = self.centreline_polyline(chord);
        let near = self.nearest_on_grid(&grid, reach, &polyline);
        let n = near.distance.len();
        let mut weight = vec![0.0f32; n];
        let mut target = vec![0.0f32; n];
        for k in 0..n {
            let (d, s) = (near.distance[k], near.along[k]);
            if !d.is_finite() {
                continue;
            }
            let indent = 0.5 * self.width_at(s) + margin;
            weight[k] = if d <= indent {
                1.0
            } else if falloff > 0.0 && d < indent + falloff {
                let t = 1.0 - (d - indent) / falloff;
                t * t * (3.0 - 2.0 * t)
            } else {
                0.0
            };
            target[k] = self.profile.at_extended(s);
        }
        let mut along = near.along.clone();
        let mut covered =
            self.rasterise_level_surface(field, &grid, &mut target, &mut weight, &mut along);
        // The margin continues the ribbon's own heights outwards (the nearest
        // centreline point can belong to another part of a bend), so every
        // cell the road touches has its four corners on the road surface.
        // (No ring count beyond the grid's size matters; huge margins saturate.)
        let rings = (grid.columns + grid.rows) as f32;
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "the margin is finite or +inf and non-negative, capped at the ring count; float → usize saturates"
        )]
        let steps = (margin / sp).ceil().min(rings) as usize + 1;
        let grow = Dilation {
            grid: &grid,
            polyline: &polyline,
            // Round an ordinary bend a sample's nearest point is within a
            // few cells of arc length of its neighbour's.
            window: 2.0 * half_max + 4.0 * sp,
            length: self.length(),
            closed: self.centreline().is_closed(),
        };
        grow.run(self, steps, &mut covered, &mut target, &weight, &mut along);
        // The block of samples the edit touches.
        let (mut i0, mut j0, mut i1, mut j1) = (u32::MAX, u32::MAX, 0, 0);
        for (k, w) in weight.iter().enumerate() {
            if *w > 0.0 {
                #[expect(
                    clippy::cast_possible_truncation,
                    reason = "k indexes the grid's columns × rows samples, so its column and row fit u32"
                )]
                let (i, j) = (
                    (k % grid.columns as usize) as u32,
                    (k / grid.columns as usize) as u32,
                );
                (i0, j0, i1, j1) = (i0.min(i), j0.min(j), i1.max(i), j1.max(j));
            }
        }
        if i0 > i1 || j0 > j1 {
            return HeightEdit {
                mode: edit.mode,
                i0: 0,
                j0: 0,
                columns: 0,
                rows: 0,
                target: Vec::new(),
                weight: Vec::new(),
            };
        }
        let (columns, rows) = (i1 - i0 + 1, j1 - j0 + 1);
        let mut block_target = Vec::with_capacity(columns as usize * rows as usize);
        let mut block_weight = Vec::with_capacity(columns as usize * rows as usize);
        for j in j0..=j1 {
            let row = j as usize * grid.columns as usize;
            let range = row + i0 as usize..=row + i1 as usize;
            block_target.extend_from_slice(&target[range.clone()]);
            block_weight.extend_from_slice(&weight[range]);
        }
        HeightEdit {
            mode: edit.mode,
            i0,
            j0,
            columns,
            rows,
            target: block_target,
            weight: block_weight,
        }
    }

    /// Writes the level road surface's height (no lift) into every grid
    /// sample a triangle of the level mesh covers, at full weight.
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "cell ranges: floored at 0 (NaN too) or capped at the last sample, with negative upper ends skipped; float → u32 saturates"
    )]
    fn rasterise_level_surface(
        &self,
        field: &HeightField,
        grid: &Grid,
        target: &mut [f32],
        weight: &mut [f32],
        along: &mut [f32],
    ) -> Vec<bool> {
        let mut covered = vec![false; target.len()];
        let mut level = self.clone();
        level.style.banking = super::Banking::Level;
        let Ok(mesh) = level.mesh(field) else {
            return covered;
        };
        let lift = self.style().lift;
        let sp = grid.step.x;
        // Where the ribbon overlaps itself (the legs of a hairpin wider than
        // its bend) the highest part is the one seen from above: the terrain
        // carries that one, the lower one passes under it.
        for t_idx in mesh.indices.chunks_exact(3) {
            let [a, b, c] = [0, 1, 2].map(|k| {
                let p = mesh.positions[t_idx[k] as usize];
                glam::Vec3::new(
                    (p.x - grid.origin.x) / sp,
                    p.y - lift,
                    (p.z - grid.origin.y) / sp,
                )
            });
            let lo = a.min(b).min(c);
            let hi = a.max(b).max(c);
            let (i0, j0) = (lo.x.ceil().max(0.0) as u32, lo.z.ceil().max(0.0) as u32);
            let i1 = hi.x.floor().min(grid.columns as f32 - 1.0);
            let j1 = hi.z.floor().min(grid.rows as f32 - 1.0);
            if i1 < 0.0 || j1 < 0.0 {
                continue;
            }
            let area = (b.x - a.x) * (c.z - a.z) - (c.x - a.x) * (b.z - a.z);
            if area == 0.0 || !area.is_finite() {
                continue;
            }
            for j in j0..=j1 as u32 {
                for i in i0..=i1 as u32 {
                    let (x, z) = (i as f32, j as f32);
                    let wb = ((x - a.x) * (c.z - a.z) - (c.x - a.x) * (z - a.z)) / area;
                    let wc = ((b.x - a.x) * (z - a.z) - (x - a.x) * (b.z - a.z)) / area;
                    let wa = 1.0 - wb - wc;
                    let eps = -1e-5;
                    if wa < eps || wb < eps || wc < eps {
                        continue;
                    }
                    let k = j as usize * grid.columns as usize + i as usize;
                    if let (Some(t), Some(w), Some(seen)) =
                        (target.get_mut(k), weight.get_mut(k), covered.get_mut(k))
                    {
                        let y = wa * a.y + wb * b.y + wc * c.y;
                        if !*seen || y > *t {
                            *t = y;
                            if let Some(s) = along.get_mut(k) {
                                let d = |q: u32| mesh.distances[q as usize];
                                *s = wa * d(t_idx[0]) + wb * d(t_idx[1]) + wc * d(t_idx[2]);
                            }
                        }
                        *w = 1.0;
                        *seen = true;
                    }
                }
            }
        }
        covered
    }

    /// `field` with this road bedded in: [`Road::terrain_edit`] applied. The
    /// input field is unchanged.
    pub fn flatten(&self, field: &HeightField, edit: &TerrainEdit) -> HeightField {
        self.terrain_edit(field, edit).apply(field)
    }
}
