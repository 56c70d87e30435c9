//! zeta's build tasks, run as `cargo xtask TASK` (an alias in
//! `.cargo/config.toml`):
//!
//! - `web`: builds the browser site into `target/web/` (index.html at its
//!   root, the wasm and its JavaScript glue beside it): the web front end
//!   (`crates/zeta-web`) for wasm32-unknown-unknown, then `wasm-bindgen
//!   --target web` of the version Cargo.lock pins. It installs nothing:
//!   what is missing is named in one line with the command that installs it.
//! - `browser-test`: serves `target/web/` on 127.0.0.1 and drives headless
//!   Chromium through chromedriver (WebDriver): see `browser.rs`.

mod browser;
mod webdriver;

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

const TARGET: &str = "wasm32-unknown-unknown";

fn main() -> ExitCode {
    let task = std::env::args().nth(1).unwrap_or_default();
    let done = match task.as_str() {
        "web" => web().map(|dir| println!("the site is in {}", dir.display())),
        "browser-test" => browser::run(&root()),
        _ => Err("usage: cargo xtask web | cargo xtask browser-test".to_string()),
    };
    match done {
        Ok(()) => ExitCode::SUCCESS,
        Err(why) => {
            eprintln!("xtask: {why}");
            ExitCode::FAILURE
        }
    }
}

/// The workspace's root (this crate is `xtask/` in it).
fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask lies in the workspace")
        .to_path_buf()
}

/// Builds the site; its folder.
fn web() -> Result<PathBuf, String> {
    let root = root();
    let bindgen = pinned_wasm_bindgen(&root)?;
    check_target()?;
    check_bindgen(&bindgen)?;
    run(Command::new(env!("CARGO")).current_dir(&root).args([
        "build",
        "--release",
        "-p",
        "zeta-web",
        "--target",
        TARGET,
    ]))?;
    let out = root.join("target/web");
    fs::create_dir_all(&out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let wasm = root.join(format!("target/{TARGET}/release/zeta-web.wasm"));
    run(Command::new("wasm-bindgen")
        .arg("--target")
        .arg("web")
        .arg("--no-typescript")
        .arg("--out-dir")
        .arg(&out)
        .arg(&wasm))?;
    let index = root.join("crates/zeta-web/index.html");
    fs::copy(&index, out.join("index.html"))
        .map_err(|e| format!("cannot copy {}: {e}", index.display()))?;
    Ok(out)
}

/// The `wasm-bindgen` version Cargo.lock pins.
fn pinned_wasm_bindgen(root: &Path) -> Result<String, String> {
    let lock = fs::read_to_string(root.join("Cargo.lock"))
        .map_err(|e| format!("cannot read Cargo.lock: {e}"))?;
    let mut lines = lock.lines();
    while let Some(line) = lines.next() {
        if line == "name = \"wasm-bindgen\"" {
            let version = lines.next().and_then(|l| l.strip_prefix("version = \""));
            if let Some(version) = version.and_then(|v| v.strip_suffix('"')) {
                return Ok(version.to_string());
            }
        }
    }
    Err("Cargo.lock pins no wasm-bindgen".into())
}

/// Fails, with the command that installs it, without the wasm32 target.
fn check_target() -> Result<(), String> {
    let installed = Command::new("rustup")
        .args(["target", "list", "--installed"])
        .output()
        .map(|out| {
            String::from_utf8_lossy(&out.stdout)
                .lines()
                .any(|l| l == TARGET)
        })
        .unwrap_or(false);
    match installed {
        true => Ok(()),
        false => Err(format!(
            "the {TARGET} target is missing: install it with `rustup target add {TARGET}`"
        )),
    }
}

/// Fails, with the command that installs it, without wasm-bindgen of `version`.
fn check_bindgen(version: &str) -> Result<(), String> {
    let found = Command::new("wasm-bindgen")
        .arg("--version")
        .output()
        .ok()
        .map(|out| String::from_utf8_lossy(&out.stdout).trim().to_string());
    let install = format!("cargo install wasm-bindgen-cli --version ={version}");
    match found {
        Some(line) if line.split_whitespace().nth(1) == Some(version) => Ok(()),
        Some(line) => Err(format!(
            "wasm-bindgen {version} is needed (Cargo.lock), found `{line}`: install it with `{install}`"
        )),
        None => Err(format!(
            "wasm-bindgen-cli {version} is missing: install it with `{install}`"
        )),
    }
}

/// Runs `command`; fails naming it when it fails.
fn run(command: &mut Command) -> Result<(), String> {
    let status = command
        .status()
        .map_err(|e| format!("cannot run {command:?}: {e}"))?;
    match status.success() {
        true => Ok(()),
        false => Err(format!("{command:?} failed ({status})")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pinned_wasm_bindgen_is_read_from_the_lock_file() {
        let version = pinned_wasm_bindgen(&root()).unwrap();
        assert!(version.starts_with("0.2."), "{version}");
    }

    #[test]
    fn a_missing_wasm_bindgen_names_the_command_that_installs_it() {
        let error = check_bindgen("0.0.0-none").unwrap_err();
        assert!(
            error.ends_with(
                "install it with `cargo install wasm-bindgen-cli --version =0.0.0-none`"
            ),
            "{error}"
        );
        assert_eq!(error.lines().count(), 1);
    }
}
