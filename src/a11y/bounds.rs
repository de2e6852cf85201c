//! Node bounds: canvas texels in the tree, plus the conversions a host needs
//! to put them in window pixels — an affine for flat, screen-aligned UIs, or
//! the projection of a widget's rect through the surface (any curved mesh)
//! and the host's camera ([`panel_window_rect`], which the
//! [`Panel`](crate::Panel) helpers
//! [`accessibility_window_bounds`](crate::Panel::accessibility_window_bounds)
//! and [`fit_accessibility_transform`](crate::Panel::fit_accessibility_transform)
//! use).

use glam::{Affine2, Mat4, Vec2, Vec4};

use crate::geom::Rect;
use crate::surface::SurfacePoint;

/// Sample points per rect edge used by
/// [`Panel::accessibility_window_bounds`](crate::Panel::accessibility_window_bounds).
pub const EDGE_SAMPLES: u32 = 8;

/// Where canvas texels are seen in the world: implemented by
/// [`Panel`](crate::Panel) (through its effect warp, canvas mapping, surface
/// and transform), and by anything else a host shows a canvas on.
pub trait TexelToWorld {
    /// The surface point where canvas texel `texel` (texture space) is seen;
    /// `None` where the surface shows no such texel.
    fn texel_to_world(&self, texel: Vec2) -> Option<SurfacePoint>;
}

/// A texel rect as an AccessKit rect (same space, `f64`).
pub fn rect_to_accesskit(r: Rect) -> accesskit::Rect {
    accesskit::Rect::new(
        f64::from(r.min.x),
        f64::from(r.min.y),
        f64::from(r.max.x),
        f64::from(r.max.y),
    )
}

/// An AccessKit rect as a texel-space [`Rect`] (`f32`).
#[expect(
    clippy::cast_possible_truncation,
    reason = "f64 → f32 rounds to the nearest texel coordinate; beyond f32 it becomes ±inf, which the rect's users treat as any non-finite rect"
)]
pub fn rect_from_accesskit(r: accesskit::Rect) -> Rect {
    Rect::from_min_max(
        Vec2::new(r.x0 as f32, r.y0 as f32),
        Vec2::new(r.x1 as f32, r.y1 as f32),
    )
}

/// A glam affine (`x' = m·x + t`) as an AccessKit affine.
pub fn affine_to_accesskit(t: Affine2) -> accesskit::Affine {
    let m = t.matrix2;
    let d = t.translation;
    accesskit::Affine::new(
        [m.x_axis.x, m.x_axis.y, m.y_axis.x, m.y_axis.y, d.x, d.y].map(f64::from),
    )
}

/// Projects a world-space point to window pixels (origin top-left, y down)
/// with a host's `view_proj` (clip = view_proj · world, OpenGL or wgpu depth
/// conventions alike) and a viewport of `viewport` pixels. `None` behind the
/// camera or for non-finite results.
pub fn project_to_window(world: glam::Vec3, view_proj: Mat4, viewport: Vec2) -> Option<Vec2> {
    let clip: Vec4 = view_proj * world.extend(1.0);
    if clip.w.is_nan() || clip.w <= f32::EPSILON {
        return None;
    }
    let ndc = clip.truncate() / clip.w;
    let p = Vec2::new(
        (ndc.x * 0.5 + 0.5) * viewport.x,
        (0.5 - ndc.y * 0.5) * viewport.y,
    );
    p.is_finite().then_some(p)
}

/// Where a texel rect of a panel's canvas appears in the window, pixels: the
/// bounding box of `samples_per_edge` points along each edge of `rect` (and
/// its corners), each mapped texel → surface ([`TexelToWorld`]; for a
/// [`Panel`](crate::Panel) through its effect warp, UV mapping and
/// [`SurfaceRaycaster::locate`](crate::SurfaceRaycaster::locate)) → window. Sampling the border rather than the corners keeps a bulging
/// curved surface inside the box. Points the surface does not show or the
/// camera cannot see are skipped; `None` when none is left.
pub fn panel_window_rect(
    panel: &(impl TexelToWorld + ?Sized),
    rect: Rect,
    view_proj: Mat4,
    viewport: Vec2,
    samples_per_edge: u32,
) -> Option<Rect> {
    if !(rect.min.is_finite() && rect.max.is_finite()) || rect.is_empty() {
        return None;
    }
    let n = samples_per_edge.clamp(1, 1024);
    let corners = [
        rect.min,
        Vec2::new(rect.max.x, rect.min.y),
        rect.max,
        Vec2::new(rect.min.x, rect.max.y),
    ];
    // Points exactly on the max edge lie outside a half-open canvas; pull them
    // a hair inside so the surface lookup still finds them.
    let inside = |p: Vec2| p.min(rect.max - Vec2::splat(1e-3)).max(rect.min);
    let mut lo = Vec2::splat(f32::INFINITY);
    let mut hi = Vec2::splat(f32::NEG_INFINITY);
    for e in 0..4 {
        let (a, b) = (corners[e], corners[(e + 1) % 4]);
        for i in 0..n {
            let t = i as f32 / n as f32;
            let texel = inside(a.lerp(b, t));
            let Some(sp) = panel.texel_to_world(texel) else {
                continue;
            };
            if let Some(w) = project_to_window(sp.position, view_proj, viewport) {
                lo = lo.min(w);
                hi = hi.max(w);
            }
        }
    }
    (lo.x <= hi.x && lo.y <= hi.y).then(|| Rect::from_min_max(lo, hi))
}

