//! Hit testing: a uniform grid over the canvas whose cells list, front to back,
//! every widget whose visible rect (rect ∩ ancestor clips) overlaps the cell.
//!
//! The grid is built from the paint order by the compose pass (and patched
//! when widgets only moved; spare room in each cell makes that cheap), so a query only
//! looks at one cell's short list and allocates nothing. Widgets covering
//! many cells (full-canvas overlays, big panels) are kept in one separate
//! front-to-back list that every query also reads, so thousands of
//! overlapping large widgets cost O(widgets) to index rather than
//! O(widgets × cells). Per-query checks that
//! can change without a relayout (pointer acceptance, hit shape) are made live.

use glam::Vec2;

use crate::geom::Rect;
use crate::tree::Tree;
use crate::tree::WidgetId;

#[derive(Clone, Copy, Debug)]
pub(crate) struct HitEntry {
    pub id: WidgetId,
    /// Layout rect, texels.
    pub rect: Rect,
    /// `rect` ∩ effective clip: where the widget can be hit at all; empty
    /// for a disabled widget. Entries with empty bounds are in no cell: they
    /// keep every visible widget's place in the order, so a widget that
    /// scrolls out of its clip and back is patched rather than re-indexed.
    pub bounds: Rect,
    pub layer: u16,
}

/// Shrinks `v` to its length when it reserves more than twice that and more
/// than 1024 spare elements, so the index's memory follows the live tree
/// (no allocation in the steady state, where capacity already fits).
fn trim<T>(v: &mut Vec<T>) {
    if v.capacity() > 2 * v.len() + 1024 {
        v.shrink_to(v.len());
    }
}

/// Entries covering more grid cells than this go to the `wide` list.
const WIDE_CELLS: usize = 64;

/// Whether an entry over the inclusive cell range `r` goes to the `wide` list.
fn is_wide((x0, y0, x1, y1): (usize, usize, usize, usize)) -> bool {
    (x1 - x0 + 1) * (y1 - y0 + 1) > WIDE_CELLS
}

/// Where one cell's list starts in `HitIndex::cell_items`, and its length.
#[derive(Clone, Copy, Default)]
struct Span {
    start: u32,
    len: u32,
}

/// Spare room each cell keeps past its entries, so that [`HitIndex::patch`]
/// can move an entry into it without rebuilding the grid.
fn cell_slack(count: u32) -> u32 {
    2 + count / 8
}

/// The spatial index; entries are stored front to back (hit order).
#[derive(Default)]
pub(crate) struct HitIndex {
    entries: Vec<HitEntry>,
    /// Cell `c` holds `cell_items[cells[c].start..][..cells[c].len]`,
    /// ascending (front to back); the room up to `cells[c + 1].start` is
    /// spare. One more span than cells ends the last one.
    cells: Vec<Span>,
    cell_items: Vec<u32>,
    /// Entries covering more than [`WIDE_CELLS`] cells, ascending (front to
    /// back); not listed in any cell.
    wide: Vec<u32>,
    /// Widget slot index → its entry's index ([`NO_ENTRY`] for none).
    entry_of: Vec<u32>,
    origin: Vec2,
    cell: Vec2,
    cols: usize,
    rows: usize,
    area: Rect,
}

/// `entry_of` for a widget without an entry.
const NO_ENTRY: u32 = u32::MAX;

impl HitIndex {
    /// Empties the index for `n` pushes: room for exactly that many (the
    /// index holds one entry per painted widget, and doubling the vector's
    /// capacity would cost big trees tens of bytes per widget).
    pub(crate) fn clear(&mut self, n: usize) {
        self.entries.clear();
        self.entries.reserve_exact(n);
    }

    /// Adds a candidate; call in front-to-back order, then [`HitIndex::build`].
    pub(crate) fn push(&mut self, e: HitEntry) {
        self.entries.push(e);
    }

