//! The single-line editing model: text, caret, selection, max length.
//!
//! Positions are **byte offsets** into the UTF-8 text and are kept on
//! grapheme cluster boundaries (UAX #29 extended clusters: what a reader sees
//! as one character — `e` + combining accent, a flag, an emoji with skin tone
//! or ZWJ sequence). Arrows, Backspace and Delete move or delete one cluster,
//! so the caret never lands inside a character and slicing at the caret or
//! selection never panics. Length limits count chars (Unicode scalar
//! values), as most engines' text fields do.

use std::ops::Range;

use unicode_segmentation::UnicodeSegmentation;

/// Characters grouped for Ctrl+arrow word jumps.
#[derive(Clone, Copy, PartialEq, Eq)]
enum CharClass {
    Space,
    Word,
    Punct,
}

fn class(c: char) -> CharClass {
    if c.is_whitespace() {
        CharClass::Space
    } else if c.is_alphanumeric() || c == '_' {
        CharClass::Word
    } else {
        CharClass::Punct
    }
}

/// Text being edited plus its caret and selection.
///
/// The selection runs between the `anchor` (where it started) and the caret;
/// both equal means no selection.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct TextEditor {
    text: String,
    caret: usize,
    anchor: usize,
    max_chars: Option<usize>,
}

impl TextEditor {
    /// An editor holding `text` (control characters and newlines dropped),
    /// caret at the end.
    pub fn new(text: &str) -> Self {
        let text = sanitize(text);
        let end = text.len();
        Self {
            text,
            caret: end,
            anchor: end,
            max_chars: None,
        }
    }

    /// The text.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// Caret position, byte offset (on a char boundary).
    pub fn caret(&self) -> usize {
        self.caret
    }

    /// Selection anchor, byte offset (equals the caret when nothing is selected).
    pub fn anchor(&self) -> usize {
        self.anchor
    }

    /// The selected byte range, ordered (empty when nothing is selected).
    pub fn selection(&self) -> Range<usize> {
        self.caret.min(self.anchor)..self.caret.max(self.anchor)
    }

    /// Whether a non-empty selection exists.
    pub fn has_selection(&self) -> bool {
        self.caret != self.anchor
    }

    /// The selected text.
    pub fn selected_text(&self) -> &str {
        self.text.get(self.selection()).unwrap_or("")
    }

    /// The length limit in chars (`None`: unlimited).
    pub fn max_chars(&self) -> Option<usize> {
        self.max_chars
    }

    /// Sets the length limit in chars; longer text is cut at the limit.
    /// Returns whether the text changed.
    pub fn set_max_chars(&mut self, max: Option<usize>) -> bool {
        self.max_chars = max;
        match max.and_then(|m| self.text.char_indices().nth(m)) {
            Some((cut, _)) => {
                self.text.truncate(cut);
                self.caret = self.caret.min(cut);
                self.anchor = self.anchor.min(cut);
                true
            }
            None => false,
        }
    }

    /// Replaces the whole text (sanitised, cut to the limit), caret at the end.
    /// Returns whether the text changed.
    pub fn set_text(&mut self, text: &str) -> bool {
        let mut t = sanitize(text);
        if let Some((cut, _)) = self.max_chars.and_then(|m| t.char_indices().nth(m)) {
            t.truncate(cut);
        }
        let changed = t != self.text;
        self.text = t;
        self.caret = self.text.len();
        self.anchor = self.caret;
        changed
    }

    /// Moves the caret to the grapheme boundary at or before `byte` (clamped
    /// to the text); with `extend` the anchor stays, selecting up to it.
    pub fn set_caret(&mut self, byte: usize, extend: bool) {
        let b = self.boundary_at_or_before(byte);
        self.caret = b;
        if !extend {
            self.anchor = b;
        }
    }

    /// The last grapheme boundary `<= byte` (the text's end for anything
    /// past it).
    fn boundary_at_or_before(&self, byte: usize) -> usize {
        if byte >= self.text.len() {
            return self.text.len();
        }
        self.text
            .grapheme_indices(true)
            .map(|(i, _)| i)
            .take_while(|&i| i <= byte)
            .last()
            .unwrap_or(0)
    }

