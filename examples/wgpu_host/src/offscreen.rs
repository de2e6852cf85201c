//! What both GPU pipelines share: opening a headless Vulkan device, and one
//! fullscreen draw into an offscreen `Rgba8Unorm` target that is read back.

use std::sync::mpsc;

use diegetic::PixelRect;

use crate::HostError;
use crate::block_on::block_on;

/// The texture format of every texture and target here: premultiplied RGBA8,
/// no sRGB conversion.
pub(crate) const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// Opens the first Vulkan adapter (a CPU one such as lavapipe is fine).
pub(crate) fn open_device(
    label: &str,
) -> Result<(wgpu::AdapterInfo, wgpu::Device, wgpu::Queue), HostError> {
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
        backends: wgpu::Backends::VULKAN,
        ..wgpu::InstanceDescriptor::new_without_display_handle()
    });
    let adapter = block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
        power_preference: wgpu::PowerPreference::None,
        ..wgpu::RequestAdapterOptions::default()
    }))
    .map_err(|e| HostError::NoAdapter(e.to_string()))?;
    let (device, queue) = block_on(adapter.request_device(&wgpu::DeviceDescriptor {
        label: Some(label),
        required_limits: wgpu::Limits::downlevel_defaults(),
        ..wgpu::DeviceDescriptor::default()
    }))
    .map_err(|e| HostError::Device(e.to_string()))?;
    Ok((adapter.get_info(), device, queue))
}

/// The layout entry of an unfiltered 2D float texture at `binding`, read by
/// the fragment shader (`textureLoad`): every shader here reads its
/// textures so.
pub(crate) fn texture_entry(binding: u32) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::FRAGMENT,
        ty: wgpu::BindingType::Texture {
            sample_type: wgpu::TextureSampleType::Float { filterable: false },
            view_dimension: wgpu::TextureViewDimension::D2,
            multisampled: false,
        },
        count: None,
    }
}

/// A `width × height` 2D texture of `format` with `usage`.
pub(crate) fn texture(
    device: &wgpu::Device,
    label: &str,
    width: u32,
    height: u32,
    format: wgpu::TextureFormat,
    usage: wgpu::TextureUsages,
) -> wgpu::Texture {
    device.create_texture(&wgpu::TextureDescriptor {
        label: Some(label),
        size: extent(width, height),
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage,
        view_formats: &[],
    })
}

/// Draws 3 vertices with `pipeline` and `bind_group` into a fresh
/// `out_width × out_height` target and reads it back: RGBA8, stride
/// `out_width * 4`. The caller has checked the size against the device limit.
pub(crate) fn draw_and_read(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    pipeline: &wgpu::RenderPipeline,
    bind_group: &wgpu::BindGroup,
    out_width: u32,
    out_height: u32,
) -> Result<Vec<u8>, HostError> {
    let target = texture(
        device,
        "offscreen output",
        out_width,
        out_height,
        FORMAT,
        wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
    );
    let view = target.create_view(&wgpu::TextureViewDescriptor::default());
    let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
        label: Some("offscreen"),
    });
    {
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("offscreen"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_pipeline(pipeline);
        pass.set_bind_group(0, bind_group, &[]);
        pass.draw(0..3, 0..1);
    }
    queue.submit([encoder.finish()]);
    read_texture(device, queue, &target, 0, out_width, out_height)
}

/// Reads `mip_level` (`width × height` texels of 4 bytes) of `texture` back:
/// rows tightly packed, stride `width * 4`. The texture needs `COPY_SRC`
/// usage. Waits for the GPU.
pub fn read_texture(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
    mip_level: u32,
    width: u32,
    height: u32,
) -> Result<Vec<u8>, HostError> {
    // Buffer rows must be multiples of COPY_BYTES_PER_ROW_ALIGNMENT (256).
    let row = width * 4;
    let padded =
        row.div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    let readback = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("readback"),
        size: u64::from(padded) * u64::from(height),
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
        label: Some("readback"),
    });
    encoder.copy_texture_to_buffer(
        wgpu::TexelCopyTextureInfo {
            texture,
            mip_level,
            origin: wgpu::Origin3d::ZERO,
            aspect: wgpu::TextureAspect::All,
        },
        wgpu::TexelCopyBufferInfo {
            buffer: &readback,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(padded),
                rows_per_image: Some(height),
            },
        },
        extent(width, height),
    );
    queue.submit([encoder.finish()]);

    let (tx, rx) = mpsc::channel();
    readback.map_async(wgpu::MapMode::Read, .., move |r| {
        // The receiver outlives the poll below; a failed send only means
        // nobody waits any more.
        let _ = tx.send(r);
    });
    device
        .poll(wgpu::PollType::wait_indefinitely())
        .map_err(|e| HostError::Gpu(e.to_string()))?;
    match rx.recv() {
        Ok(Ok(())) => {}
        Ok(Err(e)) => return Err(HostError::Gpu(e.to_string())),
        Err(e) => return Err(HostError::Gpu(e.to_string())),
    }
    // Mapped successfully above (`map_async` reported Ok), so the range is
    // readable.
    let mapped = readback.get_mapped_range(..);
    let mut out = Vec::with_capacity(row as usize * height as usize);
    for line in mapped.chunks_exact(padded as usize) {
        out.extend_from_slice(&line[..row as usize]);
    }
    drop(mapped);
    readback.unmap();
    Ok(out)
}

