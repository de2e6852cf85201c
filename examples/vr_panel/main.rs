//! A curved VR settings panel around a standing user (a `CylinderSurface`,
//! inward-facing): the left and the right hand laser each drag their own
//! slider at the same time — the right one past the slider's end and on past
//! the panel's edge, where the capture keeps the drag alive — then the gaze
//! rests on "Resume" until its dwell click fires, once; last the right hand
//! clicks the caption curving over the master-level dial.
//!
//! `cargo run --release --example vr_panel` prints one line block per pointer
//! sample (pointer, texel, widget hit, actions, repainted area) and writes PNGs
//! of the UI texture and of a software-rendered 3D view under `target/vr_panel/`.

// Shared with tv_menu, which also aims rays from its camera (`Camera::ray_to`).
#[allow(
    dead_code,
    reason = "shared with other binaries; this one uses a subset"
)]
#[path = "../common/view.rs"]
mod view;

mod gauge;
mod keyboard;
mod scene;
mod script;

use std::process::ExitCode;

fn main() -> ExitCode {
    let out = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/vr_panel");
    let report = match script::run(Some(&out)) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("vr_panel failed: {e}");
            return ExitCode::FAILURE;
        }
    };
    let (w, h) = scene::canvas_size();
    println!(
        "panel: cylinder r = {} m, arc = {}°, height = {} m; canvas {w}×{h} texels",
        scene::RADIUS,
        scene::ARC_DEG,
        scene::HEIGHT
    );
    let name = |id| report.vr.name_of(id).unwrap_or("?");
    for (i, step) in report.steps.iter().enumerate() {
        let who = step.pointer.map_or("-", script::pointer_name);
        println!("step {i:2} [{who}] {}", step.name);
        if let (Some(aimed), Some(contact)) = (step.aimed, step.contact) {
            let texel = step
                .texel
                .map_or("-".to_string(), |t| format!("({:.1}, {:.1})", t.x, t.y));
            println!(
                "  texel: {texel} via {contact:?} (aimed at ({:.1}, {:.1}))",
                aimed.x, aimed.y
            );
            let hit = step.hovered.map_or("-", name);
            let captured = step
                .captured
                .map_or(String::new(), |c| format!(", captured by {}", name(c)));
            println!("  widget hit: {hit}{captured}");
        }
        if let Some(d) = step.dwell {
            println!(
                "  dwell on {}: {:.0} %{}",
                name(d.target),
                d.progress * 100.0,
                if d.fired { " (fired)" } else { "" }
            );
        }
        for a in &step.actions {
            println!("  action: {:?} from {}", a.action, name(a.widget));
        }
        if step.actions.is_empty() {
            println!("  actions: none");
        }
        println!(
            "  repainted: {:.2} % of the canvas in {} rect(s)",
            step.damage_fraction() * 100.0,
            step.damage.len()
        );
    }
    println!(
        "final: Music = {:.2}, Effects = {:.2}",
        report.slider_value(report.vr.music).unwrap_or(f32::NAN),
        report.slider_value(report.vr.effects).unwrap_or(f32::NAN)
    );
    println!(
        "keyboard tray: a fingertip poked the name field, 4 keys and \"Done\" ({} presses); \
         the name field reads {:?}{}; \"Done\" clicked {} time(s)",
        report.typing.presses,
        report.typing.name,
        if report.typing.focus_kept {
            ", focus stayed on it while typing"
        } else {
            ""
        },
        report
            .typing
            .clicked
            .iter()
            .filter(|&&w| w == report.tray.done)
            .count()
    );
    for path in &report.images {
        println!("wrote {}", path.display());
    }
    ExitCode::SUCCESS
}
