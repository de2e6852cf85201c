//! [`HeightField`]: a regular grid of heights, sampled bilinearly.

use glam::{Vec2, Vec3};

use super::{Terrain, TerrainError};

/// A regular grid of heights over the world's ground plane (x, z), y up.
///
/// Sample `(i, j)` (column `i` along +x, row `j` along +z) sits at world
/// position `(origin.x + i·spacing, heights[j·columns + i], origin.y + j·spacing)`.
/// Heights are world units (absolute y); `spacing` is world units between
/// neighbouring samples; `origin` is the world (x, z) of sample `(0, 0)`.
///
/// **The surface** is the bilinear patch over each cell:
/// [`height`](Terrain::height) samples it, [`cast`](crate::SurfaceRaycaster::cast)
/// intersects exactly it, and roads are conformed against it. Outside the
/// field's extent [`height`](Terrain::height) continues the border samples
/// (clamped coordinates), but ray casts only hit the field itself.
#[derive(Clone, Debug, PartialEq)]
pub struct HeightField {
    columns: u32,
    rows: u32,
    spacing: f32,
    origin: Vec2,
    heights: Vec<f32>,
    min: f32,
    max: f32,
}

impl HeightField {
    /// The most samples a field may have (8192², 256 MiB of heights): larger
    /// sizes are [`TerrainError::TooLarge`], checked before allocating.
    pub const MAX_SAMPLES: u64 = 8192 * 8192;

    /// A field of `columns × rows` samples (x-major rows: `heights[j·columns + i]`),
    /// `spacing` world units apart, sample `(0, 0)` at world `(origin.x, origin.y)`
    /// in (x, z).
    ///
    /// Errors: [`TerrainError::TooSmall`] below 2×2 samples (this includes
    /// zero-sized fields), [`TerrainError::TooLarge`] above
    /// [`HeightField::MAX_SAMPLES`], [`TerrainError::LengthMismatch`],
    /// [`TerrainError::NonFiniteHeight`], [`TerrainError::BadGeometry`] for a
    /// non-finite or non-positive spacing, a non-finite origin, or an extent
    /// that overflows f32.
    pub fn new(
        columns: u32,
        rows: u32,
        spacing: f32,
        origin: Vec2,
        heights: &[f32],
    ) -> Result<Self, TerrainError> {
        if columns < 2 || rows < 2 {
            return Err(TerrainError::TooSmall { columns, rows });
        }
        let expected = (columns as usize).saturating_mul(rows as usize);
        if heights.len() != expected {
            return Err(TerrainError::LengthMismatch {
                expected,
                actual: heights.len(),
            });
        }
        check_geometry(columns, rows, spacing, origin)?;
        if let Some(index) = heights.iter().position(|h| !h.is_finite()) {
            return Err(TerrainError::NonFiniteHeight { index });
        }
        Ok(Self::from_vec_unchecked(
            columns,
            rows,
            spacing,
            origin,
            heights.to_vec(),
        ))
    }

    /// A field whose sample at world `(x, z)` is `f(x, z)`; same errors as
    /// [`HeightField::new`] (a non-finite `f` value is
    /// [`TerrainError::NonFiniteHeight`]).
    pub fn from_fn(
        columns: u32,
        rows: u32,
        spacing: f32,
        origin: Vec2,
        mut f: impl FnMut(f32, f32) -> f32,
    ) -> Result<Self, TerrainError> {
        if columns < 2 || rows < 2 {
            return Err(TerrainError::TooSmall { columns, rows });
        }
        check_geometry(columns, rows, spacing, origin)?;
        let mut heights = Vec::with_capacity(columns as usize * rows as usize);
        for j in 0..rows {
            for i in 0..columns {
                heights.push(f(
                    origin.x + i as f32 * spacing,
                    origin.y + j as f32 * spacing,
                ));
            }
        }
        Self::new(columns, rows, spacing, origin, &heights)
    }

