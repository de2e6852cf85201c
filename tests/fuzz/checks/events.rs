//! Checker `events`: random event sequences over four pointers and the
//! keyboard over scripted widgets (some opaque viewports scrolled by the wheel,
//! by copy) and `CurvedLabel`s, mixed with tree mutations (insert, remove — also of the hovered,
//! captured, focused widget and of popup roots and owners —, reparent,
//! reorder, hide, disable, canvas resize, root replacement). Widgets react
//! from a decoded script: they handle, emit, capture / release, take / resign
//! focus, open / close popups, add children and remove themselves or others
//! from inside their handlers.
//!
//! Invariants after every step: no panic; every id the `Ui` reports (hover,
//! capture, press per pointer, focus, popup roots and owners, paint order)
//! is live; a press is held by the capturer; the tree is consistent (parent
//! links, no cycles, every live widget reachable); actions name widgets that
//! were live during the step. After an update, hover / capture / focus sit
//! only on visible, enabled widgets and popups lie inside the canvas.

use std::collections::HashSet;
use std::sync::{Arc, Mutex, MutexGuard, PoisonError};

use arbitrary::{Arbitrary, Result, Unstructured};
use diegetic::glam::Vec2;
use diegetic::{
    Action, BoxConstraints, Color, EventCtx, Key, KeyEvent, LayoutCtx, Modifiers, NavDirection,
    PaintCtx, PointerButton, PointerEvent, PointerEventKind, PointerId, PointerInput,
    PointerOptions, PopupClose, PopupOptions, Rect, Size, StatusChange, TextStyle, Ui, Widget,
    WidgetId,
};

use diegetic::render::{ArcPath, PathSide, PathTextOptions, StartOffset};
use diegetic_widgets::CurvedLabel;

use super::common::{half, wild_f32};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Arbitrary)]
enum Trigger {
    Down,
    Up,
    Click,
    Move,
    Scroll,
    Cancel,
    Key,
    Text,
    Activate,
    HoverOn,
    HoverOff,
    FocusOn,
    FocusOff,
    PopupClosed,
}

#[derive(Clone, Copy, Debug, Arbitrary)]
enum Reaction {
    Handle,
    Emit,
    RequestFocus,
    ResignFocus,
    Capture,
    Release,
    OpenPopup(u8),
    CloseOwnPopups,
    RemoveSelf,
    RemoveOther(u8),
    AddChild,
    HideOther(u8),
    DisableOther(u8),
    RequestLayout,
    SetActive(bool),
}

type Script = Vec<(Trigger, Reaction)>;

/// State shared by all scripted widgets of one run.
#[derive(Default)]
struct Shared {
    /// Every widget id ever created, in creation order.
    created: Vec<WidgetId>,
    scripts: Vec<Script>,
    next_tag: usize,
}

/// `Shared` behind a lock: the scripted widgets hold it, and widgets are `Send`.
#[derive(Clone, Default)]
struct SharedRef(Arc<Mutex<Shared>>);

impl SharedRef {
    /// The state (a panic elsewhere may have poisoned the lock; the state is
    /// still what was last written).
    fn borrow(&self) -> MutexGuard<'_, Shared> {
        self.0.lock().unwrap_or_else(PoisonError::into_inner)
    }

    fn borrow_mut(&self) -> MutexGuard<'_, Shared> {
        self.borrow()
    }
}

/// Most widgets one input may create. Scripts that add a child on every
/// move grow the tree by hundreds per step, and every step re-checks all
/// stored ids and re-lays out the tree; the cap keeps one input well under
/// the fuzzer's timeout. (Many large overlapping widgets are no longer slow
/// to index: `tests/input/hit_oracle.rs` covers 20,000 of them.)
const MAX_WIDGETS: usize = 400;

fn full(shared: &SharedRef) -> bool {
    shared.borrow().created.len() >= MAX_WIDGETS
}

pub struct Scripted {
    tag: usize,
    cols: u32,
    /// An opaque viewport that scrolls its children by the wheel and
    /// scrolls by copy (`Widget::scrolls_by_copy`): derived from the tag, so
    /// the corpus decodes as before.
    viewport: bool,
    accepts_pointer: bool,
    accepts_focus: bool,
    shared: SharedRef,
}