    /// Builds the grid over `area` (the canvas) from the pushed entries.
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "grid sides: float → usize saturates (NaN → 0) and is clamped right after"
    )]
    pub(crate) fn build(&mut self, area: Rect) {
        self.area = area;
        self.origin = area.min;
        // Entries with nothing to hit take no cell, so they do not size the grid.
        let n = self
            .entries
            .iter()
            .filter(|e| !e.bounds.intersect(&area).is_empty())
            .count();
        // About one cell per widget keeps lists short without wasting memory.
        let side = ((n as f32).sqrt().ceil() as usize).clamp(1, 128);
        let (w, h) = (area.width().max(1.0), area.height().max(1.0));
        // Square-ish cells: split the longer side into more columns/rows.
        let aspect = w / h;
        let cols = ((side as f32 * aspect.sqrt()).round() as usize).clamp(1, 256);
        let rows = ((side as f32 / aspect.sqrt()).round() as usize).clamp(1, 256);
        self.cols = cols;
        self.rows = rows;
        self.cell = Vec2::new(w / cols as f32, h / rows as f32);
        self.fill_grid();
    }

    /// The grid `other` has, filled from this index's entries: what a patched
    /// `other` must equal (its grid was sized by an earlier build).
    #[cfg(debug_assertions)]
    pub(crate) fn build_like(&mut self, other: &Self) {
        self.area = other.area;
        self.origin = other.origin;
        self.cols = other.cols;
        self.rows = other.rows;
        self.cell = other.cell;
        self.fill_grid();
    }

    /// Lists the entries in the cells of the grid already set up.
    #[expect(
        clippy::cast_possible_truncation,
        reason = "entry indices fit u32, as widget slots do"
    )]
    fn fill_grid(&mut self) {
        let n = self.entries.len();
        let cols = self.cols;
        let cells = cols * self.rows;
        self.cells.clear();
        self.cells.resize(cells + 1, Span::default());
        self.wide.clear();
        for i in 0..n {
            let Some(r) = self.cell_range(self.entries[i].bounds) else {
                continue;
            };
            if is_wide(r) {
                self.wide.push(i as u32);
                continue;
            }
            let (x0, y0, x1, y1) = r;
            for y in y0..=y1 {
                for x in x0..=x1 {
                    self.cells[y * cols + x].len += 1;
                }
            }
        }
        let mut start = 0;
        for span in &mut self.cells {
            let count = span.len;
            *span = Span { start, len: 0 };
            start += count + cell_slack(count);
        }
        self.cell_items.clear();
        self.cell_items.resize(self.cells[cells].start as usize, 0);
        // Filling in push order gives each cell its entries front to back.
        for i in 0..n {
            let Some(r) = self.cell_range(self.entries[i].bounds) else {
                continue;
            };
            if is_wide(r) {
                continue;
            }
            let (x0, y0, x1, y1) = r;
            for y in y0..=y1 {
                for x in x0..=x1 {
                    let c = y * cols + x;
                    let span = &mut self.cells[c];
                    self.cell_items[(span.start + span.len) as usize] = i as u32;
                    span.len += 1;
                }
            }
        }
        self.entry_of.clear();
        let slots = self
            .entries
            .iter()
            .map(|e| e.id.index() as usize + 1)
            .max()
            .unwrap_or(0);
        self.entry_of.resize(slots, NO_ENTRY);
        for (i, e) in self.entries.iter().enumerate() {
            self.entry_of[e.id.index() as usize] = i as u32;
        }
        // After a crowded frame the buffers would keep their peak size for
        // the UI's lifetime; release what is far above this build's need.
        trim(&mut self.entries);
        trim(&mut self.cells);
        trim(&mut self.cell_items);
        trim(&mut self.wide);
        trim(&mut self.entry_of);
    }

    /// Brings the index up to date with one visible widget whose layout
    /// rect or visible rect changed while the paint order did not (the
    /// compose pass's incremental walk): `rect` is its new layout rect,
    /// `bounds` its new hit bounds (see [`HitEntry::bounds`]). Returns false
    /// when a cell it enters is full (or it has no entry, which the compose
    /// pass never asks): the index is then unchanged and must be rebuilt.
    #[expect(
        clippy::cast_possible_truncation,
        reason = "entry indices fit u32, as widget slots do"
    )]
    pub(crate) fn patch(&mut self, id: WidgetId, rect: Rect, bounds: Rect) -> bool {
        let entry = self
            .entry_of
            .get(id.index() as usize)
            .map(|&i| i as usize)
            .filter(|&i| self.entries.get(i).is_some_and(|e| e.id == id));
        let Some(i) = entry else {
            return false;
        };
        let old = self.entries[i].bounds;
        if old == bounds {
            self.entries[i].rect = rect;
            return true;
        }
        // Cell ranges, `None` for entries in no cell (nothing to hit, or wide).
        let cells = |r: CellRange| r.filter(|&r| !is_wide(r));
        let (from_r, to_r) = (self.cell_range(old), self.cell_range(bounds));
        let (from, to) = (cells(from_r), cells(to_r));
        let cols = self.cols;
        // The range tests take a cell's column and row (no division).
        let inside = |r: CellRange, x: usize, y: usize| {
            r.is_some_and(|(x0, y0, x1, y1)| (x0..=x1).contains(&x) && (y0..=y1).contains(&y))
        };
        // Room first, so a full cell leaves the index untouched.
        let room = each_cell(to, cols, |x, y, c| {
            inside(from, x, y) || self.cells[c].start + self.cells[c].len < self.cells[c + 1].start
        });
        if !room {
            return false;
        }
        let key = i as u32;
        each_cell(from, cols, |x, y, c| {
            if !inside(to, x, y) {
                let (a, len) = (self.cells[c].start as usize, self.cells[c].len as usize);
                let list = &mut self.cell_items[a..a + len];
                if let Ok(k) = list.binary_search(&key) {
                    list[k..].rotate_left(1);
                    self.cells[c].len -= 1;
                }
            }
            true
        });
        each_cell(to, cols, |x, y, c| {
            if !inside(from, x, y) {
                let (a, len) = (self.cells[c].start as usize, self.cells[c].len as usize);
                let list = &mut self.cell_items[a..=a + len];
                let k = list[..len].binary_search(&key).unwrap_or_else(|k| k);
                list[len] = key;
                list[k..].rotate_right(1);
                self.cells[c].len += 1;
            }
            true
        });
        let (was_wide, is_wide_now) = (from_r.is_some_and(is_wide), to_r.is_some_and(is_wide));
        if was_wide != is_wide_now {
            match self.wide.binary_search(&key) {
                Ok(k) if !is_wide_now => {
                    self.wide.remove(k);
                }
                Err(k) if is_wide_now => self.wide.insert(k, key),
                _ => {}
            }
        }
        self.entries[i].rect = rect;
        self.entries[i].bounds = bounds;
        true
    }

    /// The entries of cell `c`, ascending.
    fn cell_list(&self, c: usize) -> &[u32] {
        let span = self.cells[c];
        &self.cell_items[span.start as usize..][..span.len as usize]
    }

    /// What the index answers from, for the compose pass's debug check that
    /// an incrementally patched index equals a freshly built one: the
    /// entries, every cell's list and the wide list.
    #[cfg(debug_assertions)]
    pub(crate) fn same_as(&self, other: &Self) -> bool {
        let key = |e: &HitEntry| (e.id, e.rect, e.bounds, e.layer);
        self.entries.len() == other.entries.len()
            && self
                .entries
                .iter()
                .zip(&other.entries)
                .all(|(a, b)| key(a) == key(b))
            && self.cells.len() == other.cells.len()
            && (0..self.cells.len().saturating_sub(1))
                .all(|c| self.cell_list(c) == other.cell_list(c))
            && self.wide == other.wide
            && (self.cols, self.rows, self.area) == (other.cols, other.rows, other.area)
    }

    /// The inclusive cell range overlapping `r` (clamped to the grid); `None`
    /// when `r` is empty or outside the grid.
    fn cell_range(&self, r: Rect) -> CellRange {
        let r = r.intersect(&self.area);
        if r.is_empty() {
            return None;
        }
        let (x0, y0) = self.cell_of(r.min);
        let (x1, y1) = self.cell_of(r.max);
        Some((x0, y0, x1, y1))
    }

    /// Cell coordinates of a finite point, clamped into the grid. Division is
    /// monotonic, so any point inside a rect maps between the rect's corner cells.
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "float → usize saturates (NaN → 0), non-negative by the max and clamped into the grid by the min"
    )]
    fn cell_of(&self, p: Vec2) -> (usize, usize) {
        let q = (p - self.origin) / self.cell;
        // Truncation is the floor of a non-negative value, and float → usize
        // already takes negatives and NaN to 0: no `floor` (a library call
        // on the SSE2 baseline) in every hit test and patch.
        let cx = (q.x as usize).min(self.cols - 1);
        let cy = (q.y as usize).min(self.rows - 1);
        (cx, cy)
    }

    fn cell_items_at(&self, p: Vec2) -> &[u32] {
        if self.cols == 0 || !p.is_finite() || !self.area.contains(p) {
            return &[];
        }
        let (cx, cy) = self.cell_of(p);
        self.cell_list(cy * self.cols + cx)
    }

    fn accepts(tree: &Tree, e: &HitEntry, p: Vec2) -> bool {
        match tree.widget(e.id) {
            Some(w) => w.accepts_pointer() && w.hit_shape_contains(p - e.rect.min, e.rect.size()),
            None => false,
        }
    }

    /// Entry indices of the cell under `p` and of the wide list, each
    /// ascending; both empty outside the canvas.
    fn candidates_at(&self, p: Vec2) -> (&[u32], &[u32]) {
        if self.cols == 0 || !p.is_finite() || !self.area.contains(p) {
            return (&[], &[]);
        }
        (self.cell_items_at(p), &self.wide)
    }

    fn hits(tree: &Tree, e: &HitEntry, p: Vec2) -> bool {
        e.bounds.contains(p) && Self::accepts(tree, e, p)
    }

    /// The frontmost widget under `p` (see [`crate::Ui::hit_test`]).
    pub(crate) fn hit(&self, tree: &Tree, p: Vec2) -> Option<&HitEntry> {
        let (cell, wide) = self.candidates_at(p);
        let in_cell = cell
            .iter()
            .copied()
            .find(|&i| Self::hits(tree, &self.entries[i as usize], p));
        // Only wide entries in front of the cell's hit can beat it.
        let in_wide = wide
            .iter()
            .copied()
            .take_while(|&i| in_cell.is_none_or(|c| i < c))
            .find(|&i| Self::hits(tree, &self.entries[i as usize], p));
        in_wide.or(in_cell).map(|i| &self.entries[i as usize])
    }

    /// Every widget under `p`, front to back.
    pub(crate) fn hit_all(&self, tree: &Tree, p: Vec2, out: &mut Vec<WidgetId>) {
        let (mut cell, mut wide) = self.candidates_at(p);
        // Merge the two ascending lists.
        loop {
            let i = match (cell.split_first(), wide.split_first()) {
                (Some((&c, rest)), Some((&w, _))) if c < w => {
                    cell = rest;
                    c
                }
                (_, Some((&w, rest))) => {
                    wide = rest;
                    w
                }
                (Some((&c, rest)), None) => {
                    cell = rest;
                    c
                }
                (None, None) => return,
            };
            let e = &self.entries[i as usize];
            if Self::hits(tree, e, p) {
                out.push(e.id);
            }
        }
    }

    /// The frontmost hit, or else the pointer-accepting widget whose visible
    /// rect is nearest to `p` within `radius` texels (ties: the one in front).
    pub(crate) fn hit_radius(&self, tree: &Tree, p: Vec2, radius: f32) -> Option<&HitEntry> {
        if let Some(e) = self.hit(tree, p) {
            return Some(e);
        }
        if radius.is_nan() || radius <= 0.0 || !p.is_finite() || self.cols == 0 {
            return None;
        }
        let radius = radius.min(self.area.width().max(self.area.height()).max(1.0) * 2.0);
        let (lo, hi) = (p - Vec2::splat(radius), p + Vec2::splat(radius));
        // Inclusive overlap test: a probe that only touches the canvas edge can
        // still reach a widget on that edge at exactly `radius`.
        let a = self.area;
        if hi.x < a.min.x || hi.y < a.min.y || lo.x > a.max.x || lo.y > a.max.y {
            return None;
        }
        let (x0, y0) = self.cell_of(lo);
        let (x1, y1) = self.cell_of(hi);
        let mut best: Option<(f32, u32)> = None;
        let cells = (y0..=y1).flat_map(|y| (x0..=x1).map(move |x| y * self.cols + x));
        let lists = cells
            .map(|c| self.cell_list(c))
            .chain(std::iter::once(self.wide.as_slice()));
        for &i in lists.flatten() {
            let e = &self.entries[i as usize];
            let d = e.bounds.distance_to(p);
            if d > radius {
                continue;
            }
            let better = match best {
                None => true,
                Some((bd, bi)) => d < bd || (d == bd && i < bi),
            };
            if better && Self::accepts_near(tree, e) {
                best = Some((d, i));
            }
        }
        best.map(|(_, i)| &self.entries[i as usize])
    }

    /// Acceptance for the radius search: the hit shape is not consulted (the
    /// point is outside the widget), only whether it takes the pointer.
    fn accepts_near(tree: &Tree, e: &HitEntry) -> bool {
        tree.widget(e.id).is_some_and(|w| w.accepts_pointer())
    }
}

/// Columns and rows `(x0, y0, x1, y1)` of the index's cells a rect covers,
/// inclusive; `None` for none.
type CellRange = Option<(usize, usize, usize, usize)>;

/// Calls `f(column, row, cell index)` for every cell of `r` (row-major, `cols`
/// a row), stopping at the first false; whether it went through.
fn each_cell(r: CellRange, cols: usize, mut f: impl FnMut(usize, usize, usize) -> bool) -> bool {
    let Some((x0, y0, x1, y1)) = r else {
        return true;
    };
    for y in y0..=y1 {
        for x in x0..=x1 {
            if !f(x, y, y * cols + x) {
                return false;
            }
        }
    }
    true
}
