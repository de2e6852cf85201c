//! `frame` section: one whole VR frame of the library's work — four panels
//! (a quad, an inward cylinder, a sphere cap and a rippled triangle mesh,
//! each showing the examples' game menu on a 512×384 canvas) and three
//! pointers (two hands and a gaze) sweeping across them every frame: ray
//! routing, the animation step, the render, packing the damaged rows for
//! upload, and the accessibility update.
//!
//! The pointers only move (hover changes, button fades); clicks open popups
//! and change the scene, which would make rounds measure different work.
//! `vr_frame_budget_fraction` is the frame's share of 8.33 ms (120 Hz).

use std::cell::RefCell;
use std::f32::consts::TAU;
use std::hint::black_box;

use diegetic::glam::{Mat4, Vec2, Vec3};
use diegetic::{
    CylinderFacing, CylinderSurface, MeshSurface, Panel, PointerId, PointerInput, QuadSurface, Ray,
    Size, SphereCapSurface, SurfaceRaycaster, route_pointer_ray,
};

use crate::alloc_counter::allocations;
use diegetic_benches::{Spread, interleaved, time};

/// Frames a round (their mean is the round's figure).
const FRAMES: usize = 120;
/// Interleaved rounds.
const ROUNDS: usize = 21;
/// The frame time at 120 Hz, seconds.
const BUDGET: f64 = 1.0 / 120.0;
const DT: f32 = 1.0 / 120.0;
const CANVAS: Size = Size::new(512.0, 384.0);
const POINTERS: [PointerId; 3] = [PointerId::LEFT_HAND, PointerId::RIGHT_HAND, PointerId::GAZE];

/// A 1 m × 0.75 m grid centred on `center`, facing +Z, rippled in depth
/// (a mesh no analytic shape describes): u to the right, v down.
fn rippled_mesh(center: Vec3) -> Option<MeshSurface> {
    const NU: u32 = 48;
    const NV: u32 = 36;
    let mut positions = Vec::new();
    let mut uvs = Vec::new();
    for j in 0..=NV {
        for i in 0..=NU {
            let uv = Vec2::new(i as f32 / NU as f32, j as f32 / NV as f32);
            let ripple = 0.03 * (uv.x * TAU * 2.0).sin() * (uv.y * TAU).cos();
            positions.push(center + Vec3::new(uv.x - 0.5, (0.5 - uv.y) * 0.75, ripple));
            uvs.push(uv);
        }
    }
    let mut indices = Vec::new();
    let at = |i: u32, j: u32| j * (NU + 1) + i;
    for j in 0..NV {
        for i in 0..NU {
            let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1));
            // Counter-clockwise seen from +Z (v runs down the screen).
            indices.extend_from_slice(&[a, c, b, b, c, d]);
        }
    }
    MeshSurface::new(&positions, &uvs, &indices).ok()
}

/// The four panels around a viewer at the origin looking down −Z.
fn panels() -> Vec<Panel> {
    let menu = || crate::menu::build_menu_sized(CANVAS).ok().map(|(ui, _)| ui);
    let mut out = Vec::new();
    let surfaces: [Option<Box<dyn SurfaceRaycaster + Send>>; 4] = [
        QuadSurface::from_center(Vec3::new(-1.3, 0.45, -2.0), Vec3::X, Vec3::Y, 1.0, 0.75)
            .ok()
            .map(|s| Box::new(s) as _),
        CylinderSurface::new(2.0, 0.5, 0.75, CylinderFacing::Inward)
            .and_then(|s| s.with_transform(Mat4::from_translation(Vec3::new(0.0, 0.45, 0.0))))
            .ok()
            .map(|s| Box::new(s) as _),
        SphereCapSurface::from_bulge(1.0, 0.75, 0.08)
            .and_then(|s| s.with_transform(Mat4::from_translation(Vec3::new(1.3, 0.45, -2.0))))
            .ok()
            .map(|s| Box::new(s) as _),
        rippled_mesh(Vec3::new(0.0, -0.45, -2.0)).map(|s| Box::new(s) as _),
    ];
    for s in surfaces.into_iter().flatten() {
        if let Some(ui) = menu() {
            out.push(Panel::from_boxed(ui, s));
        }
    }
    out
}

