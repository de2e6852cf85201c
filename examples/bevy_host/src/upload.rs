//! Damage uploads: the main world packs each damage rect's texels, the
//! render world writes exactly those rects into the image's GPU texture with
//! `RenderQueue::write_texture`. The `Image` asset is never touched after it
//! is created, so Bevy never re-uploads the whole texture.

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

use bevy::prelude::*;
use bevy::render::render_asset::{RenderAssets, prepare_assets};
use bevy::render::render_resource::{
    Extent3d, Origin3d, TexelCopyBufferLayout, TexelCopyTextureInfo, TextureAspect,
};
use bevy::render::renderer::RenderQueue;
use bevy::render::texture::GpuImage;
use bevy::render::{ExtractSchedule, MainWorld, Render, RenderApp, RenderSystems};
use diegetic::PixelRect;

/// One damage rect's texels, tightly packed (`rect.width * 4` bytes a row,
/// premultiplied sRGB RGBA8).
#[derive(Debug, Clone)]
pub(crate) struct Upload {
    pub image: AssetId<Image>,
    /// The texture size (level 0) the rect belongs to, texels: a rect queued
    /// before a resize is dropped rather than written into the new texture.
    pub size: (u32, u32),
    /// The mip level written (0: the canvas itself).
    pub mip_level: u32,
    /// Texels of that level.
    pub rect: PixelRect,
    pub bytes: Vec<u8>,
    /// Render frames this upload waited for its `GpuImage`.
    pub frames_waiting: u32,
}

/// Render frames an upload waits for its texture before it is dropped (the
/// image was removed, or never prepared): bounds the waiting list.
const MAX_FRAMES_WAITING: u32 = 120;

/// Uploads packed this frame, taken by the render world's extraction. Only
/// present when the app renders, so a headless app keeps no bytes.
#[derive(Resource, Debug, Default)]
pub(crate) struct PendingUploads(Vec<Upload>);

impl PendingUploads {
    pub fn push(&mut self, upload: Upload) {
        self.0.push(upload);
    }
}

/// The bytes one frame packed for upload.
#[derive(Debug, Default, Clone, Copy)]
pub(crate) struct FrameCount {
    bytes: u64,
    rects: u32,
}

impl FrameCount {
    pub fn add(&mut self, bytes: usize) {
        self.bytes += bytes as u64;
        self.rects += 1;
    }
}

/// Texture upload statistics, bytes of premultiplied RGBA8 texels.
///
/// *Queued* counts what the panels' damage produced in the main world (the
/// same in a headless app); *written* counts what the render world handed to
/// `RenderQueue::write_texture` (zero without a render app; with pipelined
/// rendering it trails the queued count by a frame).
#[derive(Resource, Debug, Default, Clone)]
pub struct DiegeticUploadStats {
    /// Bytes queued in the last frame.
    pub queued_last_frame: u64,
    /// Damage rects queued in the last frame.
    pub rects_last_frame: u32,
    /// Bytes queued since the app started.
    pub queued_total: u64,
    /// Frames that queued anything.
    pub frames_with_uploads: u64,
    written: Arc<Written>,
}

#[derive(Debug, Default)]
struct Written {
    total: AtomicU64,
    last: AtomicU64,
}

impl DiegeticUploadStats {
    /// Bytes written to GPU textures since the app started.
    pub fn written_total(&self) -> u64 {
        self.written.total.load(Ordering::Relaxed)
    }

    /// Bytes written to GPU textures by the last render-world frame.
    pub fn written_last_frame(&self) -> u64 {
        self.written.last.load(Ordering::Relaxed)
    }

    pub(crate) fn end_frame(&mut self, frame: FrameCount) {
        self.queued_last_frame = frame.bytes;
        self.rects_last_frame = frame.rects;
        self.queued_total += frame.bytes;
        if frame.bytes > 0 {
            self.frames_with_uploads += 1;
        }
    }
}

/// The render world's side: uploads waiting for their `GpuImage` (an image
/// added this frame is prepared in this frame's `PrepareAssets`; one that is
/// not yet keeps its uploads, in order, until it is).
#[derive(Resource, Default)]
struct RenderUploads {
    waiting: Vec<Upload>,
    written: Arc<Written>,
}

pub(crate) fn build(app: &mut App) {
    app.init_resource::<PendingUploads>();
    let written = app
        .world()
        .resource::<DiegeticUploadStats>()
        .written
        .clone();
    let Some(render_app) = app.get_sub_app_mut(RenderApp) else {
        return;
    };
    render_app
        .insert_resource(RenderUploads {
            waiting: Vec::new(),
            written,
        })
        .add_systems(ExtractSchedule, extract_uploads)
        .add_systems(
            Render,
            write_uploads
                .in_set(RenderSystems::PrepareResources)
                .after(prepare_assets::<GpuImage>),
        );
}

/// Moves this frame's uploads out of the main world (no copy of the bytes).
fn extract_uploads(mut main_world: ResMut<MainWorld>, mut uploads: ResMut<RenderUploads>) {
    if let Some(mut pending) = main_world.get_resource_mut::<PendingUploads>() {
        uploads.waiting.append(&mut pending.0);
    }
}

fn write_uploads(
    mut uploads: ResMut<RenderUploads>,
    images: Res<RenderAssets<GpuImage>>,
    queue: Res<RenderQueue>,
) {
    let uploads = &mut *uploads;
    let mut written = 0u64;
    uploads.waiting.retain_mut(|u| {
        let Some(gpu) = images.get(u.image) else {
            // Not prepared yet: keep it for a later frame, for a while.
            u.frames_waiting += 1;
            return u.frames_waiting < MAX_FRAMES_WAITING;
        };
        let extent = gpu.texture_descriptor.size;
        let (lw, lh) = diegetic::render::mips::mip_size(extent.width, extent.height, u.mip_level);
        if (extent.width, extent.height) != (u.size.0.max(1), u.size.1.max(1))
            || u.mip_level >= gpu.texture_descriptor.mip_level_count
            || u.rect.right() > lw
            || u.rect.bottom() > lh
        {
            // Queued for a texture that has since been resized away.
            return false;
        }
        queue.write_texture(
            TexelCopyTextureInfo {
                texture: &gpu.texture,
                mip_level: u.mip_level,
                origin: Origin3d {
                    x: u.rect.x,
                    y: u.rect.y,
                    z: 0,
                },
                aspect: TextureAspect::All,
            },
            &u.bytes,
            TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(u.rect.width * 4),
                rows_per_image: None,
            },
            Extent3d {
                width: u.rect.width,
                height: u.rect.height,
                depth_or_array_layers: 1,
            },
        );
        written += u.bytes.len() as u64;
        false
    });
    uploads.written.last.store(written, Ordering::Relaxed);
    uploads.written.total.fetch_add(written, Ordering::Relaxed);
}
