//! Whole texts already blended over a flat background, kept between frames.
//!
//! Most UI text sits on a plain panel or button. Over one flat colour the
//! result of blending a text mask is a pure function of (mask, text colour,
//! background colour): [`FlatBlends`](super::blend::FlatBlends) already
//! makes it a table lookup per texel, and this cache keeps the looked-up
//! pixels of the whole mask, so a redraw of the text is one copy per row
//! (after the same check that the row's background is that flat colour).
//! The bytes are the table's, so they are the blend's: byte-identical.
//!
//! Storage is one ring arena: a new entry takes the next bytes and evicts
//! the oldest entries it overlaps. The arena starts at 64 KiB and doubles
//! (keeping what it holds) whenever it would wrap, up to 2 MiB, so a small
//! panel keeps a small one; once a UI's texts fit, a steady frame (or a
//! pointer moving across widgets) allocates nothing.

use std::collections::{HashMap, VecDeque};
use std::hash::BuildHasherDefault;

use super::text::FxHasher;

/// Most bytes of the arena: the pixels of about 500 button labels.
pub(crate) const FLAT_TEXT_BYTES: usize = 2 << 20;
/// Bytes of the arena when first made.
const FIRST_ARENA_BYTES: usize = 64 << 10;
/// Entries kept at most (their index is reserved as the arena grows).
const MAX_ENTRIES: usize = 2048;

/// Entries kept at most with an arena of `bytes` (one per KiB).
fn entry_cap(bytes: usize) -> usize {
    (bytes / 1024).clamp(64, MAX_ENTRIES)
}

/// Which text over which colours: the mask's build id, and the premultiplied
/// text colour's bytes (high word) with the background pixel's (low word).
pub(crate) type Key = (u64, u64);

/// The [`Key`] of the mask built as `id`, in colour `src` over `bg`.
pub(crate) fn key(id: u64, src: [u8; 4], bg: [u8; 4]) -> Key {
    (
        id,
        u64::from(u32::from_le_bytes(src)) << 32 | u64::from(u32::from_le_bytes(bg)),
    )
}

struct Entry {
    key: Key,
    start: usize,
    len: usize,
}

/// The cache (see the module docs). Lives in [`MaskScratch`](super::MaskScratch).
pub(crate) struct FlatTexts {
    /// Most bytes the arena grows to (see [`FlatTexts::set_limit`]).
    cap: usize,
    arena: Vec<u8>,
    /// Where the next entry's bytes go.
    head: usize,
    /// Entries in the order they were made, oldest first; entry `seq` is at
    /// `seq - first`.
    order: VecDeque<Entry>,
    first: u64,
    index: HashMap<Key, u64, BuildHasherDefault<FxHasher>>,
}

impl Default for FlatTexts {
    fn default() -> Self {
        Self {
            cap: FLAT_TEXT_BYTES,
            arena: Vec::new(),
            head: 0,
            order: VecDeque::new(),
            first: 0,
            index: HashMap::default(),
        }
    }
}

impl FlatTexts {
    /// Bounds the arena by `glyph_bytes` (a [`CacheLimits`] figure): half
    /// of it, at most [`FLAT_TEXT_BYTES`]. A smaller bound than what is held
    /// drops every entry (they are made again as texts are drawn).
    ///
    /// [`CacheLimits`]: crate::render::CacheLimits
    pub(crate) fn set_limit(&mut self, glyph_bytes: usize) {
        self.cap = (glyph_bytes / 2).min(FLAT_TEXT_BYTES);
        if self.arena.len() > self.cap {
            *self = Self {
                cap: self.cap,
                ..Self::default()
            };
        }
    }

    /// Largest entry: an eighth of the arena's bound (a longer text takes
    /// the table path).
    fn max_entry(&self) -> usize {
        self.cap / 8
    }

    /// The pixels (`len` bytes, row-major at the mask's width) of the text
    /// keyed `key`, made by `fill` into fresh storage when not held and
    /// `make` allows it. `None` when not held and not made (or `len` is too
    /// large to keep).
    pub(crate) fn get_or_make(
        &mut self,
        key: Key,
        len: usize,
        make: bool,
        fill: impl FnOnce(&mut [u8]),
    ) -> Option<&[u8]> {
        if let Some(&seq) = self.index.get(&key) {
            let at = usize::try_from(seq.checked_sub(self.first)?).ok()?;
            let e = self.order.get(at)?;
            return self.arena.get(e.start..e.start + e.len);
        }
        if !make || len == 0 || len > self.max_entry() {
            return None;
        }
        if self.head + len > self.arena.len() && self.arena.len() < self.cap {
            // Grown in place: entries keep their offsets.
            let n = (self.arena.len() * 2)
                .max(FIRST_ARENA_BYTES)
                .max(self.head + len)
                .min(self.cap);
            // Exact: amortized growth could pass the bound.
            self.arena.reserve_exact(n - self.arena.len());
            self.arena.resize(n, 0);
            let cap = entry_cap(n);
            self.order.reserve(cap.saturating_sub(self.order.len()));
            self.index.reserve(cap.saturating_sub(self.index.len()));
        }
        if self.head + len > self.arena.len() {
            // The entries past the head are the oldest (the last lap's):
            // dropped, and this lap's, from 0 on, become the oldest.
            while self.order.front().is_some_and(|old| old.start >= self.head) {
                self.evict_oldest();
            }
            self.head = 0;
        }
        let (start, end) = (self.head, self.head + len);
        // The oldest entries hold the next bytes of the ring: evict those the
        // new one overlaps (and one more when the index is full).
        while let Some(old) = self.order.front() {
            let overlaps = old.start < end && start < old.start + old.len;
            if !overlaps && self.order.len() < entry_cap(self.arena.len()) {
                break;
            }
            self.evict_oldest();
        }
        let bytes = self.arena.get_mut(start..end)?;
        fill(bytes);
        let seq = self.first + self.order.len() as u64;
        self.order.push_back(Entry { key, start, len });
        self.index.insert(key, seq);
        self.head = end;
        self.arena.get(start..end)
    }

