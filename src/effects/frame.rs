//! One instant of the effect: the parameters resolved for a time and a canvas.

use glam::Vec2;

use super::params::{Crt, StripeDirection};
use crate::geom::Size;

/// The effect resolved for one instant and one canvas size.
///
/// Everything that depends on time (freeze, grain frame, band epoch, stripe and
/// roll phases) is computed here once, on the CPU in `f64`, so the per-pixel
/// work — shared by [`warp`](CrtFrame::warp), the CPU reference and the WGSL
/// shader (through [`CrtUniforms`](super::CrtUniforms)) — only sees the same
/// handful of `f32`/`u32` values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CrtFrame {
    /// Canvas size in texels, at least 1×1.
    pub(crate) canvas: Vec2,
    /// `1 / canvas`, so shaders multiply instead of divide (GPU division may be inexact).
    pub(crate) inv_canvas: Vec2,
    pub(crate) curvature: f32,
    /// Block size in texels, `0` when pixelation is off.
    pub(crate) block: f32,
    /// `1 / block`, `0` when pixelation is off.
    pub(crate) inv_block: f32,
    pub(crate) vignette: f32,
    pub(crate) disp_amplitude: f32,
    /// Whole number of displacement bands, `0` when displacement is off.
    pub(crate) band_count: f32,
    pub(crate) disp_probability: f32,
    pub(crate) disp_epoch: u32,
    pub(crate) stripe_count: f32,
    pub(crate) stripe_intensity: f32,
    /// Stripe scroll phase in `[0, 1)`.
    pub(crate) stripe_phase: f32,
    pub(crate) stripe_vertical: bool,
    pub(crate) noise_amount: f32,
    pub(crate) noise_frame: u32,
    pub(crate) interference: f32,
    /// Position of the interference bar in `[0, 1)` of the screen height.
    pub(crate) roll_phase: f32,
    pub(crate) seed: u32,
    time: f32,
    effective_time: f32,
    frozen: bool,
}

/// `x` clamped to `lo..=hi`, NaN / infinities to `0` (then clamped).
fn sane(x: f32, lo: f32, hi: f32) -> f32 {
    if x.is_finite() {
        x.clamp(lo, hi)
    } else {
        lo.max(0.0).min(hi)
    }
}

/// `x` if finite and positive, else `0`.
fn positive(x: f32) -> f64 {
    if x.is_finite() && x > 0.0 {
        f64::from(x)
    } else {
        0.0
    }
}

/// `floor(t * rate)` as a wrapping counter (negative times wrap, never panic).
#[expect(
    clippy::cast_possible_truncation,
    clippy::cast_sign_loss,
    reason = "`as i64` saturates (NaN to 0); truncating to u32 afterwards is the intended wrap of a counter that only feeds hashes"
)]
fn counter(t: f64, rate: f64) -> u32 {
    ((t * rate).floor() as i64) as u32
}

/// Fractional part of `t * speed` in `[0, 1)`.
fn phase(t: f64, speed: f32) -> f32 {
    let s = if speed.is_finite() {
        f64::from(speed)
    } else {
        0.0
    };
    #[expect(
        clippy::cast_possible_truncation,
        reason = "a fraction in 0..1 rounds to the nearest f32 (possibly 1.0, handled below)"
    )]
    let p = (t * s).rem_euclid(1.0) as f32;
    // Rounding to f32 can produce exactly 1.0.
    if p >= 1.0 { 0.0 } else { p }
}

