//! The UV warp: the one place that decides which canvas point the eye sees at
//! a displayed point. The CPU reference, the WGSL shader and input mapping all
//! go through this math.
//!
//! Spaces: **displayed UV** is the tube face (the UV of the effect's output
//! image, which is the UV a ray hits on the mesh), `(0,0)` top-left;
//! **canvas UV** is the UI canvas, `(0,0)` top-left, `(1,1)` bottom-right.

use glam::Vec2;

use super::frame::CrtFrame;
use super::noise::{SALT_BANDS, hash3, pcg, unit_f32};

/// The intermediate points of one warp, all in canvas UV.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Warped {
    /// After curvature only: drives stripes and the vignette, which live on the tube.
    pub curved: Vec2,
    /// After curvature and band displacement.
    pub displaced: Vec2,
    /// The point that is sampled: `displaced`, snapped to a pixel-block centre.
    pub source: Vec2,
}

impl CrtFrame {
    /// The canvas UV shown at `displayed_uv` (tube face, `0..1`), or `None`
    /// where the tube shows its black border (outside the curved picture, or
    /// where a band was shifted past the picture's side). The picture's edge
    /// counts as on it: with [`Crt::off`](crate::effects::Crt::off) this is
    /// the identity on the whole `0..=1` square.
    ///
    /// Applies, in order: barrel curvature, the sideways shift of the
    /// displacement band containing `displayed_uv.y`, and snapping to the
    /// centre of the pixelation block (the block's colour is the colour of its
    /// centre, so a click anywhere on a block lands on that centre).
    pub fn warp(&self, displayed_uv: Vec2) -> Option<Vec2> {
        self.warp_parts(displayed_uv).map(|w| w.source)
    }

    /// A displayed UV at which the continuous part of the warp (curvature and
    /// displacement, not pixel snapping) shows `canvas_uv`, found by iteration.
    /// `None` if no such point is on the tube (e.g. the point is shifted off
    /// screen, or falls in the border). Useful to aim rays at what the user sees.
    pub fn unwarp(&self, canvas_uv: Vec2) -> Option<Vec2> {
        if !canvas_uv.is_finite() {
            return None;
        }
        let mut d = canvas_uv;
        for _ in 0..8 {
            let shift = self.band_shift(d.y);
            let target = Vec2::new(canvas_uv.x - shift, canvas_uv.y);
            let next = self.uncurve(target);
            if next == d {
                break;
            }
            d = next;
        }
        let inside = (0.0..=1.0).contains(&d.x) && (0.0..=1.0).contains(&d.y);
        let w = self.warp_parts(d)?;
        let close = (w.displaced - canvas_uv).abs().max_element() < 1e-4;
        (inside && close).then_some(d)
    }

    /// The full warp with its intermediate points; `None` on the black border.
    /// Keep the operation order in sync with `fn warp` in `crt_math.wgsl`.
    pub(crate) fn warp_parts(&self, d: Vec2) -> Option<Warped> {
        self.warp_parts_shifted(d, self.band_shift(d.y))
    }

    /// [`Self::warp_parts`] with the displacement band's shift at `d.y`
    /// given (`shift == self.band_shift(d.y)`). The CPU reference's row
    /// kernel (`kernel.rs`) computes the same, eight pixels at a time, with
    /// the shift taken once a row: keep the operation order of both in sync.
    pub(crate) fn warp_parts_shifted(&self, d: Vec2, shift: f32) -> Option<Warped> {
        if !d.is_finite() {
            return None;
        }
        let k = self.curvature;
        let qx = d.x * 2.0 - 1.0;
        let qy = d.y * 2.0 - 1.0;
        let s = 1.0 + k * (qx * qx + qy * qy);
        let cx = qx * s * 0.5 + 0.5;
        let cy = qy * s * 0.5 + 0.5;
        // Written as "inside" tests so a NaN (a huge `d` overflows `s`, and
        // `0 * inf` is NaN when the curvature is 0) counts as the border.
        // The picture's edge itself is on it (with no curvature the warp is
        // the identity up to the edge texels); its rim mask shades it black.
        let on_picture = edge_distance(cx, cy) >= 0.0;
        if !on_picture {
            return None;
        }
        let px = cx + shift;
        let on_picture = edge_distance(px, cy) >= 0.0;
        if !on_picture {
            return None;
        }
        let (sx, sy) = if self.block > 0.0 {
            (
                self.snap(px, self.canvas.x, self.inv_canvas.x),
                self.snap(cy, self.canvas.y, self.inv_canvas.y),
            )
        } else {
            (px, cy)
        };
        Some(Warped {
            curved: Vec2::new(cx, cy),
            displaced: Vec2::new(px, cy),
            source: Vec2::new(sx, sy),
        })
    }

    /// Sideways shift (canvas UV) of the displacement band at displayed `v`.
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "clamped into 0..band_count (at most 4096, see `CrtFrame::new`) first; NaN saturates to band 0"
    )]
    pub(crate) fn band_shift(&self, v: f32) -> f32 {
        if self.band_count <= 0.0 {
            return 0.0;
        }
        let band = (v * self.band_count)
            .floor()
            .clamp(0.0, self.band_count - 1.0) as u32;
        let h = hash3(band, self.disp_epoch, self.seed ^ SALT_BANDS);
        if unit_f32(h) < self.disp_probability {
            self.disp_amplitude * (unit_f32(pcg(h)) * 2.0 - 1.0)
        } else {
            0.0
        }
    }

    /// Canvas UV `u` along an axis of `size` texels, snapped to the centre of
    /// its pixel block and kept on the canvas's outermost texel centres.
    fn snap(&self, u: f32, size: f32, inv_size: f32) -> f32 {
        let t = ((u * size * self.inv_block).floor() + 0.5) * self.block;
        t.clamp(0.5, size - 0.5) * inv_size
    }

    /// Inverse of the barrel curvature: the displayed UV whose curved point is `c`.
    fn uncurve(&self, c: Vec2) -> Vec2 {
        let p = c * 2.0 - Vec2::ONE;
        let k = self.curvature;
        let len = p.length();
        if k <= 0.0 || len == 0.0 {
            return c;
        }
        // Solve r (1 + k r²) = len for r by Newton; the left side is increasing.
        let mut r = len;
        for _ in 0..16 {
            let f = r * (1.0 + k * r * r) - len;
            let df = 1.0 + 3.0 * k * r * r;
            r -= f / df;
        }
        p * (r / len) * 0.5 + Vec2::splat(0.5)
    }
}

/// Distance of a canvas UV point to the nearest picture edge, in UV
/// (negative outside the picture).
pub(crate) fn edge_distance(x: f32, y: f32) -> f32 {
    x.min(1.0 - x).min(y.min(1.0 - y))
}
