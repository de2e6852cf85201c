//! [`MeshSurface`]: ray casting and UV lookup on any indexed triangle mesh.

mod bvh;
mod physics;
mod triangle;
mod uv_grid;
mod uv_index;
mod validate;

use glam::{Mat4, Vec2, Vec3};

use super::placement::{self, Placement};
use super::triangle_hit::is_degenerate;
use super::{HitFaces, MeshError, Ray, SurfaceHit, SurfacePoint, SurfaceRaycaster};
use crate::surface::triangle_hit::uv_frame;
use bvh::MeshBvh;
pub use uv_index::{UvIndex, UvLocation};

/// A UV-mapped triangle mesh that can be ray cast (through a 4-wide BVH built
/// from obvhs's PLOC tree) and
/// looked up by UV (through a [`UvIndex`], a uniform grid over UV space).
///
/// Vertex data is in *mesh space*; an optional model transform
/// ([`MeshSurface::with_transform`]) places it in world space. Rays, and
/// everything reported back (distance, position, normal, tangent frame), are
/// in world space; distances are world units even under non-uniform scale.
///
/// Triangles are counter-clockwise seen from the front. Degenerate triangles
/// (repeated or collinear vertices) are kept in the index numbering but never
/// hit and are never located. An empty mesh is valid and never hits. A hit
/// whose world distance or position overflows f32 (origins near `f32::MAX`)
/// is reported as a miss.
///
/// ```
/// use diegetic::glam::{Vec2, Vec3};
/// use diegetic::{MeshSurface, Ray, SurfaceRaycaster};
///
/// // A unit quad in the z = 0 plane, facing +z, UV (0,0) at the top-left.
/// let positions = [
///     Vec3::new(-1.0, 1.0, 0.0),
///     Vec3::new(1.0, 1.0, 0.0),
///     Vec3::new(-1.0, -1.0, 0.0),
///     Vec3::new(1.0, -1.0, 0.0),
/// ];
/// let uvs = [Vec2::new(0.0, 0.0), Vec2::new(1.0, 0.0), Vec2::new(0.0, 1.0), Vec2::new(1.0, 1.0)];
/// let mesh = MeshSurface::new(&positions, &uvs, &[0, 2, 1, 1, 2, 3])?;
/// let hit = mesh.cast(&Ray::new(Vec3::new(0.5, 0.5, 2.0), -Vec3::Z)).expect("hits");
/// assert!((hit.distance - 2.0).abs() < 1e-6);
/// assert!((hit.uv - Vec2::new(0.75, 0.25)).length() < 1e-6);
/// # Ok::<(), diegetic::MeshError>(())
/// ```
pub struct MeshSurface {
    positions: Vec<Vec3>,
    normals: Option<Vec<Vec3>>,
    bvh: MeshBvh,
    /// Owns the UVs and the triangles' vertex indices too.
    uv_index: UvIndex,
    placement: Option<Placement>,
    two_sided: bool,
    max_distance: f32,
}

/// A summary: the vertex and index data can be large.
impl std::fmt::Debug for MeshSurface {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("MeshSurface")
            .field("triangles", &self.triangle_count())
            .field("vertices", &self.vertex_count())
            .field("transform", &self.transform())
            .field("two_sided", &self.two_sided)
            .field("max_distance", &self.max_distance)
            .finish_non_exhaustive()
    }
}

impl MeshSurface {
    /// Builds the surface from mesh-space `positions`, one UV per position
    /// (UV space) and three `indices` per triangle. Builds the BVH and the UV
    /// index: about 30–40 ms per 100k triangles on one core, so build once
    /// and move it with [`MeshSurface::with_transform`] rather than per frame.
    ///
    /// Errors: [`MeshError::UvCountMismatch`],
    /// [`MeshError::IndexCountNotMultipleOf3`], [`MeshError::IndexOutOfRange`],
    /// [`MeshError::NonFinite`] (positions or UVs), [`MeshError::TooManyTriangles`].
    pub fn new(positions: &[Vec3], uvs: &[Vec2], indices: &[u32]) -> Result<Self, MeshError> {
        let triangles = validate::mesh(positions, uvs, indices)?;
        let bvh = MeshBvh::build(positions, uvs, &triangles);
        let degenerate: Vec<bool> = triangles
            .iter()
            .map(|t| {
                let p = t.map(|i| positions.get(i as usize).copied().unwrap_or(Vec3::ZERO));
                is_degenerate(p[0], p[1], p[2])
            })
            .collect();
        let uv_index = UvIndex::build(uvs.to_vec(), triangles, |i| {
            !degenerate.get(i).copied().unwrap_or(true)
        });
        Ok(Self {
            positions: positions.to_vec(),
            normals: None,
            bvh,
            uv_index,
            placement: None,
            two_sided: true,
            max_distance: f32::INFINITY,
        })
    }

