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

/// Most glyphs kept over all words; past it the cache starts over (a UI
/// meets a few thousand words; a stream of unique strings must not grow
/// memory without bound).
pub(crate) const MAX_GLYPHS: usize = 32_768;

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
#[derive(Debug, Default)]
pub(crate) struct Words {
    sets: Vec<(WordKey, WordMap)>,
    glyphs: usize,
}

impl Words {
    /// The glyphs of `word` shaped for `key`, if kept.
    pub(crate) fn get(&self, key: WordKey, word: &str) -> Option<&[CachedGlyph]> {
        let (_, map) = self.sets.iter().find(|(k, _)| *k == key)?;
        map.get(word).map(|g| &**g)
    }

    /// Keeps `glyphs` as the shaping of `word` for `key`.
    pub(crate) fn insert(&mut self, key: WordKey, word: &str, glyphs: &[CachedGlyph]) {
        if self.glyphs + glyphs.len() > MAX_GLYPHS {
            self.sets.clear();
            self.glyphs = 0;
        }
        let i = match self.sets.iter().position(|(k, _)| *k == key) {
            Some(i) => i,
            None => {
                self.sets.push((key, WordMap::default()));
                self.sets.len() - 1
            }
        };
        self.glyphs += glyphs.len();
        if let Some(old) = self.sets[i].1.insert(word.into(), glyphs.into()) {
            self.glyphs -= old.len();
        }
    }

    /// Glyphs kept over all words.
    #[cfg(test)]
    pub(crate) fn glyph_count(&self) -> usize {
        self.glyphs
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