/// Uploads the `damage` rects (texels, clipped to the `width × height`
/// canvas; empty ones skipped) of `canvas` (premultiplied RGBA8, stride
/// `width * 4`) into level 0 of `texture`, one `queue.write_texture` per
/// rect. Returns the texel bytes sent.
pub(crate) fn upload_rects(
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
    canvas: &[u8],
    width: u32,
    height: u32,
    damage: &[PixelRect],
) -> Result<u64, HostError> {
    let stride = width as usize * 4;
    let expected = stride * height as usize;
    if canvas.len() != expected {
        return Err(HostError::CanvasSize {
            expected,
            actual: canvas.len(),
        });
    }
    let mut sent = 0u64;
    let whole = PixelRect::new(0, 0, width, height);
    for rect in damage
        .iter()
        .map(|r| r.intersect(&whole))
        .filter(|r| !r.is_empty())
    {
        // Hand wgpu exactly the bytes the rect spans, from its first texel
        // to its last, so nothing outside the damage is read.
        let start = rect.y as usize * stride + rect.x as usize * 4;
        let end = start + (rect.height as usize - 1) * stride + rect.width as usize * 4;
        let Some(bytes) = canvas.get(start..end) else {
            continue;
        };
        queue.write_texture(
            wgpu::TexelCopyTextureInfo {
                texture,
                mip_level: 0,
                origin: wgpu::Origin3d {
                    x: rect.x,
                    y: rect.y,
                    z: 0,
                },
                aspect: wgpu::TextureAspect::All,
            },
            bytes,
            wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(width * 4),
                rows_per_image: Some(rect.height),
            },
            extent(rect.width, rect.height),
        );
        sent += u64::from(rect.width) * u64::from(rect.height) * 4;
    }
    Ok(sent)
}

/// A whole-texture upload of `bytes` (tightly packed rows of `bytes_per_texel`).
pub(crate) fn write_whole(
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
    bytes: &[u8],
    width: u32,
    height: u32,
    bytes_per_texel: u32,
) {
    queue.write_texture(
        wgpu::TexelCopyTextureInfo {
            texture,
            mip_level: 0,
            origin: wgpu::Origin3d::ZERO,
            aspect: wgpu::TextureAspect::All,
        },
        bytes,
        wgpu::TexelCopyBufferLayout {
            offset: 0,
            bytes_per_row: Some(width * bytes_per_texel),
            rows_per_image: Some(height),
        },
        extent(width, height),
    );
}

pub(crate) fn extent(width: u32, height: u32) -> wgpu::Extent3d {
    wgpu::Extent3d {
        width,
        height,
        depth_or_array_layers: 1,
    }
}

/// The pipeline every shader here uses: a full-screen triangle from
/// `vs_main` (no vertex buffers), `fs_main` writing `format` unblended,
/// over the one bind group `layout`.
pub(crate) fn fullscreen_pipeline(
    device: &wgpu::Device,
    shader: &wgpu::ShaderModule,
    layout: &wgpu::BindGroupLayout,
    label: &str,
    format: wgpu::TextureFormat,
) -> wgpu::RenderPipeline {
    let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some(label),
        bind_group_layouts: &[Some(layout)],
        immediate_size: 0,
    });
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(label),
        layout: Some(&pipeline_layout),
        vertex: wgpu::VertexState {
            module: shader,
            entry_point: Some("vs_main"),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            buffers: &[],
        },
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: None,
        multisample: wgpu::MultisampleState::default(),
        fragment: Some(wgpu::FragmentState {
            module: shader,
            entry_point: Some("fs_main"),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            targets: &[Some(wgpu::ColorTargetState {
                format,
                blend: None,
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        multiview_mask: None,
        cache: None,
    })
}
