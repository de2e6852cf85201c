//! Triangle meshes generated from analytic surfaces.

use glam::{Vec2, Vec3};

/// An indexed triangle mesh as produced by `tessellate`: world-space positions,
/// one UV per position, three indices per triangle (counter-clockwise seen
/// from the front side). Feed it to the renderer, or to
/// [`MeshSurface::new`](crate::MeshSurface::new).
pub type TriangleMesh = (Vec<Vec3>, Vec<Vec2>, Vec<u32>);

/// The largest segment count per direction `tessellate` honours; larger values
/// are clamped so a typo cannot allocate gigabytes.
pub(crate) const MAX_SEGMENTS: u32 = 4096;

/// A `segments_u × segments_v` grid over UV `[0,1]²`, positions from `at(uv)`.
///
/// Winding: for a surface whose front normal is `dpdv × dpdu` (u right, v down
/// as seen from the front), the triangles are counter-clockwise from the front,
/// so `(b − a) × (c − a)` is the front normal.
pub(crate) fn grid(segments_u: u32, segments_v: u32, at: impl Fn(Vec2) -> Vec3) -> TriangleMesh {
    let su = segments_u.clamp(1, MAX_SEGMENTS);
    let sv = segments_v.clamp(1, MAX_SEGMENTS);
    let row = su + 1;
    let vertex_count = (row * (sv + 1)) as usize;
    let mut positions = Vec::with_capacity(vertex_count);
    let mut uvs = Vec::with_capacity(vertex_count);
    for j in 0..=sv {
        for i in 0..=su {
            let uv = Vec2::new(i as f32 / su as f32, j as f32 / sv as f32);
            positions.push(at(uv));
            uvs.push(uv);
        }
    }
    let mut indices = Vec::with_capacity((su * sv * 6) as usize);
    for j in 0..sv {
        for i in 0..su {
            let p00 = j * row + i;
            let p10 = p00 + 1;
            let p01 = p00 + row;
            let p11 = p01 + 1;
            indices.extend_from_slice(&[p00, p01, p10, p10, p01, p11]);
        }
    }
    (positions, uvs, indices)
}
