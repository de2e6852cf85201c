//! Clipboard hooks: the host decides where copied text goes (the OS
//! clipboard through its windowing crate, a game-wide buffer, nothing).

use std::sync::{Arc, Mutex, MutexGuard};

/// Host-provided clipboard used by [`TextInput`](super::TextInput) for
/// Ctrl+C / Ctrl+X / Ctrl+V. `Send`, like every widget that holds one.
pub trait Clipboard: Send {
    /// The text to paste, if any.
    fn get(&mut self) -> Option<String>;
    /// Stores copied or cut text.
    fn set(&mut self, text: &str);
}

/// An in-memory clipboard. Clones share one buffer, so several text inputs
/// (or the app) can exchange text through it, also across threads.
#[derive(Clone, Debug, Default)]
pub struct MemoryClipboard(Arc<Mutex<String>>);

impl MemoryClipboard {
    /// An empty clipboard.
    pub fn new() -> Self {
        Self::default()
    }

    /// The current contents.
    pub fn contents(&self) -> String {
        self.lock().clone()
    }

    /// The buffer. A thread that panicked while holding it cannot have left
    /// a half-written `String` (every write is one `clear` + `push_str`), so
    /// a poisoned lock is used as is.
    fn lock(&self) -> MutexGuard<'_, String> {
        self.0
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }
}

impl Clipboard for MemoryClipboard {
    fn get(&mut self) -> Option<String> {
        let s = self.lock();
        (!s.is_empty()).then(|| s.clone())
    }

    fn set(&mut self, text: &str) {
        let mut s = self.lock();
        s.clear();
        s.push_str(text);
    }
}
