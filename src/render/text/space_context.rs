//! Whether a font's layout tables can ever see the space glyph in Latin or
//! Common text: when they cannot, no substitution or positioning reaches
//! across a space there, so the words of such a run shape the same alone as
//! together and their shaping can be cached word by word (`word_cache`).
//!
//! The check reads GSUB, GPOS and GDEF as they are stored, conservatively.
//! It takes every lookup of every feature and language system of the
//! scripts a Latin or Common run is shaped with (`latn`, `DFLT`, `dflt`),
//! and the lookups their contextual rules apply, not only those a plan
//! turns on. Then the space must be in no coverage of those lookups, no
//! glyph rule may name it, no class rule may name the class it falls in
//! (class 0 when unlisted), no pair adjustment may give class 0 a value,
//! and no lookup may skip it (an ignore flag matching its glyph class would
//! let a match run past it). Fonts with AAT tables (`morx`, `mort`,
//! `kerx`), feature variations, a legacy `kern` table the shaper would
//! apply, a table format it does not know, or a table that does not parse
//! are answered "not inert". Browsers make the same test before caching
//! words (the glyphs HarfBuzz collects from the lookups, against the space).

use read_fonts::tables::gpos::{
    CursivePos, MarkBasePos, MarkLigPos, MarkMarkPos, PairPos, PositionSubtables, SinglePos,
};
use read_fonts::tables::gsub::{
    AlternateSubst, LigatureSubst, MultipleSubst, ReverseChainSingleSubst, SingleSubst,
    SubstitutionSubtables,
};
use read_fonts::tables::layout::{
    ChainedSequenceContext, ClassDef, CoverageTable, FeatureList, LookupFlag, ScriptList,
    SequenceContext, SequenceLookupRecord,
};
use read_fonts::types::{BigEndian, GlyphId, GlyphId16, Tag};
use read_fonts::{FontRef, ReadError, TableProvider};

/// Most table entries read before giving up (a crafted font can point many
/// lookups at one huge subtable); past it the font counts as not inert.
const BUDGET: usize = 4_000_000;

/// Whether the layout tables of the font in `bytes` (face 0) never look at
/// glyph `space` (the shaper's glyph for U+0020).
pub(crate) fn space_is_inert(bytes: &[u8], space: u32) -> bool {
    let Ok(font) = FontRef::new(bytes) else {
        return false;
    };
    let mut check = Check {
        space: GlyphId::new(space),
        budget: BUDGET,
        glyph_class: 0,
        nested: Vec::new(),
    };
    check.font(&font).is_ok()
}

/// Why the answer is "not inert": the line of this file that saw the
/// space (0: a table did not parse), for tests and debugging.
#[derive(Debug)]
struct Seen(
    #[expect(
        dead_code,
        reason = "shown by Debug when a test or a debugger asks why"
    )]
    u32,
);

impl From<ReadError> for Seen {
    fn from(_: ReadError) -> Self {
        Self(0)
    }
}

type Verdict = Result<(), Seen>;

struct Check {
    space: GlyphId,
    budget: usize,
    /// The space's GDEF glyph class (0 when unclassified).
    glyph_class: u32,
    /// Lookups named by the contextual lookups checked so far.
    nested: Vec<u16>,
}

/// A present table that might reach the space: a read error too.
fn optional<T>(table: Result<T, ReadError>) -> Result<Option<T>, Seen> {
    match table {
        Ok(t) => Ok(Some(t)),
        Err(ReadError::TableIsMissing(_)) => Ok(None),
        Err(_) => Err(Seen(line!())),
    }
}

