//! A byte-budgeted cache with clock (second-chance) eviction, shared by the
//! glyph bitmap cache and the outline cache.
//!
//! Every entry has a cost in bytes (its heap payload plus a fixed per-entry
//! overhead for the map slot and bookkeeping). Inserting past the budget
//! evicts entries that were not used since the clock hand last passed them.
//! The entry being inserted is always kept, so the cache holds at most
//! `budget` bytes plus that one entry; a later insert evicts it like any other.
//! Clock rather than strict LRU: a hit only sets a bit, no list is relinked.

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hash, Hasher};

struct Entry<K, V> {
    key: K,
    value: V,
    cost: usize,
    used: bool,
}

pub(crate) struct ClockCache<K, V> {
    map: HashMap<K, u32, BuildHasherDefault<FxHasher>>,
    entries: Vec<Entry<K, V>>,
    hand: usize,
    bytes: usize,
    budget: usize,
    max_entries: usize,
    evictions: u64,
}

/// A tiny multiplicative hasher (FxHash): the keys are small integers we
/// create ourselves, so DoS-resistant SipHash buys nothing here.
#[derive(Default)]
pub(crate) struct FxHasher(u64);

impl Hasher for FxHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(u64::from(b));
        }
    }
    fn write_u64(&mut self, v: u64) {
        self.0 = (self.0.rotate_left(5) ^ v).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
    fn write_u32(&mut self, v: u32) {
        self.write_u64(u64::from(v));
    }
    fn write_u16(&mut self, v: u16) {
        self.write_u64(u64::from(v));
    }
}

/// The map stores entry indices as `u32`; limits above this many entries are
/// capped to it, so every index fits.
const MAX_ENTRIES: usize = u32::MAX as usize;

impl<K: Copy + Eq + Hash, V> ClockCache<K, V> {
    /// Bookkeeping bytes per entry on top of the value's payload: the entry
    /// itself and its hash-map slot (key, index, control byte).
    pub(super) const ENTRY_OVERHEAD: usize =
        std::mem::size_of::<Entry<K, V>>() + std::mem::size_of::<(K, u32)>() + 1;

    /// An empty cache holding at most `budget` bytes and `max_entries` entries.
    pub(super) fn new(budget: usize, max_entries: usize) -> Self {
        Self {
            map: HashMap::default(),
            entries: Vec::new(),
            hand: 0,
            bytes: 0,
            budget,
            max_entries: max_entries.clamp(1, MAX_ENTRIES),
            evictions: 0,
        }
    }

    /// The cached value for `key`, marked as used.
    #[cfg(test)]
    pub(crate) fn get(&mut self, key: &K) -> Option<&V> {
        let i = *self.map.get(key)? as usize;
        let e = self.entries.get_mut(i)?;
        e.used = true;
        Some(&e.value)
    }

    /// The value for `key` (marked as used), or the one `make` returns
    /// (value, payload bytes) inserted as by [`ClockCache::insert`].
    pub(super) fn get_or_insert_with(&mut self, key: K, make: impl FnOnce() -> (V, usize)) -> &V {
        if let Some(&i) = self.map.get(&key)
            && (i as usize) < self.entries.len()
        {
            let e = &mut self.entries[i as usize];
            e.used = true;
            return &e.value;
        }
        let (value, payload) = make();
        self.insert(key, value, payload)
    }

