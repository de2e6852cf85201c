// The road blend of eq. 12: out = Lerp(base, detail, alpha), alpha from the
// signed distance to the road's edge. Same math, same order as the CPU
// reference `diegetic::terrain::blend_cpu`.

struct RoadBlendUniforms {
    // falloff (world units), 1 / falloff (1e30 for a hard edge), unused, unused
    params: vec4<f32>,
}

@group(0) @binding(0) var<uniform> u: RoadBlendUniforms;
@group(0) @binding(1) var base_tex: texture_2d<f32>;
@group(0) @binding(2) var detail_tex: texture_2d<f32>;
@group(0) @binding(3) var edge_tex: texture_2d<f32>;

// 1 on the road's core, 0 at and beyond the edge (edge >= 0),
// 1 - smoothstep(-falloff, 0, edge) in between. (A NaN edge gives 0 on the
// CPU; GPUs may fold the NaN test away, so masks never hold NaN.)
fn road_alpha(edge: f32, params: vec4<f32>) -> f32 {
    let t = clamp((edge + params.x) * params.y, 0.0, 1.0);
    if t != t {
        return 0.0;
    }
    return 1.0 - t * t * (3.0 - 2.0 * t);
}

// Eq. 12 on premultiplied colours.
fn road_blend(base: vec4<f32>, detail: vec4<f32>, alpha: f32) -> vec4<f32> {
    return base + (detail - base) * clamp(alpha, 0.0, 1.0);
}

@vertex
fn vs_main(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    // One triangle covering the whole target.
    let x = f32((i << 1u) & 2u) * 2.0 - 1.0;
    let y = f32(i & 2u) * 2.0 - 1.0;
    return vec4<f32>(x, y, 0.0, 1.0);
}

@fragment
fn fs_main(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let xy = vec2<u32>(floor(pos.xy));
    let base = textureLoad(base_tex, xy, 0);
    let dsize = textureDimensions(detail_tex);
    let detail = textureLoad(detail_tex, xy % dsize, 0);
    let edge = textureLoad(edge_tex, xy, 0).x;
    return road_blend(base, detail, road_alpha(edge, u.params));
}