/// Least-squares affine `dst ≈ A·src + t` over point pairs, in `f64`.
pub(crate) fn fit_affine(pairs: &[(Vec2, Vec2)]) -> Option<Affine2> {
    if pairs.len() < 3 {
        return None;
    }
    // Normal equations for [x y 1] · [a c e]^T = x' (and the same for y').
    let mut m = [[0.0f64; 3]; 3];
    let mut bx = [0.0f64; 3];
    let mut by = [0.0f64; 3];
    for (s, d) in pairs {
        let v = [f64::from(s.x), f64::from(s.y), 1.0];
        for r in 0..3 {
            for c in 0..3 {
                m[r][c] += v[r] * v[c];
            }
            bx[r] += v[r] * f64::from(d.x);
            by[r] += v[r] * f64::from(d.y);
        }
    }
    let inv = invert3(m)?;
    let solve = |b: [f64; 3]| {
        let mut out = [0.0; 3];
        for (r, o) in out.iter_mut().enumerate() {
            *o = (0..3).map(|c| inv[r][c] * b[c]).sum();
        }
        out
    };
    let (px, py) = (solve(bx), solve(by));
    #[expect(
        clippy::cast_possible_truncation,
        reason = "solved in f64 for accuracy, stored as f32; a coefficient beyond f32 becomes ±inf and is rejected by the is_finite check below"
    )]
    let t = Affine2::from_cols_array(&[
        px[0] as f32,
        py[0] as f32,
        px[1] as f32,
        py[1] as f32,
        px[2] as f32,
        py[2] as f32,
    ]);
    // A panel seen edge-on fits a map that collapses it to a line: no
    // inverse for a screen reader's hit test, so no transform.
    let [a, b, c, d] = t.matrix2.to_cols_array();
    let scale = a * a + b * b + c * c + d * d;
    let degenerate = (a * d - b * c).abs() <= 1e-6 * scale;
    (t.is_finite() && !degenerate).then_some(t)
}

fn invert3(m: [[f64; 3]; 3]) -> Option<[[f64; 3]; 3]> {
    let c = |r: usize, k: usize| {
        let (r1, r2) = ((r + 1) % 3, (r + 2) % 3);
        let (k1, k2) = ((k + 1) % 3, (k + 2) % 3);
        m[r1][k1] * m[r2][k2] - m[r1][k2] * m[r2][k1]
    };
    let det = m[0][0] * c(0, 0) + m[0][1] * c(0, 1) + m[0][2] * c(0, 2);
    let scale = m.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
    if !det.is_finite() || det.abs() <= 1e-12 * scale.powi(3).max(f64::MIN_POSITIVE) {
        return None;
    }
    let mut inv = [[0.0; 3]; 3];
    for (r, row) in inv.iter_mut().enumerate() {
        for (k, v) in row.iter_mut().enumerate() {
            // Adjugate: transpose of the cofactor matrix.
            *v = c(k, r) / det;
        }
    }
    Some(inv)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fit_recovers_an_exact_affine() {
        let truth = Affine2::from_cols_array(&[2.0, 0.5, -0.25, 1.5, 30.0, -7.0]);
        let pairs: Vec<_> = [
            (0.0, 0.0),
            (100.0, 0.0),
            (0.0, 50.0),
            (100.0, 50.0),
            (30.0, 20.0),
        ]
        .into_iter()
        .map(|(x, y)| {
            let s = Vec2::new(x, y);
            (s, truth.transform_point2(s))
        })
        .collect();
        let fit = fit_affine(&pairs).expect("well-posed");
        assert!(fit.abs_diff_eq(truth, 1e-3), "{fit:?}");
    }

    #[test]
    fn fit_rejects_collinear_points() {
        let pairs: Vec<_> = (0..5)
            .map(|i| (Vec2::splat(i as f32), Vec2::splat(i as f32)))
            .collect();
        assert!(fit_affine(&pairs).is_none());
    }

    #[test]
    fn fit_rejects_a_panel_seen_edge_on() {
        // Spread texels that all land on one window column (a panel seen
        // edge-on): the fit has no inverse.
        let pairs: Vec<_> = [(0.0, 0.0), (100.0, 0.0), (0.0, 50.0), (100.0, 50.0)]
            .into_iter()
            .map(|(x, y)| {
                (
                    Vec2::new(x, y),
                    Vec2::new(250.0 + 1e-7 * x, 100.0 + 0.8 * y),
                )
            })
            .collect();
        assert!(fit_affine(&pairs).is_none());
    }

    #[test]
    fn projection_behind_camera_is_none() {
        // A right-handed perspective looking down -z: clip.w = -z.
        let vp = Mat4::from_cols(
            Vec4::new(1.0, 0.0, 0.0, 0.0),
            Vec4::new(0.0, 1.0, 0.0, 0.0),
            Vec4::new(0.0, 0.0, -1.0, -1.0),
            Vec4::new(0.0, 0.0, -0.2, 0.0),
        );
        assert!(
            project_to_window(glam::Vec3::new(0.0, 0.0, 5.0), vp, Vec2::splat(100.0)).is_none()
        );
        let c = project_to_window(glam::Vec3::new(0.0, 0.0, -5.0), vp, Vec2::splat(100.0));
        assert_eq!(c, Some(Vec2::splat(50.0)));
    }
}
