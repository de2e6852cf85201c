//! `ScrollView`: a clipped viewport over one content widget, scrolled by the
//! wheel, by dragging the content, by draggable scrollbars, and automatically
//! to keep a focused descendant (or a revealed rect) in view.
//!
//! The scrollbars are child widgets placed after the content, so they are
//! painted above it and hit first; the view moves them against its own scroll
//! offset at every layout so they stay put while the content moves.

use std::sync::Arc;

mod bar;

use diegetic::accesskit;
use diegetic::glam::Vec2;
use diegetic::{
    AccessCtx, AnimCtx, BoxConstraints, Color, EventCtx, InsertCtx, LayoutCtx, PaintCtx,
    PointerEvent, PointerEventKind, PointerId, Rect, Size, StatusChange, Widget, WidgetId,
};

use crate::Theme;
use bar::{ScrollThumb, ScrollTrack};

/// Thickness of a scrollbar, texels.
pub const SCROLLBAR_WIDTH: f32 = 6.0;
/// Space between a scrollbar and the view's edges, texels.
const BAR_MARGIN: f32 = 2.0;
/// Room a scrollbar takes from the content: bar plus margins, texels.
pub const SCROLLBAR_GUTTER: f32 = SCROLLBAR_WIDTH + 2.0 * BAR_MARGIN;
/// Shortest scrollbar thumb, texels (so it stays grabbable on long content).
const MIN_THUMB: f32 = 18.0;
/// How far (texels) a press must travel before it becomes a content drag.
/// At least the core's default click threshold, so a click on a child still
/// clicks. Past it the view takes the pointer's capture: the child that was
/// pressed hears `Cancel` and activates nothing on release.
pub const DRAG_SCROLL_THRESHOLD: f32 = 6.0;
/// How long [`ScrollView::scroll_to`] glides with
/// [`Motion::Animated`](diegetic::Motion::Animated), seconds.
pub const GLIDE_SECONDS: f32 = 0.2;

/// A scroll on its way from one offset to another (texels).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Glide {
    from: Vec2,
    to: Vec2,
    elapsed: f32,
}

/// Ease-out cubic: fast start, soft landing.
fn ease_out(t: f32) -> f32 {
    let u = 1.0 - t.clamp(0.0, 1.0);
    1.0 - u * u * u
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Drag {
    None,
    /// Dragging the thumb of `axis` (0 = x, 1 = y); `grab` is the pointer's
    /// distance from the thumb start along the axis, texels.
    Thumb {
        pointer: PointerId,
        axis: usize,
        grab: f32,
    },
    /// Dragging the content: the offset follows the pointer from `start_pos`.
    Content {
        pointer: PointerId,
        start_pos: Vec2,
        start_offset: Vec2,
    },
}

/// The directions a [`ScrollView`] scrolls in.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum ScrollAxes {
    /// Up and down only (the default): content as wide as the view.
    #[default]
    Vertical,
    /// Left and right only.
    Horizontal,
    /// Both directions.
    Both,
    /// Neither: the view only clips its content.
    Neither,
}

impl ScrollAxes {
    /// `[horizontal, vertical]`.
    fn flags(self) -> [bool; 2] {
        match self {
            Self::Vertical => [false, true],
            Self::Horizontal => [true, false],
            Self::Both => [true, true],
            Self::Neither => [false, false],
        }
    }
}

/// The children the view adds next to the content.
#[derive(Clone, Copy, Debug, Default)]
struct Bars {
    track: [Option<WidgetId>; 2],
    thumb: [Option<WidgetId>; 2],
}

/// A scrolling viewport (see the module docs). Vertical by default; choose
/// the directions with [`ScrollView::with_axes`].
///
/// Units: offsets and sizes are texels; the offset is how far the content is
/// moved up / left (0 = content top-left at the view's top-left).
#[derive(Debug)]
pub struct ScrollView {
    theme: Arc<Theme>,
    axes: [bool; 2],
    pending: Option<Box<dyn Widget>>,
    content: Option<WidgetId>,
    bars: Bars,
    /// Offset set by `jump_to` or a glide step, applied at the next layout.
    /// The current offset lives in the tree only (`cx.scroll_offset()`,
    /// `Ui::scroll_offset`), where the compose pass reads it.
    jump: Option<Vec2>,
    content_size: Size,
    viewport: Size,
    overflow: [bool; 2],
    reveal: Option<Rect>,
    drag: Drag,
    /// Offset asked for by `scroll_to`, taken up at the next layout.
    target: Option<Vec2>,
    glide: Option<Glide>,
    /// Filled under the content (`with_background`).
    background: Option<Color>,
}

