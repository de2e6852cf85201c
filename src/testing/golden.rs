//! Golden-image (snapshot) tests: compare a rendered [`Canvas`] with a
//! committed reference PNG.
//!
//! ```no_run
//! # let canvas = diegetic::Canvas::default();
//! use diegetic::testing::golden::assert_golden;
//! assert_golden(&canvas, concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden/panel.png"));
//! ```
//!
//! - **Bless** (write or re-write the reference PNGs) by running the tests with
//!   the environment variable [`BLESS_ENV`] set to any value:
//!   `DIEGETIC_BLESS=1 cargo test`. Look at the new PNGs before committing them.
//! - **Mismatch**: the check fails and writes `<stem>.actual.png` (what was
//!   rendered) and `<stem>.diff.png` (differing texels in red over a dimmed
//!   grey copy of the picture) into [`default_output_dir`]:
//!   `$CARGO_TARGET_DIR/golden/` when that variable is set, else `golden/`
//!   in the target directory the running test binary was built into (the
//!   workspace `target/`). A missing or unreadable reference is a mismatch
//!   too, so a new test fails until it is blessed.
//!
//! Texels are compared as premultiplied RGBA8 bytes: the reference is
//! decoded (and premultiplied) by tiny-skia, the same codec that writes it, so
//! a freshly blessed reference always matches.

use std::fmt;
use std::path::{Path, PathBuf};

use crate::render::Canvas;

/// The environment variable that switches golden checks to blessing: when it
/// is set (to any value), [`Golden::check`] writes the reference instead of
/// comparing with it.
pub const BLESS_ENV: &str = "DIEGETIC_BLESS";

/// Why a canvas does not match its reference.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Mismatch {
    /// The reference PNG does not exist (bless it).
    Missing,
    /// The reference exists but could not be read or decoded as a PNG.
    Unreadable(String),
    /// The reference has another size (texels, `(width, height)`).
    Size {
        /// Size of the reference PNG.
        expected: (u32, u32),
        /// Size of the canvas.
        actual: (u32, u32),
    },
    /// Same size, but texels differ by more than the tolerance.
    Texels {
        /// Texels where some channel differs by more than the tolerance.
        differing: usize,
        /// Largest difference of any channel (0–255) over all texels.
        max_channel_diff: u8,
    },
}

impl fmt::Display for Mismatch {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Missing => write!(f, "the reference PNG is missing"),
            Self::Unreadable(why) => write!(f, "the reference PNG is unreadable: {why}"),
            Self::Size { expected, actual } => write!(
                f,
                "size {}x{} differs from the reference's {}x{}",
                actual.0, actual.1, expected.0, expected.1
            ),
            Self::Texels {
                differing,
                max_channel_diff,
            } => write!(
                f,
                "{differing} texels differ (largest channel difference {max_channel_diff})"
            ),
        }
    }
}

/// A failed golden check.
#[derive(Debug)]
#[non_exhaustive]
pub enum GoldenError {
    /// The canvas has no texels, so it has no PNG form.
    EmptyCanvas,
    /// Encoding a PNG, or writing a file or folder, failed.
    Write {
        /// The file or folder that could not be written.
        path: PathBuf,
        /// What went wrong.
        message: String,
    },
    /// The canvas differs from the reference; the actual and diff images
    /// were written.
    Mismatch {
        /// The reference PNG.
        golden: PathBuf,
        /// How they differ.
        mismatch: Mismatch,
        /// The rendered canvas as PNG.
        actual: PathBuf,
        /// Differing texels in red over a dimmed grey copy of the canvas.
        diff: PathBuf,
    },
}

impl fmt::Display for GoldenError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::EmptyCanvas => write!(f, "a zero-sized canvas has no golden image"),
            Self::Write { path, message } => {
                write!(f, "cannot write {}: {message}", path.display())
            }
            Self::Mismatch {
                golden,
                mismatch,
                actual,
                diff,
            } => write!(
                f,
                "golden {} does not match: {mismatch}; wrote {} and {}. \
                 If the new picture is right, bless it with {BLESS_ENV}=1 cargo test",
                golden.display(),
                actual.display(),
                diff.display()
            ),
        }
    }
}

impl std::error::Error for GoldenError {}

/// The folder actual and diff images go to by default:
/// `$CARGO_TARGET_DIR/golden`, else `golden/` in the target directory holding
/// the running executable (found by Cargo's `CACHEDIR.TAG` marker), else
/// `diegetic-golden/` in the system temporary folder.
pub fn default_output_dir() -> PathBuf {
    if let Some(dir) = std::env::var_os("CARGO_TARGET_DIR").filter(|d| !d.is_empty()) {
        return PathBuf::from(dir).join("golden");
    }
    let target = std::env::current_exe().ok().and_then(|exe| {
        exe.ancestors()
            .skip(1)
            .find(|dir| dir.join("CACHEDIR.TAG").is_file())
            .map(Path::to_path_buf)
    });
    match target {
        Some(target) => target.join("golden"),
        None => std::env::temp_dir().join("diegetic-golden"),
    }
}

