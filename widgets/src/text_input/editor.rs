//! The single-line editing model: text, caret, selection, max length.
//!
//! Positions are **byte offsets** into the UTF-8 text and are always kept on
//! `char` boundaries (every operation moves by whole chars), so slicing the
//! text at the caret or selection never panics. Lengths limits count chars.

use std::ops::Range;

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
    pub fn new(text: &str) -> TextEditor {
        let text = sanitize(text);
        let end = text.len();
        TextEditor {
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

    /// Moves the caret to the char boundary at or before `byte` (clamped to
    /// the text); with `extend` the anchor stays, selecting up to it.
    pub fn set_caret(&mut self, byte: usize, extend: bool) {
        let mut b = byte.min(self.text.len());
        while !self.text.is_char_boundary(b) {
            b -= 1;
        }
        self.caret = b;
        if !extend {
            self.anchor = b;
        }
    }

    /// Selects everything, caret at the end.
    pub fn select_all(&mut self) {
        self.anchor = 0;
        self.caret = self.text.len();
    }

    fn prev_boundary(&self, from: usize) -> usize {
        self.text
            .get(..from)
            .and_then(|s| s.char_indices().next_back())
            .map_or(0, |(i, _)| i)
    }

    fn next_boundary(&self, from: usize) -> usize {
        self.text
            .get(from..)
            .and_then(|s| s.chars().next())
            .map_or(self.text.len(), |c| from + c.len_utf8())
    }

    fn char_before(&self, at: usize) -> Option<char> {
        self.text.get(..at).and_then(|s| s.chars().next_back())
    }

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

    /// Moves one char (or word) left; without `extend`, a selection collapses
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

    /// Moves one char (or word) right; without `extend`, a selection collapses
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
        self.caret = r.start;
        self.anchor = r.start;
        true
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
        self.caret = sel.start + ins.len();
        self.anchor = self.caret;
        true
    }

    /// Backspace: deletes the selection, else the char (or word) before the caret.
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
        self.caret = from;
        self.anchor = from;
        true
    }

    /// Delete: deletes the selection, else the char (or word) after the caret.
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
