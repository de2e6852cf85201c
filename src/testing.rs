//! A test harness that drives a [`Ui`] like a user would: pointers to texels
//! or to widgets, clicks, drags, typing, Tab, and popping actions.
//!
//! Every input runs [`Ui::update`] afterwards, so geometry queries always see
//! the result of the input. [`Harness::render`] repaints the canvas like a
//! host frame would; [`Harness::save_png`] snapshots it. [`golden`] compares
//! a rendered canvas with a committed reference PNG. [`check_raycaster`]
//! checks a custom [`SurfaceRaycaster`](crate::SurfaceRaycaster) against the
//! contract the panel relies on.

pub mod conformance;
pub mod golden;

pub use conformance::{CheckOptions, Failure, Property, Report, check_raycaster};

use glam::Vec2;

use crate::geom::Size;
use crate::input::{
    ActionEvent, Key, KeyEvent, Modifiers, NavDirection, PointerButton, PointerId, PointerInput,
};
use crate::tree::{TreeError, WidgetId};
use crate::ui::Ui;
use crate::widget::Widget;

/// Drives a [`Ui`] in tests (see the module docs). Pointer helpers without a
/// pointer argument use [`PointerId::MOUSE`] and the primary button.
#[derive(Debug)]
pub struct Harness {
    ui: Ui,
}

impl Harness {
    /// A harness for a canvas of `canvas` texels with `root` as the base root,
    /// already updated.
    pub fn new(canvas: Size, root: impl Widget) -> Self {
        let mut ui = Ui::new(canvas);
        ui.set_root(root);
        ui.update();
        Self { ui }
    }

    /// A harness around an existing `Ui` (updated now).
    pub fn from_ui(mut ui: Ui) -> Self {
        ui.update();
        Self { ui }
    }

    /// The UI.
    pub fn ui(&self) -> &Ui {
        &self.ui
    }

    /// The UI, mutably (call [`Harness::update`] after editing it, or let the
    /// next input do it).
    pub fn ui_mut(&mut self) -> &mut Ui {
        &mut self.ui
    }

    /// Gives the UI back.
    pub fn into_ui(self) -> Ui {
        self.ui
    }

    /// Runs [`Ui::update`].
    pub fn update(&mut self) {
        self.ui.update();
    }

    /// Moves animations on by `dt` seconds ([`Ui::advance`]): a scripted
    /// clock, so a test decides exactly how much time passes.
    pub fn advance(&mut self, dt: f32) {
        self.ui.advance(dt);
    }

    /// The base root. `None` when the tree has no root.
    pub fn root(&self) -> Option<WidgetId> {
        self.ui.root()
    }

    /// The centre of a widget's rect in canvas texels.
    pub fn center_of(&self, id: WidgetId) -> Result<Vec2, TreeError> {
        self.ui
            .rect(id)
            .map(|r| r.center())
            .ok_or(TreeError::StaleId(id))
    }

    fn send(&mut self, pointer: PointerId, input: PointerInput, pos: Vec2) -> bool {
        let r = self.ui.pointer_event(pointer, input, pos);
        self.ui.update();
        r
    }

    /// Moves `pointer` to `pos` (texels).
    pub fn pointer_move(&mut self, pointer: PointerId, pos: Vec2) -> bool {
        self.send(pointer, PointerInput::Move, pos)
    }

    /// Moves `pointer` to `pos` and presses the primary button there.
    pub fn pointer_down(&mut self, pointer: PointerId, pos: Vec2) -> bool {
        self.send(pointer, PointerInput::Move, pos);
        self.send(pointer, PointerInput::Down(PointerButton::Primary), pos)
    }

    /// Moves `pointer` to `pos` and releases the primary button there.
    pub fn pointer_up(&mut self, pointer: PointerId, pos: Vec2) -> bool {
        self.send(pointer, PointerInput::Move, pos);
        self.send(pointer, PointerInput::Up(PointerButton::Primary), pos)
    }

    /// `pointer` leaves the surface.
    pub fn pointer_leave(&mut self, pointer: PointerId) -> bool {
        self.send(pointer, PointerInput::Leave, Vec2::ZERO)
    }

    /// `pointer`'s gesture is cancelled.
    pub fn pointer_cancel(&mut self, pointer: PointerId) -> bool {
        self.send(pointer, PointerInput::Cancel, Vec2::ZERO)
    }

