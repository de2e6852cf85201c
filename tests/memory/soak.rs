//! Soak: the `tv_menu` and `vr_panel` UIs (built as the examples build them)
//! driven by long runs of random but valid events — pointer rays (moves,
//! presses, releases, scrolls) from the camera or the hands, keys, typed
//! text, widgets inserted and removed, a "chat" label whose text changes to
//! random scripts and whose size changes to random sizes, panel moves, and
//! animation frames — with a frame rendered and an accessibility update sent
//! as a host would.
//!
//! Every checkpoint: the incrementally repainted canvas equals a full
//! repaint, and the accessibility tree built from the incremental updates
//! equals a fresh snapshot. The heap (a byte-counting global allocator) is
//! sampled at a fixed event interval and must plateau: the second half of
//! the run grows by less than 1 % of the peak.
//!
//! `cargo test --test memory soak` runs a short version with small cache limits
//! (so the caches fill and evict within it). The long version,
//! `cargo test --release --test memory soak -- --ignored --nocapture`, runs
//! `DIEGETIC_SOAK_EVENTS` (default 1,000,000) events per UI with the default
//! limits and prints the heap samples and the per-event time of the first
//! and last 10 % (reported, not asserted: timing is never asserted in tests).

#[allow(dead_code, reason = "shared with the examples; the soak uses a subset")]
#[path = "../../examples/vr_panel/gauge.rs"]
mod gauge;
#[allow(dead_code, reason = "shared with the examples; the soak uses a subset")]
#[path = "../../examples/vr_panel/keyboard.rs"]
mod keyboard;
#[allow(dead_code, reason = "shared with the examples; the soak uses a subset")]
#[path = "../../examples/common/menu.rs"]
mod menu;
#[allow(dead_code, reason = "shared with the examples; the soak uses a subset")]
#[path = "../../examples/vr_panel/scene.rs"]
mod scene;
#[allow(dead_code, reason = "shared with the examples; the soak uses a subset")]
#[path = "../../examples/vr_panel/script.rs"]
mod script;
#[allow(dead_code, reason = "shared with the examples; the soak uses a subset")]
#[path = "../../examples/tv_menu/scene.rs"]
mod tv_scene;
#[allow(dead_code, reason = "shared with the examples; the soak uses a subset")]
#[path = "../../examples/common/view.rs"]
mod view;

use std::time::{Duration, Instant};

use crate::a11y_support::Screen;
use crate::heap_counter;
use diegetic::glam::{Mat4, Vec2, Vec3};
use diegetic::render::CacheLimits;
use diegetic::{
    Canvas, Crt, Key, KeyEvent, Modifiers, Panel, PointerButton, PointerId, PointerInput, Ray, Ui,
    WidgetId,
};
use diegetic_widgets::{Button, Label};

/// xorshift64*: deterministic, so a failing run replays exactly.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n.max(1)
    }
    fn unit(&mut self) -> f32 {
        (self.next() >> 40) as f32 / (1u64 << 24) as f32
    }
    fn range(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * self.unit()
    }
    fn chance(&mut self, p: f32) -> bool {
        self.unit() < p
    }
}

/// Code point ranges of the scripts chat text is drawn from (some are not
/// in the default font and draw its missing-glyph box).
const SCRIPTS: [(u32, u32); 13] = [
    (0x20, 0x7e),       // ASCII
    (0xa0, 0xff),       // Latin-1
    (0x100, 0x17f),     // Latin Extended-A
    (0x391, 0x3c9),     // Greek
    (0x410, 0x44f),     // Cyrillic
    (0x5d0, 0x5ea),     // Hebrew
    (0x621, 0x64a),     // Arabic
    (0x905, 0x939),     // Devanagari
    (0xe01, 0xe2e),     // Thai
    (0x300, 0x36f),     // combining marks
    (0x4e00, 0x9fff),   // CJK
    (0xac00, 0xd7a3),   // Hangul
    (0x1f600, 0x1f64f), // emoji
];

fn random_text(rng: &mut Rng, max_len: u64) -> String {
    let (lo, hi) = SCRIPTS[rng.below(SCRIPTS.len() as u64) as usize];
    let len = rng.below(max_len + 1);
    (0..len)
        .map(|_| {
            if rng.chance(0.15) {
                ' '
            } else {
                char::from_u32(lo + rng.below(u64::from(hi - lo + 1)) as u32).unwrap_or('?')
            }
        })
        .collect()
}

