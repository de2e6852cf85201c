//! Building the road's triangle mesh: cross-sections along the arc length,
//! added adaptively until every strip between two of them conforms to the
//! terrain and has only upward-facing, non-degenerate triangles.

use glam::{Vec2, Vec3};

use super::{Banking, Road, RoadError, RoadSurface};
use crate::surface::TriangleMesh;
use crate::terrain::{Terrain, edge_alpha};

/// The most vertices a road mesh may have (16 M); beyond it
/// [`Road::mesh`] fails with [`RoadError::TooLarge`].
pub const MAX_ROAD_VERTICES: usize = 1 << 24;

/// A width step ([`Width::keyed`](super::Width::keyed) with equal distances)
/// is meshed as a ramp over this fraction of the road's length (at least
/// [`STEP_RAMP_MIN`] world units): short enough to read as a step, long
/// enough for f32 arc lengths to resolve and for the mesh to follow the
/// terrain across it.
pub const STEP_RAMP: f32 = 1e-5;

/// The shortest ramp a width step is meshed over, world units (2 cm).
pub const STEP_RAMP_MIN: f32 = 0.02;

/// The most quads across a road, however fine the terrain.
const MAX_COLUMNS: u32 = 256;

/// On the inside of a bend tighter than the half width, the inner half of
/// the cross-section is narrowed to this fraction of the bend radius, so the
/// inner edge never folds back on itself.
const INNER_LIMIT: f32 = 0.8;

/// A road's triangle mesh, in world space (y up). One entry per vertex in
/// each `Vec` except `indices` (three per triangle, counter-clockwise seen
/// from above, so every face normal points up).
///
/// Vertices come in cross-sections (rows) of `columns + 1`, ordered along the
/// road; within a row from the right edge (`u = 0`) to the left edge
/// (`u = 1`), facing along the road. With v growing along the road this
/// keeps the front side (`dpdv × dpdu`) up.
#[derive(Clone, Debug, PartialEq)]
pub struct RoadMesh {
    /// Positions, world units.
    pub positions: Vec<Vec3>,
    /// Unit normals (world space, upward): the terrain's normal for
    /// [`Banking::FollowTerrain`], the level cross-section's for [`Banking::Level`].
    pub normals: Vec<Vec3>,
    /// UVs: u across the road from 0 (right edge) to 1 (left edge); v = the
    /// road's 3D length from its start to the cross-section divided by
    /// [`RoadStyle::texture_scale`](super::RoadStyle::texture_scale), continuous along the whole road.
    pub uvs: Vec<Vec2>,
    /// Blend alpha per vertex ([`edge_alpha`]): 1 on the road's core, 0 at
    /// the edges.
    pub alphas: Vec<f32>,
    /// Arc length of the vertex's cross-section along the centreline, world units.
    pub distances: Vec<f32>,
    /// Signed offset from the centreline in the ground plane, world units
    /// (positive to the right facing along the road, see [`Road`]).
    /// On the inside of tight bends it is smaller than the nominal offset.
    pub offsets: Vec<f32>,
    /// Three indices per triangle.
    pub indices: Vec<u32>,
    /// Quads across the road (each row has `columns + 1` vertices).
    pub columns: u32,
}

impl RoadMesh {
    /// Number of cross-sections.
    pub fn rows(&self) -> usize {
        self.positions.len() / (self.columns as usize + 1)
    }

    /// Positions, UVs and indices as a [`TriangleMesh`] (copies).
    pub fn triangle_mesh(&self) -> TriangleMesh {
        (
            self.positions.clone(),
            self.uvs.clone(),
            self.indices.clone(),
        )
    }

    /// The mesh as a ray-castable [`RoadSurface`] (a `MeshSurface` with the
    /// vertex normals, reporting [`RoadHit`](super::RoadHit)s).
    ///
    /// Errors: [`RoadError::Mesh`] (cannot happen for meshes built by
    /// [`Road::mesh`], whose data is finite and consistent).
    pub fn surface(&self) -> Result<RoadSurface, RoadError> {
        RoadSurface::new(self)
    }
}

/// One cross-section's frame.
#[derive(Clone, Copy, Debug)]
struct Row {
    s: f32,
    centre: Vec2,
    /// Unit normal in the ground plane (spline normal: positive offsets).
    normal: Vec2,
    /// Half width, world units.
    half: f32,
    /// Offset multiplier for the positive side and the negative side.
    scale_pos: f32,
    scale_neg: f32,
}

