//! The panel's surface built from a Bevy [`Mesh`]: the mesh's own triangles
//! and UVs, with no BVH. Rays are cast by Bevy's mesh picking
//! ([`MeshRayCast`](bevy::picking::mesh_picking::ray_cast::MeshRayCast)); its
//! triangle index and barycentrics become a full [`SurfaceHit`] through
//! [`BevyMeshSurface::hit_from_triangle`], and a [`UvIndex`] answers `locate`
//! (anchors, accessibility bounds, the tangent frame of a drag past the edge).

use bevy::mesh::{Indices, Mesh, PrimitiveTopology, VertexAttributeValues};
use diegetic::glam::{Mat4, Vec2, Vec3};
use diegetic::surface::{UvIndex, triangle_hit};
use diegetic::{MeshError, Ray, SurfaceHit, SurfacePoint, SurfaceRaycaster};

use crate::convert;

/// Why a Bevy mesh cannot carry a panel.
#[derive(Debug, Clone, PartialEq)]
pub enum MeshConversionError {
    /// The mesh is not a triangle list (strips, lines and points carry no
    /// triangles a ray can hit the way Bevy's ray cast reports them).
    NotTriangleList,
    /// The mesh has no `Float32x3` position attribute.
    NoPositions,
    /// The mesh has no `Float32x2` `ATTRIBUTE_UV_0`: without UVs nothing maps
    /// a hit to the canvas.
    NoUvs,
    /// The buffers are inconsistent (counts, indices out of range, NaN).
    Mesh(MeshError),
}

impl std::fmt::Display for MeshConversionError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NotTriangleList => f.write_str("the mesh is not a triangle list"),
            Self::NoPositions => f.write_str("the mesh has no Float32x3 positions"),
            Self::NoUvs => f.write_str("the mesh has no Float32x2 ATTRIBUTE_UV_0"),
            Self::Mesh(e) => write!(f, "invalid mesh buffers: {e}"),
        }
    }
}

impl std::error::Error for MeshConversionError {}

/// A [`SurfaceRaycaster`] over a Bevy mesh's buffers, in **mesh space**
/// (the panel's [`set_transform`](diegetic::Panel::set_transform) places it
/// in the world).
///
/// `cast` tests every triangle (no acceleration structure): the plugin feeds
/// hits from Bevy's own ray cast and calls `cast` only for a captured
/// pointer whose ray left the mesh, so it runs rarely and on one mesh.
/// `locate` answers from a [`UvIndex`] (lowest-index triangle where UVs
/// overlap). `project` is not provided: fingertip (poke) input needs a
/// nearest-point query; use an analytic surface or a
/// [`MeshSurface`](diegetic::MeshSurface) for it
/// ([`PanelSurface::Own`](crate::PanelSurface::Own)).
#[derive(Debug, Clone)]
pub struct BevyMeshSurface {
    positions: Vec<Vec3>,
    uvs: Vec<Vec2>,
    triangles: Vec<[u32; 3]>,
    uv_index: UvIndex,
}

impl BevyMeshSurface {
    /// Copies positions, `ATTRIBUTE_UV_0` and indices (or the implicit
    /// triangle list of an unindexed mesh) out of `mesh`. UVs follow Bevy's
    /// convention, `(0, 0)` at the texture's top-left
    /// ([`UvOrigin::TopLeft`](diegetic::UvOrigin::TopLeft), the panel's default).
    ///
    /// Errors: see [`MeshConversionError`].
    pub fn from_mesh(mesh: &Mesh) -> Result<Self, MeshConversionError> {
        if mesh.primitive_topology() != PrimitiveTopology::TriangleList {
            return Err(MeshConversionError::NotTriangleList);
        }
        let positions: Vec<Vec3> = mesh
            .attribute(Mesh::ATTRIBUTE_POSITION)
            .and_then(VertexAttributeValues::as_float3)
            .ok_or(MeshConversionError::NoPositions)?
            .iter()
            .map(|p| Vec3::from_array(*p))
            .collect();
        let uvs: Vec<Vec2> = match mesh.attribute(Mesh::ATTRIBUTE_UV_0) {
            Some(VertexAttributeValues::Float32x2(uvs)) => {
                uvs.iter().map(|t| Vec2::from_array(*t)).collect()
            }
            _ => return Err(MeshConversionError::NoUvs),
        };
        let indices: Vec<u32> = match mesh.indices() {
            Some(Indices::U16(i)) => i.iter().map(|&i| u32::from(i)).collect(),
            Some(Indices::U32(i)) => i.clone(),
            None => {
                let n = u32::try_from(positions.len() - positions.len() % 3).map_err(|_| {
                    MeshConversionError::Mesh(MeshError::TooManyTriangles {
                        count: positions.len() / 3,
                    })
                })?;
                (0..n).collect()
            }
        };
        Self::new(positions, uvs, &indices)
    }

