//! Bevy integration for diegetic: a [`Panel`] on any Bevy mesh.
//!
//! ```no_run
//! use bevy::prelude::*;
//! use diegetic::{Size, Ui};
//! use diegetic_bevy::{DiegeticAction, DiegeticPanel, DiegeticPlugin};
//! use diegetic_widgets::Button;
//!
//! fn setup(mut commands: Commands, mut meshes: ResMut<Assets<Mesh>>) {
//!     let mut ui = Ui::new(Size::new(256.0, 128.0));
//!     ui.set_root(Button::new("PLAY"));
//!     commands.spawn((
//!         Mesh3d(meshes.add(Rectangle::new(2.0, 1.0))),
//!         DiegeticPanel::from_ui(ui),
//!     ));
//! }
//!
//! fn react(mut actions: MessageReader<DiegeticAction>) {
//!     for a in actions.read() {
//!         info!("{:?} did {:?}", a.widget, a.action);
//!     }
//! }
//!
//! App::new()
//!     .add_plugins((DefaultPlugins, DiegeticPlugin))
//!     .add_systems(Startup, setup)
//!     .add_systems(Update, react)
//!     .run();
//! ```
//!
//! # What the plugin does each frame
//!
//! All in `PostUpdate`, after transform propagation, in this order
//! ([`DiegeticSystems`]):
//!
//! 1. **Attach** — a new [`DiegeticPanel`] gets its surface (built from the
//!    entity's [`Mesh3d`] as a [`BevyMeshSurface`], or the panel's own with
//!    [`PanelSurface::Own`]), its texture (an sRGB RGBA8 [`Image`] of
//!    [`Panel::texture_size`], uninitialised: every texel arrives through a
//!    damage upload) and, per [`PanelLook`], a material.
//! 2. **Sync** — [`Panel::set_transform`] from the entity's
//!    [`GlobalTransform`]; the effect time from [`Time`].
//! 3. **Input** — the mouse (window cursor → camera ray, [`DiegeticMouse`])
//!    and every [`DiegeticPointer`] (XR hands, lasers) are cast with Bevy's
//!    [`MeshRayCast`];
//!    the nearest hit's triangle and barycentrics go to
//!    [`Panel::pointer_hit`]. A pressed or captured pointer stays with its
//!    panel: when its ray leaves the mesh, [`Panel::pointer_ray`] continues
//!    the drag past the edge. Keys and text go to the focused panel
//!    ([`DiegeticFocus`]).
//! 4. **Step** — [`Panel::advance`] (animation, dwell), update, render; the
//!    damage rects' bytes are handed to the render world, which writes
//!    **only those rects** into the image's GPU texture with
//!    `RenderQueue::write_texture` ([`DiegeticUploadStats`] counts them);
//!    actions go out as [`DiegeticAction`] messages.
//!
//! # Coordinate spaces
//!
//! World space is Bevy's (metres by convention, +Y up). The surface built
//! from a mesh lives in the mesh's own space and is placed by the entity's
//! `GlobalTransform`. UVs follow Bevy's convention, `(0, 0)` at the
//! texture's top-left. Canvas positions are texels, origin top-left.
//!
//! # Accessibility
//!
//! Not grafted into `bevy_a11y`: Bevy 0.19's `bevy_a11y` and `bevy_winit`
//! are built on AccessKit 0.24, diegetic on 0.25, so a
//! [`Ui::accessibility_update`](diegetic::Ui::accessibility_update) cannot be
//! handed to Bevy's adapter as is.

#![forbid(unsafe_code)]

pub mod convert;
mod crt;
mod input;
mod surface;
mod upload;

use std::sync::{Arc, Mutex, MutexGuard, PoisonError};

use bevy::asset::RenderAssetUsages;
use bevy::camera::primitives::Aabb;
use bevy::image::{ImageSampler, ImageSamplerDescriptor};
use bevy::prelude::*;
use bevy::render::RenderApp;
use bevy::render::render_resource::{Extent3d, TextureDimension, TextureFormat};
use bevy::transform::TransformSystems;
use diegetic::render::mips::{MipChain, mip_level_count, mip_rect, mip_size};
use diegetic::{
    Action, Panel, PixelRect, SurfaceHit, SurfacePoint, SurfaceRaycaster, Ui, WidgetId,
};

