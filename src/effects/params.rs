//! The CRT parameters and presets.
//!
//! Every parameter is plain data; [`CrtFrame::new`](super::CrtFrame::new)
//! resolves them for one instant. Units: lengths on the tube are in
//! **displayed UV** (fractions of the output image, `0..1`), lengths on the
//! picture in **canvas texels**, rates in **Hz** (events per second of effect
//! time), amounts are unitless factors, normally `0..1`.

/// Orientation of the stripe pattern.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum StripeDirection {
    /// Horizontal lines stacked down the picture (classic scanlines).
    #[default]
    Horizontal,
    /// Vertical lines side by side across the picture (aperture-grille look).
    Vertical,
}

/// Dark stripes across the picture (paper step 4). They follow the curved
/// picture, like scanlines on a tube.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Stripes {
    /// Stripes across the whole picture height (or width, for vertical). `0` = off.
    pub count: f32,
    /// Horizontal or vertical lines.
    pub direction: StripeDirection,
    /// How dark the line between two stripes gets, `0..1` (`1` = black).
    pub intensity: f32,
    /// Scroll speed in stripes per second (positive scrolls down / right).
    pub speed: f32,
}

/// Animated noise and interference (paper step 3).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Noise {
    /// Grain ("snow") amount `0..1`: each output pixel is mixed towards a random grey.
    pub amount: f32,
    /// How often the grain pattern changes, in Hz. `0` = static grain.
    pub rate: f32,
    /// Brightness `0..1` of a bright interference bar rolling down the tube.
    pub interference: f32,
    /// Roll speed of the interference bar in screen heights per second.
    pub roll_speed: f32,
}

/// Horizontal displacement of bands of the picture (paper step 5).
///
/// The tube is cut into horizontal bands of `band_height`; every `1 / rate`
/// seconds each band is, with probability `probability`, shifted sideways by a
/// random amount up to `amplitude`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Displacement {
    /// Largest sideways shift, in picture UV (fraction of the canvas width). `0` = off.
    pub amplitude: f32,
    /// How often the shifted bands change, in Hz.
    pub rate: f32,
    /// Band height in displayed UV (fraction of the output height); rounded so
    /// a whole number of bands fills the screen.
    pub band_height: f32,
    /// Fraction `0..1` of bands that are shifted at any time.
    pub probability: f32,
}

/// Freeze periods (paper step 5): the tube holds a past frame.
///
/// Time runs in cycles of `period` seconds; the last `duty` fraction of each
/// cycle shows, unchanged, the frame of the moment the freeze started.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Freeze {
    /// Cycle length in seconds. `0` = never freezes.
    pub period: f32,
    /// Fraction `0..1` of each cycle spent frozen.
    pub duty: f32,
}

/// The old-tube-TV effect: curvature, pixelation, noise, stripes,
/// displacement and freeze, plus a vignette.
///
/// Deterministic: the picture and the [warp](super::CrtFrame::warp) depend only
/// on these fields and the time passed in. Out-of-range values are clamped
/// when a frame is resolved (NaN counts as `0`), never a panic.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Crt {
    /// Seed for every random choice (grain, bands).
    pub seed: u32,
    /// Barrel curvature strength (paper step 1), `0` = flat, around `0.1..0.4`
    /// for a tube. Displayed point `q` (in `-1..1`) shows picture point
    /// `q * (1 + curvature * |q|²)`; what falls outside the picture is the
    /// tube's black border.
    pub curvature: f32,
    /// Pixelation block size in canvas texels (paper step 2); `<= 1` = off.
    pub pixel_size: f32,
    /// Grain and interference (paper step 3).
    pub noise: Noise,
    /// Stripes (paper step 4).
    pub stripes: Stripes,
    /// Displaced bands (paper step 5).
    pub displacement: Displacement,
    /// Freeze periods (paper step 5).
    pub freeze: Freeze,
    /// Darkening towards the tube's edges, `0..1`.
    pub vignette: f32,
}

impl Crt {
    /// No effect: the picture is the canvas (over black), the warp is the identity.
    pub fn off() -> Self {
        Self::default()
    }

    /// A gentle tube: slight curvature, faint scanlines and grain.
    pub fn subtle() -> Self {
        Self {
            curvature: 0.08,
            noise: Noise {
                amount: 0.04,
                rate: 30.0,
                ..Noise::default()
            },
            stripes: Stripes {
                count: 180.0,
                intensity: 0.25,
                ..Stripes::default()
            },
            vignette: 0.25,
            ..Self::default()
        }
    }

    /// Paper step 1: barrel curvature alone (with the tube's vignette).
    pub fn only_curvature() -> Self {
        Self {
            curvature: 0.3,
            vignette: 0.35,
            ..Self::default()
        }
    }

    /// Paper step 2: pixelation alone.
    pub fn only_pixelation() -> Self {
        Self {
            pixel_size: 8.0,
            ..Self::default()
        }
    }

    /// Paper step 3: animated grain and a rolling interference bar.
    pub fn only_noise() -> Self {
        Self {
            noise: Noise {
                amount: 0.3,
                rate: 30.0,
                interference: 0.35,
                roll_speed: 0.3,
            },
            ..Self::default()
        }
    }

    /// Paper step 4: horizontal stripes alone.
    pub fn only_stripes() -> Self {
        Self {
            stripes: Stripes {
                count: 96.0,
                direction: StripeDirection::Horizontal,
                intensity: 0.6,
                speed: 1.5,
            },
            ..Self::default()
        }
    }

    /// Paper step 5: displaced bands and freeze periods.
    pub fn only_displacement() -> Self {
        Self {
            displacement: Displacement {
                amplitude: 0.06,
                rate: 5.0,
                band_height: 1.0 / 14.0,
                probability: 0.4,
            },
            freeze: Freeze {
                period: 3.0,
                duty: 0.2,
            },
            ..Self::default()
        }
    }

    /// Paper step 6: everything at once, a badly tuned old set.
    pub fn broken_tv() -> Self {
        Self {
            seed: 7,
            curvature: 0.28,
            pixel_size: 3.0,
            noise: Noise {
                amount: 0.18,
                rate: 30.0,
                interference: 0.3,
                roll_speed: 0.25,
            },
            stripes: Stripes {
                count: 120.0,
                direction: StripeDirection::Horizontal,
                intensity: 0.5,
                speed: 1.0,
            },
            displacement: Displacement {
                amplitude: 0.05,
                rate: 4.0,
                band_height: 1.0 / 24.0,
                probability: 0.35,
            },
            freeze: Freeze {
                period: 4.0,
                duty: 0.15,
            },
            vignette: 0.45,
        }
    }

    /// The six steps of the paper's Figure 1, with short names:
    /// curvature, pixelation, noise, stripes, displacement (and freeze), combined.
    pub fn paper_steps() -> [(&'static str, Self); 6] {
        [
            ("curvature", Self::only_curvature()),
            ("pixelation", Self::only_pixelation()),
            ("noise", Self::only_noise()),
            ("stripes", Self::only_stripes()),
            ("displacement", Self::only_displacement()),
            ("combined", Self::broken_tv()),
        ]
    }
}
