//! The segment tree: control-point boxes over a spline's segments, the
//! culling structure of nearest-point queries.

use glam::DVec3;

use super::bezier::CubicBezier;

/// Control-point boxes over ranges of consecutive segments: level 0 holds
/// one box per segment, level `k + 1` the union of pairs of level `k`, up to
/// a single root. Consecutive segments are close in space, so this implicit
/// tree culls like a bounding volume hierarchy at no build cost.
#[derive(Clone, Debug)]
pub(crate) struct SegmentTree {
    pub(crate) levels: Vec<Vec<(DVec3, DVec3)>>,
}

impl SegmentTree {
    pub(crate) fn new(segments: &[CubicBezier<DVec3>]) -> Self {
        let mut levels = vec![
            segments
                .iter()
                .map(CubicBezier::control_bounds)
                .collect::<Vec<_>>(),
        ];
        while levels[levels.len() - 1].len() > 1 {
            let below = &levels[levels.len() - 1];
            let up = below
                .chunks(2)
                .map(|c| {
                    c.iter()
                        .fold((c[0].0, c[0].1), |(lo, hi), b| (lo.min(b.0), hi.max(b.1)))
                })
                .collect();
            levels.push(up);
        }
        Self { levels }
    }
}
