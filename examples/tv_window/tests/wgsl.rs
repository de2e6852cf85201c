//! The windowed host's shaders, checked without a GPU: the scene shader is
//! `CRT_WGSL_MATH` plus `scene.wgsl` (as `Renderer::new` builds it), the
//! blit is `blit.wgsl`; both parse and validate with naga and have the entry
//! points the pipelines name.

use naga::valid::{Capabilities, ValidationFlags, Validator};

fn entry_points(name: &str, src: &str) -> Vec<String> {
    let module = match naga::front::wgsl::parse_str(src) {
        Ok(m) => m,
        Err(e) => panic!("{name} does not parse:\n{}", e.emit_to_string(src)),
    };
    if let Err(e) = Validator::new(ValidationFlags::all(), Capabilities::empty()).validate(&module)
    {
        panic!("{name} does not validate:\n{}", e.emit_to_string(src));
    }
    module.entry_points.iter().map(|e| e.name.clone()).collect()
}

#[test]
fn the_scene_shader_is_the_crt_math_plus_the_mesh_stages() {
    let src = format!(
        "{}\n{}",
        diegetic::effects::CRT_WGSL_MATH,
        include_str!("../src/scene.wgsl")
    );
    let names = entry_points("scene.wgsl", &src);
    for e in ["vs_matte", "fs_matte", "vs_screen", "fs_screen"] {
        assert!(names.iter().any(|n| n == e), "{e} missing from {names:?}");
    }
    // The math alone has no entry point and no binding: an includer brings both.
    let math = diegetic::effects::CRT_WGSL_MATH;
    assert!(!math.contains("@group") && !math.contains("@vertex") && !math.contains("@fragment"));
}

#[test]
fn the_blit_shader_validates() {
    let names = entry_points("blit.wgsl", include_str!("../src/blit.wgsl"));
    for e in ["vs_main", "fs_srgb", "fs_unorm"] {
        assert!(names.iter().any(|n| n == e), "{e} missing from {names:?}");
    }
}