impl Check {
    fn font(&mut self, font: &FontRef<'_>) -> Verdict {
        for tag in [b"morx", b"mort", b"kerx"] {
            if font.table_data(Tag::new(tag)).is_some() {
                return Err(Seen(line!()));
            }
        }
        if let Some(gdef) = optional(font.gdef())?
            && let Some(classes) = gdef.glyph_class_def()
        {
            self.glyph_class = classes?.get(self.space);
        }
        let gpos = optional(font.gpos())?;
        // The shaper applies a legacy `kern` table when GPOS has no `kern`
        // feature.
        if font.table_data(Tag::new(b"kern")).is_some() {
            let gpos_kerns = match &gpos {
                Some(g) => g
                    .feature_list()?
                    .feature_records()
                    .iter()
                    .any(|r| r.feature_tag() == Tag::new(b"kern")),
                None => false,
            };
            if !gpos_kerns {
                return Err(Seen(line!()));
            }
        }
        if let Some(gsub) = optional(font.gsub())? {
            if gsub.feature_variations().is_some() {
                return Err(Seen(line!()));
            }
            let lookups = gsub.lookup_list()?.lookups();
            let mut todo = self.reachable(&gsub.script_list()?, &gsub.feature_list()?)?;
            let mut done = vec![false; lookups.len()];
            while let Some(i) = todo.pop() {
                let Some(d) = done.get_mut(usize::from(i)) else {
                    return Err(Seen(line!()));
                };
                if std::mem::replace(d, true) {
                    continue;
                }
                let lookup = lookups.get(usize::from(i))?;
                self.flag(lookup.lookup_flag())?;
                self.gsub(lookup.subtables()?)?;
                todo.append(&mut self.nested);
            }
        }
        if let Some(gpos) = gpos {
            if gpos.feature_variations().is_some() {
                return Err(Seen(line!()));
            }
            let lookups = gpos.lookup_list()?.lookups();
            let mut todo = self.reachable(&gpos.script_list()?, &gpos.feature_list()?)?;
            let mut done = vec![false; lookups.len()];
            while let Some(i) = todo.pop() {
                let Some(d) = done.get_mut(usize::from(i)) else {
                    return Err(Seen(line!()));
                };
                if std::mem::replace(d, true) {
                    continue;
                }
                let lookup = lookups.get(usize::from(i))?;
                self.flag(lookup.lookup_flag())?;
                self.gpos(lookup.subtables()?)?;
                todo.append(&mut self.nested);
            }
        }
        Ok(())
    }

    /// The lookups of every feature of the scripts a Latin or Common run is
    /// shaped with (`latn`, else `DFLT` / `dflt`; every language system,
    /// every feature, not only those a plan turns on by default).
    fn reachable(
        &mut self,
        scripts: &ScriptList<'_>,
        features: &FeatureList<'_>,
    ) -> Result<Vec<u16>, Seen> {
        let wanted = [Tag::new(b"latn"), Tag::new(b"DFLT"), Tag::new(b"dflt")];
        let mut feature_ids: Vec<u16> = Vec::new();
        for record in scripts.script_records() {
            if !wanted.contains(&record.script_tag()) {
                continue;
            }
            let script = record.script(scripts.offset_data())?;
            let mut systems = Vec::new();
            if let Some(default) = script.default_lang_sys() {
                systems.push(default?);
            }
            for lang in script.lang_sys_records() {
                systems.push(lang.lang_sys(script.offset_data())?);
            }
            for sys in systems {
                self.tick(sys.feature_indices().len())?;
                if sys.required_feature_index() != 0xFFFF {
                    feature_ids.push(sys.required_feature_index());
                }
                feature_ids.extend(sys.feature_indices().iter().map(|f| f.get()));
            }
        }
        let records = features.feature_records();
        let mut lookups = Vec::new();
        for f in feature_ids {
            let record = records.get(usize::from(f)).ok_or(Seen(line!()))?;
            let feature = record.feature(features.offset_data())?;
            self.tick(feature.lookup_list_indices().len())?;
            lookups.extend(feature.lookup_list_indices().iter().map(|l| l.get()));
        }
        Ok(lookups)
    }

    fn tick(&mut self, n: usize) -> Verdict {
        self.budget = self.budget.checked_sub(n.max(1)).ok_or(Seen(line!()))?;
        Ok(())
    }

    /// A lookup that skips glyphs of the space's class could match across it.
    fn flag(&self, flag: LookupFlag) -> Verdict {
        let skipped = match self.glyph_class {
            // Unclassified glyphs are skipped by nothing; without GDEF
            // classes the shaper calls a space a base glyph.
            0 | 1 => flag.contains(LookupFlag::IGNORE_BASE_GLYPHS),
            2 => flag.contains(LookupFlag::IGNORE_LIGATURES),
            _ => true,
        };
        if skipped {
            return Err(Seen(line!()));
        }
        Ok(())
    }

