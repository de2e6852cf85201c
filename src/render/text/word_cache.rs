//! Shaped words, kept per (font, script, size) so relaying out English text
//! costs a lookup per word instead of a harfrust call.
//!
//! Only runs the cache can reproduce exactly come here: left-to-right, of
//! script Latin or Common, made of characters that never attach to a space
//! (`shape::word_cacheable`: ASCII, Latin letters, punctuation, symbols; no
//! marks or joiners), in a font whose layout tables never look at the space
//! glyph (`space_context`). There no lookup reaches across a space, so a run
//! shapes as its words and spaces shaped one by one. A property test holds
//! the cached and the direct shaping byte for byte equal.

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};
use std::sync::{Mutex, MutexGuard, PoisonError};

use super::FontId;
use super::shape::{OutlineBox, ShapedGlyph};

/// Bytes counted per kept word beyond its text and glyphs (map slot, box
/// headers).
const WORD_OVERHEAD: usize = 64;

/// One glyph of a cached word: its byte offset inside the word, the glyph
/// as a run pushes it (font, byte and level filled in there) and its
/// outline box.
#[derive(Clone, Copy, Debug)]
pub(crate) struct CachedGlyph {
    pub local: u32,
    pub glyph: ShapedGlyph,
    pub outline: OutlineBox,
}

/// What a word was shaped for: the font, the run's script and the size's
/// bits (metrics are in texels).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct WordKey {
    pub font: FontId,
    pub script: Option<harfrust::Script>,
    pub px_bits: u32,
}

/// FNV-1a: words are a few bytes, where SipHash's setup dominates; the keys
/// are the UI's own strings, not an attacker's (and the cache is bounded).
#[derive(Default)]
struct Fnv(u64);

impl Hasher for Fnv {
    fn finish(&self) -> u64 {
        self.0
    }

    fn write(&mut self, bytes: &[u8]) {
        let mut h = if self.0 == 0 {
            0xcbf2_9ce4_8422_2325
        } else {
            self.0
        };
        for &b in bytes {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
        self.0 = h;
    }
}

type WordMap = HashMap<Box<str>, Box<[CachedGlyph]>, BuildHasherDefault<Fnv>>;

/// The words of one key.
#[derive(Debug)]
pub(crate) struct Words {
    sets: Vec<(WordKey, WordMap)>,
    /// Bytes the kept words take (text, glyphs, [`WORD_OVERHEAD`] each).
    bytes: usize,
    /// Most bytes kept: past it the cache starts over (a UI meets a few
    /// thousand words; a stream of unique strings must not grow memory
    /// without bound). [`CacheLimits::glyph_bytes`](crate::render::CacheLimits::glyph_bytes).
    budget: usize,
}

impl Default for Words {
    fn default() -> Self {
        Self {
            sets: Vec::new(),
            bytes: 0,
            budget: crate::render::CacheLimits::DEFAULT.glyph_bytes,
        }
    }
}

/// What keeping `word` with `glyphs` costs, bytes.
fn cost(word: &str, glyphs: usize) -> usize {
    word.len() + glyphs * std::mem::size_of::<CachedGlyph>() + WORD_OVERHEAD
}

impl Words {
    /// The glyphs of `word` shaped for `key`, if kept.
    pub(crate) fn get(&self, key: WordKey, word: &str) -> Option<&[CachedGlyph]> {
        let (_, map) = self.sets.iter().find(|(k, _)| *k == key)?;
        map.get(word).map(|g| &**g)
    }

    /// Keeps `glyphs` as the shaping of `word` for `key`.
    pub(crate) fn insert(&mut self, key: WordKey, word: &str, glyphs: &[CachedGlyph]) {
        let cost = cost(word, glyphs.len());
        if cost > self.budget {
            return;
        }
        if self.bytes + cost > self.budget {
            self.clear();
        }
        let i = match self.sets.iter().position(|(k, _)| *k == key) {
            Some(i) => i,
            None => {
                self.sets.push((key, WordMap::default()));
                self.sets.len() - 1
            }
        };
        self.bytes += cost;
        if let Some(old) = self.sets[i].1.insert(word.into(), glyphs.into()) {
            self.bytes -= self::cost(word, old.len());
        }
    }

    /// Drops every kept word.
    pub(crate) fn clear(&mut self) {
        self.sets.clear();
        self.bytes = 0;
    }

    /// Sets the byte budget (dropping everything when it shrinks below what
    /// is kept).
    pub(crate) fn set_budget(&mut self, bytes: usize) {
        self.budget = bytes;
        if self.bytes > bytes {
            self.clear();
        }
    }

    /// Bytes the kept words take.
    #[cfg(test)]
    pub(crate) fn bytes(&self) -> usize {
        self.bytes
    }

    /// Glyphs kept over all words.
    #[cfg(test)]
    pub(crate) fn glyph_count(&self) -> usize {
        self.sets
            .iter()
            .flat_map(|(_, map)| map.values())
            .map(|g| g.len())
            .sum()
    }
}

/// The shared cache of a [`TextSystem`](super::TextSystem).
#[derive(Debug, Default)]
pub(crate) struct WordCache {
    words: Mutex<Words>,
}

impl WordCache {
    /// The words, for one run. A poisoned lock only means another thread
    /// panicked mid-shaping: every entry in it was inserted whole.
    pub(crate) fn lock(&self) -> MutexGuard<'_, Words> {
        self.words.lock().unwrap_or_else(PoisonError::into_inner)
    }
}

#[cfg(test)]
mod tests {
    use super::{CachedGlyph, WordKey, Words};
    use crate::render::text::FontId;
    use crate::render::text::shape::{GlyphKind, OutlineBox, ShapedGlyph};

    fn glyph() -> CachedGlyph {
        CachedGlyph {
            local: 0,
            glyph: ShapedGlyph {
                byte: 0,
                glyph: 1,
                font: FontId::DEFAULT,
                advance: 5.0,
                kind: GlyphKind::Ink,
                level: 0,
                break_before: false,
                left: 0,
                top: 0,
                width: 1,
                height: 1,
            },
            outline: OutlineBox {
                ink: (0.0, 0.0, 1.0, 1.0),
                offset: (0.0, 0.0),
            },
        }
    }

    #[test]
    fn a_stream_of_new_words_stays_inside_the_budget() {
        let mut words = Words::default();
        words.set_budget(4096);
        let key = WordKey {
            font: FontId::DEFAULT,
            script: None,
            px_bits: 16f32.to_bits(),
        };
        let glyphs = [glyph(); 5];
        for n in 0..10_000 {
            words.insert(key, &format!("word{n}"), &glyphs);
            assert!(
                words.bytes() <= 4096,
                "{} bytes after {n} words",
                words.bytes()
            );
        }
        assert!(
            words.get(key, "word9999").is_some(),
            "the newest word is kept"
        );
        // A word alone over the budget is never kept.
        words.set_budget(16);
        words.insert(key, "big", &glyphs);
        assert!(words.get(key, "big").is_none());
        assert_eq!(words.bytes(), 0);
    }
}
