//! Writes the paper's Figure 1 steps of the CRT effect over the examples' game
//! menu (the real widget UI of `tv_menu`, rendered with `Ui::render`):
//! curvature, pixelation, noise, stripes, displacement/freeze and the combined
//! picture, as PNGs under `target/crt_steps/`, next to the plain UI texture.
//!
//! `cargo run --release --example crt_steps`

// The shared menu module also serves `tv_menu`, which reads every widget id;
// this example only hovers one button.
#[allow(
    dead_code,
    reason = "shared with other binaries; this one uses a subset"
)]
#[path = "common/menu.rs"]
mod menu;

use std::path::PathBuf;
use std::process::ExitCode;

use diegetic::effects::{CanvasRef, Crt, render_cpu};
use diegetic::{Canvas, PointerId, PointerInput, Size};

/// Effect time (seconds) of every still; chosen outside a freeze so the
/// displacement step shows shifted bands.
const TIME: f32 = 1.3;

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("crt_steps: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let (mut ui, ids) = menu::build_menu()?;
    // A hovered button, so the stills show a live menu rather than a mock-up.
    ui.update();
    let hover = ui
        .rect(ids.new_game)
        .ok_or("the menu has no NEW GAME button")?;
    ui.pointer_event(PointerId::MOUSE, PointerInput::Move, hover.center());
    ui.render();
    let canvas = ui.canvas();
    let (w, h) = (canvas.width(), canvas.height());

    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/crt_steps");
    std::fs::create_dir_all(&dir)?;
    let ui_path = dir.join("0_ui_texture.png");
    canvas.save_png(&ui_path)?;
    println!("{}", ui_path.display());

    let src = CanvasRef::new(canvas.pixels(), w, h)?;
    let size = Size::new(w as f32, h as f32);
    // The effect's output is opaque RGBA8 of the canvas's layout.
    let mut out = Canvas::new(w, h)?;
    for (i, (name, crt)) in Crt::paper_steps().iter().enumerate() {
        let frame = crt.frame(TIME, size);
        render_cpu(&frame, src, out.pixels_mut(), w, h)?;
        let path = dir.join(format!("{}_{name}.png", i + 1));
        out.save_png(&path)?;
        println!("{}", path.display());
    }
    Ok(())
}
