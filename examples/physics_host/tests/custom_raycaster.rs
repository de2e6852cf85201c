//! Runs the `custom_raycaster` example: its parry3d-backed surface passes the
//! conformance kit and a slider drag on it follows past both screen edges.

#[path = "../src/main.rs"]
#[allow(
    dead_code,
    reason = "shared with other binaries; this one uses a subset"
)]
mod example;

use diegetic::Contact;

#[test]
fn the_parry_backed_raycaster_passes_the_kit_and_drags_past_the_edges() {
    let summary = example::run().unwrap_or_else(|e| panic!("{e}"));
    assert!(summary.report.contains(" ok:"), "{}", summary.report);
    // Past the right edge the slider sits at its maximum, the capture held.
    let right: Vec<_> = summary.drag.iter().take(10).collect();
    assert!(
        right
            .iter()
            .any(|(v, c)| *v == 1.0 && *c == Contact::PastEdge),
        "{right:?}"
    );
    // Coming back, the value falls steadily across the screen.
    for w in summary.drag[10..].windows(2) {
        assert!(w[1].0 <= w[0].0, "{:?}", summary.drag);
    }
    assert_eq!(summary.drag.last().map(|d| d.1), Some(Contact::PastEdge));
}