    /// Builds from already validated parts (finite heights, sizes checked).
    pub(crate) fn from_vec_unchecked(
        columns: u32,
        rows: u32,
        spacing: f32,
        origin: Vec2,
        heights: Vec<f32>,
    ) -> Self {
        let (min, max) = heights
            .iter()
            .fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), &h| {
                (lo.min(h), hi.max(h))
            });
        Self {
            columns,
            rows,
            spacing,
            origin,
            heights,
            min,
            max,
        }
    }

    /// Samples along world x.
    pub fn columns(&self) -> u32 {
        self.columns
    }

    /// Samples along world z.
    pub fn rows(&self) -> u32 {
        self.rows
    }

    /// World units between neighbouring samples.
    pub fn spacing(&self) -> f32 {
        self.spacing
    }

    /// World (x, z) of sample `(0, 0)`.
    pub fn origin(&self) -> Vec2 {
        self.origin
    }

    /// World size of the field in (x, z): `(columns − 1, rows − 1) · spacing`.
    pub fn extent(&self) -> Vec2 {
        Vec2::new(
            (self.columns - 1) as f32 * self.spacing,
            (self.rows - 1) as f32 * self.spacing,
        )
    }

    /// The heights, row-major (`heights()[j·columns + i]`), world units.
    pub fn heights(&self) -> &[f32] {
        &self.heights
    }

    /// Lowest and highest sample, world units.
    pub fn height_range(&self) -> (f32, f32) {
        (self.min, self.max)
    }

    /// Sample `(i, j)`'s height, `None` out of range.
    pub fn sample(&self, i: u32, j: u32) -> Option<f32> {
        if i >= self.columns || j >= self.rows {
            return None;
        }
        self.heights
            .get(j as usize * self.columns as usize + i as usize)
            .copied()
    }

    /// World position of sample `(i, j)` (indices clamped into the field).
    pub fn sample_position(&self, i: u32, j: u32) -> Vec3 {
        let (i, j) = (i.min(self.columns - 1), j.min(self.rows - 1));
        Vec3::new(
            self.origin.x + i as f32 * self.spacing,
            self.h(i, j),
            self.origin.y + j as f32 * self.spacing,
        )
    }

    /// True when world `(x, z)` lies inside the field's extent (borders included).
    pub fn contains(&self, x: f32, z: f32) -> bool {
        let e = self.extent();
        let (gx, gz) = (x - self.origin.x, z - self.origin.y);
        (0.0..=e.x).contains(&gx) && (0.0..=e.y).contains(&gz)
    }

    /// Height of an in-range sample (callers clamp).
    pub(crate) fn h(&self, i: u32, j: u32) -> f32 {
        self.heights
            .get(j as usize * self.columns as usize + i as usize)
            .copied()
            .unwrap_or(0.0)
    }

    /// The cell containing world `(x, z)` (clamped to the field) and the
    /// position inside it, each in `[0, 1]`.
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "clamped into the field first; float → u32 saturates (NaN → 0) and is capped at the last cell"
    )]
    pub(crate) fn cell_at(&self, x: f32, z: f32) -> (u32, u32, f32, f32) {
        let gx = ((x - self.origin.x) / self.spacing).clamp(0.0, (self.columns - 1) as f32);
        let gz = ((z - self.origin.y) / self.spacing).clamp(0.0, (self.rows - 1) as f32);
        let i = (gx.floor() as u32).min(self.columns - 2);
        let j = (gz.floor() as u32).min(self.rows - 2);
        (i, j, gx - i as f32, gz - j as f32)
    }

    /// The four corner heights of cell `(i, j)`: `[h00, h10, h01, h11]`.
    pub(crate) fn corners(&self, i: u32, j: u32) -> [f32; 4] {
        [
            self.h(i, j),
            self.h(i + 1, j),
            self.h(i, j + 1),
            self.h(i + 1, j + 1),
        ]
    }

    /// The exact slope of the bilinear surface, `(∂h/∂x, ∂h/∂z)` (world units
    /// per world unit), at world `(x, z)` (clamped into the field).
    pub fn gradient(&self, x: f32, z: f32) -> Vec2 {
        let (i, j, fx, fz) = self.cell_at(x, z);
        let [h00, h10, h01, h11] = self.corners(i, j);
        let c = h00 - h10 - h01 + h11;
        Vec2::new((h10 - h00) + c * fz, (h01 - h00) + c * fx) / self.spacing
    }
}

fn check_geometry(columns: u32, rows: u32, spacing: f32, origin: Vec2) -> Result<(), TerrainError> {
    if u64::from(columns) * u64::from(rows) > HeightField::MAX_SAMPLES {
        return Err(TerrainError::TooLarge { columns, rows });
    }
    let far = origin + Vec2::new(columns as f32, rows as f32) * spacing;
    if !(spacing > 0.0) || !spacing.is_finite() || !origin.is_finite() || !far.is_finite() {
        return Err(TerrainError::BadGeometry);
    }
    Ok(())
}

impl Terrain for HeightField {
    /// Bilinear interpolation of the four samples around `(x, z)`; outside
    /// the field the border continues. NaN coordinates give NaN.
    #[expect(
        clippy::cast_possible_truncation,
        reason = "a bilinear blend of f32 samples lies between them, so f64 → f32 only rounds"
    )]
    fn height(&self, x: f32, z: f32) -> f32 {
        if x.is_nan() || z.is_nan() {
            return f32::NAN;
        }
        let (i, j, fx, fz) = self.cell_at(x, z);
        // In f64: differences of heights near the f32 limit would overflow.
        let [h00, h10, h01, h11] = self.corners(i, j).map(f64::from);
        let (fx, fz) = (f64::from(fx), f64::from(fz));
        let top = h00 + (h10 - h00) * fx;
        let bottom = h01 + (h11 - h01) * fx;
        (top + (bottom - top) * fz) as f32
    }

    /// Central differences of [`height`](Terrain::height) one `spacing` to
    /// either side (one-sided at the border, where the neighbours are clamped
    /// into the field): at sample points this is the classic grid normal, in
    /// between it varies smoothly. Unit length, y > 0; `Vec3::Y` where the
    /// slopes overflow.
    fn normal(&self, x: f32, z: f32) -> Vec3 {
        let s = self.spacing;
        let (lo, hi) = (self.origin, self.origin + self.extent());
        let slope =
            |a: f32, b: f32, ha: f32, hb: f32| if b > a { (hb - ha) / (b - a) } else { 0.0 };
        let (x0, x1) = ((x - s).clamp(lo.x, hi.x), (x + s).clamp(lo.x, hi.x));
        let (z0, z1) = ((z - s).clamp(lo.y, hi.y), (z + s).clamp(lo.y, hi.y));
        let dx = slope(x0, x1, self.height(x0, z), self.height(x1, z));
        let dz = slope(z0, z1, self.height(x, z0), self.height(x, z1));
        Vec3::new(-dx, 1.0, -dz).normalize_or(Vec3::Y)
    }

    fn detail_spacing(&self) -> Option<f32> {
        Some(self.spacing)
    }

    /// Inside the field's extent (see [`HeightField::contains`]).
    fn contains(&self, x: f32, z: f32) -> bool {
        Self::contains(self, x, z)
    }
}