impl ScrollView {
    /// A vertically scrolling view over `content`, in the default theme.
    pub fn new(content: impl Widget) -> Self {
        Self {
            theme: Theme::shared_default(),
            axes: ScrollAxes::Vertical.flags(),
            pending: Some(Box::new(content)),
            content: None,
            bars: Bars::default(),
            jump: None,
            content_size: Size::ZERO,
            viewport: Size::ZERO,
            overflow: [false, false],
            reveal: None,
            drag: Drag::None,
            target: None,
            glide: None,
            background: None,
        }
    }

    /// Builder: the theme (scrollbar colours).
    /// A [`Theme`], or an `Arc<Theme>` shared with other widgets.
    pub fn with_theme(mut self, theme: impl Into<Arc<Theme>>) -> Self {
        let theme = theme.into();
        self.theme = theme;
        self
    }

    /// Builder: the directions it scrolls in (default
    /// [`ScrollAxes::Vertical`]); content may be wider than the view along a
    /// horizontal axis, taller along a vertical one.
    pub fn with_axes(mut self, axes: ScrollAxes) -> Self {
        self.axes = axes.flags();
        self
    }

    /// Builder: fill the view with `color` under its content (default: none,
    /// what lies behind the view shows through). With an opaque colour a
    /// scroll by whole texels moves the pixels already drawn and repaints
    /// only the strip that came into view and the scrollbars
    /// ([`Widget::scrolls_by_copy`]).
    pub fn with_background(mut self, color: Color) -> Self {
        self.background = Some(color);
        self
    }

    /// Builder: bring `rect` (content texels) into view at the first layout.
    pub fn with_reveal(mut self, rect: Rect) -> Self {
        self.reveal = Some(rect);
        self
    }

    /// The content widget (after insertion).
    pub fn content(&self) -> Option<WidgetId> {
        self.content
    }

    /// The largest offset per axis (content size minus viewport, ≥ 0), texels.
    pub fn max_offset(&self) -> Vec2 {
        Vec2::new(
            (self.content_size.width - self.viewport.width).max(0.0),
            (self.content_size.height - self.viewport.height).max(0.0),
        )
    }

    /// The content's size from the last layout, texels.
    pub fn content_size(&self) -> Size {
        self.content_size
    }

    /// The visible part of the view (its size minus scrollbar gutters), texels.
    pub fn viewport_size(&self) -> Size {
        self.viewport
    }

    /// The scrollbar thumb widget of the vertical bar (for tests and styling).
    pub fn vertical_thumb(&self) -> Option<WidgetId> {
        self.bars.thumb[1]
    }

    /// The scrollbar thumb widget of the horizontal bar.
    pub fn horizontal_thumb(&self) -> Option<WidgetId> {
        self.bars.thumb[0]
    }

    /// Scrolls to `offset` texels (clamped) from the next layout on: with
    /// [`Motion::Animated`](diegetic::Motion::Animated) it glides there
    /// (eased, [`GLIDE_SECONDS`]), otherwise it jumps. Use through
    /// `WidgetMut::downcast_mut`, which schedules that layout. Wheel, drag
    /// and focus scrolling stay immediate and stop a glide.
    pub fn scroll_to(&mut self, offset: Vec2) {
        if offset.is_finite() {
            self.target = Some(offset);
        }
    }

    /// Scrolls to `offset` texels (clamped at the next layout) at once,
    /// whatever the motion setting. Use through `WidgetMut::downcast_mut`.
    pub fn jump_to(&mut self, offset: Vec2) {
        if offset.is_finite() {
            self.jump = Some(offset);
            self.target = None;
            self.glide = None;
        }
    }

    /// Whether a [`ScrollView::scroll_to`] glide is under way.
    pub fn is_gliding(&self) -> bool {
        self.glide.is_some()
    }

    /// Scrolls the least needed to show `rect` (content texels) at the next
    /// layout. Use through `WidgetMut::downcast_mut`.
    pub fn reveal(&mut self, rect: Rect) {
        if rect.min.is_finite() && rect.max.is_finite() {
            self.reveal = Some(rect);
        }
    }

    fn clamp(&self, offset: Vec2) -> Vec2 {
        let max = self.max_offset();
        let mut o = offset.clamp(Vec2::ZERO, max);
        for a in 0..2 {
            if !self.axes[a] {
                o[a] = 0.0;
            }
        }
        o
    }

