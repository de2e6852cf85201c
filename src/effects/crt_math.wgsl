// diegetic CRT effect, the math without bindings. Same math, same f32
// operation order as the CPU reference (src/effects/warp.rs, frame.rs, cpu.rs,
// noise.rs): keep them in sync.
//
// A shader that includes this declares `var<uniform> u: CrtUniforms` and
// calls `warp` (displayed UV -> canvas UV), samples the canvas at
// `source` its own way, then `crt_shade`. `crt_fullscreen.wgsl` is the
// shipped fullscreen pass; a mesh shader can be another includer, and
// `crt_mesh_fragment` is what one does with an sRGB texture's sample.

struct CrtUniforms {
    // canvas width, height (texels), 1/width, 1/height
    canvas: vec4<f32>,
    // 1/output width, 1/output height, rim sharpness, vignette
    output: vec4<f32>,
    // curvature, block size (texels, 0 = off), 1/block, unused
    warp: vec4<f32>,
    // displacement amplitude (canvas UV), band count (0 = off), probability, unused
    displacement: vec4<f32>,
    // stripe count, intensity, phase, vertical (1.0) / horizontal (0.0)
    stripes: vec4<f32>,
    // grain amount, interference amount, interference bar position, unused
    noise: vec4<f32>,
    // seed, grain frame, displacement epoch, unused
    counters: vec4<u32>,
};

const SALT_GRAIN: u32 = 0x9e3779b9u;
const SALT_BANDS: u32 = 0x85ebca6bu;

fn pcg(v: u32) -> u32 {
    let state = v * 747796405u + 2891336453u;
    let word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

fn hash3(a: u32, b: u32, c: u32) -> u32 {
    return pcg(a ^ pcg(b ^ pcg(c)));
}

fn unit_f32(h: u32) -> f32 {
    return f32(h >> 8u) * (1.0 / 16777216.0);
}

fn edge_distance(x: f32, y: f32) -> f32 {
    return min(min(x, 1.0 - x), min(y, 1.0 - y));
}

fn band_shift(v: f32) -> f32 {
    let count = u.displacement.y;
    if (count <= 0.0) {
        return 0.0;
    }
    let band = u32(clamp(floor(v * count), 0.0, count - 1.0));
    let h = hash3(band, u.counters.z, u.counters.x ^ SALT_BANDS);
    if (unit_f32(h) < u.displacement.z) {
        return u.displacement.x * (unit_f32(pcg(h)) * 2.0 - 1.0);
    }
    return 0.0;
}

fn snap(c: f32, size: f32, inv_size: f32) -> f32 {
    let t = (floor(c * size * u.warp.z) + 0.5) * u.warp.y;
    return clamp(t, 0.5, size - 0.5) * inv_size;
}

struct Warped {
    // false on the tube's black border
    inside: bool,
    curved: vec2<f32>,
    displaced: vec2<f32>,
    source: vec2<f32>,
};

// Displayed UV -> canvas UV; mirrors CrtFrame::warp_parts.
fn warp(d: vec2<f32>) -> Warped {
    var w: Warped;
    w.inside = false;
    let k = u.warp.x;
    let qx = d.x * 2.0 - 1.0;
    let qy = d.y * 2.0 - 1.0;
    let s = 1.0 + k * (qx * qx + qy * qy);
    let cx = qx * s * 0.5 + 0.5;
    let cy = qy * s * 0.5 + 0.5;
    w.curved = vec2<f32>(cx, cy);
    // The edge itself is on the picture (its rim mask is 0); NaN is not.
    if (!(edge_distance(cx, cy) >= 0.0)) {
        return w;
    }
    let px = cx + band_shift(d.y);
    w.displaced = vec2<f32>(px, cy);
    if (!(edge_distance(px, cy) >= 0.0)) {
        return w;
    }
    w.source = w.displaced;
    if (u.warp.y > 0.0) {
        w.source = vec2<f32>(
            snap(px, u.canvas.x, u.canvas.z),
            snap(cy, u.canvas.y, u.canvas.w),
        );
    }
    w.inside = true;
    return w;
}

// Everything after the canvas sample: rim mask, stripes, grain,
// interference bar, vignette. `w` from `warp(d)` (inside), `d` the displayed
// UV, `px` the grain cell (the output pixel in the fullscreen pass), `col`
// the canvas sampled at `w.source` (premultiplied RGB).
fn crt_shade(w: Warped, d: vec2<f32>, px: vec2<u32>, col: vec3<f32>) -> vec4<f32> {
    let sharp = u.output.z;
    let mask = clamp(edge_distance(w.curved.x, w.curved.y) * sharp, 0.0, 1.0)
        * clamp(edge_distance(w.displaced.x, w.displaced.y) * sharp, 0.0, 1.0);

    var along = w.curved.y;
    if (u.stripes.w > 0.5) {
        along = w.curved.x;
    }
    var f = along * u.stripes.x + u.stripes.z;
    f = f - floor(f);
    let stripe = 1.0 - u.stripes.y * (1.0 - 4.0 * f * (1.0 - f));

    let n = unit_f32(hash3(px.x, px.y, u.counters.y ^ pcg(u.counters.x ^ SALT_GRAIN)));

    var t = d.y - u.noise.z;
    t = t - floor(t);
    var bar = 4.0 * t * (1.0 - t);
    bar = bar * bar;
    bar = bar * bar;
    bar = bar * bar;
    bar = bar * bar;
    let glow = u.noise.y * bar * (0.5 + 0.5 * n);

    let e = 16.0 * w.curved.x * (1.0 - w.curved.x) * w.curved.y * (1.0 - w.curved.y);
    let vig = 1.0 - u.output.w * (1.0 - e);
    let fade = vig * mask;

    var v = col * stripe;
    v = v + (vec3<f32>(n) - v) * u.noise.x;
    v = v + vec3<f32>(glow);
    return vec4<f32>(clamp(v * fade, vec3<f32>(0.0), vec3<f32>(1.0)), 1.0);
}

// sRGB transfer functions (IEC 61966-2-1), per channel.
fn crt_srgb_encode(c: vec3<f32>) -> vec3<f32> {
    let lo = c * 12.92;
    let hi = 1.055 * pow(max(c, vec3<f32>(0.0031308)), vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(hi, lo, c <= vec3<f32>(0.0031308));
}

fn crt_srgb_decode(c: vec3<f32>) -> vec3<f32> {
    let lo = c / 12.92;
    let hi = pow((max(c, vec3<f32>(0.04045)) + 0.055) / 1.055, vec3<f32>(2.4));
    return select(hi, lo, c <= vec3<f32>(0.04045));
}

// The CRT of one fragment of a mesh whose UV is the displayed UV `d`: `w`
// is `warp(d)`, `light` the canvas sampled at `w.source` from an sRGB
// texture (linear light; sample before branching, where derivatives are
// still uniform). Shaded in the canvas's encoded values like the CPU
// reference, with the grain per canvas texel (it sits on the tube, not on
// the window); linear light out, black outside the tube.
fn crt_mesh_fragment(d: vec2<f32>, w: Warped, light: vec3<f32>) -> vec4<f32> {
    if (!w.inside) {
        return vec4<f32>(0.0, 0.0, 0.0, 1.0);
    }
    let cell = vec2<u32>(clamp(floor(d * u.canvas.xy), vec2<f32>(0.0), u.canvas.xy - vec2<f32>(1.0)));
    let shaded = crt_shade(w, d, cell, crt_srgb_encode(light));
    return vec4<f32>(crt_srgb_decode(shaded.rgb), 1.0);
}
