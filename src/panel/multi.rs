//! Several panels in one world: a ray goes to the nearest panel it hits (a
//! nearer panel occludes the ones behind it), and the panels it left get a
//! leave.

use std::borrow::BorrowMut;

use super::Panel;
use super::pointer::{Contact, PointerOutcome, Sample};
use crate::input::{PointerId, PointerInput};
use crate::surface::Ray;

/// Where [`route_pointer_ray`] sent a pointer sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoutedPointer {
    /// Index (into the slice given) of the panel that received the input;
    /// `None` when the ray hit no panel and none holds the pointer's capture,
    /// and for `Leave` / `Cancel` (which go to every panel).
    pub panel: Option<usize>,
    /// What the input did on that panel. Without a panel: [`Contact::Miss`],
    /// with `handled` true if any panel handled a `Leave` / `Cancel`.
    pub outcome: PointerOutcome,
}

/// Feeds one pointer sample to the right one of several panels.
///
/// - A pointer that is captured (or pressed) on a panel keeps going to that
///   panel, wherever the ray points — hitting another panel or nothing — so
///   a drag that crosses panels stays with the one it started on (past its
///   edge, see [`Panel::pointer_ray`]).
/// - Otherwise the ray is cast on every panel and the nearest hit wins;
///   equal distances go to the panel earlier in the slice. The winning
///   surface occludes even where it shows no canvas (a CRT's border): the
///   pointer then hovers nothing.
/// - Every other panel the pointer was on gets a leave (its hover only; other
///   pointers are untouched), before the winner gets the input.
/// - `Leave` and `Cancel` go to every panel; the ray is ignored.
///
/// Works with `&mut [Panel]`, `&mut [&mut Panel]`, `&mut [Box<Panel>]`, …
/// Costs one cast per panel (none for a captured pointer beyond its own panel).
pub fn route_pointer_ray<P: BorrowMut<Panel>>(
    panels: &mut [P],
    pointer: PointerId,
    ray: &Ray,
    input: PointerInput,
) -> RoutedPointer {
    let miss = |handled| RoutedPointer {
        panel: None,
        outcome: PointerOutcome {
            contact: Contact::Miss,
            hit: None,
            texel: None,
            handled,
            hovered: None,
        },
    };
    if !super::is_positional(input) {
        let mut handled = false;
        for p in panels.iter_mut() {
            let p = p.borrow_mut();
            handled |= match input {
                PointerInput::Cancel => p.pointer_cancel(pointer).handled,
                _ => p.pointer_leave(pointer).handled,
            };
        }
        return miss(handled);
    }

    let holder = panels.iter().position(|p| p.borrow().engaged(pointer));
    let (target, hit) = match holder {
        Some(i) => (Some(i), None),
        None => {
            let mut best: Option<(usize, crate::surface::SurfaceHit)> = None;
            for (i, p) in panels.iter().enumerate() {
                if let Some(h) = p.borrow().cast(ray)
                    && best.is_none_or(|(_, b)| h.distance < b.distance)
                {
                    best = Some((i, h));
                }
            }
            match best {
                Some((i, h)) => (Some(i), Some(h)),
                None => (None, None),
            }
        }
    };

    for (i, p) in panels.iter_mut().enumerate() {
        if Some(i) != target {
            p.borrow_mut().leave_hover(pointer);
        }
    }
    let Some(i) = target else {
        return miss(false);
    };
    let Some(panel) = panels.get_mut(i) else {
        return miss(false);
    };
    let panel = panel.borrow_mut();
    let outcome = match hit {
        Some(h) => panel.feed(pointer, input, Sample::Ray(ray, Some(h))),
        None => panel.pointer_ray(pointer, ray, input),
    };
    RoutedPointer {
        panel: Some(i),
        outcome,
    }
}