/// A cross-section's vertices.
#[derive(Clone, Debug)]
struct Section {
    row: Row,
    positions: Vec<Vec3>,
    centre_y: f32,
}

impl Road {
    /// Builds the mesh on `terrain` (the one the road was laid on, or an
    /// edited one such as [`Road::flatten`]'s result).
    ///
    /// Cross-sections start at most [`max_segment`](super::RoadStyle::max_segment)
    /// (and one terrain cell) apart and are halved where a strip between two
    /// fails a check: with [`Banking::FollowTerrain`] the mesh must stay
    /// within half the tolerance of `terrain + lift` at 7 points inside
    /// every triangle; with [`Banking::Level`] the mesh must follow the height
    /// profile within half the tolerance; and every triangle must face up
    /// with a non-vanishing area. If halving until no vertex moves more than
    /// a millimetre (or 1/256 of a terrain cell, if larger) cannot make a
    /// strip conform, the number of quads across
    /// doubles (up to 256, and to columns a sixteenth of a terrain cell
    /// wide) and the mesh is rebuilt.
    ///
    /// A width step (equal key distances in [`Width::keyed`](super::Width::keyed))
    /// is built as a ramp over [`STEP_RAMP`] of the road's length (at least
    /// [`STEP_RAMP_MIN`]), halved like any other strip: across a jump of
    /// the edge in no length no strip could follow the terrain.
    ///
    /// Tight bends: on the inside of a bend of radius `r` below the half
    /// width, the inner half of the section narrows to `0.8 r`, so the inner
    /// edge keeps moving forward and never folds. At a cusp of the
    /// centreline (a radius so small, well below a millimetre, that f32 arc
    /// lengths cannot resolve the turn), a triangle that would be flipped or
    /// degenerate is left out rather than emitted; the gap is as small as
    /// that unresolvable turn.
    ///
    /// Errors: [`RoadError::NonFiniteTerrain`], [`RoadError::TooLarge`].
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "column counts: finite, float → u32 saturates and is capped at MAX_COLUMNS or floored at 1 right after"
    )]
    pub fn mesh(&self, terrain: &impl Terrain) -> Result<RoadMesh, RoadError> {
        let detail = terrain
            .detail_spacing()
            .filter(|d| d.is_finite() && *d > 0.0)
            .unwrap_or(self.style.width.max() / 8.0);
        // Columns no wider than half a terrain cell.
        let wanted = (self.style.width.max() / (0.5 * detail)).ceil();
        let mut columns = self
            .style
            .cross_segments
            .max(1)
            .max(if wanted.is_finite() { wanted as u32 } else { 1 })
            .min(MAX_COLUMNS);
        // Finer columns stop helping once they are far below the terrain's
        // detail: then the tolerance is what cannot be met.
        let finest = (self.style.width.max() / (detail / 16.0)).ceil();
        let finest = if finest.is_finite() {
            (finest as u32).max(1)
        } else {
            1
        };
        loop {
            let (sections, conformed) = self.sections(terrain, columns, detail)?;
            if conformed || columns >= MAX_COLUMNS || columns >= finest {
                return self.assemble(terrain, &sections, columns);
            }
            columns = (columns * 2).min(MAX_COLUMNS);
        }
    }

    fn row(&self, s: f32) -> Row {
        let c = &self.centreline;
        let ramp = (self.length() * STEP_RAMP).max(STEP_RAMP_MIN);
        let half = 0.5 * self.style.width.at_ramped(s, ramp);
        let kappa = c.curvature_at_distance(s);
        // Curvature > 0 turns toward the normal: the positive side is inside.
        let limit = |k: f32| {
            if k * half > INNER_LIMIT {
                INNER_LIMIT / (k * half)
            } else {
                1.0
            }
        };
        Row {
            s,
            centre: c.position_at_distance(s),
            normal: c.normal_at_distance(s),
            half,
            scale_pos: limit(kappa),
            scale_neg: limit(-kappa),
        }
    }

    /// Nominal offset of column `k` of `columns` (u = k / columns).
    fn nominal(row: &Row, k: u32, columns: u32) -> f32 {
        row.half * (1.0 - 2.0 * k as f32 / columns as f32)
    }

    fn effective(row: &Row, offset: f32) -> f32 {
        offset
            * if offset > 0.0 {
                row.scale_pos
            } else {
                row.scale_neg
            }
    }

    fn section(&self, terrain: &impl Terrain, s: f32, columns: u32) -> Result<Section, RoadError> {
        self.section_at(terrain, self.row(s), columns)
    }

    fn section_at(
        &self,
        terrain: &impl Terrain,
        row: Row,
        columns: u32,
    ) -> Result<Section, RoadError> {
        let lift = self.style.lift;
        let level = self.height_at(row.s);
        let mut positions = Vec::with_capacity(columns as usize + 1);
        for k in 0..=columns {
            let o = Self::effective(&row, Self::nominal(&row, k, columns));
            let p = row.centre + row.normal * o;
            let y = match self.style.banking {
                Banking::FollowTerrain => terrain.height(p.x, p.y),
                Banking::Level => level,
            };
            if !y.is_finite() {
                return Err(RoadError::NonFiniteTerrain);
            }
            // A finite lift (say 3e38) can still carry the surface past f32.
            let y = y + lift;
            if !y.is_finite() {
                return Err(RoadError::TooLarge);
            }
            positions.push(Vec3::new(p.x, y, p.y));
        }
        let centre_y = match self.style.banking {
            Banking::FollowTerrain => terrain.height(row.centre.x, row.centre.y),
            Banking::Level => level,
        } + lift;
        if !centre_y.is_finite() {
            return Err(RoadError::TooLarge);
        }
        Ok(Section {
            row,
            positions,
            centre_y,
        })
    }

    /// Cross-sections in order along the road, and whether every strip
    /// conformed before reaching the smallest step.
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "step counts: float → usize saturates (NaN → 0), is floored at 1 or capped at 64, and a saturated row count fails the MAX_ROAD_VERTICES check"
    )]
    fn sections(
        &self,
        terrain: &impl Terrain,
        columns: u32,
        detail: f32,
    ) -> Result<(Vec<Section>, bool), RoadError> {
        let length = self.length();
        let step = self.style.max_segment.min(detail);
        let n = ((length / step).ceil() as usize).max(1);
        let per_row = columns as usize + 1;
        let max_rows = MAX_ROAD_VERTICES / per_row;
        if n > max_rows {
            return Err(RoadError::TooLarge);
        }
        // Conforming stops halving when no vertex moves more than a
        // millimetre, or 1/256 of a terrain cell on coarse terrains: a cost
        // bound for cliffs the tolerance cannot follow (a 3 m cell would
        // otherwise be cut into thousands of sections, each column count
        // again); both stop where f32 arc lengths stop resolving.
        let min_step = (detail / 256.0).max(1e-3);
        let min_turn_step = (length * 1e-7).max(1e-5);
        let mut out: Vec<Section> = Vec::with_capacity(n + 1);
        let mut conformed = true;
        let mut prev = self.section(terrain, 0.0, columns)?;
        for i in 1..=n {
            let s1 = if i == n {
                length
            } else {
                length * (i as f32 / n as f32)
            };
            let next = self.section(terrain, s1, columns)?;
            // Depth-first halving of [prev, next]; `stack` holds the pending
            // right ends, nearest last.
            let mut stack = vec![next];
            while let Some(b) = stack.pop() {
                let check = self.strip_ok(terrain, &prev, &b);
                let span = b.row.s - prev.row.s;
                let split = span > min_turn_step
                    && match check {
                        StripCheck::Ok => false,
                        // Measured where the section moves most: round a
                        // tight bend the outer edge travels far more than
                        // the centre.
                        StripCheck::Height => widest_step(&prev, &b) > min_step,
                        StripCheck::Orientation => true,
                    };
                if split {
                    let mid = 0.5 * (prev.row.s + b.row.s);
                    let m = self.section(terrain, mid, columns)?;
                    stack.push(b);
                    stack.push(m);
                    continue;
                }
                // A cusp: the section turns fast where f32 arc lengths no
                // longer split. Fan around the centre instead, turning the
                // normal in small steps (the inner side, already narrowed to
                // almost nothing there, only loses empty triangles).
                let turn = prev.row.normal.angle_to(b.row.normal).abs();
                if !matches!(check, StripCheck::Ok) && turn > FAN_STEP && turn.is_finite() {
                    let steps = ((turn / FAN_STEP).ceil() as usize).min(64);
                    for k in 1..steps {
                        let f = k as f32 / steps as f32;
                        let row = fan_row(&prev.row, &b.row, f);
                        let sec = self.section_at(terrain, row, columns)?;
                        out.push(std::mem::replace(&mut prev, sec));
                    }
                }
                // Orientation failures at the smallest step are kept (the
                // property tests show none occur); height failures ask for
                // more columns.
                if matches!(check, StripCheck::Height) {
                    conformed = false;
                }
                if out.len() + stack.len() + 2 > max_rows {
                    return Err(RoadError::TooLarge);
                }
                out.push(std::mem::replace(&mut prev, b));
            }
        }
        out.push(prev);
        Ok((out, conformed))
    }

    /// Checks the strip of triangles between sections `a` and `b`.
    fn strip_ok(&self, terrain: &impl Terrain, a: &Section, b: &Section) -> StripCheck {
        let columns = a.positions.len() - 1;
        let lift = self.style.lift;
        // A tolerance below what f32 resolves at these heights cannot be
        // met; it is raised to that (and at least 0.1 mm).
        let scale = a.centre_y.abs().max(b.centre_y.abs());
        let tol = 0.5 * self.style.tolerance.max(1e-4).max(scale * 1e-6);
        let mut height_bad = false;
        for k in 0..columns {
            let (p00, p01) = (a.positions[k], a.positions[k + 1]);
            let (p10, p11) = (b.positions[k], b.positions[k + 1]);
            for [t0, t1, t2] in [[p00, p10, p01], [p01, p10, p11]] {
                if !faces_up(t0, t1, t2) {
                    return StripCheck::Orientation;
                }
                if height_bad || self.style.banking == Banking::Level {
                    continue;
                }
                for (wa, wb) in LATTICE {
                    let p = t0 * (1.0 - wa - wb) + t1 * wa + t2 * wb;
                    let h = terrain.height(p.x, p.z) + lift;
                    if !((p.y - h).abs() <= tol) {
                        height_bad = true;
                        break;
                    }
                }
            }
        }
        if self.style.banking == Banking::Level {
            let mid = 0.5 * (a.row.s + b.row.s);
            let h = self.height_at(mid) + lift;
            if !((0.5 * (a.centre_y + b.centre_y) - h).abs() <= tol) {
                height_bad = true;
            }
        }
        if height_bad {
            StripCheck::Height
        } else {
            StripCheck::Ok
        }
    }

    #[expect(
        clippy::cast_possible_truncation,
        reason = "vertex indices are below count <= MAX_ROAD_VERTICES (2²⁴) and columns at most MAX_COLUMNS, so they fit u32; f64 → f32 rounds the texture v, and an overflow to ±inf is refused below"
    )]
    fn assemble(
        &self,
        terrain: &impl Terrain,
        sections: &[Section],
        columns: u32,
    ) -> Result<RoadMesh, RoadError> {
        let per_row = columns as usize + 1;
        let count = sections.len() * per_row;
        if count > MAX_ROAD_VERTICES {
            return Err(RoadError::TooLarge);
        }
        let mut mesh = RoadMesh {
            positions: Vec::with_capacity(count),
            normals: Vec::with_capacity(count),
            uvs: Vec::with_capacity(count),
            alphas: Vec::with_capacity(count),
            distances: Vec::with_capacity(count),
            offsets: Vec::with_capacity(count),
            indices: Vec::with_capacity(sections.len().saturating_sub(1) * columns as usize * 6),
            columns,
        };
        let scale = self.style.texture_scale;
        let mut travelled = 0.0f64;
        // The arc length and height of the section before: v grows by the
        // 3D length of the centreline between the two, the arc length's
        // step and the climb. (The chord between the two centres falls
        // short in a bend by about θ²/24 of the step, half a percent where
        // a tight bend's sections are 20° apart.)
        let mut last: Option<(f64, f64)> = None;
        for (r, sec) in sections.iter().enumerate() {
            let row = &sec.row;
            let (s, y) = (f64::from(row.s), f64::from(sec.centre_y));
            if let Some((ls, ly)) = last {
                travelled += (s - ls).hypot(y - ly);
            }
            last = Some((s, y));
            let v = (travelled / f64::from(scale)) as f32;
            if !v.is_finite() {
                return Err(RoadError::TooLarge);
            }
            let level_normal = self.level_normal(row);
            let falloff = self.edge_falloff(row.half);
            for (k, &p) in sec.positions.iter().enumerate() {
                let nominal = Self::nominal(row, k as u32, columns);
                mesh.positions.push(p);
                mesh.normals.push(match self.style.banking {
                    Banking::FollowTerrain => terrain.normal(p.x, p.z),
                    Banking::Level => level_normal,
                });
                mesh.uvs.push(Vec2::new(k as f32 / columns as f32, v));
                mesh.alphas
                    .push(edge_alpha(nominal.abs() - row.half, falloff));
                mesh.distances.push(row.s);
                mesh.offsets.push(Self::effective(row, nominal));
            }
            if r > 0 {
                let a0 = ((r - 1) * per_row) as u32;
                let b0 = (r * per_row) as u32;
                for k in 0..columns {
                    let (p00, p01, p10, p11) = (a0 + k, a0 + k + 1, b0 + k, b0 + k + 1);
                    for t in [[p00, p10, p01], [p01, p10, p11]] {
                        // Only at a cusp that f32 arc lengths cannot resolve
                        // (see `Road::mesh`) is a triangle left out.
                        let [a, b, c] = t.map(|i| mesh.positions[i as usize]);
                        if faces_up(a, b, c) {
                            mesh.indices.extend_from_slice(&t);
                        }
                    }
                }
            }
        }
        Ok(mesh)
    }

    /// The normal of the level cross-section at `row`: across is horizontal,
    /// along follows the profile's slope.
    fn level_normal(&self, row: &Row) -> Vec3 {
        let h = 0.05;
        let slope = (self.height_at(row.s + h) - self.height_at(row.s - h)) / (2.0 * h);
        let t = self.centreline.tangent_at_distance(row.s);
        let along = Vec3::new(t.x, slope, t.y);
        let across = Vec3::new(row.normal.x, 0.0, row.normal.y);
        across.cross(along).normalize_or(Vec3::Y)
    }
}

