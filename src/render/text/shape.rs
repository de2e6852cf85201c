//! Shaping: text → glyph ids, advances and placements, for a chain of fonts
//! at one size, in every script.
//!
//! Each paragraph (split at `'\n'`) is resolved into bidirectional levels
//! (UAX #9, `unicode-bidi`), itemized into runs of one level, one script and
//! one font (the first font of the chain that has the character: fallback),
//! and every run is shaped by harfrust (the HarfBuzz port: the font's GSUB
//! and GPOS give joining forms, conjuncts, marks, ligatures and kerning).
//! Glyphs are kept in **logical order** with their level, so line breaking
//! works on the text's order and each line is put in visual order when it is
//! laid out ([`super::layout`]). Break opportunities come from UAX #14
//! (`unicode-linebreak`); Thai, Lao, Khmer and Myanmar, which UAX #14 leaves
//! to a dictionary, may break between any two clusters (see
//! [`complex_context`]). fontdue rasterizes the glyphs by id.

use std::ops::Range;

use smallvec::SmallVec;

use super::word_cache::{CachedGlyph, WordCache, WordKey};

use super::FontId;

/// What a shaped glyph is, for line breaking and drawing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum GlyphKind {
    /// Visible (or potentially visible) glyph.
    Ink,
    /// A break opportunity after it: space or tab.
    Space,
}

/// One glyph of shaped text. Units are texels at the shaped size.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ShapedGlyph {
    /// Byte offset of the glyph's cluster (its first character) in the text.
    pub byte: u32,
    pub glyph: u16,
    /// The font the glyph is from (the chain's first that had the text).
    pub font: FontId,
    /// Advance, kerning included (GPOS or `kern`).
    pub advance: f32,
    pub kind: GlyphKind,
    /// Bidi embedding level (odd: right-to-left).
    pub level: u8,
    /// A line may break before this glyph (UAX #14; always false inside a
    /// cluster and for the glyph after a space, which breaks after itself).
    pub break_before: bool,
    /// Bitmap placement relative to the pen origin on the baseline, y down,
    /// the shaper's offset (marks) included.
    pub left: i32,
    pub top: i32,
    pub width: u32,
    pub height: u32,
}

/// A glyph's exact outline box and where its outline sits. Only text along a
/// path needs it, so it is collected beside the shaping on request rather
/// than kept in every [`ShapedGlyph`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct OutlineBox {
    /// `(left, top, width, height)` relative to the pen origin, y down,
    /// texels, the shaper's offset included (the bitmap box of its
    /// [`ShapedGlyph`] is this rounded out).
    pub ink: (f32, f32, f32, f32),
    /// The shaper's offset of the outline from the pen (a mark placed over
    /// its base), texels, y down.
    pub offset: (f32, f32),
}

/// One paragraph of shaped text: its glyphs and its direction.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Paragraph {
    pub glyphs: Range<usize>,
    /// Right-to-left base direction (then [`TextAlign::Start`](super::TextAlign::Start) is the right).
    pub rtl: bool,
}

/// Text shaped at one size, split into paragraphs at `'\n'`.
#[derive(Clone, Debug)]
pub(crate) struct ShapedText {
    /// The primary font (the style's; glyphs name their own).
    pub font: FontId,
    pub px: f32,
    pub glyphs: Vec<ShapedGlyph>,
    /// At least one (possibly empty). Most text is one paragraph, kept inline.
    pub paragraphs: SmallVec<[Paragraph; 1]>,
    /// Primary font ascent above the baseline, texels (positive).
    pub ascent: f32,
    /// Primary font descent below the baseline, texels (negative).
    pub descent: f32,
    pub line_gap: f32,
    /// Length of the source text in bytes.
    pub text_len: u32,
}

/// Base direction of a paragraph.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum TextDirection {
    /// From the first strong character (UAX #9 P2–P3); left-to-right when
    /// there is none.
    #[default]
    Auto,
    /// Left-to-right (English, Hindi, Chinese…).
    Ltr,
    /// Right-to-left (Arabic, Hebrew…).
    Rtl,
}

