//! Bevy's glam (0.32) ↔ diegetic's glam (0.34): two crates with the same
//! memory layout, converted through arrays at the boundary.

use bevy::math as bm;
use diegetic::glam as dg;

/// Bevy vector → diegetic vector.
pub fn vec3(v: bm::Vec3) -> dg::Vec3 {
    dg::Vec3::from_array(v.to_array())
}

/// Diegetic vector → Bevy vector.
pub fn bevy_vec3(v: dg::Vec3) -> bm::Vec3 {
    bm::Vec3::from_array(v.to_array())
}

/// Bevy 2D vector → diegetic 2D vector.
pub fn vec2(v: bm::Vec2) -> dg::Vec2 {
    dg::Vec2::from_array(v.to_array())
}

/// Diegetic 2D vector → Bevy 2D vector.
pub fn bevy_vec2(v: dg::Vec2) -> bm::Vec2 {
    bm::Vec2::from_array(v.to_array())
}

/// Bevy matrix → diegetic matrix (column-major both).
pub fn mat4(m: bm::Mat4) -> dg::Mat4 {
    dg::Mat4::from_cols_array(&m.to_cols_array())
}

/// Diegetic matrix → Bevy matrix.
pub fn bevy_mat4(m: dg::Mat4) -> bm::Mat4 {
    bm::Mat4::from_cols_array(&m.to_cols_array())
}

/// A Bevy ray (world space) as a diegetic [`Ray`](diegetic::Ray).
pub fn ray(r: bm::Ray3d) -> diegetic::Ray {
    diegetic::Ray::new(vec3(r.origin), vec3(*r.direction))
}

/// A Bevy [`Mesh`](bevy::mesh::Mesh) from diegetic's triangle buffers — a
/// [`TriangleMesh`](diegetic::surface::TriangleMesh) from `tessellate` of an
/// analytic surface, say: positions, one UV per position (`(0, 0)`
/// top-left), three indices per triangle, counter-clockwise from the front.
/// Normals are the area-weighted average of the faces around each vertex.
/// The mesh keeps its data in the main world too, where the plugin's
/// picking reads it.
pub fn mesh_from_triangles(
    positions: &[dg::Vec3],
    uvs: &[dg::Vec2],
    indices: &[u32],
) -> bevy::mesh::Mesh {
    use bevy::asset::RenderAssetUsages;
    use bevy::mesh::{Indices, Mesh, PrimitiveTopology};
    let mut normals = vec![dg::Vec3::ZERO; positions.len()];
    for t in indices.chunks_exact(3) {
        let corner = |i: u32| positions.get(i as usize).copied();
        let (Some(a), Some(b), Some(c)) = (corner(t[0]), corner(t[1]), corner(t[2])) else {
            continue;
        };
        // Unnormalised: the cross product's length is twice the area.
        let n = (b - a).cross(c - a);
        for &i in t {
            if let Some(slot) = normals.get_mut(i as usize) {
                *slot += n;
            }
        }
    }
    Mesh::new(
        PrimitiveTopology::TriangleList,
        RenderAssetUsages::default(),
    )
    .with_inserted_attribute(
        Mesh::ATTRIBUTE_POSITION,
        positions.iter().map(|p| p.to_array()).collect::<Vec<_>>(),
    )
    .with_inserted_attribute(
        Mesh::ATTRIBUTE_NORMAL,
        normals
            .iter()
            .map(|n| n.normalize_or(dg::Vec3::Z).to_array())
            .collect::<Vec<_>>(),
    )
    .with_inserted_attribute(
        Mesh::ATTRIBUTE_UV_0,
        uvs.iter().map(|t| t.to_array()).collect::<Vec<_>>(),
    )
    .with_inserted_indices(Indices::U32(indices.to_vec()))
}
