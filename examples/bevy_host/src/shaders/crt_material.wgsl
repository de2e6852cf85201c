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

fn srgb_encode(c: vec3<f32>) -> vec3<f32> {
    let lo = c * 12.92;
    let hi = 1.055 * pow(max(c, vec3<f32>(0.0031308)), vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(hi, lo, c <= vec3<f32>(0.0031308));
}

fn srgb_decode(c: vec3<f32>) -> vec3<f32> {
    let lo = c / 12.92;
    let hi = pow((max(c, vec3<f32>(0.04045)) + 0.055) / 1.055, vec3<f32>(2.4));
    return select(hi, lo, c <= vec3<f32>(0.04045));
}

// As the windowed host's fs_screen: the mesh UV is the displayed UV; the
// canvas is sampled where the warp says the eye sees it, shaded in the
// canvas's encoded values like the CPU reference, written back as light.
@fragment
fn fragment(in: VertexOutput) -> @location(0) vec4<f32> {
    let d = in.uv;
    let w = warp(d);
    // Sampled before the branch: implicit derivatives need uniform control flow.
    let light = textureSample(ui_tex, ui_smp, w.source).rgb;
    if (!w.inside) {
        return vec4<f32>(0.0, 0.0, 0.0, 1.0);
    }
    // Grain per canvas texel: it sits on the tube, not on the window.
    let cell = vec2<u32>(clamp(floor(d * u.canvas.xy), vec2<f32>(0.0), u.canvas.xy - vec2<f32>(1.0)));
    let shaded = crt_shade(w, d, cell, srgb_encode(light));
    return vec4<f32>(srgb_decode(shaded.rgb), 1.0);
}
