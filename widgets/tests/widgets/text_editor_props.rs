//! Property test of the editing model against a char-vector oracle: random
//! edit sequences over text with multi-byte chars, combining marks, flags and
//! ZWJ emoji never panic, keep caret and anchor on grapheme cluster
//! boundaries, and match the oracle (which steps over clusters by char index;
//! only the cluster boundaries themselves come from unicode-segmentation).

use diegetic_widgets::TextEditor;
use proptest::prelude::*;
use unicode_segmentation::UnicodeSegmentation;

#[derive(Clone, Debug)]
enum Op {
    Insert(String),
    Left(bool, bool),
    Right(bool, bool),
    Home(bool),
    End(bool),
    Backspace(bool),
    Delete(bool),
    SelectAll,
    SetCaret(usize, bool),
}

fn text() -> impl Strategy<Value = String> {
    proptest::collection::vec(
        prop_oneof![
            Just('a'),
            Just('Z'),
            Just(' '),
            Just(','),
            Just('é'),
            Just('日'),
            Just('🚀'),
            Just('\u{301}'),
            Just('_'),
            Just('\n'),
            // Regional indicators (pairs make flags), ZWJ, skin tone, Hangul jamo.
            Just('\u{1F1FA}'),
            Just('\u{1F1F8}'),
            Just('\u{200D}'),
            Just('\u{1F3FD}'),
            Just('\u{1100}'),
            Just('\u{1161}'),
        ],
        0..6,
    )
    .prop_map(|v| v.into_iter().collect())
}

fn op() -> impl Strategy<Value = Op> {
    prop_oneof![
        text().prop_map(Op::Insert),
        (any::<bool>(), any::<bool>()).prop_map(|(w, s)| Op::Left(w, s)),
        (any::<bool>(), any::<bool>()).prop_map(|(w, s)| Op::Right(w, s)),
        any::<bool>().prop_map(Op::Home),
        any::<bool>().prop_map(Op::End),
        any::<bool>().prop_map(Op::Backspace),
        any::<bool>().prop_map(Op::Delete),
        Just(Op::SelectAll),
        (0usize..40, any::<bool>()).prop_map(|(b, e)| Op::SetCaret(b, e)),
    ]
}

/// The oracle: chars in a vector, caret and anchor as char indices.
/// Movement goes from cluster boundary to cluster boundary.
#[derive(Clone, Debug)]
struct Model {
    chars: Vec<char>,
    caret: usize,
    anchor: usize,
    max: Option<usize>,
}

#[derive(PartialEq, Clone, Copy)]
enum Class {
    Space,
    Word,
    Punct,
}

fn class(c: char) -> Class {
    if c.is_whitespace() {
        Class::Space
    } else if c.is_alphanumeric() || c == '_' {
        Class::Word
    } else {
        Class::Punct
    }
}

