//! What shaping costs English menus: `TextSystem::layout` (harfrust shaping,
//! bidi check, UAX #14 breaks, wrapping, placement) against the pipeline
//! before shaping — one glyph per character from the cmap, fontdue's
//! metrics and `kern` pairs, greedy wrapping at spaces — on the same
//! strings, font and width, interleaved.
//!
//! `text_shaped_vs_unshaped_layout` relays out a menu's strings, whose
//! words the text system has shaped before (its word cache answers, as in a
//! running game); `_new_words` gives every word of every layout a suffix
//! never seen before, so each word is shaped by harfrust (the cache's miss
//! path, as for a score counter's first values).

use std::hint::black_box;

use diegetic::{TextStyle, TextSystem};
use diegetic_benches::{interleaved, time};

/// Menu-like Latin strings, each laid out within [`WIDTH`].
const TEXTS: [&str; 8] = [
    "NEW GAME",
    "CONTINUE",
    "Settings",
    "Resolution 1920 × 1080",
    "Audio volume and subtitles",
    "Press any key to continue, or wait for the intro to finish.",
    "Player one",
    "The quick brown fox jumps over the lazy dog; office affinity.",
];
const WIDTH: f32 = 240.0;
const PX: f32 = 16.0;
const ROUNDS: usize = 41;
const REPEAT: usize = 20;

/// The pre-shaping pipeline: glyphs, pen positions and line starts.
fn unshaped_layout(
    font: &fontdue::Font,
    text: &str,
    px: f32,
    max_w: f32,
) -> (Vec<(u16, f32)>, Vec<usize>) {
    let mut glyphs: Vec<(u16, f32)> = Vec::with_capacity(text.len());
    let mut lines = vec![0];
    let (mut pen, mut prev, mut last_space) = (0.0f32, None, None);
    for ch in text.chars() {
        let index = font.lookup_glyph_index(ch);
        let m = font.metrics_indexed(index, px);
        let kern = prev
            .and_then(|p| font.horizontal_kern_indexed(p, index, px))
            .unwrap_or(0.0);
        if ch == ' ' {
            last_space = Some(glyphs.len() + 1);
        } else if pen + kern + m.advance_width > max_w {
            if let Some(at) = last_space.take() {
                lines.push(at);
                pen = glyphs[at..].iter().map(|g| g.1).sum();
            }
        }
        pen += kern;
        glyphs.push((index, m.advance_width + kern));
        pen += m.advance_width;
        prev = Some(index);
    }
    (glyphs, lines)
}

pub fn run() {
    let ts = TextSystem::new();
    let style = TextStyle::sized(PX);
    let font = fontdue::Font::from_bytes(dejavu::sans::regular(), fontdue::FontSettings::default())
        .expect("the default font parses");
    let glyphs: usize = TEXTS.iter().map(|t| t.chars().count()).sum();
    let rounds = interleaved(
        ROUNDS,
        &mut [
            &mut |_| {
                time(|| {
                    for _ in 0..REPEAT {
                        for t in TEXTS {
                            black_box(ts.layout(black_box(t), &style, WIDTH));
                        }
                    }
                }) / REPEAT as f64
            },
            &mut |_| {
                time(|| {
                    for _ in 0..REPEAT {
                        for t in TEXTS {
                            black_box(unshaped_layout(&font, black_box(t), PX, WIDTH));
                        }
                    }
                }) / REPEAT as f64
            },
        ],
    );
    let fresh = new_words(&ts, &style, &font);
    println!(
        "text_shape_us_per_100_glyphs: {:.2}",
        rounds.median(0) * 1e6 * 100.0 / glyphs as f64
    );
    println!(
        "text_unshaped_us_per_100_glyphs: {:.2}",
        rounds.median(1) * 1e6 * 100.0 / glyphs as f64
    );
    rounds
        .ratio(0, 1)
        .print("text_shaped_vs_unshaped_layout", 2);
    fresh
        .ratio(0, 1)
        .print("text_shaped_vs_unshaped_layout_new_words", 2);
}

/// The texts with every word made new: a three-letter suffix from a counter
/// that never repeats within the run (17,576 values). Each call of a
/// contender (the warm-up, and both runs of every turn) takes the next
/// sets, so the word cache never answers. Returns the rounds: shaped, then
/// unshaped.
fn new_words(ts: &TextSystem, style: &TextStyle, font: &fontdue::Font) -> diegetic_benches::Rounds {
    let calls = 2 * ROUNDS + 4;
    let sets: Vec<[String; 8]> = (1..=calls * REPEAT)
        .map(|n| {
            let suffix: String = [n / 676, n / 26, n]
                .iter()
                .map(|&v| char::from(b'a' + u8::try_from(v % 26).unwrap_or(0)))
                .collect();
            TEXTS.map(|t| {
                t.split(' ')
                    .map(|w| format!("{w}{suffix}"))
                    .collect::<Vec<_>>()
                    .join(" ")
            })
        })
        .collect();
    let (mut shaped_call, mut unshaped_call) = (0usize, 0usize);
    let batch = |call: &mut usize| {
        let at = (*call % calls) * REPEAT;
        *call += 1;
        &sets[at..at + REPEAT]
    };
    interleaved(
        ROUNDS,
        &mut [
            &mut |_| {
                let batch = batch(&mut shaped_call);
                time(|| {
                    for set in batch {
                        for t in set {
                            black_box(ts.layout(black_box(t), style, WIDTH));
                        }
                    }
                }) / REPEAT as f64
            },
            &mut |_| {
                let batch = batch(&mut unshaped_call);
                time(|| {
                    for set in batch {
                        for t in set {
                            black_box(unshaped_layout(font, black_box(t), PX, WIDTH));
                        }
                    }
                }) / REPEAT as f64
            },
        ],
    )
}
