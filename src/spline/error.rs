//! Why a spline could not be built.

use std::fmt;

/// Why a spline constructor refused its input. Queries on a built spline
/// never fail (see the module docs for their no-op conventions).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum SplineError {
    /// Fewer points than the construction needs (2 for open curves, 3 distinct
    /// points for closed ones), counted after merging consecutive coincident
    /// points; or no segments at all.
    TooFewPoints,
    /// A point, tangent or control point is NaN or infinite.
    NonFinite,
    /// Parallel inputs (points and tangents, knots and modes) differ in length.
    LengthMismatch,
    /// The input is finite but so large that a derived control point or the
    /// curve's length overflows f32.
    OutOfRange,
    /// [`Spline::from_segments`](super::Spline::from_segments): a segment does
    /// not start where the previous one ends.
    Disconnected,
}

impl fmt::Display for SplineError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::TooFewPoints => {
                "spline needs at least two distinct points (three for a closed curve)"
            }
            Self::NonFinite => "spline input contains a NaN or infinite coordinate",
            Self::LengthMismatch => "spline inputs that go together have different lengths",
            Self::OutOfRange => {
                "spline input is so large that its control points or length overflow f32"
            }
            Self::Disconnected => "spline segment does not start where the previous one ends",
        })
    }
}

impl std::error::Error for SplineError {}