/// One golden check: a reference PNG path plus options. [`assert_golden`] and
/// [`check_golden`] cover the common case.
#[derive(Clone, Debug)]
pub struct Golden {
    path: PathBuf,
    tolerance: u8,
    bless: bool,
    output_dir: Option<PathBuf>,
}

impl Golden {
    /// A check against the reference PNG at `path`: exact texels, blessing
    /// when [`BLESS_ENV`] is set, actual/diff images into
    /// [`default_output_dir`].
    pub fn new(path: impl AsRef<Path>) -> Self {
        Self {
            path: path.as_ref().to_path_buf(),
            tolerance: 0,
            bless: std::env::var_os(BLESS_ENV).is_some(),
            output_dir: None,
        }
    }

    /// Accepts channel differences (0–255, per texel and channel) up to
    /// `tolerance`, for pictures whose float maths may round differently
    /// across machines.
    pub fn with_tolerance(mut self, tolerance: u8) -> Self {
        self.tolerance = tolerance;
        self
    }

    /// Blesses (`true`) or compares (`false`) regardless of [`BLESS_ENV`].
    pub fn with_bless(mut self, bless: bool) -> Self {
        self.bless = bless;
        self
    }

    /// Writes actual and diff images into `dir` instead of
    /// [`default_output_dir`].
    pub fn with_output_dir(mut self, dir: impl AsRef<Path>) -> Self {
        self.output_dir = Some(dir.as_ref().to_path_buf());
        self
    }

    /// Blesses or compares `canvas` (see the module docs).
    pub fn check(&self, canvas: &Canvas) -> Result<(), GoldenError> {
        let Some(actual) = canvas.pixmap() else {
            return Err(GoldenError::EmptyCanvas);
        };
        let png = canvas
            .encode_png()
            .map_err(|e| write_error(&self.path, e))?;
        if self.bless {
            if let Some(dir) = self.path.parent() {
                std::fs::create_dir_all(dir).map_err(|e| write_error(dir, e))?;
            }
            return std::fs::write(&self.path, &png).map_err(|e| write_error(&self.path, e));
        }
        let expected = match std::fs::read(&self.path) {
            Ok(bytes) => tiny_skia::Pixmap::decode_png(&bytes)
                .map_err(|e| Mismatch::Unreadable(e.to_string())),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Err(Mismatch::Missing),
            Err(e) => Err(Mismatch::Unreadable(e.to_string())),
        };
        let mismatch = match &expected {
            Err(m) => m.clone(),
            Ok(e) if e.width() != actual.width() || e.height() != actual.height() => {
                Mismatch::Size {
                    expected: (e.width(), e.height()),
                    actual: (actual.width(), actual.height()),
                }
            }
            Ok(e) => {
                let (differing, max_channel_diff) =
                    compare(e.data(), actual.data(), self.tolerance);
                if differing == 0 {
                    return Ok(());
                }
                Mismatch::Texels {
                    differing,
                    max_channel_diff,
                }
            }
        };
        let (actual_path, diff_path) = self.write_failure(&png, actual, expected.ok().as_ref())?;
        Err(GoldenError::Mismatch {
            golden: self.path.clone(),
            mismatch,
            actual: actual_path,
            diff: diff_path,
        })
    }

    /// Like [`Golden::check`], but panics with the error's message: for use
    /// as an assertion in `#[test]` functions.
    ///
    /// # Panics
    ///
    /// When the check fails.
    #[track_caller]
    pub fn assert(&self, canvas: &Canvas) {
        if let Err(e) = self.check(canvas) {
            panic!("{e}");
        }
    }

    /// Writes `<stem>.actual.png` and `<stem>.diff.png`; returns their paths.
    fn write_failure(
        &self,
        png: &[u8],
        actual: &tiny_skia::Pixmap,
        expected: Option<&tiny_skia::Pixmap>,
    ) -> Result<(PathBuf, PathBuf), GoldenError> {
        let dir = self.output_dir.clone().unwrap_or_else(default_output_dir);
        std::fs::create_dir_all(&dir).map_err(|e| write_error(&dir, e))?;
        let stem = self
            .path
            .file_stem()
            .map_or_else(|| "golden".into(), |s| s.to_string_lossy());
        let actual_path = dir.join(format!("{stem}.actual.png"));
        let diff_path = dir.join(format!("{stem}.diff.png"));
        std::fs::write(&actual_path, png).map_err(|e| write_error(&actual_path, e))?;
        let same_size =
            expected.filter(|e| e.width() == actual.width() && e.height() == actual.height());
        let mut diff = actual.clone();
        let expected_px = same_size.map(|e| e.data().chunks_exact(4));
        let mut expected_px = expected_px.into_iter().flatten();
        for px in diff.data_mut().chunks_exact_mut(4) {
            let same = expected_px
                .next()
                .is_some_and(|e| channels_within(e, px, self.tolerance));
            let out = if same {
                let g = (px[0] / 4 + px[1] / 4 + px[2] / 4) / 2;
                [g, g, g, 255]
            } else {
                [255, 0, 0, 255]
            };
            px.copy_from_slice(&out);
        }
        diff.save_png(&diff_path)
            .map_err(|e| write_error(&diff_path, e))?;
        Ok((actual_path, diff_path))
    }
}

