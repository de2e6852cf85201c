//! The UI texture as a 3D scene samples it: `Rgba8UnormSrgb` with a full mip
//! chain, level 0 updated with the damage rects only and every level below
//! regenerated only inside those rects (one scissored draw per rect and
//! level), with the math of `diegetic::render::mips`.

use diegetic::PixelRect;
use diegetic::render::mips::{mip_level_count, mip_rect, mip_size};
use diegetic::render::{Damage, TexelMove};

use crate::HostError;
use crate::block_on::block_on;
use crate::offscreen::{
    extent, fullscreen_pipeline, open_device, read_texture, texture_entry, upload_rects,
};

/// The format of the mip texture: sampling decodes to linear light, so the
/// sampler filters (and `mips.wgsl` averages) in light.
pub const MIP_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;

/// What one [`GpuMipTexture::update`] did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct MipUpdate {
    /// Texel bytes written to level 0.
    pub uploaded_bytes: u64,
    /// Texels recomputed over the levels below level 0.
    pub regenerated_texels: u64,
    /// Texels of level 0 moved on the GPU ([`Damage::moved`]) instead of
    /// uploaded.
    pub moved_texels: u64,
}

/// A `width × height` UI texture with its mip chain on a wgpu device: bind
/// [`texture`](Self::texture) with a trilinear, anisotropic sampler in the
/// host's material.
#[derive(Debug)]
pub struct GpuMipTexture {
    device: wgpu::Device,
    queue: wgpu::Queue,
    texture: wgpu::Texture,
    pipeline: wgpu::RenderPipeline,
    /// `targets[i]`: a view of level `i + 1` alone, drawn into.
    targets: Vec<wgpu::TextureView>,
    /// `sources[i]`: level `i` alone, read while level `i + 1` is drawn.
    sources: Vec<wgpu::BindGroup>,
    width: u32,
    height: u32,
    /// Level 0's size, made on the first move: moved texels pass through it
    /// (a copy within one texture may not overlap itself).
    scratch: Option<wgpu::Texture>,
}

impl GpuMipTexture {
    /// Opens the first Vulkan adapter (a CPU one such as lavapipe is fine) and
    /// creates the texture there, initially transparent.
    pub fn new(width: u32, height: u32) -> Result<Self, HostError> {
        let (_, device, queue) = open_device("diegetic-mips")?;
        Self::on_device(&device, &queue, width, height)
    }

