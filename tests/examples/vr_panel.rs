//! Runs the `vr_panel` example's scripted session (without writing images)
//! and checks what a VR user would notice: each hand drags its own slider at
//! the same time (one past the panel's edge), and the gaze's dwell clicks its
//! button exactly once while it keeps resting there, and a hand ray at a
//! glyph of the caption curving over the dial clicks that caption.

#[path = "../../examples/vr_panel/gauge.rs"]
mod gauge;
#[path = "../../examples/vr_panel/keyboard.rs"]
mod keyboard;
#[path = "../../examples/vr_panel/scene.rs"]
mod scene;
#[path = "../../examples/vr_panel/script.rs"]
mod script;
// The scripts name it as `super::view`.
use crate::view;

use diegetic::{Action, Contact, PointerId};

fn report() -> script::Report {
    match script::run(None) {
        Ok(r) => r,
        Err(e) => panic!("script failed: {e}"),
    }
}

/// The `ValueChanged` values `widget` emitted, with the pointer of the step.
fn values(report: &script::Report, widget: diegetic::WidgetId) -> Vec<(PointerId, f32)> {
    report
        .steps
        .iter()
        .flat_map(|s| s.actions.iter().map(move |a| (s.pointer, a)))
        .filter(|(_, a)| a.widget == widget)
        .filter_map(|(p, a)| match a.action {
            Action::ValueChanged(v) => Some((p.unwrap_or(PointerId::MOUSE), v)),
            _ => None,
        })
        .collect()
}

#[test]
fn each_hand_drags_its_own_slider_at_the_same_time() {
    let r = report();
    let (music, effects) = (r.vr.music, r.vr.effects);
    let m = r.slider_value(music).unwrap_or(f32::NAN);
    let e = r.slider_value(effects).unwrap_or(f32::NAN);
    assert!(
        (m - script::MUSIC_TARGET).abs() < 1e-4,
        "music ended at {m}"
    );
    assert_eq!(
        e, 1.0,
        "effects ends at its maximum after leaving the panel"
    );

    // Two independent streams: every Music change came from a left-hand
    // sample, every Effects change from a right-hand one, each moving one
    // way only towards its own hand's target.
    let mv = values(&r, music);
    let ev = values(&r, effects);
    assert!(mv.len() >= 5 && ev.len() >= 5, "{mv:?} / {ev:?}");
    assert!(mv.iter().all(|(p, _)| *p == PointerId::LEFT_HAND), "{mv:?}");
    assert!(
        ev.iter().all(|(p, _)| *p == PointerId::RIGHT_HAND),
        "{ev:?}"
    );
    assert!(
        mv.windows(2).all(|w| w[1].1 < w[0].1),
        "music falls: {mv:?}"
    );
    assert!(
        ev.windows(2).all(|w| w[1].1 > w[0].1),
        "effects rises: {ev:?}"
    );
    assert_eq!(mv.last().map(|v| v.1), Some(m));
    assert_eq!(ev.last().map(|v| v.1), Some(1.0));

    // The drags overlap in time: while each hand moves, the other hand's
    // capture holds.
    let drags: Vec<_> = r
        .steps
        .iter()
        .filter(|s| s.name.starts_with("drag"))
        .collect();
    assert_eq!(drags.len(), 2 * script::DRAG_STEPS);
    let held = |p: PointerId, w| r.panel.ui().captured(p) == Some(w);
    for s in &drags {
        match s.pointer {
            Some(PointerId::LEFT_HAND) => assert_eq!(s.captured, Some(music), "{}", s.name),
            Some(PointerId::RIGHT_HAND) => assert_eq!(s.captured, Some(effects), "{}", s.name),
            other => panic!("unexpected pointer {other:?}"),
        }
        // A drag frame repaints the thumb's slider, the master-level dial
        // (their damage rects may merge) and the status line only.
        assert!(
            s.damage_fraction() < 0.2,
            "{} by the {}: {:.1} %",
            s.name,
            s.pointer.map_or("-", script::pointer_name),
            s.damage_fraction() * 100.0
        );
    }
    assert!(
        (r.steps[0].damage_fraction() - 1.0).abs() < 1e-6,
        "first frame is full"
    );
    assert!(r.images.is_empty(), "no output folder, no images");
    // Released at the end, by both hands.
    assert!(!held(PointerId::LEFT_HAND, music) && !held(PointerId::RIGHT_HAND, effects));

    // The right hand's ray left the panel while it held the slider: the
    // drag went on past the edge, at texels beyond the canvas.
    let (w, _) = scene::canvas_size();
    let past: Vec<_> = drags
        .iter()
        .filter(|s| s.contact == Some(Contact::PastEdge))
        .collect();
    assert!(!past.is_empty(), "no sample went past the edge");
    assert!(
        past.iter()
            .all(|s| s.pointer == Some(PointerId::RIGHT_HAND))
    );
    assert!(past.iter().all(|s| s.texel.is_some_and(|t| t.x > w as f32)));

    // On the panel, every ray landed on the texel it was aimed at.
    for s in r
        .steps
        .iter()
        .filter(|s| s.contact == Some(Contact::Canvas))
    {
        let (Some(t), Some(a)) = (s.texel, s.aimed) else {
            panic!("{}: no texel", s.name);
        };
        assert!(
            t.distance(a) < 1.0,
            "{}: landed at {t}, aimed at {a}",
            s.name
        );
    }
}

