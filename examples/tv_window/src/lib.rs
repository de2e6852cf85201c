//! The `tv_menu` scene in a window: the library behind the `tv_window`
//! binary, split so that its tests can drive everything but the window.
//!
//! - [`app`]: the panel, the orbit camera, input in window pixels → rays
//!   and keys, the frame step, the accessibility tree in window pixels.
//! - [`render`]: wgpu — the cabinet lit simply, the screen with the CRT
//!   effect per fragment (the library's `CRT_WGSL_MATH`) sampling the UI
//!   texture through its mip chain (regenerated inside the damage only),
//!   into an offscreen frame that is shown and can be saved as PNG.
//! - [`script`]: scripted input (`--script`), for the CI test and the
//!   README picture.
//! - [`orbit`]: the camera.

#![forbid(unsafe_code)]

pub mod app;
#[path = "../../common/menu.rs"]
pub mod menu;
pub mod orbit;
pub mod render;
#[path = "../../tv_menu/scene.rs"]
pub mod scene;
pub mod script;
