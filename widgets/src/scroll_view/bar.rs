//! The scrollbar pieces: a track and a thumb. Both only paint and take hits
//! (so presses on them do not reach the content); the owning scroll view
//! does all the dragging.

use diegetic::{BoxConstraints, Color, LayoutCtx, PaintCtx, Size, Widget};

use crate::Theme;

/// The groove a thumb slides in.
pub(crate) struct ScrollTrack {
    color: Color,
}

impl ScrollTrack {
    pub(crate) fn new(theme: &Theme) -> Self {
        Self {
            color: theme.border.with_opacity(0.35),
        }
    }
}

impl Widget for ScrollTrack {
    fn layout(&mut self, _cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        bc.min
    }

    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let r = cx.rect();
        let radius = r.width().min(r.height()) / 2.0;
        cx.painter().fill_rounded_rect(r, radius, self.color);
    }

    fn accepts_pointer(&self) -> bool {
        true
    }
}

/// The draggable handle; brighter while hovered or dragged.
pub(crate) struct ScrollThumb {
    rest: Color,
    hot: Color,
}

impl ScrollThumb {
    pub(crate) fn new(theme: &Theme) -> Self {
        Self {
            rest: theme.text_dim,
            hot: theme.accent,
        }
    }
}

impl Widget for ScrollThumb {
    fn layout(&mut self, _cx: &mut LayoutCtx<'_>, bc: BoxConstraints) -> Size {
        bc.min
    }

    fn paint(&mut self, cx: &mut PaintCtx<'_>) {
        let r = cx.rect();
        let radius = r.width().min(r.height()) / 2.0;
        let color = if cx.is_pressed() || cx.is_hovered() {
            self.hot
        } else {
            self.rest
        };
        cx.painter().fill_rounded_rect(r, radius, color);
    }

    fn accepts_pointer(&self) -> bool {
        true
    }
}