/// Blesses or compares `canvas` with the reference PNG at `path` (exact
/// texels; see the module docs).
pub fn check_golden(canvas: &Canvas, path: impl AsRef<Path>) -> Result<(), GoldenError> {
    Golden::new(path).check(canvas)
}

/// [`check_golden`] as a test assertion.
///
/// # Panics
///
/// When the canvas does not match (after writing the actual and diff images),
/// or an image cannot be written.
#[track_caller]
pub fn assert_golden(canvas: &Canvas, path: impl AsRef<Path>) {
    Golden::new(path).assert(canvas);
}

/// Texels whose channels differ by more than `tolerance`, and the largest
/// channel difference. Both buffers are RGBA8 of the same length.
fn compare(expected: &[u8], actual: &[u8], tolerance: u8) -> (usize, u8) {
    let mut differing = 0;
    let mut worst = 0;
    for (e, a) in expected.chunks_exact(4).zip(actual.chunks_exact(4)) {
        let d = e
            .iter()
            .zip(a)
            .map(|(e, a)| e.abs_diff(*a))
            .max()
            .unwrap_or(0);
        worst = worst.max(d);
        if d > tolerance {
            differing += 1;
        }
    }
    (differing, worst)
}

fn channels_within(expected: &[u8], actual: &[u8], tolerance: u8) -> bool {
    expected
        .iter()
        .zip(actual)
        .all(|(e, a)| e.abs_diff(*a) <= tolerance)
}

fn write_error(path: &Path, e: impl fmt::Display) -> GoldenError {
    GoldenError::Write {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::Color;

    fn canvas(color: u32) -> Canvas {
        let mut c = Canvas::new(6, 4).expect("canvas");
        c.clear(Color::from_rgb_u32(color));
        c
    }

    fn scratch_dir(name: &str) -> PathBuf {
        let dir = default_output_dir().join("self-test").join(name);
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    #[test]
    fn bless_then_match_then_mismatch_writes_actual_and_diff() {
        let dir = scratch_dir("cycle");
        let golden = dir.join("refs/panel.png");
        let out = dir.join("out");
        let g = Golden::new(&golden).with_output_dir(&out);
        assert!(matches!(
            g.clone().with_bless(false).check(&canvas(0x204060)),
            Err(GoldenError::Mismatch {
                mismatch: Mismatch::Missing,
                ..
            })
        ));
        g.clone()
            .with_bless(true)
            .check(&canvas(0x204060))
            .expect("bless");
        let g = g.with_bless(false);
        g.check(&canvas(0x204060)).expect("same picture matches");

        let mut changed = canvas(0x204060);
        changed.pixels_mut()[..4].copy_from_slice(&[0x22, 0x40, 0x60, 255]);
        match g.check(&changed) {
            Err(GoldenError::Mismatch {
                mismatch,
                actual,
                diff,
                ..
            }) => {
                assert_eq!(
                    mismatch,
                    Mismatch::Texels {
                        differing: 1,
                        max_channel_diff: 2
                    }
                );
                let actual = tiny_skia::Pixmap::load_png(actual).expect("actual written");
                assert_eq!(actual.data(), changed.pixels());
                let diff = tiny_skia::Pixmap::load_png(diff).expect("diff written");
                assert_eq!(&diff.data()[..4], &[255, 0, 0, 255], "differing texel red");
                assert_ne!(&diff.data()[4..8], &[255, 0, 0, 255], "same texel not red");
            }
            other => panic!("expected a texel mismatch, got {other:?}"),
        }
        g.clone()
            .with_tolerance(2)
            .check(&changed)
            .expect("within tolerance");
    }

    #[test]
    fn size_and_empty_canvas_are_errors() {
        let dir = scratch_dir("size");
        let golden = dir.join("small.png");
        let g = Golden::new(&golden).with_output_dir(&dir);
        g.clone()
            .with_bless(true)
            .check(&canvas(0x101010))
            .expect("bless");
        let big = Canvas::new(7, 4).expect("canvas");
        assert!(matches!(
            g.clone().with_bless(false).check(&big),
            Err(GoldenError::Mismatch {
                mismatch: Mismatch::Size {
                    expected: (6, 4),
                    actual: (7, 4)
                },
                ..
            })
        ));
        assert!(matches!(
            g.with_bless(false).check(&Canvas::default()),
            Err(GoldenError::EmptyCanvas)
        ));
    }
}
