//! Why a road could not be laid.

use std::fmt;

use crate::surface::MeshError;

/// Why a road, its mesh or its terrain edit could not be built.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum RoadError {
    /// A width key is zero, negative or non-finite, keys are missing or their
    /// distances are not ascending; or ([`Road::new`](super::Road::new)) the
    /// width is below 1e-5 of the coordinates' size, too narrow for f32.
    BadWidth,
    /// A style field (named) is NaN, infinite or out of its range.
    BadStyle(&'static str),
    /// Part of the road (at this distance along it, world units) lies outside
    /// the terrain ([`Terrain::contains`](crate::terrain::Terrain::contains)).
    OutsideTerrain {
        /// Arc length of the first offending cross-section.
        distance: f32,
    },
    /// The terrain returned a NaN or infinite height under the road.
    NonFiniteTerrain,
    /// The road mesh would exceed [`MAX_ROAD_VERTICES`](super::MAX_ROAD_VERTICES),
    /// or its texture coordinate v or its heights (terrain plus
    /// [`lift`](super::RoadStyle::lift)) would overflow f32.
    TooLarge,
    /// The mesh could not be turned into a ray-castable surface.
    Mesh(MeshError),
}

impl fmt::Display for RoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::BadWidth => write!(
                f,
                "road width must be positive and finite, keyed at ascending distances"
            ),
            Self::BadStyle(field) => write!(f, "road style field `{field}` is out of range"),
            Self::OutsideTerrain { distance } => {
                write!(f, "road leaves the terrain {distance} units along")
            }
            Self::NonFiniteTerrain => write!(f, "terrain height under the road is not finite"),
            Self::TooLarge => write!(f, "road mesh exceeds the vertex limit"),
            Self::Mesh(e) => write!(f, "road surface: {e}"),
        }
    }
}

impl std::error::Error for RoadError {}
