//! Memory bounds (see the crate docs, "Memory bounds"): every bounded cache
//! driven past its bound, and long soak runs whose heap must plateau.
//!
//! One test binary per area (each module below used to be a binary of its
//! own): fewer binaries to link when the library changes.

#[path = "../a11y_support/mod.rs"]
mod a11y_support;
mod heap_counter;

mod cache_limits;
mod soak;
