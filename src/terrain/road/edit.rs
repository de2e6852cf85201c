//! Bedding a road into a height field: flatten, raise or lower the terrain
//! under it, with an eased falloff back to the original terrain.

use glam::Vec2;

use super::nearest_grid::Grid;
use super::{Road, RoadMesh};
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
    /// of the road as their neighbour under it. The field is bilinear between
    /// its samples and the level surface is not: on a grade round a bend its
    /// cross-sections fan out, most on the inside and where the bend tightens
    /// quickly, so the surface curves across a cell by the grade times the
    /// bend of the stations. The samples of the cells under the road (those
    /// with all four corners in the indent) are therefore fitted to the level
    /// surface, least squares at 4 × 4 points per cell, instead of only
    /// meeting it at the samples. The falloff eases back from there.
    ///
    /// A level or draped road meshed on the result conforms within its
    /// tolerance with no lift (the profile's vertical curvature is bounded for
    /// that, see [`RoadStyle::height_smoothing`](super::RoadStyle::height_smoothing))
    /// where the field's cells can carry the level surface. They cannot on
    /// the inside of a tight bend on a steep grade: no bilinear field of
    /// spacing `h` comes closer to a surface of curvature `c` (1/m) along a
    /// row or column of samples than `c·h²/16`, and the fit comes within
    /// about twice that; there, use a finer field or some lift. Nor where two
    /// parts of the road come closer than their bands (a bend tighter than
    /// half the width plus the margin and a cell): the terrain between them
    /// cannot be at both heights; each sample takes the higher or nearer
    /// part, and the road may not conform there. NaN or negative margin and
    /// falloff count as 0. Parts of the road off the field are skipped.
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
        let level = self.level_mesh(field);
        let mut covered = match &level {
            Some(mesh) => {
                self.rasterise_level_surface(mesh, &grid, &mut target, &mut weight, &mut along)
            }
            None => vec![false; n],
        };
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
        // Between the samples the terrain is bilinear, the road surface is
        // not (on a grade round a bend its stations fan out across the
        // road): fit the samples to the surface over the cells, rather than
        // only meeting it at their corners.
        if let Some(mesh) = &level {
            fit_to_surface(mesh, self.style().lift, &grid, &mut target, &weight);
        }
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

    /// This road's level surface ([`Banking::Level`](super::Banking::Level)
    /// mesh) on `field`; `None` when it cannot be meshed.
    fn level_mesh(&self, field: &HeightField) -> Option<RoadMesh> {
        let mut level = self.clone();
        level.style.banking = super::Banking::Level;
        level.mesh(field).ok()
    }

    /// Writes the level road surface's height (no lift) into every grid
    /// sample a triangle of the level mesh covers, at full weight.
    fn rasterise_level_surface(
        &self,
        mesh: &RoadMesh,
        grid: &Grid,
        target: &mut [f32],
        weight: &mut [f32],
        along: &mut [f32],
    ) -> Vec<bool> {
        let mut covered = vec![false; target.len()];
        // Where the ribbon overlaps itself (the legs of a hairpin wider than
        // its bend) the highest part is the one seen from above: the terrain
        // carries that one, the lower one passes under it.
        rasterise(mesh, self.style().lift, grid, |k, y, s| {
            if let (Some(t), Some(w), Some(seen)) =
                (target.get_mut(k), weight.get_mut(k), covered.get_mut(k))
            {
                if !*seen || y > *t {
                    *t = y;
                    if let Some(a) = along.get_mut(k) {
                        *a = s;
                    }
                }
                *w = 1.0;
                *seen = true;
            }
        });
        covered
    }

    /// `field` with this road bedded in: [`Road::terrain_edit`] applied. The
    /// input field is unchanged.
    pub fn flatten(&self, field: &HeightField, edit: &TerrainEdit) -> HeightField {
        self.terrain_edit(field, edit).apply(field)
    }
}

