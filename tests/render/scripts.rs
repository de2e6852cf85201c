//! Text in every script: shaping against HarfBuzz's reference output,
//! bidirectional order and alignment, fallback fonts, line breaking in CJK
//! and Thai, and golden images of each (`tests/golden/scripts.png`,
//! `tests/golden/arabic_menu.png`; bless with `DIEGETIC_BLESS=1 cargo test
//! --workspace`).
//!
//! Fonts: subsets of Noto Sans Arabic / Hebrew / Devanagari / Thai (OFL)
//! and Droid Sans Fallback (Apache 2.0) in `tests/fonts/`, cut with
//! fontTools' `pyftsubset` to the test strings (licences beside them).

use diegetic::glam::Vec2;
use diegetic::render::{
    Canvas, Color, PaintScratch, TextAlign, TextDirection, TextLayout, TextStyle, TextSystem,
};
use diegetic::testing::golden::assert_golden;
use diegetic::{FontId, Rect};

const ARABIC: &[u8] = include_bytes!("../fonts/NotoSansArabic-subset.ttf");
const HEBREW: &[u8] = include_bytes!("../fonts/NotoSansHebrew-subset.ttf");
const DEVANAGARI: &[u8] = include_bytes!("../fonts/NotoSansDevanagari-subset.ttf");
const THAI: &[u8] = include_bytes!("../fonts/NotoSansThai-subset.ttf");
/// DejaVu Sans cut to A, V, T and space, with one GPOS kerning feature that
/// pairs the space with A (see `tests/fonts/LICENSE-SpaceKernTest.txt`).
const SPACE_KERN: &[u8] = include_bytes!("../fonts/SpaceKernTest.ttf");
const CJK: &[u8] = include_bytes!("../fonts/DroidSansFallback-subset.ttf");

fn golden(name: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("tests/golden/{name}.png"))
}

/// The default font (DejaVu Sans, which has Latin, Hebrew and basic Arabic)
/// with the test fonts as fallbacks, in this order.
fn fonts() -> (TextSystem, [FontId; 5]) {
    let mut ts = TextSystem::new();
    let ids = [ARABIC, HEBREW, DEVANAGARI, THAI, CJK]
        .map(|b| ts.add_fallback_font(b).expect("a test font loads"));
    (ts, ids)
}

/// (glyph id, utf-8 cluster, advance in font units) of each glyph, left to
/// right, laid out in `font` at `px` texels (upem `upem`).
fn shaped(ts: &TextSystem, font: FontId, text: &str, px: f32, upem: f32) -> Vec<(u16, u32, f32)> {
    let style = TextStyle::sized(px).with_font(font);
    let l = ts.layout(text, &style, f32::INFINITY);
    l.glyphs()
        .iter()
        .map(|g| (g.glyph, g.byte, g.advance * upem / px))
        .collect()
}

/// HarfBuzz 6.0.0's `hb-shape FONT TEXT --no-glyph-names --utf8-clusters`
/// on the same subset fonts (Debian's libharfbuzz-bin), recorded here:
/// glyph=cluster+advance, left to right.
const REFERENCE: &[(&str, &str, &str)] = &[
    (
        "arabic",
        "ابدأ اللعبة",
        "[197=19+486|28=17+343|5=15+521|94=13+300|93=11+260|17=9+238|1=8+260|19=6+235|46=4+532|27=2+269|17=0+238]",
    ),
    (
        "arabic",
        "متابعة",
        "[197=10+486|5=8+521|27=6+269|18=4+291|195=2+373|130=0+525]",
    ),
    (
        "arabic",
        "الإعدادات",
        "[192=16+993|17=14+238|45=12+477|17=10+238|46=8+532|4=6+503|101=2+582|17=0+238]",
    ),
    (
        "devanagari",
        "क्षत्रिय विद्यार्थी",
        "[26=0+712|130=9+259|46=9+552|10=21+580|1=24+260|130=25+259|13=25+556|105=31+684|18=31+259|7=43+642|88=43+259]",
    ),
    (
        "thai",
        "เริ่มเกมใหม่",
        "[26=0+285|21=3+488|27=3+0|11=3+0|17=12+614|26=15+295|7=18+600|17=21+614|25=24+289|3=27+587|17=30+614|9=30+0]",
    ),
    (
        "hebrew",
        "שלב מתוך",
        "[3=13+545|16=11+301|15=9+685|9=7+660|14=6+270|1=4+572|8=2+482|13=0+730]",
    ),
    ("cjk", "设置名前", "[41=0+256|37=3+256|25=6+256|24=9+256]"),
];

