//! Runs the `tv_menu` example's scripted session (without writing images) and
//! checks that the rays did what the script says: every step landed on the
//! widget it aimed at, through the CRT warp on the bulged screen.

#[path = "../../examples/common/menu.rs"]
mod menu;
#[path = "../../examples/tv_menu/scene.rs"]
mod scene;
#[path = "../../examples/tv_menu/script.rs"]
mod script;
// The scripts name it as `super::view`.
use crate::view;

#[test]
fn the_scripted_tv_session_emits_the_expected_actions() {
    let report = match script::run(None) {
        Ok(r) => r,
        Err(e) => panic!("script failed: {e}"),
    };
    let s = script::summary(&report);
    assert_eq!(s.clicked, vec!["CONTINUE".to_string()]);
    assert_eq!(s.selected, vec![3]);
    assert_eq!(s.resolution.as_deref(), Some(menu::RESOLUTIONS[3]));
    assert_eq!(s.scanlines, Some(false));
    let volume = s.volume.unwrap_or(f32::NAN);
    assert!((volume - 0.8).abs() < 1e-4, "volume {volume}");
    assert_eq!(s.name.as_deref(), Some("ADA"));

    let hits: Vec<Option<&str>> = report
        .steps
        .iter()
        .map(|s| s.hit.map(|t| t.rsplit("::").next().unwrap_or(t)))
        .collect();
    assert_eq!(hits[1], Some("Button"), "hover NEW GAME");
    assert_eq!(hits[3], Some("Dropdown"));
    assert_eq!(
        hits[4],
        Some("DropdownItem"),
        "the open list is on the screen"
    );
    assert_eq!(hits[7], Some("Slider"));
    assert_eq!(hits[9], Some("TextInput"));

    // Every ray landed on the texel it was aimed at, through the bulged
    // glass and the CRT warp (within the effect's texel snapping).
    for step in &report.steps[1..] {
        let t = step
            .texel
            .unwrap_or_else(|| panic!("{}: no texel", step.name));
        let aimed = step
            .aimed
            .unwrap_or_else(|| panic!("{}: not aimed", step.name));
        assert!(
            t.distance(aimed) < 1.0,
            "{}: landed at {t}, aimed at {aimed}",
            step.name
        );
    }
    assert!(report.images.is_empty(), "no output folder, no images");

    // The first frame paints everything; a hover repaints a small part.
    assert!((report.steps[0].damage_fraction() - 1.0).abs() < 1e-6);
    assert!(report.steps[1].damage_fraction() < 0.1);
}
