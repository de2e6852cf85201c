//! Rays at the border of the UV region: just inside it (must hit), on it and
//! just past it (a miss or a consistent hit).

use glam::{Vec2, Vec3};

use super::frame::{Frame, facing_normal};
use super::{Kit, Property, point_finite, show_ray};
use crate::surface::Ray;

impl Kit<'_> {
    /// Points on the border of the UV region, just inside and just past it.
    pub(super) fn edges(&mut self) {
        let (lo, hi) = (self.o.uv_min, self.o.uv_max);
        let span = hi - lo;
        let per_edge = (self.o.samples / 8).clamp(2, 16);
        let mut border = vec![lo, Vec2::new(hi.x, lo.y), Vec2::new(lo.x, hi.y), hi];
        for _ in 0..per_edge {
            let (s, t) = (self.rng.range(0.0, 1.0), self.rng.range(0.0, 1.0));
            border.push(Vec2::new(lo.x + span.x * s, lo.y));
            border.push(Vec2::new(lo.x + span.x * t, hi.y));
            border.push(Vec2::new(lo.x, lo.y + span.y * s));
            border.push(Vec2::new(hi.x, lo.y + span.y * t));
        }
        for uv in border {
            // Inward: towards the region's centre, per axis on the border.
            let inward = Vec2::new(
                inward_sign(uv.x, lo.x, hi.x) * span.x,
                inward_sign(uv.y, lo.y, hi.y) * span.y,
            );
            let inside = uv + inward * 1e-3;
            self.edge_ray(inside, true);
            self.edge_ray(uv, false);
        }
    }

    /// A front ray at the located point of `uv`; `must_hit` for points just
    /// inside the border. Also a ray at a point just past the border, on the
    /// tangent plane, which must miss or hit consistently. UVs the surface
    /// does not carry (`locate` says `None`, as at a UV sphere's degenerate
    /// poles) are skipped, as in the samples.
    fn edge_ray(&mut self, uv: Vec2, must_hit: bool) {
        let Some(p) = self.locate(uv) else {
            return;
        };
        if !point_finite(&p) {
            return;
        }
        let Some(frame) = self.frame(uv, &p, false) else {
            return;
        };
        let Some(normal) = facing_normal(&p, &frame) else {
            return;
        };
        let reach = self.o.approach * frame.size;
        let camera = p.position + normal * reach;
        let ray = Ray::new(camera, p.position - camera);
        let expected = reach;
        let slack = self.o.position_tolerance * frame.size;
        match self.cast(&ray) {
            None if must_hit => self.report.fail(Property::Edge, || {
                format!(
                    "{} aimed at uv {uv:?}, just inside the border, missed",
                    show_ray(&ray)
                )
            }),
            None => {}
            Some(h) if self.consistent([Property::Edge; 2], &ray, &h, &frame, 1.0) => {
                let aimed_at = (h.distance - expected).abs() <= slack;
                let uv_err = (h.uv - uv).abs().max_element();
                if aimed_at && !(uv_err <= self.o.uv_tolerance) && !self.on_seam(&h, &frame) {
                    self.report.fail(Property::Edge, || {
                        format!(
                            "{} aimed at border uv {uv:?} came back with uv {:?}",
                            show_ray(&ray),
                            h.uv
                        )
                    });
                } else if !aimed_at {
                    self.cross_check(Property::Edge, &ray, &h, &frame);
                }
            }
            Some(_) => {}
        }
        if must_hit {
            return;
        }
        // Past the border: step off along the outward tangent.
        let (lo, hi) = (self.o.uv_min, self.o.uv_max);
        let du = Frame::first(&frame.du).unwrap_or(Vec3::ZERO);
        let dv = Frame::first(&frame.dv).unwrap_or(Vec3::ZERO);
        let out = du * -inward_sign(uv.x, lo.x, hi.x) + dv * -inward_sign(uv.y, lo.y, hi.y);
        let beyond = p.position + out * 0.05;
        let ray = Ray::new(beyond + normal * reach, -normal);
        if let Some(h) = self.cast(&ray)
            && self.consistent([Property::Edge; 2], &ray, &h, &frame, 1.0)
        {
            self.cross_check(Property::Edge, &ray, &h, &frame);
        }
    }
}

/// +1 on the low border, −1 on the high one, 0 in between.
fn inward_sign(x: f32, lo: f32, hi: f32) -> f32 {
    if x <= lo {
        1.0
    } else if x >= hi {
        -1.0
    } else {
        0.0
    }
}
