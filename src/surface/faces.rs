//! Which sides of a surface a ray can hit.

/// Which sides of a surface rays hit: [`HitFaces::Both`] by default, or the
/// front side only (the counter-clockwise side of a mesh triangle, the side
/// an analytic surface's normal points to) — e.g. a panel that must not be
/// clicked through from behind.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum HitFaces {
    /// Front and back faces both take hits (`SurfaceHit::front_face` tells
    /// which).
    #[default]
    Both,
    /// Only front faces take hits; a ray reaching a back face passes through.
    FrontOnly,
}

impl HitFaces {
    /// Whether back faces take hits.
    pub(crate) fn two_sided(self) -> bool {
        self == Self::Both
    }
}
