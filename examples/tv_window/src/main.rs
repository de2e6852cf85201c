//! The TV menu in a window: move the mouse over the 3D TV and click the
//! menu; right-drag orbits, the wheel dollies, keys go to the focused
//! widget (Tab, arrows, Enter, Escape, typing).
//!
//! ```text
//! cargo run --release -p diegetic-tv-window
//! cargo run --release -p diegetic-tv-window -- --tour --screenshot target/tv_window.png
//! ```
//!
//! With `--frames N` or `--script FILE` it runs scripted: a fixed 1/60 s
//! per frame, one script command per frame (see `script.rs`), at least N
//! frames, prints each frame's upload and the UI's actions, writes the last
//! frame to `--screenshot PATH` and exits. `--tour` scripts the guided tour
//! of the menu (`--tour-shot PATH` also saves the open dropdown list);
//! `--size WxH` sets the window.

use std::error::Error;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;
use std::time::Instant;

use diegetic::glam::Vec2;
use diegetic::{Key, Modifiers};
use diegetic_tv_window::app::{Button, TvApp};
use diegetic_tv_window::render::Renderer;
use diegetic_tv_window::script::{self, Command};
use winit::application::ApplicationHandler;
use winit::dpi::PhysicalSize;
use winit::event::{ElementState, MouseButton, MouseScrollDelta, WindowEvent};
use winit::event_loop::{ActiveEventLoop, EventLoop, EventLoopProxy};
use winit::keyboard::{Key as WinitKey, ModifiersState, NamedKey};
use winit::window::{Window, WindowId};

/// Command-line options.
struct Options {
    frames: Option<u32>,
    screenshot: Option<PathBuf>,
    script: Vec<Command>,
    size: (u32, u32),
}

impl Options {
    fn scripted(&self) -> bool {
        self.frames.is_some() || !self.script.is_empty()
    }
}

fn parse_args() -> Result<Options, Box<dyn Error>> {
    let mut o = Options {
        frames: None,
        screenshot: None,
        script: Vec::new(),
        size: (960, 720),
    };
    let (mut tour, mut tour_shot) = (false, None);
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = || args.next().ok_or_else(|| format!("{a} needs a value"));
        match a.as_str() {
            "--frames" => o.frames = Some(value()?.parse()?),
            "--screenshot" => o.screenshot = Some(PathBuf::from(value()?)),
            "--script" => o.script = script::parse(&std::fs::read_to_string(value()?)?)?,
            "--tour" => tour = true,
            "--tour-shot" => tour_shot = Some(PathBuf::from(value()?)),
            "--size" => {
                let v = value()?;
                let (w, h) = v.split_once('x').ok_or("--size takes WxH")?;
                o.size = (w.parse()?, h.parse()?);
                if o.size.0 == 0 || o.size.1 == 0 {
                    return Err("--size must not be 0".into());
                }
            }
            "--help" | "-h" => {
                println!(
                    "tv_window [--size WxH] [--script FILE | --tour | --tour-shot PATH] [--frames N] [--screenshot PATH]"
                );
                std::process::exit(0);
            }
            other => return Err(format!("unknown argument {other}").into()),
        }
    }
    if tour || tour_shot.is_some() {
        o.script = script::tour(o.size.0, o.size.1, tour_shot)?;
    }
    Ok(o)
}

/// AccessKit's requests arrive as user events of the loop.
#[derive(Debug)]
enum UserEvent {
    AccessKit(accesskit_winit::Event),
}

impl From<accesskit_winit::Event> for UserEvent {
    fn from(e: accesskit_winit::Event) -> Self {
        Self::AccessKit(e)
    }
}

struct Gpu {
    surface: wgpu::Surface<'static>,
    config: wgpu::SurfaceConfiguration,
    renderer: Renderer,
}