pub use crt::{CRT_SHADER, CrtMaterial, CrtUniformBlock, crt_shader_source};
pub use input::{DiegeticFocus, DiegeticMouse, DiegeticPointer, DiegeticPointerEvent, key_of};
pub use surface::{BevyMeshSurface, MeshConversionError};
pub use upload::DiegeticUploadStats;

/// Adds the panel systems, the [`DiegeticAction`] and
/// [`DiegeticPointerEvent`] messages, the [`DiegeticUploadStats`],
/// [`DiegeticFocus`] and [`DiegeticMouse`] resources and, when the app
/// renders, the [`CrtMaterial`] and the render-world upload.
///
/// Needs `Assets<Mesh>` and `Assets<Image>` (`MeshPlugin`, `ImagePlugin`),
/// a [`Time`], and visibility propagation (`VisibilityPlugin`: a free
/// pointer only meets visible meshes), all part of `DefaultPlugins`.
/// Without a render app (headless tests) everything but the GPU upload
/// runs, and the stats count the bytes that would be uploaded.
#[derive(Debug, Default, Clone, Copy)]
pub struct DiegeticPlugin;

/// The plugin's systems, in `PostUpdate` after transform propagation, run in
/// this order (see the crate docs).
#[derive(SystemSet, Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum DiegeticSystems {
    /// Surfaces, textures and materials of new panels.
    Attach,
    /// Transforms and effect time.
    Sync,
    /// Pointers, keys and text.
    Input,
    /// Animation, layout, paint, uploads, actions.
    Step,
}

impl Plugin for DiegeticPlugin {
    fn build(&self, app: &mut App) {
        // The input systems read these; `InputPlugin` registers them too
        // (registering twice is a no-op), a headless app may not have it.
        app.add_message::<bevy::input::keyboard::KeyboardInput>()
            .add_message::<bevy::input::mouse::MouseWheel>()
            .add_message::<DiegeticAction>()
            .add_message::<DiegeticPointerEvent>()
            .init_resource::<DiegeticUploadStats>()
            .init_resource::<DiegeticFocus>()
            .init_resource::<DiegeticMouse>()
            .init_resource::<input::PointerRouting>()
            .configure_sets(
                PostUpdate,
                (
                    DiegeticSystems::Attach,
                    DiegeticSystems::Sync,
                    DiegeticSystems::Input,
                    DiegeticSystems::Step,
                )
                    .chain()
                    .after(TransformSystems::Propagate),
            )
            .add_systems(
                PostUpdate,
                (
                    attach_panels.in_set(DiegeticSystems::Attach),
                    sync_panels.in_set(DiegeticSystems::Sync),
                    (input::mouse_pointer, input::route_pointers, input::keyboard)
                        .chain()
                        .in_set(DiegeticSystems::Input),
                    step_panels.in_set(DiegeticSystems::Step),
                ),
            );
        if app.get_sub_app(RenderApp).is_some() {
            crt::build(app);
            upload::build(app);
        }
    }
}

/// Which surface a [`DiegeticPanel`] hit-tests against.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum PanelSurface {
    /// The entity's own [`Mesh3d`] (positions, `ATTRIBUTE_UV_0`, indices),
    /// rebuilt when the mesh changes; rays are cast by Bevy's mesh picking.
    #[default]
    FromMesh,
    /// The surface the [`Panel`] was built with (an analytic
    /// `SphereCapSurface`, a `MeshSurface`…); rays go to
    /// [`Panel::pointer_ray`]. The entity's mesh is then only what is drawn,
    /// and should show the same shape.
    Own,
}

/// How the plugin draws a panel's texture.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum PanelLook {
    /// An unlit [`StandardMaterial`] with the texture (premultiplied alpha).
    #[default]
    Unlit,
    /// A [`CrtMaterial`] running the panel's effect (`Panel::with_effect`;
    /// without one, the picture is shown unwarped) per fragment.
    Crt,
    /// No material: the app puts [`DiegeticPanel::image`] on its own.
    Custom,
}