/// Calls `visit(k, y, s)` for every point `k` of `grid` (row-major) that a
/// triangle of `mesh` covers, with the mesh's height there less `lift` and
/// its arc length along the road. A point on an edge shared by two triangles
/// may be visited by both.
#[expect(
    clippy::cast_possible_truncation,
    clippy::cast_sign_loss,
    reason = "cell ranges: floored at 0 (NaN too) or capped at the last sample, with negative upper ends skipped; float → u32 saturates"
)]
fn rasterise(mesh: &RoadMesh, lift: f32, grid: &Grid, mut visit: impl FnMut(usize, f32, f32)) {
    let (sx, sz) = (grid.step.x, grid.step.y);
    for t_idx in mesh.indices.chunks_exact(3) {
        let corner = |k: usize| {
            let i = t_idx[k] as usize;
            let p = mesh.positions.get(i).copied().unwrap_or(glam::Vec3::NAN);
            let s = mesh.distances.get(i).copied().unwrap_or(f32::NAN);
            (
                glam::Vec3::new(
                    (p.x - grid.origin.x) / sx,
                    p.y - lift,
                    (p.z - grid.origin.y) / sz,
                ),
                s,
            )
        };
        let ((a, sa), (b, sb), (c, sc)) = (corner(0), corner(1), corner(2));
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
                let y = wa * a.y + wb * b.y + wc * c.y;
                visit(k, y, wa * sa + wb * sb + wc * sc);
            }
        }
    }
}

/// Points per cell side at which [`fit_to_surface`] compares the terrain
/// with the road surface: at 0, 1/4, 1/2 and 3/4 of the cell, so corners
/// and edges count too.
const FIT_POINTS: usize = 4;
/// [`FIT_POINTS`] as a lattice factor.
const FIT_POINTS_U32: u32 = 4;

/// Gauss–Seidel sweeps of [`fit_to_surface`]. The fit starts from samples
/// on the surface, so only the miss within a cell or two is left to
/// spread, which takes a few sweeps.
const FIT_SWEEPS: usize = 16;

/// How strongly a sample keeps its starting height in [`fit_to_surface`],
/// against the pull of the road points in its cells (a sample with all four
/// cells under the road has a pull of about 4 · 1.9 in the same units: the
/// sum of its squared bilinear weights at them). Holds a sample that only a
/// few points at the road's rim reach.
const FIT_STIFFNESS: f64 = 0.25;

/// A cell of the fit: the index of its first corner in the grid, and the
/// normal equations of its points for its corners `[00, 10, 01, 11]`: the
/// sums of the products of their bilinear weights, and of each weight and
/// the road surface's height (world y).
struct FitCell {
    cell: usize,
    gram: [[f64; 4]; 4],
    rhs: [f64; 4],
}

/// The bilinear weights of the corners `[00, 10, 01, 11]` at point `p` of a
/// cell of the fit.
fn fit_weights(p: usize) -> [f64; 4] {
    let at = |q: usize| q as f64 / FIT_POINTS as f64;
    let (fx, fz) = (at(p % FIT_POINTS), at(p / FIT_POINTS));
    [
        (1.0 - fx) * (1.0 - fz),
        fx * (1.0 - fz),
        (1.0 - fx) * fz,
        fx * fz,
    ]
}

/// A hasher for cell indices (the fit's map is keyed by them, nothing an
/// attacker picks): one multiply, Fibonacci hashing.
#[derive(Default)]
struct CellHasher(u64);

impl std::hash::Hasher for CellHasher {
    fn finish(&self) -> u64 {
        self.0
    }

    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0 ^ u64::from(b)).wrapping_mul(0x9e37_79b9_7f4a_7c15);
        }
    }

    fn write_usize(&mut self, n: usize) {
        self.0 = (n as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15);
    }
}

