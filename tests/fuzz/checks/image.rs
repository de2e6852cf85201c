//! Checker `image`: `ImageData` built from arbitrary sizes and bytes
//! (`from_premultiplied`, `from_straight_rgba`, `decode_png` of arbitrary and
//! PNG-signed bytes), then drawn scaled into arbitrary (NaN, infinite, huge,
//! negative) rects with either quality and any opacity.
//!
//! Invariants: no panic; a constructor succeeds exactly when both sides are
//! at most `MAX_CANVAS_SIDE` and the data has `width * height * 4` bytes,
//! and otherwise returns the documented error; stored texels are
//! premultiplied (no channel above alpha); a decoded PNG's data matches its
//! size; drawing keeps the canvas premultiplied, and repainting any sub-rect
//! gives the bytes of the full repaint.

use arbitrary::{Result, Unstructured};
use diegetic::render::{MAX_CANVAS_SIDE, PaintScratch};
use diegetic::{Canvas, Color, ImageData, ImageQuality, PixelRect, Rect, RenderError, TextSystem};

use super::common::wild_f32;

const PNG_SIGNATURE: [u8; 8] = [0x89, b'P', b'N', b'G', 0x0d, 0x0a, 0x1a, 0x0a];
/// Canvas the images are drawn into, texels.
const W: u32 = 48;
const H: u32 = 40;

#[derive(Debug)]
struct Draw {
    dest: Rect,
    quality: ImageQuality,
    opacity: f32,
}

#[derive(Debug)]
struct Input {
    width: u32,
    height: u32,
    /// Data length: exact, or any.
    len: usize,
    bytes: Vec<u8>,
    png: Vec<u8>,
    draws: Vec<Draw>,
    sub: PixelRect,
}

fn side(u: &mut Unstructured<'_>) -> Result<u32> {
    Ok(match u.int_in_range(0u8..=15)? {
        0 => 0,
        1 => MAX_CANVAS_SIDE,
        2 => MAX_CANVAS_SIDE + 1,
        3 => u32::MAX,
        4 => u.arbitrary()?,
        _ => u.int_in_range(1..=24)?,
    })
}

fn coord(u: &mut Unstructured<'_>, lo: i32, hi: i32) -> Result<f32> {
    let v = super::common::half(u, lo, hi)?;
    wild_f32(u, v)
}

fn decode(data: &[u8]) -> Result<Input> {
    let mut u = Unstructured::new(data);
    let (width, height) = (side(&mut u)?, side(&mut u)?);
    let exact = u128::from(width) * u128::from(height) * 4;
    let len = if exact <= 24 * 24 * 4 && !u.ratio(1, 6)? {
        exact as usize
    } else {
        u.int_in_range(0..=2400)?
    };
    let bytes: Vec<u8> = (0..len)
        .map(|_| u.arbitrary::<u8>())
        .collect::<Result<_>>()?;
    let n = u.int_in_range(0..=4)?;
    let mut draws = Vec::with_capacity(n);
    for _ in 0..n {
        let opacity = f32::from(u8::MAX - u.arbitrary::<u8>()?) / 200.0;
        draws.push(Draw {
            dest: Rect::new(
                coord(&mut u, -20, 60)?,
                coord(&mut u, -20, 60)?,
                coord(&mut u, -5, 80)?,
                coord(&mut u, -5, 80)?,
            ),
            quality: if u.arbitrary()? {
                ImageQuality::Nearest
            } else {
                ImageQuality::Bilinear
            },
            opacity: wild_f32(&mut u, opacity)?,
        });
    }
    let sub = PixelRect::new(
        u.int_in_range(0..=W)?,
        u.int_in_range(0..=H)?,
        u.int_in_range(0..=W)?,
        u.int_in_range(0..=H)?,
    );
    let mut png = Vec::new();
    if u.arbitrary()? {
        png.extend_from_slice(&PNG_SIGNATURE);
    }
    png.extend_from_slice(u.take_rest());
    Ok(Input {
        width,
        height,
        len,
        bytes,
        png,
        draws,
        sub,
    })
}

