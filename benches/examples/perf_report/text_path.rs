//! Text on a curve, printed inside the `spline` section: laying out a
//! 200-glyph caption along a wavy natural spline in texture space (shaping
//! and kerning, arc-length placement, `spacing: auto` with the ink-box
//! nudge), and drawing it from glyph outlines (cached after the first draw).
//! The exact-spacing layout (no curvature integration) is the baseline its
//! ratio is against.

use std::hint::black_box;

use diegetic::glam::Vec2;
use diegetic::render::{
    Canvas, Color, PaintScratch, PathSpacing, PathTextOptions, TextStyle, TextSystem,
};
use diegetic::spline::Spline;
use diegetic_benches::{interleaved, median, time};

const GLYPHS: usize = 200;
/// Interleaved timing rounds.
const ROUNDS: usize = 21;
/// Layouts per round and contender.
const REPEATS: usize = 20;

pub fn run() {
    // A wave 2,400 texels long: room for 200 glyphs at 14 texels.
    let points: Vec<Vec2> = (0..=24)
        .map(|i| {
            Vec2::new(
                40.0 + i as f32 * 90.0,
                300.0 + 120.0 * (i as f32 * 0.9).sin(),
            )
        })
        .collect();
    let Ok(wave) = Spline::natural(&points) else {
        println!("text_path_error: the natural spline rejected the wave");
        return;
    };
    let words = "curved text follows the spline ";
    let text: String = words.chars().cycle().take(GLYPHS).collect();
    let style = TextStyle::sized(14.0);
    let ts = TextSystem::new();
    let auto = PathTextOptions::default();
    let exact = PathTextOptions::default().with_spacing(PathSpacing::Exact);
    let probe = ts.layout_on_path(&text, &style, &wave, &auto);

    let layouts = |opts: &PathTextOptions| {
        time(|| {
            for _ in 0..REPEATS {
                black_box(ts.layout_on_path(black_box(&text), &style, &wave, opts));
            }
        }) / REPEATS as f64
    };
    let rounds = interleaved(
        ROUNDS,
        &mut [&mut |_| layouts(&auto), &mut |_| layouts(&exact)],
    );
    let col = |k: usize| rounds.median(k);

    // Drawing: the first draw builds the outlines, later ones only fill.
    let mut ts = ts;
    let mut scratch = PaintScratch::new();
    let Ok(mut canvas) = Canvas::new(2400, 600) else {
        println!("text_path_error: canvas");
        return;
    };
    let mut draw = |ts: &mut TextSystem| {
        time(|| {
            let mut p = canvas.painter(ts, &mut scratch.masks);
            p.draw_text_on_path(&probe, Vec2::ZERO, Color::WHITE);
        })
    };
    let first = draw(&mut ts);
    let draws: Vec<f64> = (0..ROUNDS).map(|_| draw(&mut ts)).collect();

    println!("text_on_path_glyphs: {}", probe.glyphs().len());
    println!("text_on_path_hidden_glyphs: {}", probe.hidden_glyphs());
    println!("text_on_path_layout_us_200_glyphs: {:.1}", col(0) * 1e6);
    println!(
        "text_on_path_layout_exact_us_200_glyphs: {:.1}",
        col(1) * 1e6
    );
    rounds.ratio(0, 1).print("text_on_path_auto_vs_exact", 2);
    println!("text_on_path_draw_first_us_200_glyphs: {:.0}", first * 1e6);
    println!(
        "text_on_path_draw_us_200_glyphs: {:.0}",
        median(draws) * 1e6
    );
}
