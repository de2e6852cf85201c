//! [`UvIndex`]: UV → triangle lookup over any indexed mesh, the index behind
//! [`MeshSurface::locate`](crate::MeshSurface), public so a custom
//! [`SurfaceRaycaster`](crate::SurfaceRaycaster) can answer `locate` from its
//! own mesh buffers.

use glam::{Vec2, Vec3};

use super::uv_grid::{UvGrid, inside, uv_barycentric};
use super::validate;
use crate::surface::{MeshData, MeshError, SurfacePoint, triangle_point};

/// Where a UV lies on a mesh: a triangle and the barycentric weights of its
/// three vertices (index-buffer order, summing to 1) that interpolate to it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UvLocation {
    /// The triangle (index into the index buffer / 3).
    pub triangle: u32,
    /// Barycentric weights of the triangle's vertices.
    pub barycentric: Vec3,
}

/// A uniform grid over UV space answering "which triangle carries this UV"
/// for an indexed triangle mesh: build it once from the mesh's UV and index
/// buffers, then [`locate`](Self::locate) (with the positions, in whatever
/// space the points should come back in) or [`find`](Self::find).
///
/// Costs about one triangle per grid cell (memory bounded even for large UV
/// triangles) and a lookup of one cell's short list. Triangles whose UVs
/// have no area are never found. A UV on a shared edge or the UV border is
/// found despite rounding (1e-6 barycentric slack). Where UVs overlap or
/// mirror, the triangle with the **lowest index** comes first.
///
/// ```
/// use diegetic::glam::{Vec2, Vec3};
/// use diegetic::surface::UvIndex;
///
/// // A quad in the z = 0 plane, facing +z, UV (0,0) at the top-left.
/// let positions = [Vec3::new(-1.0, 1.0, 0.0), Vec3::new(1.0, 1.0, 0.0),
///                  Vec3::new(-1.0, -1.0, 0.0), Vec3::new(1.0, -1.0, 0.0)];
/// let uvs = [Vec2::new(0.0, 0.0), Vec2::new(1.0, 0.0), Vec2::new(0.0, 1.0), Vec2::new(1.0, 1.0)];
/// let indices = [0, 2, 1, 1, 2, 3];
/// let index = UvIndex::new(&uvs, &indices)?;
/// let p = index.locate(Vec2::new(0.75, 0.25), &positions).expect("on the mesh");
/// assert!((p.position - Vec3::new(0.5, 0.5, 0.0)).length() < 1e-6);
/// assert_eq!(p.normal, Vec3::Z);
/// # Ok::<(), diegetic::MeshError>(())
/// ```
#[derive(Clone, Debug)]
pub struct UvIndex {
    grid: UvGrid,
    uvs: Vec<Vec2>,
    triangles: Vec<[u32; 3]>,
}

impl UvIndex {
    /// Indexes the mesh with one UV per vertex (UV space) and three `indices`
    /// per triangle.
    ///
    /// Errors: [`MeshError::IndexCountNotMultipleOf3`],
    /// [`MeshError::IndexOutOfRange`], [`MeshError::NonFinite`] (UVs),
    /// [`MeshError::TooManyTriangles`].
    pub fn new(uvs: &[Vec2], indices: &[u32]) -> Result<Self, MeshError> {
        if let Some(vertex) = uvs.iter().position(|p| !p.is_finite()) {
            return Err(MeshError::NonFinite {
                data: MeshData::Uvs,
                vertex,
            });
        }
        let triangles = validate::triangles(uvs.len(), indices)?;
        Ok(Self::build(uvs.to_vec(), triangles, |_| true))
    }

    /// Builds from validated buffers, leaving out the triangles `keep` rejects
    /// (a mesh's 3D-degenerate ones).
    pub(crate) fn build(
        uvs: Vec<Vec2>,
        triangles: Vec<[u32; 3]>,
        keep: impl Fn(usize) -> bool,
    ) -> Self {
        let uv_tris: Vec<Option<[Vec2; 3]>> = triangles
            .iter()
            .enumerate()
            .map(|(i, t)| {
                let uv = t.map(|i| uvs.get(i as usize).copied().unwrap_or(Vec2::ZERO));
                let uv_area = (uv[1] - uv[0]).perp_dot(uv[2] - uv[0]);
                (uv_area != 0.0 && keep(i)).then_some(uv)
            })
            .collect();
        Self {
            grid: UvGrid::build(&uv_tris),
            uvs,
            triangles,
        }
    }

    /// Number of triangles indexed (including never-found degenerate ones).
    pub fn triangle_count(&self) -> usize {
        self.triangles.len()
    }

    /// The triangle with the lowest index whose UV triangle contains `uv`
    /// (UV space), with the weights that interpolate to it; `None` when no
    /// triangle carries `uv` or it is not finite.
    pub fn find(&self, uv: Vec2) -> Option<UvLocation> {
        self.find_all(uv).next()
    }

    /// Every triangle whose UV triangle contains `uv`, ascending.
    pub fn find_all(&self, uv: Vec2) -> impl Iterator<Item = UvLocation> + '_ {
        self.grid
            .candidates(uv)
            .iter()
            .filter_map(move |&t| self.location_in(t, uv))
    }

    /// The surface point carrying `uv`, built with
    /// [`triangle_point`](crate::surface::triangle_point) from `positions`
    /// (one per vertex, in the space the point should come back in — world
    /// space for a `locate` answer): position, unit geometric normal,
    /// `dpdu` / `dpdv`, the triangle and its weights. The point reports `uv`
    /// exactly. The lowest-index triangle wins; ones degenerate in
    /// `positions` (or whose corners are missing from it) are skipped.
    pub fn locate(&self, uv: Vec2, positions: &[Vec3]) -> Option<SurfacePoint> {
        self.find_all(uv).find_map(|loc| {
            let tri = self.triangles.get(loc.triangle as usize)?;
            let corners = [
                *positions.get(tri[0] as usize)?,
                *positions.get(tri[1] as usize)?,
                *positions.get(tri[2] as usize)?,
            ];
            let mut p = triangle_point(corners, self.corner_uvs(tri), loc.barycentric)?;
            p.uv = uv;
            p.triangle = Some(loc.triangle);
            Some(p)
        })
    }

    /// The triangles' vertex indices.
    pub(crate) fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }

    /// The UV of every vertex.
    pub(crate) fn uvs(&self) -> &[Vec2] {
        &self.uvs
    }

    fn corner_uvs(&self, tri: &[u32; 3]) -> [Vec2; 3] {
        tri.map(|i| self.uvs.get(i as usize).copied().unwrap_or(Vec2::ZERO))
    }

    fn location_in(&self, triangle: u32, uv: Vec2) -> Option<UvLocation> {
        let tri = self.triangles.get(triangle as usize)?;
        let [a, b, c] = self.corner_uvs(tri);
        let l = uv_barycentric(uv, a, b, c)?;
        inside(l).then(|| UvLocation {
            triangle,
            barycentric: Vec3::from(l),
        })
    }
}