    /// The first grapheme boundary `>= byte`.
    fn boundary_at_or_after(&self, byte: usize) -> usize {
        self.text
            .grapheme_indices(true)
            .map(|(i, _)| i)
            .find(|&i| i >= byte)
            .unwrap_or(self.text.len())
    }

    /// Selects everything, caret at the end.
    pub fn select_all(&mut self) {
        self.anchor = 0;
        self.caret = self.text.len();
    }

    /// Selects the word (a run of one character class: letters and digits,
    /// punctuation, or spaces) around byte `byte` (snapped to a boundary),
    /// as a double-click does; the caret ends at the word's end.
    pub fn select_word_at(&mut self, byte: usize) {
        let at = self.boundary_at_or_before(byte);
        // The class of the cluster under the point: the one after `at`,
        // or at the end of the text the one before.
        let Some(k) = self
            .char_after(at)
            .or_else(|| self.char_before(at))
            .map(class)
        else {
            self.set_caret(at, false);
            return;
        };
        let mut start = at;
        while self.char_before(start).is_some_and(|c| class(c) == k) {
            start = self.prev_boundary(start);
        }
        let mut end = at;
        while self.char_after(end).is_some_and(|c| class(c) == k) {
            end = self.next_boundary(end);
        }
        self.anchor = start;
        self.caret = end;
    }

    /// The grapheme boundary before `from` (a boundary), or 0.
    fn prev_boundary(&self, from: usize) -> usize {
        self.text
            .get(..from)
            .and_then(|s| s.grapheme_indices(true).next_back())
            .map_or(0, |(i, _)| i)
    }

    /// The grapheme boundary after `from` (a boundary), or the end.
    fn next_boundary(&self, from: usize) -> usize {
        self.text
            .get(from..)
            .and_then(|s| s.graphemes(true).next())
            .map_or(self.text.len(), |g| from + g.len())
    }

    /// The first char of the cluster before `at`: what word jumps classify.
    fn char_before(&self, at: usize) -> Option<char> {
        self.text
            .get(self.prev_boundary(at)..at)
            .and_then(|g| g.chars().next())
    }

    /// The first char of the cluster after `at`.
    fn char_after(&self, at: usize) -> Option<char> {
        self.text.get(at..).and_then(|s| s.chars().next())
    }

    /// Start of the word before `from`: skip spaces, then one run of a class.
    fn word_left(&self, from: usize) -> usize {
        let mut at = from;
        while self
            .char_before(at)
            .is_some_and(|c| class(c) == CharClass::Space)
        {
            at = self.prev_boundary(at);
        }
        if let Some(k) = self.char_before(at).map(class) {
            while self.char_before(at).is_some_and(|c| class(c) == k) {
                at = self.prev_boundary(at);
            }
        }
        at
    }

    /// End of the word after `from`: one run of a non-space class, then spaces.
    fn word_right(&self, from: usize) -> usize {
        let mut at = from;
        if let Some(k) = self.char_after(at).map(class)
            && k != CharClass::Space
        {
            while self.char_after(at).is_some_and(|c| class(c) == k) {
                at = self.next_boundary(at);
            }
        }
        while self
            .char_after(at)
            .is_some_and(|c| class(c) == CharClass::Space)
        {
            at = self.next_boundary(at);
        }
        at
    }

    /// Moves one character (grapheme cluster) or word left; without `extend`, a selection collapses
    /// to its start instead.
    pub fn move_left(&mut self, word: bool, extend: bool) {
        if !extend && self.has_selection() && !word {
            let s = self.selection().start;
            self.set_caret(s, false);
            return;
        }
        let to = if word {
            self.word_left(self.caret)
        } else {
            self.prev_boundary(self.caret)
        };
        self.set_caret(to, extend);
    }

    /// Moves one character (grapheme cluster) or word right; without `extend`, a selection collapses
    /// to its end instead.
    pub fn move_right(&mut self, word: bool, extend: bool) {
        if !extend && self.has_selection() && !word {
            let e = self.selection().end;
            self.set_caret(e, false);
            return;
        }
        let to = if word {
            self.word_right(self.caret)
        } else {
            self.next_boundary(self.caret)
        };
        self.set_caret(to, extend);
    }