    /// Uses per-vertex normals (mesh space, one per position; need not be unit
    /// length), interpolated with the barycentrics, instead of the geometric
    /// normal. Where they interpolate to zero the geometric normal is used.
    /// Facing (`front_face`, [`with_hit_faces`](Self::with_hit_faces)) always
    /// follows the winding.
    ///
    /// Errors: [`MeshError::NormalCountMismatch`], [`MeshError::NonFinite`].
    pub fn with_normals(mut self, normals: &[Vec3]) -> Result<Self, MeshError> {
        validate::normals(self.positions.len(), normals)?;
        self.normals = Some(normals.to_vec());
        Ok(self)
    }

    /// Places the mesh in the world with the model matrix `model` (mesh space →
    /// world space; any invertible affine matrix, including non-uniform scale
    /// and mirroring). No rebuild: rays are moved into mesh space instead.
    ///
    /// Errors: [`MeshError::InvalidTransform`] for non-finite or singular matrices.
    pub fn with_transform(mut self, model: Mat4) -> Result<Self, MeshError> {
        self.placement = if model == Mat4::IDENTITY {
            None
        } else {
            Some(Placement::new(model).ok_or(MeshError::InvalidTransform)?)
        };
        Ok(self)
    }

    /// Which sides of each triangle rays hit: [`HitFaces::Both`] (the
    /// default) or only the counter-clockwise (front) side.
    pub fn with_hit_faces(mut self, faces: HitFaces) -> Self {
        self.two_sided = faces.two_sided();
        self
    }

    /// Ignore hits farther than `max_distance` world units (default: infinity).
    ///
    /// Errors: [`MeshError::InvalidMaxDistance`] for NaN or negative values.
    pub fn with_max_distance(mut self, max_distance: f32) -> Result<Self, MeshError> {
        if !(max_distance >= 0.0) {
            return Err(MeshError::InvalidMaxDistance);
        }
        self.max_distance = max_distance;
        Ok(self)
    }

    /// The model matrix (mesh space → world space).
    pub fn transform(&self) -> Mat4 {
        self.placement.map_or(Mat4::IDENTITY, |p| p.model())
    }

