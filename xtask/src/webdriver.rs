//! Just enough WebDriver (W3C, JSON over HTTP on 127.0.0.1) to drive
//! headless Chromium through chromedriver, on std's TcpStream: a session,
//! navigation, scripts, key presses and a screenshot. A crate
//! (fantoccini, thirtyfour) would bring an async runtime and an HTTP stack
//! for these six requests.

use std::io::{BufRead, BufReader, Write};
use std::net::{TcpListener, TcpStream};
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::thread;
use std::time::{Duration, Instant};

use serde_json::{Value, json};

/// chromedriver, running on a port of 127.0.0.1 until dropped.
pub struct Driver {
    port: u16,
    process: Child,
}

/// One browser session.
pub struct Session<'a> {
    driver: &'a Driver,
    id: String,
}

/// A free port on 127.0.0.1.
pub fn free_port() -> Result<u16, String> {
    let listener = TcpListener::bind("127.0.0.1:0").map_err(|e| e.to_string())?;
    Ok(listener.local_addr().map_err(|e| e.to_string())?.port())
}

impl Driver {
    /// Starts chromedriver and waits (at most 20 s) until it is ready.
    pub fn start() -> Result<Driver, String> {
        let port = free_port()?;
        let process = Command::new("chromedriver")
            .arg(format!("--port={port}"))
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .map_err(|e| {
                format!("chromedriver is missing ({e}): install it with `apt-get install chromium chromium-driver`")
            })?;
        let driver = Driver { port, process };
        let deadline = Instant::now() + Duration::from_secs(20);
        while Instant::now() < deadline {
            if let Ok(status) = driver.request("GET", "/status", None)
                && status["value"]["ready"] == json!(true)
            {
                return Ok(driver);
            }
            thread::sleep(Duration::from_millis(100));
        }
        Err("chromedriver did not become ready in 20 s".into())
    }

    /// One request; the JSON answer, or its error as text.
    fn request(&self, method: &str, path: &str, body: Option<&Value>) -> Result<Value, String> {
        let mut stream = TcpStream::connect(("127.0.0.1", self.port)).map_err(|e| e.to_string())?;
        stream
            .set_read_timeout(Some(Duration::from_secs(60)))
            .map_err(|e| e.to_string())?;
        let body = body.map(Value::to_string).unwrap_or_default();
        let head = format!(
            "{method} {path} HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n\r\n",
            body.len()
        );
        stream
            .write_all(head.as_bytes())
            .and_then(|()| stream.write_all(body.as_bytes()))
            .map_err(|e| e.to_string())?;
        let json = body_of(&mut BufReader::new(stream))?;
        let value: Value = serde_json::from_str(&json).map_err(|e| format!("{e}: {json}"))?;
        match value["value"].get("error") {
            Some(error) => Err(format!("{error}: {}", value["value"]["message"])),
            None => Ok(value),
        }
    }

    /// A headless Chromium session with a fresh profile in `profile`, as
    /// root needs it, with the network to anything but 127.0.0.1 unused.
    pub fn session(&self, profile: &Path, width: u32, height: u32) -> Result<Session<'_>, String> {
        let args = [
            "--headless".to_string(),
            "--no-sandbox".into(),
            "--disable-gpu".into(),
            "--disable-quic".into(),
            "--no-first-run".into(),
            "--disable-background-networking".into(),
            "--disable-component-update".into(),
            "--disable-sync".into(),
            format!("--user-data-dir={}", profile.display()),
            format!("--window-size={width},{height}"),
        ];
        let capabilities = json!({"capabilities": {"alwaysMatch": {
            "browserName": "chrome",
            "goog:chromeOptions": {"binary": "/usr/bin/chromium", "args": args},
        }}});
        let answer = self.request("POST", "/session", Some(&capabilities))?;
        let id = answer["value"]["sessionId"]
            .as_str()
            .ok_or("no session id")?
            .to_string();
        Ok(Session { driver: self, id })
    }
}