impl Scripted {
    /// Whether it is an opaque viewport that scrolls by copy.
    pub fn is_viewport(&self) -> bool {
        self.viewport
    }

    fn new(shared: &SharedRef) -> Self {
        let mut s = shared.borrow_mut();
        let tag = s.next_tag;
        s.next_tag += 1;
        Self {
            tag,
            cols: 1 + (tag as u32 * 7 + 3) % 3,
            viewport: tag % 6 == 3,
            accepts_pointer: !tag.is_multiple_of(5),
            accepts_focus: tag % 3 != 1,
            shared: shared.clone(),
        }
    }

    fn react(&mut self, cx: &mut EventCtx<'_>, trigger: Trigger) {
        let script = {
            let s = self.shared.borrow();
            if s.scripts.is_empty() {
                return;
            }
            s.scripts[self.tag % s.scripts.len()].clone()
        };
        for (t, r) in script {
            if t != trigger {
                continue;
            }
            let pick = |k: u8| {
                let s = self.shared.borrow();
                s.created.get(k as usize % s.created.len().max(1)).copied()
            };
            match r {
                Reaction::Handle => cx.set_handled(),
                Reaction::Emit => cx.emit(Action::Selected(self.tag)),
                Reaction::RequestFocus => cx.request_focus(),
                Reaction::ResignFocus => cx.resign_focus(),
                Reaction::Capture => cx.capture_pointer(),
                Reaction::Release => cx.release_pointer(),
                Reaction::OpenPopup(_) | Reaction::AddChild if full(&self.shared) => {}
                Reaction::OpenPopup(k) => {
                    let close = [
                        PopupClose::OnOutsidePress,
                        PopupClose::Ignore,
                        PopupClose::Modal,
                    ][k as usize % 3];
                    let anchor = cx.rect();
                    let w = Self::new(&self.shared);
                    let id = cx.open_popup(w, PopupOptions::anchored(anchor).with_close(close));
                    self.shared.borrow_mut().created.push(id);
                }
                Reaction::CloseOwnPopups => cx.close_own_popups(),
                Reaction::RemoveSelf => {
                    let _ = cx.remove(cx.id());
                }
                Reaction::RemoveOther(k) => {
                    if let Some(id) = pick(k) {
                        let _ = cx.remove(id);
                    }
                }
                Reaction::AddChild => {
                    let w = Self::new(&self.shared);
                    let id = cx.add_child(w);
                    self.shared.borrow_mut().created.push(id);
                }
                Reaction::HideOther(k) => {
                    if let Some(id) = pick(k).filter(|id| *id != cx.id()) {
                        cx.mutate_later(id, |mut h| h.set_visible(false));
                    }
                }
                Reaction::DisableOther(k) => {
                    if let Some(id) = pick(k).filter(|id| *id != cx.id()) {
                        cx.mutate_later(id, |mut h| h.set_enabled(false));
                    }
                }
                Reaction::RequestLayout => cx.request_layout(),
                Reaction::SetActive(a) => cx.set_active(a),
            }
        }
    }
}

