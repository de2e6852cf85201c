//! The obvhs BVH over a mesh's triangles and closest-hit traversal.
//!
//! Why BVH2 and not obvhs's CWBVH: `perf_report -- raycast` prints
//! `cwbvh_vs_bvh2` (obvhs's BVH2 time over its CWBVH time, same triangles and
//! closure), which read 0.91–1.51 on the shared dev machine: no reliable speed
//! difference. Meanwhile the CWBVH needed three workarounds (a box entry floor
//! of 1e-4 that missed near hits, clamped inverses that missed near-axis rays,
//! a depth cap) and obvhs 0.4's BVH2 → CWBVH conversion indexes out of range
//! on some valid but extreme meshes (fuzzing found needle-thin ones), which
//! would panic inside `MeshSurface::new`. The BVH2's traversal stack lives on
//! the call stack up to depth 192 (measured depth is set below), so casts on
//! any sane mesh never allocate.

use glam::{Vec3, Vec3A};
use obvhs::aabb::Aabb;
use obvhs::bvh2::Bvh2;
use obvhs::bvh2::reinsertion::ReinsertionOptimizer;
use obvhs::ploc::{PlocBuilder, PlocSearchDistance, SortPrecision};
use obvhs::ray::{Ray as BvhRay, RayHit};

use super::triangle::{RtTri, TriHit, is_degenerate};

enum Accel {
    Empty,
    Binary(Bvh2),
}

/// A BVH plus the triangles laid out in BVH leaf order (no indirection in the
/// inner loop).
pub(crate) struct MeshBvh {
    accel: Accel,
    tris: Vec<RtTri>,
    /// Original triangle index of each entry of `tris`.
    ids: Vec<u32>,
    /// Entry of `tris` for each BVH2 primitive index.
    slot_of_prim: Vec<u32>,
}

/// The closest hit: original triangle index and the mesh-space hit.
pub(crate) struct ClosestHit {
    pub(crate) triangle: u32,
    pub(crate) hit: TriHit,
}

impl MeshBvh {
    /// Builds over the non-degenerate triangles of the (validated) mesh.
    pub(crate) fn build(positions: &[Vec3], triangles: &[[u32; 3]]) -> MeshBvh {
        let corner = |i: u32| positions.get(i as usize).copied().unwrap_or(Vec3::ZERO);
        let mut kept = Vec::with_capacity(triangles.len());
        let mut bounds = Aabb::empty();
        for (i, t) in triangles.iter().enumerate() {
            let (a, b, c) = (corner(t[0]), corner(t[1]), corner(t[2]));
            if !is_degenerate(a, b, c) {
                kept.push(i as u32);
                for p in [a, b, c] {
                    bounds.extend(p.into());
                }
            }
        }
        if kept.is_empty() {
            return MeshBvh {
                accel: Accel::Empty,
                tris: Vec::new(),
                ids: Vec::new(),
                slot_of_prim: Vec::new(),
            };
        }
        // Pad leaf boxes a little: obvhs's slab test clamps 1/dir at
        // 1/f32::EPSILON, which can clip rays running almost exactly along a
        // box face. The padding only makes the BVH conservative; the triangle
        // test decides.
        let extent = bounds.diagonal().max_element();
        let pad = Vec3A::splat(extent * 1e-6 + f32::MIN_POSITIVE);
        let aabbs: Vec<Aabb> = kept
            .iter()
            .filter_map(|&i| triangles.get(i as usize))
            .map(|t| {
                let mut b = Aabb::empty();
                for &v in t {
                    b.extend(corner(v).into());
                }
                Aabb::new(b.min - pad, b.max + pad)
            })
            .collect();

        let mut bvh2 = PlocBuilder::with_capacity(aabbs.len()).build(
            PlocSearchDistance::Low,
            &aabbs,
            (0..aabbs.len() as u32).collect(),
            SortPrecision::U64,
            2,
        );
        ReinsertionOptimizer::default().run(&mut bvh2, 0.02, None);
        let depth = bvh2_depth(&bvh2);
        bvh2.max_depth = depth.max(1);
        let order = bvh2.primitive_indices.clone();
        let accel = Accel::Binary(bvh2);
        let mut tris = Vec::with_capacity(order.len());
        let mut ids = Vec::with_capacity(order.len());
        let mut slot_of_prim = vec![u32::MAX; kept.len()];
        for prim in order {
            let Some(&id) = kept.get(prim as usize) else {
                continue;
            };
            let Some(t) = triangles.get(id as usize) else {
                continue;
            };
            if let Some(s) = slot_of_prim.get_mut(prim as usize) {
                *s = tris.len() as u32;
            }
            tris.push(RtTri::new(corner(t[0]), corner(t[1]), corner(t[2])));
            ids.push(id);
        }
        MeshBvh {
            accel,
            tris,
            ids,
            slot_of_prim,
        }
    }

