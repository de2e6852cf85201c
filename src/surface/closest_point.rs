//! The point of a triangle nearest to a point (Ericson, *Real-Time Collision
//! Detection* §5.1.5: Voronoi regions of the vertices, edges and face).

use glam::DVec3;
#[cfg(test)]
use glam::Vec3;

/// Barycentric weights `(wa, wb, wc)` of the point of triangle `a, b, c`
/// nearest to `p` (any space; weights sum to 1 and are ≥ 0). A degenerate
/// triangle answers for its nearest edge or vertex.
///
/// In f64: the region tests subtract products of dot products, which in
/// f32 cancel to the wrong sign on needles (an edge 1e-10 long beside one a
/// metre long) and send the answer to the wrong vertex.
#[cfg(test)]
pub(crate) fn closest_on_triangle(p: Vec3, a: Vec3, b: Vec3, c: Vec3) -> Vec3 {
    closest_on_triangle_f64(p.as_dvec3(), a.as_dvec3(), b.as_dvec3(), c.as_dvec3()).as_vec3()
}

/// [`closest_on_triangle`] on f64 points.
#[inline]
pub(crate) fn closest_on_triangle_f64(p: DVec3, a: DVec3, b: DVec3, c: DVec3) -> DVec3 {
    // A zero-length edge turns the region tests' products to 0 = 0 and
    // would end at a vertex: the triangle is a segment, measure its edges.
    if a == b || b == c || c == a {
        return nearest_edge(p, a, b, c);
    }
    let ab = b - a;
    let ac = c - a;
    let ap = p - a;
    let d1 = ab.dot(ap);
    let d2 = ac.dot(ap);
    if d1 <= 0.0 && d2 <= 0.0 {
        return DVec3::X;
    }
    let bp = p - b;
    let d3 = ab.dot(bp);
    let d4 = ac.dot(bp);
    if d3 >= 0.0 && d4 <= d3 {
        return DVec3::Y;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        let v = ratio(d1, d1 - d3);
        return DVec3::new(1.0 - v, v, 0.0);
    }
    let cp = p - c;
    let d5 = ab.dot(cp);
    let d6 = ac.dot(cp);
    if d6 >= 0.0 && d5 <= d6 {
        return DVec3::Z;
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        let w = ratio(d2, d2 - d6);
        return DVec3::new(1.0 - w, 0.0, w);
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        let w = ratio(d4 - d3, (d4 - d3) + (d5 - d6));
        return DVec3::new(0.0, 1.0 - w, w);
    }
    let sum = va + vb + vc;
    if !(sum > 0.0) || !sum.is_finite() {
        // Degenerate (collinear) corners: the nearest of the three edges.
        return nearest_edge(p, a, b, c);
    }
    let v = vb / sum;
    let w = vc / sum;
    DVec3::new(1.0 - v - w, v, w)
}

/// The weights `w` that [`closest_on_triangle_f64`] gave for a sliver
/// ([`is_sliver`]), or its nearest edge's where that is nearer: a needle
/// 1e-10 wide and thousands long makes the region tests subtract products
/// ~L⁴ to get areas ~(width·L)², so even in f64 the face weights can be off
/// by a part in 10⁵ of the length, while its edges are never more than its
/// width from the face. Out of line: slivers are rare, and the loop that
/// measures every other triangle stays small.
#[cold]
#[inline(never)]
pub(crate) fn refine_on_sliver(w: DVec3, p: DVec3, a: DVec3, b: DVec3, c: DVec3) -> DVec3 {
    let e = nearest_edge(p, a, b, c);
    let at = |w: DVec3| (a * w.x + b * w.y + c * w.z).distance_squared(p);
    if at(e) < at(w) { e } else { w }
}

/// Whether triangle `a, b, c` is a sliver: its doubled area squared is
/// below [`SLIVER`] of its longest edge's fourth power (a width under 1e-4
/// of its length).
pub(crate) fn is_sliver(a: DVec3, b: DVec3, c: DVec3) -> bool {
    let (ab, ac) = (b - a, c - a);
    let longest2 = ab
        .length_squared()
        .max(ac.length_squared())
        .max((c - b).length_squared());
    ab.cross(ac).length_squared() <= SLIVER * longest2 * longest2
}

/// See [`is_sliver`].
const SLIVER: f64 = 1e-8;

/// `n / d` clamped to `0..=1` (0 for a zero or non-finite quotient).
fn ratio(n: f64, d: f64) -> f64 {
    let r = n / d;
    if r.is_finite() {
        r.clamp(0.0, 1.0)
    } else {
        0.0
    }
}