    /// Moves `pointer` to the centre of `id`.
    pub fn hover_widget(&mut self, pointer: PointerId, id: WidgetId) -> Result<bool, TreeError> {
        let c = self.center_of(id)?;
        Ok(self.pointer_move(pointer, c))
    }

    /// Mouse move to `pos`.
    pub fn mouse_move(&mut self, pos: Vec2) -> bool {
        self.pointer_move(PointerId::MOUSE, pos)
    }

    /// Mouse press at `pos`.
    pub fn mouse_down(&mut self, pos: Vec2) -> bool {
        self.pointer_down(PointerId::MOUSE, pos)
    }

    /// Mouse release at `pos`.
    pub fn mouse_up(&mut self, pos: Vec2) -> bool {
        self.pointer_up(PointerId::MOUSE, pos)
    }

    /// Press and release `pointer` at `pos`.
    pub fn click_at_with(&mut self, pointer: PointerId, pos: Vec2) -> bool {
        let a = self.pointer_down(pointer, pos);
        let b = self.pointer_up(pointer, pos);
        a || b
    }

    /// Mouse click at `pos`.
    pub fn click_at(&mut self, pos: Vec2) -> bool {
        self.click_at_with(PointerId::MOUSE, pos)
    }

    /// Mouse click at the centre of `id`.
    pub fn click_widget(&mut self, id: WidgetId) -> Result<bool, TreeError> {
        let c = self.center_of(id)?;
        Ok(self.click_at(c))
    }

    /// Presses `pointer` at `from`, moves in `steps` equal steps to `to`, and
    /// releases there.
    pub fn drag(&mut self, pointer: PointerId, from: Vec2, to: Vec2, steps: u32) {
        self.pointer_down(pointer, from);
        let steps = steps.max(1);
        for i in 1..=steps {
            let t = i as f32 / steps as f32;
            self.pointer_move(pointer, from.lerp(to, t));
        }
        self.pointer_up(pointer, to);
    }

    /// Mouse scroll by `delta` texels at `pos`.
    pub fn scroll_at(&mut self, pos: Vec2, delta: Vec2) -> bool {
        self.send(PointerId::MOUSE, PointerInput::Move, pos);
        self.send(PointerId::MOUSE, PointerInput::Scroll(delta), pos)
    }

    /// Press and release a key without modifiers.
    pub fn key(&mut self, key: Key) -> bool {
        self.key_with(key, Modifiers::NONE)
    }

    /// Press and release a key with modifiers; returns whether the press was handled.
    pub fn key_with(&mut self, key: Key, modifiers: Modifiers) -> bool {
        let r = self
            .ui
            .key_event(KeyEvent::press(key).with_modifiers(modifiers));
        self.ui
            .key_event(KeyEvent::release(key).with_modifiers(modifiers));
        self.ui.update();
        r
    }

    /// Types text into the focused widget.
    pub fn type_text(&mut self, text: &str) -> bool {
        let r = self.ui.text_event(text);
        self.ui.update();
        r
    }

    /// Tab.
    pub fn tab(&mut self) -> bool {
        self.key(Key::Tab)
    }

    /// Shift+Tab.
    pub fn shift_tab(&mut self) -> bool {
        self.key_with(Key::Tab, Modifiers::SHIFT)
    }

    /// Gamepad / d-pad navigation.
    pub fn navigate(&mut self, direction: NavDirection) -> bool {
        let r = self.ui.navigate(direction);
        self.ui.update();
        r
    }

    /// The focused widget.
    pub fn focused(&self) -> Option<WidgetId> {
        self.ui.focused()
    }

    /// Renders a frame ([`Ui::render`]) and returns its damage rects (texels).
    pub fn render(&mut self) -> Vec<crate::render::PixelRect> {
        self.ui.render().to_vec()
    }

    /// The canvas as of the last [`Harness::render`].
    pub fn canvas(&self) -> &crate::render::Canvas {
        self.ui.canvas()
    }

    /// Renders a frame and writes the canvas as a straight-alpha RGBA PNG.
    pub fn save_png(
        &mut self,
        path: impl AsRef<std::path::Path>,
    ) -> Result<(), crate::render::RenderError> {
        self.ui.render();
        self.ui.canvas().save_png(path)
    }

    /// The oldest queued action.
    pub fn pop_action(&mut self) -> Option<ActionEvent> {
        self.ui.pop_action()
    }

    /// All queued actions, oldest first.
    pub fn take_actions(&mut self) -> Vec<ActionEvent> {
        self.ui.drain_actions().collect()
    }
}