/// A font of the fallback chain, as the shaper needs it.
#[derive(Clone, Copy)]
pub(crate) struct ChainFont<'a> {
    pub id: FontId,
    pub raster: &'a fontdue::Font,
    pub shaper: &'a harfrust::Font,
    /// No lookup of the font sees the space glyph (`space_context`): its
    /// Latin runs may be shaped word by word.
    pub inert_space: bool,
}

/// The ellipsis of one font at one size: "…", or "..." when the font lacks
/// it. Looked up when a layout ellipsizes rather than kept with every
/// shaping; the three dots are one glyph repeated, stored once.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Ellipsis {
    glyph: ShapedGlyph,
    count: u8,
}

impl Ellipsis {
    /// Its glyphs, in order.
    pub(crate) fn glyphs(&self) -> impl Iterator<Item = &ShapedGlyph> + Clone {
        std::iter::repeat_n(&self.glyph, usize::from(self.count))
    }

    /// How many glyphs [`Ellipsis::glyphs`] yields.
    pub(crate) fn len(&self) -> usize {
        usize::from(self.count)
    }
}

/// The ellipsis ending text of `text_len` bytes shaped with `font` at `px`
/// texels (its glyphs' source byte is `text_len`).
pub(crate) fn ellipsis(id: FontId, font: &fontdue::Font, px: f32, text_len: u32) -> Ellipsis {
    let ell = font.lookup_glyph_index('…');
    let (index, count) = if ell != 0 {
        (ell, 1)
    } else {
        (font.lookup_glyph_index('.'), 3)
    };
    let (mut glyph, _) = glyph_for(font, index, px);
    glyph.byte = text_len;
    glyph.font = id;
    Ellipsis { glyph, count }
}

/// The metrics of glyph `index` at `px` texels (an ink glyph at byte 0 of
/// font 0, level 0: the caller fills those in) and its outline box.
fn glyph_for(font: &fontdue::Font, index: u16, px: f32) -> (ShapedGlyph, OutlineBox) {
    let m = font.metrics_indexed(index, px);
    let height = u32::try_from(m.height).unwrap_or(u32::MAX);
    let glyph = ShapedGlyph {
        byte: 0,
        glyph: index,
        font: FontId::DEFAULT,
        advance: if m.advance_width.is_finite() {
            m.advance_width
        } else {
            0.0
        },
        kind: GlyphKind::Ink,
        level: 0,
        break_before: false,
        left: m.xmin,
        top: -(m
            .ymin
            .saturating_add(i32::try_from(height).unwrap_or(i32::MAX))),
        width: u32::try_from(m.width).unwrap_or(u32::MAX),
        height,
    };
    let b = m.bounds;
    let v = (b.xmin, -(b.ymin + b.height), b.width, b.height);
    let ink = if v.0.is_finite() && v.1.is_finite() && v.2.is_finite() && v.3.is_finite() {
        v
    } else {
        (0.0, 0.0, 0.0, 0.0)
    };
    let outline = OutlineBox {
        ink,
        offset: (0.0, 0.0),
    };
    (glyph, outline)
}

/// Whether `c` belongs to the scripts UAX #14 leaves to a dictionary
/// (class SA: Thai, Lao, Khmer, Myanmar, Tai Tham…). No dictionary ships
/// here (ICU's Thai one alone is ~0.5 MB): such text may break between any
/// two clusters, which keeps a Thai label inside its width at the cost of
/// breaks inside words. Menus are short; a paragraph of Thai prose would
/// want the dictionary.
fn complex_context(c: char) -> bool {
    u32::from(c) >= 0x0E00
        && unicode_linebreak::break_property(u32::from(c))
            == unicode_linebreak::BreakClass::ComplexContext
}

