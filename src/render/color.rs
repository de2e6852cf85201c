//! Colors as users write them: sRGB-encoded, straight (non-premultiplied) alpha.

use std::fmt;

/// An RGBA color with **sRGB-encoded** channels and **straight** alpha, 8 bits each.
///
/// This is what designers write (`#3478f6`). The canvas stores premultiplied
/// sRGB-encoded bytes; [`Color::premultiplied`] converts (with the same rounding
/// tiny-skia uses).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Color {
    /// Red, sRGB-encoded, 0–255.
    pub r: u8,
    /// Green, sRGB-encoded, 0–255.
    pub g: u8,
    /// Blue, sRGB-encoded, 0–255.
    pub b: u8,
    /// Alpha (straight, linear coverage), 0 = transparent, 255 = opaque.
    pub a: u8,
}

impl Color {
    /// Fully transparent black.
    pub const TRANSPARENT: Self = Self::rgba(0, 0, 0, 0);
    /// Opaque black.
    pub const BLACK: Self = Self::rgb(0, 0, 0);
    /// Opaque white.
    pub const WHITE: Self = Self::rgb(255, 255, 255);

    /// A color from sRGB-encoded 8-bit channels and straight alpha.
    pub const fn rgba(r: u8, g: u8, b: u8, a: u8) -> Self {
        Self { r, g, b, a }
    }

    /// An opaque color from sRGB-encoded 8-bit channels.
    pub const fn rgb(r: u8, g: u8, b: u8) -> Self {
        Self::rgba(r, g, b, 255)
    }

    /// A color from a packed `0xRRGGBBAA` value.
    pub const fn from_rgba_u32(rgba: u32) -> Self {
        let [r, g, b, a] = rgba.to_be_bytes();
        Self::rgba(r, g, b, a)
    }

    /// An opaque color from a packed `0xRRGGBB` value.
    pub const fn from_rgb_u32(rgb: u32) -> Self {
        let [_, r, g, b] = rgb.to_be_bytes();
        Self::rgb(r, g, b)
    }

    /// A color from sRGB-encoded channels in `0.0..=1.0` (clamped; NaN becomes 0).
    pub fn from_rgba_f32(r: f32, g: f32, b: f32, a: f32) -> Self {
        Self::rgba(unit_to_u8(r), unit_to_u8(g), unit_to_u8(b), unit_to_u8(a))
    }

    /// Parses `#rgb`, `#rgba`, `#rrggbb` or `#rrggbbaa` (the `#` is optional).
    pub fn from_hex(hex: &str) -> Result<Self, ParseColorError> {
        let digits = hex.strip_prefix('#').unwrap_or(hex);
        let mut nibbles = [0u8; 8];
        if digits.len() > 8 {
            return Err(ParseColorError);
        }
        for (slot, ch) in nibbles.iter_mut().zip(digits.chars()) {
            *slot = ch
                .to_digit(16)
                .and_then(|d| u8::try_from(d).ok())
                .ok_or(ParseColorError)?;
        }
        let n = &nibbles;
        match digits.len() {
            3 => Ok(Self::rgb(n[0] * 17, n[1] * 17, n[2] * 17)),
            4 => Ok(Self::rgba(n[0] * 17, n[1] * 17, n[2] * 17, n[3] * 17)),
            6 => Ok(Self::rgb(
                n[0] << 4 | n[1],
                n[2] << 4 | n[3],
                n[4] << 4 | n[5],
            )),
            8 => Ok(Self::rgba(
                n[0] << 4 | n[1],
                n[2] << 4 | n[3],
                n[4] << 4 | n[5],
                n[6] << 4 | n[7],
            )),
            _ => Err(ParseColorError),
        }
    }

    /// The same color with its alpha multiplied by `opacity` (`0.0..=1.0`, clamped).
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "an alpha byte times a factor clamped to 0..=1, plus 0.5, rounds into 0..=255"
    )]
    pub fn with_opacity(self, opacity: f32) -> Self {
        let a = (f32::from(self.a) * clamp_unit(opacity) + 0.5) as u8;
        Self { a, ..self }
    }

    /// The same color with alpha replaced.
    pub const fn with_alpha(self, a: u8) -> Self {
        Self { a, ..self }
    }

    /// True when alpha is 255.
    pub const fn is_opaque(self) -> bool {
        self.a == 255
    }

    /// Premultiplied sRGB-encoded bytes `[r, g, b, a]`, as stored in the canvas.
    pub fn premultiplied(self) -> [u8; 4] {
        let p = tiny_skia::ColorU8::from_rgba(self.r, self.g, self.b, self.a).premultiply();
        [p.red(), p.green(), p.blue(), p.alpha()]
    }

    /// The tiny-skia premultiplied 8-bit color.
    pub fn to_premultiplied_u8(self) -> tiny_skia::PremultipliedColorU8 {
        tiny_skia::ColorU8::from_rgba(self.r, self.g, self.b, self.a).premultiply()
    }

    /// The tiny-skia (straight alpha, float) color.
    pub fn to_tiny_skia(self) -> tiny_skia::Color {
        tiny_skia::Color::from_rgba8(self.r, self.g, self.b, self.a)
    }
}

fn clamp_unit(v: f32) -> f32 {
    if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) }
}

#[expect(
    clippy::cast_possible_truncation,
    clippy::cast_sign_loss,
    reason = "clamped to 0..=1 (NaN to 0) first, so this rounds into 0..=255"
)]
fn unit_to_u8(v: f32) -> u8 {
    (clamp_unit(v) * 255.0 + 0.5) as u8
}

/// The string given to [`Color::from_hex`] is not a hex color.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ParseColorError;

impl fmt::Display for ParseColorError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("expected a hex color like #rgb, #rgba, #rrggbb or #rrggbbaa")
    }
}

impl std::error::Error for ParseColorError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hex_forms() {
        assert_eq!(Color::from_hex("#3478f6"), Ok(Color::rgb(0x34, 0x78, 0xf6)));
        assert_eq!(
            Color::from_hex("fff8"),
            Ok(Color::rgba(255, 255, 255, 0x88))
        );
        assert_eq!(
            Color::from_hex("#12345678"),
            Ok(Color::from_rgba_u32(0x12345678))
        );
        assert_eq!(Color::from_hex("#12"), Err(ParseColorError));
        assert_eq!(Color::from_hex("#zzzzzz"), Err(ParseColorError));
        assert_eq!(Color::from_hex("#ééé"), Err(ParseColorError));
    }

    #[test]
    fn premultiply_matches_tiny_skia() {
        let c = Color::rgba(200, 100, 50, 128);
        assert_eq!(c.premultiplied(), [100, 50, 25, 128]);
        assert_eq!(
            Color::from_rgba_f32(f32::NAN, 2.0, 0.5, 1.0),
            Color::rgb(0, 255, 128)
        );
    }
}