/// A diegetic [`Panel`] shown on this entity's [`Mesh3d`].
///
/// The plugin takes over the panel's surface (unless [`PanelSurface::Own`]),
/// its transform and its effect time; everything else (building widgets,
/// reading state) goes through [`panel`](Self::panel) /
/// [`panel_mut`](Self::panel_mut).
#[derive(Component)]
#[require(Transform, Visibility)]
pub struct DiegeticPanel {
    /// Whether the texture has a mip chain.
    mipmaps: bool,
    /// A component must be `Sync`; a `Panel` is `Send` only (its widgets are
    /// `dyn Widget`, not `Sync`). The plugin's systems reach it through
    /// `&mut` ([`Mutex::get_mut`], no locking); only shared access locks.
    panel: Mutex<Panel>,
    surface: PanelSurface,
    look: PanelLook,
    attached: Option<Attached>,
}

/// What the plugin made for an attached panel.
struct Attached {
    image: Handle<Image>,
    /// Texture size, texels.
    size: (u32, u32),
    /// The mesh the surface was built from (`None` for [`PanelSurface::Own`]).
    mesh: Option<AssetId<Mesh>>,
    /// The same surface the panel holds, for turning Bevy's triangle hits
    /// into [`SurfaceHit`]s (the panel exposes its surface only as a
    /// `dyn SurfaceRaycaster`).
    picked: Option<Arc<BevyMeshSurface>>,
    /// The whole canvas must be uploaded (new or resized texture).
    full_upload: bool,
    /// The CPU mip chain, regenerated inside the damage and uploaded with
    /// it (`None` without mipmaps, or before the first frame).
    mips: Option<MipChain>,
}

impl std::fmt::Debug for DiegeticPanel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("DiegeticPanel")
            .field("panel", &*self.panel())
            .field("surface", &self.surface)
            .field("look", &self.look)
            .field("image", &self.image())
            .finish()
    }
}

impl DiegeticPanel {
    /// Shows `panel` on the entity's mesh, hit-testing that mesh
    /// ([`PanelSurface::FromMesh`]), drawn unlit ([`PanelLook::Unlit`]).
    /// The panel's UV rectangle, UV origin and effect are kept.
    pub fn new(panel: Panel) -> Self {
        Self {
            mipmaps: true,
            panel: Mutex::new(panel),
            surface: PanelSurface::FromMesh,
            look: PanelLook::Unlit,
            attached: None,
        }
    }

    /// [`new`](Self::new) for a bare `ui` (its canvas over the mesh's whole
    /// UV square). The surface is replaced by the mesh's when attached, so
    /// this is for [`PanelSurface::FromMesh`] only: with
    /// [`PanelSurface::Own`] it would hit nothing (use [`new`](Self::new)
    /// with a panel built on its surface).
    pub fn from_ui(ui: Ui) -> Self {
        Self::new(Panel::new(ui, NoSurface))
    }

    /// Hit-tests the panel's own surface instead of the mesh.
    pub fn with_surface(mut self, surface: PanelSurface) -> Self {
        self.surface = surface;
        self
    }

    /// Whether the texture gets a full mip chain (default `true`), kept up
    /// to date inside the damage on the CPU
    /// ([`MipChain`]) and uploaded with it: a panel
    /// seen from afar or at a grazing angle does not shimmer. Costs a third
    /// more texture memory and upload bytes.
    pub fn with_mipmaps(mut self, mipmaps: bool) -> Self {
        self.mipmaps = mipmaps;
        self
    }

    /// Draws the texture as `look`.
    pub fn with_look(mut self, look: PanelLook) -> Self {
        self.look = look;
        self
    }