    /// Moves to the start of the text.
    pub fn move_home(&mut self, extend: bool) {
        self.set_caret(0, extend);
    }

    /// Moves to the end of the text.
    pub fn move_end(&mut self, extend: bool) {
        self.set_caret(self.text.len(), extend);
    }

    /// Deletes the selection, if any. Returns whether the text changed.
    pub fn delete_selection(&mut self) -> bool {
        let r = self.selection();
        if r.is_empty() {
            return false;
        }
        self.text.replace_range(r.clone(), "");
        self.collapse_at(r.start);
        true
    }

    /// Caret and anchor at `byte` after a deletion there; if the text around
    /// it now forms one cluster (rare: Hangul jamo, a lone mark meeting its
    /// base), at that cluster's start.
    fn collapse_at(&mut self, byte: usize) {
        let b = self.boundary_at_or_before(byte);
        self.caret = b;
        self.anchor = b;
    }

    /// Replaces the selection with `text` (sanitised), inserting at the caret;
    /// what exceeds the length limit is dropped. Returns whether the text changed.
    pub fn insert(&mut self, text: &str) -> bool {
        let clean = sanitize(text);
        let sel = self.selection();
        let removed = self.text.get(sel.clone()).map_or(0, |s| s.chars().count());
        let room = match self.max_chars {
            Some(m) => m.saturating_sub(self.text.chars().count() - removed),
            None => usize::MAX,
        };
        let cut = clean
            .char_indices()
            .nth(room)
            .map_or(clean.len(), |(i, _)| i);
        let ins = clean.get(..cut).unwrap_or("");
        if ins.is_empty() {
            // Nothing fits: typing over a selection must not just delete it.
            return false;
        }
        self.text.replace_range(sel.clone(), ins);
        // After what was typed; a combining mark typed at the caret joins
        // the cluster before it, and text typed before a lone mark takes it
        // along, so the caret moves to the end of the cluster it is in.
        self.caret = self.boundary_at_or_after(sel.start + ins.len());
        self.anchor = self.caret;
        true
    }

    /// Backspace: deletes the selection, else the character (grapheme
    /// cluster) or word before the caret.
    pub fn backspace(&mut self, word: bool) -> bool {
        if self.delete_selection() {
            return true;
        }
        let from = if word {
            self.word_left(self.caret)
        } else {
            self.prev_boundary(self.caret)
        };
        if from == self.caret {
            return false;
        }
        self.text.replace_range(from..self.caret, "");
        self.collapse_at(from);
        true
    }

    /// Delete: deletes the selection, else the character (grapheme cluster)
    /// or word after the caret.
    pub fn delete_forward(&mut self, word: bool) -> bool {
        if self.delete_selection() {
            return true;
        }
        let to = if word {
            self.word_right(self.caret)
        } else {
            self.next_boundary(self.caret)
        };
        if to == self.caret {
            return false;
        }
        self.text.replace_range(self.caret..to, "");
        self.collapse_at(self.caret);
        true
    }
}

/// Drops control characters (including newlines and tabs) a single-line
/// field cannot show.
fn sanitize(text: &str) -> String {
    text.chars().filter(|c| !c.is_control()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn word_jumps_skip_spaces_and_runs() {
        let mut e = TextEditor::new("héllo, wörld  foo");
        e.move_left(true, false);
        assert_eq!(&e.text()[e.caret()..], "foo");
        e.move_left(true, false);
        assert_eq!(&e.text()[e.caret()..], "wörld  foo");
        e.move_left(true, false);
        assert_eq!(&e.text()[e.caret()..], ", wörld  foo");
        e.move_home(false);
        e.move_right(true, false);
        assert_eq!(&e.text()[e.caret()..], ", wörld  foo");
    }

    #[test]
    fn max_chars_counts_chars_not_bytes() {
        let mut e = TextEditor::new("");
        e.set_max_chars(Some(3));
        assert!(e.insert("日本語です"));
        assert_eq!(e.text(), "日本語");
        assert!(!e.insert("x"));
        e.select_all();
        assert!(e.insert("ab"));
        assert_eq!(e.text(), "ab");
    }
}
