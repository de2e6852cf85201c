//! The fuzz checkers on stable: each over its committed corpus
//! (`fuzz/corpus/<target>/`), fixed-seed random bytes and a proptest budget;
//! and regression tests for what the fuzz targets found.
//!
//! One test binary per area (each module below used to be a binary of its
//! own): fewer binaries to link when the library changes.

mod checks;

mod big_tree;
mod canvas;
mod crt;
mod damage;
mod events;
mod font;
mod hit_test;
mod image;
mod raycast;
mod regressions;
mod spline;
mod terrain;
mod text;
