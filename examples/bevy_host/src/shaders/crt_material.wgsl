// The CRT per fragment as a Bevy material. diegetic_bevy appends diegetic's
// CRT_WGSL_MATH (CrtUniforms, warp, crt_shade) to this file at startup, so
// the math has one source (see crt.rs).
//
// Bindings (the material group): 0 CrtUniforms `u`, 1 the panel texture
// (Rgba8UnormSrgb, premultiplied), 2 its sampler. Colours out are linear light.

#import bevy_pbr::forward_io::VertexOutput

@group(#{MATERIAL_BIND_GROUP}) @binding(0) var<uniform> u: CrtUniforms;
@group(#{MATERIAL_BIND_GROUP}) @binding(1) var ui_tex: texture_2d<f32>;
@group(#{MATERIAL_BIND_GROUP}) @binding(2) var ui_smp: sampler;

// As the windowed host's fs_screen: the mesh UV is the displayed UV; the
// canvas is sampled where the warp says the eye sees it, shaded in the
// canvas's encoded values like the CPU reference, written back as light.
@fragment
fn fragment(in: VertexOutput) -> @location(0) vec4<f32> {
    let w = warp(in.uv);
    // Sampled before the branch: implicit derivatives need uniform control flow.
    let light = textureSample(ui_tex, ui_smp, w.source).rgb;
    return crt_mesh_fragment(in.uv, w, light);
}