    /// From mesh-space `positions`, one UV per position (UV space, `(0, 0)`
    /// top-left) and three `indices` per triangle.
    ///
    /// Errors: [`MeshConversionError::Mesh`] with the first problem
    /// ([`MeshError::UvCountMismatch`], index count or range, non-finite data).
    pub fn new(
        positions: Vec<Vec3>,
        uvs: Vec<Vec2>,
        indices: &[u32],
    ) -> Result<Self, MeshConversionError> {
        if uvs.len() != positions.len() {
            return Err(MeshConversionError::Mesh(MeshError::UvCountMismatch {
                positions: positions.len(),
                uvs: uvs.len(),
            }));
        }
        if let Some(vertex) = positions.iter().position(|p| !p.is_finite()) {
            return Err(MeshConversionError::Mesh(MeshError::NonFinite {
                data: diegetic::surface::MeshData::Positions,
                vertex,
            }));
        }
        // Checks the index count and range and the UVs.
        let uv_index = UvIndex::new(&uvs, indices).map_err(MeshConversionError::Mesh)?;
        let triangles = indices
            .chunks_exact(3)
            .map(|t| [t[0], t[1], t[2]])
            .collect();
        Ok(Self {
            positions,
            uvs,
            triangles,
            uv_index,
        })
    }

    /// Number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.triangles.len()
    }

    /// Corners (mesh space) and UVs of `triangle` (index into the index
    /// buffer / 3).
    fn corners(&self, triangle: usize) -> Option<([Vec3; 3], [Vec2; 3])> {
        let t = self.triangles.get(triangle)?;
        let p = |i: u32| self.positions.get(i as usize).copied();
        let uv = |i: u32| self.uvs.get(i as usize).copied();
        Some((
            [p(t[0])?, p(t[1])?, p(t[2])?],
            [uv(t[0])?, uv(t[1])?, uv(t[2])?],
        ))
    }

    /// The world-space hit of `ray` (world space) on `triangle` at
    /// `barycentric` weights of its vertices in index-buffer order (what
    /// Bevy's `RayMeshHit::barycentric_coords` holds), with the mesh placed
    /// by `model` (mesh space → world). Position, UV, normal and the exact
    /// `dpdu` / `dpdv` come from the triangle's world corners, so a drag
    /// past the edge extrapolates on the true tangent plane. `None` for an
    /// unknown or degenerate triangle, or a point behind the ray.
    pub fn hit_from_triangle(
        &self,
        triangle: usize,
        barycentric: Vec3,
        model: Mat4,
        ray: &Ray,
    ) -> Option<SurfaceHit> {
        let (corners, uvs) = self.corners(triangle)?;
        let world = corners.map(|c| model.transform_point3(c));
        let mut hit = triangle_hit(world, uvs, barycentric, ray)?;
        hit.triangle = u32::try_from(triangle).ok();
        Some(hit)
    }
}

/// Möller–Trumbore, both faces: `(distance, barycentric of a, b, c)`.
fn intersect(ray: &Ray, [a, b, c]: [Vec3; 3]) -> Option<(f32, Vec3)> {
    let (e1, e2) = (b - a, c - a);
    let p = ray.direction().cross(e2);
    let det = e1.dot(p);
    if det.abs() < f32::EPSILON * e1.length() * e2.length() {
        return None;
    }
    let inv = 1.0 / det;
    let s = ray.origin() - a;
    let u = s.dot(p) * inv;
    if !(0.0..=1.0).contains(&u) {
        return None;
    }
    let q = s.cross(e1);
    let v = ray.direction().dot(q) * inv;
    if v < 0.0 || u + v > 1.0 {
        return None;
    }
    let t = e2.dot(q) * inv;
    (t >= 0.0 && t.is_finite()).then(|| (t, Vec3::new(1.0 - u - v, u, v)))
}

impl SurfaceRaycaster for BevyMeshSurface {
    fn cast(&self, ray: &Ray) -> Option<SurfaceHit> {
        if !ray.is_valid() {
            return None;
        }
        let (mut best, mut best_t) = (None, f32::INFINITY);
        for i in 0..self.triangles.len() {
            let Some((corners, _)) = self.corners(i) else {
                continue;
            };
            if let Some((t, bary)) = intersect(ray, corners)
                && t < best_t
            {
                best_t = t;
                best = Some((i, bary));
            }
        }
        let (i, bary) = best?;
        self.hit_from_triangle(i, bary, Mat4::IDENTITY, ray)
    }

    fn locate(&self, uv: Vec2) -> Option<SurfacePoint> {
        self.uv_index.locate(uv, &self.positions)
    }
}

/// The Bevy transform as diegetic's model matrix (surface space → world).
pub(crate) fn model_of(transform: &bevy::transform::components::GlobalTransform) -> Mat4 {
    convert::mat4(transform.to_matrix())
}