impl Widget for Scripted {
    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        if self.viewport {
            cx.set_clip(true);
        }
        let size = bc.constrain(Size::new(60.0, 40.0));
        let cols = self.cols;
        let cell = Size::new(size.width / cols as f32, size.height / cols as f32);
        for (i, c) in cx.children().into_iter().enumerate() {
            let i = i as u32;
            let child = Size::new(cell.width * 1.25, cell.height * 1.25);
            cx.layout_child(c, BoxConstraints::tight(child));
            let (x, y) = (i % cols, (i / cols) % cols);
            cx.place_child(c, Vec2::new(x as f32 * cell.width, y as f32 * cell.height));
        }
        size
    }

    /// Only the `damage` checker renders: a rounded rect overflowing the rect
    /// (cut by the paint bounds) in a colour that follows the interaction
    /// state, and the tag as text.
    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let rect = cx.rect();
        let state = u8::from(cx.is_hovered())
            | u8::from(cx.is_pressed()) << 1
            | u8::from(cx.is_focused()) << 2
            | u8::from(cx.is_active()) << 3;
        let t = self.tag as u8;
        if self.viewport {
            // All a scroll-by-copy widget may paint: one opaque fill (its
            // colour follows the state, through paint requests).
            let color = Color::rgb(t.wrapping_mul(37), state.wrapping_mul(31), 200);
            cx.painter().fill_rect(rect, color);
            return;
        }
        let color = Color::rgba(
            t.wrapping_mul(37),
            state.wrapping_mul(31),
            90,
            120 + t % 100,
        );
        let label = cx
            .text()
            .layout(&self.tag.to_string(), &TextStyle::sized(9.0), rect.width());
        let p = cx.painter();
        p.fill_rounded_rect(rect.inflate(1.5), 4.0, color);
        p.draw_text(&label, rect.min, Color::WHITE);
    }

    fn on_pointer(&mut self, cx: &mut EventCtx<'_>, event: &PointerEvent) {
        let t = match event.kind {
            PointerEventKind::Down(_) => Trigger::Down,
            PointerEventKind::Up(_) => Trigger::Up,
            PointerEventKind::Click(_) => Trigger::Click,
            PointerEventKind::Move => Trigger::Move,
            PointerEventKind::Scroll(delta) => {
                if self.viewport {
                    // Whole texels from most viewports (a scroll by copy),
                    // fractions from some; relaid out like a scroll view.
                    let step = delta / 16.0;
                    let step = if self.tag % 12 == 3 {
                        step
                    } else {
                        step.trunc()
                    };
                    cx.set_scroll_offset(cx.scroll_offset() + step);
                    cx.request_layout();
                }
                Trigger::Scroll
            }
            PointerEventKind::Cancel => Trigger::Cancel,
            // Kinds added later are not triggers (the corpus predates them).
            _ => return,
        };
        self.react(cx, t);
    }

    fn on_key(&mut self, cx: &mut EventCtx<'_>, _event: &KeyEvent) {
        self.react(cx, Trigger::Key);
    }

    fn on_text(&mut self, cx: &mut EventCtx<'_>, _text: &str) {
        self.react(cx, Trigger::Text);
    }

    fn on_activate(&mut self, cx: &mut EventCtx<'_>) {
        self.react(cx, Trigger::Activate);
    }

    fn on_status(&mut self, cx: &mut EventCtx<'_>, status: &StatusChange) {
        let t = match status {
            StatusChange::Hovered { hovered: true, .. } => Trigger::HoverOn,
            StatusChange::Hovered { hovered: false, .. } => Trigger::HoverOff,
            StatusChange::Focused(true) => Trigger::FocusOn,
            StatusChange::Focused(false) => Trigger::FocusOff,
            StatusChange::PopupClosed(_) => Trigger::PopupClosed,
            // Not triggers of their own: the corpus was built without them.
            _ => return,
        };
        self.react(cx, t);
    }

    fn accepts_pointer(&self) -> bool {
        self.accepts_pointer
    }

    fn accepts_focus(&self) -> bool {
        self.accepts_focus
    }

    fn scrolls_by_copy(&self) -> bool {
        self.viewport
    }

    fn opaque_rect(&self, rect: Rect) -> Option<Rect> {
        // Its one fill is opaque: the repaint may skip clearing under it.
        self.viewport.then_some(rect)
    }
}

#[derive(Clone, Copy, Debug, Arbitrary)]
enum Op {
    Pointer(u8, u8, u8, u8),
    Key(u8, bool, bool),
    Text(u8),
    Insert(u8),
    InsertAt(u8, u8),
    Remove(u8),
    RemoveHovered(u8),
    RemoveCaptured(u8),
    RemoveFocused,
    RemovePopupRoot(u8),
    RemovePopupOwner(u8),
    RemoveChildViaHandle(u8),
    Reparent(u8, u8, u8),
    MoveChild(u8, u8, u8),
    SetVisible(u8, bool),
    SetEnabled(u8, bool),
    SetZ(u8, i8),
    SetClip(u8, bool),
    Resize(u8, u8),
    SetFocus(u8),
    OpenPopup(u8, u8),
    ClosePopup(u8),
    CloseTopmost,
    FocusNext(bool),
    Navigate(u8),
    Activate,
    SetRoot,
    PointerOptions(u8, u8),
    Update,
}

/// The steps of a widened input (one that starts with [`WIDENED`]): every
/// [`Op`], plus steps on `CurvedLabel`s. Kept apart from `Op` so an input
/// without the marker decodes exactly as it did before these steps existed
/// and the committed regression inputs replay the steps they were recorded
/// with.
#[derive(Clone, Copy, Debug, Arbitrary)]
enum Step {
    Op(Op),
    /// Adds a `CurvedLabel` (text on an arc; clickable for odd parameters).
    InsertCurved(u8, u8),
    /// Edits the text of a `CurvedLabel`, if the picked widget is one.
    EditCurved(u8, u8),
}

