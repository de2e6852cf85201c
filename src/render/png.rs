//! PNG output for debugging and golden tests.

use super::{Canvas, RenderError};

impl Canvas {
    /// Encodes the canvas as PNG (tiny-skia un-premultiplies). A zero-sized
    /// canvas has no PNG form and errors.
    pub fn encode_png(&self) -> Result<Vec<u8>, RenderError> {
        let p = self
            .pixmap()
            .ok_or_else(|| RenderError::Png("zero-sized canvas".into()))?;
        p.encode_png().map_err(|e| RenderError::Png(e.to_string()))
    }

    /// Writes the canvas to a PNG file.
    pub fn save_png(&self, path: impl AsRef<std::path::Path>) -> Result<(), RenderError> {
        let bytes = self.encode_png()?;
        std::fs::write(path, bytes)?;
        Ok(())
    }
}
