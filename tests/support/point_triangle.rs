//! The distance from a point to a triangle, computed the long way (the
//! plane's foot point when it falls inside, from a 2 × 2 solve, else the
//! nearest of the three edges), in f64, with the solve's origin at the
//! corner opposite the longest edge: the brute-force oracle that the
//! nearest-point queries (`SurfaceRaycaster::project`) are checked and
//! measured against. Independent of the library's own closest-point code.

use diegetic::glam::DVec3;

/// Distance from `p` to the triangle `a, b, c` (any units).
pub fn point_triangle_distance(p: DVec3, a: DVec3, b: DVec3, c: DVec3) -> f64 {
    let seg = |x: DVec3, y: DVec3| {
        let d = y - x;
        let l = d.length_squared();
        let t = if l > 0.0 {
            ((p - x).dot(d) / l).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (x + d * t).distance(p)
    };
    let edges = seg(a, b).min(seg(b, c)).min(seg(c, a));
    // The two edges at the corner opposite the longest are the shortest
    // and the least parallel: from a needle's sharp corner the Gram
    // determinant cancels (edges 7 km long, 2 cm apart: a part in 1e11)
    // and a foot point well inside tests as outside.
    let (ab, bc, ca) = (
        a.distance_squared(b),
        b.distance_squared(c),
        c.distance_squared(a),
    );
    let (o, x, y) = if ab >= bc && ab >= ca {
        (c, a, b)
    } else if bc >= ca {
        (a, b, c)
    } else {
        (b, c, a)
    };
    let (e1, e2, r) = (x - o, y - o, p - o);
    let (g11, g12, g22) = (e1.dot(e1), e1.dot(e2), e2.dot(e2));
    let det = g11 * g22 - g12 * g12;
    if det > 0.0 {
        let (r1, r2) = (r.dot(e1), r.dot(e2));
        let u = (g22 * r1 - g12 * r2) / det;
        let v = (g11 * r2 - g12 * r1) / det;
        if u >= 0.0 && v >= 0.0 && u + v <= 1.0 {
            return (e1 * u + e2 * v).distance(r).min(edges);
        }
    }
    edges
}
