// One mip level from the one above it: each texel the mean of its 2 x 2
// sources, coordinates clamped (an odd last row or column is left out), as
// diegetic::render::mips does on the CPU. Both views are Rgba8UnormSrgb, so
// textureLoad decodes the colour to linear light and the target encodes it
// back: the mean is taken in light, alpha as stored.

@group(0) @binding(0) var src: texture_2d<f32>;

@vertex
fn vs_main(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let x = f32(i32(i & 1u) * 4 - 1);
    let y = f32(i32(i >> 1u) * 4 - 1);
    return vec4<f32>(x, y, 0.0, 1.0);
}

@fragment
fn fs_main(@builtin(position) p: vec4<f32>) -> @location(0) vec4<f32> {
    let d = vec2<i32>(p.xy) * 2;
    let last = vec2<i32>(textureDimensions(src)) - 1;
    let a = textureLoad(src, min(d, last), 0);
    let b = textureLoad(src, min(d + vec2<i32>(1, 0), last), 0);
    let c = textureLoad(src, min(d + vec2<i32>(0, 1), last), 0);
    let e = textureLoad(src, min(d + vec2<i32>(1, 1), last), 0);
    return (a + b + c + e) * 0.25;
}