/// Whether a paragraph needs the bidi algorithm: any right-to-left letter
/// or explicit direction control (everything below U+0590 is neither).
fn needs_bidi(text: &str) -> bool {
    use unicode_bidi::BidiClass::{AL, FSI, LRE, LRI, LRO, PDF, PDI, R, RLE, RLI, RLO};
    text.chars().any(|c| {
        c >= '\u{590}'
            && matches!(
                unicode_bidi::bidi_class(c),
                R | AL | RLE | RLO | RLI | LRE | LRO | LRI | FSI | PDF | PDI
            )
    })
}

/// The Unicode script of `c`; ASCII without the table (letters are Latin,
/// the rest Common, as Scripts.txt says).
fn char_script(c: char) -> harfrust::Script {
    if c.is_ascii() {
        if c.is_ascii_alphabetic() {
            harfrust::Script::LATIN
        } else {
            harfrust::Script::COMMON
        }
    } else {
        harfrust::unicode::script(u32::from(c))
    }
}

/// The script a run takes from a character of script `s`: none for those
/// that take their neighbour's script and font — marks, joiners, variation
/// selectors (script Inherited), and Common ones (spaces, punctuation,
/// digits) when the current font has them.
fn script_of_class(s: harfrust::Script) -> Option<harfrust::Script> {
    (s != harfrust::Script::COMMON
        && s != harfrust::Script::INHERITED
        && s != harfrust::Script::UNKNOWN)
        .then_some(s)
}

/// Compiled shaping plans (the font's GSUB / GPOS lookups chosen for one
/// script and direction), shared by all text of a [`TextSystem`](super::TextSystem):
/// compiling one costs more than shaping a menu label, and a UI meets a
/// handful of (font, script, direction) triples. Bounded: past
/// [`PlanCache::MAX`] plans it starts over.
#[derive(Default)]
pub(crate) struct PlanCache {
    plans: std::sync::Mutex<Vec<PlanEntry>>,
}

/// A plan and what it was compiled for.
type PlanEntry = (
    FontId,
    harfrust::Direction,
    Option<harfrust::Script>,
    std::sync::Arc<harfrust::ShapePlan>,
);

impl std::fmt::Debug for PlanCache {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let n = self.plans.lock().map_or(0, |p| p.len());
        write!(f, "PlanCache({n} plans)")
    }
}

impl PlanCache {
    /// Most plans kept.
    pub(crate) const MAX: usize = 64;

    fn get(
        &self,
        font: &ChainFont<'_>,
        direction: harfrust::Direction,
        script: Option<harfrust::Script>,
    ) -> std::sync::Arc<harfrust::ShapePlan> {
        // A poisoned lock only means another thread panicked mid-insert:
        // the plans in it are whole (pushed after being built).
        let mut plans = self
            .plans
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        if let Some((.., plan)) = plans
            .iter()
            .find(|(f, d, s, _)| *f == font.id && *d == direction && *s == script)
        {
            return std::sync::Arc::clone(plan);
        }
        let plan = std::sync::Arc::new(harfrust::ShapePlan::new(
            font.shaper,
            direction,
            script,
            None,
            &[],
        ));
        if plans.len() >= Self::MAX {
            plans.clear();
        }
        plans.push((font.id, direction, script, std::sync::Arc::clone(&plan)));
        plan
    }
}

/// Reusable shaping state (harfrust's buffer), one per shaping call site.
pub(crate) struct Shaper<'p> {
    buffer: harfrust::Buffer,
    plans: &'p PlanCache,
    /// Where words are cached; `None` shapes every run whole.
    words: Option<&'p WordCache>,
    /// The glyphs of the piece being shaped (reused).
    piece: Vec<CachedGlyph>,
    /// One word's glyphs on their way into the cache (reused).
    word_glyphs: Vec<CachedGlyph>,
}

impl std::fmt::Debug for Shaper<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Shaper")
    }
}

