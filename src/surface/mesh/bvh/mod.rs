//! The BVH over a mesh's triangles and closest-hit traversal.
//!
//! obvhs builds a binary tree (PLOC); [`wide`] picks leaves by
//! the surface area heuristic and flattens it into a 4-wide BVH, which we
//! traverse ourselves. Why not obvhs's own layouts and traversals:
//!
//! - obvhs 0.4's BVH2 → CWBVH conversion indexes out of range on some valid
//!   but extreme meshes (fuzzing found needle-thin ones: its child ordering
//!   finds no finite cost and indexes with its "invalid" marker), which would
//!   panic inside `MeshSurface::new`; its CWBVH traversal also needed three
//!   workarounds (a 1e-4 entry floor that missed near hits, clamped inverses
//!   that missed near-axis rays, a depth cap).
//! - obvhs's BVH2 traversal is safe but calls back per primitive and keeps no
//!   entry distance on its stack, so it revisits subtrees lying beyond the
//!   closest hit found meanwhile.
//!
//! Random rays at a large mesh are bound by memory latency, so the layout is
//! chosen to touch few cache lines: 4-wide nodes (children's boxes side by
//! side: one SIMD slab test, two lines, half the depth of a binary tree),
//! leaves of up to 8 triangles stored contiguously in depth-first order, and
//! one 64-byte record per triangle that also carries its UVs and index, so
//! reporting the hit reads no other memory. Measured with `perf_report --
//! raycast` on the 100k-triangle mesh (ns per ray, same machine and run
//! conditions): obvhs's BVH2 with one triangle per leaf through its own
//! traversal ≈ 2200; our traversal of a SAH-collapsed BVH2 ≈ 1050; 4-wide
//! ≈ 950; 64-byte records ≈ 800; leaves in depth-first order ≈ 720. The
//! report's `raycast_vs_obvhs_bvh2` and `raycast_vs_obvhs_cwbvh` compare
//! with obvhs's own traversals (its fast-build trees, its triangle test).

mod wide;

use glam::{DVec3, Vec2, Vec3, Vec3A, Vec4};
use obvhs::aabb::Aabb;
use obvhs::ploc::{PlocBuilder, PlocSearchDistance, SortPrecision};
use smallvec::SmallVec;

use super::triangle::{RtTri, TriHit};
use crate::surface::closest_point;
use crate::surface::triangle_hit::is_degenerate;
use wide::{Box3, Child, EMPTY, INNER, Lanes, Node4, Wide, widen};

/// Traversal stack entries kept on the call stack. The stack grows by at
/// most three entries per level, and 4-wide trees over real meshes are 8–15
/// deep; only pathological meshes spill to the heap (an allocation, never a
/// failure).
const INLINE_STACK: usize = 64;

/// The 4-wide BVH over a mesh's hittable triangles (mesh space).
pub(crate) struct MeshBvh {
    /// Bounds of everything; `None` for a mesh without hittable triangles.
    root_box: Option<Box3>,
    root: Child,
    /// Inner nodes; the root (if inner) is node 0.
    nodes: Vec<Node4>,
    /// Triangles in leaf order: a leaf is a range.
    tris: Vec<RtTri>,
    /// Which of `tris` are slivers (`closest_point::is_sliver`), one bit
    /// each: `project` measures those on their edges too.
    slivers: Vec<u64>,
}

/// The closest hit: the triangle's index, corners (mesh space) and UVs, and
/// the mesh-space hit.
pub(crate) struct ClosestHit {
    pub(crate) triangle: u32,
    pub(crate) corners: [Vec3; 3],
    pub(crate) uvs: [Vec2; 3],
    pub(crate) hit: TriHit,
}