/// First byte of an input whose steps are [`Step`]s rather than [`Op`]s.
pub const WIDENED: u8 = 0xC2;

/// The steps of an input that starts with [`WIDENED_TEXT`]: every [`Step`],
/// plus text fields, on-surface keyboards and input-method composition.
/// Apart from `Step` for the same reason `Step` is apart from `Op`.
#[derive(Clone, Copy, Debug, Arbitrary)]
enum TextStep {
    Step(Step),
    /// Adds a `TextInput` under the picked widget.
    InsertTextInput(u8),
    /// Adds a `VirtualKeyboard` (37 key buttons) under the picked widget.
    InsertKeyboard(u8),
    /// An IME event for the focused widget: preedit (with a cursor, maybe
    /// off a char boundary), commit, an empty preedit (cancel), disabled.
    Ime(u8, u8),
    /// A fingertip poking the canvas (shown on a 1 × 1 quad) at texel
    /// `(x, y)`: a sequence of distances in front of / behind the surface,
    /// chosen by the last byte (approach and touch, jitter at the
    /// threshold, from behind, through and back, a lost hand).
    Poke(u8, u8, u8, u8),
}

/// First byte of an input whose steps are [`TextStep`]s.
pub const WIDENED_TEXT: u8 = 0xC3;

/// Compositions and commits the IME steps use: multi-byte, combining,
/// empty and control characters.
const IME_TEXTS: [&str; 6] = ["ka", "にほん", "한국어", "", "e\u{301}", "a\u{0}b"];

fn ime_event(kind: u8, t: u8) -> diegetic::ImeEvent {
    let text = IME_TEXTS[usize::from(t) % IME_TEXTS.len()].to_owned();
    match kind % 4 {
        0 => {
            let c = usize::from(t / 8);
            diegetic::ImeEvent::Preedit {
                text,
                cursor: Some((c, c)),
            }
        }
        1 => diegetic::ImeEvent::Commit(text),
        2 => diegetic::ImeEvent::Preedit {
            text: String::new(),
            cursor: None,
        },
        _ => diegetic::ImeEvent::Disabled,
    }
}

const POINTERS: u32 = 4;

/// Text on an arc that sticks out of the widget's rect (the painter cuts
/// it); clickable ones take hover, press and focus on their text band.
fn curved_label(p: u8) -> CurvedLabel {
    let arc = ArcPath::new(
        Vec2::new(20.0, 26.0),
        8.0 + f32::from(p % 24),
        -3.0,
        if p & 2 == 0 { 2.5 } else { -7.0 },
    );
    let options = PathTextOptions::default()
        .with_start_offset(StartOffset::Fraction(f32::from(p % 7) / 7.0))
        .with_side(if p & 4 == 0 {
            PathSide::Left
        } else {
            PathSide::Right
        });
    let label = CurvedLabel::new(
        ["dial", "AVA around", "", "日本"][usize::from(p / 8) % 4],
        arc,
    )
    .with_options(options)
    .with_font_size([7.0, 10.0, 13.0][usize::from(p) % 3]);
    if p & 1 == 1 { label.clickable() } else { label }
}

fn pointer_input(kind: u8, extra: u8) -> PointerInput {
    let button = match extra % 4 {
        0 | 1 => PointerButton::Primary,
        2 => PointerButton::Secondary,
        _ => PointerButton::Other(u16::from(extra)),
    };
    match kind % 8 {
        0..=2 => PointerInput::Move,
        3 => PointerInput::Down(button),
        4 => PointerInput::Up(button),
        5 => PointerInput::Scroll(Vec2::new(0.0, f32::from(extra) - 128.0)),
        6 => PointerInput::Leave,
        _ => PointerInput::Cancel,
    }
}

const KEYS: [Key; 12] = [
    Key::Tab,
    Key::Enter,
    Key::Space,
    Key::Escape,
    Key::ArrowUp,
    Key::ArrowDown,
    Key::ArrowLeft,
    Key::ArrowRight,
    Key::Backspace,
    Key::Home,
    Key::Character('a'),
    Key::PageDown,
];

