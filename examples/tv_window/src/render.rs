//! The wgpu side of the windowed host: one scene pass into an offscreen
//! sRGB frame (the cabinet lit simply, the screen with the CRT effect per
//! fragment over the mipped UI texture), then a blit into the window's
//! surface. The offscreen frame is what `--screenshot` saves.

use std::error::Error;

use diegetic::PixelRect;
use diegetic::glam::{Vec2, Vec3};
use diegetic::surface::TriangleMesh;
use diegetic_wgpu_host::{GpuMipTexture, MipUpdate, block_on, read_texture};

use crate::app::TvApp;
use crate::scene;

/// The offscreen frame's format: what the screen shader writes (linear
/// light, stored sRGB-encoded) and what a screenshot contains.
pub const FRAME_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;
const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
/// Camera uniform: view_proj (64 bytes), light (16), eye (16).
const CAMERA_SIZE: u64 = 96;
/// Subdivisions of the bulged screen per direction.
const SCREEN_SEGMENTS: u32 = 48;

/// The GPU objects of the scene.
#[derive(Debug)]
pub struct Renderer {
    device: wgpu::Device,
    queue: wgpu::Queue,
    ui: GpuMipTexture,
    crt: wgpu::Buffer,
    camera: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    matte: wgpu::RenderPipeline,
    screen: wgpu::RenderPipeline,
    matte_vertices: wgpu::Buffer,
    matte_count: u32,
    screen_vertices: wgpu::Buffer,
    screen_indices: wgpu::Buffer,
    screen_count: u32,
    blit_layout: wgpu::BindGroupLayout,
    blit: Option<wgpu::RenderPipeline>,
    frame: Target,
}

/// The offscreen colour and depth targets of one window size.
#[derive(Debug)]
struct Target {
    color: wgpu::Texture,
    color_view: wgpu::TextureView,
    depth_view: wgpu::TextureView,
    blit_group: wgpu::BindGroup,
    width: u32,
    height: u32,
}

/// sRGB-encoded colour → linear light (the scene's colours are given as
/// display values).
fn linear(c: Vec3) -> Vec3 {
    let f = |v: f32| {
        if v <= 0.04045 {
            v / 12.92
        } else {
            ((v + 0.055) / 1.055).powf(2.4)
        }
    };
    Vec3::new(f(c.x), f(c.y), f(c.z))
}

fn bytes_f32(values: impl IntoIterator<Item = f32>) -> Vec<u8> {
    values.into_iter().flat_map(f32::to_le_bytes).collect()
}

/// Flat-shaded triangles of `mesh` in `color`: position, normal, colour.
fn push_matte(out: &mut Vec<f32>, mesh: &TriangleMesh, color: Vec3) {
    let (positions, _, indices) = mesh;
    let color = linear(color);
    for tri in indices.chunks_exact(3) {
        let p = [tri[0], tri[1], tri[2]].map(|i| positions.get(i as usize).copied());
        let [Some(a), Some(b), Some(c)] = p else {
            continue;
        };
        let n = (b - a).cross(c - a).normalize_or(Vec3::Z);
        for v in [a, b, c] {
            out.extend_from_slice(&[v.x, v.y, v.z, n.x, n.y, n.z, color.x, color.y, color.z]);
        }
    }
}