fn parse_reference(s: &str) -> Vec<(u16, u32, f32)> {
    s.trim_matches(['[', ']'])
        .split('|')
        .map(|g| {
            let (gid, rest) = g.split_once('=').expect("gid=cluster+advance");
            let (cluster, adv) = rest.split_once('+').expect("cluster+advance");
            let cluster = cluster.split('@').next().expect("cluster");
            (
                gid.parse().expect("gid"),
                cluster.parse().expect("cluster"),
                adv.parse().expect("advance"),
            )
        })
        .collect()
}

#[test]
fn shaping_matches_harfbuzz_for_every_script() {
    let (ts, [ar, he, deva, thai, cjk]) = fonts();
    for (script, text, reference) in REFERENCE {
        let (font, upem) = match *script {
            "arabic" => (ar, 1000.0),
            "hebrew" => (he, 1000.0),
            "devanagari" => (deva, 1000.0),
            "thai" => (thai, 1000.0),
            _ => (cjk, 256.0),
        };
        // At 500 texels per em an advance of 1 font unit is 0.5 texels.
        let got = shaped(
            &ts,
            font,
            text,
            if upem > 500.0 { 500.0 } else { upem },
            upem,
        );
        let want = parse_reference(reference);
        let ids = |v: &[(u16, u32, f32)]| v.iter().map(|g| (g.0, g.1)).collect::<Vec<_>>();
        assert_eq!(
            ids(&got),
            ids(&want),
            "{script} {text:?}: glyphs and clusters"
        );
        for (g, w) in got.iter().zip(&want) {
            assert!(
                (g.2 - w.2).abs() < 0.01,
                "{script} {text:?}: advance {g:?} vs {w:?}"
            );
        }
    }
}

#[test]
fn latin_shaping_keeps_the_kerning_and_gains_ligatures() {
    let ts = TextSystem::new();
    let style = TextStyle::sized(32.0);
    // DejaVu kerns "AV" (GPOS, as its `kern` table did before shaping).
    let av = ts.layout("AV", &style, f32::INFINITY);
    let a = ts.layout("A", &style, f32::INFINITY);
    assert!(
        av.glyphs()[1].pen_x < a.glyphs()[0].advance - 1.0,
        "AV is kerned"
    );
    // "fi" becomes one ligature glyph covering both letters.
    let fi = ts.layout("fi", &style, f32::INFINITY);
    assert_eq!(fi.glyphs().len(), 1, "{:?}", fi.glyphs());
}

/// The x of each glyph of `l` with source byte in `bytes`, in layout order.
fn xs(l: &TextLayout, text: &str, piece: &str) -> Vec<f32> {
    let start = text.find(piece).expect("piece") as u32;
    let end = start + piece.len() as u32;
    l.glyphs()
        .iter()
        .filter(|g| (start..end).contains(&g.byte))
        .map(|g| g.pen_x)
        .collect()
}

#[test]
fn right_to_left_paragraphs_read_from_the_right_and_start_there() {
    let (ts, [ar, ..]) = fonts();
    let text = "ابدأ اللعبة";
    let style = TextStyle::sized(24.0).with_font(ar);
    let l = ts.layout(text, &style, 300.0);
    // Logical order runs right to left: the first word is on the right.
    let first = xs(&l, text, "ابدأ");
    let second = xs(&l, text, "اللعبة");
    assert!(
        first.iter().fold(f32::MAX, |a, &b| a.min(b)) > second.iter().fold(0.0, |a, &b| a.max(b))
    );
    // Start alignment is the right edge for a right-to-left paragraph.
    let line = &l.lines()[0];
    assert!((line.x + line.width - 300.0).abs() <= 1.0, "{line:?}");
    // ... and End the left one; a forced LTR base flips them back.
    let end = ts.layout(text, &style.with_align(TextAlign::End), 300.0);
    assert!(end.lines()[0].x <= 1.0);
    let ltr = ts.layout(text, &style.with_direction(TextDirection::Ltr), 300.0);
    assert!(ltr.lines()[0].x <= 1.0);
}

