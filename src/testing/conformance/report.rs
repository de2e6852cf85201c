//! What [`check_raycaster`](super::check_raycaster) found: the properties a
//! raycaster failed, each with one example input and what it breaks.

use std::fmt;

/// One property of the [`SurfaceRaycaster`](crate::SurfaceRaycaster)
/// contract that [`check_raycaster`](super::check_raycaster) checks.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Property {
    /// A call to `cast` or `locate` panicked.
    Panic,
    /// `locate` answered `None` for every sampled UV (not implemented, or the
    /// UV region in [`CheckOptions`](super::CheckOptions) is wrong).
    LocateMissing,
    /// `locate(uv)` reported a UV other than the one asked for.
    LocateUv,
    /// A hit or located point holds NaN or infinite values.
    NonFinite,
    /// A ray aimed at a located point from the front missed it: it hit
    /// nothing, or something farther away.
    CastMissed,
    /// A ray aimed at a located point came back with another UV or position
    /// (wrong barycentrics, flipped v, UVs of the wrong triangle), or a hit's
    /// UV locates somewhere else.
    RoundTrip,
    /// `distance` is not the world distance along the ray's unit direction:
    /// `ray.at(distance) != position`, or it is negative.
    Distance,
    /// `dpdu` does not match finite differences of `locate` along u.
    Dpdu,
    /// `dpdv` does not match finite differences of `locate` along v.
    Dpdv,
    /// The normal is not unit length.
    NormalUnit,
    /// The normal is not perpendicular to the surface (its tangent frame).
    NormalPerpendicular,
    /// The normal is on the side from which the UVs read mirrored
    /// (`normal · (dpdv × dpdu) < 0`), against
    /// [`SurfacePoint::normal`](crate::SurfacePoint::normal)'s convention.
    Orientation,
    /// `front_face` disagrees with the ray travelling against `normal`.
    FrontFace,
    /// An invalid ray (NaN, infinite, zero direction) hit, or a non-finite
    /// UV was located.
    InvalidInput,
    /// A ray grazing the surface, or running in its tangent plane, gave an
    /// inconsistent hit.
    Grazing,
    /// A ray at a located point just inside the border of the UV region
    /// missed it, or a ray at or just past the border gave an inconsistent hit.
    Edge,
    /// `project` (when implemented: it answered at least once) of a point
    /// just in front of a located point did not return that point, its
    /// distance, and `front_face`; or it answered for bad input.
    Project,
}

impl Property {
    /// A short stable name (`"round_trip"`, `"dpdu"`, …).
    pub fn name(self) -> &'static str {
        match self {
            Self::Panic => "panic",
            Self::LocateMissing => "locate_missing",
            Self::LocateUv => "locate_uv",
            Self::NonFinite => "non_finite",
            Self::CastMissed => "cast_missed",
            Self::RoundTrip => "round_trip",
            Self::Distance => "distance",
            Self::Dpdu => "dpdu",
            Self::Dpdv => "dpdv",
            Self::NormalUnit => "normal_unit",
            Self::NormalPerpendicular => "normal_perpendicular",
            Self::Orientation => "orientation",
            Self::FrontFace => "front_face",
            Self::InvalidInput => "invalid_input",
            Self::Grazing => "grazing",
            Self::Edge => "edge",
            Self::Project => "project",
        }
    }

    /// What a user of a panel on this surface notices when the property fails.
    pub fn consequence(self) -> &'static str {
        match self {
            Self::Panic => "a bad ray from the host crashes the game",
            Self::LocateMissing => {
                "widget_to_world, texel_to_world and accessibility window bounds return None; \
                 drags begun with pointer_uv and drags over missing dpdu/dpdv are held at the edge"
            }
            Self::LocateUv => "anchors and accessibility bounds land beside their widgets",
            Self::NonFinite => "pointer positions become NaN and input is dropped",
            Self::CastMissed => "parts of the canvas cannot be clicked",
            Self::RoundTrip => "clicks land on the wrong widget",
            Self::Distance => {
                "route_pointer_ray gives the pointer to the wrong one of several panels"
            }
            Self::Dpdu | Self::Dpdv => {
                "a captured drag past the surface's edge moves the wrong way or at the wrong speed"
            }
            Self::NormalUnit | Self::NormalPerpendicular => {
                "cursor dots and decals placed along the normal float off or tilt"
            }
            Self::Orientation => "the host culls or lights the wrong side",
            Self::FrontFace => "one-sided picking in the host accepts the wrong side",
            Self::InvalidInput => "NaN rays from a lost tracker click things",
            Self::Grazing => "rays along the surface click at wrong places",
            Self::Edge => "clicks at the canvas border are lost or misplaced",
            Self::Project => {
                "fingertips (Panel::pointer_poke) press at the wrong place or not at all"
            }
        }
    }
}

