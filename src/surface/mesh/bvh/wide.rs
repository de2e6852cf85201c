//! The 4-wide node layout and its construction from obvhs's binary tree.

use glam::{Vec3A, Vec4};
use obvhs::bvh2::Bvh2;
use smallvec::SmallVec;

use super::super::triangle::RtTri;

/// Most triangles in one leaf.
const MAX_LEAF: u32 = 8;
/// SAH cost of visiting a node relative to one triangle test.
const NODE_COST: f32 = 3.0;

/// A box in mesh space with `min <= max` per axis.
#[derive(Clone, Copy, Debug)]
pub(super) struct Box3 {
    pub(super) min: Vec3A,
    pub(super) max: Vec3A,
}

impl Box3 {
    /// Entry distance of the ray into the box, infinity where it misses or
    /// enters at or after `t_max`. `inv` must be finite (no NaN products).
    pub(super) fn entry(&self, origin: Vec3A, inv: Vec3A, t_max: f32) -> f32 {
        let t1 = (self.min - origin) * inv;
        let t2 = (self.max - origin) * inv;
        let near = t1.min(t2).max_element().max(0.0);
        let far = t1.max(t2).min_element().min(t_max);
        if near <= far { near } else { f32::INFINITY }
    }
}

/// A child slot of a [`Node4`] (or the root).
#[derive(Clone, Copy, Debug)]
pub(super) struct Child {
    /// Inner child: index of its [`Node4`]; leaf: first slot in `tris`.
    pub(super) first: u32,
    /// Triangles of a leaf, or [`INNER`], or [`EMPTY`].
    pub(super) count: u32,
}

/// `Child::count` of an inner node.
pub(super) const INNER: u32 = 0;
/// `Child::count` of an unused slot (its box lanes are never looked at).
pub(super) const EMPTY: u32 = u32::MAX;

impl Child {
    pub(super) const NONE: Self = Self {
        first: 0,
        count: EMPTY,
    };
}

/// An inner node: its children's boxes side by side, one SIMD lane per
/// child, so one slab test serves all four (two cache lines).
#[derive(Clone, Copy, Debug)]
#[repr(C, align(64))]
pub(super) struct Node4 {
    min: [Vec4; 3],
    max: [Vec4; 3],
    pub(super) child: [Child; 4],
}

/// A ray's origin and finite inverse direction, splatted per axis.
pub(super) struct Lanes {
    o: [Vec4; 3],
    inv: [Vec4; 3],
}

impl Lanes {
    pub(super) fn new(origin: Vec3A, inv: Vec3A) -> Self {
        Self {
            o: [origin.x, origin.y, origin.z].map(Vec4::splat),
            inv: [inv.x, inv.y, inv.z].map(Vec4::splat),
        }
    }
}

impl Node4 {
    const UNUSED: Self = Self {
        min: [Vec4::ZERO; 3],
        max: [Vec4::ZERO; 3],
        child: [Child::NONE; 4],
    };

    /// Entry distances of the ray into the four child boxes, infinity where
    /// it misses or enters at or after `t_max`. The inverse is finite, so no
    /// product is NaN and `min`/`max` are exact.
    #[inline(always)]
    pub(super) fn entries(&self, ray: &Lanes, t_max: f32) -> [f32; 4] {
        let mut near = Vec4::ZERO;
        let mut far = Vec4::splat(t_max);
        for k in 0..3 {
            let t1 = (self.min[k] - ray.o[k]) * ray.inv[k];
            let t2 = (self.max[k] - ray.o[k]) * ray.inv[k];
            near = near.max(t1.min(t2));
            far = far.min(t1.max(t2));
        }
        Vec4::select(near.cmple(far), near, Vec4::INFINITY).to_array()
    }
}

impl Node4 {
    /// Squared distances from `p` to the four child boxes (0 inside).
    #[inline(always)]
    pub(super) fn distances2(&self, p: &[Vec4; 3]) -> [f32; 4] {
        let mut d2 = Vec4::ZERO;
        for ((lo, hi), q) in self.min.iter().zip(&self.max).zip(p) {
            let d = (*lo - *q).max(Vec4::ZERO) + (*q - *hi).max(Vec4::ZERO);
            d2 += d * d;
        }
        d2.to_array()
    }
}

