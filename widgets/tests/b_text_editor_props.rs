//! Property test of the editing model against a char-vector oracle: random
//! edit sequences over text with multi-byte chars never panic, keep the text
//! valid with caret and anchor on char boundaries, and match the oracle.

use diegetic_widgets::TextEditor;
use proptest::prelude::*;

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
    fn sel(&self) -> (usize, usize) {
        (self.caret.min(self.anchor), self.caret.max(self.anchor))
    }
    fn word_left(&self, mut i: usize) -> usize {
        while i > 0 && class(self.chars[i - 1]) == Class::Space {
            i -= 1;
        }
        if i > 0 {
            let k = class(self.chars[i - 1]);
            while i > 0 && class(self.chars[i - 1]) == k {
                i -= 1;
            }
        }
        i
    }
    fn word_right(&self, mut i: usize) -> usize {
        let n = self.chars.len();
        if i < n && class(self.chars[i]) != Class::Space {
            let k = class(self.chars[i]);
            while i < n && class(self.chars[i]) == k {
                i += 1;
            }
        }
        while i < n && class(self.chars[i]) == Class::Space {
            i += 1;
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
        self.caret = a;
        self.anchor = a;
        true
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
                self.caret = a + n;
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
                        self.caret.saturating_sub(1)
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
                        (self.caret + 1).min(self.chars.len())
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
                    self.caret.saturating_sub(1)
                };
                self.chars.drain(from..self.caret);
                self.go(from, false);
            }
            Op::Delete(w) => {
                if self.delete_sel() {
                    return;
                }
                let to = if *w {
                    self.word_right(self.caret)
                } else {
                    (self.caret + 1).min(self.chars.len())
                };
                self.chars.drain(self.caret..to);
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