/// Moves the samples at the corners of cells under the road so that the
/// bilinear terrain across those cells fits the level surface `mesh` (less
/// `lift`), least squares at [`FIT_POINTS`]² points per cell, rather than
/// only meeting it at the corners: on a grade round a bend the surface's
/// cross-sections fan out (most on the inside, and where the bend tightens
/// quickly), so it curves between samples. Only cells whose four corners
/// are at full weight (in the indent) take part, so the falloff keeps its
/// easing; where the ribbon overlaps itself its highest part counts.
/// Heights (world y) in `target`, one per sample of `grid`.
#[expect(
    clippy::cast_possible_truncation,
    reason = "f64 → f32: a fitted height near the f32 limit may round to ±inf, which is refused below"
)]
fn fit_to_surface(mesh: &RoadMesh, lift: f32, grid: &Grid, target: &mut [f32], weight: &[f32]) {
    let (cols, rows) = (grid.columns as usize, grid.rows as usize);
    let f = FIT_POINTS_U32;
    // The points of all cells: a lattice FIT_POINTS times finer than the
    // grid, on its samples too.
    let (Some(fine_cols), Some(fine_rows)) = (
        grid.columns
            .checked_sub(1)
            .and_then(|c| c.checked_mul(f)?.checked_add(1)),
        grid.rows
            .checked_sub(1)
            .and_then(|r| r.checked_mul(f)?.checked_add(1)),
    ) else {
        return;
    };
    let fine = Grid {
        origin: grid.origin,
        step: grid.step / FIT_POINTS as f32,
        columns: fine_cols,
        rows: fine_rows,
    };
    let mut heights: std::collections::HashMap<
        usize,
        [f32; FIT_POINTS * FIT_POINTS],
        std::hash::BuildHasherDefault<CellHasher>,
    > = std::collections::HashMap::default();
    rasterise(mesh, lift, &fine, |k, y, _| {
        let (fi, fj) = (k % fine_cols as usize, k / fine_cols as usize);
        let cell = (fj / FIT_POINTS) * cols + fi / FIT_POINTS;
        let point = (fj % FIT_POINTS) * FIT_POINTS + fi % FIT_POINTS;
        let ys = heights
            .entry(cell)
            .or_insert([f32::NAN; FIT_POINTS * FIT_POINTS]);
        // `max` ignores NaN: the first height lands, then the highest stays.
        ys[point] = ys[point].max(y);
    });
    let full = |k: usize| {
        weight.get(k).is_some_and(|&w| w >= 1.0) && target.get(k).is_some_and(|t| t.is_finite())
    };
    let corners = |cell: usize| [cell, cell + 1, cell + cols, cell + cols + 1];
    // (The lattice's last row and column belong to no cell.)
    let mut cells: Vec<FitCell> = heights
        .into_iter()
        .filter(|&(cell, _)| {
            cell % cols + 1 < cols && cell / cols + 1 < rows && corners(cell).into_iter().all(full)
        })
        .map(|(cell, ys)| {
            let (mut gram, mut rhs) = ([[0.0; 4]; 4], [0.0; 4]);
            for (p, &y) in ys.iter().enumerate() {
                if y.is_nan() {
                    continue;
                }
                let w = fit_weights(p);
                for a in 0..4 {
                    rhs[a] += w[a] * f64::from(y);
                    for b in 0..4 {
                        gram[a][b] += w[a] * w[b];
                    }
                }
            }
            FitCell { cell, gram, rhs }
        })
        .collect();
    cells.sort_unstable_by_key(|c| c.cell);
    let mut samples: Vec<usize> = cells.iter().flat_map(|c| corners(c.cell)).collect();
    samples.sort_unstable();
    samples.dedup();
    let height = |t: &[f32], k: usize| f64::from(t.get(k).copied().unwrap_or(0.0));
    let start: Vec<f64> = samples.iter().map(|&k| height(target, k)).collect();
    // Each sample's cells and its corner in each, found once (not per sweep):
    // `k` is corner (di, dj) of the cell whose first corner is (i − di, j − dj).
    let around: Vec<[Option<(usize, usize)>; 4]> = samples
        .iter()
        .map(|&k| {
            let (i, j) = (k % cols, k / cols);
            [(0, 0), (1, 0), (0, 1), (1, 1)].map(|(di, dj)| {
                let (ci, cj) = (i.checked_sub(di)?, j.checked_sub(dj)?);
                let c = cells
                    .binary_search_by_key(&(cj * cols + ci), |c| c.cell)
                    .ok()?;
                Some((c, dj * 2 + di))
            })
        })
        .collect();
    for _ in 0..FIT_SWEEPS {
        for ((&k, &rest), around) in samples.iter().zip(&start).zip(&around) {
            let (mut pull, mut stiffness) = (0.0f64, 0.0f64);
            for &(c, me) in around.iter().flatten() {
                let cell = &cells[c];
                let h = corners(cell.cell).map(|q| height(target, q));
                let terrain: f64 = cell.gram[me].iter().zip(&h).map(|(g, h)| g * h).sum();
                pull += cell.rhs[me] - terrain;
                stiffness += cell.gram[me][me];
            }
            let now = height(target, k);
            let new =
                (now + (pull - FIT_STIFFNESS * (now - rest)) / (stiffness + FIT_STIFFNESS)) as f32;
            if let Some(t) = target.get_mut(k)
                && new.is_finite()
            {
                *t = new;
            }
        }
    }
}
