//! `Grid`: children in rows of a fixed number of columns.

use diegetic::glam::Vec2;
use diegetic::{BoxConstraints, InsertCtx, Insets, LayoutCtx, Size, Widget};

/// Lays children out row by row in `columns` columns. With a bounded width all
/// columns share it equally (children get that exact width); unbounded, each
/// column is as wide as its widest child. Each row is as tall as its tallest
/// child; children sit at the top-left of their cell.
#[derive(Debug)]
pub struct Grid {
    columns: usize,
    column_gap: f32,
    row_gap: f32,
    padding: Insets,
    pending: Vec<Box<dyn Widget>>,
}

impl Grid {
    /// A grid with `columns` columns (at least 1).
    pub fn new(columns: usize) -> Self {
        Self {
            columns: columns.max(1),
            column_gap: 0.0,
            row_gap: 0.0,
            padding: Insets::ZERO,
            pending: Vec::new(),
        }
    }

    /// Gaps between columns and between rows, texels.
    pub fn gaps(mut self, column_gap: f32, row_gap: f32) -> Self {
        let f = |v: f32| if v.is_finite() { v.max(0.0) } else { 0.0 };
        self.column_gap = f(column_gap);
        self.row_gap = f(row_gap);
        self
    }

    /// Space inside the grid's edges, texels.
    pub fn padding(mut self, padding: Insets) -> Self {
        self.padding = padding;
        self
    }

    /// Adds a child in the next cell.
    pub fn with_child(mut self, child: impl Widget) -> Self {
        self.pending.push(Box::new(child));
        self
    }
}

impl Widget for Grid {
    fn on_insert(&mut self, cx: &mut InsertCtx<'_>) {
        for w in std::mem::take(&mut self.pending) {
            cx.add_child_boxed(w);
        }
    }

    fn layout(&mut self, cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        let children = cx.children();
        let cols = self.columns;
        let inner = bc.shrink(self.padding.total());
        let gaps_x = self.column_gap * (cols - 1) as f32;
        let equal = inner
            .max
            .width
            .is_finite()
            .then(|| ((inner.max.width - gaps_x) / cols as f32).max(0.0));
        let mut col_w = vec![equal.unwrap_or(0.0); cols];
        let rows = children.len().div_ceil(cols);
        let mut row_h = vec![0.0f32; rows];
        for (i, &c) in children.iter().enumerate() {
            let bc_child = match equal {
                Some(w) => BoxConstraints::new(Size::new(w, 0.0), Size::new(w, f32::INFINITY)),
                None => BoxConstraints::UNBOUNDED,
            };
            let s = cx.layout_child(c, bc_child);
            if equal.is_none() {
                col_w[i % cols] = col_w[i % cols].max(s.width);
            }
            row_h[i / cols] = row_h[i / cols].max(s.height);
        }
        let mut y = self.padding.top;
        for (r, h) in row_h.iter().enumerate() {
            let mut x = self.padding.left;
            for (k, w) in col_w.iter().enumerate() {
                if let Some(&c) = children.get(r * cols + k) {
                    cx.place_child(c, Vec2::new(x, y));
                }
                x += w + self.column_gap;
            }
            y += h + self.row_gap;
        }
        let width = col_w.iter().sum::<f32>() + gaps_x + self.padding.total().x;
        let height = row_h.iter().sum::<f32>()
            + self.row_gap * rows.saturating_sub(1) as f32
            + self.padding.total().y;
        bc.constrain(Size::new(width, height))
    }

    // Pointer-transparent (layout only): a press on it reaches what lies below.
    fn accepts_pointer(&self) -> bool {
        false
    }
}
