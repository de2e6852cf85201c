//! Checks the shipped WGSL sources share: parse and validate with naga (the
//! errors shown against the source), translate each entry point to GLSL 450
//! and the module to SPIR-V, and find a uniform struct's layout.

use naga::back::{glsl, spv};
use naga::valid::{Capabilities, ModuleInfo, ValidationFlags, Validator};

/// `src` parsed and validated with every validation flag; panics with
/// naga's report (naming `name`) when either fails.
pub fn module(name: &str, src: &str) -> (naga::Module, ModuleInfo) {
    let module = match naga::front::wgsl::parse_str(src) {
        Ok(m) => m,
        Err(e) => panic!("{name} does not parse:\n{}", e.emit_to_string(src)),
    };
    let info = match Validator::new(ValidationFlags::all(), Capabilities::empty()).validate(&module)
    {
        Ok(i) => i,
        Err(e) => panic!("{name} does not validate:\n{}", e.emit_to_string(src)),
    };
    (module, info)
}

/// The entry points every shipped shader has.
pub const ENTRY_POINTS: [(naga::ShaderStage, &str); 2] = [
    (naga::ShaderStage::Vertex, "vs_main"),
    (naga::ShaderStage::Fragment, "fs_main"),
];

/// Entry point `entry` of `stage` as desktop GLSL 450; asserts the entry
/// point exists and the output has a `main`.
pub fn glsl(
    module: &naga::Module,
    info: &ModuleInfo,
    stage: naga::ShaderStage,
    entry: &str,
) -> String {
    assert!(
        module
            .entry_points
            .iter()
            .any(|e| e.name == entry && e.stage == stage),
        "no {stage:?} entry point {entry}"
    );
    let options = glsl::Options {
        version: glsl::Version::Desktop(450),
        ..glsl::Options::default()
    };
    let pipeline = glsl::PipelineOptions {
        shader_stage: stage,
        entry_point: entry.to_string(),
        multiview: None,
    };
    let mut out = String::new();
    let mut writer = glsl::Writer::new(
        &mut out,
        module,
        info,
        &options,
        &pipeline,
        naga::proc::BoundsCheckPolicies::default(),
    )
    .unwrap_or_else(|e| panic!("glsl writer for {entry}: {e}"));
    writer
        .write()
        .unwrap_or_else(|e| panic!("glsl output for {entry}: {e}"));
    assert!(out.contains("void main()"), "{entry}:\n{out}");
    out
}

/// The module as SPIR-V words; asserts the magic number.
pub fn spirv(module: &naga::Module, info: &ModuleInfo) -> Vec<u32> {
    let words = spv::write_vec(module, info, &spv::Options::default(), None)
        .unwrap_or_else(|e| panic!("spir-v output: {e}"));
    assert_eq!(words.first(), Some(&0x0723_0203), "SPIR-V magic number");
    words
}

/// The members and byte size of the struct named `name`; panics if the
/// module has no such struct.
pub fn uniform_struct(module: &naga::Module, name: &str) -> (Vec<naga::StructMember>, u32) {
    let ty = module
        .types
        .iter()
        .find(|(_, t)| t.name.as_deref() == Some(name))
        .map(|(_, t)| t.inner.clone());
    let Some(naga::TypeInner::Struct { members, span }) = ty else {
        panic!("no struct {name} in the shader");
    };
    (members, span)
}