/// The pointers' rays at frame `f`: each sweeps a Lissajous path over the
/// wall of panels (and the gaps between them) at its own pace.
fn rays(f: usize) -> [Ray; 3] {
    let t = f as f32 * DT;
    let origins = [
        Vec3::new(-0.2, -0.3, 0.0),
        Vec3::new(0.2, -0.3, 0.0),
        Vec3::ZERO,
    ];
    let mut out = [Ray::new(Vec3::ZERO, -Vec3::Z); 3];
    for (k, o) in origins.iter().enumerate() {
        let p = k as f32;
        let target = Vec3::new(
            1.6 * (t * (0.7 + 0.2 * p) + p).sin(),
            0.75 * (t * (1.1 + 0.3 * p) + 2.0 * p).sin(),
            -2.0,
        );
        out[k] = Ray::new(*o, target - *o);
    }
    out
}

/// One frame; returns the pointers that hit a panel and the bytes packed
/// for upload.
fn frame(panels: &mut [Panel], f: usize, buf: &mut Vec<u8>) -> (usize, usize) {
    let mut hits = 0;
    for (pointer, ray) in POINTERS.iter().zip(rays(f)) {
        let routed = route_pointer_ray(panels, *pointer, &ray, PointerInput::Move);
        hits += usize::from(routed.panel.is_some());
    }
    let mut bytes = 0;
    for p in panels.iter_mut() {
        p.ui_mut().advance(DT);
        p.render().packed_rects(buf, |_, rows| bytes += rows.len());
        black_box(p.ui_mut().accessibility_update());
    }
    (hits, bytes)
}

pub fn run() {
    let mut panels = panels();
    if panels.len() != 4 {
        println!("vr_frame_error: only {} of 4 panels built", panels.len());
        return;
    }
    let buf = Vec::new();
    for p in &mut panels {
        p.render();
        black_box(p.ui_mut().accessibility_update());
    }
    let state = RefCell::new((panels, buf, 0usize));
    let (mut hits, mut bytes) = (0usize, 0usize);
    let rounds = interleaved(
        ROUNDS,
        &mut [&mut |_| {
            let mut s = state.borrow_mut();
            let (panels, buf, f) = &mut *s;
            let dt = time(|| {
                for _ in 0..FRAMES {
                    let (h, b) = frame(panels, *f, buf);
                    hits += h;
                    bytes += b;
                    *f += 1;
                }
            });
            dt / FRAMES as f64
        }],
    );
    let (mut panels, mut buf, mut f) = state.into_inner();
    let frames_run = f;

    // Steady state: the frames after the timing rounds, every buffer grown.
    let before = allocations();
    const COUNTED: usize = 240;
    for _ in 0..COUNTED {
        black_box(frame(&mut panels, f, &mut buf));
        f += 1;
    }
    let allocs = (allocations() - before) as f64 / COUNTED as f64;

    let us = Spread::of(
        (0..ROUNDS)
            .map(|r| rounds.time(r, 0) * 1e6)
            .collect::<Vec<_>>(),
    );
    us.print("vr_frame_us", 1);
    Spread::of(
        (0..ROUNDS)
            .map(|r| rounds.time(r, 0) / BUDGET)
            .collect::<Vec<_>>(),
    )
    .print("vr_frame_budget_fraction", 6);
    println!("vr_frame_allocs: {allocs:.2}");
    println!(
        "vr_frame_pointer_hits_per_frame: {:.2}",
        hits as f64 / frames_run as f64
    );
    println!(
        "vr_frame_upload_bytes_per_frame: {:.0}",
        bytes as f64 / frames_run as f64
    );
}
