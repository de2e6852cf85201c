//! Colours, radii, font sizes and spacing shared by the standard widgets.
//!
//! All lengths are in canvas texels; colours are sRGB-encoded straight alpha
//! ([`diegetic::Color`]). A widget holds the [`Theme`] it is built with
//! behind an [`Arc`], so two panels can use different themes side by side
//! while the widgets of one share a single copy: every widget built without
//! `with_theme` points at one process-wide default, and passing the same
//! `Arc<Theme>` to many `with_theme` calls shares it too.

use std::sync::{Arc, LazyLock};

use diegetic::Color;

/// Visual parameters of the standard widgets.
#[derive(Clone, Debug, PartialEq)]
pub struct Theme {
    /// Canvas / window background behind everything.
    pub background: Color,
    /// Fill of raised controls at rest (buttons, dropdown field, slider track).
    pub surface: Color,
    /// Fill of a control under a hovering pointer.
    pub surface_hover: Color,
    /// Fill of a control while pressed.
    pub surface_pressed: Color,
    /// Fill of popups (dropdown lists, menus) and text fields.
    pub popup: Color,
    /// Outline of controls at rest.
    pub border: Color,
    /// The accent: checked boxes, slider fill, selection, highlighted items.
    pub accent: Color,
    /// Text and glyphs drawn on top of `accent`.
    pub on_accent: Color,
    /// Normal text.
    pub text: Color,
    /// Secondary text: placeholders, captions.
    pub text_dim: Color,
    /// Text and outlines of disabled controls.
    pub disabled: Color,
    /// The keyboard-focus ring.
    pub focus_ring: Color,
    /// Corner radius of controls, texels.
    pub radius: f32,
    /// Width of control outlines, texels.
    pub border_width: f32,
    /// Width of the focus ring, texels.
    pub focus_width: f32,
    /// Body text size, texels (pixel height of the em box).
    pub font_size: f32,
    /// Title text size, texels.
    pub title_size: f32,
    /// Inner padding of controls, texels.
    pub padding: f32,
    /// Gap between neighbouring controls in the standard layouts, texels.
    pub spacing: f32,
    /// Minimum height of a one-line control (button, field, list item), texels.
    pub control_height: f32,
}

impl Theme {
    /// The default: a dark sci-fi terminal look (phosphor green on near-black).
    pub fn dark() -> Self {
        Self {
            background: Color::from_rgb_u32(0x0b1410),
            surface: Color::from_rgb_u32(0x14281f),
            surface_hover: Color::from_rgb_u32(0x1d3b2d),
            surface_pressed: Color::from_rgb_u32(0x0f1f18),
            popup: Color::from_rgb_u32(0x102019),
            border: Color::from_rgb_u32(0x2f6b4f),
            accent: Color::from_rgb_u32(0x39ff9c),
            on_accent: Color::from_rgb_u32(0x04140c),
            text: Color::from_rgb_u32(0xb6ffd9),
            text_dim: Color::from_rgb_u32(0x5f9c7f),
            disabled: Color::from_rgb_u32(0x3a4d44),
            focus_ring: Color::from_rgb_u32(0xffd166),
            radius: 6.0,
            border_width: 1.5,
            focus_width: 2.0,
            font_size: 18.0,
            title_size: 30.0,
            padding: 10.0,
            spacing: 10.0,
            control_height: 36.0,
        }
    }

    /// A light theme for daylight scenes and bright cockpit displays.
    pub fn light() -> Self {
        Self {
            background: Color::from_rgb_u32(0xf2f4f7),
            surface: Color::from_rgb_u32(0xffffff),
            surface_hover: Color::from_rgb_u32(0xe6ecf5),
            surface_pressed: Color::from_rgb_u32(0xd3dcea),
            popup: Color::from_rgb_u32(0xffffff),
            border: Color::from_rgb_u32(0xa9b4c4),
            accent: Color::from_rgb_u32(0x2563eb),
            on_accent: Color::from_rgb_u32(0xffffff),
            text: Color::from_rgb_u32(0x111827),
            text_dim: Color::from_rgb_u32(0x6b7280),
            disabled: Color::from_rgb_u32(0xb8bec8),
            focus_ring: Color::from_rgb_u32(0xf59e0b),
            ..Self::dark()
        }
    }
}

impl Theme {
    /// The default theme ([`Theme::dark`]) shared by every widget built
    /// without `with_theme`: one allocation per process, not one copy per
    /// widget.
    pub(crate) fn shared_default() -> Arc<Self> {
        static DEFAULT: LazyLock<Arc<Theme>> = LazyLock::new(|| Arc::new(Theme::default()));
        Arc::clone(&DEFAULT)
    }
}

impl Default for Theme {
    fn default() -> Self {
        Self::dark()
    }
}
