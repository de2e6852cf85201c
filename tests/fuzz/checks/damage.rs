//! Checker `damage` (partial repaint is exact): the `events`
//! checker's random steps (input, handler reactions, tree mutations, canvas
//! resizes) over painting widgets; after every step the incrementally
//! rendered canvas must equal a full repaint byte for byte, and every texel
//! that changed since the previous frame must lie inside the returned damage.
//! Every third step also scrolls the first opaque viewport in paint order by
//! whole texels (a scroll by copy: random input rarely aims the wheel at
//! one). Inputs of odd length run under `ScrollCopy::Host` instead: a host texture
//! that makes each `Damage::moved` itself and copies `Damage::rects` from the
//! canvas must equal a full repaint after every step.

use diegetic::glam::Vec2;
use diegetic::{Canvas, PixelRect, ScrollCopy, Ui};

#[path = "../../support/host_texture.rs"]
mod host_texture;
use host_texture::{HostTexture, Upload};

/// On every third step, scrolls the first viewport in paint order by a
/// whole number of texels that depends on the step, both ways.
fn scroll_a_viewport(ui: &mut Ui, step: usize) {
    if !step.is_multiple_of(3) {
        return;
    }
    let Some(id) = ui.paint_order().iter().map(|item| item.id()).find(|&id| {
        ui.widget::<super::events::Scripted>(id)
            .is_some_and(|w| w.is_viewport())
    }) else {
        return;
    };
    let by = [3.0, -2.0, 7.0, -9.0, 1.0][step / 3 % 5];
    let offset = ui.scroll_offset(id).unwrap_or(Vec2::ZERO) + Vec2::new(0.0, by);
    if let Ok(mut w) = ui.widget_mut(id) {
        w.set_scroll_offset(offset);
    }
}

/// Decodes and runs `data` (see `events::drive`), comparing renders.
pub fn check(data: &[u8]) {
    if !data.len().is_multiple_of(2) {
        check_host_moves(data);
        return;
    }
    let mut full = Canvas::new(1, 1).expect("1x1 canvas");
    let mut prev: Option<(u32, u32, Vec<u8>)> = None;
    let mut step = 0;
    // Two renders per step: fewer steps than `events` keeps inputs fast.
    super::events::drive(data, 48, |ui, _| {
        step += 1;
        scroll_a_viewport(ui, step);
        let damage: Vec<PixelRect> = ui.render().to_vec();
        let (w, h) = (ui.canvas().width(), ui.canvas().height());
        let now = ui.canvas().pixels().to_vec();
        ui.render_full_into(&mut full);
        assert_eq!((full.width(), full.height()), (w, h), "step {step}: size");
        if now != full.pixels() {
            if std::env::var_os("DIEGETIC_FUZZ_DEBUG").is_some() {
                let root = ui.root();
                let hov: Vec<_> = (0..5).map(|p| ui.hovered(diegetic::PointerId(p))).collect();
                let prs: Vec<_> = (0..5).map(|p| ui.pressed(diegetic::PointerId(p))).collect();
                eprintln!(
                    "root {root:?} focus {:?} hovered {hov:?} pressed {prs:?}",
                    ui.focused()
                );
                let pd = prev.as_ref().map(|(_, _, b)| b[..8].to_vec());
                eprintln!(
                    "texel0 now {:?} full {:?} prev {pd:?}",
                    &now[..8],
                    &full.pixels()[..8]
                );
            }
            // Bounding box of the differing texels, for the report.
            let (mut x0, mut y0, mut x1, mut y1) = (u32::MAX, u32::MAX, 0, 0);
            for (i, (a, b)) in now.chunks(4).zip(full.pixels().chunks(4)).enumerate() {
                if a != b {
                    let (x, y) = (i as u32 % w.max(1), i as u32 / w.max(1));
                    (x0, y0, x1, y1) = (x0.min(x), y0.min(y), x1.max(x), y1.max(y));
                }
            }
            panic!(
                "step {step}: incremental != full repaint in texels ({x0}, {y0})..=({x1}, {y1}), \
                 damage {damage:?}, canvas {w}x{h}"
            );
        }
        for r in &damage {
            assert!(
                r.x + r.width <= w && r.y + r.height <= h,
                "step {step}: damage {r:?} outside {w}x{h}"
            );
        }
        if let Some((pw, ph, before)) = &prev
            && (*pw, *ph) == (w, h)
        {
            for (i, (a, b)) in before.chunks(4).zip(now.chunks(4)).enumerate() {
                if a != b {
                    let (x, y) = (i as u32 % w, i as u32 / w);
                    assert!(
                        damage.iter().any(|r| x >= r.x
                            && x < r.x + r.width
                            && y >= r.y
                            && y < r.y + r.height),
                        "step {step}: texel ({x}, {y}) changed outside the damage {damage:?}"
                    );
                }
            }
        }
        prev = Some((w, h, now));
    });
}

/// [`check`] under `ScrollCopy::Host`: the texture a GPU host keeps.
fn check_host_moves(data: &[u8]) {
    let mut full = Canvas::new(1, 1).expect("1x1 canvas");
    let mut texture = HostTexture::default();
    let mut step = 0;
    super::events::drive(data, 48, |ui: &mut Ui, _| {
        step += 1;
        ui.set_scroll_copy(ScrollCopy::Host);
        scroll_a_viewport(ui, step);
        let damage = ui.render_damage();
        texture.apply(&damage, Upload::Rects);
        let rects: Vec<PixelRect> = damage.rects().to_vec();
        let (w, h) = (damage.canvas().width(), damage.canvas().height());
        ui.render_full_into(&mut full);
        assert!(
            texture.pixels == full.pixels(),
            "step {step}: host texture (moves + rects {rects:?}) != full repaint, canvas {w}x{h}"
        );
    });
}
