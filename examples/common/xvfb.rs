//! An Xvfb server for a windowed test, shared by the hosts' window tests
//! (`tv_window`, `bevy_host`) through `#[path]`: each test binary starts its
//! own on a free display and stops it when done.

use std::ops::Range;
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// An Xvfb server for the test's lifetime (killed on drop).
pub struct Xvfb {
    child: Child,
    /// The display to set as `DISPLAY`, e.g. `":91"`.
    pub display: String,
}

impl Drop for Xvfb {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// Starts Xvfb (1024×768, 24 bits) on the first free display number in
/// `displays` (tests running at once take disjoint ranges); `None` when
/// Xvfb is missing or no display came up within 15 s.
pub fn start(displays: Range<u32>) -> Option<Xvfb> {
    for n in displays {
        if Path::new(&format!("/tmp/.X11-unix/X{n}")).exists()
            || Path::new(&format!("/tmp/.X{n}-lock")).exists()
        {
            continue;
        }
        let display = format!(":{n}");
        let child = Command::new("Xvfb")
            .args([
                display.as_str(),
                "-screen",
                "0",
                "1024x768x24",
                "-nolisten",
                "tcp",
            ])
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .ok()?;
        let mut x = Xvfb { child, display };
        let start = Instant::now();
        while start.elapsed() < Duration::from_secs(15) {
            if Path::new(&format!("/tmp/.X11-unix/X{n}")).exists() {
                return Some(x);
            }
            if let Ok(Some(_)) = x.child.try_wait() {
                break; // lost a race for this display: try the next
            }
            std::thread::sleep(Duration::from_millis(50));
        }
    }
    None
}

/// Whether a missing display or GPU must fail the test
/// (`DIEGETIC_REQUIRE_GPU=1`, set by `.ci/run`) instead of skipping it.
pub fn required() -> bool {
    std::env::var_os("DIEGETIC_REQUIRE_GPU").is_some_and(|v| v == "1")
}

/// The display a window test runs on: a fresh Xvfb on the first free display
/// in `displays` (kept alive by the returned guard), else `DISPLAY`. `None`
/// means skip (after saying so), and fails the test instead when a display is
/// [`required`].
pub fn display_or_skip(displays: Range<u32>) -> Option<(Option<Xvfb>, String)> {
    let xvfb = start(displays);
    let display = match (&xvfb, std::env::var("DISPLAY")) {
        (Some(x), _) => x.display.clone(),
        (None, Ok(d)) if !d.is_empty() => d,
        _ => {
            assert!(
                !required(),
                "no Xvfb and no DISPLAY, but DIEGETIC_REQUIRE_GPU=1"
            );
            eprintln!("skipped: no Xvfb and no DISPLAY");
            return None;
        }
    };
    Some((xvfb, display))
}