impl MeshBvh {
    /// Builds over the non-degenerate triangles of the (validated) mesh.
    #[expect(
        clippy::cast_possible_truncation,
        reason = "triangle numbers: validation (`validate::triangles`) refuses more than u32::MAX triangles, so every index fits u32"
    )]
    pub(crate) fn build(positions: &[Vec3], uvs: &[Vec2], triangles: &[[u32; 3]]) -> Self {
        let corner = |i: u32| positions.get(i as usize).copied().unwrap_or(Vec3::ZERO);
        let uv = |i: u32| uvs.get(i as usize).copied().unwrap_or(Vec2::ZERO);
        // Records in mesh order first: reading the mesh in its own order is
        // far cheaper than gathering it in leaf order later.
        let mut records = Vec::with_capacity(triangles.len());
        let mut bounds = Aabb::empty();
        for (i, t) in triangles.iter().enumerate() {
            let p = t.map(corner);
            if !is_degenerate(p[0], p[1], p[2]) {
                records.push(RtTri::new(p, t.map(uv), i as u32));
                for c in p {
                    bounds.extend(c.into());
                }
            }
        }
        let empty = Self {
            root_box: None,
            root: Child::NONE,
            nodes: Vec::new(),
            tris: Vec::new(),
            slivers: Vec::new(),
        };
        if records.is_empty() {
            return empty;
        }
        // Pad leaf boxes a little: the slab test's rounding (and the clamped
        // inverse of near-zero direction components) can clip rays running
        // almost exactly along a box face. The padding only makes the BVH
        // conservative; the triangle test decides. Boxes are taken around
        // the corners as the records store them.
        let extent = bounds.diagonal().max_element();
        let pad = Vec3A::splat(extent * 1e-6 + f32::MIN_POSITIVE);
        let aabbs: Vec<Aabb> = records
            .iter()
            .map(|r| {
                let mut b = Aabb::empty();
                for c in r.corners() {
                    b.extend(c.into());
                }
                Aabb::new(b.min - pad, b.max + pad)
            })
            .collect();

        // PLOC's second-smallest search radius and no reinsertion pass. On
        // the perf mesh, old and new builds alternated: the build went from
        // 50–60 ms (radius "Low" + reinsertion) to 39–45 ms with ray casts
        // unchanged within noise (`raycast_vs_obvhs_cwbvh` 1.18–1.19 vs
        // 1.16–1.18): the SAH leaf choice and the 4-wide flattening in
        // [`wide`] make up for the plainer binary tree. The smallest radius
        // built in ~36 ms but cast ~4 % slower.
        let bvh2 = PlocBuilder::with_capacity(aabbs.len()).build(
            PlocSearchDistance::VeryLow,
            &aabbs,
            (0..aabbs.len() as u32).collect(),
            SortPrecision::U64,
            2,
        );

        // A missing entry (impossible for obvhs's output) becomes a
        // degenerate record that never hits.
        let degenerate = RtTri::new([Vec3::ZERO; 3], [Vec2::ZERO; 3], u32::MAX);
        let record = |prim: u32| records.get(prim as usize).copied().unwrap_or(degenerate);
        let Some(Wide {
            root_box,
            root,
            nodes,
            tris,
        }) = widen(&bvh2, record)
        else {
            return empty;
        };
        let mut slivers = vec![0u64; tris.len().div_ceil(64)];
        for (i, t) in tris.iter().enumerate() {
            let [a, b, c] = t.corners().map(|v| v.as_dvec3());
            if closest_point::is_sliver(a, b, c) {
                slivers[i / 64] |= 1 << (i % 64);
            }
        }
        Self {
            root_box: Some(root_box),
            root,
            nodes,
            tris,
            slivers,
        }
    }

    fn is_sliver(&self, i: usize) -> bool {
        self.slivers
            .get(i / 64)
            .is_some_and(|w| w & (1 << (i % 64)) != 0)
    }

    /// Closest hit of a mesh-space ray with finite `origin` and unit `dir`,
    /// `0 <= t < t_max`. Allocation-free unless the tree is deeper than
    /// [`INLINE_STACK`].
    #[inline]
    pub(crate) fn closest(
        &self,
        origin: Vec3,
        dir: Vec3,
        t_max: f32,
        two_sided: bool,
    ) -> Option<ClosestHit> {
        let origin = Vec3A::from(origin);
        let dir = Vec3A::from(dir);
        let inv = finite_recip(dir);
        let mut search = Search {
            tris: &self.tris,
            origin,
            dir,
            two_sided,
            best: None,
            best_t: t_max,
        };
        if !(self.root_box?.entry(origin, inv, t_max) < t_max) {
            return None;
        }
        match self.root.count {
            INNER => self.walk(&mut search, inv, self.root.first),
            EMPTY => {}
            _ => search.leaf(self.root),
        }
        let (slot, hit) = search.best?;
        let tri = self.tris.get(slot)?;
        Some(ClosestHit {
            triangle: tri.id(),
            corners: tri.corners(),
            uvs: tri.uvs(),
            hit,
        })
    }

    /// Front-to-back traversal from the inner node `start`. Leaves are
    /// tested as soon as their box is entered (nearest first, which can
    /// shrink `best_t` before the next is looked at); inner children go on
    /// the stack with their entry distance, and whatever begins beyond the
    /// closest hit found meanwhile is dropped unvisited.
    #[inline(always)]
    fn walk(&self, search: &mut Search<'_>, inv: Vec3A, start: u32) {
        let lanes = Lanes::new(search.origin, inv);
        let mut stack: SmallVec<[(u32, f32); INLINE_STACK]> = SmallVec::new();
        stack.push((start, 0.0));
        while let Some((index, t)) = stack.pop() {
            if !(t < search.best_t) {
                continue;
            }
            let Some(node) = self.nodes.get(index as usize) else {
                continue;
            };
            let entries = node.entries(&lanes, search.best_t);
            // Entered children, nearest first (insertion sort of ≤ 4).
            let mut hit = [(f32::INFINITY, Child::NONE); 4];
            let mut n = 0;
            for (&t, &child) in entries.iter().zip(&node.child) {
                if child.count == EMPTY || !(t < search.best_t) {
                    continue;
                }
                let mut i = n;
                while i > 0 && hit[i - 1].0 > t {
                    hit[i] = hit[i - 1];
                    i -= 1;
                }
                hit[i] = (t, child);
                n += 1;
            }
            for &(t, child) in &hit[..n] {
                if child.count != INNER && t < search.best_t {
                    search.leaf(child);
                }
            }
            // Farthest pushed first, so the nearest is walked next.
            for &(t, child) in hit[..n].iter().rev() {
                if child.count == INNER && t < search.best_t {
                    stack.push((child.first, t));
                }
            }
        }
    }
}

