//! `VirtualKeyboard`: an on-surface keyboard for players without a physical
//! one (VR), usable by rays, fingertips (poke) and dwell.

use std::sync::Arc;

mod key;
mod layout;

use diegetic::glam::Vec2;
use diegetic::{
    AccessCtx, BoxConstraints, EventCtx, InsertCtx, LayoutCtx, PaintCtx, Size, Widget, WidgetId,
};

use crate::Theme;
use key::{KeyCap, KeyPressed};
pub use layout::KeyboardPage;
use layout::{KeyKind, ROW_UNITS, ROWS};

/// Shift's three states: a tap shifts the next letter, a second tap locks
/// it (Caps), a third releases it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ShiftState {
    /// Lower case.
    Off,
    /// The next letter is upper case.
    Once,
    /// Upper case until Shift is tapped again (Caps Lock).
    Locked,
}

/// An on-surface QWERTY keyboard with Shift / Caps, a page of digits and
/// symbols, Backspace, Enter, Space and the arrow keys.
///
/// It types into **whichever widget has keyboard focus**, through the same
/// path as a physical keyboard: characters and Space as text
/// ([`EventCtx::send_text`], like [`Ui::text_event`](diegetic::Ui::text_event)),
/// Backspace, Enter and the arrows as key presses and releases
/// ([`EventCtx::send_key`], like [`Ui::key_event`](diegetic::Ui::key_event)),
/// so a `TextInput` needs no special case. Pressing the keyboard does not
/// take the focus ([`Widget::keeps_focus_on_press`]). Keys type on press
/// (rays, fingertips and dwell alike) and repeat while held — after half a
/// second, every 80 ms, driven by [`Ui::advance`](diegetic::Ui::advance).
///
/// Every key is a button in the accessibility tree, named by what it does
/// ("q", "Backspace", "Shift", "Symbols"). Size: 11 key units wide, four
/// rows, filling the constraints (default 11 × 4 keys of the theme's control
/// height). Lengths in texels.
#[derive(Debug)]
pub struct VirtualKeyboard {
    theme: Arc<Theme>,
    page: KeyboardPage,
    shift: ShiftState,
    keys: Vec<WidgetId>,
    /// Widths of the current page's keys, key units.
    widths: Vec<f32>,
    kinds: Vec<KeyKind>,
}

impl Default for VirtualKeyboard {
    fn default() -> Self {
        Self::new()
    }
}

impl VirtualKeyboard {
    /// A keyboard on its letters page, Shift off, in the default theme.
    pub fn new() -> Self {
        Self {
            theme: Theme::shared_default(),
            page: KeyboardPage::Letters,
            shift: ShiftState::Off,
            keys: Vec::new(),
            widths: Vec::new(),
            kinds: Vec::new(),
        }
    }

    /// The same keyboard in `theme`.
    /// A [`Theme`], or an `Arc<Theme>` shared with other widgets.
    pub fn with_theme(mut self, theme: impl Into<Arc<Theme>>) -> Self {
        let theme = theme.into();
        self.theme = theme;
        self
    }

    /// The page shown.
    pub fn page(&self) -> KeyboardPage {
        self.page
    }

    /// The Shift state.
    pub fn shift(&self) -> ShiftState {
        self.shift
    }

    /// The key widgets, row by row (11, 11, 11 and 4), for tests and hosts
    /// that highlight keys; empty before the keyboard is inserted.
    pub fn keys(&self) -> &[WidgetId] {
        &self.keys
    }

    /// The key widget whose accessible name is `name` on the current page
    /// (e.g. `"q"`, `"Backspace"`, `"Shift"`).
    pub fn key_named(&self, name: &str) -> Option<WidgetId> {
        let (shifted, caps) = self.shifted();
        self.kinds
            .iter()
            .position(|&k| layout::spoken(k, shifted, caps) == name)
            .and_then(|i| self.keys.get(i).copied())
    }

    fn shifted(&self) -> (bool, bool) {
        (
            self.shift != ShiftState::Off,
            self.shift == ShiftState::Locked,
        )
    }

    /// Every slot's face on the current page and Shift state (also
    /// refreshing the widths and kinds the layout and messages read).
    fn faces(&mut self) -> Vec<Face> {
        let slots = layout::slots(self.page);
        let (shifted, caps) = self.shifted();
        self.widths = slots.iter().map(|s| s.1).collect();
        self.kinds = slots.iter().map(|s| s.0).collect();
        slots
            .iter()
            .map(|&(kind, _)| {
                let label = layout::label(kind, shifted, caps);
                Face {
                    kind,
                    output: match kind {
                        KeyKind::Char(_) => Some(label.clone()),
                        KeyKind::Space => Some(" ".to_owned()),
                        _ => None,
                    },
                    spoken: layout::spoken(kind, shifted, caps),
                    label,
                    lit: kind == KeyKind::Shift && self.shift != ShiftState::Off,
                }
            })
            .collect()
    }
}

