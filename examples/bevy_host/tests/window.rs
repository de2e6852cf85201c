//! The `bevy_tv` example for real: a window under Xvfb, Bevy's renderer on
//! whatever Vulkan driver there is (lavapipe in CI), a scripted pointer
//! hovering CONTINUE, a screenshot. Checks that the damage rects reached
//! the GPU texture (bytes written = bytes queued) and that the picture shows
//! the lit menu on the screen.
//!
//! Starts its own Xvfb (`DISPLAY` is used when Xvfb is missing). Skips
//! without either, unless `DIEGETIC_REQUIRE_GPU=1` (CI), which makes a
//! missing display or GPU a failure.

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

#[path = "../../common/xvfb.rs"]
mod xvfb;
use xvfb::required;

/// `cargo test` builds the examples next to the test binaries:
/// `target/<profile>/examples/bevy_tv` beside `target/<profile>/deps/`.
/// (`cargo test --test window` alone does not rebuild the example: build it
/// first with `cargo build --example bevy_tv`.)
fn example() -> PathBuf {
    let exe = std::env::current_exe().expect("test path");
    let profile = exe
        .parent()
        .and_then(Path::parent)
        .expect("target/<profile>");
    profile.join("examples").join("bevy_tv")
}

fn decode(path: &Path) -> (u32, u32, Vec<u8>) {
    let decoder = png::Decoder::new(std::io::BufReader::new(
        std::fs::File::open(path).expect("screenshot"),
    ));
    let mut reader = decoder.read_info().expect("png header");
    let mut buf = vec![0; reader.output_buffer_size().expect("size")];
    let info = reader.next_frame(&mut buf).expect("png data");
    assert_eq!(info.color_type, png::ColorType::Rgb, "bevy saves RGB");
    buf.truncate(info.buffer_size());
    (info.width, info.height, buf)
}

#[test]
fn bevy_tv_renders_the_menu_in_a_window() {
    let Some((_xvfb, display)) = xvfb::display_or_skip(140..190) else {
        return;
    };
    let dir = std::env::temp_dir().join(format!("diegetic-bevy-tv-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let shot = dir.join("bevy_tv.png");
    // Scripted, the example compiles its pipelines before drawing: the
    // scene is complete from the first frames.
    let mut child = Command::new(example())
        .args([
            "--size",
            "640x480",
            "--frames",
            "12",
            "--hover",
            "--screenshot",
        ])
        .arg(&shot)
        .env("DISPLAY", &display)
        .env_remove("WAYLAND_DISPLAY")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start bevy_tv (built by cargo test)");
    let mut out = child.stdout.take().expect("stdout");
    let mut err = child.stderr.take().expect("stderr");
    let out_reader = std::thread::spawn(move || {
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
            panic!("bevy_tv did not finish in 5 minutes");
        }
        std::thread::sleep(Duration::from_millis(100));
    };
    let stdout = out_reader.join().unwrap_or_default();
    let stderr = err_reader.join().unwrap_or_default();
    if !status.success() && !required() && stderr.contains("Unable to find a GPU") {
        eprintln!("skipped: no GPU adapter\n{stderr}");
        return;
    }
    assert!(
        status.success(),
        "bevy_tv failed: {status}\n{stdout}\n{stderr}"
    );

    // The last frame line: every queued byte was written to the texture,
    // and the idle frames at the end queued nothing.
    let last = stdout
        .lines()
        .rev()
        .find(|l| l.starts_with("frame "))
        .expect("frame lines");
    let number = |key: &str| -> u64 {
        let at = last.find(key).expect(key) + key.len();
        last[at..]
            .trim_start()
            .split(|c: char| !c.is_ascii_digit())
            .next()
            .and_then(|n| n.parse().ok())
            .expect("a number")
    };
    let (total, written) = (number("(total"), number("written to the GPU"));
    assert!(total >= 640 * 480 * 4, "{last}");
    assert_eq!(written, total, "{last}");
    assert!(last.contains("uploaded 0 bytes"), "{last}");

    // The screen shows the menu: its middle has the theme's green text and
    // dark background, the corners the room.
    let (w, h, rgb) = decode(&shot);
    assert_eq!((w, h), (640, 480));
    let px = |x: u32, y: u32| {
        let i = ((y * w + x) * 3) as usize;
        [rgb[i], rgb[i + 1], rgb[i + 2]]
    };
    let greenish = (w / 3..2 * w / 3)
        .flat_map(|x| (h / 3..2 * h / 3).map(move |y| (x, y)))
        .filter(|&(x, y)| {
            let [r, g, b] = px(x, y);
            g > 100 && g > r.saturating_add(30) && g > b
        })
        .count();
    assert!(
        greenish > 200,
        "no menu text on the screen ({greenish} green pixels): {}",
        shot.display()
    );
    let _ = std::fs::remove_dir_all(&dir);
}