    /// Inserts `value` (absent key) costing `payload` heap bytes, evicting
    /// unused entries first until it fits; returns the stored value.
    #[expect(
        clippy::cast_possible_truncation,
        reason = "eviction keeps fewer than `max_entries <= u32::MAX` entries before the push, so the new index fits u32"
    )]
    pub(super) fn insert(&mut self, key: K, value: V, payload: usize) -> &V {
        let cost = payload.saturating_add(Self::ENTRY_OVERHEAD);
        while !self.entries.is_empty()
            && (self.bytes.saturating_add(cost) > self.budget
                || self.entries.len() >= self.max_entries)
        {
            self.evict_one();
        }
        let i = self.entries.len();
        self.entries.push(Entry {
            key,
            value,
            cost,
            used: false,
        });
        self.map.insert(key, i as u32);
        self.bytes = self.bytes.saturating_add(cost);
        &self.entries[i].value
    }

    /// Removes the first entry the clock hand finds unused (clearing the
    /// used bit of every entry it passes).
    #[expect(
        clippy::cast_possible_truncation,
        reason = "`hand` indexes an entry, and there are at most `max_entries <= u32::MAX` of them"
    )]
    fn evict_one(&mut self) {
        loop {
            if self.hand >= self.entries.len() {
                self.hand = 0;
            }
            let Some(e) = self.entries.get_mut(self.hand) else {
                return;
            };
            if e.used {
                e.used = false;
                self.hand += 1;
                continue;
            }
            let gone = self.entries.swap_remove(self.hand);
            self.map.remove(&gone.key);
            self.bytes -= gone.cost;
            self.evictions += 1;
            if let Some(moved) = self.entries.get(self.hand) {
                self.map.insert(moved.key, self.hand as u32);
            }
            return;
        }
    }

    /// Changes the limits, evicting down to them now. The map and entry
    /// storage are shrunk too, so lowering the budget releases memory.
    pub(super) fn set_limits(&mut self, budget: usize, max_entries: usize) {
        self.budget = budget;
        self.max_entries = max_entries.clamp(1, MAX_ENTRIES);
        while !self.entries.is_empty()
            && (self.bytes > self.budget || self.entries.len() > self.max_entries)
        {
            self.evict_one();
        }
        self.entries.shrink_to_fit();
        self.map.shrink_to_fit();
    }

    #[cfg(test)]
    pub(crate) fn budget(&self) -> usize {
        self.budget
    }

    /// Bytes accounted to the entries held (payloads + per-entry overhead).
    pub(super) fn bytes(&self) -> usize {
        self.bytes
    }

    pub(super) fn len(&self) -> usize {
        self.entries.len()
    }

    pub(super) fn evictions(&self) -> u64 {
        self.evictions
    }

    pub(super) fn clear(&mut self) {
        self.entries.clear();
        self.map.clear();
        self.hand = 0;
        self.bytes = 0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stays_within_budget_and_keeps_recently_used_entries() {
        let over = ClockCache::<u32, Vec<u8>>::ENTRY_OVERHEAD;
        let mut c: ClockCache<u32, Vec<u8>> = ClockCache::new(10 * (100 + over), usize::MAX);
        for k in 0..10 {
            c.insert(k, vec![0; 100], 100);
        }
        assert_eq!(c.len(), 10);
        // Key 3 is used; the next insert must evict something else.
        assert!(c.get(&3).is_some());
        c.insert(10, vec![0; 100], 100);
        assert!(c.get(&3).is_some(), "a used entry gets a second chance");
        assert!(c.bytes() <= c.budget());
        for k in 11..1000 {
            c.insert(k, vec![0; 100], 100);
            assert!(c.bytes() <= c.budget());
            assert!(c.get(&k).is_some(), "the new entry is kept");
        }
        assert_eq!(c.len(), 10);
        assert_eq!(c.evictions(), 990);
        // Every key still mapped points at its own entry.
        for k in 990..1000 {
            assert!(c.get(&k).is_some());
        }
    }

    #[test]
    fn an_entry_above_the_budget_is_kept_alone() {
        let mut c: ClockCache<u32, Vec<u8>> = ClockCache::new(64, usize::MAX);
        c.insert(1, vec![0; 1000], 1000);
        assert_eq!(c.len(), 1);
        c.insert(2, vec![0; 1000], 1000);
        assert_eq!(c.len(), 1);
        assert!(c.get(&1).is_none() && c.get(&2).is_some());
        c.set_limits(0, 1);
        assert_eq!((c.len(), c.bytes()), (0, 0));
    }

    #[test]
    fn the_entry_cap_holds() {
        let mut c: ClockCache<u32, ()> = ClockCache::new(usize::MAX, 5);
        for k in 0..50 {
            c.insert(k, (), 0);
            assert!(c.len() <= 5);
        }
    }
}
