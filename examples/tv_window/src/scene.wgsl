// The windowed host's scene shader, appended to diegetic's CRT_WGSL_MATH
// (which declares CrtUniforms, warp and crt_shade).
//
// Bindings (group 0): 0 CrtUniforms `u`, 1 Camera, 2 the UI texture with
// its mip chain (Rgba8UnormSrgb, premultiplied), 3 its trilinear +
// anisotropic sampler. Colours are linear light into an sRGB target.

struct Camera {
    view_proj: mat4x4<f32>,
    // direction towards the light (w unused)
    light: vec4<f32>,
    // eye position (w unused)
    eye: vec4<f32>,
};

@group(0) @binding(0) var<uniform> u: CrtUniforms;
@group(0) @binding(1) var<uniform> cam: Camera;
@group(0) @binding(2) var ui_tex: texture_2d<f32>;
@group(0) @binding(3) var ui_smp: sampler;

struct MatteIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: vec3<f32>,
};

struct MatteOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: vec3<f32>,
};

@vertex
fn vs_matte(v: MatteIn) -> MatteOut {
    var out: MatteOut;
    out.clip = cam.view_proj * vec4<f32>(v.position, 1.0);
    out.world = v.position;
    out.normal = v.normal;
    out.color = v.color;
    return out;
}

// Lambert with one light and an ambient term, two-sided (the cabinet is
// drawn without culling).
@fragment
fn fs_matte(in: MatteOut) -> @location(0) vec4<f32> {
    var n = normalize(in.normal);
    if (dot(n, cam.eye.xyz - in.world) < 0.0) {
        n = -n;
    }
    let diffuse = max(dot(n, normalize(cam.light.xyz)), 0.0);
    return vec4<f32>(in.color * (0.3 + 0.85 * diffuse), 1.0);
}

struct ScreenIn {
    @location(0) position: vec3<f32>,
    @location(1) uv: vec2<f32>,
};

struct ScreenOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec2<f32>,
};

@vertex
fn vs_screen(v: ScreenIn) -> ScreenOut {
    var out: ScreenOut;
    out.clip = cam.view_proj * vec4<f32>(v.position, 1.0);
    out.uv = v.uv;
    return out;
}

// The CRT per fragment: the mesh UV is the displayed UV; the canvas is
// sampled through the mips (filtered in linear light), shaded in the
// canvas's encoded values like the CPU reference, written back as light.
@fragment
fn fs_screen(in: ScreenOut) -> @location(0) vec4<f32> {
    let w = warp(in.uv);
    // Sampled before the branch: implicit derivatives need uniform control flow.
    let light = textureSample(ui_tex, ui_smp, w.source).rgb;
    return crt_mesh_fragment(in.uv, w, light);
}
