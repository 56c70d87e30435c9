//! `cargo xtask browser-test`: the site of `cargo xtask web`, served on
//! 127.0.0.1, in headless Chromium through WebDriver. It checks that the
//! first frame's text is `zeta render`'s for the same lesson, step and
//! size; plays a journey (n to the next step, a parameter typed, an
//! exercise answered ✓, a reload that keeps the place and the ✓); that
//! `e` hands out an SVG that parses and a CSV; and it measures the budgets
//! of docs/performance.md. A screenshot goes to target/web-test/.

use std::fs;
use std::io::{BufRead, BufReader, Write};
use std::net::TcpListener;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::thread;
use std::time::{Duration, Instant};

use serde_json::Value;

use crate::webdriver::{Driver, Session};

/// WebDriver's Enter and Tab keys.
const ENTER: char = '\u{E007}';
const TAB: char = '\u{E004}';

/// The most requests the test's server answers before it stops by itself.
const MAX_REQUESTS: usize = 10_000;

pub fn run(root: &Path) -> Result<(), String> {
    let site = root.join("target/web");
    if !site.join("index.html").exists() {
        return Err(
            "there is no target/web/index.html: build the site with `cargo xtask web`".into(),
        );
    }
    let port = serve(site)?;
    let driver = Driver::start()?;
    let out = root.join("target/web-test");
    let _ = fs::remove_dir_all(&out);
    fs::create_dir_all(&out).map_err(|e| e.to_string())?;
    let session = driver.session(&out.join("profile"), 1280, 800)?;
    let base = format!("http://127.0.0.1:{port}/index.html");

    // The first frame is zeta render's.
    session.navigate(&format!("{base}#lesson=underdamped&step=2"))?;
    let first = frame_text(&session, |text| !text.is_empty())?;
    let (width, height) = size(&first);
    let rendered = zeta_render(root, "underdamped", 2, width, height)?;
    if first.trim_end() != rendered.trim_end() {
        fs::write(out.join("page.txt"), &first).map_err(|e| e.to_string())?;
        fs::write(out.join("render.txt"), &rendered).map_err(|e| e.to_string())?;
        return Err(format!(
            "the first frame ({width}×{height}) is not zeta render's: see target/web-test/page.txt and render.txt"
        ));
    }
    println!("ok: the first frame ({width}×{height}) is zeta render's");
    let first_frame_ms = number(
        &session.script("return performance.getEntriesByName('zeta-first-frame')[0].startTime;")?,
    )?;
    let screenshot = session.screenshot()?;
    fs::write(out.join("screenshot.png"), screenshot).map_err(|e| e.to_string())?;

    // The journey: back to step 1, n, a parameter typed, the exercise answered.
    session.navigate(&format!("{base}#lesson=underdamped&step=1"))?;
    frame_text(&session, |text| text.contains("step 1 of"))?;
    session.keys("n")?;
    frame_text(&session, |text| text.contains("step 2 of"))?;
    println!("ok: n goes to the next step");
    session.keys(&format!("{TAB}{ENTER}\u{E009}u\u{E000}2*0.25{ENTER}"))?;
    frame_text(&session, |text| text.contains("2*0.25"))?;
    println!("ok: a parameter typed as an expression is taken");
    session.keys(&format!("a0.5/(2*sqrt(40*0.1)){ENTER}"))?;
    let answered = frame_text(&session, |text| text.contains('✓'))?;
    if !answered.contains("step 2 of") {
        return Err(format!("the answer moved the place:\n{answered}"));
    }
    println!("ok: the exercise is answered ✓");
    session.refresh()?;
    frame_text(&session, |text| {
        text.contains("step 2 of") && text.contains('✓')
    })?;
    println!("ok: a reload keeps the place and the ✓");

    // Export: the files handed to the browser, read back.
    session.script(
        "window.zetaExports = []; const made = URL.createObjectURL; \
         URL.createObjectURL = blob => { window.zetaExports.push(blob); return made.call(URL, blob); };",
    )?;
    session.keys("e")?;
    frame_text(&session, |text| text.contains("exported"))?;
    let checked = session.script_async(
        "const done = arguments[arguments.length - 1]; \
         Promise.all(window.zetaExports.map(b => b.text())).then(texts => done(texts.map(t => { \
           const svg = new DOMParser().parseFromString(t, 'image/svg+xml'); \
           return {svg: svg.documentElement.nodeName === 'svg' \
             && svg.getElementsByTagName('parsererror').length === 0, start: t.slice(0, 40)}; })));",
    )?;
    let files = checked.as_array().ok_or("no exports")?;
    let svg_ok = files.first().is_some_and(|f| f["svg"] == Value::Bool(true));
    let csv_ok = files.get(1).is_some_and(|f| {
        f["start"]
            .as_str()
            .is_some_and(|s| s.starts_with("series,piece,"))
    });
    if files.len() != 2 || !svg_ok || !csv_ok {
        return Err(format!(
            "export did not give a well-formed SVG and a CSV: {checked}"
        ));
    }
    println!("ok: e downloads a well-formed SVG and its CSV");

    // Keystroke → frame: each `g` updates the model and redraws the grid
    // inside its keydown handler (layout and paint not included).
    let timings = session.script(
        "const times = []; for (let i = 0; i < 41; i++) { const t = performance.now(); \
         window.dispatchEvent(new KeyboardEvent('keydown', {key: 'g'})); \
         times.push(performance.now() - t); } times.sort((a, b) => a - b); \
         return [times[20], times[40]];",
    )?;
    let wasm = site_file(root, "_bg.wasm")?;
    let bytes = fs::metadata(&wasm).map_err(|e| e.to_string())?.len();
    let gzipped = gzip_size(&wasm)?;
    println!(
        "budgets: first frame {first_frame_ms:.0} ms after navigation start; keystroke → frame median {:.1} ms, max {:.1} ms (41 presses of g); wasm {bytes} bytes, {gzipped} gzipped",
        number(&timings[0])?,
        number(&timings[1])?
    );
    Ok(())
}