    /// Number of triangles (including degenerate ones).
    pub fn triangle_count(&self) -> usize {
        self.uv_index.triangle_count()
    }

    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.positions.len()
    }

    /// Every point of the mesh carrying `uv` (one per triangle whose UV
    /// triangle contains it, with a 1e-6 barycentric slack on edges), in
    /// ascending triangle order. Useful where UVs overlap or are mirrored.
    pub fn locate_all(&self, uv: Vec2) -> impl Iterator<Item = SurfacePoint> + '_ {
        self.uv_index.find_all(uv).filter_map(move |loc| {
            let mut p = self.point_at(loc.triangle, loc.barycentric)?;
            // Report the UV that was asked for, not its re-interpolation.
            p.uv = uv;
            Some(p)
        })
    }

    /// The UV index [`locate`](SurfaceRaycaster::locate) uses.
    pub fn uv_index(&self) -> &UvIndex {
        &self.uv_index
    }

    /// The world-space surface point at `barycentric` weights of `triangle`;
    /// `None` for unknown or degenerate triangles.
    fn point_at(&self, triangle: u32, barycentric: Vec3) -> Option<SurfacePoint> {
        let tri = self.uv_index.triangles().get(triangle as usize)?;
        let [pa, pb, pc] = self.corners(triangle)?;
        if is_degenerate(pa, pb, pc) {
            return None;
        }
        let uvs = tri.map(|i| {
            self.uv_index
                .uvs()
                .get(i as usize)
                .copied()
                .unwrap_or(Vec2::ZERO)
        });
        Some(self.point_from(triangle, [pa, pb, pc], uvs, barycentric))
    }

    /// The world-space surface point at `barycentric` weights of `triangle`,
    /// whose mesh-space `corners` and `uvs` the caller already has.
    fn point_from(
        &self,
        triangle: u32,
        corners: [Vec3; 3],
        uvs: [Vec2; 3],
        barycentric: Vec3,
    ) -> SurfacePoint {
        let [pa, pb, pc] = corners;
        let [ta, tb, tc] = uvs;
        let [wa, wb, wc] = barycentric.to_array();
        let local = pa * wa + pb * wb + pc * wc;
        let uv = ta * wa + tb * wb + tc * wc;
        let e1 = pb - pa;
        let e2 = pc - pa;
        let geometric = e1.cross(e2);
        let normal = match (
            &self.normals,
            self.uv_index.triangles().get(triangle as usize),
        ) {
            (Some(n), Some(tri)) => {
                let [na, nb, nc] = tri.map(|i| n.get(i as usize).copied().unwrap_or(Vec3::ZERO));
                let s = na * wa + nb * wb + nc * wc;
                if s.length_squared() > 0.0 {
                    s
                } else {
                    geometric
                }
            }
            _ => geometric,
        };
        let (dpdu, dpdv) = uv_frame(e1, e2, tb - ta, tc - ta);
        let pl = self.placement.as_ref();
        SurfacePoint {
            position: placement::point_to_world(pl, local),
            normal: placement::normal_to_world(pl, normal),
            uv,
            dpdu: placement::vector_to_world(pl, dpdu),
            dpdv: placement::vector_to_world(pl, dpdv),
            triangle: Some(triangle),
            barycentric,
        }
    }

    /// The ray in mesh space with a unit direction, and the factor turning
    /// mesh-space ray parameters into world distances.
    fn local_ray(&self, ray: &Ray) -> Option<(Vec3, Vec3, f32)> {
        placement::unit_local_ray(self.placement.as_ref(), ray)
    }

    /// The mesh-space corner positions of `triangle`; `None` out of range.
    /// Indices were validated in [`MeshSurface::new`], so the fallback never
    /// applies.
    pub(crate) fn corners(&self, triangle: u32) -> Option<[Vec3; 3]> {
        let tri = self.uv_index.triangles().get(triangle as usize)?;
        Some(tri.map(|i| {
            self.positions
                .get(i as usize)
                .copied()
                .unwrap_or(Vec3::ZERO)
        }))
    }

    /// Whether a world-space ray direction meets `triangle`'s front (CCW) side.
    fn faces_front(&self, triangle: u32, world_dir: Vec3) -> Option<bool> {
        let [a, b, c] = self.corners(triangle)?;
        let d = match &self.placement {
            Some(p) => p.vector_to_local(world_dir),
            None => world_dir,
        };
        Some(d.dot((b - a).cross(c - a)) < 0.0)
    }
}

impl SurfaceRaycaster for MeshSurface {
    fn cast(&self, ray: &Ray) -> Option<SurfaceHit> {
        let (origin, dir, scale) = self.local_ray(ray)?;
        let t_max = self.max_distance * scale;
        let found = self.bvh.closest(origin, dir, t_max, self.two_sided)?;
        let h = found.hit;
        let bary = Vec3::new(1.0 - h.u - h.v, h.u, h.v);
        let point = self.point_from(found.triangle, found.corners, found.uvs, bary);
        placement::world_hit(point, ray, h.t / scale, h.front)
    }

    /// The point carrying `uv`. Where UVs overlap or mirror, the triangle with
    /// the **lowest index** wins; [`MeshSurface::locate_all`] returns all.
    fn locate(&self, uv: Vec2) -> Option<SurfacePoint> {
        self.locate_all(uv).next()
    }

    /// Exact for any placement (a best-first walk of the BVH by box
    /// distance, measuring every triangle it cannot rule out in world
    /// units). Degenerate triangles, which rays never hit, are not
    /// candidates either.
    fn project(&self, point: Vec3, max_distance: f32) -> Option<SurfaceHit> {
        if !point.is_finite() || !(max_distance >= 0.0) {
            return None;
        }
        let (q, sigma, linear) = match &self.placement {
            Some(p) => (p.point_to_local(point), p.min_stretch(), Some(p.linear())),
            None => (point, 1.0, None),
        };
        if !q.is_finite() || !(sigma > 0.0) {
            return None;
        }
        let linear = linear.map(|l| l.as_dmat3());
        let metric = |v: glam::DVec3| linear.map_or(v, |l| l * v);
        let found = self.bvh.nearest(q, max_distance, sigma, &metric)?;
        let surface_point =
            self.point_from(found.triangle, found.corners, found.uvs, found.barycentric);
        let hit = SurfaceHit::projected(surface_point, point);
        hit.answers_within(max_distance).then_some(hit)
    }
}