impl Box3 {
    /// Squared distance from `p` to the box (0 inside).
    pub(super) fn distance2(&self, p: Vec3A) -> f32 {
        let d = (self.min - p).max(Vec3A::ZERO) + (p - self.max).max(Vec3A::ZERO);
        d.length_squared()
    }
}

/// The 4-wide tree and its triangles in leaf order.
pub(super) struct Wide {
    /// Bounds of everything.
    pub(super) root_box: Box3,
    pub(super) root: Child,
    /// Inner nodes; the root (if inner) is node 0, siblings are adjacent.
    pub(super) nodes: Vec<Node4>,
    /// Every leaf's triangles contiguous, leaves in depth-first order.
    pub(super) tris: Vec<RtTri>,
}

/// Flattens obvhs's binary tree (one primitive per leaf) into 4-wide nodes.
/// Leaves are chosen by the surface area heuristic over whole subtrees (at
/// most [`MAX_LEAF`] triangles); each node takes its two children and keeps
/// opening the inner one with the largest surface area until it has four.
/// `tri(prim)` makes primitive `prim`'s record. `None` for an empty tree;
/// malformed links (impossible for obvhs's output) are dropped rather than
/// followed.
#[expect(
    clippy::cast_possible_truncation,
    reason = "leaf ranges index the triangles and node slots number at most one node per triangle; validation (`validate::triangles`) refuses more than u32::MAX triangles, so both fit u32"
)]
pub(super) fn widen(bvh: &Bvh2, tri: impl Fn(u32) -> RtTri) -> Option<Wide> {
    let root = bvh.nodes.first()?;
    let root_box = Box3 {
        min: root.aabb().min,
        max: root.aabb().max,
    };
    let is_leaf = plan_leaves(bvh);
    let leaf_at = |n: usize| is_leaf.get(n).copied().unwrap_or(true);
    let mut tris = Vec::with_capacity(bvh.primitive_indices.len());
    let emit_leaf = |n: usize, tris: &mut Vec<RtTri>| {
        let first = tris.len() as u32;
        for_each_prim(bvh, n, |prim| tris.push(tri(prim)));
        Child {
            first,
            count: tris.len() as u32 - first,
        }
    };
    if leaf_at(0) {
        let root = emit_leaf(0, &mut tris);
        return Some(Wide {
            root_box,
            root,
            nodes: Vec::new(),
            tris,
        });
    }
    let mut nodes = vec![Node4::UNUSED];
    // (binary inner node, the Node4 slot it becomes)
    let mut pending = vec![(0usize, 0usize)];
    let mut visited = vec![false; bvh.nodes.len()];
    while let Some((n, slot)) = pending.pop() {
        match visited.get_mut(n) {
            Some(v) if !*v => *v = true,
            _ => continue,
        }
        let mut kids: SmallVec<[usize; 4]> = children(bvh, n).collect();
        while kids.len() < 4 {
            let widest = kids
                .iter()
                .enumerate()
                .filter(|&(_, &k)| !leaf_at(k))
                .max_by(|a, b| half_area(bvh, *a.1).total_cmp(&half_area(bvh, *b.1)))
                .map(|(i, _)| i);
            let Some(i) = widest else { break };
            let opened = kids.remove(i);
            kids.extend(children(bvh, opened));
        }
        let mut node = Node4::UNUSED;
        for (lane, &k) in kids.iter().enumerate().take(4) {
            let Some(kid) = bvh.nodes.get(k) else {
                continue;
            };
            let b = kid.aabb();
            for axis in 0..3 {
                node.min[axis][lane] = b.min[axis];
                node.max[axis][lane] = b.max[axis];
            }
            node.child[lane] = if leaf_at(k) {
                emit_leaf(k, &mut tris)
            } else {
                let child_slot = nodes.len();
                nodes.push(Node4::UNUSED);
                pending.push((k, child_slot));
                Child {
                    first: child_slot as u32,
                    count: INNER,
                }
            };
        }
        if let Some(target) = nodes.get_mut(slot) {
            *target = node;
        }
    }
    let root = Child {
        first: 0,
        count: INNER,
    };
    Some(Wide {
        root_box,
        root,
        nodes,
        tris,
    })
}