/// The text of `#frame-text` once `ready` holds (within 30 s).
fn frame_text(session: &Session, ready: impl Fn(&str) -> bool) -> Result<String, String> {
    let deadline = Instant::now() + Duration::from_secs(30);
    let mut text = String::new();
    while Instant::now() < deadline {
        let value = session.script(
            "const e = document.getElementById('frame-text'); return e ? e.textContent : '';",
        );
        if let Ok(Value::String(now)) = value {
            if ready(&now) {
                return Ok(now);
            }
            text = now;
        }
        thread::sleep(Duration::from_millis(100));
    }
    Err(format!(
        "the page did not show what was expected in 30 s; it shows:\n{text}"
    ))
}

/// The width (in characters of its longest line) and height of a frame.
fn size(frame: &str) -> (u16, u16) {
    let width = frame.lines().map(|l| l.chars().count()).max().unwrap_or(0);
    (width as u16, frame.lines().count() as u16)
}

/// `zeta render` of a lesson's step at a size, run as a student would.
fn zeta_render(
    root: &Path,
    lesson: &str,
    step: usize,
    width: u16,
    height: u16,
) -> Result<String, String> {
    let output = Command::new(env!("CARGO"))
        .current_dir(root)
        .args([
            "run", "--quiet", "-p", "zeta", "--", "render", "--lesson", lesson,
        ])
        .args(["--step", &step.to_string(), "--width", &width.to_string()])
        .args(["--height", &height.to_string()])
        .output()
        .map_err(|e| e.to_string())?;
    if !output.status.success() {
        return Err(format!(
            "zeta render failed: {}",
            String::from_utf8_lossy(&output.stderr)
        ));
    }
    Ok(String::from_utf8_lossy(&output.stdout).into_owned())
}

fn number(value: &Value) -> Result<f64, String> {
    value
        .as_f64()
        .ok_or_else(|| format!("not a number: {value}"))
}

/// The file of target/web whose name ends in `suffix`.
fn site_file(root: &Path, suffix: &str) -> Result<PathBuf, String> {
    let dir = root.join("target/web");
    fs::read_dir(&dir)
        .map_err(|e| e.to_string())?
        .filter_map(|entry| entry.ok().map(|e| e.path()))
        .find(|path| path.to_string_lossy().ends_with(suffix))
        .ok_or_else(|| format!("no *{suffix} in {}", dir.display()))
}

/// The size of `file` compressed by `gzip -9`.
fn gzip_size(file: &Path) -> Result<usize, String> {
    let output = Command::new("gzip")
        .args(["-9", "-c"])
        .arg(file)
        .output()
        .map_err(|e| format!("gzip: {e}"))?;
    Ok(output.stdout.len())
}

/// Serves the files of `site` on 127.0.0.1 (a port of its own) from a
/// thread, for at most [`MAX_REQUESTS`] requests; the port.
fn serve(site: PathBuf) -> Result<u16, String> {
    let listener = TcpListener::bind("127.0.0.1:0").map_err(|e| e.to_string())?;
    let port = listener.local_addr().map_err(|e| e.to_string())?.port();
    thread::spawn(move || {
        for stream in listener.incoming().take(MAX_REQUESTS) {
            let Ok(mut stream) = stream else { continue };
            let mut line = String::new();
            if BufReader::new(&stream).read_line(&mut line).is_err() {
                continue;
            }
            let path = line.split_whitespace().nth(1).unwrap_or("/");
            let name = path
                .split(['?', '#'])
                .next()
                .unwrap_or("")
                .trim_start_matches('/');
            let name = if name.is_empty() { "index.html" } else { name };
            let file = site.join(name);
            let inside = !name.contains("..");
            let (status, kind, body) = match fs::read(&file) {
                Ok(body) if inside => ("200 OK", content_type(name), body),
                _ => ("404 Not Found", "text/plain", b"not found".to_vec()),
            };
            let head = format!(
                "HTTP/1.1 {status}\r\nContent-Type: {kind}\r\nContent-Length: {}\r\nConnection: close\r\n\r\n",
                body.len()
            );
            let _ = stream
                .write_all(head.as_bytes())
                .and_then(|()| stream.write_all(&body));
        }
    });
    Ok(port)
}

fn content_type(name: &str) -> &'static str {
    match name.rsplit('.').next() {
        Some("html") => "text/html; charset=utf-8",
        Some("js") => "text/javascript",
        Some("wasm") => "application/wasm",
        _ => "application/octet-stream",
    }
}
