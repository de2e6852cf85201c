//! Rays, surfaces and the mapping from 3D hits to texture coordinates.
//!
//! The host engine hands a world-space [`Ray`] to a [`SurfaceRaycaster`]
//! (a [`MeshSurface`] for any UV-mapped triangle mesh, or one of the analytic
//! [`QuadSurface`], [`CylinderSurface`], [`SphereCapSurface`]). The resulting
//! [`SurfaceHit`] carries the UV coordinate of the hit, which a
//! [`CanvasMapping`] turns into a texel position on the UI canvas. The inverse
//! direction, UV → 3D, is [`SurfaceRaycaster::locate`].
//!
//! Units: positions and distances are in world units (whatever the host uses);
//! UVs are in UV space (`(0,0)` top-left by default); texels are canvas pixels
//! (origin top-left, y down).

// `!(x >= 0.0)` is used on purpose throughout: unlike `x < 0.0` it also
// rejects NaN, which is exactly what bad-input handling needs.
#![allow(
    clippy::neg_cmp_op_on_partial_ord,
    reason = "a negated comparison also rejects NaN"
)]

pub(crate) mod closest_point;
mod cylinder;
mod error;
mod faces;
pub(crate) mod frame;
mod hit;
mod mapping;
mod mesh;
pub(crate) mod placement;
mod quad;
mod ray;
mod raycaster;
mod shape;
mod sphere_cap;
mod tessellation;
mod triangle_hit;

pub use cylinder::{CylinderFacing, CylinderSurface};
pub use error::{MeshData, MeshError, ShapeError};
pub use faces::HitFaces;
pub use hit::{SurfaceHit, SurfacePoint};
pub use mapping::{CanvasMapping, UvOrigin};
pub use mesh::{MeshSurface, UvIndex, UvLocation};
pub use quad::QuadSurface;
pub use ray::Ray;
pub use raycaster::SurfaceRaycaster;
pub use sphere_cap::SphereCapSurface;
pub use tessellation::TriangleMesh;
pub use triangle_hit::{triangle_barycentric, triangle_hit, triangle_point};