struct Run {
    ui: Ui,
    shared: SharedRef,
}

impl Run {
    fn pick(&self, k: u8) -> Option<WidgetId> {
        let s = self.shared.borrow();
        s.created.get(k as usize % s.created.len().max(1)).copied()
    }

    fn add(&mut self, parent: WidgetId, index: Option<usize>) {
        if full(&self.shared) {
            return;
        }
        let w = Scripted::new(&self.shared);
        let r = match index {
            Some(i) => self.ui.insert_child(parent, i, w),
            None => self.ui.add_child(parent, w),
        };
        if let Ok(id) = r {
            self.shared.borrow_mut().created.push(id);
        }
    }

    /// One poke gesture through a panel around the UI (the panel's poke
    /// memory lasts the gesture; a press it leaves stays in the UI, as a
    /// held pointer would).
    fn poke(&mut self, p: u8, x: u8, y: u8, seq: u8) {
        const GESTURES: [&[f32]; 6] = [
            &[0.08, 0.03, 0.004, -0.002, 0.03],
            &[0.03, 0.004, 0.007, 0.004, 0.007, 0.004, 0.02],
            &[-0.05, -0.01, 0.002, 0.03],
            &[0.03, 0.002, -0.2, 0.03],
            &[0.03, 0.002, f32::NAN],
            &[0.03, 0.001, 0.001, 0.001],
        ];
        let Ok(quad) = diegetic::QuadSurface::from_center(
            diegetic::glam::Vec3::ZERO,
            diegetic::glam::Vec3::X,
            diegetic::glam::Vec3::Y,
            1.0,
            1.0,
        ) else {
            return;
        };
        let ui = std::mem::replace(&mut self.ui, Ui::new(Size::new(1.0, 1.0)));
        let mut panel = diegetic::Panel::new(ui, quad);
        let finger = PointerId(u32::from(p) % POINTERS);
        let uv = Vec2::new(f32::from(x) / 255.0, f32::from(y) / 255.0);
        if let Some(at) = panel.surface().locate(uv) {
            for &d in GESTURES[usize::from(seq) % GESTURES.len()] {
                let out = panel.pointer_poke(finger, at.position + at.normal * d);
                assert!(
                    out.distance.is_none_or(f32::is_finite),
                    "poke distance {:?}",
                    out.distance
                );
            }
        }
        self.ui = panel.into_ui();
    }

    fn apply_text_step(&mut self, step: TextStep, u: &mut Unstructured<'_>) -> Result<()> {
        match step {
            TextStep::Step(s) => return self.apply_step(s, u),
            TextStep::InsertTextInput(k) => {
                if let Some(parent) = self.pick(k)
                    && !full(&self.shared)
                    && let Ok(id) = self
                        .ui
                        .add_child(parent, diegetic_widgets::TextInput::new())
                {
                    self.shared.borrow_mut().created.push(id);
                }
            }
            TextStep::InsertKeyboard(k) => {
                if let Some(parent) = self.pick(k)
                    && !full(&self.shared)
                    && let Ok(id) = self
                        .ui
                        .add_child(parent, diegetic_widgets::VirtualKeyboard::new())
                {
                    let keys = self.ui.children(id).to_vec();
                    let mut shared = self.shared.borrow_mut();
                    shared.created.push(id);
                    shared.created.extend(keys);
                }
            }
            TextStep::Ime(kind, t) => {
                self.ui.ime_event(&ime_event(kind, t));
                let _ = self.ui.ime_cursor_area();
            }
            TextStep::Poke(p, x, y, seq) => self.poke(p, x, y, seq),
        }
        Ok(())
    }

    fn apply_step(&mut self, step: Step, u: &mut Unstructured<'_>) -> Result<()> {
        match step {
            Step::Op(op) => return self.apply(op, u),
            Step::InsertCurved(k, p) => {
                if let Some(parent) = self.pick(k)
                    && !full(&self.shared)
                    && let Ok(id) = self.ui.add_child(parent, curved_label(p))
                {
                    self.shared.borrow_mut().created.push(id);
                }
            }
            Step::EditCurved(k, t) => {
                if let Some(id) = self.pick(k)
                    && let Ok(mut h) = self.ui.widget_mut(id)
                    && let Some(c) = h.downcast_mut::<CurvedLabel>()
                {
                    let mut text = c.text().to_string();
                    if t % 3 == 0 {
                        text.pop();
                    } else {
                        text.push(char::from(b'a' + t % 26));
                    }
                    c.set_text(&text);
                }
            }
        }
        Ok(())
    }

