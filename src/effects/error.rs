//! Errors of the effect's CPU path.

use std::fmt;

/// Why a CPU render was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum CrtError {
    /// The canvas has zero width or height.
    EmptyCanvas,
    /// A pixel buffer's length is not `width * height * 4` bytes.
    BufferSize {
        /// Bytes expected.
        expected: usize,
        /// Bytes given.
        actual: usize,
    },
    /// The frame was resolved for a canvas of another size (texels).
    CanvasMismatch {
        /// Canvas size the frame was resolved for.
        frame: (u32, u32),
        /// Size of the canvas passed in.
        canvas: (u32, u32),
    },
}

impl fmt::Display for CrtError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::EmptyCanvas => write!(f, "the canvas has zero width or height"),
            Self::BufferSize { expected, actual } => {
                write!(f, "pixel buffer holds {actual} bytes, expected {expected}")
            }
            Self::CanvasMismatch { frame, canvas } => write!(
                f,
                "frame resolved for a {}x{} canvas, got {}x{}",
                frame.0, frame.1, canvas.0, canvas.1
            ),
        }
    }
}

impl std::error::Error for CrtError {}