/// Which binary nodes become leaves: those with at most [`MAX_LEAF`]
/// triangles whose leaf cost (area × triangles) is no more than the cost of
/// keeping the subtree (area × node cost + the children's costs). Binary
/// leaves are always leaves. Iterative post-order: degenerate meshes can
/// make deep trees.
fn plan_leaves(bvh: &Bvh2) -> Vec<bool> {
    let n = bvh.nodes.len();
    let mut leaf = vec![false; n];
    let mut count = vec![0u32; n];
    let mut cost = vec![0f32; n];
    let mut seen = vec![false; n];
    let mut stack = vec![(0usize, false)];
    while let Some((i, children_done)) = stack.pop() {
        let Some(node) = bvh.nodes.get(i) else {
            continue;
        };
        let area = node.aabb().half_area();
        if node.is_leaf() {
            if let (Some(l), Some(c), Some(k)) =
                (leaf.get_mut(i), count.get_mut(i), cost.get_mut(i))
            {
                *l = true;
                *c = node.prim_count;
                *k = area * node.prim_count as f32;
            }
            continue;
        }
        if !children_done {
            if seen.get(i).copied().unwrap_or(true) {
                continue;
            }
            if let Some(s) = seen.get_mut(i) {
                *s = true;
            }
            stack.push((i, true));
            stack.extend(children(bvh, i).map(|c| (c, false)));
            continue;
        }
        let (mut below, mut split) = (0u32, area * NODE_COST);
        for c in children(bvh, i) {
            below = below.saturating_add(count.get(c).copied().unwrap_or(0));
            split += cost.get(c).copied().unwrap_or(0.0);
        }
        let as_leaf = area * below as f32;
        let becomes_leaf = below <= MAX_LEAF && as_leaf <= split;
        if let (Some(l), Some(c), Some(k)) = (leaf.get_mut(i), count.get_mut(i), cost.get_mut(i)) {
            *l = becomes_leaf;
            *c = below;
            *k = if becomes_leaf { as_leaf } else { split };
        }
    }
    leaf
}

/// Calls `f` with every primitive under the binary node `n`.
fn for_each_prim(bvh: &Bvh2, n: usize, mut f: impl FnMut(u32)) {
    let mut stack: SmallVec<[usize; 16]> = SmallVec::new();
    stack.push(n);
    // A subtree planned as a leaf holds at most MAX_LEAF binary leaves; the
    // budget only stops malformed (cyclic) links.
    let mut budget = 4 * MAX_LEAF as usize + 4;
    while let Some(i) = stack.pop() {
        let Some(node) = bvh.nodes.get(i) else {
            continue;
        };
        if budget == 0 {
            return;
        }
        budget -= 1;
        if node.is_leaf() {
            let first = node.first_index as usize;
            let end = first + node.prim_count as usize;
            for &prim in bvh.primitive_indices.get(first..end).unwrap_or(&[]) {
                f(prim);
            }
        } else {
            // Right first, so the left subtree's triangles come first.
            stack.extend(
                children(bvh, i)
                    .collect::<SmallVec<[usize; 2]>>()
                    .into_iter()
                    .rev(),
            );
        }
    }
}

/// The two children of the binary inner node `n` (none out of range).
fn children(bvh: &Bvh2, n: usize) -> impl Iterator<Item = usize> {
    let len = bvh.nodes.len();
    bvh.nodes
        .get(n)
        .filter(|node| !node.is_leaf())
        .map(|node| node.first_index as usize)
        .into_iter()
        .flat_map(|f| [f, f + 1])
        .filter(move |&k| k < len)
}

fn half_area(bvh: &Bvh2, n: usize) -> f32 {
    bvh.nodes.get(n).map_or(0.0, |node| node.aabb().half_area())
}