/// Largest turn of the section's normal (radians) between two fan sections
/// at a cusp.
const FAN_STEP: f32 = 0.05;

/// The section a fraction `f` of the way from `a` to `b` at a cusp: centre,
/// distance and width interpolated, the normal turned by `f` of the angle,
/// each side as narrow as the narrower end.
fn fan_row(a: &Row, b: &Row, f: f32) -> Row {
    let angle = a.normal.angle_to(b.normal) * f;
    let (sin, cos) = angle.sin_cos();
    let n = a.normal;
    Row {
        s: a.s + (b.s - a.s) * f,
        centre: a.centre.lerp(b.centre, f),
        normal: Vec2::new(n.x * cos - n.y * sin, n.x * sin + n.y * cos).normalize_or(n),
        half: a.half + (b.half - a.half) * f,
        scale_pos: a.scale_pos.min(b.scale_pos),
        scale_neg: a.scale_neg.min(b.scale_neg),
    }
}

/// The largest ground-plane distance a vertex moves from section `a` to `b`.
fn widest_step(a: &Section, b: &Section) -> f32 {
    a.positions
        .iter()
        .zip(&b.positions)
        .map(|(p, q)| Vec2::new(q.x - p.x, q.z - p.z).length())
        .fold(0.0, f32::max)
}

