//! Per-widget invalidation flags.
//!
//! Naming follows one scheme: `request_*` means *this* widget asked for the
//! pass; `needs_*` means this widget **or a descendant** did, so a pass can skip
//! every subtree whose root does not need it. Requests are merged upward by the
//! tree whenever they are set.

/// A snapshot of one widget's invalidation flags (see the module docs).
#[derive(Clone, Copy, Default, PartialEq, Eq)]
pub struct WidgetFlags(u8);

impl WidgetFlags {
    pub(crate) const REQUEST_LAYOUT: u8 = 1;
    pub(crate) const NEEDS_LAYOUT: u8 = 1 << 1;
    pub(crate) const REQUEST_PAINT: u8 = 1 << 2;
    pub(crate) const NEEDS_PAINT: u8 = 1 << 3;
    pub(crate) const REQUEST_ACCESSIBILITY: u8 = 1 << 4;
    pub(crate) const NEEDS_ACCESSIBILITY: u8 = 1 << 5;
    pub(crate) const REQUEST_ANIM: u8 = 1 << 6;
    pub(crate) const NEEDS_ANIM: u8 = 1 << 7;

    pub(crate) const LAYOUT: u8 = Self::REQUEST_LAYOUT | Self::NEEDS_LAYOUT;
    pub(crate) const PAINT: u8 = Self::REQUEST_PAINT | Self::NEEDS_PAINT;
    pub(crate) const ACCESSIBILITY: u8 = Self::REQUEST_ACCESSIBILITY | Self::NEEDS_ACCESSIBILITY;
    pub(crate) const ANIM: u8 = Self::REQUEST_ANIM | Self::NEEDS_ANIM;

    pub(crate) fn has(self, bits: u8) -> bool {
        self.0 & bits != 0
    }

    pub(crate) fn insert(&mut self, bits: u8) {
        self.0 |= bits;
    }

    pub(crate) fn remove(&mut self, bits: u8) {
        self.0 &= !bits;
    }

    /// The `needs_*` bits implied by a set of `request_*` bits.
    pub(crate) fn needs_for(request: u8) -> u8 {
        let mut n = 0;
        if request & Self::REQUEST_LAYOUT != 0 {
            n |= Self::NEEDS_LAYOUT;
        }
        if request & Self::REQUEST_PAINT != 0 {
            n |= Self::NEEDS_PAINT;
        }
        if request & Self::REQUEST_ACCESSIBILITY != 0 {
            n |= Self::NEEDS_ACCESSIBILITY;
        }
        if request & Self::REQUEST_ANIM != 0 {
            n |= Self::NEEDS_ANIM;
        }
        n
    }

    /// This widget asked to be laid out again.
    pub fn request_layout(self) -> bool {
        self.has(Self::REQUEST_LAYOUT)
    }
    /// This widget or a descendant must be laid out again.
    pub fn needs_layout(self) -> bool {
        self.has(Self::NEEDS_LAYOUT)
    }
    /// This widget asked to be repainted.
    pub fn request_paint(self) -> bool {
        self.has(Self::REQUEST_PAINT)
    }
    /// This widget or a descendant must be repainted.
    pub fn needs_paint(self) -> bool {
        self.has(Self::NEEDS_PAINT)
    }
    /// This widget's accessibility node changed.
    pub fn request_accessibility(self) -> bool {
        self.has(Self::REQUEST_ACCESSIBILITY)
    }
    /// This widget's or a descendant's accessibility node changed.
    pub fn needs_accessibility(self) -> bool {
        self.has(Self::NEEDS_ACCESSIBILITY)
    }
    /// This widget asked for an animation frame (its
    /// [`Widget::on_anim_frame`](crate::Widget::on_anim_frame) runs at the
    /// next [`Ui::advance`](crate::Ui::advance)).
    pub fn request_anim_frame(self) -> bool {
        self.has(Self::REQUEST_ANIM)
    }
    /// This widget or a descendant asked for an animation frame.
    pub fn needs_anim(self) -> bool {
        self.has(Self::NEEDS_ANIM)
    }
}

impl std::fmt::Debug for WidgetFlags {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("WidgetFlags")
            .field("request_layout", &self.request_layout())
            .field("needs_layout", &self.needs_layout())
            .field("request_paint", &self.request_paint())
            .field("needs_paint", &self.needs_paint())
            .field("request_accessibility", &self.request_accessibility())
            .field("needs_accessibility", &self.needs_accessibility())
            .field("request_anim_frame", &self.request_anim_frame())
            .field("needs_anim", &self.needs_anim())
            .finish()
    }
}
