//! Performance figures for diegetic, printed as `key: value` lines.
//!
//! `cargo run --release --example perf_report [-- SECTION]` (from the
//! repository root: this crate is a default member of the workspace); with no section,
//! every section runs. Figures are ratios against baselines measured in the same
//! run wherever possible, because absolute times drift on shared machines.

mod a11y;
// The counting global allocator the allocation tests use too.
#[path = "../../../tests/support/alloc_counter.rs"]
mod alloc_counter;
mod crt;
mod frame;
mod hittest;
// The hit tests' `Placed` widget (fixed child rects); the rest is unused here.
#[path = "../../../tests/support/hit_tree.rs"]
mod hit_tree;
// The examples' game menu (the `crt` section's hover frame); only part of it is used here.
#[allow(
    dead_code,
    reason = "shared with other binaries; this one uses a subset"
)]
#[path = "../../../examples/common/menu.rs"]
mod menu;
mod raycast;
mod render;
mod road;
mod scroll;
mod spline;
mod text_path;
mod text_shape;
mod tree;

use std::process::ExitCode;

/// A named section of the report.
struct Section {
    name: &'static str,
    run: fn(),
}

const SECTIONS: &[Section] = &[
    Section {
        name: "raycast",
        run: raycast::run,
    },
    Section {
        name: "crt",
        run: crt::run,
    },
    Section {
        name: "render",
        run: render::run,
    },
    Section {
        name: "hittest",
        run: hittest::run,
    },
    Section {
        name: "a11y",
        run: a11y::run,
    },
    Section {
        name: "tree",
        run: tree::run,
    },
    Section {
        name: "frame",
        run: frame::run,
    },
    Section {
        name: "scroll",
        run: scroll::run,
    },
    Section {
        name: "spline",
        run: spline::run,
    },
    Section {
        name: "road",
        run: road::run,
    },
];

fn main() -> ExitCode {
    let wanted: Vec<String> = std::env::args().skip(1).collect();
    let mut ran = 0;
    println!("# timing: {}", diegetic_benches::clock());
    for s in SECTIONS {
        if wanted.is_empty() || wanted.iter().any(|w| w == s.name) {
            println!("# section {}", s.name);
            (s.run)();
            ran += 1;
        }
    }
    if ran == 0 {
        let names: Vec<_> = SECTIONS.iter().map(|s| s.name).collect();
        eprintln!("unknown section(s) {wanted:?}; known: {names:?}");
        return ExitCode::FAILURE;
    }
    ExitCode::SUCCESS
}
