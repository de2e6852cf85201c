//! Antialiased fills of arbitrary paths through tiny-skia coverage masks,
//! arranged so the coverage of a texel never depends on the paint target.
//!
//! tiny-skia clips a path that sticks out of its target by chopping its edges
//! at the boundary, which perturbs coverage near it; and translating a path by
//! the target offset rounds differently at every offset. Both would break
//! "scratch sub-rect == crop of full canvas". So a path is never rasterized in
//! target space. Instead, in a frame chosen from the path alone:
//! - a small path (bounds ≤ [`LOCAL_MAX_AREA`]) is rasterized whole into a
//!   reusable mask with its origin at the floor of its bounds (never clipped);
//! - a large path is rasterized per [`TILE`]-sized tile of a grid fixed to the
//!   canvas, and only for tiles that meet the visible region.
//!
//! The masks, and the buffers a path is moved into the mask's frame in, are
//! kept in [`MaskScratch`] and reused, so steady-state painting allocates
//! nothing here (tiny-skia's own transform would clone the path each fill).

use tiny_skia::{FillRule, Mask, Path, PathBuilder, Transform};

use super::irect::{IRect, offset, to_i32};

/// Tile side for large paths, texels.
pub(crate) const TILE: i32 = 128;
/// Largest path bounds (area, texels²) rasterized in one piece.
pub(crate) const LOCAL_MAX_AREA: i64 = 256 * 256;
/// Largest side of the local mask; tiny-skia tiles bigger masks internally,
/// which would clip.
const LOCAL_MAX_SIDE: i32 = 4096;
/// Most bytes the local mask keeps: a path of at most [`LOCAL_MAX_AREA`]
/// texels² and [`LOCAL_MAX_SIDE`] per side, with a 64-texel floor per side.
pub(crate) const LOCAL_MASK_MAX_BYTES: usize = LOCAL_MAX_SIDE as usize * 64;

/// Reusable coverage masks for path painting. Create one per UI and pass it to
/// every [`Painter`](super::Painter); it grows to the largest path seen, at
/// most 256 KiB for the local mask plus one 128 × 128 tile (16 KiB), and
/// keeps the antialiased edges of the last few rounded-box shapes, and texts
/// already blended over a flat background (an arena growing from 64 KiB to
/// at most 2 MiB as the UI's texts need).
#[derive(Default)]
pub struct MaskScratch {
    local: Option<Mask>,
    tile: Option<Mask>,
    /// Buffers of the last path moved into a mask's frame, for the next.
    moved: Option<PathBuilder>,
    /// The coverage of the last few small paths, by their path in the mask's
    /// frame: filling one again (a widget repainted, or moved by whole
    /// texels) reuses it instead of rasterizing, which is also what keeps a
    /// steady frame free of tiny-skia's allocations.
    held: [Option<Held>; HELD_PATHS],
    /// The entry the next new path replaces.
    next_held: usize,
    /// The edge coverage of the last few rounded-box shapes painted
    /// (at most 8 × 64 KiB, a button's is about 100 bytes).
    pub(crate) shapes: super::shape_cache::ShapeCache,
    /// Text colours blended over flat backgrounds, 1 KiB each, at most 4.
    pub(crate) flat: super::blend::FlatBlends,
    /// Whole texts blended over a flat background (one arena, 64 KiB to
    /// 2 MiB).
    pub(crate) flat_texts: super::flat_text::FlatTexts,
}

/// Small paths whose coverage [`MaskScratch`] keeps.
const HELD_PATHS: usize = 4;
/// Largest coverage kept per path, texels (4 KiB each).
const HELD_MAX_AREA: u32 = 64 * 64;

/// The coverage of one path, filled in a local mask's frame.
struct Held {
    path: Path,
    rule: FillRule,
    width: u32,
    height: u32,
    /// `width × height` coverage bytes, row by row.
    coverage: Vec<u8>,
}

impl std::fmt::Debug for MaskScratch {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("MaskScratch")
            .field(
                "local",
                &self.local.as_ref().map(|m| (m.width(), m.height())),
            )
            .field("tile", &self.tile.is_some())
            .finish()
    }
}

impl MaskScratch {
    /// Empty scratch; masks are allocated on first use.
    pub fn new() -> Self {
        Self::default()
    }

    /// Bytes held: the masks (at most 256 KiB + 16 KiB) and the caches of
    /// shapes, flat tables and flat texts (see the crate docs' memory table).
    pub fn bytes(&self) -> usize {
        let size = |m: &Option<Mask>| m.as_ref().map_or(0, |m| m.data().len());
        let held: usize = self
            .held
            .iter()
            .flatten()
            .map(|h| h.coverage.capacity())
            .sum();
        size(&self.local)
            + size(&self.tile)
            + held
            + self.shapes.bytes()
            + self.flat.bytes()
            + self.flat_texts.bytes()
    }

