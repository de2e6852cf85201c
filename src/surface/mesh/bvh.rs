//! The obvhs BVH over a mesh's triangles and closest-hit traversal.
//!
//! Why CWBVH: `perf_report -- raycast` (100k-triangle displaced sphere, 10k
//! rays) prints `cwbvh_vs_bvh2`, obvhs's BVH2 time over its CWBVH time with
//! the same triangles and traversal closure. On the shared 2-core dev machine
//! (load ~6) it read 0.91–1.51 across runs, i.e. no reliable speed difference;
//! CWBVH wins on what is certain: its traversal stack is a fixed 32-entry array
//! (a cast never touches the heap), whereas BVH2 falls back to a heap stack for
//! trees deeper than 192, and its nodes are 80-byte compressed (less memory).
//!
//! The CWBVH stack holds one entry per level, and overflowing it silently
//! drops nodes; for a tree deeper than that (pathological inputs) we keep the
//! BVH2, whose stack is sized to the measured depth.

use glam::{Vec3, Vec3A};
use obvhs::aabb::Aabb;
use obvhs::bvh2::Bvh2;
use obvhs::bvh2::reinsertion::ReinsertionOptimizer;
use obvhs::cwbvh::CwBvh;
use obvhs::cwbvh::bvh2_to_cwbvh::bvh2_to_cwbvh;
use obvhs::ploc::{PlocBuilder, PlocSearchDistance, SortPrecision};
use obvhs::ray::{Ray as BvhRay, RayHit};

use super::triangle::{RtTri, TriHit, is_degenerate};

/// CWBVH traversal keeps at most 31 stack entries (obvhs `TRAVERSAL_STACK_SIZE`
/// is 32 and saturates); a BVH2 no deeper than this converts to a CWBVH no
/// deeper than this.
const CWBVH_SAFE_DEPTH: usize = 31;

/// obvhs 0.4 `cwbvh::node::EPSILON`: its CWBVH child test raises every box's
/// entry distance to at least this (ray units, absolute, ignoring `tmin`), so
/// a box the ray leaves before it is culled. Hits closer than this are
/// searched in the BVH2, whose box test has no such floor.
const CWBVH_MIN_ENTRY: f32 = 1e-4;

enum Accel {
    Empty,
    /// The CWBVH, plus the BVH2 it was built from for hits nearer than
    /// [`CWBVH_MIN_ENTRY`].
    Wide(CwBvh, Bvh2),
    Binary(Bvh2),
}

/// A BVH plus the triangles laid out in BVH leaf order (no indirection in the
/// inner loop).
pub(crate) struct MeshBvh {
    accel: Accel,
    tris: Vec<RtTri>,
    /// Original triangle index of each entry of `tris`.
    ids: Vec<u32>,
    /// Entry of `tris` for each BVH2 primitive index (the BVH2's leaf order
    /// differs from the CWBVH's).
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
        // obvhs's BVH2 → CWBVH conversion sums surface-area costs over the
        // tree; once they overflow (coordinates near f32::MAX) it finds no
        // valid split and trips its own debug assertion (or indexes out of
        // its tables). Bound every node's half area by 3 × (largest root
        // extent)² rather than by the root's own half area, which stays finite
        // for needle-thin roots whose children's cost terms overflow.
        let root = aabbs.iter().fold(Aabb::empty(), |acc, b| acc.union(b));
        let extent = (root.max - root.min).max_element();
        // Tiny extents make its cost terms underflow to 0/0 the same way. Not
        // every such input is caught yet (fuzz/known_crashes/README.md).
        let costs_finite = (3.0 * extent * extent * (aabbs.len() as f32 * 8.0 + 64.0)).is_finite()
            && extent > 1e-12;
        let wide = (depth <= CWBVH_SAFE_DEPTH && costs_finite)
            .then(|| {
                // Last resort against other inputs that trip the conversion:
                // its panic must not reach the host's game loop; BVH2 alone
                // gives the same hits.
                std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                    bvh2_to_cwbvh(&bvh2, 3, true, false)
                }))
                .ok()
            })
            .flatten();
        let (accel, order) = match wide {
            Some(wide) => {
                let order = wide.primitive_indices.clone();
                (Accel::Wide(wide, bvh2), order)
            }
            None => {
                let order = bvh2.primitive_indices.clone();
                (Accel::Binary(bvh2), order)
            }
        };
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
            Accel::Wide(wide, bvh2) => {
                // Any hit nearer than `near` is found here (the BVH2 has no
                // entry floor) and is then the closest; only without one is
                // the CWBVH asked, which misses nothing from `near` on.
                let near = t_max.min(2.0 * CWBVH_MIN_ENTRY);
                // No hit is nearer than the origin's distance to the mesh's
                // bounds, so rays from outside skip this pass (it cost ~0.4 µs
                // per ray). The slack covers rounding of far-out coordinates;
                // a NaN distance runs the pass.
                let origin_a: Vec3A = origin.into();
                let slack = near + 8.0 * f32::EPSILON * origin_a.abs().max_element();
                let may_be_near = bvh2.nodes.first().is_none_or(|root| {
                    let gap = (root.aabb.min - origin_a).max(origin_a - root.aabb.max);
                    !(gap.max(Vec3A::ZERO).length() > near + slack)
                });
                if may_be_near {
                    search.best_t = near;
                    let ray = bvh2_ray(origin, dir, near);
                    bvh2.ray_traverse(ray, &mut record, |_, prim| search.test(slot_of(prim, bvh2)));
                }
                if search.best.is_none() {
                    search.best_t = t_max;
                    let ray = BvhRay {
                        origin: origin.into(),
                        direction: dir.into(),
                        inv_direction: exact_inverse(dir),
                        tmin: 0.0,
                        tmax: t_max,
                    };
                    let mut record = RayHit::none();
                    wide.ray_traverse(ray, &mut record, |_, slot| search.test(slot));
                }
            }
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

/// `1 / dir` for the CWBVH slab test. obvhs's `Ray::new` (`safe_inverse`)
/// clamps it to `±1/f32::EPSILON` for components below `f32::EPSILON`, which
/// shrinks the slab intervals of near-axis-aligned rays (`dir.x = 1e-9`, a
/// camera looking straight down from far away) and culls boxes the ray does
/// enter. The CWBVH child test is exact with the true inverse: an infinite
/// one can only produce NaN slab bounds, and its SSE `max_ps`/`min_ps` (like
/// the scalar `f32::max`/`min` fallback) then return the other operand, i.e.
/// that slab stops constraining — conservative.
fn exact_inverse(dir: Vec3) -> Vec3A {
    Vec3A::from(dir.recip())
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
