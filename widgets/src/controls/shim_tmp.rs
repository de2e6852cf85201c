#![allow(dead_code, missing_docs)]
// TEMPORARY until `integrate` lands; deleted at the merge.
use diegetic::{LayoutCtx, PaintCtx, Painter, TextSystem};
thread_local! { static TS: &'static TextSystem = Box::leak(Box::new(TextSystem::new())); }
pub(crate) trait LayoutShim {
    fn text(&self) -> &'static TextSystem;
}
impl LayoutShim for LayoutCtx<'_> {
    fn text(&self) -> &'static TextSystem {
        TS.with(|t| *t)
    }
}
pub(crate) trait PaintShim {
    fn painter(&mut self) -> &mut Painter<'static>;
}
impl PaintShim for PaintCtx<'_> {
    fn painter(&mut self) -> &mut Painter<'static> {
        unreachable!("no painter before integrate")
    }
}
