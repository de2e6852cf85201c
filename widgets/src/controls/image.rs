//! `Image`: shows a [`diegetic::ImageData`] (premultiplied RGBA) in its rect.

use std::sync::Arc;

use diegetic::glam::Vec2;
use diegetic::{AccessCtx, BoxConstraints, ImageQuality, LayoutCtx, PaintCtx, Rect, Size, Widget};

/// How an [`Image`] maps its pixels onto the widget rect.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum ImageFit {
    /// Stretch to fill the rect exactly (aspect ratio not kept).
    Fill,
    /// Scale uniformly to fit entirely inside the rect, centred (letterboxed).
    #[default]
    Contain,
    /// Scale uniformly to cover the whole rect, centred; the overflow is clipped.
    Cover,
    /// One image pixel per canvas texel, centred; the overflow is clipped.
    None,
}

/// The destination rect (canvas texels) for an image of `width × height`
/// pixels fitted into `area` by `fit`. May extend past `area` for
/// [`ImageFit::Cover`] and [`ImageFit::None`]; callers clip to `area`.
pub(crate) fn fit_rect(width: u32, height: u32, area: Rect, fit: ImageFit) -> Rect {
    let (iw, ih) = (width as f32, height as f32);
    if iw <= 0.0 || ih <= 0.0 || area.is_empty() {
        return Rect::from_min_max(area.min, area.min);
    }
    let size = match fit {
        ImageFit::Fill => return area,
        ImageFit::None => Vec2::new(iw, ih),
        ImageFit::Contain => {
            let s = (area.width() / iw).min(area.height() / ih);
            Vec2::new(iw * s, ih * s)
        }
        ImageFit::Cover => {
            let s = (area.width() / iw).max(area.height() / ih);
            Vec2::new(iw * s, ih * s)
        }
    };
    let min = area.center() - size / 2.0;
    // Whole-texel origins keep unscaled images sharp; scaled ones gain nothing
    // from fractional placement either.
    Rect::from_min_max(min.round(), (min + size).round())
}

/// A picture: an RGBA [`diegetic::ImageData`] drawn with a fit mode
/// ([`ImageFit::Contain`] by default) and a sampling quality. The image is
/// shared (`Arc`), so many widgets can show one texture without copies.
///
/// Size: [`Image::with_size`], else the image's own pixel size, clamped to
/// the constraints. Not interactive.
///
/// ```
/// use diegetic_widgets::{Image, ImageFit};
///
/// let px = [255u8, 0, 0, 255].repeat(4);
/// let pixels = diegetic::ImageData::from_straight_rgba(2, 2, &px).expect("2×2 RGBA");
/// let logo = Image::new(pixels).with_fit(ImageFit::Cover).with_alt("Company logo");
/// assert_eq!(logo.fit(), ImageFit::Cover);
/// ```
#[derive(Debug)]
pub struct Image {
    image: Arc<diegetic::ImageData>,
    fit: ImageFit,
    quality: ImageQuality,
    size: Option<Size>,
    alt: String,
    opacity: f32,
}

impl Image {
    /// A widget showing `image`.
    pub fn new(image: impl Into<Arc<diegetic::ImageData>>) -> Self {
        Self {
            image: image.into(),
            fit: ImageFit::default(),
            quality: ImageQuality::Bilinear,
            size: None,
            alt: String::new(),
            opacity: 1.0,
        }
    }

    /// Builder: the fit mode.
    pub fn with_fit(mut self, fit: ImageFit) -> Self {
        self.fit = fit;
        self
    }

    /// Builder: the sampling quality ([`ImageQuality::Nearest`] for pixel art).
    pub fn with_quality(mut self, quality: ImageQuality) -> Self {
        self.quality = quality;
        self
    }

    /// Builder: the preferred widget size in texels (instead of the image's size).
    pub fn with_size(mut self, size: Size) -> Self {
        self.size = Some(size);
        self
    }

    /// Builder: the text alternative read by screen readers.
    pub fn with_alt(mut self, alt: impl Into<String>) -> Self {
        self.alt = alt.into();
        self
    }

    /// Builder: opacity in `0.0..=1.0` (clamped; NaN means opaque).
    pub fn with_opacity(mut self, opacity: f32) -> Self {
        self.set_opacity(opacity);
        self
    }

    /// The image shown.
    pub fn image(&self) -> &Arc<diegetic::ImageData> {
        &self.image
    }

    /// Replaces the image (through `downcast_mut`, which relays out and repaints).
    pub fn set_image(&mut self, image: impl Into<Arc<diegetic::ImageData>>) {
        self.image = image.into();
    }

    /// The fit mode.
    pub fn fit(&self) -> ImageFit {
        self.fit
    }

    /// Changes the fit mode.
    pub fn set_fit(&mut self, fit: ImageFit) {
        self.fit = fit;
    }

    /// Changes the opacity (see [`Image::with_opacity`]).
    pub fn set_opacity(&mut self, opacity: f32) {
        self.opacity = if opacity.is_nan() {
            1.0
        } else {
            opacity.clamp(0.0, 1.0)
        };
    }

    /// Where the image lands for a widget at `rect` (canvas texels), before
    /// clipping to `rect`.
    pub fn image_rect(&self, rect: Rect) -> Rect {
        fit_rect(self.image.width(), self.image.height(), rect, self.fit)
    }
}

impl Widget for Image {
    fn layout(&mut self, _cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        let natural = self.size.unwrap_or(Size::new(
            self.image.width() as f32,
            self.image.height() as f32,
        ));
        bc.constrain(natural)
    }

    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let rect = cx.rect();
        let dest = self.image_rect(rect);
        let opacity = if cx.is_disabled() {
            self.opacity * 0.4
        } else {
            self.opacity
        };
        let p = cx.painter();
        p.push_clip(rect);
        p.draw_image_with_opacity(&self.image, dest, self.quality, opacity);
        p.pop_clip();
    }

    fn accessibility_role(&self) -> diegetic::accesskit::Role {
        diegetic::accesskit::Role::Image
    }

    fn accessibility(&mut self, _cx: &mut AccessCtx<'_>, node: &mut diegetic::accesskit::Node) {
        if !self.alt.is_empty() {
            node.set_label(self.alt.as_str());
        }
    }

    // Pointer-transparent (display only): a press on it reaches what lies below.
    fn accepts_pointer(&self) -> bool {
        false
    }
}