    fn apply(&mut self, op: Op, u: &mut Unstructured<'_>) -> Result<()> {
        let ui = &mut self.ui;
        match op {
            Op::Pointer(p, kind, x, y) => {
                let pos = Vec2::new(
                    f32::from(x) / 2.0 - 10.0 + f32::from(kind & 1) * 0.25,
                    f32::from(y) / 2.0 - 10.0,
                );
                let pos = if u.ratio(1, 32)? {
                    Vec2::new(wild_f32(u, pos.x)?, pos.y)
                } else {
                    pos
                };
                ui.pointer_event(
                    PointerId(u32::from(p) % POINTERS),
                    pointer_input(kind, x ^ y),
                    pos,
                );
            }
            Op::Key(k, release, shift) => {
                let key = KEYS[k as usize % KEYS.len()];
                let ev = if release {
                    KeyEvent::release(key)
                } else {
                    KeyEvent::press(key)
                };
                let ev = if shift {
                    ev.with_modifiers(Modifiers::SHIFT)
                } else {
                    ev
                };
                ui.key_event(ev);
            }
            Op::Text(t) => {
                let text = ["a", "", "\u{0}", "é\u{301}", "\n", "日本"][t as usize % 6];
                ui.text_event(text);
            }
            Op::Insert(k) => {
                if let Some(parent) = self.pick(k) {
                    self.add(parent, None);
                }
            }
            Op::InsertAt(k, i) => {
                if let Some(parent) = self.pick(k) {
                    self.add(parent, Some(i as usize % 5));
                }
            }
            Op::Remove(k) => {
                if let Some(id) = self.pick(k) {
                    let _ = self.ui.remove(id);
                }
            }
            Op::RemoveHovered(p) => {
                if let Some(id) = ui.hovered(PointerId(u32::from(p) % POINTERS)) {
                    let _ = ui.remove(id);
                }
            }
            Op::RemoveCaptured(p) => {
                if let Some(id) = ui.captured(PointerId(u32::from(p) % POINTERS)) {
                    let _ = ui.remove(id);
                }
            }
            Op::RemoveFocused => {
                if let Some(id) = ui.focused() {
                    let _ = ui.remove(id);
                }
            }
            Op::RemovePopupRoot(i) => {
                let roots: Vec<_> = ui.popups().map(|p| p.root).collect();
                if let Some(&r) = roots.get(i as usize % roots.len().max(1)) {
                    let _ = ui.remove(r);
                }
            }
            Op::RemovePopupOwner(i) => {
                let owners: Vec<_> = ui.popups().filter_map(|p| p.owner).collect();
                if let Some(&o) = owners.get(i as usize % owners.len().max(1)) {
                    let _ = ui.remove(o);
                }
            }
            Op::RemoveChildViaHandle(k) => {
                if let Some(id) = self.pick(k)
                    && let Some(parent) = self.ui.parent(id)
                    && let Ok(mut h) = self.ui.widget_mut(parent)
                {
                    let _ = h.remove_child(id);
                }
            }
            Op::Reparent(k, j, i) => {
                if let (Some(id), Some(np)) = (self.pick(k), self.pick(j)) {
                    let index = (i < 200).then_some(i as usize % 4);
                    let _ = self.ui.reparent(id, np, index);
                }
            }
            Op::MoveChild(k, from, to) => {
                if let Some(id) = self.pick(k) {
                    let _ = self.ui.move_child(id, from as usize % 4, to as usize % 4);
                }
            }
            Op::SetVisible(k, v) => {
                if let Some(id) = self.pick(k)
                    && let Ok(mut h) = self.ui.widget_mut(id)
                {
                    h.set_visible(v);
                }
            }
            Op::SetEnabled(k, v) => {
                if let Some(id) = self.pick(k)
                    && let Ok(mut h) = self.ui.widget_mut(id)
                {
                    h.set_enabled(v);
                }
            }
            Op::SetZ(k, z) => {
                if let Some(id) = self.pick(k)
                    && let Ok(mut h) = self.ui.widget_mut(id)
                {
                    h.set_z_index(i32::from(z));
                }
            }
            Op::SetClip(k, c) => {
                if let Some(id) = self.pick(k)
                    && let Ok(mut h) = self.ui.widget_mut(id)
                {
                    h.set_clip(c);
                }
            }
            Op::Resize(w, h) => {
                let dim = |v: u8| match v % 8 {
                    0 => 0.0,
                    1 => f32::NAN,
                    2 => -5.0,
                    3 => 1.0,
                    _ => f32::from(v),
                };
                ui.set_canvas_size(Size::new(dim(w), dim(h)));
            }
            Op::SetFocus(k) => {
                let id = if k == 255 { None } else { self.pick(k) };
                let _ = self.ui.set_focus(id);
            }
            Op::OpenPopup(..) | Op::SetRoot if full(&self.shared) => {}
            Op::OpenPopup(k, c) => {
                let owner = if c & 4 == 0 { self.pick(k) } else { None };
                let close = [
                    PopupClose::OnOutsidePress,
                    PopupClose::Ignore,
                    PopupClose::Modal,
                ][c as usize % 3];
                let anchor = Rect::new(half(u, -10, 110)?, half(u, -10, 110)?, 20.0, 10.0);
                let w = Scripted::new(&self.shared);
                if let Ok(id) =
                    self.ui
                        .open_popup(owner, w, PopupOptions::anchored(anchor).with_close(close))
                {
                    self.shared.borrow_mut().created.push(id);
                }
            }
            Op::ClosePopup(i) => {
                let roots: Vec<_> = ui.popups().map(|p| p.root).collect();
                if let Some(&r) = roots.get(i as usize % roots.len().max(1)) {
                    ui.close_popup(r);
                }
            }
            Op::CloseTopmost => {
                ui.close_topmost_popup();
            }
            Op::FocusNext(back) => {
                if back {
                    ui.focus_previous();
                } else {
                    ui.focus_next();
                }
            }
            Op::Navigate(d) => {
                let dir = [
                    NavDirection::Up,
                    NavDirection::Down,
                    NavDirection::Left,
                    NavDirection::Right,
                ][d as usize % 4];
                ui.navigate(dir);
            }
            Op::Activate => {
                ui.activate_focused();
            }
            Op::SetRoot => {
                let id = self.ui.set_root(Scripted::new(&self.shared));
                self.shared.borrow_mut().created.push(id);
            }
            Op::PointerOptions(p, v) => {
                ui.set_pointer_options(
                    PointerId(u32::from(p) % POINTERS),
                    PointerOptions {
                        drag_threshold: f32::from(v % 16),
                        search_radius: f32::from(v / 16),
                    },
                );
            }
            Op::Update => ui.update(),
        }
        Ok(())
    }
}

