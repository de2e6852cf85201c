//! Rotation-minimising frames along a 3D spline by the double reflection
//! method (Wang, Jüttler, Zheng, Liu 2008, "Computation of rotation
//! minimizing frames"), with optional roll per knot (banking) and the twist
//! of a closed loop spread evenly along it.

use glam::{DQuat, DVec3, Vec3};

use super::curve::Spline;
use super::segment::Loc;

/// One frame along a spline: an orthonormal right-handed basis
/// (`binormal = tangent × normal`) at a point, in world space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    /// Arc length from the start, in world units.
    pub distance: f32,
    /// The point on the curve.
    pub position: Vec3,
    /// Unit direction of travel.
    pub tangent: Vec3,
    /// Unit normal: the transported "up" of the frame (rotation-minimising,
    /// then rolled).
    pub normal: Vec3,
    /// Unit `tangent × normal`.
    pub binormal: Vec3,
}

/// Propagation steps per segment (at least), whatever the output spacing:
/// double reflection is accurate to O(h⁴) per step, so this keeps the
/// transported normal well below 10⁻⁶ rad off for smooth curves.
const STEPS_PER_SEGMENT: f64 = 32.0;

/// Double reflection: transports normal `r0` from (x0, t0) to (x1, t1).
fn reflect_step(x0: DVec3, t0: DVec3, r0: DVec3, x1: DVec3, t1: DVec3) -> DVec3 {
    let v1 = x1 - x0;
    let c1 = v1.length_squared();
    let (rl, tl) = if c1 > 0.0 {
        (
            r0 - v1 * (2.0 / c1 * v1.dot(r0)),
            t0 - v1 * (2.0 / c1 * v1.dot(t0)),
        )
    } else {
        (r0, t0)
    };
    let v2 = t1 - tl;
    let c2 = v2.length_squared();
    let r1 = if c2 > 1e-30 {
        rl - v2 * (2.0 / c2 * v2.dot(rl))
    } else {
        rl
    };
    orthonormal(r1, t1)
}

/// `r` made perpendicular to the unit `t` and unit; a fallback axis when `r`
/// is (nearly) parallel to `t`.
fn orthonormal(r: DVec3, t: DVec3) -> DVec3 {
    for candidate in [r, DVec3::Y, DVec3::Z, DVec3::X] {
        let p = candidate - t * candidate.dot(t);
        let len = p.length();
        if len > 1e-6 * candidate.length() {
            return p / len;
        }
    }
    DVec3::Y
}

fn smoothstep(x: f64) -> f64 {
    x * x * (3.0 - 2.0 * x)
}

impl Spline<Vec3> {
    /// Rotation-minimising frames every `spacing` world units of arc length
    /// (the distances of [`samples_by_distance`](Spline::samples_by_distance):
    /// `0, spacing, …`, then the end), with the initial normal the world's +Y
    /// made perpendicular to the start tangent (+Z if the curve starts
    /// vertically). See [`frames_by_distance_from`](Self::frames_by_distance_from).
    pub fn frames_by_distance(&self, spacing: f32, roll: Option<&[f32]>) -> Vec<Frame> {
        self.frames_by_distance_from(spacing, Vec3::Y, roll)
    }