fn nearest_edge(p: DVec3, a: DVec3, b: DVec3, c: DVec3) -> DVec3 {
    let on = |x: DVec3, y: DVec3| {
        let d = y - x;
        ratio((p - x).dot(d), d.length_squared())
    };
    let t_ab = on(a, b);
    let t_bc = on(b, c);
    let t_ca = on(c, a);
    let candidates = [
        (a.lerp(b, t_ab), DVec3::new(1.0 - t_ab, t_ab, 0.0)),
        (b.lerp(c, t_bc), DVec3::new(0.0, 1.0 - t_bc, t_bc)),
        (c.lerp(a, t_ca), DVec3::new(t_ca, 0.0, 1.0 - t_ca)),
    ];
    let mut best = candidates[0];
    for cand in &candidates[1..] {
        if cand.0.distance_squared(p) < best.0.distance_squared(p) {
            best = *cand;
        }
    }
    best.1
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A fuzz finding: a needle 1e-10 wide and 3437 long, a point on it a
    /// tenth of the way along. The region tests alone put the nearest point
    /// 0.07 away from it.
    #[test]
    fn a_point_on_a_needle_is_found_on_it() {
        let a = DVec3::new(2.9e-10, 4.4e-10, 3.0e-11);
        let b = DVec3::new(2.85e-10, 4.3e-10, 3_436.861_816_406_25);
        let c = DVec3::new(3.0e-10, 3.6e-10, 5.5e-11);
        let p = DVec3::new(3.0e-10, 4.0e-10, 331.278_35);
        assert!(is_sliver(a, b, c));
        let w = refine_on_sliver(closest_on_triangle_f64(p, a, b, c), p, a, b, c);
        let q = a * w.x + b * w.y + c * w.z;
        assert!(
            q.distance(p) < 1e-6,
            "nearest point {q} is {} away",
            q.distance(p)
        );
        assert!((w.x + w.y + w.z - 1.0).abs() < 1e-12 && w.min_element() >= 0.0);
    }

    /// Against dense sampling of the triangle.
    #[test]
    fn agrees_with_sampling() {
        let (a, b, c) = (
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(2.0, 0.1, 0.0),
            Vec3::new(0.3, 1.5, 0.4),
        );
        let mut s = 12345u32;
        let mut next = move || {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            (s as f32 / u32::MAX as f32) * 6.0 - 3.0
        };
        for _ in 0..200 {
            let p = Vec3::new(next(), next(), next());
            let w = closest_on_triangle(p, a, b, c);
            assert!((w.x + w.y + w.z - 1.0).abs() < 1e-5 && w.min_element() >= 0.0);
            let got = (a * w.x + b * w.y + c * w.z).distance(p);
            let n = 200;
            let mut best = f32::INFINITY;
            for i in 0..=n {
                for j in 0..=(n - i) {
                    let (u, v) = (i as f32 / n as f32, j as f32 / n as f32);
                    let q = a * (1.0 - u - v) + b * u + c * v;
                    best = best.min(q.distance(p));
                }
            }
            assert!(got <= best + 1e-5, "{got} vs sampled {best}");
            assert!(got >= best - 0.02, "{got} vs sampled {best}");
        }
    }

    /// A needle: an edge 1e-10 long beside one a unit long. f32 region
    /// tests picked the near vertex (distance 1) for a point by the far one.
    #[test]
    fn needles_find_their_far_end() {
        let (a, b, c) = (
            Vec3::new(3e-10, 4e-10, 5e-11),
            Vec3::new(2.8e-10, 4.1e-10, 6e-11),
            Vec3::new(3.2e-10, 3.95e-10, 1.0),
        );
        let p = Vec3::new(0.07, 0.0, 0.9975);
        let w = closest_on_triangle(p, a, b, c);
        let d = (a * w.x + b * w.y + c * w.z).distance(p);
        assert!(d < 0.071, "{d} ({w})");
    }

    #[test]
    fn degenerate_triangles_answer_for_an_edge() {
        let w = closest_on_triangle(
            Vec3::new(0.5, 1.0, 0.0),
            Vec3::ZERO,
            Vec3::X,
            Vec3::new(2.0, 0.0, 0.0),
        );
        let q = Vec3::X * w.y + Vec3::new(2.0, 0.0, 0.0) * w.z;
        assert!((q - Vec3::new(0.5, 0.0, 0.0)).length() < 1e-6, "{q}");
    }
}