#[test]
fn the_gaze_dwell_clicks_its_button_once_while_it_keeps_resting() {
    let r = report();
    let clicks: Vec<(usize, PointerId)> = r
        .steps
        .iter()
        .enumerate()
        .flat_map(|(i, s)| s.actions.iter().map(move |a| (i, s, a)))
        .filter(|(_, _, a)| a.action == Action::Clicked && a.widget != r.vr.caption)
        .map(|(i, s, a)| {
            assert_eq!(a.widget, r.vr.resume, "the gazed button is clicked");
            (i, s.pointer.unwrap_or(PointerId::MOUSE))
        })
        .collect();
    assert_eq!(clicks.len(), 1, "exactly one click: {clicks:?}");
    let (at, pointer) = clicks[0];
    assert_eq!(pointer, PointerId::GAZE);

    let gaze: Vec<_> = r
        .steps
        .iter()
        .enumerate()
        .filter(|(_, s)| s.pointer == Some(PointerId::GAZE))
        .collect();
    assert_eq!(gaze.len(), script::GAZE_STEPS);
    // The click fires once the dwell time has passed, not before.
    let first = gaze[0].0;
    let elapsed = (at - first + 1) as f32 * script::GAZE_DT;
    assert!(
        (elapsed - script::DWELL_SECONDS).abs() < script::GAZE_DT / 2.0,
        "fired after {elapsed} s"
    );
    // The gaze rests on the button all along; after the click the dwell
    // stays fired (no repeat) for several more frames.
    for (i, s) in &gaze {
        assert_eq!(
            s.hovered,
            Some(r.vr.resume),
            "step {i}: the gaze is on {:?}",
            s.hovered.and_then(|h| r.vr.name_of(h))
        );
        let d = s
            .dwell
            .unwrap_or_else(|| panic!("step {i}: no dwell status"));
        assert_eq!(d.target, r.vr.resume);
        assert_eq!(d.fired, *i >= at, "step {i}");
    }
    let after: Vec<_> = gaze.iter().filter(|(i, _)| *i > at).collect();
    assert!(after.len() >= 3);
    // Resting after the click changes nothing, so nothing is repainted.
    assert!(after.iter().all(|(_, s)| s.damage.is_empty()));
    // Neither the hands nor the gaze pressed the other buttons.
    for b in [r.vr.recenter, r.vr.quit] {
        assert!(
            r.steps
                .iter()
                .all(|s| s.actions.iter().all(|a| a.widget != b))
        );
    }
    // Hands never clicked anything.
    assert!(
        r.steps[..first]
            .iter()
            .all(|s| s.actions.iter().all(|a| a.action != Action::Clicked))
    );
}

#[test]
fn a_ray_at_a_glyph_of_the_curved_caption_clicks_it() {
    let r = report();
    let step = |name: &str| {
        r.steps
            .iter()
            .find(|s| s.name == name)
            .unwrap_or_else(|| panic!("no step {name:?}"))
    };
    // Aimed inside the arc, at the dial: the caption's rect covers it, but
    // its hit shape is the text band, so the ray does not hit the caption.
    let centre = step("point at the dial's centre");
    assert_eq!(centre.contact, Some(Contact::Canvas));
    assert_ne!(centre.hovered, Some(r.vr.caption));
    // Aimed at a glyph: the ray hits the curved panel where the glyph is
    // drawn, and the caption is hovered, pressed and clicked.
    let on = step("point at the curved caption");
    assert_eq!(on.contact, Some(Contact::Canvas));
    assert_eq!(on.hovered, Some(r.vr.caption));
    let ui = r.panel.ui();
    let rect = ui.rect(r.vr.caption).expect("caption rect");
    let layout = ui
        .widget::<diegetic_widgets::CurvedLabel>(r.vr.caption)
        .and_then(|c| c.path_layout())
        .expect("laid out");
    let texel = on.texel.expect("texel");
    let near = layout
        .glyphs()
        .iter()
        .map(|g| (rect.min + g.position).distance(texel))
        .fold(f32::INFINITY, f32::min);
    assert!(
        near < 8.0,
        "the ray landed {near} texels from the nearest glyph"
    );
    let release = step("release on the caption");
    assert!(
        release
            .actions
            .iter()
            .any(|a| a.widget == r.vr.caption && a.action == Action::Clicked),
        "{:?}",
        release.actions
    );
    // The app wrote the click into the status line.
    let status = ui
        .widget::<diegetic_widgets::Label>(r.vr.status)
        .expect("status label");
    assert_eq!(status.text(), "\"MASTER\" pressed");
}

/// The fingertip types "Ava" on the keyboard tray by poking keys (Shift
/// makes the first letter upper case), focus stays on the name field, and
/// the poke on "Done" clicks it once.
#[test]
fn a_fingertip_types_a_name_on_the_keyboard_and_pokes_done() {
    let report = report();
    let t = &report.typing;
    assert_eq!(t.name, "Ava");
    assert!(
        t.focus_kept,
        "typing on the keyboard kept focus on the name field"
    );
    assert_eq!(
        t.presses, 6,
        "one press per poke: field, Shift, a, v, a, Done"
    );
    let done = report.tray.done;
    assert_eq!(
        t.clicked.iter().filter(|&&w| w == done).count(),
        1,
        "{:?}",
        t.clicked
    );
}