/// Why a strip failed, in order of precedence.
enum StripCheck {
    Ok,
    Orientation,
    Height,
}

/// Whether triangle `a, b, c` is counter-clockwise seen from above (its face
/// normal points up) and not degenerate there: the sine of its angle at `a`,
/// seen from above, exceeds 1e-6. (Heights play no part: a cliff's
/// triangle is as good as a flat one.)
fn faces_up(a: Vec3, b: Vec3, c: Vec3) -> bool {
    let e1 = Vec2::new(b.x - a.x, b.z - a.z);
    let e2 = Vec2::new(c.x - a.x, c.z - a.z);
    // (b − a) × (c − a) has y = e1.z·e2.x − e1.x·e2.z, i.e. −perp_dot.
    -e1.perp_dot(e2) > 1e-6 * e1.length() * e2.length()
}

/// Barycentric weights (of the 2nd and 3rd vertex) of the interior points
/// where conformity is checked: the centroid, edge midpoints and the points
/// a third of the way from each vertex to the centroid.
const LATTICE: [(f32, f32); 7] = [
    (1.0 / 3.0, 1.0 / 3.0),
    (0.5, 0.0),
    (0.0, 0.5),
    (0.5, 0.5),
    (2.0 / 9.0, 2.0 / 9.0),
    (5.0 / 9.0, 2.0 / 9.0),
    (2.0 / 9.0, 5.0 / 9.0),
];
