//! Hit testing on a road: where along it and how far across a ray lands.

use glam::Vec2;

use super::{RoadError, RoadMesh};
use crate::surface::{MeshSurface, Ray, SurfaceHit, SurfacePoint, SurfaceRaycaster};

/// Where a ray hit a road.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoadHit {
    /// The surface hit (world space; `uv` is the road's u across, v along).
    pub hit: SurfaceHit,
    /// Arc length along the centreline at the hit, world units.
    pub along: f32,
    /// Signed offset from the centreline in the ground plane, world units:
    /// positive to the right facing along the road (the spline normal's
    /// side). Which lane: its sign; how far out: its size.
    pub across: f32,
}

/// A road mesh as a ray-castable surface: a [`MeshSurface`] (with the road's
/// vertex normals) that also reports [`RoadHit`]s.
pub struct RoadSurface {
    mesh: MeshSurface,
    indices: Vec<u32>,
    distances: Vec<f32>,
    offsets: Vec<f32>,
}

impl RoadSurface {
    /// Builds the BVH over `mesh`. Errors: [`RoadError::Mesh`].
    pub fn new(mesh: &RoadMesh) -> Result<Self, RoadError> {
        let surface = MeshSurface::new(&mesh.positions, &mesh.uvs, &mesh.indices)
            .and_then(|m| m.with_normals(&mesh.normals))
            .map_err(RoadError::Mesh)?;
        Ok(Self {
            mesh: surface,
            indices: mesh.indices.clone(),
            distances: mesh.distances.clone(),
            offsets: mesh.offsets.clone(),
        })
    }

    /// The underlying mesh surface.
    pub fn mesh(&self) -> &MeshSurface {
        &self.mesh
    }

    /// The closest hit of `ray` on the road with its position along and
    /// across, interpolated from the hit triangle's vertices; `None` on a
    /// miss or an invalid ray. The road is two-sided: a ray from below hits
    /// it too, with `front_face == false` (test it to ignore such hits).
    pub fn cast_road(&self, ray: &Ray) -> Option<RoadHit> {
        let hit = self.mesh.cast(ray)?;
        let t = hit.triangle? as usize;
        let corner = |k: usize| self.indices.get(t * 3 + k).map(|&i| i as usize);
        let (a, b, c) = (corner(0)?, corner(1)?, corner(2)?);
        let w = hit.barycentric;
        let lerp = |v: &[f32]| -> Option<f32> {
            Some(v.get(a)? * w.x + v.get(b)? * w.y + v.get(c)? * w.z)
        };
        Some(RoadHit {
            hit,
            along: lerp(&self.distances)?,
            across: lerp(&self.offsets)?,
        })
    }
}

impl SurfaceRaycaster for RoadSurface {
    /// Two-sided, like [`RoadSurface::cast_road`]: a hit from below has
    /// `front_face == false`.
    fn cast(&self, ray: &Ray) -> Option<SurfaceHit> {
        self.mesh.cast(ray)
    }

    /// As [`MeshSurface::locate`]: v repeats only on closed roads' seams, so
    /// the lowest-index triangle wins there.
    fn locate(&self, uv: Vec2) -> Option<SurfacePoint> {
        self.mesh.locate(uv)
    }

    /// As [`MeshSurface::project`](crate::SurfaceRaycaster::project): exact.
    fn project(&self, point: glam::Vec3, max_distance: f32) -> Option<SurfaceHit> {
        self.mesh.project(point, max_distance)
    }
}

impl std::fmt::Debug for RoadSurface {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RoadSurface")
            .field("triangles", &self.mesh.triangle_count())
            .finish()
    }
}
