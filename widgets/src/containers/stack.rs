//! `Stack`: children overlaid on each other, later children in front.

use diegetic::glam::Vec2;
use diegetic::{BoxConstraints, InsertCtx, LayoutCtx, Size, Widget};

/// Where a child sits inside a larger box: fractions of the free space,
/// `(0, 0)` top-left, `(0.5, 0.5)` centre, `(1, 1)` bottom-right.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Alignment {
    /// Horizontal fraction of the free space to the left of the child.
    pub x: f32,
    /// Vertical fraction of the free space above the child.
    pub y: f32,
}

impl Alignment {
    /// Top-left corner.
    pub const TOP_LEFT: Self = Self { x: 0.0, y: 0.0 };
    /// Top edge, centred.
    pub const TOP: Self = Self { x: 0.5, y: 0.0 };
    /// Centre.
    pub const CENTER: Self = Self { x: 0.5, y: 0.5 };
    /// Bottom-right corner.
    pub const BOTTOM_RIGHT: Self = Self { x: 1.0, y: 1.0 };

    /// The offset of a `child` box aligned inside `outer`, texels.
    pub fn offset(&self, outer: Size, child: Size) -> Vec2 {
        let fx = if self.x.is_finite() {
            self.x.clamp(0.0, 1.0)
        } else {
            0.0
        };
        let fy = if self.y.is_finite() {
            self.y.clamp(0.0, 1.0)
        } else {
            0.0
        };
        Vec2::new(
            (outer.width - child.width).max(0.0) * fx,
            (outer.height - child.height).max(0.0) * fy,
        )
    }
}

/// How big a [`Stack`] is.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum StackSizing {
    /// The size of its largest child (within the constraints).
    #[default]
    FitChildren,
    /// All the bounded room it is offered.
    Expand,
}

/// Overlays its children (tree order = back to front); sized to the largest
/// child, or to all available room with [`Stack::sizing`].
#[derive(Debug)]
pub struct Stack {
    alignment: Alignment,
    expand: bool,
    pending: Vec<Box<dyn Widget>>,
}

impl Default for Stack {
    fn default() -> Self {
        Self::new()
    }
}

impl Stack {
    /// An empty stack aligning children top-left.
    pub fn new() -> Self {
        Self {
            alignment: Alignment::TOP_LEFT,
            expand: false,
            pending: Vec::new(),
        }
    }

    /// Where children are placed inside the stack.
    pub fn alignment(mut self, a: Alignment) -> Self {
        self.alignment = a;
        self
    }

    /// How big the stack is: the largest child's size (the default) or all
    /// the bounded room it is offered.
    pub fn sizing(mut self, sizing: StackSizing) -> Self {
        self.expand = sizing == StackSizing::Expand;
        self
    }

    /// Adds a child (in front of the previous ones).
    pub fn with_child(mut self, child: impl Widget) -> Self {
        self.pending.push(Box::new(child));
        self
    }
}

impl Widget for Stack {
    fn on_insert(&mut self, cx: &mut InsertCtx<'_>) {
        for w in std::mem::take(&mut self.pending) {
            cx.add_child_boxed(w);
        }
    }

    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        let children = cx.children();
        let loose = bc.loosen();
        let mut size = bc.min;
        for &c in &children {
            let s = cx.layout_child(c, loose);
            size = Size::new(size.width.max(s.width), size.height.max(s.height));
        }
        if self.expand {
            if bc.is_width_bounded() {
                size.width = bc.max.width;
            }
            if bc.is_height_bounded() {
                size.height = bc.max.height;
            }
        }
        let size = bc.constrain(size);
        for &c in &children {
            let off = self.alignment.offset(size, cx.child_size(c));
            cx.place_child(c, off);
        }
        size
    }

    // Pointer-transparent (layout only): a press on it reaches what lies below.
    fn accepts_pointer(&self) -> bool {
        false
    }
}