impl CrtFrame {
    /// Resolves `crt` at `time` (seconds of effect time; NaN / infinite count
    /// as `0`) for a canvas of `canvas` texels, rounded up to whole texels
    /// as a [`Ui`](crate::Ui)'s canvas is (so a Ui's fractional
    /// [`canvas_size`](crate::Ui::canvas_size) resolves for the canvas it
    /// renders), and clamped to at least 1×1.
    ///
    /// During a freeze ([`is_frozen`](Self::is_frozen)) every time-dependent
    /// value — displacement, grain, stripes, interference — is taken at the
    /// instant the freeze began, so the picture *and the warp* are the held frame.
    #[expect(
        clippy::cast_possible_truncation,
        reason = "`t` came from an f32 and rounds back exactly; `t_eff` lies within one freeze period of it and rounds to the nearest f32 (±inf only next to f32::MAX, where that is the honest rounding)"
    )]
    pub fn new(crt: &Crt, time: f32, canvas: Size) -> Self {
        let t = if time.is_finite() {
            f64::from(time)
        } else {
            0.0
        };
        let (t_eff, frozen) = freeze_time(crt, t);
        // Whole texels: the frame samples and snaps on the texture's grid.
        let whole = |side: f32| {
            if side.is_finite() {
                side.ceil().max(1.0)
            } else {
                1.0
            }
        };
        let (cw, ch) = (whole(canvas.width), whole(canvas.height));

        let block = sane(crt.pixel_size, 0.0, 4096.0);
        let d = &crt.displacement;
        let amplitude = sane(d.amplitude, 0.0, 1.0);
        let band_h = sane(d.band_height, 0.0, 1.0);
        let band_count = if amplitude > 0.0 && band_h > 0.0 {
            (1.0 / band_h).round().clamp(1.0, 4096.0)
        } else {
            0.0
        };
        let s = &crt.stripes;
        let stripe_count = sane(s.count, 0.0, 100_000.0);
        let n = &crt.noise;

        Self {
            canvas: Vec2::new(cw, ch),
            inv_canvas: Vec2::new(1.0 / cw, 1.0 / ch),
            curvature: sane(crt.curvature, 0.0, 2.0),
            block: if block > 1.0 { block } else { 0.0 },
            inv_block: if block > 1.0 { 1.0 / block } else { 0.0 },
            vignette: sane(crt.vignette, 0.0, 1.0),
            disp_amplitude: amplitude,
            band_count,
            disp_probability: sane(d.probability, 0.0, 1.0),
            disp_epoch: counter(t_eff, positive(d.rate)),
            stripe_count,
            stripe_intensity: sane(s.intensity, 0.0, 1.0),
            stripe_phase: phase(t_eff, s.speed),
            stripe_vertical: s.direction == StripeDirection::Vertical,
            noise_amount: sane(n.amount, 0.0, 1.0),
            noise_frame: counter(t_eff, positive(n.rate)),
            interference: sane(n.interference, 0.0, 1.0),
            roll_phase: phase(t_eff, n.roll_speed),
            seed: crt.seed,
            time: t as f32,
            effective_time: t_eff as f32,
            frozen,
        }
    }

    /// The time asked for, in seconds (`0` if it was not finite).
    pub fn time(&self) -> f32 {
        self.time
    }

    /// The time whose picture is displayed: [`time`](Self::time), or the start
    /// of the current freeze.
    pub fn effective_time(&self) -> f32 {
        self.effective_time
    }

    /// Whether the tube is holding a past frame. A host may keep showing (and
    /// skip re-uploading) its last image while this is true; input is mapped
    /// through the frozen warp, so clicks land on what the held frame shows.
    pub fn is_frozen(&self) -> bool {
        self.frozen
    }

    /// Canvas size in texels that this frame was resolved for.
    pub fn canvas_size(&self) -> Size {
        Size::new(self.canvas.x, self.canvas.y)
    }
}

/// `(effective time, frozen)` for time `t`: the last `duty` of every
/// `period`-second cycle holds the frame at which it started.
fn freeze_time(crt: &Crt, t: f64) -> (f64, bool) {
    let period = positive(crt.freeze.period);
    let duty = f64::from(sane(crt.freeze.duty, 0.0, 1.0));
    if period <= 0.0 || duty <= 0.0 {
        return (t, false);
    }
    let cycle_start = (t / period).floor() * period;
    let freeze_start = cycle_start + period * (1.0 - duty);
    if t >= freeze_start {
        (freeze_start, true)
    } else {
        (t, false)
    }
}