/// The triangle nearest to a point: its index, mesh-space corners and UVs,
/// and the barycentric weights of the nearest point (see [`MeshBvh::nearest`]).
pub(crate) struct NearestTri {
    pub(crate) triangle: u32,
    pub(crate) corners: [Vec3; 3],
    pub(crate) uvs: [Vec2; 3],
    pub(crate) barycentric: Vec3,
}

impl MeshBvh {
    /// The triangle nearest to the point `q` (mesh space), measuring in a
    /// metric `metric` (the placement's linear part: distances are
    /// `|metric(x − q)|`, world units, in f64) of which `sigma` is a lower bound on
    /// the stretch (`|metric(v)| >= sigma·|v|`), so a box `d` mesh units away
    /// is at least `sigma·d` away. Only triangles nearer than `limit` count.
    /// Exact: every triangle the bound cannot rule out is measured.
    #[expect(
        clippy::cast_possible_truncation,
        reason = "f64 → f32 rounds the distance, the precision it is compared and reported in; beyond f32 it becomes inf, which only loses to any finite candidate"
    )]
    pub(crate) fn nearest(
        &self,
        q: Vec3,
        limit: f32,
        sigma: f32,
        metric: &dyn Fn(DVec3) -> DVec3,
    ) -> Option<NearestTri> {
        let root_box = self.root_box?;
        let qa = Vec3A::from(q);
        let qd = q.as_dvec3();
        let mut best: Option<(usize, Vec3)> = None;
        let mut best_d = limit;
        // Box distances are compared squared, in mesh units.
        let bound2 = |d: f32| {
            let m = d / sigma;
            if m.is_finite() { m * m } else { f32::INFINITY }
        };
        if !(root_box.distance2(qa) <= bound2(best_d)) {
            return None;
        }
        let visit_leaf = |leaf: Child, best: &mut Option<(usize, Vec3)>, best_d: &mut f32| {
            let first = leaf.first as usize;
            let end = first + leaf.count as usize;
            for (k, tri) in self.tris.get(first..end).unwrap_or(&[]).iter().enumerate() {
                // In f64 from the subtraction on: a needle's corners differ
                // by far less than f32 resolves next to a distant query.
                let [a, b, c] = tri.corners().map(|v| v.as_dvec3());
                let (wa, wb, wc) = (metric(a - qd), metric(b - qd), metric(c - qd));
                // Nearest to the origin of the measured (placed) triangle.
                let mut w = closest_point::closest_on_triangle_f64(DVec3::ZERO, wa, wb, wc);
                if self.is_sliver(first + k) {
                    w = closest_point::refine_on_sliver(w, DVec3::ZERO, wa, wb, wc);
                }
                let d = (wa * w.x + wb * w.y + wc * w.z).length() as f32;
                if d < *best_d || (best.is_none() && d <= *best_d) {
                    *best_d = d;
                    *best = Some((first + k, w.as_vec3()));
                }
            }
        };
        match self.root.count {
            EMPTY => {}
            INNER => {
                let lanes = [qa.x, qa.y, qa.z].map(Vec4::splat);
                let mut stack: SmallVec<[(u32, f32); INLINE_STACK]> = SmallVec::new();
                stack.push((self.root.first, 0.0));
                while let Some((index, d2)) = stack.pop() {
                    if !(d2 <= bound2(best_d)) {
                        continue;
                    }
                    let Some(node) = self.nodes.get(index as usize) else {
                        continue;
                    };
                    let ds = node.distances2(&lanes);
                    // Nearest first (insertion sort of ≤ 4).
                    let mut order = [(f32::INFINITY, Child::NONE); 4];
                    let mut n = 0;
                    for (&d, &child) in ds.iter().zip(&node.child) {
                        if child.count == EMPTY || !(d <= bound2(best_d)) {
                            continue;
                        }
                        let mut i = n;
                        while i > 0 && order[i - 1].0 > d {
                            order[i] = order[i - 1];
                            i -= 1;
                        }
                        order[i] = (d, child);
                        n += 1;
                    }
                    for &(d, child) in &order[..n] {
                        if child.count != INNER && d <= bound2(best_d) {
                            visit_leaf(child, &mut best, &mut best_d);
                        }
                    }
                    for &(d, child) in order[..n].iter().rev() {
                        if child.count == INNER && d <= bound2(best_d) {
                            stack.push((child.first, d));
                        }
                    }
                }
            }
            _ => visit_leaf(self.root, &mut best, &mut best_d),
        }
        let (slot, barycentric) = best?;
        let tri = self.tris.get(slot)?;
        Some(NearestTri {
            triangle: tri.id(),
            corners: tri.corners(),
            uvs: tri.uvs(),
            barycentric,
        })
    }
}

