//! The shipped road blend WGSL parses, validates, translates to GLSL and
//! SPIR-V, keeps its reusable functions and has the uniform layout of
//! `RoadBlendUniforms`.

use diegetic::terrain::{ROAD_BLEND_WGSL, RoadBlendUniforms};

use crate::wgsl;

fn module() -> (naga::Module, naga::valid::ModuleInfo) {
    wgsl::module("road_blend.wgsl", ROAD_BLEND_WGSL)
}

#[test]
fn wgsl_validates_and_translates() {
    let (module, info) = module();
    for (stage, entry) in wgsl::ENTRY_POINTS {
        wgsl::glsl(&module, &info, stage, entry);
    }
    wgsl::spirv(&module, &info);
    // The reusable functions are there for hosts' own shaders.
    for f in ["road_alpha", "road_blend"] {
        assert!(
            module
                .functions
                .iter()
                .any(|(_, g)| g.name.as_deref() == Some(f)),
            "{f}"
        );
    }
}

#[test]
fn uniform_block_layout_matches_the_rust_struct() {
    let (module, _) = module();
    let (members, span) = wgsl::uniform_struct(&module, "RoadBlendUniforms");
    assert_eq!(span as usize, RoadBlendUniforms::SIZE);
    assert_eq!(
        std::mem::size_of::<RoadBlendUniforms>(),
        RoadBlendUniforms::SIZE
    );
    assert_eq!(members.len(), 1);
    let u = RoadBlendUniforms::new(2.0);
    let b = u.to_bytes();
    assert_eq!(&b[0..4], &2.0f32.to_le_bytes());
    assert_eq!(&b[4..8], &0.5f32.to_le_bytes());
}