    fn evict_oldest(&mut self) {
        if let Some(old) = self.order.pop_front() {
            self.index.remove(&old.key);
            self.first += 1;
        }
    }

    /// Bytes held (the arena, once made, and the reserved index).
    pub(crate) fn bytes(&self) -> usize {
        self.arena.capacity()
            + self.order.capacity() * std::mem::size_of::<Entry>()
            + self.index.capacity() * std::mem::size_of::<(Key, u64)>()
    }
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::*;

    /// The bytes an entry of `key` and `len` is made with.
    #[expect(
        clippy::cast_possible_truncation,
        reason = "a pattern wrapping to a byte"
    )]
    fn pattern(key: Key, len: usize) -> Vec<u8> {
        (0..len)
            .map(|i| (key.0 as usize * 31 + i * 7 + len) as u8)
            .collect()
    }

    fn key(id: u64) -> Key {
        super::key(id, [1, 2, 3, 4], [5, 6, 7, 8])
    }

    proptest! {
        /// Whatever the sequence of requests (repeats, sizes up to the
        /// largest kept, the ring wrapping many times), a held entry always
        /// answers with the bytes it was made with, and the arena never
        /// grows past its one allocation.
        #[test]
        fn held_entries_keep_their_bytes(
            requests in prop::collection::vec((0u64..300, 1usize..FLAT_TEXT_BYTES / 8 + 1000), 1..400),
        ) {
            let mut cache = FlatTexts::default();
            let mut made = HashMap::new();
            for (id, len) in requests {
                // An id's length is fixed by its first request, as a mask's is.
                let len = *made.entry(id).or_insert(len);
                let want = pattern(key(id), len);
                let max = cache.max_entry();
                let got = cache.get_or_make(key(id), len, true, |out| out.copy_from_slice(&want));
                if len > max {
                    prop_assert!(got.is_none());
                } else {
                    prop_assert_eq!(got, Some(&want[..]));
                }
                prop_assert!(cache.arena.capacity() <= FLAT_TEXT_BYTES);
                prop_assert!(cache.order.len() <= entry_cap(cache.arena.len()));
            }
            // Every entry still indexed holds its own bytes.
            for e in &cache.order {
                let held = cache.arena.get(e.start..e.start + e.len);
                prop_assert_eq!(held, Some(&pattern(e.key, e.len)[..]));
            }
        }
    }

    #[test]
    fn a_few_small_texts_keep_a_small_arena_and_many_grow_it() {
        let mut cache = FlatTexts::default();
        for id in 0..20 {
            cache.get_or_make(key(id), 1000, true, |out| out.fill(1));
        }
        assert_eq!(cache.arena.len(), FIRST_ARENA_BYTES);
        assert!(cache.bytes() < 128 << 10, "{}", cache.bytes());
        for id in 20..3000 {
            cache.get_or_make(key(id), 3000, true, |out| out.fill(2));
        }
        assert_eq!(cache.arena.len(), FLAT_TEXT_BYTES);
        // Past 2 MiB the ring wraps: the oldest texts are gone, the newest held.
        assert_eq!(cache.get_or_make(key(25), 3000, false, |_| {}), None);
        assert_eq!(
            cache.get_or_make(key(2999), 3000, false, |_| {}),
            Some(&[2u8; 3000][..])
        );
    }

    #[test]
    fn the_glyph_budget_bounds_the_arena() {
        let mut cache = FlatTexts::default();
        for id in 0..100 {
            cache.get_or_make(key(id), 2000, true, |out| out.fill(3));
        }
        assert!(cache.arena.len() > 100_000);
        // Lowered below what it holds: everything goes.
        cache.set_limit(48 << 10);
        assert_eq!(cache.bytes(), 0);
        for id in 100..300 {
            let got = cache.get_or_make(key(id), 2000, true, |out| out.fill(4));
            assert_eq!(got, Some(&[4u8; 2000][..]));
        }
        assert_eq!(cache.arena.len(), 24 << 10);
        // Texts past an eighth of the bound are not kept.
        assert_eq!(cache.get_or_make(key(1), 4000, true, |_| {}), None);
    }

    #[test]
    fn a_repeated_request_is_not_made_again() {
        let mut cache = FlatTexts::default();
        let mut fills = 0;
        for _ in 0..3 {
            cache.get_or_make(key(1), 64, true, |out| {
                fills += 1;
                out.fill(9);
            });
        }
        assert_eq!(fills, 1);
        assert_eq!(
            cache.get_or_make(key(1), 64, false, |_| {}),
            Some(&[9u8; 64][..])
        );
        assert_eq!(cache.get_or_make(key(2), 64, false, |_| {}), None);
    }
}