    fn coverage(&mut self, coverage: Result<CoverageTable<'_>, ReadError>) -> Verdict {
        self.tick(1)?;
        if coverage?.get(self.space).is_some() {
            return Err(Seen(line!()));
        }
        Ok(())
    }

    fn coverages<'a>(
        &mut self,
        coverages: impl Iterator<Item = Result<CoverageTable<'a>, ReadError>>,
    ) -> Verdict {
        for c in coverages {
            self.coverage(c)?;
        }
        Ok(())
    }

    fn glyphs(&mut self, glyphs: &[BigEndian<GlyphId16>]) -> Verdict {
        self.tick(glyphs.len())?;
        if glyphs.iter().any(|g| GlyphId::from(g.get()) == self.space) {
            return Err(Seen(line!()));
        }
        Ok(())
    }

    /// The space's class in `class_def`; a class it is listed in (not 0)
    /// means a rule could name it.
    fn class_of(&mut self, class_def: Result<ClassDef<'_>, ReadError>) -> Result<u32, Seen> {
        self.tick(1)?;
        Ok(class_def?.get(self.space))
    }

    fn classes(&mut self, classes: &[BigEndian<u16>], space_class: u32) -> Verdict {
        self.tick(classes.len())?;
        if classes.iter().any(|c| u32::from(c.get()) == space_class) {
            return Err(Seen(line!()));
        }
        Ok(())
    }

    /// Queues the lookups a contextual rule applies.
    fn nest(&mut self, records: &[SequenceLookupRecord]) {
        self.nested
            .extend(records.iter().map(SequenceLookupRecord::lookup_list_index));
    }

    fn context(&mut self, context: SequenceContext<'_>) -> Verdict {
        match context {
            SequenceContext::Format1(t) => {
                self.coverage(t.coverage())?;
                for set in t.seq_rule_sets().iter().flatten() {
                    for rule in set?.seq_rules().iter() {
                        let rule = rule?;
                        self.glyphs(rule.input_sequence())?;
                        self.nest(rule.seq_lookup_records());
                    }
                }
            }
            SequenceContext::Format2(t) => {
                self.coverage(t.coverage())?;
                let class = self.class_of(t.class_def())?;
                for set in t.class_seq_rule_sets().iter().flatten() {
                    for rule in set?.class_seq_rules().iter() {
                        let rule = rule?;
                        self.classes(rule.input_sequence(), class)?;
                        self.nest(rule.seq_lookup_records());
                    }
                }
            }
            SequenceContext::Format3(t) => {
                self.coverages(t.coverages().iter())?;
                self.nest(t.seq_lookup_records());
            }
            _ => return Err(Seen(line!())),
        }
        Ok(())
    }

    fn chained(&mut self, context: ChainedSequenceContext<'_>) -> Verdict {
        match context {
            ChainedSequenceContext::Format1(t) => {
                self.coverage(t.coverage())?;
                for set in t.chained_seq_rule_sets().iter().flatten() {
                    for rule in set?.chained_seq_rules().iter() {
                        let rule = rule?;
                        self.glyphs(rule.backtrack_sequence())?;
                        self.glyphs(rule.input_sequence())?;
                        self.glyphs(rule.lookahead_sequence())?;
                        self.nest(rule.seq_lookup_records());
                    }
                }
            }
            ChainedSequenceContext::Format2(t) => {
                self.coverage(t.coverage())?;
                let back = self.class_of(t.backtrack_class_def())?;
                let input = self.class_of(t.input_class_def())?;
                let ahead = self.class_of(t.lookahead_class_def())?;
                for set in t.chained_class_seq_rule_sets().iter().flatten() {
                    for rule in set?.chained_class_seq_rules().iter() {
                        let rule = rule?;
                        self.classes(rule.backtrack_sequence(), back)?;
                        self.classes(rule.input_sequence(), input)?;
                        self.classes(rule.lookahead_sequence(), ahead)?;
                        self.nest(rule.seq_lookup_records());
                    }
                }
            }
            ChainedSequenceContext::Format3(t) => {
                self.coverages(t.backtrack_coverages().iter())?;
                self.coverages(t.input_coverages().iter())?;
                self.coverages(t.lookahead_coverages().iter())?;
                self.nest(t.seq_lookup_records());
            }
            _ => return Err(Seen(line!())),
        }
        Ok(())
    }

    fn gsub(&mut self, subtables: SubstitutionSubtables<'_>) -> Verdict {
        match subtables {
            SubstitutionSubtables::Single(s) => {
                for t in s.iter() {
                    match t? {
                        SingleSubst::Format1(t) => self.coverage(t.coverage())?,
                        SingleSubst::Format2(t) => self.coverage(t.coverage())?,
                        _ => return Err(Seen(line!())),
                    }
                }
            }
            SubstitutionSubtables::Multiple(s) => {
                for t in s.iter() {
                    match t? {
                        MultipleSubst::Format1(t) => self.coverage(t.coverage())?,
                        MultipleSubst::Format2(_) => return Err(Seen(line!())),
                    }
                }
            }
            SubstitutionSubtables::Alternate(s) => {
                for t in s.iter() {
                    match t? {
                        AlternateSubst::Format1(t) => self.coverage(t.coverage())?,
                        AlternateSubst::Format2(_) => return Err(Seen(line!())),
                    }
                }
            }
            SubstitutionSubtables::Ligature(s) => {
                for t in s.iter() {
                    let LigatureSubst::Format1(t) = t? else {
                        return Err(Seen(line!()));
                    };
                    self.coverage(t.coverage())?;
                    for set in t.ligature_sets().iter() {
                        for lig in set?.ligatures().iter() {
                            self.glyphs(lig?.component_glyph_ids())?;
                        }
                    }
                }
            }
            SubstitutionSubtables::Contextual(s) => {
                for t in s.iter() {
                    self.context(t?)?;
                }
            }
            SubstitutionSubtables::ChainContextual(s) => {
                for t in s.iter() {
                    self.chained(t?)?;
                }
            }
            SubstitutionSubtables::Reverse(s) => {
                for t in s.iter() {
                    let ReverseChainSingleSubst::Format1(t) = t? else {
                        return Err(Seen(line!()));
                    };
                    self.coverage(t.coverage())?;
                    self.coverages(t.backtrack_coverages().iter())?;
                    self.coverages(t.lookahead_coverages().iter())?;
                }
            }
            SubstitutionSubtables::EmptyExtension => {}
        }
        Ok(())
    }

    fn gpos(&mut self, subtables: PositionSubtables<'_>) -> Verdict {
        match subtables {
            PositionSubtables::Single(s) => {
                for t in s.iter() {
                    match t? {
                        SinglePos::Format1(t) => self.coverage(t.coverage())?,
                        SinglePos::Format2(t) => self.coverage(t.coverage())?,
                        _ => return Err(Seen(line!())),
                    }
                }
            }
            PositionSubtables::Pair(s) => {
                for t in s.iter() {
                    self.pair(t?)?;
                }
            }
            PositionSubtables::Cursive(s) => {
                for t in s.iter() {
                    let CursivePos::Format1(t) = t? else {
                        return Err(Seen(line!()));
                    };
                    self.coverage(t.coverage())?;
                }
            }
            PositionSubtables::MarkToBase(s) => {
                for t in s.iter() {
                    let MarkBasePos::Format1(t) = t? else {
                        return Err(Seen(line!()));
                    };
                    self.coverage(t.mark_coverage())?;
                    self.coverage(t.base_coverage())?;
                }
            }
            PositionSubtables::MarkToLig(s) => {
                for t in s.iter() {
                    let MarkLigPos::Format1(t) = t? else {
                        return Err(Seen(line!()));
                    };
                    self.coverage(t.mark_coverage())?;
                    self.coverage(t.ligature_coverage())?;
                }
            }
            PositionSubtables::MarkToMark(s) => {
                for t in s.iter() {
                    let MarkMarkPos::Format1(t) = t? else {
                        return Err(Seen(line!()));
                    };
                    self.coverage(t.mark1_coverage())?;
                    self.coverage(t.mark2_coverage())?;
                }
            }
            PositionSubtables::Contextual(s) => {
                for t in s.iter() {
                    self.context(t?)?;
                }
            }
            PositionSubtables::ChainContextual(s) => {
                for t in s.iter() {
                    self.chained(t?)?;
                }
            }
            PositionSubtables::EmptyExtension => {}
        }
        Ok(())
    }

    fn pair(&mut self, pair: PairPos<'_>) -> Verdict {
        match pair {
            PairPos::Format1(t) => {
                self.coverage(t.coverage())?;
                for set in t.pair_sets().iter() {
                    let set = set?;
                    let records = set.pair_value_records();
                    self.tick(records.len())?;
                    for record in records.iter() {
                        if GlyphId::from(record?.second_glyph()) == self.space {
                            return Err(Seen(line!()));
                        }
                    }
                }
            }
            PairPos::Format2(t) => {
                self.coverage(t.coverage())?;
                // Unlisted second glyphs (the space among them) are class
                // 0: any value given to class 0 would move them.
                if self.class_of(t.class_def2())? != 0 {
                    return Err(Seen(line!()));
                }
                let rows = t.class1_records();
                self.tick(rows.len())?;
                for row in rows.iter() {
                    let row = row?;
                    let Some(zero) = row.class2_records().iter().next() else {
                        continue;
                    };
                    let zero = zero?;
                    for v in [zero.value_record1(), zero.value_record2()] {
                        let moves = [
                            v.x_placement(),
                            v.y_placement(),
                            v.x_advance(),
                            v.y_advance(),
                        ]
                        .into_iter()
                        .any(|d| d.is_some_and(|d| d != 0))
                            || v.x_placement_device().is_some()
                            || v.y_placement_device().is_some()
                            || v.x_advance_device().is_some()
                            || v.y_advance_device().is_some();
                        if moves {
                            return Err(Seen(line!()));
                        }
                    }
                }
            }
            _ => return Err(Seen(line!())),
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SPACE_KERN: &[u8] = include_bytes!("../../../tests/fonts/SpaceKernTest.ttf");

    fn space_glyph(bytes: &[u8]) -> u32 {
        let font = harfrust::Font::new(harfrust::font::Blob::from(bytes.to_vec()), 0)
            .expect("the test font parses");
        harfrust::ShaperFont::new(&font)
            .nominal_glyph(u32::from(' '))
            .expect("the font maps the space")
            .to_u32()
    }

    #[test]
    fn dejavu_latin_lookups_never_see_the_space() {
        let bytes = dejavu::sans::regular();
        assert!(space_is_inert(bytes, space_glyph(bytes)));
        // Its Arabic `liga` lookup does (space + haraka → isolated form);
        // another glyph id stands in for a font whose Latin lookups cover
        // the glyph called space: `f` starts the fi / ff ligatures.
        let f = harfrust::Font::new(harfrust::font::Blob::from(bytes.to_vec()), 0)
            .and_then(|font| harfrust::ShaperFont::new(&font).nominal_glyph(u32::from('f')))
            .expect("DejaVu maps f");
        assert!(!space_is_inert(bytes, f.to_u32()));
    }

    #[test]
    fn a_kerning_pair_with_the_space_is_seen() {
        assert!(!space_is_inert(SPACE_KERN, space_glyph(SPACE_KERN)));
    }

    #[test]
    fn cut_or_garbled_fonts_do_not_panic() {
        let bytes = dejavu::sans::regular();
        // Tables cut off count as missing, for this check as for harfrust
        // (both read them through read-fonts): either answer is consistent
        // with what the shaper then does; the check must only not panic.
        for len in [0, 4, 12, 100, 1000, bytes.len() / 2] {
            let _ = space_is_inert(&bytes[..len], 3);
        }
        let mut garbled = bytes.to_vec();
        for (i, b) in garbled.iter_mut().enumerate().skip(300_000).step_by(97) {
            *b ^= u8::try_from(i % 251).unwrap_or(0);
        }
        // Never panics; either answer is fine for bytes this broken.
        let _ = space_is_inert(&garbled, 3);
    }
}