/// What one key shows and does.
struct Face {
    kind: KeyKind,
    label: String,
    spoken: String,
    output: Option<String>,
    lit: bool,
}

impl Face {
    fn apply(&self, k: &mut KeyCap) {
        k.kind = self.kind;
        k.label.set_text(&self.label);
        k.spoken.clone_from(&self.spoken);
        k.output.clone_from(&self.output);
        k.lit = self.lit;
    }
}

impl Widget for VirtualKeyboard {
    fn on_insert(&mut self, cx: &mut InsertCtx<'_>) {
        let owner = cx.id();
        let faces = self.faces();
        self.keys = faces
            .iter()
            .enumerate()
            .map(|(slot, face)| {
                let mut key = KeyCap::new(owner, slot, self.theme.clone());
                face.apply(&mut key);
                cx.add_child(key)
            })
            .collect();
    }

    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        let unit = self.theme.control_height;
        let gap = (self.theme.spacing * 0.5).round();
        let preferred = Size::new(
            ROW_UNITS * unit + (ROW_UNITS - 1.0) * gap,
            4.0 * unit + 3.0 * gap,
        );
        let size = bc.constrain(preferred);
        let unit_w = ((size.width - (ROW_UNITS - 1.0) * gap) / ROW_UNITS).max(0.0);
        let row_h = ((size.height - 3.0 * gap) / 4.0).max(0.0);
        let mut slot = 0;
        for (r, &n) in ROWS.iter().enumerate() {
            let units: f32 = self.widths.iter().skip(slot).take(n).sum();
            // Gaps between keys and inside the wide ones (a key `w` units
            // wide spans the gaps it covers), so every full row is as wide.
            let row_w = units * unit_w + (units - 1.0).max(0.0) * gap;
            let mut x = ((size.width - row_w) / 2.0).max(0.0);
            let y = r as f32 * (row_h + gap);
            for _ in 0..n {
                let (Some(&id), Some(&w)) = (self.keys.get(slot), self.widths.get(slot)) else {
                    break;
                };
                let key_w = (w * unit_w + (w - 1.0).max(0.0) * gap).round();
                cx.layout_child(id, BoxConstraints::tight(Size::new(key_w, row_h.round())));
                cx.place_child(id, Vec2::new(x.round(), y.round()));
                x += key_w + gap;
                slot += 1;
            }
        }
        size
    }

    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let rect = cx.rect();
        let color = self.theme.background;
        cx.painter()
            .fill_rounded_rect(rect, self.theme.radius, color);
    }

    fn on_message(&mut self, cx: &mut EventCtx<'_>, message: &dyn std::any::Any) {
        let Some(KeyPressed(slot)) = message.downcast_ref::<KeyPressed>() else {
            return;
        };
        let Some(&kind) = self.kinds.get(*slot) else {
            return;
        };
        let before = (self.page, self.shift);
        match kind {
            KeyKind::Shift => {
                self.shift = match self.shift {
                    ShiftState::Off => ShiftState::Once,
                    ShiftState::Once => ShiftState::Locked,
                    ShiftState::Locked => ShiftState::Off,
                };
            }
            KeyKind::Page(p) => {
                self.page = p;
                self.shift = ShiftState::Off;
            }
            KeyKind::Char(c) if c.is_alphabetic() && self.shift == ShiftState::Once => {
                self.shift = ShiftState::Off;
            }
            _ => {}
        }
        if before != (self.page, self.shift) {
            let faces = self.faces();
            for (face, &id) in faces.iter().zip(&self.keys) {
                if let Ok(mut w) = cx.widget_mut(id) {
                    if let Some(k) = w.downcast_mut::<KeyCap>() {
                        face.apply(k);
                    }
                    w.request_layout();
                    w.request_paint();
                    w.request_accessibility();
                }
            }
            cx.request_layout();
        }
    }

    fn keeps_focus_on_press(&self) -> bool {
        true
    }

    fn accessibility_role(&self) -> diegetic::accesskit::Role {
        diegetic::accesskit::Role::Group
    }

    fn accessibility(&mut self, _cx: &mut AccessCtx<'_>, node: &mut diegetic::accesskit::Node) {
        node.set_label("Keyboard");
    }
}
