//! The measuring harness of `perf_report` (`cargo run --release --example
//! perf_report`, in `examples/perf_report/` of this crate): one definition of
//! "interleaved rounds", of "median of rounds", of the spread printed next to
//! every ratio, and of the seeded generator, so every figure is taken the
//! same way.
//!
//! A ratio is never the quotient of two separately taken minima or medians:
//! the contender and its baseline run alternately, one round after another,
//! and the figure is the median of the per-round ratios, printed with the
//! 10th and 90th percentile of those ratios (`<key>_p10`, `<key>_p90`). A
//! slow spell on this shared machine then slows both sides of the rounds it
//! falls in instead of one side of the whole figure.
//!
//! Times are seconds throughout.

#![forbid(unsafe_code)]

use std::time::Instant;

/// The median of `v` (the upper one for an even count); `v` must not be empty.
pub fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// The `q`-quantile of `v` (`q` in `[0, 1]`), linear between the two nearest
/// ranks; `v` must not be empty.
pub fn quantile(mut v: Vec<f64>, q: f64) -> f64 {
    v.sort_by(f64::total_cmp);
    let at = q.clamp(0.0, 1.0) * (v.len() - 1) as f64;
    let (lo, hi) = (at.floor() as usize, at.ceil() as usize);
    v[lo] + (v[hi] - v[lo]) * (at - lo as f64)
}

/// Seconds one call of `f` takes on the CPU: the wall-clock time minus the
/// time this thread spent waiting on a run queue meanwhile (Linux's
/// per-thread scheduler statistics), so a sample during which another
/// process took the core does not count that process's time. The plain
/// wall-clock time where those statistics are missing ([`clock`] says which).
pub fn time(f: impl FnOnce()) -> f64 {
    let d0 = run_queue_wait_ns();
    let t = Instant::now();
    f();
    let wall = t.elapsed().as_secs_f64();
    match (d0, run_queue_wait_ns()) {
        // A wait longer than the sample can only come from the moments
        // around the clock reads; the wall time is then the better figure.
        (Some(a), Some(b)) if b >= a && ((b - a) as f64 * 1e-9) < wall => {
            wall - (b - a) as f64 * 1e-9
        }
        _ => wall,
    }
}

/// What [`time`] measures here, printed at the top of the report.
pub fn clock() -> &'static str {
    if run_queue_wait_ns().is_some() {
        "on-cpu (wall clock minus run-queue wait, /proc/thread-self/schedstat)"
    } else {
        "wall clock (no per-thread scheduler statistics here)"
    }
}

/// Nanoseconds the calling thread has waited on a run queue since it
/// started: the second field of `/proc/thread-self/schedstat`. `None`
/// where the file is missing or reads as zeros (statistics off).
fn run_queue_wait_ns() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let mut fields = s.split_whitespace().map(str::parse::<u64>);
    let (Some(Ok(ran)), Some(Ok(waited))) = (fields.next(), fields.next()) else {
        return None;
    };
    (ran > 0 || waited > 0).then_some(waited)
}

/// A contender of [`interleaved`]: given the round's index, runs its
/// workload once and returns the seconds it took (per item, if it times
/// several — each contender scales its own figure, and may time only part
/// of what it does, e.g. not the setup of its input).
pub type Contender<'a> = &'a mut dyn FnMut(usize) -> f64;

/// Per-round times of several contenders, taken by [`interleaved`].
#[derive(Debug)]
pub struct Rounds {
    /// `times[round][contender]`, seconds.
    times: Vec<Vec<f64>>,
}

/// The median of a figure over the rounds, with its 10th and 90th percentile.
#[derive(Clone, Copy, Debug)]
pub struct Spread {
    /// The median over the rounds.
    pub median: f64,
    /// The 10th percentile.
    pub p10: f64,
    /// The 90th percentile.
    pub p90: f64,
}

impl Spread {
    /// The spread of `v` (not empty).
    pub fn of(v: Vec<f64>) -> Self {
        Self {
            median: median(v.clone()),
            p10: quantile(v.clone(), 0.1),
            p90: quantile(v, 0.9),
        }
    }

    /// Prints `key: median`, `key_p10: p10` and `key_p90: p90` with
    /// `decimals` places.
    pub fn print(&self, key: &str, decimals: usize) {
        println!("{key}: {:.decimals$}", self.median);
        println!("{key}_p10: {:.decimals$}", self.p10);
        println!("{key}_p90: {:.decimals$}", self.p90);
    }
}

impl Rounds {
    /// Seconds of contender `k` in round `round`.
    pub fn time(&self, round: usize, k: usize) -> f64 {
        self.times[round][k]
    }

    /// Median seconds of contender `k` over the rounds.
    pub fn median(&self, k: usize) -> f64 {
        median(self.times.iter().map(|r| r[k]).collect())
    }

    /// The per-round ratio `time[num] / time[den]`: its median and spread.
    pub fn ratio(&self, num: usize, den: usize) -> Spread {
        Spread::of(self.times.iter().map(|r| r[num] / r[den]).collect())
    }
}

/// Runs every contender in turn for `rounds` rounds and returns the times.
/// In its turn a contender runs twice and the faster run counts: the first
/// run brings its working set back into the caches the contender before it
/// evicted, and a run that another process interrupted (its caches refilled
/// after the switch) gets a second chance — so a round's figures describe
/// each contender warm, as it runs in a loop, and the per-round ratios do
/// not depend on which contender went before. The first contender of a
/// round rotates from round to round, so none of them always runs first.
/// One untimed warm-up round runs first.
pub fn interleaved(rounds: usize, contenders: &mut [Contender<'_>]) -> Rounds {
    let n = contenders.len();
    for c in contenders.iter_mut() {
        c(0);
    }
    let mut times = Vec::with_capacity(rounds);
    for round in 0..rounds {
        let mut row = vec![0.0; n];
        for k in 0..n {
            let i = (round + k) % n;
            let c = &mut contenders[i];
            row[i] = (0..TURN_RUNS)
                .map(|_| c(round))
                .fold(f64::INFINITY, f64::min);
        }
        times.push(row);
    }
    Rounds { times }
}

/// Runs of a contender in its turn of a round (see [`interleaved`]).
const TURN_RUNS: usize = 2;

/// `n` elements of `v` spread evenly over it (every `len / n`-th): the fixed
/// inputs a slow baseline times in every round, so that its rounds all
/// measure the same work and differ only by the machine's noise.
pub fn spread_sample<T: Clone>(v: &[T], n: usize) -> Vec<T> {
    let step = (v.len() / n.max(1)).max(1);
    v.iter().step_by(step).take(n).cloned().collect()
}

/// A tiny deterministic xorshift generator (the same seed, the same inputs
/// in every run, so runs compare). The field is the state; seed it non-zero.
#[derive(Debug)]
pub struct Rng(pub u64);

impl Rng {
    /// Uniform in `[0, 1)`, 24 bits.
    pub fn f(&mut self) -> f32 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 40) as f32 / (1u64 << 24) as f32
    }
}
