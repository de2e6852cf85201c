//! Height fields from grayscale PNG height maps (16 or 8 bits per sample).

use glam::Vec2;

use super::{HeightField, TerrainError};

impl HeightField {
    /// Decodes a grayscale PNG height map: pixel `(x, y)` (image space, origin
    /// top-left) becomes sample `(i = x, j = y)`, so image rows run along +z.
    /// A sample's height is `low + (high − low) · g`, with `g` the gray value
    /// scaled to `[0, 1]` (`/65535` for 16-bit, `/255` for 8-bit images);
    /// `spacing` and `origin` as in [`HeightField::new`].
    ///
    /// 16-bit images keep every bit (tiny-skia's decoder, used for colour
    /// images, reduces to 8 bits: 256 height levels, visible terraces).
    ///
    /// Errors: [`TerrainError::Png`] for undecodable data or a colour type
    /// other than grayscale (with or without alpha, which is ignored), plus
    /// the errors of [`HeightField::new`]; [`TerrainError::BadGeometry`] for
    /// non-finite `low` / `high`.
    pub fn from_png(
        bytes: &[u8],
        spacing: f32,
        origin: Vec2,
        low: f32,
        high: f32,
    ) -> Result<Self, TerrainError> {
        if !low.is_finite() || !high.is_finite() || !(high - low).is_finite() {
            return Err(TerrainError::BadGeometry);
        }
        let png_err = |e: png18::DecodingError| TerrainError::Png(e.to_string());
        let mut decoder = png18::Decoder::new(std::io::Cursor::new(bytes));
        // Only expand sub-byte depths; 16-bit samples stay 16-bit.
        decoder.set_transformations(png18::Transformations::EXPAND);
        let header = decoder.read_header_info().map_err(png_err)?;
        let (columns, rows) = (header.width, header.height);
        // Before decoding, so a hostile header cannot make the decoder
        // allocate without bound.
        if u64::from(columns) * u64::from(rows) > Self::MAX_SAMPLES {
            return Err(TerrainError::TooLarge { columns, rows });
        }
        let mut reader = decoder.read_info().map_err(png_err)?;
        let size = reader
            .output_buffer_size()
            .ok_or_else(|| TerrainError::Png("image too large".into()))?;
        let mut buf = vec![0u8; size];
        let info = reader.next_frame(&mut buf).map_err(png_err)?;
        let channels = match info.color_type {
            png18::ColorType::Grayscale => 1,
            png18::ColorType::GrayscaleAlpha => 2,
            other => {
                return Err(TerrainError::Png(format!(
                    "{other:?} image: a height map must be grayscale"
                )));
            }
        };
        let wide = info.bit_depth == png18::BitDepth::Sixteen;
        let bytes_per = if wide { 2 } else { 1 } * channels;
        let scale = if wide { 65535.0 } else { 255.0 };
        let mut heights = Vec::with_capacity(columns as usize * rows as usize);
        for line in buf.chunks(info.line_size).take(rows as usize) {
            for px in line.chunks_exact(bytes_per).take(columns as usize) {
                let g = match px {
                    [hi, lo, ..] if wide => f32::from(u16::from_be_bytes([*hi, *lo])),
                    [g, ..] => f32::from(*g),
                    [] => 0.0,
                };
                heights.push(low + (high - low) * (g / scale));
            }
        }
        Self::new(columns, rows, spacing, origin, &heights)
    }
}