const KEYS: [Key; 14] = [
    Key::Enter,
    Key::Space,
    Key::Escape,
    Key::Tab,
    Key::ArrowUp,
    Key::ArrowDown,
    Key::ArrowLeft,
    Key::ArrowRight,
    Key::Home,
    Key::End,
    Key::Backspace,
    Key::Delete,
    Key::PageUp,
    Key::PageDown,
];

/// One UI under test: the panel, where rays start, what may be changed.
struct Rig {
    name: &'static str,
    panel: Panel,
    pointers: Vec<(PointerId, Vec3)>,
    /// The container widgets are inserted into and removed from.
    container: WidgetId,
    /// The label whose text and size change.
    chat: WidgetId,
    extras: Vec<WidgetId>,
    base_transform: Mat4,
}

fn tv_rig() -> Rig {
    let (mut ui, _menu) = menu::build_menu().expect("menu");
    let root = ui.root().expect("root");
    let chat = ui.add_child(root, Label::new("chat")).expect("chat label");
    let screen = tv_scene::screen().expect("screen");
    // The tv_menu example's effect.
    let effect = Crt {
        curvature: 0.12,
        ..Crt::subtle()
    };
    Rig {
        name: "tv_menu",
        panel: Panel::new(ui, screen).with_effect(effect),
        pointers: vec![(PointerId::MOUSE, Vec3::new(0.42, 0.2, 1.25))],
        container: root,
        chat,
        extras: Vec::new(),
        base_transform: Mat4::IDENTITY,
    }
}

fn vr_rig() -> Rig {
    let (ui, vr) = script::build_ui().expect("vr ui");
    let root = ui.root().expect("root");
    let chat = vr.status;
    let panel = Panel::new(ui, scene::panel_surface().expect("panel surface"));
    Rig {
        name: "vr_panel",
        panel,
        pointers: [PointerId::LEFT_HAND, PointerId::RIGHT_HAND, PointerId::GAZE]
            .into_iter()
            .map(|p| (p, script::origin_of(p)))
            .collect(),
        container: root,
        chat,
        extras: Vec::new(),
        base_transform: Mat4::IDENTITY,
    }
}

/// Most widgets the soak inserts at a time.
const MAX_EXTRAS: usize = 12;

impl Rig {
    fn ui(&mut self) -> &mut Ui {
        self.panel.ui_mut()
    }

    /// A ray from pointer `p`'s origin to where canvas texel `texel` is
    /// shown (or, for a texel off the canvas, past the panel's edge).
    fn ray(&self, origin: Vec3, texel: Vec2) -> Option<Ray> {
        let target = self.panel.texel_to_world(texel)?;
        Some(Ray::new(origin, target.position - origin))
    }

    /// One random event.
    fn step(&mut self, rng: &mut Rng) {
        let size = self.panel.ui().canvas_size();
        let (pointer, origin) = self.pointers[rng.below(self.pointers.len() as u64) as usize];
        let texel = Vec2::new(
            rng.range(-0.05, 1.05) * size.width,
            rng.range(-0.05, 1.05) * size.height,
        );
        match rng.below(100) {
            0..=39 => self.pointer(pointer, origin, texel, PointerInput::Move),
            40..=47 => self.pointer(
                pointer,
                origin,
                texel,
                PointerInput::Down(PointerButton::Primary),
            ),
            48..=57 => self.pointer(
                pointer,
                origin,
                texel,
                PointerInput::Up(PointerButton::Primary),
            ),
            58..=61 => {
                let d = Vec2::new(rng.range(-40.0, 40.0), rng.range(-40.0, 40.0));
                self.pointer(pointer, origin, texel, PointerInput::Scroll(d));
            }
            62 => {
                self.panel.pointer_leave(pointer);
            }
            63 => {
                self.panel.pointer_cancel(pointer);
            }
            64..=71 => {
                let key = KEYS[rng.below(KEYS.len() as u64) as usize];
                let mods = if rng.chance(0.2) {
                    Modifiers::SHIFT
                } else {
                    Modifiers::NONE
                };
                self.ui()
                    .key_event(KeyEvent::press(key).with_modifiers(mods));
                self.ui().key_event(KeyEvent::release(key));
            }
            72..=76 => {
                let t = random_text(rng, 4);
                self.ui().text_event(&t);
            }
            77..=83 => {
                let t = random_text(rng, 40);
                let chat = self.chat;
                if let Ok(mut w) = self.ui().widget_mut(chat)
                    && let Some(l) = w.downcast_mut::<Label>()
                {
                    l.set_text(&t);
                }
            }
            84..=86 => {
                let px = rng.range(6.0, 96.0);
                let chat = self.chat;
                if let Ok(mut w) = self.ui().widget_mut(chat)
                    && let Some(l) = w.downcast_mut::<Label>()
                {
                    l.set_size(px);
                }
            }
            87..=89 => {
                if self.extras.len() < MAX_EXTRAS {
                    let text = random_text(rng, 12);
                    let container = self.container;
                    let at = rng.below(self.panel.ui().children(container).len() as u64 + 1);
                    let id = if rng.chance(0.5) {
                        let px = rng.range(8.0, 40.0);
                        self.ui().insert_child(
                            container,
                            at as usize,
                            Label::new(text).with_size(px),
                        )
                    } else {
                        self.ui()
                            .insert_child(container, at as usize, Button::new(text))
                    };
                    self.extras.push(id.expect("insert into a live container"));
                }
            }
            90..=92 => {
                if !self.extras.is_empty() {
                    let i = rng.below(self.extras.len() as u64) as usize;
                    let id = self.extras.swap_remove(i);
                    self.ui().remove(id).expect("remove a live extra");
                }
            }
            93..=94 => {
                let t = Mat4::from_translation(Vec3::new(
                    rng.range(-0.03, 0.03),
                    rng.range(-0.03, 0.03),
                    rng.range(-0.03, 0.03),
                )) * Mat4::from_rotation_y(rng.range(-0.05, 0.05));
                self.panel
                    .set_transform(t * self.base_transform)
                    .expect("a rigid transform");
            }
            _ => {
                let dt = rng.range(0.0, 0.1);
                self.panel.set_effect_time(self.panel.effect_time() + dt);
                self.ui().advance(dt);
            }
        }
    }

