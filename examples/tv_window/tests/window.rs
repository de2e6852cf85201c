//! The windowed host for real: the `tv_window` binary under Xvfb on the
//! Vulkan device there is (lavapipe in CI), driven by the tour script in
//! window pixels. Checks (a) the actions it printed, (b) that its picture of
//! the open dropdown list matches the CPU reference (the canvas through the
//! CPU CRT, seen through the same camera ray by ray), (c) that after an idle
//! second a frame uploads nothing.
//!
//! Starts its own Xvfb (`DISPLAY` is used when Xvfb is missing). Skips
//! without a display server unless `DIEGETIC_REQUIRE_GPU=1` (CI), where it
//! fails instead.

use std::io::Read;
use std::path::PathBuf;
use std::process::{Command as Process, Stdio};
use std::time::{Duration, Instant};

use diegetic::Rect;
use diegetic::effects::{CanvasRef, render_cpu};
use diegetic::glam::Vec2;
use diegetic_tv_window::app::TvApp;
use diegetic_tv_window::script::{Command, run_headless, to_text, tour};

const SIZE: (u32, u32) = (800, 600);

#[path = "../../common/xvfb.rs"]
mod xvfb;
use xvfb::required;

struct Run {
    stdout: String,
    stderr: String,
    shot: PathBuf,
    last: PathBuf,
}

fn run_window(commands_for: impl Fn(PathBuf) -> Vec<Command>) -> Option<Run> {
    let (xvfb, display) = xvfb::display_or_skip(90..140)?;
    let dir = std::env::temp_dir().join(format!("diegetic-tv-window-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let shot = dir.join("list.png");
    let last = dir.join("last.png");
    let script = dir.join("tour.script");
    std::fs::write(&script, to_text(&commands_for(shot.clone()))).expect("script");
    let mut child = Process::new(env!("CARGO_BIN_EXE_tv_window"))
        .arg("--size")
        .arg(format!("{}x{}", SIZE.0, SIZE.1))
        .arg("--script")
        .arg(&script)
        .arg("--screenshot")
        .arg(&last)
        .env("DISPLAY", &display)
        .env_remove("WAYLAND_DISPLAY")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start tv_window");
    let (mut out, mut err) = (
        child.stdout.take().expect("stdout"),
        child.stderr.take().expect("stderr"),
    );
    let reader = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = out.read_to_string(&mut s);
        s
    });
    let err_reader = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = err.read_to_string(&mut s);
        s
    });
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().expect("wait") {
            break s;
        }
        if start.elapsed() > Duration::from_secs(300) {
            let _ = child.kill();
            panic!("tv_window did not finish in 5 minutes");
        }
        std::thread::sleep(Duration::from_millis(50));
    };
    let stdout = reader.join().unwrap_or_default();
    let stderr = err_reader.join().unwrap_or_default();
    if !status.success() && !required() && stderr.contains("adapter") {
        eprintln!("skipped: no Vulkan adapter for the window: {stderr}");
        return None;
    }
    assert!(
        status.success(),
        "tv_window failed: {status}\n{stderr}\n{stdout}"
    );
    drop(xvfb);
    Some(Run {
        stdout,
        stderr,
        shot,
        last,
    })
}

/// The CPU reference of what the window shows at window pixel `p`: the ray
/// through it, the screen's UV there, the CPU CRT image sampled bilinearly.
fn reference_at(app: &TvApp, shown: &[u8], p: Vec2) -> Option<[f32; 3]> {
    let ray = app.orbit().ray(p, app.viewport());
    let hit = app.panel().surface().cast(&ray)?;
    let (w, h) = app.canvas_size();
    let x = (hit.uv.x * w as f32 - 0.5).clamp(0.0, (w - 1) as f32);
    let y = (hit.uv.y * h as f32 - 0.5).clamp(0.0, (h - 1) as f32);
    let (x0, y0) = (x.floor() as u32, y.floor() as u32);
    let (x1, y1) = ((x0 + 1).min(w - 1), (y0 + 1).min(h - 1));
    let (tx, ty) = (x - x0 as f32, y - y0 as f32);
    let at = |x: u32, y: u32, c: usize| f32::from(shown[((y * w + x) * 4) as usize + c]);
    let mut out = [0.0; 3];
    for (c, o) in out.iter_mut().enumerate() {
        let top = at(x0, y0, c) * (1.0 - tx) + at(x1, y0, c) * tx;
        let bottom = at(x0, y1, c) * (1.0 - tx) + at(x1, y1, c) * tx;
        *o = top * (1.0 - ty) + bottom * ty;
    }
    Some(out)
}