#[test]
fn numbers_and_english_inside_hebrew_keep_their_own_order() {
    let (ts, _) = fonts();
    let text = "שלב 12 מתוך 40 Level";
    let l = ts.layout(text, &TextStyle::sized(20.0), f32::INFINITY);
    // The paragraph is right-to-left (its first strong letter is Hebrew):
    // "שלב" on the right, then to its left "12", "מתוך", "40", "Level".
    let right_edge = |p: &str| xs(&l, text, p).iter().fold(f32::MIN, |a, &b| a.max(b));
    assert!(right_edge("שלב") > right_edge("12"));
    assert!(right_edge("12") > right_edge("מתוך"));
    assert!(right_edge("40") > right_edge("Level"));
    // Inside a number the digits stay left to right.
    let twelve = xs(&l, text, "12");
    assert!(twelve[0] < twelve[1], "{twelve:?}");
    let level = xs(&l, text, "Level");
    assert!(level.windows(2).all(|w| w[0] < w[1]), "{level:?}");
}

#[test]
fn a_character_the_font_lacks_comes_from_the_first_fallback_that_has_it() {
    let (ts, [_, _, deva, _, cjk]) = fonts();
    let text = "Score 1200 设置 नया";
    let l = ts.layout(text, &TextStyle::sized(20.0), f32::INFINITY);
    let font_of = |piece: &str| {
        let at = text.find(piece).expect("piece") as u32;
        l.glyphs().iter().find(|g| g.byte == at).map(|g| g.font)
    };
    assert_eq!(font_of("Score"), Some(FontId::DEFAULT));
    assert_eq!(font_of("设"), Some(cjk));
    assert_eq!(font_of("न"), Some(deva));
    // Without fallbacks the same text shows the default font's boxes.
    let plain = TextSystem::new();
    let l = plain.layout(text, &TextStyle::sized(20.0), f32::INFINITY);
    assert!(l.glyphs().iter().all(|g| g.font == FontId::DEFAULT));
    assert!(
        l.glyphs().iter().any(|g| g.glyph == 0),
        "missing glyphs are .notdef"
    );
}

#[test]
fn chinese_and_japanese_wrap_between_characters_and_thai_between_clusters() {
    let (ts, _) = fonts();
    let cjk = "新しいゲームを始める前に、設定を確認してください。";
    let l = ts.layout(cjk, &TextStyle::sized(20.0), 120.0);
    assert!(l.lines().len() >= 4, "{} lines", l.lines().len());
    for line in l.lines() {
        assert!(line.width <= 120.0 + 0.01, "{line:?}");
        // UAX #14: no line starts with "、" or "。".
        let first = &cjk[line.bytes.start..];
        assert!(
            !first.starts_with('、') && !first.starts_with('。'),
            "{first:?}"
        );
    }
    let thai = "เริ่มเกมใหม่ ตั้งค่าเสียงและความละเอียดของหน้าจอ";
    let l = ts.layout(thai, &TextStyle::sized(20.0), 110.0);
    assert!(l.lines().len() >= 3);
    for line in l.lines() {
        assert!(line.width <= 110.0 + 0.01, "{line:?}");
        // Never between a base and its marks: a line does not start with a
        // combining vowel or tone mark.
        let c = thai[line.bytes.start..].chars().next().expect("char");
        assert!(!('\u{0e31}'..='\u{0e3a}').contains(&c) && !('\u{0e47}'..='\u{0e4e}').contains(&c));
    }
}

fn draw(canvas: &mut Canvas, ts: &mut TextSystem, l: &TextLayout, at: Vec2, color: Color) {
    let mut scratch = PaintScratch::new();
    let mut p = canvas.painter(ts, &mut scratch.masks);
    p.draw_text(l, at, color);
}