struct Host {
    options: Options,
    proxy: EventLoopProxy<UserEvent>,
    app: TvApp,
    window: Option<Arc<Window>>,
    gpu: Option<Gpu>,
    adapter: Option<accesskit_winit::Adapter>,
    a11y_full: bool,
    frame: u32,
    next_command: usize,
    hold: u32,
    last: Instant,
    failure: Option<String>,
}

impl Host {
    fn fail(&mut self, event_loop: &ActiveEventLoop, e: impl std::fmt::Display) {
        self.failure = Some(e.to_string());
        event_loop.exit();
    }

    fn open(&mut self, event_loop: &ActiveEventLoop) -> Result<(), Box<dyn Error>> {
        let (w, h) = self.options.size;
        // Invisible until the AccessKit adapter exists (its requirement).
        let attributes = Window::default_attributes()
            .with_title("diegetic — TV menu")
            .with_inner_size(PhysicalSize::new(w, h))
            .with_visible(false);
        let window = Arc::new(event_loop.create_window(attributes)?);
        self.adapter = Some(accesskit_winit::Adapter::with_event_loop_proxy(
            event_loop,
            &window,
            self.proxy.clone(),
        ));
        window.set_visible(true);

        let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
            backends: wgpu::Backends::VULKAN,
            ..wgpu::InstanceDescriptor::new_without_display_handle()
        });
        let surface = instance.create_surface(window.clone())?;
        let adapter =
            diegetic_wgpu_host::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
                compatible_surface: Some(&surface),
                ..wgpu::RequestAdapterOptions::default()
            }))?;
        let (device, queue) =
            diegetic_wgpu_host::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
                label: Some("tv_window"),
                required_limits:
                    wgpu::Limits::downlevel_defaults().using_resolution(adapter.limits()),
                ..wgpu::DeviceDescriptor::default()
            }))?;
        let caps = surface.get_capabilities(&adapter);
        let format = caps
            .formats
            .iter()
            .copied()
            .find(wgpu::TextureFormat::is_srgb)
            .or_else(|| caps.formats.first().copied())
            .ok_or("the surface offers no format")?;
        let size = window.inner_size();
        let config = wgpu::SurfaceConfiguration {
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
            format,
            width: size.width.max(1),
            height: size.height.max(1),
            present_mode: if self.options.scripted() {
                wgpu::PresentMode::AutoNoVsync
            } else {
                wgpu::PresentMode::AutoVsync
            },
            desired_maximum_frame_latency: 2,
            alpha_mode: caps
                .alpha_modes
                .first()
                .copied()
                .unwrap_or(wgpu::CompositeAlphaMode::Auto),
            view_formats: vec![],
        };
        surface.configure(&device, &config);
        let renderer = Renderer::new(
            &device,
            &queue,
            Some(format),
            (config.width, config.height),
            self.app.canvas_size(),
        )?;
        eprintln!(
            "tv_window: {} ({:?}), surface {format:?}",
            adapter.get_info().name,
            adapter.get_info().backend
        );
        self.app.resize(config.width, config.height);
        self.gpu = Some(Gpu {
            surface,
            config,
            renderer,
        });
        window.request_redraw();
        self.window = Some(window);
        Ok(())
    }

    /// The script's input for this frame; the `shot` path when it asks for
    /// one. Returns whether the script has run out.
    fn step_script(&mut self) -> (Option<PathBuf>, bool) {
        if self.hold > 0 {
            self.hold -= 1;
            return (None, false);
        }
        let Some(command) = self.options.script.get(self.next_command).cloned() else {
            return (None, true);
        };
        self.next_command += 1;
        match &command {
            // The window system answers with a Resized event, which resizes
            // the app and the renderer.
            Command::Resize(w, h) => {
                if let Some(window) = &self.window {
                    let _ = window.request_inner_size(PhysicalSize::new(*w, *h));
                }
            }
            _ => script::apply(&mut self.app, &command),
        }
        self.hold = script::frames_of(&command, 60.0).saturating_sub(1);
        match command {
            Command::Shot(path) => (Some(path), false),
            _ => (None, false),
        }
    }

    fn redraw(&mut self, event_loop: &ActiveEventLoop) -> Result<(), Box<dyn Error>> {
        let scripted = self.options.scripted();
        let (shot, script_done) = if scripted {
            self.step_script()
        } else {
            (None, true)
        };
        let now = Instant::now();
        let dt = if scripted {
            1.0 / 60.0
        } else {
            now.duration_since(self.last).as_secs_f32()
        };
        self.last = now;
        let frame = self.app.frame(dt);
        let Some(gpu) = self.gpu.as_mut() else {
            return Ok(());
        };
        let upload = gpu
            .renderer
            .upload(self.app.canvas().pixels(), &frame.damage)?;
        if scripted {
            println!(
                "frame {}: uploaded {} bytes, mip texels {}, damage rects {}",
                self.frame,
                upload.uploaded_bytes,
                upload.regenerated_texels,
                frame.damage.len()
            );
        }
        for a in &frame.actions {
            println!("action: {a}");
        }
        let full = std::mem::take(&mut self.a11y_full);
        if let Some(update) = self.app.accessibility_update(full) {
            if let Some(adapter) = self.adapter.as_mut() {
                adapter.update_if_active(|| update);
            }
        }
        match gpu.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(texture)
            | wgpu::CurrentSurfaceTexture::Suboptimal(texture) => {
                let view = texture
                    .texture
                    .create_view(&wgpu::TextureViewDescriptor::default());
                gpu.renderer.draw(&self.app, Some(&view));
                texture.present();
            }
            wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Lost => {
                gpu.surface.configure(gpu.renderer.device(), &gpu.config);
                gpu.renderer.draw(&self.app, None);
            }
            _ => gpu.renderer.draw(&self.app, None),
        }
        if let Some(path) = shot {
            save_png(&path, &gpu.renderer)?;
            println!("wrote {}", path.display());
        }
        self.frame += 1;
        if scripted && script_done && self.frame >= self.options.frames.unwrap_or(0) {
            if let Some(path) = self.options.screenshot.clone() {
                save_png(&path, &gpu.renderer)?;
                println!("wrote {}", path.display());
            }
            println!("done after {} frames", self.frame);
            event_loop.exit();
            return Ok(());
        }
        if let Some(w) = &self.window {
            w.request_redraw();
        }
        Ok(())
    }
}