impl Renderer {
    /// Creates the scene on `device` for a `width × height` window; `surface`
    /// is the window's surface format (`None`: offscreen only). The UI
    /// texture is `canvas` texels.
    pub fn new(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        surface: Option<wgpu::TextureFormat>,
        (width, height): (u32, u32),
        canvas: (u32, u32),
    ) -> Result<Self, Box<dyn Error>> {
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let ui = GpuMipTexture::on_device(device, queue, canvas.0, canvas.1)?;
        let source = format!(
            "{}\n{}",
            diegetic::effects::CRT_WGSL_MATH,
            include_str!("scene.wgsl")
        );
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("scene.wgsl"),
            source: wgpu::ShaderSource::Wgsl(source.into()),
        });
        let uniform = |binding, size| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Uniform,
                has_dynamic_offset: false,
                min_binding_size: wgpu::BufferSize::new(size),
            },
            count: None,
        };
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("scene"),
            entries: &[
                uniform(0, diegetic::effects::CrtUniforms::SIZE as u64),
                uniform(1, CAMERA_SIZE),
                wgpu::BindGroupLayoutEntry {
                    binding: 2,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 3,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                    count: None,
                },
            ],
        });
        let buffer = |label, size| {
            device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            })
        };
        let crt = buffer("crt uniforms", diegetic::effects::CrtUniforms::SIZE as u64);
        let camera = buffer("camera", CAMERA_SIZE);
        // Trilinear + anisotropic: the menu stays readable from the side and
        // from across the room.
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("ui"),
            address_mode_u: wgpu::AddressMode::ClampToEdge,
            address_mode_v: wgpu::AddressMode::ClampToEdge,
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            mipmap_filter: wgpu::MipmapFilterMode::Linear,
            anisotropy_clamp: 16,
            ..wgpu::SamplerDescriptor::default()
        });
        let ui_view = ui
            .texture()
            .create_view(&wgpu::TextureViewDescriptor::default());
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("scene"),
            layout: &layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: crt.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: camera.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: wgpu::BindingResource::TextureView(&ui_view),
                },
                wgpu::BindGroupEntry {
                    binding: 3,
                    resource: wgpu::BindingResource::Sampler(&sampler),
                },
            ],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("scene"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let f32x3 = |location, offset| wgpu::VertexAttribute {
            format: wgpu::VertexFormat::Float32x3,
            offset,
            shader_location: location,
        };
        let matte_attributes = [f32x3(0, 0), f32x3(1, 12), f32x3(2, 24)];
        let screen_attributes = [
            f32x3(0, 0),
            wgpu::VertexAttribute {
                format: wgpu::VertexFormat::Float32x2,
                offset: 12,
                shader_location: 1,
            },
        ];
        let pipeline = |label, vs, fs, stride, attributes: &[wgpu::VertexAttribute]| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(label),
                layout: Some(&pipeline_layout),
                vertex: wgpu::VertexState {
                    module: &shader,
                    entry_point: Some(vs),
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                    buffers: &[wgpu::VertexBufferLayout {
                        array_stride: stride,
                        step_mode: wgpu::VertexStepMode::Vertex,
                        attributes,
                    }],
                },
                // No culling: the cabinet's quads face either way.
                primitive: wgpu::PrimitiveState::default(),
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: DEPTH_FORMAT,
                    depth_write_enabled: Some(true),
                    depth_compare: Some(wgpu::CompareFunction::Less),
                    stencil: wgpu::StencilState::default(),
                    bias: wgpu::DepthBiasState::default(),
                }),
                multisample: wgpu::MultisampleState::default(),
                fragment: Some(wgpu::FragmentState {
                    module: &shader,
                    entry_point: Some(fs),
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format: FRAME_FORMAT,
                        blend: None,
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        let matte = pipeline("matte", "vs_matte", "fs_matte", 36, &matte_attributes);
        let screen = pipeline("screen", "vs_screen", "fs_screen", 20, &screen_attributes);

        let cabinet = scene::cabinet()?;
        let mut matte_data = Vec::new();
        for (quad, color) in &cabinet.quads {
            push_matte(&mut matte_data, &quad.tessellate(1), *color);
        }
        for (knob, color) in &cabinet.knobs {
            push_matte(&mut matte_data, &knob.tessellate(12), *color);
        }
        let (positions, uvs, indices) = scene::screen()?.tessellate(SCREEN_SEGMENTS);
        let screen_data: Vec<f32> = positions
            .iter()
            .zip(&uvs)
            .flat_map(|(p, uv)| [p.x, p.y, p.z, uv.x, uv.y])
            .collect();
        let vertex_buffer = |label, bytes: &[u8], usage| {
            let buffer = device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size: bytes.len().max(4) as u64,
                usage: usage | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            });
            queue.write_buffer(&buffer, 0, bytes);
            buffer
        };
        let matte_vertices = vertex_buffer(
            "matte vertices",
            &bytes_f32(matte_data.iter().copied()),
            wgpu::BufferUsages::VERTEX,
        );
        let screen_vertices = vertex_buffer(
            "screen vertices",
            &bytes_f32(screen_data),
            wgpu::BufferUsages::VERTEX,
        );
        let index_bytes: Vec<u8> = indices.iter().flat_map(|i| i.to_le_bytes()).collect();
        let screen_indices =
            vertex_buffer("screen indices", &index_bytes, wgpu::BufferUsages::INDEX);

        let blit_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("blit"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Texture {
                    sample_type: wgpu::TextureSampleType::Float { filterable: false },
                    view_dimension: wgpu::TextureViewDimension::D2,
                    multisampled: false,
                },
                count: None,
            }],
        });
        let blit = surface.map(|format| blit_pipeline(device, &blit_layout, format));
        let frame = Target::new(device, &blit_layout, width, height);
        if let Some(e) = block_on(scope.pop()) {
            return Err(e.to_string().into());
        }
        Ok(Self {
            device: device.clone(),
            queue: queue.clone(),
            ui,
            crt,
            camera,
            bind_group,
            matte,
            screen,
            matte_count: u32::try_from(matte_data.len() / 9)?,
            matte_vertices,
            screen_vertices,
            screen_indices,
            screen_count: u32::try_from(indices.len())?,
            blit_layout,
            blit,
            frame,
        })
    }

    /// The device everything here lives on.
    pub fn device(&self) -> &wgpu::Device {
        &self.device
    }

    /// The offscreen frame's size, pixels.
    pub fn size(&self) -> (u32, u32) {
        (self.frame.width, self.frame.height)
    }

    /// Follows a window resize (sizes of 0 are kept at 1).
    pub fn resize(&mut self, width: u32, height: u32) {
        let (width, height) = (width.max(1), height.max(1));
        if (width, height) != self.size() {
            self.frame = Target::new(&self.device, &self.blit_layout, width, height);
        }
    }

    /// Uploads the `damage` rects of the UI canvas and regenerates the mip
    /// chain inside them only: the bytes and mip texels this cost.
    pub fn upload(
        &mut self,
        canvas: &[u8],
        damage: &[PixelRect],
    ) -> Result<MipUpdate, Box<dyn Error>> {
        Ok(self.ui.update(canvas, damage)?)
    }

    /// Draws the scene as `app` sees it into the offscreen frame, then into
    /// `surface` (the window's current texture) when given.
    pub fn draw(&mut self, app: &TvApp, surface: Option<&wgpu::TextureView>) {
        if let Some(u) = app.crt_uniforms() {
            self.queue.write_buffer(&self.crt, 0, &u.to_bytes());
        }
        let view_proj = app
            .orbit()
            .view_proj(Vec2::new(self.frame.width as f32, self.frame.height as f32));
        let eye = app.orbit().eye();
        let light = Vec3::new(0.45, 0.8, 0.6);
        let camera = bytes_f32(
            view_proj
                .to_cols_array()
                .into_iter()
                .chain([light.x, light.y, light.z, 0.0, eye.x, eye.y, eye.z, 1.0]),
        );
        self.queue.write_buffer(&self.camera, 0, &camera);
        let mut encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("frame"),
            });
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("scene"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &self.frame.color_view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color {
                            r: 0.012,
                            g: 0.013,
                            b: 0.016,
                            a: 1.0,
                        }),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &self.frame.depth_view,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Discard,
                    }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_bind_group(0, &self.bind_group, &[]);
            pass.set_pipeline(&self.matte);
            pass.set_vertex_buffer(0, self.matte_vertices.slice(..));
            pass.draw(0..self.matte_count, 0..1);
            pass.set_pipeline(&self.screen);
            pass.set_vertex_buffer(0, self.screen_vertices.slice(..));
            pass.set_index_buffer(self.screen_indices.slice(..), wgpu::IndexFormat::Uint32);
            pass.draw_indexed(0..self.screen_count, 0, 0..1);
        }
        if let (Some(view), Some(blit)) = (surface, &self.blit) {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("blit"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view,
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
            pass.set_pipeline(blit);
            pass.set_bind_group(0, &self.frame.blit_group, &[]);
            pass.draw(0..3, 0..1);
        }
        self.queue.submit([encoder.finish()]);
    }

    /// The last drawn frame: RGBA8, sRGB-encoded, opaque, stride width × 4.
    pub fn read_frame(&self) -> Result<Vec<u8>, Box<dyn Error>> {
        let (w, h) = self.size();
        Ok(read_texture(
            &self.device,
            &self.queue,
            &self.frame.color,
            0,
            w,
            h,
        )?)
    }
}