    /// Fills `path` mapped by `transform` into `mask` (antialiased). The
    /// path is mapped here, into reused buffers, and filled untransformed:
    /// the same points and bounds tiny-skia's own transform computes, so the
    /// same coverage, without its clone of the path on every fill.
    fn fill_into(
        mask: &mut Mask,
        moved: &mut Option<PathBuilder>,
        path: &Path,
        rule: FillRule,
        transform: Transform,
    ) {
        let Some(mapped) = Self::map_into(moved, path, transform) else {
            return;
        };
        mask.fill_path(&mapped, rule, true, Transform::identity());
        // Keep the buffers of ordinary paths only: one huge outline must not
        // pin its memory for the UI's lifetime.
        if mapped.len() <= MOVED_KEEP_POINTS {
            *moved = Some(mapped.clear());
        }
    }

    /// `path` mapped by `transform`, built in the buffers of `moved`.
    fn map_into(
        moved: &mut Option<PathBuilder>,
        path: &Path,
        transform: Transform,
    ) -> Option<Path> {
        let mut pb = moved.take().unwrap_or_default();
        pb.clear();
        pb.push_path(path);
        pb.finish().and_then(|p| p.transform(transform))
    }

    /// Keeps `path`'s buffers for the next path moved into a mask's frame,
    /// unless it is huge: one huge outline must not pin its memory for the
    /// UI's lifetime.
    fn recycle(moved: &mut Option<PathBuilder>, path: Path) {
        if path.len() <= MOVED_KEEP_POINTS {
            *moved = Some(path.clear());
        }
    }
}

/// Paths of up to this many segments leave their buffers in [`MaskScratch`]
/// (some tens of KiB of points and verbs).
const MOVED_KEEP_POINTS: usize = 4096;

fn clear_block(mask: &mut Mask, w: u32, h: u32) {
    let stride = mask.width() as usize;
    let data = mask.data_mut();
    for row in 0..h as usize {
        let start = row * stride;
        if let Some(s) = data.get_mut(start..start + w as usize) {
            s.fill(0);
        }
    }
}

/// Rasterizes `path` (canvas texel coordinates) and calls
/// `blit(x, y, coverage_row)` for each visible run: `coverage_row[i]` is the
/// coverage of canvas texel `(x + i, y)`. Only texels inside `region` are passed.
pub(crate) fn fill_path(
    masks: &mut MaskScratch,
    path: &Path,
    rule: FillRule,
    region: IRect,
    blit: &mut dyn FnMut(i32, i32, &[u8]),
) {
    fill_path_transformed(masks, path, Transform::identity(), rule, region, blit);
}

