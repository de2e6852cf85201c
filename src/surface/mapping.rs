//! [`CanvasMapping`]: UV space ↔ texture space of the UI canvas.

use glam::Vec2;

/// Where UV `(0, 0)` sits on the texture, i.e. which way `v` grows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum UvOrigin {
    /// `(0, 0)` is the top-left texel and `v` grows downwards like texture
    /// rows: glTF, Direct3D, Vulkan, Metal, most DCC exports.
    #[default]
    TopLeft,
    /// `(0, 0)` is the bottom-left and `v` grows upwards: OpenGL-style UVs.
    BottomLeft,
}

/// Where a `width × height`-texel canvas sits in a surface's UV space.
///
/// The canvas fills the UV rectangle `[uv_min, uv_max]` (default `[0,1]²`; an
/// atlas uses a part). Texture space has its origin at the canvas's top-left,
/// x right, y down, in texels; texel `(i, j)` covers `[i, i+1) × [j, j+1)`, so
/// its centre is at `(i + 0.5, j + 0.5)`.
///
/// By default ([`UvOrigin::TopLeft`]) UV `v` grows downwards like texture
/// rows: `uv_min` maps to texel `(0, 0)`. With
/// [`with_uv_origin`](Self::with_uv_origin)`(`[`UvOrigin::BottomLeft`]`)`
/// (OpenGL-style UVs) `v` grows upwards: the row at `uv_max.y` is the
/// canvas's top row.
///
/// A zero-sized canvas or an empty UV rectangle maps nothing: every
/// conversion returns `None`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CanvasMapping {
    size: Vec2,
    uv_min: Vec2,
    uv_max: Vec2,
    origin: UvOrigin,
}

impl CanvasMapping {
    /// A canvas of `width × height` texels covering all of UV `[0,1]²`.
    pub fn new(width: u32, height: u32) -> Self {
        Self {
            size: Vec2::new(width as f32, height as f32),
            uv_min: Vec2::ZERO,
            uv_max: Vec2::ONE,
            origin: UvOrigin::TopLeft,
        }
    }

    /// The canvas occupies the UV rectangle from `uv_min` to `uv_max` (UV space,
    /// in the surface's own convention; `min` has the smaller coordinates).
    pub fn with_uv_rect(mut self, uv_min: Vec2, uv_max: Vec2) -> Self {
        self.uv_min = uv_min;
        self.uv_max = uv_max;
        self
    }

    /// Which way the surface's UVs run (default [`UvOrigin::TopLeft`]).
    pub fn with_uv_origin(mut self, origin: UvOrigin) -> Self {
        self.origin = origin;
        self
    }

    /// Canvas size in texels.
    pub fn size(&self) -> Vec2 {
        self.size
    }

    /// The UV rectangle `(min, max)` the canvas occupies.
    pub fn uv_rect(&self) -> (Vec2, Vec2) {
        (self.uv_min, self.uv_max)
    }

    /// Which way the UVs run.
    pub fn uv_origin(&self) -> UvOrigin {
        self.origin
    }

    fn usable(&self) -> bool {
        let span = self.uv_max - self.uv_min;
        self.size.x > 0.0 && self.size.y > 0.0 && span.x > 0.0 && span.y > 0.0 && span.is_finite()
    }

    /// The continuous texel position (texture space, f32) of `uv`, or `None`
    /// when `uv` lies outside the canvas's UV rectangle (edges included).
    pub fn uv_to_texel(&self, uv: Vec2) -> Option<Vec2> {
        let texel = self.uv_to_texel_extrapolated(uv)?;
        let inside =
            texel.x >= 0.0 && texel.y >= 0.0 && texel.x <= self.size.x && texel.y <= self.size.y;
        inside.then_some(texel)
    }

    /// Like [`uv_to_texel`](Self::uv_to_texel) but keeps going past the canvas
    /// edge (negative or beyond-size texels), for captured pointers. `None`
    /// only for non-finite input or an unusable mapping.
    pub fn uv_to_texel_extrapolated(&self, uv: Vec2) -> Option<Vec2> {
        if !self.usable() || !uv.is_finite() {
            return None;
        }
        let mut local = (uv - self.uv_min) / (self.uv_max - self.uv_min);
        if self.origin == UvOrigin::BottomLeft {
            local.y = 1.0 - local.y;
        }
        let texel = local * self.size;
        texel.is_finite().then_some(texel)
    }

    /// The UV (surface convention) of a texel position (texture space, f32).
    /// Positions outside the canvas extrapolate. `None` for non-finite input or
    /// an unusable mapping.
    pub fn texel_to_uv(&self, texel: Vec2) -> Option<Vec2> {
        if !self.usable() || !texel.is_finite() {
            return None;
        }
        let mut local = texel / self.size;
        if self.origin == UvOrigin::BottomLeft {
            local.y = 1.0 - local.y;
        }
        let uv = self.uv_min + local * (self.uv_max - self.uv_min);
        uv.is_finite().then_some(uv)
    }
}