    fn pointer(&mut self, pointer: PointerId, origin: Vec3, texel: Vec2, input: PointerInput) {
        match self.ray(origin, texel) {
            Some(ray) => {
                self.panel.pointer_ray(pointer, &ray, input);
            }
            None => {
                self.panel.pointer_leave(pointer);
            }
        }
    }
}

struct Config {
    events: usize,
    /// Heap sample interval, events.
    sample_every: usize,
    /// Canvas and accessibility check interval, events.
    check_every: usize,
    limits: CacheLimits,
}

struct Outcome {
    samples: Vec<i64>,
    first_tenth: Duration,
    last_tenth: Duration,
    checks: usize,
}

/// Drives `rig` for `cfg.events` events from `seed`; asserts the canvas and
/// accessibility invariants at every checkpoint and the cache limits at
/// every sample.
fn soak(mut rig: Rig, seed: u64, cfg: &Config) -> Outcome {
    rig.ui().set_cache_limits(cfg.limits);
    rig.panel.render();
    let mut screen = Screen::new(rig.ui());
    let mut full = Canvas::default();
    let mut rng = Rng(seed | 1);
    let mut samples = Vec::new();
    let tenth = (cfg.events / 10).max(1);
    let (mut first_tenth, mut last_tenth) = (Duration::ZERO, Duration::ZERO);
    let mut checks = 0;
    let mut clock = Instant::now();
    for n in 1..=cfg.events {
        rig.step(&mut rng);
        // A frame: render the damage, send the accessibility changes, take
        // the app's actions.
        rig.panel.render();
        screen.apply(rig.ui().accessibility_update());
        let _ = rig.ui().drain_actions().count();
        if n == tenth {
            first_tenth = clock.elapsed();
        }
        if n == cfg.events - tenth {
            clock = Instant::now();
        }
        if n == cfg.events {
            last_tenth = clock.elapsed();
        }
        if n % cfg.check_every == 0 {
            let ui = rig.ui();
            ui.render_full_into(&mut full);
            assert!(
                ui.canvas().pixels() == full.pixels(),
                "{}: event {n}: incremental canvas differs from a full repaint",
                rig.name
            );
            screen.check(ui);
            checks += 1;
        }
        if n % cfg.sample_every == 0 {
            let u = rig.ui().cache_usage();
            let l = cfg.limits;
            let glyph_cap = l.glyph_bytes + 512 * 1024;
            assert!(u.glyph_bytes <= glyph_cap, "{}: glyphs {u:?}", rig.name);
            assert!(u.outline_bytes <= l.outline_bytes + 64 * 1024, "{u:?}");
            assert!(u.paint_scratch_bytes <= l.paint_scratch_bytes.max(16384 * 4));
            assert!(u.damage_rects <= l.damage_rects && u.paint_parts <= l.paint_parts);
            samples.push(heap_counter::live_bytes());
            if std::env::var_os("DIEGETIC_SOAK_DEBUG").is_some() {
                eprintln!(
                    "{} {n}: heap {} glyphs {} {} B outlines {} {} B scratch {} extras {} len {}",
                    rig.name,
                    heap_counter::live_bytes(),
                    u.glyphs,
                    u.glyph_bytes,
                    u.outlines,
                    u.outline_bytes,
                    u.paint_scratch_bytes,
                    rig.extras.len(),
                    rig.panel.ui().len()
                );
            }
        }
    }
    Outcome {
        samples,
        first_tenth,
        last_tenth,
        checks,
    }
}