fn assert_premultiplied(data: &[u8], what: &str) {
    for (i, p) in data.chunks_exact(4).enumerate() {
        assert!(
            p[0] <= p[3] && p[1] <= p[3] && p[2] <= p[3],
            "{what}: texel {i} {p:?} is not premultiplied"
        );
    }
}

/// What a constructor must return for these sizes and length.
fn expect_result(
    width: u32,
    height: u32,
    len: usize,
    got: &std::result::Result<ImageData, RenderError>,
) {
    let too_large = width > MAX_CANVAS_SIDE || height > MAX_CANVAS_SIDE;
    let exact = u128::from(width) * u128::from(height) * 4;
    match got {
        Ok(img) => {
            assert!(
                !too_large && exact == len as u128,
                "accepted {width}x{height}, {len} bytes"
            );
            assert_eq!((img.width(), img.height()), (width, height));
            assert_eq!(img.data().len(), len);
            assert_premultiplied(img.data(), "image");
        }
        Err(RenderError::TooLarge { .. }) => assert!(too_large),
        Err(RenderError::BadPixelData { expected, actual }) => {
            assert!(!too_large);
            assert_eq!((*expected as u128, *actual), (exact, len));
        }
        Err(e) => panic!("unexpected error {e:?}"),
    }
}

fn paint(p: &mut diegetic::Painter<'_>, images: &[ImageData], draws: &[Draw]) {
    for img in images {
        for d in draws {
            p.draw_image_with_opacity(img, d.dest, d.quality, d.opacity);
        }
    }
}

pub fn check(data: &[u8]) {
    let Ok(input) = decode(data) else {
        return;
    };
    super::common::debug_input(&input);
    let (w, h, len) = (input.width, input.height, input.len);
    let pre = ImageData::from_premultiplied(w, h, input.bytes.clone());
    expect_result(w, h, len, &pre);
    let straight = ImageData::from_straight_rgba(w, h, &input.bytes);
    expect_result(w, h, len, &straight);
    let mut images: Vec<ImageData> = [pre, straight].into_iter().filter_map(|r| r.ok()).collect();
    match ImageData::decode_png(&input.png) {
        Ok(img) => {
            let (iw, ih) = (img.width(), img.height());
            assert!(iw <= MAX_CANVAS_SIDE && ih <= MAX_CANVAS_SIDE);
            assert_eq!(img.data().len() as u64, iw as u64 * ih as u64 * 4);
            assert_premultiplied(img.data(), "decoded PNG");
            // Drawing a big decoded image is correct but slow; keep small ones.
            if iw as u64 * ih as u64 <= 64 * 64 {
                images.push(img);
            }
        }
        Err(RenderError::Png(_)) | Err(RenderError::TooLarge { .. }) => {}
        Err(e) => panic!("unexpected PNG error {e:?}"),
    }
    if images.is_empty() || input.draws.is_empty() {
        return;
    }
    let mut text = TextSystem::without_fonts();
    let mut scratch = PaintScratch::new();
    let mut full = Canvas::new(W, H).expect("small canvas");
    let bg = Color::from_rgb_u32(0x204060).with_alpha(128);
    full.repaint_rect_in_place(
        PixelRect::new(0, 0, W, H),
        bg,
        &mut text,
        &mut scratch.masks,
        |p| paint(p, &images, &input.draws),
    );
    assert_premultiplied(full.pixels(), "canvas");
    let mut part = full.clone();
    part.repaint_rect(input.sub, bg, &mut text, &mut scratch, |p| {
        paint(p, &images, &input.draws)
    });
    assert!(
        part.pixels() == full.pixels(),
        "repainting {:?} changed the canvas",
        input.sub
    );
}