/// Closest-hit state of one cast (mesh space).
struct Search<'a> {
    tris: &'a [RtTri],
    origin: Vec3A,
    dir: Vec3A,
    two_sided: bool,
    /// Slot in `tris` and hit of the closest accepted triangle so far.
    best: Option<(usize, TriHit)>,
    /// Its distance (or the search limit): hits must be nearer.
    best_t: f32,
}

impl Search<'_> {
    #[inline(always)]
    fn leaf(&mut self, leaf: Child) {
        let first = leaf.first as usize;
        let end = first + leaf.count as usize;
        for (k, tri) in self.tris.get(first..end).unwrap_or(&[]).iter().enumerate() {
            // `intersect` only accepts t below the best so far.
            if let Some(h) = tri.intersect(self.origin, self.dir, self.best_t, self.two_sided) {
                self.best_t = h.t;
                self.best = Some((first + k, h));
            }
        }
    }
}

/// `1 / dir`, kept finite so the slab test never multiplies 0 by infinity
/// (NaN would cull at random): exact for every normal component, clamped
/// only for zero and subnormal ones. The slab test orders each axis's two
/// planes with min/max, so the sign of a zero component does not matter.
#[inline(always)]
fn finite_recip(dir: Vec3A) -> Vec3A {
    let limit = 1.0 / f32::MIN_POSITIVE;
    dir.recip().clamp(Vec3A::splat(-limit), Vec3A::splat(limit))
}
