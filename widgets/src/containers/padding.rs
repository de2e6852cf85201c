//! `Padding` and `Frame`: one child inset from the edges.

use diegetic::{BoxConstraints, InsertCtx, Insets, LayoutCtx, Size, Widget, WidgetId};

fn layout_inset(
    cx: &mut LayoutCtx<'_>,
    bc: BoxConstraints,
    insets: Insets,
) -> (Size, Option<WidgetId>) {
    let total = insets.total();
    let child = cx.children().first().copied();
    let inner = match child {
        Some(c) => {
            let s = cx.layout_child(c, bc.shrink(total));
            cx.place_child(c, insets.origin());
            s
        }
        None => Size::ZERO,
    };
    (
        bc.constrain(Size::new(inner.width + total.x, inner.height + total.y)),
        child,
    )
}

/// Insets its (first) child by fixed amounts, texels.
#[derive(Debug)]
pub struct Padding {
    insets: Insets,
    pending: Option<Box<dyn Widget>>,
}

impl Padding {
    /// Padding around `child`.
    pub fn new(insets: Insets, child: impl Widget) -> Self {
        Self {
            insets,
            pending: Some(Box::new(child)),
        }
    }

    /// Padding with no child yet (add one through the tree).
    pub fn empty(insets: Insets) -> Self {
        Self {
            insets,
            pending: None,
        }
    }

    /// The insets, texels.
    pub fn insets(&self) -> Insets {
        self.insets
    }

    /// Changes the insets (through `WidgetMut::downcast_mut`, which relays out).
    pub fn set_insets(&mut self, insets: Insets) {
        self.insets = insets;
    }
}

impl Widget for Padding {
    fn on_insert(&mut self, cx: &mut InsertCtx<'_>) {
        if let Some(w) = self.pending.take() {
            cx.add_child_boxed(w);
        }
    }

    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        layout_inset(cx, bc, self.insets).0
    }

    // Pointer-transparent (layout only): a press on it reaches what lies below.
    fn accepts_pointer(&self) -> bool {
        false
    }
}

/// Whether a [`Frame`]'s content may paint and be hit outside the frame.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Overflow {
    /// Content outside the frame's rect shows and can be hit.
    #[default]
    Visible,
    /// Content is clipped to the frame's rect (painting and hit testing).
    Clip,
}

/// Whether a [`Frame`] itself takes pointer input.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum FramePointer {
    /// The frame is pointer-transparent: hits on its empty parts fall
    /// through to what lies behind it.
    #[default]
    PassThrough,
    /// The frame takes the pointer, so nothing behind it is hit.
    Block,
}

/// A padded box with a minimum size that can clip its content
/// ([`Frame::overflow`]); the render pass draws its background and border.
/// Pointer-transparent unless [`Frame::pointer`] is [`FramePointer::Block`],
/// in which case it swallows hits behind it (a panel background).
#[derive(Debug)]
pub struct Frame {
    insets: Insets,
    min_size: Size,
    clip: bool,
    blocking: bool,
    pending: Option<Box<dyn Widget>>,
}

impl Default for Frame {
    fn default() -> Self {
        Self::new()
    }
}

impl Frame {
    /// An empty frame: no insets, no minimum size, no clipping.
    pub fn new() -> Self {
        Self {
            insets: Insets::ZERO,
            min_size: Size::ZERO,
            clip: false,
            blocking: false,
            pending: None,
        }
    }

    /// Inner padding, texels.
    pub fn padding(mut self, insets: Insets) -> Self {
        self.insets = insets;
        self
    }

    /// Minimum outer size, texels.
    pub fn min_size(mut self, size: Size) -> Self {
        self.min_size = size;
        self
    }

    /// Whether the content is clipped to the frame's rect (default
    /// [`Overflow::Visible`]).
    pub fn overflow(mut self, overflow: Overflow) -> Self {
        self.clip = overflow == Overflow::Clip;
        self
    }

    /// Whether the frame takes the pointer itself, so hits do not fall
    /// through to what is behind it (default [`FramePointer::PassThrough`]).
    pub fn pointer(mut self, pointer: FramePointer) -> Self {
        self.blocking = pointer == FramePointer::Block;
        self
    }

    /// The content.
    pub fn with_child(mut self, child: impl Widget) -> Self {
        self.pending = Some(Box::new(child));
        self
    }
}

impl Widget for Frame {
    fn on_insert(&mut self, cx: &mut InsertCtx<'_>) {
        if let Some(w) = self.pending.take() {
            cx.add_child_boxed(w);
        }
    }

    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        cx.set_clip(self.clip);
        let min = bc.constrain(self.min_size);
        let bc = BoxConstraints::new(
            Size::new(bc.min.width.max(min.width), bc.min.height.max(min.height)),
            bc.max,
        );
        layout_inset(cx, bc, self.insets).0
    }

    fn accepts_pointer(&self) -> bool {
        self.blocking
    }
}
