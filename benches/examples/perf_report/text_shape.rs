//! What shaping costs English menus: `TextSystem::layout` (harfrust shaping,
//! bidi check, UAX #14 breaks, wrapping, placement) against the pipeline
//! before shaping — one glyph per character from the cmap, fontdue's
//! metrics and `kern` pairs, greedy wrapping at spaces — on the same
//! strings, font and width, interleaved.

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
}