/// [`fill_path`] of `path` mapped by `transform` into canvas texels (e.g. a
/// glyph outline in font units placed on a curve). The mask frame is chosen
/// from the transformed bounds, which depend on the path and the transform
/// only, so the coverage is as translation-exact as an untransformed fill.
pub(crate) fn fill_path_transformed(
    masks: &mut MaskScratch,
    path: &Path,
    transform: Transform,
    rule: FillRule,
    region: IRect,
    blit: &mut dyn FnMut(i32, i32, &[u8]),
) {
    let Some(b) = path.bounds().transform(transform) else {
        return;
    };
    if !(b.left().is_finite()
        && b.top().is_finite()
        && b.right().is_finite()
        && b.bottom().is_finite())
    {
        return;
    }
    let fx = to_i32(b.left().floor());
    let fy = to_i32(b.top().floor());
    // One texel of margin: the translated bounds must stay inside the mask even
    // if the subtraction rounds up.
    // Saturating: `to_i32` clamps to ±2³⁰, so a glyph scaled or placed
    // absurdly far spans up to 2³¹ texels, one past i32.
    let w = to_i32(b.right().ceil())
        .saturating_sub(fx)
        .saturating_add(1);
    let h = to_i32(b.bottom().ceil())
        .saturating_sub(fy)
        .saturating_add(1);
    let bounds = IRect::new(fx, fy, fx.saturating_add(w), fy.saturating_add(h));
    let visible = bounds.intersect(&region);
    if visible.is_empty() {
        return;
    }
    if i64::from(w) * i64::from(h) <= LOCAL_MAX_AREA && w <= LOCAL_MAX_SIDE && h <= LOCAL_MAX_SIDE {
        // Both are at least 1 (the ceiling of the right edge is not left of
        // the floor of the left one), so this never returns.
        let (Ok(w), Ok(h)) = (u32::try_from(w), u32::try_from(h)) else {
            return;
        };
        let need_new = match &masks.local {
            Some(m) => m.width() < w || m.height() < h,
            None => true,
        };
        if need_new {
            let (cw, ch) = masks
                .local
                .as_ref()
                .map_or((0, 0), |m| (m.width(), m.height()));
            let (mut nw, mut nh) = (cw.max(w).max(64), ch.max(h).max(64));
            // A wide path then a tall one would grow the mask to the
            // product of both extents (up to 4096² bytes); start from this
            // path's own size instead, which keeps it within LOCAL_MASK_MAX_BYTES.
            if nw as usize * nh as usize > LOCAL_MASK_MAX_BYTES {
                (nw, nh) = (w.max(64), h.max(64));
            }
            masks.local = Mask::new(nw, nh);
        }
        let to_mask = transform.post_translate(-(fx as f32), -(fy as f32));
        let Some(mapped) = MaskScratch::map_into(&mut masks.moved, path, to_mask) else {
            return;
        };
        let hit = masks
            .held
            .iter()
            .flatten()
            .find(|e| e.path == mapped && e.rule == rule && (e.width, e.height) == (w, h));
        if let Some(e) = hit {
            blit_coverage(&e.coverage, w as usize, fx, fy, visible, blit);
            MaskScratch::recycle(&mut masks.moved, mapped);
            return;
        }
        let Some(mask) = masks.local.as_mut() else {
            return;
        };
        clear_block(mask, w, h);
        mask.fill_path(&mapped, rule, true, Transform::identity());
        if w * h <= HELD_MAX_AREA && mapped.len() <= MOVED_KEEP_POINTS {
            let slot = &mut masks.held[masks.next_held];
            masks.next_held = (masks.next_held + 1) % HELD_PATHS;
            let mut coverage = Vec::new();
            if let Some(old) = slot.take() {
                MaskScratch::recycle(&mut masks.moved, old.path);
                coverage = old.coverage;
            }
            coverage.clear();
            let stride = mask.width() as usize;
            for row in mask.data().chunks(stride).take(h as usize) {
                coverage.extend_from_slice(&row[..w as usize]);
            }
            *slot = Some(Held {
                path: mapped,
                rule,
                width: w,
                height: h,
                coverage,
            });
        } else {
            MaskScratch::recycle(&mut masks.moved, mapped);
        }
        blit_mask(mask, fx, fy, visible, blit);
    } else {
        if masks.tile.is_none() {
            masks.tile = Mask::new(TILE as u32, TILE as u32);
        }
        let Some(mask) = masks.tile.as_mut() else {
            return;
        };
        let tx0 = visible.x0.div_euclid(TILE);
        let ty0 = visible.y0.div_euclid(TILE);
        let tx1 = (visible.x1 - 1).div_euclid(TILE);
        let ty1 = (visible.y1 - 1).div_euclid(TILE);
        for ty in ty0..=ty1 {
            for tx in tx0..=tx1 {
                let (ox, oy) = (tx * TILE, ty * TILE);
                let tile = IRect::new(ox, oy, ox + TILE, oy + TILE);
                let vis = tile.intersect(&visible);
                if vis.is_empty() {
                    continue;
                }
                mask.clear();
                MaskScratch::fill_into(
                    mask,
                    &mut masks.moved,
                    path,
                    rule,
                    transform.post_translate(-(ox as f32), -(oy as f32)),
                );
                blit_mask(mask, ox, oy, vis, blit);
            }
        }
    }
}

fn blit_mask(mask: &Mask, ox: i32, oy: i32, vis: IRect, blit: &mut dyn FnMut(i32, i32, &[u8])) {
    blit_coverage(mask.data(), mask.width() as usize, ox, oy, vis, blit);
}

/// Calls `blit` for the rows of `vis` of coverage `data` (rows of `stride`
/// bytes) placed at `(ox, oy)`.
fn blit_coverage(
    data: &[u8],
    stride: usize,
    ox: i32,
    oy: i32,
    vis: IRect,
    blit: &mut dyn FnMut(i32, i32, &[u8]),
) {
    for y in vis.y0..vis.y1 {
        // `vis` lies inside the mask placed at `(ox, oy)`.
        let row = offset(oy, y) * stride;
        let a = row + offset(ox, vis.x0);
        let b = row + offset(ox, vis.x1);
        if let Some(cov) = data.get(a..b) {
            blit(vis.x0, y, cov);
        }
    }
}
