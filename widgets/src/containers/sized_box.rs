//! `SizedBox`: a fixed-size box, empty or around one child.

use diegetic::{BoxConstraints, InsertCtx, LayoutCtx, Size, Widget};

/// Forces a width and/or height (texels, within the parent's constraints);
/// an axis left `None` takes the child's size (0 without a child).
#[derive(Debug)]
pub struct SizedBox {
    width: Option<f32>,
    height: Option<f32>,
    pending: Option<Box<dyn Widget>>,
}

impl SizedBox {
    /// A `width × height` box.
    pub fn new(width: f32, height: f32) -> Self {
        Self {
            width: Some(width),
            height: Some(height),
            pending: None,
        }
    }

    /// A box fixed in width only.
    pub fn width(width: f32) -> Self {
        Self {
            width: Some(width),
            height: None,
            pending: None,
        }
    }

    /// A box fixed in height only.
    pub fn height(height: f32) -> Self {
        Self {
            width: None,
            height: Some(height),
            pending: None,
        }
    }

    /// The content, laid out with the box's size as tight constraints.
    pub fn with_child(mut self, child: impl Widget) -> Self {
        self.pending = Some(Box::new(child));
        self
    }

    /// Changes the size (through `WidgetMut::downcast_mut`, which relays out).
    pub fn set_size(&mut self, width: Option<f32>, height: Option<f32>) {
        self.width = width;
        self.height = height;
    }
}

impl Widget for SizedBox {
    fn on_insert(&mut self, cx: &mut InsertCtx<'_>) {
        if let Some(w) = self.pending.take() {
            cx.add_child_boxed(w);
        }
    }

    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        // Non-finite or negative requests count as 0; the parent's bounds win.
        let fixed = |v: Option<f32>, lo: f32, hi: f32| {
            v.map(|v| if v.is_finite() { v.max(0.0) } else { 0.0 }.max(lo).min(hi))
        };
        let w = fixed(self.width, bc.min.width, bc.max.width);
        let h = fixed(self.height, bc.min.height, bc.max.height);
        let child_bc = BoxConstraints::new(
            Size::new(w.unwrap_or(bc.min.width), h.unwrap_or(bc.min.height)),
            Size::new(w.unwrap_or(bc.max.width), h.unwrap_or(bc.max.height)),
        );
        let child = match cx.children().first().copied() {
            Some(c) => cx.layout_child(c, child_bc),
            None => Size::ZERO,
        };
        bc.constrain(Size::new(
            w.unwrap_or(child.width),
            h.unwrap_or(child.height),
        ))
    }

    // Pointer-transparent (layout only): a press on it reaches what lies below.
    fn accepts_pointer(&self) -> bool {
        false
    }
}
