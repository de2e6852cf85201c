//! The shipped WGSL parses, validates and translates to GLSL and SPIR-V, and
//! its uniform block has exactly the layout of `CrtUniforms`.

use diegetic::Size;
use diegetic::effects::{CRT_WGSL, Crt, CrtUniforms};

use crate::wgsl;

fn module() -> (naga::Module, naga::valid::ModuleInfo) {
    wgsl::module("crt.wgsl", CRT_WGSL)
}

#[test]
fn wgsl_validates_with_both_entry_points() {
    let (module, _) = module();
    let names: Vec<_> = module
        .entry_points
        .iter()
        .map(|e| (e.name.as_str(), e.stage))
        .collect();
    assert!(
        names.contains(&("vs_main", naga::ShaderStage::Vertex)),
        "{names:?}"
    );
    assert!(
        names.contains(&("fs_main", naga::ShaderStage::Fragment)),
        "{names:?}"
    );
}

#[test]
fn wgsl_translates_to_glsl() {
    let (module, info) = module();
    for (stage, entry) in wgsl::ENTRY_POINTS {
        wgsl::glsl(&module, &info, stage, entry);
    }
}

#[test]
fn wgsl_translates_to_spirv() {
    let (module, info) = module();
    assert!(wgsl::spirv(&module, &info).len() > 100);
}

#[test]
fn uniform_block_layout_matches_the_rust_struct() {
    let (module, _) = module();
    let (members, span) = wgsl::uniform_struct(&module, "CrtUniforms");
    assert_eq!(span as usize, CrtUniforms::SIZE);
    let names: Vec<_> = members
        .iter()
        .map(|m| m.name.clone().unwrap_or_default())
        .collect();
    assert_eq!(
        names,
        [
            "canvas",
            "output",
            "warp",
            "displacement",
            "stripes",
            "noise",
            "counters"
        ]
    );
    for (i, m) in members.iter().enumerate() {
        assert_eq!(m.offset as usize, i * 16, "member {:?}", m.name);
    }
}

#[test]
fn uniform_bytes_are_little_endian_fields_in_order() {
    let frame = Crt::broken_tv().frame(1.25, Size::new(320.0, 240.0));
    let u = CrtUniforms::new(&frame, 640, 480);
    let bytes = u.to_bytes();
    let word = |i: usize| {
        u32::from_le_bytes([
            bytes[i * 4],
            bytes[i * 4 + 1],
            bytes[i * 4 + 2],
            bytes[i * 4 + 3],
        ])
    };
    assert_eq!(f32::from_bits(word(0)), 320.0);
    assert_eq!(f32::from_bits(word(1)), 240.0);
    assert_eq!(f32::from_bits(word(4)), 1.0 / 640.0);
    assert_eq!(f32::from_bits(word(8)), u.warp[0]);
    assert_eq!(word(24), u.counters[0]);
    assert_eq!(word(25), u.counters[1]);
    assert_eq!(word(26), u.counters[2]);
}
