//! The main example: an old TV whose bulged CRT screen shows a game menu. A
//! scripted camera ray hovers, clicks the resolution dropdown (its list opens
//! on the same screen), picks an item, unticks a checkbox, drags the volume
//! slider and types a name — all through the CRT effect's warp.
//!
//! `cargo run --release --example tv_menu` prints one block per step (pointer
//! texel, widget hit, actions, repainted area) and writes PNGs of the UI
//! texture and of a software-rendered 3D view under `target/tv_menu/`.

#[path = "../common/view.rs"]
mod view;

#[path = "../common/menu.rs"]
mod menu;
mod scene;
mod script;

use std::process::ExitCode;

fn main() -> ExitCode {
    let out = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/tv_menu");
    let report = match script::run(Some(&out)) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("tv_menu failed: {e}");
            return ExitCode::FAILURE;
        }
    };
    for (i, step) in report.steps.iter().enumerate() {
        println!("step {i}: {}", step.name);
        match step.texel {
            Some(t) => println!(
                "  pointer texel: ({:.1}, {:.1}), aimed at ({:.1}, {:.1})",
                t.x,
                t.y,
                step.aimed.map_or(f32::NAN, |a| a.x),
                step.aimed.map_or(f32::NAN, |a| a.y)
            ),
            None => println!("  pointer texel: -"),
        }
        // Type names carry the module path; the last segment reads best.
        let hit = step.hit.map(|t| t.rsplit("::").next().unwrap_or(t));
        println!("  widget hit: {}", hit.unwrap_or("-"));
        if step.actions.is_empty() {
            println!("  actions: none");
        }
        for a in &step.actions {
            println!("  action: {:?} from {:?}", a.action, a.widget);
        }
        let rects: Vec<String> = step
            .damage
            .iter()
            .map(|r| format!("{}x{}@({},{})", r.width, r.height, r.x, r.y))
            .collect();
        println!(
            "  repainted: {:.1}% of the canvas in {} rect(s) {}",
            step.damage_fraction() * 100.0,
            step.damage.len(),
            rects.join(" ")
        );
    }
    println!("summary: {:?}", script::summary(&report));
    for path in &report.images {
        println!("wrote {}", path.display());
    }
    ExitCode::SUCCESS
}