impl fmt::Display for Property {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// One failed property: how often it failed and the first failing input.
#[derive(Clone, Debug, PartialEq)]
pub struct Failure {
    /// The property.
    pub property: Property,
    /// How many checks of it failed.
    pub count: u32,
    /// The first failing input and what came back, in words (rays as origin
    /// and direction in world space, UVs in UV space).
    pub example: String,
}

/// The result of [`check_raycaster`](super::check_raycaster): the failed
/// properties (in the order first seen) and what was checked.
///
/// `Display` prints one line per failure with its example and consequence,
/// so `assert!(report.is_ok(), "{report}")` explains itself.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Report {
    failures: Vec<Failure>,
    casts: u32,
    located: u32,
    projected: u32,
    occluded: u32,
    /// The raycaster panicked too often to go on; later failures are ignored.
    stopped: bool,
}

impl Report {
    /// True when no property failed.
    pub fn is_ok(&self) -> bool {
        self.failures.is_empty()
    }

    /// The failed properties, in the order first seen.
    pub fn failures(&self) -> &[Failure] {
        &self.failures
    }

    /// Whether `property` failed.
    pub fn failed(&self, property: Property) -> bool {
        self.failure(property).is_some()
    }

    /// The failure of `property`, if it failed.
    pub fn failure(&self, property: Property) -> Option<&Failure> {
        self.failures.iter().find(|f| f.property == property)
    }

    /// Number of rays cast.
    pub fn casts(&self) -> u32 {
        self.casts
    }

    /// Number of sampled UVs `locate` answered.
    pub fn located(&self) -> u32 {
        self.located
    }

    /// Points `project` answered for (0 for a raycaster without `project`).
    pub fn projected(&self) -> u32 {
        self.projected
    }

    /// Rays that hit a nearer part of the surface than the point they aimed
    /// at (checked for consistency only).
    pub fn occluded(&self) -> u32 {
        self.occluded
    }

    /// Whether the check stopped early because the raycaster kept panicking.
    pub fn stopped(&self) -> bool {
        self.stopped
    }

    pub(crate) fn stop(&mut self) {
        self.stopped = true;
    }

    pub(crate) fn fail(&mut self, property: Property, example: impl FnOnce() -> String) {
        if self.stopped {
            return;
        }
        match self.failures.iter_mut().find(|f| f.property == property) {
            Some(f) => f.count += 1,
            None => self.failures.push(Failure {
                property,
                count: 1,
                example: example(),
            }),
        }
    }

    pub(crate) fn count_cast(&mut self) {
        self.casts += 1;
    }

    pub(crate) fn count_located(&mut self) {
        self.located += 1;
    }

    pub(crate) fn count_projected(&mut self) {
        self.projected += 1;
    }

    pub(crate) fn count_occluded(&mut self) {
        self.occluded += 1;
    }
}

impl fmt::Display for Report {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let verdict = if self.is_ok() { "ok" } else { "FAILED" };
        writeln!(
            f,
            "raycaster check {verdict}: {} rays, {} located samples, {} occluded",
            self.casts, self.located, self.occluded
        )?;
        if self.stopped {
            writeln!(f, "  (stopped early: the raycaster kept panicking)")?;
        }
        for fail in &self.failures {
            writeln!(
                f,
                "  {} ({} failing): {}\n    breaks: {}",
                fail.property,
                fail.count,
                fail.example,
                fail.property.consequence()
            )?;
        }
        Ok(())
    }
}