/// The body of an HTTP answer: as long as its Content-Length says
/// (chromedriver keeps the connection open after it), else to the end.
fn body_of(answer: &mut impl BufRead) -> Result<String, String> {
    let mut length = None;
    loop {
        let mut line = String::new();
        if answer.read_line(&mut line).map_err(|e| e.to_string())? == 0 {
            return Err("the answer ended in its header".into());
        }
        let line = line.trim_end();
        if line.is_empty() {
            break;
        }
        if let Some((name, value)) = line.split_once(':')
            && name.eq_ignore_ascii_case("content-length")
        {
            length = value.trim().parse::<usize>().ok();
        }
    }
    let mut body = Vec::new();
    match length {
        Some(length) => {
            body.resize(length, 0);
            answer.read_exact(&mut body).map_err(|e| e.to_string())?;
        }
        None => {
            answer.read_to_end(&mut body).map_err(|e| e.to_string())?;
        }
    }
    String::from_utf8(body).map_err(|e| e.to_string())
}

impl Drop for Driver {
    fn drop(&mut self) {
        let _ = self.process.kill();
        let _ = self.process.wait();
    }
}

impl Session<'_> {
    fn command(&self, method: &str, path: &str, body: Option<&Value>) -> Result<Value, String> {
        let path = format!("/session/{}{path}", self.id);
        Ok(self.driver.request(method, &path, body)?["value"].take())
    }

    pub fn navigate(&self, url: &str) -> Result<(), String> {
        self.command("POST", "/url", Some(&json!({ "url": url })))
            .map(drop)
    }

    pub fn refresh(&self) -> Result<(), String> {
        self.command("POST", "/refresh", Some(&json!({}))).map(drop)
    }

    /// Runs `script` (a function body) in the page; what it returns.
    pub fn script(&self, script: &str) -> Result<Value, String> {
        let body = json!({ "script": script, "args": [] });
        self.command("POST", "/execute/sync", Some(&body))
    }

    /// Runs `script`, which calls its last argument with the result.
    pub fn script_async(&self, script: &str) -> Result<Value, String> {
        let body = json!({ "script": script, "args": [] });
        self.command("POST", "/execute/async", Some(&body))
    }

    /// Presses and releases each key of `keys` in turn (characters, or
    /// WebDriver's codes for named keys: Enter is U+E007). Shift, Control
    /// and Alt (U+E008 to U+E00A) stay held until U+E000 releases them,
    /// as WebDriver's own send-keys has it.
    pub fn keys(&self, keys: &str) -> Result<(), String> {
        let mut actions = Vec::new();
        let mut held = Vec::new();
        for key in keys.chars() {
            match key {
                '\u{E000}' => {
                    for key in held.drain(..) {
                        actions.push(json!({"type": "keyUp", "value": key}));
                    }
                }
                '\u{E008}'..='\u{E00A}' => {
                    let key = key.to_string();
                    actions.push(json!({"type": "keyDown", "value": key}));
                    held.push(key);
                }
                _ => {
                    let key = key.to_string();
                    actions.push(json!({"type": "keyDown", "value": key}));
                    actions.push(json!({"type": "keyUp", "value": key}));
                }
            }
        }
        let body = json!({"actions": [{"type": "key", "id": "keyboard", "actions": actions}]});
        self.command("POST", "/actions", Some(&body)).map(drop)
    }

    /// The page as a PNG.
    pub fn screenshot(&self) -> Result<Vec<u8>, String> {
        use base64::Engine;
        let encoded = self.command("GET", "/screenshot", None)?;
        base64::engine::general_purpose::STANDARD
            .decode(encoded.as_str().ok_or("no screenshot")?)
            .map_err(|e| format!("the screenshot is not base64: {e}"))
    }
}

impl Drop for Session<'_> {
    fn drop(&mut self) {
        let _ = self.command("DELETE", "", None);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_answer_is_read_to_its_content_length_not_to_the_end() {
        let answer = "HTTP/1.1 200 OK\r\nContent-Length: 4\r\n\r\n{}  and the next answer";
        assert_eq!(body_of(&mut answer.as_bytes()).unwrap(), "{}  ");
        let without = "HTTP/1.1 200 OK\r\n\r\n{\"a\": 1}";
        assert_eq!(body_of(&mut without.as_bytes()).unwrap(), "{\"a\": 1}");
        assert!(body_of(&mut "HTTP/1.1 200 OK\r\n".as_bytes()).is_err());
    }
}
