//! Scripted input for the windowed host: one command per line, in window
//! pixels, replayed one command per frame (`wait` and `idle` hold frames).
//!
//! ```text
//! # comments and blank lines are skipped
//! move 412 260        cursor to (412, 260) window pixels
//! down left           a button down (left, right)
//! up left             … and up
//! click 412 260       move, left down, left up
//! wheel 2             dolly by wheel notches (positive = closer)
//! key Tab             press and release a key (Tab, Enter, Escape, Space,
//!                     Backspace, Delete, Home, End, ArrowUp/Down/Left/Right)
//! text ADA            type text (the rest of the line)
//! wait 3              render 3 frames without input
//! idle 1.0            render one second of frames without input
//! shot out/list.png   write the frame to a PNG
//! resize 640 480      ask for a new window size, pixels
//! ```

use std::fmt;
use std::path::PathBuf;

use diegetic::Key;
use diegetic::glam::Vec2;

use crate::app::{Button, TvApp};

/// One scripted command.
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// Cursor to a window position, pixels.
    Move(Vec2),
    /// A button down.
    Down(Button),
    /// A button up.
    Up(Button),
    /// Move, left down, left up.
    Click(Vec2),
    /// Wheel notches.
    Wheel(f32),
    /// Press and release a key.
    Key(Key),
    /// Typed text.
    Text(String),
    /// Frames without input.
    Wait(u32),
    /// Seconds without input.
    Idle(f32),
    /// Write the current frame as a PNG.
    Shot(PathBuf),
    /// Ask for a new window size, pixels (the window host resizes when the
    /// window system answers; headless, at once).
    Resize(u32, u32),
}

/// A line the parser could not read.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ScriptError {
    /// 1-based line number.
    pub line: usize,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for ScriptError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "script line {}: {}", self.line, self.message)
    }
}

impl std::error::Error for ScriptError {}

fn key_named(name: &str) -> Option<Key> {
    Some(match name {
        "Tab" => Key::Tab,
        "Enter" => Key::Enter,
        "Escape" => Key::Escape,
        "Space" => Key::Space,
        "Backspace" => Key::Backspace,
        "Delete" => Key::Delete,
        "Home" => Key::Home,
        "End" => Key::End,
        "ArrowUp" => Key::ArrowUp,
        "ArrowDown" => Key::ArrowDown,
        "ArrowLeft" => Key::ArrowLeft,
        "ArrowRight" => Key::ArrowRight,
        "PageUp" => Key::PageUp,
        "PageDown" => Key::PageDown,
        _ => return None,
    })
}

/// Parses a script (see the module docs).
pub fn parse(text: &str) -> Result<Vec<Command>, ScriptError> {
    let mut out = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = raw.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let err = |message: &str| ScriptError {
            line: i + 1,
            message: format!("{message}: {line:?}"),
        };
        let (word, rest) = line.split_once(char::is_whitespace).unwrap_or((line, ""));
        let rest = rest.trim();
        let num = |s: &str| -> Result<f32, ScriptError> {
            s.parse::<f32>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| err("expected a finite number"))
        };
        let point = || -> Result<Vec2, ScriptError> {
            let mut it = rest.split_whitespace();
            match (it.next(), it.next(), it.next()) {
                (Some(x), Some(y), None) => Ok(Vec2::new(num(x)?, num(y)?)),
                _ => Err(err("expected two numbers, x y")),
            }
        };
        let button = || match rest {
            "" | "left" => Ok(Button::Left),
            "right" => Ok(Button::Right),
            _ => Err(err("expected left or right")),
        };
        out.push(match word {
            "move" => Command::Move(point()?),
            "down" => Command::Down(button()?),
            "up" => Command::Up(button()?),
            "click" => Command::Click(point()?),
            "wheel" => Command::Wheel(num(rest)?),
            "key" => Command::Key(key_named(rest).ok_or_else(|| err("unknown key"))?),
            "text" => Command::Text(rest.to_string()),
            "wait" => Command::Wait(
                rest.parse::<u32>()
                    .ok()
                    .filter(|n| *n <= 100_000)
                    .ok_or_else(|| err("expected a frame count"))?,
            ),
            "idle" => {
                let s = num(rest)?;
                if !(0.0..=600.0).contains(&s) {
                    return Err(err("expected 0 to 600 seconds"));
                }
                Command::Idle(s)
            }
            "shot" if !rest.is_empty() => Command::Shot(PathBuf::from(rest)),
            "resize" => {
                let p = point()?;
                if !(p.x >= 1.0 && p.y >= 1.0 && p.x <= 8192.0 && p.y <= 8192.0) {
                    return Err(err("expected a size from 1 to 8192"));
                }
                Command::Resize(p.x as u32, p.y as u32)
            }
            _ => return Err(err("unknown command")),
        });
    }
    Ok(out)
}

/// Frames a command holds: `wait n` n, `idle s` s at `fps`, others 1.
pub fn frames_of(command: &Command, fps: f32) -> u32 {
    match command {
        Command::Wait(n) => *n,
        Command::Idle(s) => (s * fps).round() as u32,
        _ => 1,
    }
}

