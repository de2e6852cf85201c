//! The error type of the render layer.

use std::fmt;

/// What can go wrong in the render layer. Painting itself never fails: bad
/// geometry (NaN, infinite, inverted) is a documented no-op.
#[derive(Debug)]
#[non_exhaustive]
pub enum RenderError {
    /// A canvas or image larger than [`crate::render::MAX_CANVAS_SIDE`] texels per side.
    TooLarge {
        /// Requested width, texels.
        width: u32,
        /// Requested height, texels.
        height: u32,
    },
    /// Pixel data whose length is not `width * height * 4`.
    BadPixelData {
        /// Expected length in bytes.
        expected: usize,
        /// Actual length in bytes.
        actual: usize,
    },
    /// PNG encoding or decoding failed.
    Png(String),
    /// Writing a file failed.
    Io(std::io::Error),
}

impl fmt::Display for RenderError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::TooLarge { width, height } => write!(
                f,
                "{width}x{height} texels exceeds the maximum of {} per side",
                super::MAX_CANVAS_SIDE
            ),
            Self::BadPixelData { expected, actual } => {
                write!(f, "pixel data has {actual} bytes, expected {expected}")
            }
            Self::Png(msg) => write!(f, "png: {msg}"),
            Self::Io(e) => write!(f, "io: {e}"),
        }
    }
}

impl std::error::Error for RenderError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Self::Io(e) => Some(e),
            _ => None,
        }
    }
}

impl From<std::io::Error> for RenderError {
    fn from(e: std::io::Error) -> Self {
        Self::Io(e)
    }
}
