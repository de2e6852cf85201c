//! The CRT effect as a Bevy [`Material`]: diegetic's shipped WGSL math
//! (`CRT_WGSL_MATH`) appended to a small fragment shader at startup, so the
//! picture and the input warp ([`Panel::with_effect`]) share one source.

use bevy::asset::uuid_handle;
use bevy::pbr::{Material, MaterialPlugin};
use bevy::prelude::*;
use bevy::render::render_resource::{AsBindGroup, ShaderType};
use bevy::shader::ShaderRef;
use diegetic::Panel;
use diegetic::effects::{CRT_WGSL_MATH, CrtUniforms};

/// The handle the CRT material's shader is stored under.
pub const CRT_SHADER: Handle<Shader> = uuid_handle!("5d0c5b1e-6a43-4f0e-9a6e-3c1a3e6c2b71");

/// The fragment shader of [`CrtMaterial`]: this crate's
/// `shaders/crt_material.wgsl` followed by diegetic's
/// [`CRT_WGSL_MATH`] (WGSL allows declarations in any order).
pub fn crt_shader_source() -> String {
    format!(
        "{}\n// ---- diegetic::effects::CRT_WGSL_MATH ----\n{}",
        include_str!("shaders/crt_material.wgsl"),
        CRT_WGSL_MATH
    )
}

/// [`CrtUniforms`] as a Bevy uniform (seven `vec4`s, no padding): the
/// `CrtUniforms` struct of `CRT_WGSL_MATH`.
#[derive(ShaderType, Clone, Copy, Debug, Default, PartialEq)]
pub struct CrtUniformBlock {
    /// Canvas width, height (texels), and their reciprocals.
    pub canvas: Vec4,
    /// `1 / output width`, `1 / output height`, rim sharpness, vignette.
    pub output: Vec4,
    /// Curvature, block size (texels), `1 / block`, unused.
    pub warp: Vec4,
    /// Displacement amplitude (canvas UV), band count, probability, unused.
    pub displacement: Vec4,
    /// Stripe count, intensity, phase, vertical.
    pub stripes: Vec4,
    /// Grain, interference amount, interference bar position, unused.
    pub noise: Vec4,
    /// Seed, grain frame, displacement epoch, unused.
    pub counters: UVec4,
}

impl From<CrtUniforms> for CrtUniformBlock {
    fn from(u: CrtUniforms) -> Self {
        Self {
            canvas: Vec4::from_array(u.canvas),
            output: Vec4::from_array(u.output),
            warp: Vec4::from_array(u.warp),
            displacement: Vec4::from_array(u.displacement),
            stripes: Vec4::from_array(u.stripes),
            noise: Vec4::from_array(u.noise),
            counters: UVec4::from_array(u.counters),
        }
    }
}

/// The uniforms of `panel`'s effect at its current effect time, for an
/// output of the canvas's size (the rim is anti-aliased over about two
/// canvas texels, as in the windowed host). Without an effect, `Crt::off()`:
/// the canvas unwarped and unshaded.
pub fn uniforms_of(panel: &Panel) -> CrtUniformBlock {
    let (w, h) = panel.texture_size();
    let frame = panel
        .effect_frame()
        .unwrap_or_else(|| diegetic::Crt::off().frame(0.0, panel.ui().canvas_size()));
    CrtUniforms::new(&frame, w, h).into()
}

/// A panel's texture seen through the CRT effect, per fragment. The plugin
/// makes one for [`PanelLook::Crt`](crate::PanelLook::Crt) and refreshes its
/// uniforms every frame from the panel's effect and effect time.
#[derive(Asset, TypePath, AsBindGroup, Clone, Debug)]
pub struct CrtMaterial {
    /// The effect's parameters this frame.
    #[uniform(0)]
    pub uniforms: CrtUniformBlock,
    /// The panel's texture.
    #[texture(1)]
    #[sampler(2)]
    pub texture: Handle<Image>,
}

impl CrtMaterial {
    /// The material for `panel`'s texture `texture`.
    pub fn new(texture: Handle<Image>, panel: &Panel) -> Self {
        Self {
            uniforms: uniforms_of(panel),
            texture,
        }
    }
}

impl Material for CrtMaterial {
    fn fragment_shader() -> ShaderRef {
        ShaderRef::Handle(CRT_SHADER)
    }
}

pub(crate) fn build(app: &mut App) {
    if let Some(mut shaders) = app.world_mut().get_resource_mut::<Assets<Shader>>() {
        let shader = Shader::from_wgsl(crt_shader_source(), "diegetic_bevy/crt_material.wgsl");
        if shaders.insert(&CRT_SHADER, shader).is_err() {
            warn!("diegetic: could not store the CRT shader");
        }
    }
    app.add_plugins(MaterialPlugin::<CrtMaterial>::default());
}

/// Writes `panel`'s current uniforms into the material when they changed
/// (a write marks the asset changed, which rebuilds its bind group).
pub(crate) fn refresh(
    materials: &mut Assets<CrtMaterial>,
    handle: &Handle<CrtMaterial>,
    panel: &Panel,
) {
    let uniforms = uniforms_of(panel);
    if materials
        .get(handle)
        .is_some_and(|m| m.uniforms != uniforms)
        && let Some(mut m) = materials.get_mut(handle)
    {
        m.uniforms = uniforms;
    }
}