impl Target {
    fn new(
        device: &wgpu::Device,
        blit_layout: &wgpu::BindGroupLayout,
        width: u32,
        height: u32,
    ) -> Self {
        let size = wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        };
        let texture = |label, format, usage| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size,
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: &[],
            })
        };
        let color = texture(
            "frame",
            FRAME_FORMAT,
            wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::COPY_SRC,
        );
        let depth = texture(
            "depth",
            DEPTH_FORMAT,
            wgpu::TextureUsages::RENDER_ATTACHMENT,
        );
        let color_view = color.create_view(&wgpu::TextureViewDescriptor::default());
        let blit_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("blit"),
            layout: blit_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::TextureView(&color_view),
            }],
        });
        Self {
            depth_view: depth.create_view(&wgpu::TextureViewDescriptor::default()),
            color,
            color_view,
            blit_group,
            width,
            height,
        }
    }
}

fn blit_pipeline(
    device: &wgpu::Device,
    layout: &wgpu::BindGroupLayout,
    format: wgpu::TextureFormat,
) -> wgpu::RenderPipeline {
    let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("blit.wgsl"),
        source: wgpu::ShaderSource::Wgsl(include_str!("blit.wgsl").into()),
    });
    let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some("blit"),
        bind_group_layouts: &[Some(layout)],
        immediate_size: 0,
    });
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("blit"),
        layout: Some(&pipeline_layout),
        vertex: wgpu::VertexState {
            module: &shader,
            entry_point: Some("vs_main"),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            buffers: &[],
        },
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: None,
        multisample: wgpu::MultisampleState::default(),
        fragment: Some(wgpu::FragmentState {
            module: &shader,
            entry_point: Some(if format.is_srgb() {
                "fs_srgb"
            } else {
                "fs_unorm"
            }),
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
