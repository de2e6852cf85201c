//! Spline pictures drawn with diegetic's own painter, written as PNGs under
//! `target/splines/`:
//!
//! - `figure8.png`: the seed paper's Figure 8 — a cubic C2 spline F through
//!   points with its first and second derivatives F′ and F″ (see `figure8.rs`);
//! - `curved_text.png`: text along splines — align, stretch, both sides, a
//!   tight bend, a closed circle (see `curved_text.rs`).
//!
//! `cargo run --release --example splines`

mod curved_text;
mod figure8;

use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Writes one picture to the given path.
type Writer = fn(&Path) -> Result<(), String>;

/// Every picture: file name and writer.
const PICTURES: &[(&str, Writer)] = &[
    ("figure8.png", figure8::write),
    ("curved_text.png", curved_text::write),
];

fn main() -> ExitCode {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/splines");
    if let Err(e) = std::fs::create_dir_all(&dir) {
        eprintln!("splines: {}: {e}", dir.display());
        return ExitCode::FAILURE;
    }
    for &(name, write) in PICTURES {
        let path = dir.join(name);
        match write(&path) {
            Ok(()) => println!("wrote {}", path.display()),
            Err(e) => {
                eprintln!("splines: {name}: {e}");
                return ExitCode::FAILURE;
            }
        }
    }
    ExitCode::SUCCESS
}