#[test]
fn golden_scripts() {
    let (mut ts, [ar, _, deva, thai, cjk]) = fonts();
    let (w, h) = (360, 530);
    let mut canvas = Canvas::new(w, h).expect("canvas");
    canvas.clear(Color::from_rgb_u32(0x14161c));
    let ink = Color::from_rgb_u32(0xe8ecf4);
    let dim = Color::from_rgb_u32(0x7f8aa3);
    let mut y = 8.0;
    let mut block = |ts: &mut TextSystem,
                     canvas: &mut Canvas,
                     caption: &str,
                     text: &str,
                     style: TextStyle,
                     width: f32| {
        let cap = ts.layout(caption, &TextStyle::sized(11.0), f32::INFINITY);
        draw(canvas, ts, &cap, Vec2::new(10.0, y), dim);
        y += cap.size().height + 2.0;
        let l = ts.layout(text, &style, width);
        {
            let mut scratch = PaintScratch::new();
            let mut p = canvas.painter(ts, &mut scratch.masks);
            p.stroke_rect(
                Rect::new(9.5, y - 0.5, width + 1.0, l.size().height + 1.0),
                1.0,
                Color::from_rgb_u32(0x2b3040),
            );
        }
        draw(canvas, ts, &l, Vec2::new(10.0, y), ink);
        y += l.size().height + 10.0;
    };
    block(
        &mut ts,
        &mut canvas,
        "Arabic, joined, right-aligned (Start)",
        "ابدأ اللعبة\nمتابعة\nالإعدادات",
        TextStyle::sized(22.0).with_font(ar),
        340.0,
    );
    block(
        &mut ts,
        &mut canvas,
        "Hebrew with numbers and English",
        "שלב 12 מתוך 40 Level",
        TextStyle::sized(20.0),
        340.0,
    );
    block(
        &mut ts,
        &mut canvas,
        "Devanagari conjuncts",
        "क्षत्रिय विद्यार्थी संस्कृत",
        TextStyle::sized(22.0).with_font(deva),
        340.0,
    );
    block(
        &mut ts,
        &mut canvas,
        "CJK wrapped at 200 texels",
        "新しいゲームを始める前に、設定を確認してください。",
        TextStyle::sized(18.0).with_font(cjk),
        200.0,
    );
    block(
        &mut ts,
        &mut canvas,
        "Thai wrapped at 150 texels",
        "เริ่มเกมใหม่ ตั้งค่าเสียงและความละเอียดของหน้าจอ",
        TextStyle::sized(18.0).with_font(thai),
        150.0,
    );
    block(
        &mut ts,
        &mut canvas,
        "DejaVu Sans, falling back to CJK and Devanagari; U+E000: no font has it",
        "Score 1200 设置 नया ✈ \u{E000}",
        TextStyle::sized(18.0),
        340.0,
    );
    assert_golden(&canvas, golden("scripts"));
}

#[test]
fn golden_arabic_menu() {
    use diegetic::{Insets, Size, Ui};
    use diegetic_widgets::{Button, Column, CrossAxisAlignment, Label, Theme};
    let theme = Theme::dark();
    let mut ui = Ui::new(Size::new(300.0, 264.0));
    ui.text_mut().add_fallback_font(ARABIC).expect("font");
    ui.set_background(theme.background);
    let root = ui.set_root(
        Column::new()
            .gap(10.0)
            .padding(Insets::symmetric(28.0, 18.0))
            .cross_alignment(CrossAxisAlignment::Stretch),
    );
    ui.add_child(
        root,
        Label::new("القائمة الرئيسية")
            .with_size(24.0)
            .with_color(theme.accent),
    )
    .expect("title");
    for item in ["ابدأ اللعبة", "متابعة", "الإعدادات", "خروج"] {
        ui.add_child(root, Button::new(item)).expect("button");
    }
    ui.render();
    assert_golden(ui.canvas(), golden("arabic_menu"));
}

/// English words are shaped one by one and cached only in fonts whose
/// lookups never see the space; in a font that kerns the space against A,
/// text is shaped whole, so the pair still applies — laid out twice (the
/// second time any word cache would answer), and matching HarfBuzz 6.0.0
/// (`hb-shape SpaceKernTest.ttf`).
#[test]
fn a_font_that_kerns_the_space_is_shaped_whole() {
    let mut ts = TextSystem::without_fonts();
    let font = ts.add_font(SPACE_KERN).expect("the test font loads");
    for _ in 0..2 {
        // HarfBuzz: "T A" = [3=0+1251|1=1+251|2=2+1401], "AV A" with A-V -80.
        assert_eq!(
            shaped(&ts, font, "T A", 100.0, 2048.0),
            [(3, 0, 1251.0), (1, 1, 251.0), (2, 2, 1401.0)]
        );
        assert_eq!(
            shaped(&ts, font, "T T", 100.0, 2048.0),
            [(3, 0, 1251.0), (1, 1, 651.0), (3, 2, 1251.0)]
        );
    }
}
