//! Clipboard hooks: the host decides where copied text goes (the OS
//! clipboard through its windowing crate, a game-wide buffer, nothing).

use std::cell::RefCell;
use std::rc::Rc;

/// Host-provided clipboard used by [`TextInput`](super::TextInput) for
/// Ctrl+C / Ctrl+X / Ctrl+V.
pub trait Clipboard {
    /// The text to paste, if any.
    fn get(&mut self) -> Option<String>;
    /// Stores copied or cut text.
    fn set(&mut self, text: &str);
}

/// An in-memory clipboard. Clones share one buffer, so several text inputs
/// (or the app) can exchange text through it.
#[derive(Clone, Debug, Default)]
pub struct MemoryClipboard(Rc<RefCell<String>>);

impl MemoryClipboard {
    /// An empty clipboard.
    pub fn new() -> MemoryClipboard {
        MemoryClipboard::default()
    }

    /// The current contents.
    pub fn contents(&self) -> String {
        self.0.borrow().clone()
    }
}

impl Clipboard for MemoryClipboard {
    fn get(&mut self) -> Option<String> {
        let s = self.0.borrow();
        (!s.is_empty()).then(|| s.clone())
    }

    fn set(&mut self, text: &str) {
        let mut s = self.0.borrow_mut();
        s.clear();
        s.push_str(text);
    }
}