fn save_png(path: &std::path::Path, renderer: &Renderer) -> Result<(), Box<dyn Error>> {
    let (w, h) = renderer.size();
    let pixels = renderer.read_frame()?;
    let size = tiny_skia::IntSize::from_wh(w, h).ok_or("empty frame")?;
    // Opaque, so premultiplied and straight agree.
    let pixmap = tiny_skia::Pixmap::from_vec(pixels, size).ok_or("frame size mismatch")?;
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)?;
    }
    pixmap.save_png(path)?;
    Ok(())
}

fn key_of(key: &WinitKey) -> Option<Key> {
    Some(match key {
        WinitKey::Named(n) => match n {
            NamedKey::Enter => Key::Enter,
            NamedKey::Space => Key::Space,
            NamedKey::Escape => Key::Escape,
            NamedKey::Tab => Key::Tab,
            NamedKey::ArrowUp => Key::ArrowUp,
            NamedKey::ArrowDown => Key::ArrowDown,
            NamedKey::ArrowLeft => Key::ArrowLeft,
            NamedKey::ArrowRight => Key::ArrowRight,
            NamedKey::Home => Key::Home,
            NamedKey::End => Key::End,
            NamedKey::Backspace => Key::Backspace,
            NamedKey::Delete => Key::Delete,
            NamedKey::PageUp => Key::PageUp,
            NamedKey::PageDown => Key::PageDown,
            _ => return None,
        },
        WinitKey::Character(s) => Key::Character(s.chars().next()?),
        _ => return None,
    })
}