    /// Rotation-minimising frames with the initial normal `up` made
    /// perpendicular to the start tangent.
    ///
    /// The normal is carried along the curve with minimal rotation about the
    /// tangent (double reflection on an internal grid of at least 32 steps
    /// per segment), so unlike Frenet frames it never flips at inflections
    /// and is defined on straight stretches.
    ///
    /// **Closed loops:** transporting the normal once around a loop generally
    /// returns it twisted by some angle; that twist is spread linearly over
    /// the length so the last frame equals the first.
    ///
    /// **Roll (banking):** `roll[k]` is an angle in radians at knot `k`
    /// (parameter `t = k`), rotating normal and binormal about the tangent by
    /// the right-hand rule; it eases between knots with a smoothstep. Missing
    /// or non-finite entries count as 0; extra entries are ignored.
    ///
    /// A non-finite or zero `up`, or one along the start tangent, falls back
    /// to +Y, then +Z.
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "float → usize saturates (NaN → 0): the step count is clamped into 1..=2¹⁶ after it, the knot index is a parameter in 0..=segment count floored at 0; f64 → f32 rounds a distance in 0..=length, which is finite in f32"
    )]
    pub fn frames_by_distance_from(
        &self,
        spacing: f32,
        up: Vec3,
        roll: Option<&[f32]>,
    ) -> Vec<Frame> {
        let total = self.table.total();
        let n_seg = self.wide.len() as f64;
        let fine = total / (STEPS_PER_SEGMENT * n_seg);
        let samples: Vec<f64> = self
            .samples_by_distance(spacing)
            .map(|(s, _)| s as f64)
            .collect();
        let start = self.loc_at_distance(0.0);
        let mut x = self.wide[start.seg].position(start.x);
        let mut t = self.unit_tangent(start);
        let up = up.as_dvec3();
        let up = if up.is_finite() { up } else { DVec3::Y };
        let mut r = orthonormal(up, t);
        // (distance, parameter, position, tangent, transported normal)
        let mut raw: Vec<(f64, f64, DVec3, DVec3, DVec3)> = Vec::with_capacity(samples.len());
        raw.push((0.0, self.param_of(start), x, t, r));
        let end = Loc {
            seg: self.wide.len() - 1,
            x: 1.0,
        };
        let mut s_now = 0.0;
        for (k, &s_target) in samples.iter().enumerate().skip(1) {
            let last = k + 1 == samples.len();
            // The last sample is exactly the end.
            let s_target = if last { total } else { s_target.min(total) };
            let gap = s_target - s_now;
            let steps = if fine > 0.0 {
                ((gap / fine).ceil() as usize).clamp(1, 1 << 16)
            } else {
                1
            };
            let mut l = start;
            for j in 1..=steps {
                l = if last && j == steps {
                    end
                } else {
                    self.table
                        .locate(&self.wide, s_now + gap * j as f64 / steps as f64)
                };
                let x1 = self.wide[l.seg].position(l.x);
                let t1 = self.unit_tangent(l);
                r = reflect_step(x, t, r, x1, t1);
                x = x1;
                t = t1;
            }
            s_now = s_target;
            raw.push((s_target, self.param_of(l), x, t, r));
        }
        // Closed loop: spread the twist accumulated around it.
        let twist = if self.is_closed() && raw.len() > 1 && total > 0.0 {
            let (_, _, _, t_end, r_end) = raw[raw.len() - 1];
            let (_, _, _, t0, r0) = raw[0];
            let r_end = DQuat::from_rotation_arc(t_end, t0) * r_end;
            let angle = r_end.cross(r0).dot(t0).atan2(r_end.dot(r0));
            if angle.is_finite() { angle } else { 0.0 }
        } else {
            0.0
        };
        let knots = if self.is_closed() {
            self.wide.len()
        } else {
            self.wide.len() + 1
        };
        let roll_at = |param: f64| -> f64 {
            let Some(roll) = roll else { return 0.0 };
            let get = |k: usize| {
                let k = if self.is_closed() {
                    k % knots
                } else {
                    k.min(knots - 1)
                };
                roll.get(k)
                    .map_or(0.0, |&a| if a.is_finite() { a as f64 } else { 0.0 })
            };
            let k = param.floor().max(0.0) as usize;
            let f = smoothstep((param - k as f64).clamp(0.0, 1.0));
            get(k) * (1.0 - f) + get(k + 1) * f
        };
        raw.into_iter()
            .map(|(s, param, x, t, r)| {
                let angle = if total > 0.0 { twist * s / total } else { 0.0 } + roll_at(param);
                let q = DQuat::from_axis_angle(t, angle);
                let normal = orthonormal(q * r, t);
                let binormal = t.cross(normal);
                Frame {
                    distance: s as f32,
                    position: x.as_vec3(),
                    tangent: t.as_vec3(),
                    normal: normal.as_vec3(),
                    binormal: binormal.as_vec3(),
                }
            })
            .collect()
    }
}