    /// Creates the texture on the host's own device.
    pub fn on_device(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        width: u32,
        height: u32,
    ) -> Result<Self, HostError> {
        let max_size = device.limits().max_texture_dimension_2d;
        if width == 0 || height == 0 || width > max_size || height > max_size {
            return Err(HostError::BadSize { width, height });
        }
        let levels = mip_level_count(width, height);
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("ui texture with mips"),
            size: extent(width, height),
            mip_level_count: levels,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: MIP_FORMAT,
            usage: wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::COPY_DST
                | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("mips.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("mips.wgsl").into()),
        });
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("mips"),
            entries: &[texture_entry(0)],
        });
        let pipeline = fullscreen_pipeline(device, &shader, &layout, "mips", MIP_FORMAT);
        let level_view = |level: u32| {
            texture.create_view(&wgpu::TextureViewDescriptor {
                label: Some("ui texture level"),
                base_mip_level: level,
                mip_level_count: Some(1),
                ..wgpu::TextureViewDescriptor::default()
            })
        };
        let targets = (1..levels).map(level_view).collect();
        let sources = (0..levels.saturating_sub(1))
            .map(|level| {
                device.create_bind_group(&wgpu::BindGroupDescriptor {
                    label: Some("mips source"),
                    layout: &layout,
                    entries: &[wgpu::BindGroupEntry {
                        binding: 0,
                        resource: wgpu::BindingResource::TextureView(&level_view(level)),
                    }],
                })
            })
            .collect();
        if let Some(e) = block_on(scope.pop()) {
            return Err(HostError::Gpu(e.to_string()));
        }
        Ok(Self {
            device: device.clone(),
            queue: queue.clone(),
            texture,
            pipeline,
            targets,
            sources,
            width,
            height,
            scratch: None,
        })
    }

    /// The texture (all levels) to bind for sampling.
    pub fn texture(&self) -> &wgpu::Texture {
        &self.texture
    }

    /// Levels in the chain, level 0 included.
    pub fn level_count(&self) -> u32 {
        mip_level_count(self.width, self.height)
    }

    /// Uploads the `damage` rects (texels, as `Ui::render` returns them) of
    /// `canvas` (the whole premultiplied RGBA8 canvas, stride `width * 4`) to
    /// level 0 and regenerates the texels of every other level those rects
    /// reach ([`mip_rect`]), level after level.
    pub fn update(&mut self, canvas: &[u8], damage: &[PixelRect]) -> Result<MipUpdate, HostError> {
        let (w, h) = (self.width, self.height);
        let uploaded_bytes = upload_rects(&self.queue, &self.texture, canvas, w, h, damage)?;
        let regenerated_texels = self.regenerate(damage);
        Ok(MipUpdate {
            uploaded_bytes,
            regenerated_texels,
            moved_texels: 0,
        })
    }

    /// [`update`](Self::update) from a render's [`Damage`]: when the render
    /// moved texels (a scroll by copy), the texture makes the same move on
    /// the GPU and only [`Damage::repainted`] is uploaded (a scrolled list
    /// sends its new strip, not the whole view); the mips are regenerated
    /// over everything that changed. Right under either
    /// [`ScrollCopy`](diegetic::ScrollCopy): a host that updates its texture
    /// only through this sets `ScrollCopy::Host` so the CPU canvas skips the
    /// move as well.
    pub fn update_damage(&mut self, damage: &Damage<'_>) -> Result<MipUpdate, HostError> {
        let canvas = damage.canvas().pixels();
        let Some(moved) = damage.moved().filter(|m| self.fits(m)) else {
            return self.update(canvas, damage.rects());
        };
        let (w, h) = (self.width, self.height);
        // Checked before the move is submitted (upload_rects checks too, but
        // only after it): an error must not leave level 0 half updated.
        if canvas.len() != w as usize * 4 * h as usize {
            return Err(HostError::CanvasSize {
                expected: w as usize * 4 * h as usize,
                actual: canvas.len(),
            });
        }
        let scratch = self.scratch.get_or_insert_with(|| {
            self.device.create_texture(&wgpu::TextureDescriptor {
                label: Some("ui texture move scratch"),
                size: extent(w, h),
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: MIP_FORMAT,
                usage: wgpu::TextureUsages::COPY_SRC | wgpu::TextureUsages::COPY_DST,
                view_formats: &[],
            })
        });
        fn at(texture: &wgpu::Texture, x: u32, y: u32) -> wgpu::TexelCopyTextureInfo<'_> {
            wgpu::TexelCopyTextureInfo {
                texture,
                mip_level: 0,
                origin: wgpu::Origin3d { x, y, z: 0 },
                aspect: wgpu::TextureAspect::All,
            }
        }
        let size = extent(moved.dst.width, moved.dst.height);
        let mut encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("ui texture move"),
            });
        encoder.copy_texture_to_texture(
            at(&self.texture, moved.src_x, moved.src_y),
            at(scratch, 0, 0),
            size,
        );
        encoder.copy_texture_to_texture(
            at(scratch, 0, 0),
            at(&self.texture, moved.dst.x, moved.dst.y),
            size,
        );
        // Submitted before the uploads are queued: writes run ahead of the
        // next submission, so the repainted rects land on the moved texels.
        self.queue.submit([encoder.finish()]);
        let uploaded_bytes =
            upload_rects(&self.queue, &self.texture, canvas, w, h, damage.repainted())?;
        // Everything that changed: under `ScrollCopy::Host` the rects hold
        // only what was repainted, not the moved texels.
        let covered = damage
            .rects()
            .iter()
            .any(|r| r.intersect(&moved.dst) == moved.dst);
        let regenerated_texels = if covered {
            self.regenerate(damage.rects())
        } else {
            let mut changed = damage.rects().to_vec();
            changed.push(moved.dst);
            self.regenerate(&changed)
        };
        Ok(MipUpdate {
            uploaded_bytes,
            regenerated_texels,
            moved_texels: moved.dst.area(),
        })
    }

    /// Whether `m` lies inside level 0 (a render's moves always do).
    fn fits(&self, m: &TexelMove) -> bool {
        let whole = PixelRect::new(0, 0, self.width, self.height);
        !m.dst.is_empty()
            && m.dst.intersect(&whole) == m.dst
            && m.src().intersect(&whole) == m.src()
    }

    /// Regenerates every level below 0 inside `damage` (level-0 texels),
    /// level after level; the texels recomputed.
    fn regenerate(&mut self, damage: &[PixelRect]) -> u64 {
        let (w, h) = (self.width, self.height);
        if damage.is_empty() {
            // An idle frame records no pass and submits nothing.
            return 0;
        }
        let mut regenerated_texels = 0;
        let mut encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("mips"),
            });
        for (i, (target, source)) in self.targets.iter().zip(&self.sources).enumerate() {
            let level = u32::try_from(i + 1).unwrap_or(u32::MAX);
            let rects = || {
                damage
                    .iter()
                    .map(move |r| mip_rect(*r, level, w, h))
                    .filter(|r| !r.is_empty())
            };
            if rects().next().is_none() {
                break;
            }
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("mip level"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: target,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        // Outside the scissors the level keeps what it had.
                        load: wgpu::LoadOp::Load,
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: None,
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_pipeline(&self.pipeline);
            pass.set_bind_group(0, source, &[]);
            for r in rects() {
                pass.set_scissor_rect(r.x, r.y, r.width, r.height);
                pass.draw(0..3, 0..1);
                regenerated_texels += r.area();
            }
        }
        self.queue.submit([encoder.finish()]);
        regenerated_texels
    }

    /// Reads `level` back (premultiplied RGBA8, sRGB-encoded colour, stride
    /// `mip_size(..).0 * 4`); `None` past the last level.
    pub fn read_level(&self, level: u32) -> Result<Option<Vec<u8>>, HostError> {
        if level >= self.level_count() {
            return Ok(None);
        }
        let (w, h) = mip_size(self.width, self.height, level);
        read_texture(&self.device, &self.queue, &self.texture, level, w, h).map(Some)
    }
}
