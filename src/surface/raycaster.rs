//! The interface every hit-testable surface implements.

use glam::{Vec2, Vec3};

use super::{Ray, SurfaceHit, SurfacePoint};

/// A surface that maps world-space rays to UV coordinates and back.
///
/// Object safe: a panel can hold a `Box<dyn SurfaceRaycaster>`.
///
/// # Implementing it for your engine
///
/// Only [`cast`](Self::cast) is required. What the library does with each
/// part of the answer, and what a user loses when it is missing:
///
/// | item | needed by | without it |
/// |---|---|---|
/// | `cast` → [`SurfaceHit::uv`] | click, hover, scroll, dwell (all of [`Panel::pointer_ray`](crate::panel::Panel::pointer_ray)) | nothing reacts to rays |
/// | [`SurfaceHit::distance`] | [`route_pointer_ray`](crate::panel::route_pointer_ray) (nearest of several panels wins) | the wrong panel takes the pointer |
/// | [`SurfaceHit::position`] | drag past the edge (origin of the tangent plane) | the extrapolated drag jumps or is held |
/// | [`SurfaceHit::dpdu`], [`dpdv`](SurfaceHit::dpdv) | drag past the edge (the tangent plane and its UV scale) | derived from `locate` by finite differences; with neither, a captured move past the edge is held ([`Contact::Held`](crate::panel::Contact::Held)) |
/// | [`SurfaceHit::normal`], `front_face` | the host only (cursor dots, decals, one-sided culling); the library reads neither | — |
/// | `triangle`, `barycentric` | the host only | — |
/// | [`project`](Self::project) | touch input that needs the surface point nearest to a fingertip (poke) | no point is found: such input is unavailable |
/// | [`locate`](Self::locate) | anchors ([`Panel::widget_to_world`](crate::panel::Panel::widget_to_world), [`texel_to_world`](crate::panel::Panel::texel_to_world)), accessibility window bounds ([`Panel::accessibility_window_bounds`](crate::panel::Panel::accessibility_window_bounds), [`fit_accessibility_transform`](crate::panel::Panel::fit_accessibility_transform)), a drag begun with [`pointer_uv`](crate::panel::Panel::pointer_uv) and continued by rays that miss, and the tangent-frame fallback above | those return `None`; such drags are held |
///
/// For an engine that reports a triangle and barycentrics,
/// [`triangle_hit`](crate::surface::triangle_hit) fills a complete hit from
/// the triangle's corners and UVs, and a [`UvIndex`](crate::surface::UvIndex)
/// built from the mesh's UV and index buffers answers `locate`.
/// [`testing::check_raycaster`](crate::testing::check_raycaster) checks an
/// implementation against this contract and names what is wrong.
pub trait SurfaceRaycaster {
    /// The closest hit of `ray` with the surface, or `None` when it misses,
    /// when the hit is farther than the surface's maximum distance, or when the
    /// ray is invalid (non-finite / zero-length input). Never panics.
    /// `distance` is in world units along the ray's unit
    /// [`direction`](Ray::direction), and `ray.at(distance)` is `position`.
    fn cast(&self, ray: &Ray) -> Option<SurfaceHit>;

    /// The point of the surface at `uv` (UV space), with its world-space
    /// position, normal and tangent frame; `None` when no part of the surface
    /// carries that UV. Where several parts do (overlapping or mirrored UVs),
    /// the implementation documents which one it returns.
    ///
    /// The default answers `None` everywhere: anchors and accessibility
    /// bounds are then unavailable (see the table above).
    fn locate(&self, uv: Vec2) -> Option<SurfacePoint> {
        let _ = uv;
        None
    }

    /// The point of the surface nearest to the world-space `point`, when one
    /// lies within `max_distance` world units of it (`f32::INFINITY`: no
    /// limit); `None` otherwise, for non-finite input, and where the
    /// distance would not be finite in f32. Never panics.
    ///
    /// The answer is a [`SurfaceHit`] whose `position`, `normal`, `uv`,
    /// `dpdu`, `dpdv`, `triangle` and `barycentric` describe the nearest
    /// surface point; `distance` is the world distance from `point` to it,
    /// and `front_face` says whether `point` lies on the front side
    /// (`(point − position) · normal >= 0`). Sidedness and the surface's
    /// maximum ray distance do not apply: a point behind a one-sided surface
    /// still has a nearest point. Where several points are equally near, the
    /// implementation picks one.
    ///
    /// The default answers `None` everywhere (see the table above).
    fn project(&self, point: Vec3, max_distance: f32) -> Option<SurfaceHit> {
        let _ = (point, max_distance);
        None
    }
}

impl<T: SurfaceRaycaster + ?Sized> SurfaceRaycaster for &T {
    fn cast(&self, ray: &Ray) -> Option<SurfaceHit> {
        (**self).cast(ray)
    }
    fn locate(&self, uv: Vec2) -> Option<SurfacePoint> {
        (**self).locate(uv)
    }
    fn project(&self, point: Vec3, max_distance: f32) -> Option<SurfaceHit> {
        (**self).project(point, max_distance)
    }
}

impl<T: SurfaceRaycaster + ?Sized> SurfaceRaycaster for Box<T> {
    fn cast(&self, ray: &Ray) -> Option<SurfaceHit> {
        (**self).cast(ray)
    }
    fn locate(&self, uv: Vec2) -> Option<SurfacePoint> {
        (**self).locate(uv)
    }
    fn project(&self, point: Vec3, max_distance: f32) -> Option<SurfaceHit> {
        (**self).project(point, max_distance)
    }
}
