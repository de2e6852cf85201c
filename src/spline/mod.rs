//! Cubic splines: Bezier segments, interpolating and editing constructions,
//! evaluation by parameter and by arc length, nearest point, closest
//! approach to a ray, curvature, rotation-minimising frames, flattening and
//! closed-outline containment.
//!
//! # What this module owns, and what it never does
//!
//! It owns the curve mathematics only. It knows nothing of widgets, terrain,
//! text or rendering: text along a curve (in `render`) and roads (on
//! terrain) are built on top of it, and a widget's hit shape can be a closed
//! [`Spline<Vec2>`](Spline) through [`Spline::contains`]. It depends on glam
//! alone.
//!
//! # Units and spaces
//!
//! A spline has the units and space of its points: `Spline<Vec2>` in
//! texture space (texels, origin top-left, y down), `Spline<Vec3>` in world
//! space (world units, right-handed). Lengths, distances and curvatures
//! (1 / units) follow. Angles (frame roll) are radians.
//!
//! # Parameter conventions
//!
//! Every construction produces a [`Spline`] of cubic Bezier segments
//! ([`CubicBezier`], the seed paper's eq. 9, with its corrected derivatives).
//! The global parameter `t` runs over `[0, n]` for `n` segments, segment `i`
//! covering `[i, i + 1]`; for interpolating constructions point `i` sits at
//! `t = i`. Derivatives are with respect to `t`. Arc length `s` runs over
//! `[0, length]`. Open curves clamp `t` and `s`, closed curves wrap them.
//!
//! | construction | continuity at joints |
//! |---|---|
//! | [`Spline::natural`], [`Spline::clamped`], [`Spline::closed`] | C2 |
//! | [`Spline::catmull_rom`] [`CatmullRom::Uniform`] | C1 |
//! | [`Spline::catmull_rom`] [`CatmullRom::Centripetal`] | G1 |
//! | [`Spline::hermite`] | C1 |
//! | [`Spline::bezier_path`] | per knot: C0 / G1 / C1 / G1 ([`TangentMode`]) |
//! | [`Spline::from_segments`] | C0 (as given) |
//!
//! # Precision and bad input
//!
//! The API is f32; control points are stored in f32 and every computation
//! on them (arc length, inversion, nearest point, frames) runs in f64 on the
//! exact same values. Constructors reject NaN / infinite input
//! ([`SplineError::NonFinite`]) and input whose derived control points or
//! length overflow f32 ([`SplineError::OutOfRange`]); they merge consecutive
//! coincident points where they interpolate points. Queries never fail and
//! never panic: NaN parameters and distances mean 0, out-of-range ones clamp
//! or wrap, and finite queries on a built spline never return NaN.

mod arc_length;
mod arc_table;
mod bezier;
mod bezier_path;
mod catmull_rom;
mod curvature;
mod curve;
mod error;
mod flatten;
mod frames;
mod hermite;
mod input;
mod interpolate;
mod nearest;
mod point;
mod ray;
mod segment;
mod segment_tree;
mod winding;

pub use arc_length::{DistanceSamples, MAX_SAMPLES};
pub use bezier::CubicBezier;
pub use bezier_path::{BezierKnot, TangentMode};
pub use catmull_rom::CatmullRom;
pub use curve::{Closure, Spline};
pub use error::SplineError;
pub use flatten::MAX_CHORDS_PER_SEGMENT;
pub use frames::Frame;
pub use nearest::Nearest;
pub use point::{BezierPoint, SplinePoint};
pub use ray::RayApproach;