    /// The panel, for reading (a lock: the component holds it in a
    /// [`Mutex`], see the field). Prefer [`panel_mut`](Self::panel_mut) in
    /// systems that have `&mut DiegeticPanel`: it does not lock.
    pub fn panel(&self) -> MutexGuard<'_, Panel> {
        // A panic while the lock was held leaves the panel as it was; its
        // state is still consistent enough to read.
        self.panel.lock().unwrap_or_else(PoisonError::into_inner)
    }

    /// The panel, mutably (widgets, focus, effect…). Replacing its surface
    /// of a [`PanelSurface::FromMesh`] panel is undone at the next mesh change.
    pub fn panel_mut(&mut self) -> &mut Panel {
        self.panel.get_mut().unwrap_or_else(PoisonError::into_inner)
    }

    /// Which surface rays are tested against.
    pub fn surface_kind(&self) -> PanelSurface {
        self.surface
    }

    /// The texture the canvas is uploaded into, once the plugin attached
    /// the panel (the frame after it was spawned with its mesh loaded).
    pub fn image(&self) -> Option<&Handle<Image>> {
        self.attached.as_ref().map(|a| &a.image)
    }

    /// Whether the plugin has attached the panel (surface and texture made).
    pub fn is_attached(&self) -> bool {
        self.attached.is_some()
    }

    /// The world-space hit of `ray` on this panel's mesh from a Bevy
    /// ray-cast result: `triangle` (index into the index buffer / 3) and
    /// `barycentric` weights (Bevy's `RayMeshHit::barycentric_coords`).
    /// `None` for a [`PanelSurface::Own`] panel, one not attached yet, or an
    /// unknown / degenerate triangle.
    pub fn hit_from_triangle(
        &self,
        triangle: usize,
        barycentric: Vec3,
        ray: &diegetic::Ray,
    ) -> Option<SurfaceHit> {
        let picked = self.attached.as_ref()?.picked.as_ref()?;
        picked.hit_from_triangle(
            triangle,
            convert::vec3(barycentric),
            self.panel().transform(),
            ray,
        )
    }
}

/// An [`Action`] a panel's widget emitted, for game systems
/// (`MessageReader<DiegeticAction>`).
#[derive(Message, Clone, Debug, PartialEq)]
pub struct DiegeticAction {
    /// The entity holding the [`DiegeticPanel`].
    pub entity: Entity,
    /// The widget that emitted it.
    pub widget: WidgetId,
    /// What it did.
    pub action: Action,
}

/// The surface of a panel made from a bare [`Ui`] before the plugin
/// attaches the mesh's: hits nothing.
struct NoSurface;

impl SurfaceRaycaster for NoSurface {
    fn cast(&self, _: &diegetic::Ray) -> Option<SurfaceHit> {
        None
    }
}

/// A [`BevyMeshSurface`] shared between the panel (which owns its surface
/// as a box) and the plugin (which builds hits from Bevy's triangles).
struct Shared(Arc<BevyMeshSurface>);

impl SurfaceRaycaster for Shared {
    fn cast(&self, ray: &diegetic::Ray) -> Option<SurfaceHit> {
        self.0.cast(ray)
    }
    fn locate(&self, uv: diegetic::glam::Vec2) -> Option<SurfacePoint> {
        self.0.locate(uv)
    }
}

/// An uninitialised sRGB RGBA8 texture of `size` texels (at least 1 × 1,
/// wgpu refuses empty textures), with a full mip chain when `mipmaps`: its
/// texels arrive as damage uploads.
fn panel_image((w, h): (u32, u32), mipmaps: bool) -> Image {
    let (w, h) = (w.max(1), h.max(1));
    let mut image = Image::new_uninit(
        Extent3d {
            width: w,
            height: h,
            depth_or_array_layers: 1,
        },
        TextureDimension::D2,
        TextureFormat::Rgba8UnormSrgb,
        RenderAssetUsages::default(),
    );
    if mipmaps {
        image.texture_descriptor.mip_level_count = mip_level_count(w, h);
        // Trilinear and anisotropic, as the windowed host samples its mips.
        image.sampler = ImageSampler::Descriptor(ImageSamplerDescriptor {
            anisotropy_clamp: 16,
            ..ImageSamplerDescriptor::linear()
        });
    }
    image
}

/// Builds the surface of a [`PanelSurface::FromMesh`] panel from `mesh`.
fn mesh_surface(entity: Entity, mesh: &Mesh) -> Option<Arc<BevyMeshSurface>> {
    match BevyMeshSurface::from_mesh(mesh) {
        Ok(s) => Some(Arc::new(s)),
        Err(e) => {
            // Attaching retries every frame: say it once, not 60 times a second.
            warn_once!("diegetic: the mesh of {entity} cannot carry a panel: {e}");
            None
        }
    }
}

