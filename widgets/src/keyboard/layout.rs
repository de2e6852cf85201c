//! The keyboard's pages: which key sits in which slot. Both pages share one
//! slot structure (rows of 11, 11, 11 and 4 keys), so switching pages
//! relabels the same key widgets.

use diegetic::Key;

/// Which set of keys is shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum KeyboardPage {
    /// QWERTY letters (with Shift and Caps).
    Letters,
    /// Digits and symbols.
    Symbols,
}

/// What a key does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum KeyKind {
    /// Types this character (upper-cased while shifted).
    Char(char),
    /// Sends this key (press and release), like a physical key.
    Key(Key),
    /// Types a space.
    Space,
    /// Cycles Shift: off → once → locked (Caps) → off.
    Shift,
    /// Switches to a page.
    Page(KeyboardPage),
}

/// One slot: what it does and how wide it is (key units).
pub(crate) type Slot = (KeyKind, f32);

/// Key counts of the rows, top to bottom.
pub(crate) const ROWS: [usize; 4] = [11, 11, 11, 4];

/// Widest row, key units.
pub(crate) const ROW_UNITS: f32 = 11.0;

fn chars(s: &str) -> impl Iterator<Item = Slot> + '_ {
    s.chars().map(|c| (KeyKind::Char(c), 1.0))
}

/// The 37 slots of `page`, row by row.
pub(crate) fn slots(page: KeyboardPage) -> Vec<Slot> {
    use KeyKind::*;
    let back = (Key(diegetic::Key::Backspace), 1.0);
    let enter = (Key(diegetic::Key::Enter), 1.0);
    let bottom = |to: KeyboardPage| {
        [
            (Page(to), 2.0),
            (Key(diegetic::Key::ArrowLeft), 1.5),
            (Space, 6.0),
            (Key(diegetic::Key::ArrowRight), 1.5),
        ]
    };
    let mut v: Vec<Slot> = Vec::with_capacity(37);
    match page {
        KeyboardPage::Letters => {
            v.extend(chars("qwertyuiop"));
            v.push(back);
            v.extend(chars("asdfghjkl'"));
            v.push(enter);
            v.push((Shift, 1.0));
            v.extend(chars("zxcvbnm,.?"));
            v.extend(bottom(KeyboardPage::Symbols));
        }
        KeyboardPage::Symbols => {
            v.extend(chars("1234567890"));
            v.push(back);
            v.extend(chars("@#$%&*-+()"));
            v.push(enter);
            v.extend(chars("~!\":;/\\_=<>"));
            v.extend(bottom(KeyboardPage::Letters));
        }
    }
    v
}

/// The label shown on a key (and its accessible name's short form).
pub(crate) fn label(kind: KeyKind, shifted: bool, caps: bool) -> String {
    match kind {
        KeyKind::Char(c) if shifted => c.to_uppercase().collect(),
        KeyKind::Char(c) => c.to_string(),
        KeyKind::Key(diegetic::Key::Backspace) => "⌫".into(),
        KeyKind::Key(diegetic::Key::Enter) => "⏎".into(),
        KeyKind::Key(diegetic::Key::ArrowLeft) => "←".into(),
        KeyKind::Key(diegetic::Key::ArrowRight) => "→".into(),
        KeyKind::Key(_) => "?".into(),
        KeyKind::Space => "space".into(),
        KeyKind::Shift if caps => "⇪".into(),
        KeyKind::Shift => "⇧".into(),
        KeyKind::Page(KeyboardPage::Symbols) => "?123".into(),
        KeyKind::Page(KeyboardPage::Letters) => "ABC".into(),
    }
}

/// The accessible name a screen reader speaks for a key.
pub(crate) fn spoken(kind: KeyKind, shifted: bool, caps: bool) -> String {
    match kind {
        KeyKind::Char(' ') | KeyKind::Space => "Space".into(),
        KeyKind::Char(_) => label(kind, shifted, caps),
        KeyKind::Key(diegetic::Key::Backspace) => "Backspace".into(),
        KeyKind::Key(diegetic::Key::Enter) => "Enter".into(),
        KeyKind::Key(diegetic::Key::ArrowLeft) => "Left".into(),
        KeyKind::Key(diegetic::Key::ArrowRight) => "Right".into(),
        KeyKind::Key(k) => format!("{k:?}"),
        KeyKind::Shift if caps => "Caps Lock".into(),
        KeyKind::Shift => "Shift".into(),
        KeyKind::Page(KeyboardPage::Symbols) => "Symbols".into(),
        KeyKind::Page(KeyboardPage::Letters) => "Letters".into(),
    }
}