/// Growth over the second half of the samples (last − middle) and the peak.
fn plateau(samples: &[i64]) -> (i64, i64) {
    let peak = samples.iter().copied().max().unwrap_or(0);
    let mid = samples.get(samples.len() / 2).copied().unwrap_or(0);
    let last = samples.last().copied().unwrap_or(0);
    (last - mid, peak)
}

fn short_limits() -> CacheLimits {
    CacheLimits {
        glyph_bytes: 48 * 1024,
        outline_bytes: 32 * 1024,
        paint_scratch_bytes: 128 * 1024,
        damage_rects: 16,
        paint_parts: 4,
    }
}

fn short_run(rig: Rig, seed: u64) {
    let name = rig.name;
    let cfg = Config {
        events: 4000,
        sample_every: 100,
        check_every: 250,
        limits: short_limits(),
    };
    let base = heap_counter::live_bytes();
    let out = soak(rig, seed, &cfg);
    assert_eq!(out.checks, 16);
    let rel: Vec<i64> = out.samples.iter().map(|s| s - base).collect();
    let (growth, peak) = plateau(&rel);
    assert!(
        growth * 100 < peak,
        "{name}: heap grew {growth} B over the second half (peak {peak} B): {rel:?}"
    );
}

#[test]
fn tv_menu_short_soak() {
    short_run(tv_rig(), 0x50a4_0001);
}

#[test]
fn vr_panel_short_soak() {
    short_run(vr_rig(), 0x50a4_0002);
}

fn long_run(rig: Rig, seed: u64) {
    let name = rig.name;
    let events = std::env::var("DIEGETIC_SOAK_EVENTS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1_000_000);
    let cfg = Config {
        events,
        sample_every: 10_000.min(events / 10).max(1),
        check_every: 10_000.min(events / 10).max(1),
        limits: CacheLimits::default(),
    };
    let base = heap_counter::live_bytes();
    let started = Instant::now();
    let out = soak(rig, seed, &cfg);
    let rel: Vec<i64> = out.samples.iter().map(|s| s - base).collect();
    let (growth, peak) = plateau(&rel);
    let tenth = (events / 10).max(1) as f64;
    let first = out.first_tenth.as_secs_f64() / tenth * 1e6;
    let last = out.last_tenth.as_secs_f64() / tenth * 1e6;
    println!("soak {name}: events: {events}");
    println!(
        "soak {name}: seconds: {:.1}",
        started.elapsed().as_secs_f64()
    );
    println!(
        "soak {name}: checks (canvas == full, a11y == snapshot): {}",
        out.checks
    );
    println!("soak {name}: heap peak bytes: {peak}");
    println!(
        "soak {name}: heap growth over the second half bytes: {growth} ({:.3} % of peak)",
        growth as f64 * 100.0 / peak.max(1) as f64
    );
    println!("soak {name}: per-event us first 10 %: {first:.2}");
    println!("soak {name}: per-event us last 10 %: {last:.2}");
    println!("soak {name}: last / first: {:.3}", last / first.max(1e-9));
    let kib: Vec<i64> = rel.iter().map(|b| b / 1024).collect();
    println!(
        "soak {name}: heap KiB every {} events: {kib:?}",
        cfg.sample_every
    );
    assert!(
        growth * 100 < peak,
        "{name}: heap grew {growth} B over the second half (peak {peak} B)"
    );
}

#[test]
#[ignore = "long: run with --release -- --ignored --nocapture"]
fn tv_menu_long_soak() {
    long_run(tv_rig(), 0x50a4_1001);
}

#[test]
#[ignore = "long: run with --release -- --ignored --nocapture"]
fn vr_panel_long_soak() {
    long_run(vr_rig(), 0x50a4_1002);
}