impl ApplicationHandler<UserEvent> for Host {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.window.is_none() {
            if let Err(e) = self.open(event_loop) {
                self.fail(event_loop, e);
            }
        }
    }

    fn user_event(&mut self, _: &ActiveEventLoop, event: UserEvent) {
        let UserEvent::AccessKit(e) = event;
        match e.window_event {
            accesskit_winit::WindowEvent::InitialTreeRequested => self.a11y_full = true,
            accesskit_winit::WindowEvent::ActionRequested(request) => {
                self.app.accessibility_action(request);
            }
            accesskit_winit::WindowEvent::AccessibilityDeactivated => {}
        }
        if let Some(w) = &self.window {
            w.request_redraw();
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _: WindowId, event: WindowEvent) {
        if let (Some(adapter), Some(window)) = (self.adapter.as_mut(), self.window.as_ref()) {
            adapter.process_event(window, &event);
        }
        match event {
            WindowEvent::CloseRequested => event_loop.exit(),
            WindowEvent::Resized(size) => {
                if let Some(gpu) = self.gpu.as_mut() {
                    gpu.config.width = size.width.max(1);
                    gpu.config.height = size.height.max(1);
                    gpu.surface.configure(gpu.renderer.device(), &gpu.config);
                    gpu.renderer.resize(gpu.config.width, gpu.config.height);
                }
                self.app.resize(size.width, size.height);
            }
            WindowEvent::CursorMoved { position, .. } => self
                .app
                .cursor_moved(Vec2::new(position.x as f32, position.y as f32)),
            WindowEvent::CursorLeft { .. } => self.app.cursor_left(),
            WindowEvent::MouseInput { state, button, .. } => {
                let pressed = state == ElementState::Pressed;
                match button {
                    MouseButton::Left => self.app.mouse_button(Button::Left, pressed),
                    MouseButton::Right => self.app.mouse_button(Button::Right, pressed),
                    _ => {}
                }
            }
            WindowEvent::MouseWheel { delta, .. } => self.app.wheel(match delta {
                MouseScrollDelta::LineDelta(_, y) => y,
                MouseScrollDelta::PixelDelta(p) => p.y as f32 / 40.0,
            }),
            WindowEvent::ModifiersChanged(m) => {
                let s = m.state();
                self.app.set_modifiers(Modifiers {
                    shift: s.contains(ModifiersState::SHIFT),
                    ctrl: s.contains(ModifiersState::CONTROL) || s.contains(ModifiersState::SUPER),
                    alt: s.contains(ModifiersState::ALT),
                });
            }
            WindowEvent::KeyboardInput { event, .. } => {
                let pressed = event.state == ElementState::Pressed;
                if let Some(key) = key_of(&event.logical_key) {
                    self.app.key(key, pressed, event.repeat);
                }
                // Printable text (not for Enter / Tab / Backspace, which are keys).
                if pressed {
                    if let Some(text) = event.text.as_deref() {
                        if text.chars().all(|c| !c.is_control()) {
                            self.app.text(text);
                        }
                    }
                }
            }
            WindowEvent::RedrawRequested => {
                if let Err(e) = self.redraw(event_loop) {
                    self.fail(event_loop, e);
                }
            }
            _ => {}
        }
    }
}

fn run() -> Result<(), Box<dyn Error>> {
    let options = parse_args()?;
    let event_loop = EventLoop::<UserEvent>::with_user_event().build()?;
    let (w, h) = options.size;
    let mut host = Host {
        proxy: event_loop.create_proxy(),
        app: TvApp::new(w, h)?,
        options,
        window: None,
        gpu: None,
        adapter: None,
        a11y_full: true,
        frame: 0,
        next_command: 0,
        hold: 0,
        last: Instant::now(),
        failure: None,
    };
    event_loop.run_app(&mut host)?;
    match host.failure {
        Some(e) => Err(e.into()),
        None => Ok(()),
    }
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("tv_window failed: {e}");
            ExitCode::FAILURE
        }
    }
}
