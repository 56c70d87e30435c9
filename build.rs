//! Embeds the lessons: every `lessons/*.toml` becomes an `include_str!` entry
//! of `$OUT_DIR/embedded_lessons.rs`, so an installed `zeta` works anywhere
//! and a teacher adding a file needs no change to the Rust code.

use std::env;
use std::fs;
use std::io;
use std::path::{Path, PathBuf};

fn main() -> io::Result<()> {
    let manifest = PathBuf::from(env::var_os("CARGO_MANIFEST_DIR").unwrap_or_default());
    let lessons = manifest.join("lessons");
    println!("cargo:rerun-if-changed=lessons");
    let mut entries = String::new();
    // Paths relative to the manifest, so that the generated code does not
    // depend on where this checkout lies (a target directory shared by two
    // checkouts must not embed the other one's lessons).
    for name in lesson_files(&lessons)? {
        let relative = format!("/lessons/{name}");
        entries.push_str(&format!(
            "    ({name:?}, include_str!(concat!(env!(\"CARGO_MANIFEST_DIR\"), {relative:?}))),\n"
        ));
    }
    let code = format!(
        "/// `(file name, contents)` of every `lessons/*.toml`, by file name.\n\
         const EMBEDDED: &[(&str, &str)] = &[\n{entries}];\n"
    );
    let out = PathBuf::from(env::var_os("OUT_DIR").unwrap_or_default());
    fs::write(out.join("embedded_lessons.rs"), code)
}

/// The names of the `*.toml` files of `dir` (none if it does not exist), sorted.
fn lesson_files(dir: &Path) -> io::Result<Vec<String>> {
    let entries = match fs::read_dir(dir) {
        Ok(entries) => entries,
        Err(error) if error.kind() == io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(error) => return Err(error),
    };
    let mut names = Vec::new();
    for entry in entries {
        let path = entry?.path();
        if path.is_file() && path.extension().is_some_and(|ext| ext == "toml") {
            let name = path.file_name().and_then(|n| n.to_str()).ok_or_else(|| {
                io::Error::other(format!("lesson file name is not UTF-8: {}", path.display()))
            })?;
            names.push(name.to_string());
        }
    }
    names.sort();
    Ok(names)
}
