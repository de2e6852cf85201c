//! Checks on user-supplied mesh buffers.

use glam::{Vec2, Vec3};

use crate::surface::{MeshData, MeshError};

/// Validates the buffers and groups the indices into triangles.
pub(crate) fn mesh(
    positions: &[Vec3],
    uvs: &[Vec2],
    indices: &[u32],
) -> Result<Vec<[u32; 3]>, MeshError> {
    if uvs.len() != positions.len() {
        return Err(MeshError::UvCountMismatch {
            positions: positions.len(),
            uvs: uvs.len(),
        });
    }
    if !indices.len().is_multiple_of(3) {
        return Err(MeshError::IndexCountNotMultipleOf3 {
            count: indices.len(),
        });
    }
    if let Some(vertex) = positions.iter().position(|p| !p.is_finite()) {
        return Err(MeshError::NonFinite {
            data: MeshData::Positions,
            vertex,
        });
    }
    if let Some(vertex) = uvs.iter().position(|p| !p.is_finite()) {
        return Err(MeshError::NonFinite {
            data: MeshData::Uvs,
            vertex,
        });
    }
    triangles(positions.len(), indices)
}

/// Validates an index buffer over `vertex_count` vertices and groups it into
/// triangles.
pub(crate) fn triangles(vertex_count: usize, indices: &[u32]) -> Result<Vec<[u32; 3]>, MeshError> {
    if !indices.len().is_multiple_of(3) {
        return Err(MeshError::IndexCountNotMultipleOf3 {
            count: indices.len(),
        });
    }
    let count = indices.len() / 3;
    if u32::try_from(count).is_err() {
        return Err(MeshError::TooManyTriangles { count });
    }
    if let Some((at, &index)) = indices
        .iter()
        .enumerate()
        .find(|&(_, &i)| i as usize >= vertex_count)
    {
        return Err(MeshError::IndexOutOfRange {
            at,
            index,
            vertex_count,
        });
    }
    Ok(indices
        .chunks_exact(3)
        .map(|c| [c[0], c[1], c[2]])
        .collect())
}

/// Validates a per-vertex normal buffer.
pub(crate) fn normals(vertex_count: usize, normals: &[Vec3]) -> Result<(), MeshError> {
    if normals.len() != vertex_count {
        return Err(MeshError::NormalCountMismatch {
            positions: vertex_count,
            normals: normals.len(),
        });
    }
    if let Some(vertex) = normals.iter().position(|n| !n.is_finite()) {
        return Err(MeshError::NonFinite {
            data: MeshData::Normals,
            vertex,
        });
    }
    Ok(())
}
