//! Accessibility: the AccessKit tree, its bounds, names and actions.
//!
//! One test binary per area (each module below used to be a binary of its
//! own): fewer binaries to link when the library changes.

#[path = "../a11y_support/mod.rs"]
mod a11y_support;
#[path = "../support/alloc_counter.rs"]
mod alloc_counter;

mod bounds;
mod names;
mod updates;
mod widgets;