impl Model {
    /// Grapheme cluster boundaries as char indices, 0 and the end included.
    fn bounds(&self) -> Vec<usize> {
        let s: String = self.chars.iter().collect();
        let mut b: Vec<usize> = s
            .grapheme_indices(true)
            .map(|(i, _)| s[..i].chars().count())
            .collect();
        b.push(self.chars.len());
        b
    }
    fn prev(&self, i: usize) -> usize {
        self.bounds().into_iter().rfind(|&b| b < i).unwrap_or(0)
    }
    fn next(&self, i: usize) -> usize {
        let n = self.chars.len();
        self.bounds().into_iter().find(|&b| b > i).unwrap_or(n)
    }
    fn at_or_before(&self, i: usize) -> usize {
        self.bounds().into_iter().rfind(|&b| b <= i).unwrap_or(0)
    }
    fn at_or_after(&self, i: usize) -> usize {
        let n = self.chars.len();
        self.bounds().into_iter().find(|&b| b >= i).unwrap_or(n)
    }
    /// Class of the cluster before / after boundary `i` (its first char).
    fn class_before(&self, i: usize) -> Option<Class> {
        (i > 0).then(|| class(self.chars[self.prev(i)]))
    }
    fn class_after(&self, i: usize) -> Option<Class> {
        self.chars.get(i).map(|&c| class(c))
    }
    fn sel(&self) -> (usize, usize) {
        (self.caret.min(self.anchor), self.caret.max(self.anchor))
    }
    fn word_left(&self, mut i: usize) -> usize {
        while self.class_before(i) == Some(Class::Space) {
            i = self.prev(i);
        }
        if let Some(k) = self.class_before(i) {
            while self.class_before(i) == Some(k) {
                i = self.prev(i);
            }
        }
        i
    }
    fn word_right(&self, mut i: usize) -> usize {
        if let Some(k) = self.class_after(i)
            && k != Class::Space
        {
            while self.class_after(i) == Some(k) {
                i = self.next(i);
            }
        }
        while self.class_after(i) == Some(Class::Space) {
            i = self.next(i);
        }
        i
    }
    fn go(&mut self, to: usize, extend: bool) {
        self.caret = to;
        if !extend {
            self.anchor = to;
        }
    }
    fn delete_sel(&mut self) -> bool {
        let (a, b) = self.sel();
        if a == b {
            return false;
        }
        self.chars.drain(a..b);
        self.collapse(a);
        true
    }
    fn collapse(&mut self, i: usize) {
        let b = self.at_or_before(i);
        self.caret = b;
        self.anchor = b;
    }
    fn apply(&mut self, op: &Op) {
        match op {
            Op::Insert(s) => {
                let clean: Vec<char> = s.chars().filter(|c| !c.is_control()).collect();
                let (a, b) = self.sel();
                let room = self
                    .max
                    .map_or(usize::MAX, |m| m.saturating_sub(self.chars.len() - (b - a)));
                let ins: Vec<char> = clean.into_iter().take(room).collect();
                if ins.is_empty() {
                    return;
                }
                let n = ins.len();
                self.chars.splice(a..b, ins);
                self.caret = self.at_or_after(a + n);
                self.anchor = self.caret;
            }
            Op::Left(w, s) => {
                if !s && !w && self.caret != self.anchor {
                    let a = self.sel().0;
                    self.go(a, false);
                } else {
                    let to = if *w {
                        self.word_left(self.caret)
                    } else {
                        self.prev(self.caret)
                    };
                    self.go(to, *s);
                }
            }
            Op::Right(w, s) => {
                if !s && !w && self.caret != self.anchor {
                    let b = self.sel().1;
                    self.go(b, false);
                } else {
                    let to = if *w {
                        self.word_right(self.caret)
                    } else {
                        self.next(self.caret)
                    };
                    self.go(to, *s);
                }
            }
            Op::Home(s) => self.go(0, *s),
            Op::End(s) => self.go(self.chars.len(), *s),
            Op::Backspace(w) => {
                if self.delete_sel() {
                    return;
                }
                let from = if *w {
                    self.word_left(self.caret)
                } else {
                    self.prev(self.caret)
                };
                self.chars.drain(from..self.caret);
                self.collapse(from);
            }
            Op::Delete(w) => {
                if self.delete_sel() {
                    return;
                }
                let to = if *w {
                    self.word_right(self.caret)
                } else {
                    self.next(self.caret)
                };
                self.chars.drain(self.caret..to);
                self.collapse(self.caret);
            }
            Op::SelectAll => {
                self.anchor = 0;
                self.caret = self.chars.len();
            }
            Op::SetCaret(..) => {}
        }
    }
}

fn byte_to_char(s: &str, b: usize) -> usize {
    s[..b].chars().count()
}

proptest! {
    #[test]
    fn edits_match_the_char_oracle(
        start in text(),
        max in prop::option::of(0usize..8),
        ops in proptest::collection::vec(op(), 0..40),
    ) {
        let mut e = TextEditor::new(&start);
        e.set_max_chars(max);
        let mut m = Model {
            chars: e.text().chars().collect(),
            caret: e.text().chars().count(),
            anchor: 0,
            max,
        };
        m.caret = byte_to_char(e.text(), e.caret());
        m.anchor = byte_to_char(e.text(), e.anchor());
        for op in &ops {
            match op {
                Op::Insert(s) => { e.insert(s); }
                Op::Left(w, s) => e.move_left(*w, *s),
                Op::Right(w, s) => e.move_right(*w, *s),
                Op::Home(s) => e.move_home(*s),
                Op::End(s) => e.move_end(*s),
                Op::Backspace(w) => { e.backspace(*w); }
                Op::Delete(w) => { e.delete_forward(*w); }
                Op::SelectAll => e.select_all(),
                Op::SetCaret(b, ext) => {
                    // Any byte, boundary or not: the editor snaps back.
                    e.set_caret(*b, *ext);
                    m.caret = byte_to_char(e.text(), e.caret());
                    if !ext { m.anchor = m.caret; }
                }
            }
            m.apply(op);
            let t = e.text();
            prop_assert!(t.is_char_boundary(e.caret()) && t.is_char_boundary(e.anchor()));
            let on_cluster = |b: usize| b == t.len() || t.grapheme_indices(true).any(|(i, _)| i == b);
            prop_assert!(on_cluster(e.caret()) && on_cluster(e.anchor()), "inside a cluster after {:?}", op);
            prop_assert!(e.caret() <= t.len() && e.anchor() <= t.len());
            prop_assert_eq!(t.chars().collect::<Vec<_>>(), m.chars.clone(), "after {:?}", op);
            prop_assert_eq!(byte_to_char(t, e.caret()), m.caret, "caret after {:?}", op);
            prop_assert_eq!(byte_to_char(t, e.anchor()), m.anchor, "anchor after {:?}", op);
            prop_assert!(!t.chars().any(|c| c.is_control()));
            if let Some(mx) = max {
                prop_assert!(t.chars().count() <= mx);
            }
            let _ = e.selected_text();
        }
    }
}
