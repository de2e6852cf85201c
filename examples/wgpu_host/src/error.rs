//! Errors of the GPU host.

use std::fmt;

/// Why the GPU host could not do what was asked.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum HostError {
    /// No Vulkan adapter is available (e.g. no driver installed).
    NoAdapter(String),
    /// The adapter refused to create a device.
    Device(String),
    /// The canvas buffer's length is not `width * height * 4`.
    CanvasSize {
        /// Bytes expected.
        expected: usize,
        /// Bytes given.
        actual: usize,
    },
    /// A size is zero or beyond the device's texture limit.
    BadSize {
        /// Requested width in texels / pixels.
        width: u32,
        /// Requested height.
        height: u32,
    },
    /// wgpu reported a validation or device error.
    Gpu(String),
}

impl fmt::Display for HostError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NoAdapter(e) => write!(f, "no Vulkan adapter: {e}"),
            Self::Device(e) => write!(f, "could not create a device: {e}"),
            Self::CanvasSize { expected, actual } => {
                write!(f, "canvas holds {actual} bytes, expected {expected}")
            }
            Self::BadSize { width, height } => {
                write!(f, "unsupported size {width}x{height}")
            }
            Self::Gpu(e) => write!(f, "GPU error: {e}"),
        }
    }
}

impl std::error::Error for HostError {}
