//! The standard widgets through the public API: input, layout, looks
//! (golden images), repaint, accessibility roles and `Send`.
//!
//! One test binary for the crate (each module below used to be a binary of
//! its own): fewer binaries to link when the library changes.

#[path = "../../../tests/support/alloc_counter.rs"]
mod alloc_counter;
#[path = "../common/mod.rs"]
mod common;

mod animation;
mod animation_props;
mod button;
mod containers;
mod display;
mod dropdown;
mod golden;
mod ime;
mod keyboard;
mod partial_repaint;
mod repaint;
mod scroll_stick;
mod scroll_view;
mod send;
mod slider;
mod text_editor_props;
mod text_input;
mod toggles;
