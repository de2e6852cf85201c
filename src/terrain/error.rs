//! Why a height field or a road could not be built.

use std::fmt;

/// Why a [`HeightField`](super::HeightField) could not be built.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum TerrainError {
    /// Fewer than 2 samples along x (`columns`) or z (`rows`): such a field
    /// has no cell, so no surface. Zero-sized fields land here too.
    TooSmall {
        /// Samples along world x.
        columns: u32,
        /// Samples along world z.
        rows: u32,
    },
    /// The height slice does not hold `columns × rows` values.
    LengthMismatch {
        /// Values expected (`columns × rows`, saturating).
        expected: usize,
        /// Values given.
        actual: usize,
    },
    /// More than [`HeightField::MAX_SAMPLES`](super::HeightField::MAX_SAMPLES)
    /// samples: refused before any allocation.
    TooLarge {
        /// Samples along world x.
        columns: u32,
        /// Samples along world z.
        rows: u32,
    },
    /// A height is NaN or infinite (index into the row-major slice).
    NonFiniteHeight {
        /// Row-major index of the first bad sample.
        index: usize,
    },
    /// The sample spacing is not finite and positive, or the origin is not
    /// finite, or the field's extent overflows f32.
    BadGeometry,
    /// The PNG could not be decoded, or is not grayscale.
    Png(String),
}

impl fmt::Display for TerrainError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::TooSmall { columns, rows } => write!(
                f,
                "height field of {columns}x{rows} samples: at least 2x2 are needed"
            ),
            Self::LengthMismatch { expected, actual } => {
                write!(f, "{actual} heights given, {expected} expected")
            }
            Self::TooLarge { columns, rows } => write!(
                f,
                "height field of {columns}x{rows} samples: at most {} are allowed",
                super::HeightField::MAX_SAMPLES
            ),
            Self::NonFiniteHeight { index } => {
                write!(f, "height {index} is NaN or infinite")
            }
            Self::BadGeometry => write!(
                f,
                "spacing must be finite and positive, origin and extent finite"
            ),
            Self::Png(e) => write!(f, "height map png: {e}"),
        }
    }
}

impl std::error::Error for TerrainError {}
