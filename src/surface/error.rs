//! Typed errors for bad surface input.

use std::fmt;

/// Which buffer of a mesh a [`MeshError::NonFinite`] refers to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeshData {
    /// The vertex positions.
    Positions,
    /// The vertex UVs.
    Uvs,
    /// The per-vertex normals.
    Normals,
}

impl fmt::Display for MeshData {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Positions => "position",
            Self::Uvs => "uv",
            Self::Normals => "normal",
        })
    }
}

/// Why a [`MeshSurface`](crate::MeshSurface) could not be built or configured.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum MeshError {
    /// The UV buffer does not hold exactly one UV per position.
    UvCountMismatch {
        /// Number of positions.
        positions: usize,
        /// Number of UVs.
        uvs: usize,
    },
    /// The normal buffer does not hold exactly one normal per position.
    NormalCountMismatch {
        /// Number of positions.
        positions: usize,
        /// Number of normals.
        normals: usize,
    },
    /// The index buffer length is not a multiple of 3.
    IndexCountNotMultipleOf3 {
        /// Length of the index buffer.
        count: usize,
    },
    /// An index refers past the end of the vertex buffers.
    IndexOutOfRange {
        /// Position of the bad entry in the index buffer.
        at: usize,
        /// The bad index.
        index: u32,
        /// Number of vertices.
        vertex_count: usize,
    },
    /// A vertex attribute holds NaN or an infinity.
    NonFinite {
        /// Which buffer.
        data: MeshData,
        /// The vertex index.
        vertex: usize,
    },
    /// More triangles than `u32::MAX`: triangles are numbered with `u32`
    /// (as in [`SurfaceHit::triangle`](crate::SurfaceHit::triangle)).
    TooManyTriangles {
        /// Number of triangles in the index buffer.
        count: usize,
    },
    /// The model transform is not finite or not invertible.
    InvalidTransform,
    /// The maximum distance is NaN or negative.
    InvalidMaxDistance,
}

impl fmt::Display for MeshError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::UvCountMismatch { positions, uvs } => write!(
                f,
                "mesh has {positions} positions but {uvs} uvs (need one uv per position)"
            ),
            Self::NormalCountMismatch { positions, normals } => write!(
                f,
                "mesh has {positions} positions but {normals} normals (need one normal per position)"
            ),
            Self::IndexCountNotMultipleOf3 { count } => {
                write!(f, "index count {count} is not a multiple of 3")
            }
            Self::IndexOutOfRange {
                at,
                index,
                vertex_count,
            } => write!(
                f,
                "index {index} at position {at} is out of range for {vertex_count} vertices"
            ),
            Self::NonFinite { data, vertex } => {
                write!(f, "{data} of vertex {vertex} is not finite")
            }
            Self::TooManyTriangles { count } => write!(
                f,
                "mesh has {count} triangles, more than the {} a u32 numbers",
                u32::MAX
            ),
            Self::InvalidTransform => {
                f.write_str("model transform is not finite or not invertible")
            }
            Self::InvalidMaxDistance => f.write_str("max distance is NaN or negative"),
        }
    }
}

impl std::error::Error for MeshError {}

/// Why an analytic surface (quad, cylinder, sphere cap) could not be built.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum ShapeError {
    /// A parameter is NaN or infinite.
    NonFinite,
    /// A size (width, height, radius) is zero or negative, or the quad's edge
    /// vectors are parallel.
    Degenerate,
    /// The cylinder's arc angle is outside `(0, 2π]`.
    ArcOutOfRange,
    /// The sphere radius is smaller than half the cap's diagonal, so the
    /// rectangular patch does not fit on the sphere.
    RadiusTooSmall,
    /// The placement transform is not finite or not invertible (also
    /// returned by [`Panel::set_transform`](crate::panel::Panel::set_transform)).
    InvalidTransform,
}

impl fmt::Display for ShapeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::NonFinite => "surface parameter is not finite",
            Self::Degenerate => "surface has zero or negative size",
            Self::ArcOutOfRange => "cylinder arc angle must be in (0, 2π]",
            Self::RadiusTooSmall => "sphere radius is smaller than half the cap diagonal",
            Self::InvalidTransform => "placement transform is not finite or not invertible",
        })
    }
}

impl std::error::Error for ShapeError {}
