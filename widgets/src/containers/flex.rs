//! `Column` and `Row`: children in a line with gap, padding, main / cross
//! alignment and flex factors.

use diegetic::glam::Vec2;
use diegetic::{BoxConstraints, InsertCtx, Insets, LayoutCtx, Size, Widget, WidgetId};

/// How children are distributed along the main axis when there is spare room.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum MainAxisAlignment {
    /// Packed at the start.
    #[default]
    Start,
    /// Packed in the middle.
    Center,
    /// Packed at the end.
    End,
    /// First at the start, last at the end, equal space between.
    SpaceBetween,
    /// Equal space around each child (half-size at the ends).
    SpaceAround,
    /// Equal space between children and at both ends.
    SpaceEvenly,
}

/// How children are placed across the main axis.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum CrossAxisAlignment {
    /// At the start (left of a column, top of a row).
    #[default]
    Start,
    /// Centred.
    Center,
    /// At the end.
    End,
    /// Stretched to the container's cross size (when it is bounded).
    Stretch,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Axis {
    Horizontal,
    Vertical,
}

impl Axis {
    fn main(self, s: Size) -> f32 {
        match self {
            Self::Horizontal => s.width,
            Self::Vertical => s.height,
        }
    }
    fn cross(self, s: Size) -> f32 {
        match self {
            Self::Horizontal => s.height,
            Self::Vertical => s.width,
        }
    }
    fn size(self, main: f32, cross: f32) -> Size {
        match self {
            Self::Horizontal => Size::new(main, cross),
            Self::Vertical => Size::new(cross, main),
        }
    }
    fn point(self, main: f32, cross: f32) -> Vec2 {
        match self {
            Self::Horizontal => Vec2::new(main, cross),
            Self::Vertical => Vec2::new(cross, main),
        }
    }
}

/// The shared line layout behind [`Column`] and [`Row`].
#[derive(Debug)]
struct Flex {
    axis: Axis,
    gap: f32,
    padding: Insets,
    main_align: MainAxisAlignment,
    cross_align: CrossAxisAlignment,
    /// Flex factors by child; children not listed have factor 0 (natural size).
    flex: Vec<(WidgetId, f32)>,
    pending: Vec<(Box<dyn Widget>, f32)>,
}

impl Flex {
    fn new(axis: Axis) -> Self {
        Self {
            axis,
            gap: 0.0,
            padding: Insets::ZERO,
            main_align: MainAxisAlignment::Start,
            cross_align: CrossAxisAlignment::Start,
            flex: Vec::new(),
            pending: Vec::new(),
        }
    }

    fn flex_of(&self, child: WidgetId) -> f32 {
        self.flex
            .iter()
            .find(|(id, _)| *id == child)
            .map_or(0.0, |(_, f)| *f)
    }

    fn set_flex(&mut self, child: WidgetId, flex: f32) {
        let flex = if flex.is_finite() { flex.max(0.0) } else { 0.0 };
        match self.flex.iter_mut().find(|(id, _)| *id == child) {
            Some(e) => e.1 = flex,
            None => self.flex.push((child, flex)),
        }
    }

    fn on_insert(&mut self, cx: &mut InsertCtx<'_>) {
        for (w, f) in std::mem::take(&mut self.pending) {
            let id = cx.add_child_boxed(w);
            if f > 0.0 {
                self.set_flex(id, f);
            }
        }
    }

    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        let ax = self.axis;
        let children = cx.children();
        // Forget factors of children that are gone.
        self.flex.retain(|(id, _)| children.contains(id));
        let inner = bc.shrink(self.padding.total());
        let max_main = ax.main(inner.max);
        let max_cross = ax.cross(inner.max);
        let min_main = ax.main(inner.min);
        let min_cross = ax.cross(inner.min);
        let gap = self.gap.max(0.0);
        let gaps = gap * children.len().saturating_sub(1) as f32;
        let stretch = self.cross_align == CrossAxisAlignment::Stretch && max_cross.is_finite();
        let cross_bc = |main_min: f32, main_max: f32| {
            let (cmin, cmax) = if stretch {
                (max_cross, max_cross)
            } else {
                (0.0, max_cross)
            };
            BoxConstraints::new(ax.size(main_min, cmin), ax.size(main_max, cmax))
        };

