// diegetic CRT effect, the shipped fullscreen pass (after crt_math.wgsl).
//
// Bindings: @group(0) @binding(0) uniforms (CrtUniforms, 112 bytes),
//           @group(0) @binding(1) canvas texture, Rgba8Unorm, premultiplied.
// Target:   Rgba8Unorm of the output size; draw 3 vertices, no vertex buffers.

@group(0) @binding(0) var<uniform> u: CrtUniforms;
@group(0) @binding(1) var canvas: texture_2d<f32>;

struct VsOut {
    @builtin(position) position: vec4<f32>,
};

// Fullscreen triangle: (-1,-1), (3,-1), (-1,3).
@vertex
fn vs_main(@builtin(vertex_index) i: u32) -> VsOut {
    let x = f32(i32(i & 1u) * 4 - 1);
    let y = f32(i32(i >> 1u) * 4 - 1);
    var out: VsOut;
    out.position = vec4<f32>(x, y, 0.0, 1.0);
    return out;
}

fn texel(x: i32, y: i32) -> vec3<f32> {
    let size = vec2<i32>(textureDimensions(canvas));
    let p = vec2<i32>(clamp(x, 0, size.x - 1), clamp(y, 0, size.y - 1));
    return textureLoad(canvas, p, 0).rgb;
}

fn lerp3(a: vec3<f32>, b: vec3<f32>, t: f32) -> vec3<f32> {
    return a + (b - a) * t;
}

// Manual bilinear on texel centres, clamp to edge (no sampler).
fn sample_canvas(uv: vec2<f32>) -> vec3<f32> {
    let px = uv.x * u.canvas.x - 0.5;
    let py = uv.y * u.canvas.y - 0.5;
    let fx = floor(px);
    let fy = floor(py);
    let tx = px - fx;
    let ty = py - fy;
    let x0 = i32(fx);
    let y0 = i32(fy);
    let top = lerp3(texel(x0, y0), texel(x0 + 1, y0), tx);
    let bottom = lerp3(texel(x0, y0 + 1), texel(x0 + 1, y0 + 1), tx);
    return lerp3(top, bottom, ty);
}

@fragment
fn fs_main(in: VsOut) -> @location(0) vec4<f32> {
    // position.xy is the pixel centre (x + 0.5, y + 0.5).
    let x = u32(in.position.x);
    let y = u32(in.position.y);
    let dx = (f32(x) + 0.5) * u.output.x;
    let dy = (f32(y) + 0.5) * u.output.y;
    let w = warp(vec2<f32>(dx, dy));
    if (!w.inside) {
        return vec4<f32>(0.0, 0.0, 0.0, 1.0);
    }
    let col = sample_canvas(w.source);
    return crt_shade(w, vec2<f32>(dx, dy), vec2<u32>(x, y), col);
}