fn attach_panels(
    mut commands: Commands,
    mut panels: Query<(Entity, &mut DiegeticPanel, Option<&Mesh3d>, Option<&Aabb>)>,
    meshes: Res<Assets<Mesh>>,
    mut mesh_events: MessageReader<AssetEvent<Mesh>>,
    mut images: ResMut<Assets<Image>>,
    mut standard: Option<ResMut<Assets<StandardMaterial>>>,
    mut crt: Option<ResMut<Assets<CrtMaterial>>>,
) {
    let modified: Vec<AssetId<Mesh>> = mesh_events
        .read()
        .filter_map(|e| match e {
            AssetEvent::Modified { id } => Some(*id),
            _ => None,
        })
        .collect();
    for (entity, mut dp, mesh3d, aabb) in &mut panels {
        let dp = &mut *dp;
        let mesh = mesh3d.and_then(|m| meshes.get(&m.0));
        if let Some(attached) = &mut dp.attached {
            // A new mesh (handle or asset contents) for a FromMesh panel:
            // rebuild its surface.
            if dp.surface == PanelSurface::FromMesh
                && let (Some(m3), Some(mesh)) = (mesh3d, mesh)
                && (attached.mesh != Some(m3.id()) || modified.contains(&m3.id()))
                && let Some(s) = mesh_surface(entity, mesh)
            {
                attached.mesh = Some(m3.id());
                attached.picked = Some(s.clone());
                dp.panel_mut().set_surface(Box::new(Shared(s)));
            }
            continue;
        }
        let (picked, mesh_id) = match dp.surface {
            PanelSurface::FromMesh => {
                // Wait for the mesh asset (it may still be loading).
                let (Some(m3), Some(mesh)) = (mesh3d, mesh) else {
                    continue;
                };
                let Some(s) = mesh_surface(entity, mesh) else {
                    continue;
                };
                dp.panel_mut().set_surface(Box::new(Shared(s.clone())));
                (Some(s), Some(m3.id()))
            }
            PanelSurface::Own => (None, None),
        };
        // Bevy's ray cast skips entities without an Aabb; computed here, the
        // panel takes pointers from its first frame, whatever the order of
        // Bevy's own bounds system.
        if aabb.is_none()
            && let Some(b) = mesh.and_then(bevy::camera::primitives::MeshAabb::compute_aabb)
        {
            commands.entity(entity).try_insert(b);
        }
        let size = dp.panel_mut().texture_size();
        let image = images.add(panel_image(size, dp.mipmaps));
        match dp.look {
            PanelLook::Unlit => {
                if let Some(materials) = standard.as_deref_mut() {
                    let m = materials.add(StandardMaterial {
                        base_color_texture: Some(image.clone()),
                        unlit: true,
                        alpha_mode: AlphaMode::Premultiplied,
                        ..default()
                    });
                    commands.entity(entity).try_insert(MeshMaterial3d(m));
                }
            }
            PanelLook::Crt => {
                if let Some(materials) = crt.as_deref_mut() {
                    let m = materials.add(CrtMaterial::new(image.clone(), dp.panel_mut()));
                    commands.entity(entity).try_insert(MeshMaterial3d(m));
                }
            }
            PanelLook::Custom => {}
        }
        dp.attached = Some(Attached {
            image,
            size,
            mesh: mesh_id,
            picked,
            full_upload: true,
            mips: None,
        });
    }
}

fn sync_panels(time: Res<Time>, mut panels: Query<(Entity, &mut DiegeticPanel, &GlobalTransform)>) {
    for (entity, mut dp, transform) in &mut panels {
        if !dp.is_attached() {
            continue;
        }
        let model = surface::model_of(transform);
        let panel = dp.panel_mut();
        // One comparison; set_transform costs a matrix inverse.
        if panel.transform() != model
            && let Err(e) = panel.set_transform(model)
        {
            warn_once!("diegetic: the transform of {entity} is not invertible: {e}");
        }
        if panel.effect().is_some() {
            panel.set_effect_time(time.elapsed_secs());
        }
    }
}

