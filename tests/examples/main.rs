//! The examples' scripted sessions, run without writing images: what their
//! rays did is what the scripts say.
//!
//! One test binary per area (each module below used to be a binary of its
//! own): fewer binaries to link when the library changes.

// Shared by tv_menu and vr_panel, which both aim rays from a camera.
#[allow(dead_code, reason = "each example uses a subset")]
#[path = "../../examples/common/view.rs"]
mod view;

mod tv_menu;
mod vr_panel;