/// A run to shape: a byte range of the paragraph, its level, script, font.
struct Run {
    bytes: Range<usize>,
    level: u8,
    script: Option<harfrust::Script>,
    font: usize,
}

/// Splits `para` into runs of one level, script and font. `levels` is one
/// per byte (empty: all 0).
fn itemize(para: &str, levels: &[u8], chain: &[ChainFont<'_>], runs: &mut Vec<Run>) {
    runs.clear();
    let covers = |f: usize, c: char| {
        chain
            .get(f)
            .is_some_and(|cf| cf.raster.lookup_glyph_index(c) != 0)
    };
    for (i, c) in para.char_indices() {
        let level = levels.get(i).copied().unwrap_or(0);
        let class = char_script(c);
        let script = script_of_class(class);
        let follows = class == harfrust::Script::INHERITED
            || matches!(c, '\u{200c}' | '\u{200d}' | '\u{fe00}'..='\u{fe0f}');
        if let Some(run) = runs.last_mut().filter(|r| r.level == level) {
            let same_script = match (script, run.script) {
                (None, _) => true,
                (Some(s), Some(r)) => s == r,
                (Some(_), None) => true,
            };
            // Marks stay with their base; others stay in the run when its
            // font has them (a space between Arabic words is Arabic).
            if same_script && (follows || covers(run.font, c)) {
                if run.script.is_none() {
                    run.script = script;
                }
                run.bytes.end = i + c.len_utf8();
                continue;
            }
        }
        let font = (0..chain.len()).find(|&f| covers(f, c)).unwrap_or(0);
        runs.push(Run {
            bytes: i..i + c.len_utf8(),
            level,
            script,
            font,
        });
    }
}

impl<'p> Shaper<'p> {
    /// A shaper drawing its plans from `plans` and its words from `words`
    /// (`None`: no word cache).
    pub(crate) fn new(plans: &'p PlanCache, words: Option<&'p WordCache>) -> Self {
        Self {
            buffer: harfrust::Buffer::new(),
            plans,
            words,
            piece: Vec::new(),
            word_glyphs: Vec::new(),
        }
    }

    /// Shapes `text` with the fonts of `chain` (the first is the style's) at
    /// `px` texels (already sanitised, `0..=MAX_FONT_PX`). With `outlines`,
    /// also pushes each glyph's [`OutlineBox`] there, one per glyph, in order.
    pub(crate) fn shape(
        &mut self,
        chain: &[ChainFont<'_>],
        text: &str,
        px: f32,
        direction: TextDirection,
        mut outlines: Option<&mut Vec<OutlineBox>>,
    ) -> Option<ShapedText> {
        let primary = *chain.first()?;
        let mut glyphs = Vec::with_capacity(text.len());
        let mut paragraphs = SmallVec::new();
        let mut runs = Vec::new();
        let mut levels: Vec<u8> = Vec::new();
        let mut para_start = 0usize;
        for para in text.split('\n') {
            let first_glyph = glyphs.len();
            let rtl = if needs_bidi(para) || direction == TextDirection::Rtl {
                let default = match direction {
                    TextDirection::Auto => None,
                    TextDirection::Ltr => Some(unicode_bidi::Level::ltr()),
                    TextDirection::Rtl => Some(unicode_bidi::Level::rtl()),
                };
                let info = unicode_bidi::ParagraphBidiInfo::new(para, default);
                levels.clear();
                levels.extend(info.levels.iter().map(unicode_bidi::Level::number));
                info.paragraph_level.is_rtl()
            } else {
                levels.clear();
                false
            };
            itemize(para, &levels, chain, &mut runs);
            for run in &runs {
                self.shape_run(
                    chain,
                    para,
                    para_start,
                    run,
                    px,
                    &mut glyphs,
                    outlines.as_deref_mut(),
                );
            }
            mark_breaks(para, para_start, &mut glyphs[first_glyph..]);
            paragraphs.push(Paragraph {
                glyphs: first_glyph..glyphs.len(),
                rtl,
            });
            para_start += para.len() + 1;
        }
        glyphs.shrink_to_fit();
        let text_len = u32::try_from(text.len()).unwrap_or(u32::MAX);
        let lm = primary.raster.horizontal_line_metrics(px);
        let finite = |v: f32| if v.is_finite() { v } else { 0.0 };
        Some(ShapedText {
            font: primary.id,
            px,
            glyphs,
            paragraphs,
            ascent: lm.map_or(px * 0.8, |m| finite(m.ascent)),
            descent: lm.map_or(-px * 0.2, |m| finite(m.descent)),
            line_gap: lm.map_or(0.0, |m| finite(m.line_gap)),
            text_len,
        })
    }

    /// Shapes one run and appends its glyphs in logical order: word by word
    /// through the word cache when the run qualifies (see `word_cache`),
    /// else whole.
    #[expect(
        clippy::too_many_arguments,
        reason = "one run's inputs, called from one place"
    )]
    fn shape_run(
        &mut self,
        chain: &[ChainFont<'_>],
        para: &str,
        para_start: usize,
        run: &Run,
        px: f32,
        glyphs: &mut Vec<ShapedGlyph>,
        mut outlines: Option<&mut Vec<OutlineBox>>,
    ) {
        let Some(cf) = chain.get(run.font).or(chain.first()) else {
            return;
        };
        let Some(run_text) = para.get(run.bytes.clone()) else {
            return;
        };
        let rtl = run.level % 2 == 1;
        let run_base = para_start + run.bytes.start;
        let mut emit = |piece: &[CachedGlyph], offset: usize| {
            for c in piece {
                let mut g = c.glyph;
                let local = offset + c.local as usize;
                g.byte = u32::try_from(run_base + local).unwrap_or(u32::MAX);
                g.font = cf.id;
                g.level = run.level;
                glyphs.push(g);
                if let Some(o) = outlines.as_deref_mut() {
                    o.push(c.outline);
                }
            }
        };
        let mut piece = std::mem::take(&mut self.piece);
        let latin = matches!(run.script, None | Some(harfrust::Script::LATIN));
        let cached = self
            .words
            .filter(|_| cf.inert_space && !rtl && latin && word_cacheable(run_text));
        if let Some(words) = cached {
            let key = WordKey {
                font: cf.id,
                script: run.script,
                px_bits: px.to_bits(),
            };
            let mut words = words.lock();
            let mut hits: SmallVec<[(usize, &[CachedGlyph]); 16]> = SmallVec::new();
            let all_hit = words_and_spaces(run_text).all(|(offset, word)| {
                words.get(key, word).is_some_and(|g| {
                    hits.push((offset, g));
                    true
                })
            });
            if all_hit {
                for (offset, glyphs) in hits {
                    emit(glyphs, offset);
                }
            } else {
                drop(hits);
                // Shaped whole once (the same glyphs as word by word, and
                // one harfrust call), then kept word by word.
                piece.clear();
                self.shape_piece(cf, run_text, run.script, false, px, &mut piece);
                emit(&piece, 0);
                let mut word_glyphs = std::mem::take(&mut self.word_glyphs);
                let mut i = 0;
                for (offset, word) in words_and_spaces(run_text) {
                    let end = offset + word.len();
                    let n = piece[i..]
                        .iter()
                        .take_while(|g| (g.local as usize) < end)
                        .count();
                    if words.get(key, word).is_none() {
                        word_glyphs.clear();
                        word_glyphs.extend(piece[i..i + n].iter().map(|g| {
                            CachedGlyph {
                                local: g
                                    .local
                                    .saturating_sub(u32::try_from(offset).unwrap_or(u32::MAX)),
                                ..*g
                            }
                        }));
                        words.insert(key, word, &word_glyphs);
                    }
                    i += n;
                }
                self.word_glyphs = word_glyphs;
            }
        } else {
            piece.clear();
            self.shape_piece(cf, run_text, run.script, rtl, px, &mut piece);
            emit(&piece, 0);
        }
        self.piece = piece;
    }

    /// Shapes `text` (one run's text or one word of it) with `cf` and
    /// appends its glyphs to `out` in logical order, bytes local to `text`.
    fn shape_piece(
        &mut self,
        cf: &ChainFont<'_>,
        text: &str,
        script: Option<harfrust::Script>,
        rtl: bool,
        px: f32,
        out: &mut Vec<CachedGlyph>,
    ) {
        let start = out.len();
        let buffer = &mut self.buffer;
        buffer.clear();
        buffer.push_str(text);
        buffer.set_direction(if rtl {
            harfrust::Direction::RightToLeft
        } else {
            harfrust::Direction::LeftToRight
        });
        if script.is_some() {
            buffer.set_script(script);
        }
        buffer.guess_segment_properties();
        let plan = self.plans.get(cf, buffer.direction(), buffer.script());
        let buffer = &mut self.buffer;
        let shaper = harfrust::ShaperFont::new(cf.shaper);
        let upem = f32::from(cf.shaper.units_per_em().max(1));
        let scale = px / upem;
        // A font harfrust cannot shape with: its glyphs by cmap alone.
        let shaped = harfrust::shape(
            &shaper,
            buffer,
            harfrust::ShapeOptions::new().plan(Some(&plan)),
        )
        .ok()
        .map(|()| &*buffer);
        let mut push =
            |mut glyph: ShapedGlyph, outline: OutlineBox, local: usize, kind: GlyphKind| {
                glyph.kind = kind;
                out.push(CachedGlyph {
                    local: u32::try_from(local).unwrap_or(u32::MAX),
                    glyph,
                    outline,
                });
            };
        match shaped {
            Some(b) => {
                let space = cf.raster.lookup_glyph_index(' ');
                for (info, pos) in b.glyph_infos().iter().zip(b.glyph_positions()) {
                    let local = info.cluster as usize;
                    let ch = text.get(local..).and_then(|s| s.chars().next());
                    let (index, kind) = match ch {
                        Some(' ' | '\t') => (space, GlyphKind::Space),
                        // Other control characters have no glyph and no advance.
                        Some(c) if c.is_control() => continue,
                        _ => (u16::try_from(info.glyph_id).unwrap_or(0), GlyphKind::Ink),
                    };
                    let (mut g, outline) = glyph_for(cf.raster, index, px);
                    if kind == GlyphKind::Ink || ch == Some(' ') {
                        let adv = pos.x_advance as f32 * scale;
                        g.advance = if adv.is_finite() { adv } else { 0.0 };
                    }
                    let (dx, dy) = (pos.x_offset as f32 * scale, -(pos.y_offset as f32) * scale);
                    let (dx, dy) = (
                        if dx.is_finite() { dx } else { 0.0 },
                        if dy.is_finite() { dy } else { 0.0 },
                    );
                    // Offsets move the bitmap: the pen is snapped to whole
                    // texels anyway.
                    g.left = g
                        .left
                        .saturating_add(crate::render::irect::to_i32(dx.round()));
                    g.top = g
                        .top
                        .saturating_add(crate::render::irect::to_i32(dy.round()));
                    let (l, t, w, h) = outline.ink;
                    let outline = OutlineBox {
                        ink: (l + dx, t + dy, w, h),
                        offset: (dx, dy),
                    };
                    push(g, outline, local, kind);
                }
            }
            None => {
                for (i, c) in text.char_indices() {
                    let (index, kind) = match c {
                        ' ' | '\t' => (cf.raster.lookup_glyph_index(' '), GlyphKind::Space),
                        c if c.is_control() => continue,
                        c => (cf.raster.lookup_glyph_index(c), GlyphKind::Ink),
                    };
                    let (g, outline) = glyph_for(cf.raster, index, px);
                    push(g, outline, i, kind);
                }
            }
        }
        // harfrust gives a right-to-left run in visual order: keep logical.
        if rtl && shaped.is_some() {
            out[start..].reverse();
        }
    }
}

/// Whether every character of `text` may be shaped in a word of its own:
/// printable ASCII, Latin-1 and Latin Extended-A / B letters and signs
/// (not the soft hyphen), general punctuation, currency, letterlike and
/// number forms, arrows and mathematical operators. None of them is a mark,
/// a joiner or another default-ignorable character, so none attaches to a
/// space before it or changes its cluster (which would tie a word to the
/// text around it).
fn word_cacheable(text: &str) -> bool {
    text.chars().all(|c| {
        matches!(u32::from(c),
            0x20..=0x7e
                | 0xa0..=0xac
                | 0xae..=0x24f
                | 0x2010..=0x2027
                | 0x2030..=0x205e
                | 0x20a0..=0x20c0
                | 0x2100..=0x22ff)
    })
}

/// The words of `text` (maximal runs without a space) and each of its
/// spaces on its own, with their byte offsets, in order.
fn words_and_spaces(text: &str) -> impl Iterator<Item = (usize, &str)> {
    let mut at = 0;
    std::iter::from_fn(move || {
        let rest = text.get(at..).filter(|r| !r.is_empty())?;
        let len = if rest.starts_with(' ') {
            1
        } else {
            rest.find(' ').unwrap_or(rest.len())
        };
        let piece = (at, rest.get(..len)?);
        at += len;
        Some(piece)
    })
}

/// Sets `break_before` on the glyphs of one paragraph (logical order; bytes
/// absolute, the paragraph starting at `para_start`): UAX #14's allowed
/// breaks, except right after a space (the space breaks after itself), and
/// every cluster start of a [`complex_context`] character.
fn mark_breaks(para: &str, para_start: usize, glyphs: &mut [ShapedGlyph]) {
    if glyphs.is_empty() {
        return;
    }
    let mut allowed: SmallVec<[usize; 16]> = SmallVec::new();
    for (at, op) in unicode_linebreak::linebreaks(para) {
        if op == unicode_linebreak::BreakOpportunity::Allowed && at < para.len() {
            allowed.push(para_start + at);
        }
    }
    let complex = para.chars().any(complex_context);
    let mut prev_byte = u32::MAX;
    let mut prev_space = true;
    for g in glyphs.iter_mut() {
        let cluster_start = g.byte != prev_byte;
        let b = g.byte as usize;
        let ch = para
            .get(b.saturating_sub(para_start)..)
            .and_then(|s| s.chars().next());
        g.break_before = cluster_start
            && !prev_space
            && g.kind == GlyphKind::Ink
            && (allowed.binary_search(&b).is_ok() || (complex && ch.is_some_and(complex_context)));
        prev_space = g.kind == GlyphKind::Space;
        prev_byte = g.byte;
    }
}

#[cfg(test)]
mod tests {
    use super::super::word_cache::WordCache;
    use super::super::{FontId, TextSystem};
    use super::{PlanCache, Shaper, TextDirection, char_script, word_cacheable, words_and_spaces};
    use proptest::prelude::*;

    /// Words where DejaVu's GSUB / GPOS act (ligatures, kerning, digits and
    /// punctuation of class Common), Latin beyond ASCII and symbols, a few
    /// that may not be cached, plus any printable ASCII.
    fn latin_text() -> impl Strategy<Value = String> {
        let word = prop_oneof![
            Just("office".to_owned()),
            Just("affinity".to_owned()),
            Just("AVAWAY".to_owned()),
            Just("To".to_owned()),
            Just("LT".to_owned()),
            Just("1920".to_owned()),
            Just("--".to_owned()),
            Just("f".to_owned()),
            Just("1920×1080".to_owned()),
            Just("Café".to_owned()),
            Just("€5,–".to_owned()),
            // Not cacheable (a combining mark, Greek, a soft hyphen): the
            // run is shaped whole.
            Just("e\u{301}".to_owned()),
            Just("\u{301}x".to_owned()),
            Just("Ωmega".to_owned()),
            Just("co\u{ad}op".to_owned()),
            "[ -~]{1,8}",
            "[ -~\u{a0}-\u{24f}\u{2010}-\u{2027}\u{2190}-\u{21ff}]{1,6}",
        ];
        prop::collection::vec((word, 0usize..3), 1..10).prop_map(|parts| {
            let mut text = String::new();
            for (w, spaces) in parts {
                text.push_str(&w);
                text.push_str(&" "[..spaces.min(1)]);
                if spaces == 2 {
                    text.push_str("  ");
                }
            }
            text
        })
    }

    proptest! {
        /// Shaped word by word through the cache (cold, then warm) is the
        /// same, glyph for glyph and bit for bit, as each run shaped whole.
        #[test]
        fn word_cache_shapes_like_whole_runs(text in latin_text(), px in 1.0f32..60.0) {
            let ts = TextSystem::new();
            let chain = ts.chain(FontId::DEFAULT);
            prop_assert!(chain[0].inert_space, "DejaVu Sans qualifies for the word cache");
            let plans = PlanCache::default();
            let words = WordCache::default();
            let mut outlines = (Vec::new(), Vec::new(), Vec::new());
            let whole = Shaper::new(&plans, None)
                .shape(&chain, &text, px, TextDirection::Auto, Some(&mut outlines.0));
            let cold = Shaper::new(&plans, Some(&words))
                .shape(&chain, &text, px, TextDirection::Auto, Some(&mut outlines.1));
            let warm = Shaper::new(&plans, Some(&words))
                .shape(&chain, &text, px, TextDirection::Auto, Some(&mut outlines.2));
            if word_cacheable(&text) {
                prop_assert!(words.lock().glyph_count() > 0, "the cache was used");
            }
            let whole = format!("{whole:?}");
            prop_assert_eq!(&whole, &format!("{cold:?}"));
            prop_assert_eq!(&whole, &format!("{warm:?}"));
            prop_assert_eq!(format!("{:?}", outlines.0), format!("{:?}", outlines.1));
            prop_assert_eq!(format!("{:?}", outlines.0), format!("{:?}", outlines.2));
            // The same words in another order: every one answered by the
            // cache, from where it was kept.
            let mut parts: Vec<&str> = text.split(' ').collect();
            parts.reverse();
            let other = parts.join(" ");
            let mut o = (Vec::new(), Vec::new());
            let whole = Shaper::new(&plans, None)
                .shape(&chain, &other, px, TextDirection::Auto, Some(&mut o.0));
            let cached = Shaper::new(&plans, Some(&words))
                .shape(&chain, &other, px, TextDirection::Auto, Some(&mut o.1));
            prop_assert_eq!(format!("{whole:?}"), format!("{cached:?}"));
            prop_assert_eq!(format!("{:?}", o.0), format!("{:?}", o.1));
        }
    }

    #[test]
    fn ascii_scripts_match_the_table() {
        for c in (0u8..128).map(char::from) {
            assert_eq!(
                char_script(c),
                harfrust::unicode::script(u32::from(c)),
                "{c:?}"
            );
        }
    }

    #[test]
    fn words_and_spaces_split_at_every_space() {
        let parts: Vec<_> = words_and_spaces("  New game  now ").collect();
        assert_eq!(
            parts,
            [
                (0, " "),
                (1, " "),
                (2, "New"),
                (5, " "),
                (6, "game"),
                (10, " "),
                (11, " "),
                (12, "now"),
                (15, " ")
            ]
        );
        assert_eq!(words_and_spaces("").count(), 0);
        assert_eq!(words_and_spaces("one").collect::<Vec<_>>(), [(0, "one")]);
    }
}