    /// Closest hit of a mesh-space ray with unit `dir`, `0 <= t < t_max`.
    /// Allocation-free: both traversals keep their stacks on the call stack.
    #[inline]
    pub(crate) fn closest(
        &self,
        origin: Vec3,
        dir: Vec3,
        t_max: f32,
        two_sided: bool,
    ) -> Option<ClosestHit> {
        // `+ 0.0` turns -0.0 into +0.0: obvhs picks slab order from
        // `direction < 0` but inverts -0.0 to -1/ε, which would swap the slabs.
        let dir = dir + Vec3::ZERO;
        let mut search = Search {
            tris: &self.tris,
            origin: origin.into(),
            dir: dir.into(),
            two_sided,
            best: None,
            best_t: t_max,
        };
        let slot_of = |prim: usize, bvh2: &Bvh2| -> usize {
            bvh2.primitive_indices
                .get(prim)
                .and_then(|&p| self.slot_of_prim.get(p as usize))
                .map_or(usize::MAX, |&s| s as usize)
        };
        let mut record = RayHit::none();
        match &self.accel {
            Accel::Empty => return None,
            Accel::Binary(bvh2) => {
                let ray = bvh2_ray(origin, dir, t_max);
                bvh2.ray_traverse(ray, &mut record, |_, prim| search.test(slot_of(prim, bvh2)));
            }
        }
        let best = search.best;
        let (slot, hit) = best?;
        Some(ClosestHit {
            triangle: *self.ids.get(slot)?,
            hit,
        })
    }
}

/// Closest-hit state shared by the traversals. The triangle test decides;
/// traversals only cull, each keeping its own tmax from the returned
/// distances.
struct Search<'a> {
    tris: &'a [RtTri],
    origin: Vec3A,
    dir: Vec3A,
    two_sided: bool,
    best: Option<(usize, TriHit)>,
    /// Closest accepted distance so far (or the search limit).
    best_t: f32,
}

impl Search<'_> {
    fn test(&mut self, slot: usize) -> f32 {
        let hit = self
            .tris
            .get(slot)
            .and_then(|tri| tri.intersect(self.origin, self.dir, self.best_t, self.two_sided));
        match hit {
            // `intersect` only accepts t below the best so far.
            Some(h) => {
                self.best = Some((slot, h));
                self.best_t = h.t;
                h.t
            }
            None => f32::INFINITY,
        }
    }
}

/// A BVH2 traversal ray. Its box test is not NaN-safe (`Vec3A::min` returns
/// the NaN's partner, which can cull), so the inverse stays finite: exact for
/// every normal component, clamped only for subnormal ones.
fn bvh2_ray(origin: Vec3, dir: Vec3, t_max: f32) -> BvhRay {
    let limit = 1.0 / f32::MIN_POSITIVE;
    BvhRay {
        origin: origin.into(),
        direction: dir.into(),
        inv_direction: Vec3A::from(dir.recip().clamp(Vec3::splat(-limit), Vec3::splat(limit))),
        tmin: 0.0,
        tmax: t_max,
    }
}

/// Depth of a BVH2 without recursion (degenerate inputs can make deep trees).
fn bvh2_depth(bvh: &Bvh2) -> usize {
    if bvh.nodes.is_empty() {
        return 0;
    }
    let mut max = 0;
    let mut stack = vec![(0usize, 1usize)];
    while let Some((i, d)) = stack.pop() {
        let Some(node) = bvh.nodes.get(i) else {
            continue;
        };
        max = max.max(d);
        if !node.is_leaf() {
            let first = node.first_index as usize;
            stack.push((first, d + 1));
            stack.push((first + 1, d + 1));
        }
    }
    max
}
