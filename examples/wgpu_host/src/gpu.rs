//! The wgpu objects and the three operations: upload, render, read back.

use diegetic::effects::{CRT_WGSL, CrtFrame, CrtUniforms};

use crate::block_on::block_on;
use diegetic::PixelRect;

use crate::HostError;
use crate::offscreen::{
    FORMAT, draw_and_read, extent, fullscreen_pipeline, open_device, texture_entry, upload_rects,
};

/// The CRT effect on a wgpu device: the canvas texture, the pipeline and the
/// uniform buffer. Output targets are created per call of [`render`](Self::render).
#[derive(Debug)]
pub struct GpuCrt {
    adapter_info: wgpu::AdapterInfo,
    device: wgpu::Device,
    queue: wgpu::Queue,
    pipeline: wgpu::RenderPipeline,
    bind_group: wgpu::BindGroup,
    uniforms: wgpu::Buffer,
    canvas: wgpu::Texture,
    width: u32,
    height: u32,
    max_size: u32,
    uploaded_bytes: u64,
}

impl GpuCrt {
    /// Opens the first Vulkan adapter (a CPU one such as lavapipe is fine) and
    /// creates a `width × height` texel canvas texture, initially transparent.
    pub fn new(width: u32, height: u32) -> Result<Self, HostError> {
        let (adapter_info, device, queue) = open_device("diegetic-crt")?;
        let max_size = device.limits().max_texture_dimension_2d;
        if width == 0 || height == 0 || width > max_size || height > max_size {
            return Err(HostError::BadSize { width, height });
        }

        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("crt.wgsl"),
            source: wgpu::ShaderSource::Wgsl(CRT_WGSL.into()),
        });
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("crt"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: false,
                        min_binding_size: wgpu::BufferSize::new(CrtUniforms::SIZE as u64),
                    },
                    count: None,
                },
                texture_entry(1),
            ],
        });
        let pipeline = fullscreen_pipeline(&device, &shader, &layout, "crt", FORMAT);
        let uniforms = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("crt uniforms"),
            size: CrtUniforms::SIZE as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let canvas = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("ui canvas"),
            size: extent(width, height),
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: FORMAT,
            usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
            view_formats: &[],
        });
        let view = canvas.create_view(&wgpu::TextureViewDescriptor::default());
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("crt"),
            layout: &layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: uniforms.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::TextureView(&view),
                },
            ],
        });
        if let Some(e) = block_on(scope.pop()) {
            return Err(HostError::Gpu(e.to_string()));
        }
        Ok(Self {
            adapter_info,
            device,
            queue,
            pipeline,
            bind_group,
            uniforms,
            canvas,
            width,
            height,
            max_size,
            uploaded_bytes: 0,
        })
    }

    /// The adapter in use (name, driver, device type).
    pub fn adapter_info(&self) -> &wgpu::AdapterInfo {
        &self.adapter_info
    }

    /// Canvas size in texels.
    pub fn canvas_size(&self) -> (u32, u32) {
        (self.width, self.height)
    }

    /// Uploads the `damage` rects (texels, as returned by `Ui::render`) of
    /// `canvas` (the whole premultiplied RGBA8 canvas, stride `width * 4`)
    /// into the canvas texture, one `queue.write_texture` per rect. Rects are
    /// clipped to the canvas; empty ones are skipped. Returns the texel bytes
    /// sent by this call.
    pub fn upload(&mut self, canvas: &[u8], damage: &[PixelRect]) -> Result<u64, HostError> {
        let sent = upload_rects(
            &self.queue,
            &self.canvas,
            canvas,
            self.width,
            self.height,
            damage,
        )?;
        self.uploaded_bytes += sent;
        Ok(sent)
    }

    /// Texel bytes uploaded since this host was created.
    pub fn uploaded_bytes(&self) -> u64 {
        self.uploaded_bytes
    }

    /// Renders `frame` over the current canvas texture into an `out_width ×
    /// out_height` image and reads it back: premultiplied (opaque) RGBA8,
    /// stride `out_width * 4` — the layout of
    /// [`render_cpu`](diegetic::effects::render_cpu)'s output.
    pub fn render(
        &mut self,
        frame: &CrtFrame,
        out_width: u32,
        out_height: u32,
    ) -> Result<Vec<u8>, HostError> {
        if out_width == 0
            || out_height == 0
            || out_width > self.max_size
            || out_height > self.max_size
        {
            return Err(HostError::BadSize {
                width: out_width,
                height: out_height,
            });
        }
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let u = CrtUniforms::new(frame, out_width, out_height);
        self.queue.write_buffer(&self.uniforms, 0, &u.to_bytes());
        let out = draw_and_read(
            &self.device,
            &self.queue,
            &self.pipeline,
            &self.bind_group,
            out_width,
            out_height,
        )?;
        if let Some(e) = block_on(scope.pop()) {
            return Err(HostError::Gpu(e.to_string()));
        }
        Ok(out)
    }
}