#[expect(
    clippy::too_many_arguments,
    reason = "a Bevy system: each parameter is one resource it touches"
)]
fn step_panels(
    time: Res<Time>,
    mut panels: Query<(
        Entity,
        &mut DiegeticPanel,
        Option<&MeshMaterial3d<CrtMaterial>>,
    )>,
    mut actions: MessageWriter<DiegeticAction>,
    mut images: ResMut<Assets<Image>>,
    mut pending: Option<ResMut<upload::PendingUploads>>,
    mut stats: ResMut<DiegeticUploadStats>,
    mut crt: Option<ResMut<Assets<CrtMaterial>>>,
    mut scratch: Local<Vec<u8>>,
) {
    let dt = time.delta_secs();
    let mut frame = upload::FrameCount::default();
    for (entity, mut dp, crt_material) in &mut panels {
        let dp = &mut *dp;
        let Some(attached) = dp.attached.as_mut() else {
            continue;
        };
        let panel = dp.panel.get_mut().unwrap_or_else(PoisonError::into_inner);
        // Animation, and the dwell timers and thumbstick scrolling of the
        // pointers (their clicks reach the Ui, and come out as actions).
        panel.advance(dt);
        panel.update();
        let size = panel.texture_size();
        if size != attached.size {
            // The canvas was resized: a new texture under the same handle
            // (materials keep pointing at it), filled by a full upload.
            if images
                .insert(&attached.image, panel_image(size, dp.mipmaps))
                .is_err()
            {
                warn!("diegetic: could not replace the texture of {entity}");
            }
            attached.size = size;
            attached.full_upload = true;
        }
        let full = std::mem::take(&mut attached.full_upload);
        let damage = panel.render();
        let whole = [PixelRect::new(0, 0, size.0, size.1)];
        let rects: &[PixelRect] = if full { &whole } else { damage.rects() };
        for &rect in rects {
            let rect = diegetic::render::upload::pack_rect(damage.canvas(), rect, &mut scratch);
            if rect.is_empty() {
                continue;
            }
            frame.add(scratch.len());
            if let Some(p) = pending.as_deref_mut() {
                p.push(upload::Upload {
                    image: attached.image.id(),
                    size,
                    mip_level: 0,
                    rect,
                    bytes: scratch.clone(),
                    frames_waiting: 0,
                });
            }
        }
        if dp.mipmaps && !rects.is_empty() {
            let canvas = damage.canvas();
            let chain = match attached.mips.as_mut() {
                Some(chain) if !full && chain.size() == size => {
                    chain.update(canvas, rects);
                    chain
                }
                _ => attached.mips.insert(MipChain::new(canvas)),
            };
            for level in 1..chain.level_count() {
                let Some(bytes) = chain.level(level) else {
                    continue;
                };
                let stride = mip_size(size.0, size.1, level).0 as usize * 4;
                for &r in rects {
                    let r = mip_rect(r, level, size.0, size.1);
                    if r.is_empty() {
                        continue;
                    }
                    let row = r.width as usize * 4;
                    scratch.clear();
                    for y in r.y..r.bottom() {
                        let at = y as usize * stride + r.x as usize * 4;
                        if let Some(src) = bytes.get(at..at + row) {
                            scratch.extend_from_slice(src);
                        }
                    }
                    frame.add(scratch.len());
                    if let Some(p) = pending.as_deref_mut() {
                        p.push(upload::Upload {
                            image: attached.image.id(),
                            size,
                            mip_level: level,
                            rect: r,
                            bytes: scratch.clone(),
                            frames_waiting: 0,
                        });
                    }
                }
            }
        }
        for e in panel.ui_mut().drain_actions() {
            actions.write(DiegeticAction {
                entity,
                widget: e.widget,
                action: e.action,
            });
        }
        if let (Some(m), Some(materials)) = (crt_material, crt.as_deref_mut()) {
            crt::refresh(materials, &m.0, panel);
        }
    }
    stats.end_frame(frame);
}
