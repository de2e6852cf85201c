//! Splines and what is drawn along them: frames, fast paths against
//! brute-force oracles, invariants, text on a path and `CurvedLabel`.
//!
//! One test binary per area (each module below used to be a binary of its
//! own): fewer binaries to link when the library changes.

#[path = "../a11y_support/mod.rs"]
mod a11y_support;
mod support;

mod curved_label;
mod frames;
mod invariants;
mod oracles;
mod text_on_path;
