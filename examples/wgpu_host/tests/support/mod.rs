//! What the GPU tests share: opening a renderer, or skipping loudly when
//! the machine has no Vulkan device.

use std::io::Write;

use diegetic_wgpu_host::HostError;

/// The renderer `made` opened, or `None` after a loud SKIP on stderr when
/// there is no usable Vulkan device — a panic instead under
/// `DIEGETIC_REQUIRE_GPU=1` (set by `.ci/run`), and for any other error.
/// `what` names the comparison that is skipped; `adapter` describes the
/// device in use, printed so a log shows which GPU ran.
pub fn gpu_or_skip<T>(
    made: Result<T, HostError>,
    what: &str,
    adapter: impl Fn(&T) -> String,
) -> Option<T> {
    match made {
        Ok(g) => {
            eprintln!("GPU adapter: {}", adapter(&g));
            Some(g)
        }
        Err(e @ (HostError::NoAdapter(_) | HostError::Device(_))) => {
            if std::env::var("DIEGETIC_REQUIRE_GPU").is_ok_and(|v| v == "1") {
                panic!("DIEGETIC_REQUIRE_GPU=1 but no usable Vulkan device: {e}");
            }
            // Straight to stderr, past the test harness's output capture, so
            // the skip is seen even when the test passes.
            let _ = writeln!(
                std::io::stderr(),
                "\n!!!!!!!! SKIP: no Vulkan device ({e}); install mesa-vulkan-drivers (lavapipe) \
                 to run the {what} !!!!!!!!\n"
            );
            None
        }
        Err(e) => panic!("GPU host failed: {e}"),
    }
}
