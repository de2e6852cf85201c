//! Input: pointer routing, focus, popups and hit testing against an oracle.
//!
//! One test binary per area (each module below used to be a binary of its
//! own): fewer binaries to link when the library changes.

#[path = "../common/mod.rs"]
mod common;
#[path = "../support/hit_tree.rs"]
mod hit_tree;

mod focus;
mod hit_oracle;
mod multi_click;
mod pointer;
mod popup;