    fn revealed(&self, offset: Vec2, rect: Rect) -> Vec2 {
        let mut o = offset;
        let vp = self.viewport.to_vec2();
        for a in 0..2 {
            if rect.max[a] > o[a] + vp[a] {
                o[a] = rect.max[a] - vp[a];
            }
            if rect.min[a] < o[a] {
                o[a] = rect.min[a];
            }
        }
        o
    }

    /// Scrolls now (from an event handler): offset, then bars re-placed.
    fn apply_offset(&mut self, cx: &mut EventCtx<'_>, offset: Vec2) -> bool {
        self.glide = None;
        let o = self.clamp(offset);
        if o == cx.scroll_offset() {
            return false;
        }
        cx.set_scroll_offset(o);
        cx.request_layout();
        cx.request_accessibility();
        true
    }

    /// The track rect of `axis`, texels relative to the view's top-left.
    fn track_rect(&self, axis: usize, size: Size) -> Rect {
        let other = self.overflow[1 - axis];
        let corner = if other { SCROLLBAR_GUTTER } else { 0.0 };
        if axis == 1 {
            Rect::new(
                size.width - SCROLLBAR_GUTTER + BAR_MARGIN,
                BAR_MARGIN,
                SCROLLBAR_WIDTH,
                (size.height - 2.0 * BAR_MARGIN - corner).max(0.0),
            )
        } else {
            Rect::new(
                BAR_MARGIN,
                size.height - SCROLLBAR_GUTTER + BAR_MARGIN,
                (size.width - 2.0 * BAR_MARGIN - corner).max(0.0),
                SCROLLBAR_WIDTH,
            )
        }
    }

    /// The thumb's length and start along `axis`, texels relative to the view.
    /// For a view of `size` scrolled to `offset`.
    fn thumb_span(&self, axis: usize, size: Size, offset: Vec2) -> (f32, f32) {
        let track = self.track_rect(axis, size);
        let len = track.size().to_vec2()[axis];
        let content = self.content_size.to_vec2()[axis].max(1.0);
        let view = self.viewport.to_vec2()[axis];
        let thumb = (len * view / content).clamp(MIN_THUMB.min(len), len);
        let max = self.max_offset()[axis];
        let t = if max > 0.0 { offset[axis] / max } else { 0.0 };
        (thumb, track.min[axis] + (len - thumb) * t)
    }

    fn thumb_rect(&self, axis: usize, size: Size, offset: Vec2) -> Rect {
        let track = self.track_rect(axis, size);
        let (len, start) = self.thumb_span(axis, size, offset);
        let mut r = track;
        r.min[axis] = start;
        r.max[axis] = start + len;
        r
    }

    /// Offset along `axis` that puts the thumb start at `thumb_start` (texels
    /// relative to the view).
    fn offset_for_thumb(&self, axis: usize, size: Size, thumb_start: f32) -> f32 {
        let track = self.track_rect(axis, size);
        let len = track.size().to_vec2()[axis];
        // The thumb's length does not depend on the offset.
        let (thumb, _) = self.thumb_span(axis, size, Vec2::ZERO);
        let room = len - thumb;
        if room <= 0.0 {
            return 0.0;
        }
        ((thumb_start - track.min[axis]) / room).clamp(0.0, 1.0) * self.max_offset()[axis]
    }

    fn layout_content(&mut self, cx: &mut LayoutCtx<'_>, avail: Size) -> Size {
        let Some(c) = self.content else {
            return Size::ZERO;
        };
        let max = Size::new(
            if self.axes[0] {
                f32::INFINITY
            } else {
                avail.width
            },
            if self.axes[1] {
                f32::INFINITY
            } else {
                avail.height
            },
        );
        let min = Size::new(
            if avail.width.is_finite() {
                avail.width
            } else {
                0.0
            },
            0.0,
        );
        cx.layout_child(c, BoxConstraints::new(min, max))
    }
}