/// Every widget reachable from the root and the popup roots, checking parent
/// links and that nothing is reached twice (no cycles, no sharing).
fn reachable(ui: &Ui) -> HashSet<WidgetId> {
    let mut seen = HashSet::new();
    let mut stack: Vec<WidgetId> = ui.root().into_iter().collect();
    for p in ui.popups() {
        stack.push(p.root);
    }
    while let Some(id) = stack.pop() {
        assert!(seen.insert(id), "{id:?} reached twice");
        assert!(ui.contains(id), "dead {id:?} in the tree");
        for &c in ui.children(id) {
            assert_eq!(ui.parent(c), Some(id), "parent link of {c:?}");
            stack.push(c);
        }
    }
    seen
}

fn check_invariants(ui: &Ui, after_update: bool) {
    let live = reachable(ui);
    // Between a `WidgetMut` removal and the next update, a popup whose owner
    // died is closing: unlisted but not yet removed.
    assert!(
        live.len() == ui.len() || (!after_update && live.len() < ui.len()),
        "{} live widgets unreachable from the root and popups",
        ui.len() - live.len()
    );
    let usable = |id: WidgetId| ui.is_visible(id) && ui.is_enabled(id);
    for p in 0..POINTERS + 1 {
        let p = PointerId(p);
        for (what, id) in [
            ("hovered", ui.hovered(p)),
            ("captured", ui.captured(p)),
            ("pressed", ui.pressed(p)),
        ] {
            if let Some(id) = id {
                assert!(ui.contains(id), "{what} {id:?} of {p:?} is stale");
                if after_update && what != "pressed" {
                    assert!(usable(id), "{what} {id:?} of {p:?} is hidden or disabled");
                }
            }
        }
        if let Some(pr) = ui.pressed(p) {
            assert_eq!(
                ui.captured(p),
                Some(pr),
                "press of {p:?} without its capture"
            );
        }
    }
    if let Some(f) = ui.focused() {
        assert!(ui.contains(f), "focus {f:?} is stale");
        if after_update {
            assert!(usable(f), "focus {f:?} is hidden or disabled");
        }
    }
    let canvas = ui.canvas_size();
    let mut last_layer = 0;
    for p in ui.popups() {
        assert!(ui.contains(p.root), "popup root {:?} is stale", p.root);
        assert_eq!(ui.parent(p.root), None, "popup root has a parent");
        assert!(p.layer > last_layer, "popup layers must increase");
        last_layer = p.layer;
        if let Some(o) = p.owner {
            assert!(ui.contains(o), "popup owner {o:?} is stale");
        }
        if after_update {
            let r = p.rect;
            assert!(
                r.min.x >= 0.0
                    && r.min.y >= 0.0
                    && r.max.x <= canvas.width
                    && r.max.y <= canvas.height,
                "popup {r:?} outside the canvas {canvas:?}"
            );
        }
    }
    if after_update {
        for item in ui.paint_order() {
            assert!(
                ui.contains(item.id()) && ui.is_visible(item.id()),
                "painted {:?}",
                item.id()
            );
        }
    }
}