/// Applies the input of `command` to `app` (`wait`, `idle` and `shot` have
/// none: the caller renders frames and writes the picture; a window host
/// also asks its window for a `resize`).
pub fn apply(app: &mut TvApp, command: &Command) {
    match command {
        Command::Move(p) => app.cursor_moved(*p),
        Command::Down(b) => app.mouse_button(*b, true),
        Command::Up(b) => app.mouse_button(*b, false),
        Command::Click(p) => {
            app.cursor_moved(*p);
            app.mouse_button(Button::Left, true);
            app.mouse_button(Button::Left, false);
        }
        Command::Wheel(n) => app.wheel(*n),
        Command::Key(k) => {
            app.key(*k, true, false);
            app.key(*k, false, false);
        }
        Command::Text(t) => app.text(t),
        Command::Resize(w, h) => app.resize(*w, *h),
        Command::Wait(_) | Command::Idle(_) | Command::Shot(_) => {}
    }
}

/// The frame length of scripted runs, seconds.
pub const FRAME_DT: f32 = 1.0 / 60.0;

/// Runs `command` on a headless `app` exactly as the windowed host does:
/// its input, then as many frames as it holds. Returns the actions.
pub fn run_headless(app: &mut TvApp, command: &Command) -> Vec<String> {
    apply(app, command);
    let mut actions = Vec::new();
    for _ in 0..frames_of(command, 1.0 / FRAME_DT).max(1) {
        actions.extend(app.frame(FRAME_DT).actions);
    }
    actions
}

/// The guided tour in a `width × height` window, in window pixels: hover
/// NEW GAME, click CONTINUE, open the resolution dropdown, hover and pick
/// 1280 × 720 (with `shot`, the open list is saved there first), click the
/// name field, type ADA, Enter, Tab away, then one idle second. Positions are
/// found by replaying the tour on a headless copy of the app, so they hold
/// for any window size.
pub fn tour(
    width: u32,
    height: u32,
    shot: Option<PathBuf>,
) -> Result<Vec<Command>, Box<dyn std::error::Error>> {
    let mut app = TvApp::new(width, height)?;
    let mut out = Vec::new();
    let mut run = |app: &mut TvApp, c: Command| {
        run_headless(app, &c);
        out.push(c);
    };
    run(&mut app, Command::Wait(2));
    let at = |app: &TvApp, w| app.window_point(w).ok_or("a menu widget is not visible");
    let m = app.menu();
    let (new_game, continue_, resolution, name) = (m.new_game, m.continue_, m.resolution, m.name);
    let p = at(&app, new_game)?;
    run(&mut app, Command::Move(p));
    run(&mut app, Command::Wait(3));
    let p = at(&app, continue_)?;
    run(&mut app, Command::Move(p));
    run(&mut app, Command::Wait(2));
    run(&mut app, Command::Click(p));
    run(&mut app, Command::Wait(2));
    let p = at(&app, resolution)?;
    run(&mut app, Command::Click(p));
    run(&mut app, Command::Wait(3));
    let item = *app
        .dropdown_items()
        .get(3)
        .ok_or("the dropdown list did not open")?;
    let p = at(&app, item)?;
    run(&mut app, Command::Move(p));
    run(&mut app, Command::Wait(3));
    if let Some(path) = shot {
        run(&mut app, Command::Shot(path));
    }
    run(&mut app, Command::Click(p));
    run(&mut app, Command::Wait(2));
    let p = at(&app, name)?;
    run(&mut app, Command::Click(p));
    run(&mut app, Command::Text("ADA".into()));
    run(&mut app, Command::Key(Key::Enter));
    run(&mut app, Command::Key(Key::Tab));
    run(&mut app, Command::Wait(2));
    run(&mut app, Command::Idle(1.0));
    run(&mut app, Command::Wait(1));
    Ok(out)
}

/// `commands` as script text that [`parse`] reads back.
pub fn to_text(commands: &[Command]) -> String {
    let mut s = String::new();
    for c in commands {
        let line = match c {
            Command::Move(p) => format!("move {} {}", p.x, p.y),
            Command::Down(b) | Command::Up(b) => format!(
                "{} {}",
                if matches!(c, Command::Down(_)) {
                    "down"
                } else {
                    "up"
                },
                if *b == Button::Left { "left" } else { "right" }
            ),
            Command::Click(p) => format!("click {} {}", p.x, p.y),
            Command::Wheel(n) => format!("wheel {n}"),
            Command::Key(k) => format!("key {k:?}"),
            Command::Text(t) => format!("text {t}"),
            Command::Wait(n) => format!("wait {n}"),
            Command::Idle(s) => format!("idle {s}"),
            Command::Shot(p) => format!("shot {}", p.display()),
            Command::Resize(w, h) => format!("resize {w} {h}"),
        };
        s.push_str(&line);
        s.push('\n');
    }
    s
}