/// Mean over the pixels of `region` of the largest channel difference
/// between the screenshot and the CPU reference of `app`'s current frame.
fn mean_difference(app: &TvApp, shot: &tiny_skia::Pixmap, region: Rect) -> f32 {
    let frame = app.panel().effect_frame().expect("effect");
    let canvas = app.canvas();
    let (w, h) = (canvas.width(), canvas.height());
    let mut shown = vec![0u8; canvas.pixels().len()];
    render_cpu(
        &frame,
        CanvasRef::new(canvas.pixels(), w, h).expect("canvas"),
        &mut shown,
        w,
        h,
    )
    .expect("cpu crt");
    let (mut sum, mut n) = (0.0, 0u32);
    for y in region.min.y as u32..region.max.y as u32 {
        for x in region.min.x as u32..region.max.x as u32 {
            let p = Vec2::new(x as f32 + 0.5, y as f32 + 0.5);
            let Some(r) = reference_at(app, &shown, p) else {
                continue;
            };
            let Some(px) = shot.pixel(x, y) else {
                continue;
            };
            let got = [px.red(), px.green(), px.blue()].map(f32::from);
            sum += (0..3).map(|c| (got[c] - r[c]).abs()).fold(0.0, f32::max);
            n += 1;
        }
    }
    assert!(n > 1000, "only {n} pixels compared");
    sum / n as f32
}

#[test]
fn the_window_host_replays_the_tour_and_shows_what_the_cpu_reference_shows() {
    // The tour, then a window resize: the last frame has the new size.
    let resized = (640, 480);
    let Some(run) = run_window(|shot| {
        let mut c = tour(SIZE.0, SIZE.1, Some(shot)).expect("tour");
        c.extend([Command::Resize(resized.0, resized.1), Command::Wait(5)]);
        c
    }) else {
        return;
    };
    let context = || format!("stdout:\n{}\nstderr:\n{}", run.stdout, run.stderr);
    // (a) The actions, in order.
    let actions: Vec<&str> = run
        .stdout
        .lines()
        .filter_map(|l| l.strip_prefix("action: "))
        .collect();
    assert_eq!(
        actions,
        [
            "Clicked CONTINUE",
            "Selected Resolution 1280 × 720",
            "TextChanged Name \"ADA\"",
            "Submitted Name \"ADA\"",
        ],
        "{}",
        context()
    );
    // Uploads: the whole canvas once, then the damage only; (c) after the
    // idle second nothing.
    let uploads: Vec<u64> = run
        .stdout
        .lines()
        .filter_map(|l| l.strip_prefix("frame "))
        .filter_map(|l| l.split("uploaded ").nth(1)?.split(' ').next()?.parse().ok())
        .collect();
    assert_eq!(uploads.first(), Some(&(640 * 480 * 4)), "{}", context());
    assert!(uploads.iter().skip(1).any(|b| *b > 0 && *b < 640 * 480 * 4));
    assert_eq!(
        uploads.last(),
        Some(&0),
        "the frame after an idle second uploaded: {}",
        context()
    );
    assert!(run.last.exists() && run.shot.exists());

    // (b) The open list where the CPU reference puts it: replay the tour
    // headless up to the screenshot.
    let commands = tour(SIZE.0, SIZE.1, Some(run.shot.clone())).expect("tour");
    let mut app = TvApp::new(SIZE.0, SIZE.1).expect("app");
    for c in commands
        .iter()
        .take_while(|c| !matches!(c, Command::Shot(_)))
    {
        run_headless(&mut app, c);
    }
    let items = app.dropdown_items();
    assert_eq!(items.len(), 5, "the list is open at the screenshot");
    let region = items
        .iter()
        .filter_map(|i| {
            app.panel()
                .accessibility_window_bounds(*i, app.view_proj(), app.viewport())
        })
        .reduce(|a, b| a.union(&b))
        .expect("the list is seen");
    let region = Rect::from_min_max(region.min + Vec2::splat(3.0), region.max - Vec2::splat(3.0));
    let shot = tiny_skia::Pixmap::load_png(&run.shot).expect("screenshot png");
    assert_eq!((shot.width(), shot.height()), SIZE);
    let open = mean_difference(&app, &shot, region);
    // The same region against the reference with the list closed again (the
    // end of the tour): the comparison tells the two apart.
    for c in commands
        .iter()
        .skip_while(|c| !matches!(c, Command::Shot(_)))
    {
        run_headless(&mut app, c);
    }
    assert!(app.dropdown_items().is_empty());
    let closed = mean_difference(&app, &shot, region);
    eprintln!(
        "list region {region:?}: mean max-channel difference {open:.2} (list closed: {closed:.2})"
    );
    assert!(
        open < 10.0,
        "screenshot vs CPU reference in the list: {open:.2}/255"
    );
    assert!(
        closed > 3.0 * open,
        "the region does not tell open from closed: {open:.2} vs {closed:.2}"
    );
}