/// Decodes a script and an op sequence from `data`, runs it and checks the
/// invariants after every step.
pub fn check(data: &[u8]) {
    drive(data, 200, |ui, update| {
        check_invariants(ui, false);
        if update {
            ui.update();
            check_invariants(ui, true);
        }
    });
}

/// Runs the decoded steps; after each one calls `after_step(ui, update)`
/// (`update`: the input asks for an update now), then checks the actions.
/// At most `max_steps` steps.
/// Shared with the `damage` checker.
pub fn drive(data: &[u8], max_steps: usize, mut after_step: impl FnMut(&mut Ui, bool)) {
    // 0: `Op`s, 1: `Step`s, 2: `TextStep`s (see the markers).
    let (widened, data) = match data.split_first() {
        Some((&WIDENED, rest)) => (1, rest),
        Some((&WIDENED_TEXT, rest)) => (2, rest),
        _ => (0, data),
    };
    let mut u = Unstructured::new(data);
    let shared = SharedRef::default();
    let Ok(nscripts) = u.int_in_range(1..=6) else {
        return;
    };
    for _ in 0..nscripts {
        let Ok(script) = Script::arbitrary(&mut u) else {
            return;
        };
        shared
            .borrow_mut()
            .scripts
            .push(script.into_iter().take(6).collect());
    }
    let mut run = Run {
        ui: Ui::new(Size::new(100.0, 100.0)),
        shared: shared.clone(),
    };
    let root = run.ui.set_root(Scripted::new(&shared));
    shared.borrow_mut().created.push(root);
    for _ in 0..max_steps {
        let step = match widened {
            2 => TextStep::arbitrary(&mut u),
            1 => Step::arbitrary(&mut u).map(TextStep::Step),
            _ => Op::arbitrary(&mut u).map(|op| TextStep::Step(Step::Op(op))),
        };
        let Ok(op) = step else {
            break;
        };
        super::common::debug_input(&(op, run.ui.len()));
        let before = reachable(&run.ui);
        let created_before = shared.borrow().created.len();
        if run.apply_text_step(op, &mut u).is_err() {
            break;
        }
        let update =
            matches!(op, TextStep::Step(Step::Op(Op::Update))) || u.ratio(1, 4).unwrap_or(false);
        // The update the checker may run belongs to the step: its handlers
        // (a popup closed because its owner moved out of sight, hover under
        // a re-placed popup) may emit and then remove their widget.
        after_step(&mut run.ui, update);
        let allowed: HashSet<WidgetId> = before
            .into_iter()
            .chain(shared.borrow().created[created_before..].iter().copied())
            .collect();
        for a in run.ui.drain_actions() {
            assert!(
                allowed.contains(&a.widget),
                "{op:?}: action from {:?}, never live during the step",
                a.widget
            );
        }
    }
}
