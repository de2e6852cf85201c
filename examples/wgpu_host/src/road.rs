//! The road blend shader (`diegetic::terrain::ROAD_BLEND_WGSL`) on a wgpu device.

use diegetic::terrain::{ROAD_BLEND_WGSL, Rgba8, RoadBlendUniforms};

use crate::HostError;
use crate::block_on::block_on;
use crate::offscreen::{
    FORMAT, draw_and_read, fullscreen_pipeline, open_device, texture, texture_entry, write_whole,
};

/// The road blend `Lerp(base, detail, alpha)` (eq. 12) on a wgpu device:
/// the pipeline; textures are created per [`render`](Self::render) call.
#[derive(Debug)]
pub struct GpuRoadBlend {
    adapter_info: wgpu::AdapterInfo,
    device: wgpu::Device,
    queue: wgpu::Queue,
    pipeline: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    max_size: u32,
}

impl GpuRoadBlend {
    /// Opens the first Vulkan adapter and builds the pipeline.
    pub fn new() -> Result<Self, HostError> {
        let (adapter_info, device, queue) = open_device("diegetic-road-blend")?;
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("road_blend.wgsl"),
            source: wgpu::ShaderSource::Wgsl(ROAD_BLEND_WGSL.into()),
        });
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("road blend"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: false,
                        min_binding_size: wgpu::BufferSize::new(RoadBlendUniforms::SIZE as u64),
                    },
                    count: None,
                },
                texture_entry(1),
                texture_entry(2),
                texture_entry(3),
            ],
        });
        let pipeline = fullscreen_pipeline(&device, &shader, &layout, "road blend", FORMAT);
        if let Some(e) = block_on(scope.pop()) {
            return Err(HostError::Gpu(e.to_string()));
        }
        let max_size = device.limits().max_texture_dimension_2d;
        Ok(Self {
            adapter_info,
            device,
            queue,
            pipeline,
            layout,
            max_size,
        })
    }

    /// The adapter in use (name, driver, device type).
    pub fn adapter_info(&self) -> &wgpu::AdapterInfo {
        &self.adapter_info
    }

    /// Blends `detail` (tiled) into `base` by the per-texel signed edge
    /// distances `edge` (world units, one per base texel) and reads the
    /// result back: premultiplied RGBA8 of the base's size, the layout of
    /// [`blend_cpu`](diegetic::terrain::blend_cpu)'s output.
    pub fn render(
        &mut self,
        base: Rgba8<'_>,
        detail: Rgba8<'_>,
        edge: &[f32],
        uniforms: &RoadBlendUniforms,
    ) -> Result<Vec<u8>, HostError> {
        for img in [&base, &detail] {
            let (w, h) = (img.width, img.height);
            if w == 0 || h == 0 || w > self.max_size || h > self.max_size {
                return Err(HostError::BadSize {
                    width: w,
                    height: h,
                });
            }
            let expected = w as usize * h as usize * 4;
            if img.data.len() != expected {
                return Err(HostError::CanvasSize {
                    expected,
                    actual: img.data.len(),
                });
            }
        }
        let texels = base.width as usize * base.height as usize;
        if edge.len() != texels {
            return Err(HostError::CanvasSize {
                expected: texels * 4,
                actual: edge.len() * 4,
            });
        }
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let usage = wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST;
        let upload = |label, img: &Rgba8<'_>| {
            let t = texture(&self.device, label, img.width, img.height, FORMAT, usage);
            write_whole(&self.queue, &t, img.data, img.width, img.height, 4);
            t
        };
        let base_tex = upload("road base", &base);
        let detail_tex = upload("road detail", &detail);
        let edge_tex = texture(
            &self.device,
            "road edge distance",
            base.width,
            base.height,
            wgpu::TextureFormat::R32Float,
            usage,
        );
        let edge_bytes: Vec<u8> = edge.iter().flat_map(|e| e.to_le_bytes()).collect();
        write_whole(
            &self.queue,
            &edge_tex,
            &edge_bytes,
            base.width,
            base.height,
            4,
        );
        let uniform_buf = self.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("road blend uniforms"),
            size: RoadBlendUniforms::SIZE as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        self.queue
            .write_buffer(&uniform_buf, 0, &uniforms.to_bytes());
        let views = [&base_tex, &detail_tex, &edge_tex]
            .map(|t| t.create_view(&wgpu::TextureViewDescriptor::default()));
        let bind_group = self.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("road blend"),
            layout: &self.layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: uniform_buf.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::TextureView(&views[0]),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: wgpu::BindingResource::TextureView(&views[1]),
                },
                wgpu::BindGroupEntry {
                    binding: 3,
                    resource: wgpu::BindingResource::TextureView(&views[2]),
                },
            ],
        });
        let out = draw_and_read(
            &self.device,
            &self.queue,
            &self.pipeline,
            &bind_group,
            base.width,
            base.height,
        )?;
        if let Some(e) = block_on(scope.pop()) {
            return Err(HostError::Gpu(e.to_string()));
        }
        Ok(out)
    }
}