impl Widget for ScrollView {
    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        if let Some(color) = self.background {
            let r = cx.rect();
            cx.painter().fill_rect(r, color);
        }
    }

    fn scrolls_by_copy(&self) -> bool {
        // The fill is all it paints; opaque, it hides whatever is behind.
        self.background.is_some_and(|c| c.a == 255)
    }

    fn opaque_rect(&self, rect: Rect) -> Option<Rect> {
        self.scrolls_by_copy().then_some(rect)
    }

    fn on_insert(&mut self, cx: &mut InsertCtx<'_>) {
        if let Some(w) = self.pending.take() {
            self.content = Some(cx.add_child_boxed(w));
        }
        for a in 0..2 {
            if self.axes[a] {
                self.bars.track[a] = Some(cx.add_child(ScrollTrack::new(&self.theme)));
                self.bars.thumb[a] = Some(cx.add_child(ScrollThumb::new(&self.theme)));
            }
        }
    }

    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        cx.set_clip(true);
        let pick = |max: f32, c: f32| if max.is_finite() { max } else { c };
        let gutter = |on: bool| if on { SCROLLBAR_GUTTER } else { 0.0 };
        // Gutters only when there is something to scroll. Start from the
        // last layout's: a scroll or a relayout of an unchanged view then
        // lays the content out once, under the constraints its cache holds
        // (and the pixels it drew can stay). A vertical bar narrows the
        // content, which may then need a horizontal one (and the other way
        // round): a few rounds at most.
        let mut over = self.overflow;
        let mut content;
        let mut size;
        let mut viewport;
        let mut rounds = 0;
        loop {
            let avail = Size::new(
                (bc.max.width - gutter(over[1])).max(0.0),
                (bc.max.height - gutter(over[0])).max(0.0),
            );
            content = self.layout_content(cx, avail);
            size = bc.constrain(Size::new(
                pick(bc.max.width, content.width),
                pick(bc.max.height, content.height),
            ));
            viewport = Size::new(
                (size.width - gutter(over[1])).max(0.0),
                (size.height - gutter(over[0])).max(0.0),
            );
            let now = [
                self.axes[0] && content.width > viewport.width + 0.5,
                self.axes[1] && content.height > viewport.height + 0.5,
            ];
            rounds += 1;
            if now == over || rounds == 3 {
                break;
            }
            over = now;
        }
        self.overflow = over;
        self.viewport = viewport;
        self.content_size = content;
        let current = cx.scroll_offset();
        let mut offset = self.jump.take().unwrap_or(current);
        if let Some(t) = self.target.take() {
            if cx.motion().is_animated() {
                let to = self.clamp(t);
                if to != current {
                    if self.glide.is_none() {
                        cx.request_anim_frame();
                    }
                    self.glide = Some(Glide {
                        from: current,
                        to,
                        elapsed: 0.0,
                    });
                }
            } else {
                self.glide = None;
                offset = t;
            }
        }
        if let Some(r) = self.reveal.take() {
            offset = self.revealed(offset, r);
        }
        let offset = self.clamp(offset);
        cx.set_scroll_offset(offset);
        if let Some(c) = self.content {
            cx.place_child(c, Vec2::ZERO);
        }
        for a in 0..2 {
            let (track, thumb) = if self.overflow[a] {
                (self.track_rect(a, size), self.thumb_rect(a, size, offset))
            } else {
                (Rect::ZERO, Rect::ZERO)
            };
            for (id, r) in [(self.bars.track[a], track), (self.bars.thumb[a], thumb)] {
                if let Some(id) = id {
                    cx.layout_child(id, BoxConstraints::tight(r.size()));
                    cx.place_child(id, offset + r.min);
                }
            }
        }
        size
    }

    fn on_pointer(&mut self, cx: &mut EventCtx<'_>, event: &PointerEvent) {
        let size = cx.size();
        let local = event.local;
        let offset = cx.scroll_offset();
        match event.kind {
            PointerEventKind::Scroll(delta) if self.apply_offset(cx, offset + delta) => {
                cx.set_handled();
            }
            PointerEventKind::Down(_) => {
                for a in 0..2 {
                    if !self.overflow[a] {
                        continue;
                    }
                    let thumb = self.thumb_rect(a, size, offset);
                    if thumb.contains(local) {
                        self.drag = Drag::Thumb {
                            pointer: event.pointer,
                            axis: a,
                            grab: local[a] - thumb.min[a],
                        };
                        cx.set_handled();
                        return;
                    }
                    if self.track_rect(a, size).contains(local) {
                        // A press on the track pages towards the pointer.
                        let mut o = offset;
                        let page = self.viewport.to_vec2()[a] * 0.9;
                        o[a] += if local[a] < thumb.min[a] { -page } else { page };
                        self.apply_offset(cx, o);
                        cx.set_handled();
                        return;
                    }
                }
            }
            PointerEventKind::Move => match self.drag {
                Drag::Thumb {
                    pointer,
                    axis,
                    grab,
                } if pointer == event.pointer => {
                    if cx.press_origin().is_none() {
                        self.drag = Drag::None;
                        return;
                    }
                    let mut o = offset;
                    o[axis] = self.offset_for_thumb(axis, size, local[axis] - grab);
                    self.apply_offset(cx, o);
                    cx.set_handled();
                }
                Drag::Content {
                    pointer,
                    start_pos,
                    start_offset,
                } if pointer == event.pointer => {
                    if cx.press_origin().is_none() {
                        self.drag = Drag::None;
                        return;
                    }
                    self.apply_offset(cx, start_offset - (event.position - start_pos));
                    cx.set_handled();
                }
                Drag::None => {
                    let Some(origin) = cx.press_origin() else {
                        return;
                    };
                    let scrollable = self.overflow[0] || self.overflow[1];
                    if scrollable
                        && cx.rect().contains(origin)
                        && event.position.distance(origin) > DRAG_SCROLL_THRESHOLD
                    {
                        self.drag = Drag::Content {
                            pointer: event.pointer,
                            start_pos: event.position,
                            start_offset: offset,
                        };
                        // The gesture is a scroll now, not a press on the
                        // child under the finger: taking the capture sends
                        // that child `Cancel`, so a button or checkbox that
                        // activates on release inside drops its press.
                        cx.capture_pointer();
                        cx.set_handled();
                    }
                }
                _ => {}
            },
            PointerEventKind::Up(_) | PointerEventKind::Cancel => {
                let mine = match self.drag {
                    Drag::Thumb { pointer, .. } | Drag::Content { pointer, .. } => {
                        pointer == event.pointer
                    }
                    Drag::None => false,
                };
                if mine {
                    self.drag = Drag::None;
                    cx.set_handled();
                }
            }
            _ => {}
        }
    }

    fn on_anim_frame(&mut self, cx: &mut AnimCtx<'_>, dt: f32) {
        let Some(mut g) = self.glide else { return };
        g.elapsed += dt;
        let done = !cx.motion().is_animated() || g.elapsed >= GLIDE_SECONDS;
        self.jump = Some(if done {
            g.to
        } else {
            g.from.lerp(g.to, ease_out(g.elapsed / GLIDE_SECONDS))
        });
        self.glide = if done { None } else { Some(g) };
        // Layout clamps the offset, applies it and moves the bars.
        cx.request_layout();
        cx.request_accessibility();
        if !done {
            cx.request_anim_frame();
        }
    }

    fn on_status(&mut self, cx: &mut EventCtx<'_>, status: &StatusChange) {
        if let StatusChange::DescendantFocused(id) = *status {
            let is_bar = self.bars.thumb.contains(&Some(id)) || self.bars.track.contains(&Some(id));
            if let Some(r) = cx.widget_rect(id)
                && !is_bar
            {
                let offset = cx.scroll_offset();
                let content_rect = r.translate(offset - cx.rect().min);
                let o = self.revealed(offset, content_rect);
                self.apply_offset(cx, o);
            }
        }
    }

    fn accepts_pointer(&self) -> bool {
        // Wheel and drags over empty parts of the content land here.
        true
    }

    fn accessibility_role(&self) -> accesskit::Role {
        accesskit::Role::ScrollView
    }

    fn accessibility(&mut self, cx: &mut AccessCtx<'_>, node: &mut accesskit::Node) {
        let max = self.max_offset();
        let offset = cx.scroll_offset();
        if self.axes[1] {
            node.set_scroll_y(f64::from(offset.y));
            node.set_scroll_y_min(0.0);
            node.set_scroll_y_max(f64::from(max.y));
        }
        if self.axes[0] {
            node.set_scroll_x(f64::from(offset.x));
            node.set_scroll_x_min(0.0);
            node.set_scroll_x_max(f64::from(max.x));
        }
    }

    // Reveals a descendant the way focusing it would (DescendantFocused).
    fn on_access_action(&mut self, cx: &mut EventCtx<'_>, action: &diegetic::AccessAction) {
        if let diegetic::AccessAction::ScrollIntoView { rect } = action {
            let offset = cx.scroll_offset();
            let content_rect = rect.translate(offset - cx.rect().min);
            let o = self.revealed(offset, content_rect);
            if self.apply_offset(cx, o) {
                cx.set_handled();
            }
        }
    }
}