        let mut used = gaps;
        let mut total_flex = 0.0;
        let mut cross_size: f32 = 0.0;
        for &c in &children {
            let f = self.flex_of(c);
            if f > 0.0 && max_main.is_finite() {
                total_flex += f;
                continue;
            }
            let s = cx.layout_child(c, cross_bc(0.0, f32::INFINITY));
            used += ax.main(s);
            cross_size = cross_size.max(ax.cross(s));
        }
        let remaining = (max_main - used).max(0.0);
        let mut flex_used = 0.0;
        if total_flex > 0.0 {
            for &c in &children {
                let f = self.flex_of(c);
                if f > 0.0 {
                    let share = remaining * f / total_flex;
                    let s = cx.layout_child(c, cross_bc(share, share));
                    flex_used += ax.main(s);
                    cross_size = cross_size.max(ax.cross(s));
                }
            }
        }
        let content = used + flex_used;
        let main_size = if total_flex > 0.0 {
            max_main
        } else {
            content.max(min_main).min(max_main)
        };
        let cross_size = if stretch {
            max_cross
        } else {
            cross_size.max(min_cross).min(max_cross)
        };

        let extra = (main_size - content).max(0.0);
        let n = children.len() as f32;
        let (mut pos, between) = match self.main_align {
            MainAxisAlignment::Start => (0.0, 0.0),
            MainAxisAlignment::Center => (extra / 2.0, 0.0),
            MainAxisAlignment::End => (extra, 0.0),
            MainAxisAlignment::SpaceBetween if n > 1.0 => (0.0, extra / (n - 1.0)),
            MainAxisAlignment::SpaceBetween => (0.0, 0.0),
            MainAxisAlignment::SpaceAround if n > 0.0 => (extra / n / 2.0, extra / n),
            MainAxisAlignment::SpaceEvenly if n > 0.0 => (extra / (n + 1.0), extra / (n + 1.0)),
            MainAxisAlignment::SpaceAround | MainAxisAlignment::SpaceEvenly => (0.0, 0.0),
        };
        for &c in &children {
            let s = cx.child_size(c);
            let free = (cross_size - ax.cross(s)).max(0.0);
            let cross = match self.cross_align {
                CrossAxisAlignment::Start | CrossAxisAlignment::Stretch => 0.0,
                CrossAxisAlignment::Center => free / 2.0,
                CrossAxisAlignment::End => free,
            };
            cx.place_child(c, ax.point(pos, cross) + self.padding.origin());
            pos += ax.main(s) + gap + between;
        }
        let total = self.padding.total();
        let s = ax.size(main_size, cross_size);
        bc.constrain(Size::new(s.width + total.x, s.height + total.y))
    }
}

macro_rules! line_container {
    ($(#[$doc:meta])* $name:ident, $axis:expr) => {
        $(#[$doc])*
        #[derive(Debug)]
        pub struct $name {
            flex: Flex,
        }

        impl Default for $name {
            fn default() -> Self {
                Self::new()
            }
        }

        impl $name {
            /// An empty container (no gap, no padding, start alignment).
            pub fn new() -> Self {
                $name { flex: Flex::new($axis) }
            }

            /// Space between neighbouring children, texels.
            pub fn gap(mut self, gap: f32) -> Self {
                self.flex.gap = if gap.is_finite() { gap.max(0.0) } else { 0.0 };
                self
            }

            /// Space inside the container's edges, texels.
            pub fn padding(mut self, padding: Insets) -> Self {
                self.flex.padding = padding;
                self
            }

            /// Main-axis distribution of spare room.
            pub fn main_alignment(mut self, a: MainAxisAlignment) -> Self {
                self.flex.main_align = a;
                self
            }

            /// Cross-axis placement of children.
            pub fn cross_alignment(mut self, a: CrossAxisAlignment) -> Self {
                self.flex.cross_align = a;
                self
            }

            /// Adds a child at its natural size (inserted with the container).
            pub fn with_child(mut self, child: impl Widget) -> Self {
                self.flex.pending.push((Box::new(child), 0.0));
                self
            }

            /// Adds a child that takes a `flex` share of the spare main-axis room.
            pub fn with_flex_child(mut self, child: impl Widget, flex: f32) -> Self {
                self.flex.pending.push((Box::new(child), flex));
                self
            }

            /// Sets the flex factor of an inserted child (0 = natural size).
            /// Use through [`diegetic::WidgetMut::downcast_mut`], which requests
            /// the relayout.
            pub fn set_flex(&mut self, child: WidgetId, flex: f32) {
                self.flex.set_flex(child, flex);
            }

            /// The flex factor of a child.
            pub fn flex_of(&self, child: WidgetId) -> f32 {
                self.flex.flex_of(child)
            }
        }

        impl Widget for $name {
            fn on_insert(&mut self, cx: &mut InsertCtx<'_>) {
                self.flex.on_insert(cx);
            }

            fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
                self.flex.layout(cx, bc)
            }

            // Pointer-transparent (layout only): a press on it reaches what lies below.
            fn accepts_pointer(&self) -> bool {
                false
            }
        }
    };
}

line_container!(
    /// Children stacked top to bottom.
    Column,
    Axis::Vertical
);
line_container!(
    /// Children side by side, left to right.
    Row,
    Axis::Horizontal
);
