//! Embeds the lessons into the core: every `lessons/*.toml` (the top-level
//! folder, two levels up from this crate) becomes an `include_str!` entry
//! of `$OUT_DIR/embedded_lessons.rs`, and so does every `lessons/data/*.csv`
//! (the records lessons name), so an installed `zeta` works anywhere and a
//! teacher adding a file needs no change to the Rust code.

use std::env;
use std::fs;
use std::io;
use std::path::{Path, PathBuf};

fn main() -> io::Result<()> {
    let manifest = PathBuf::from(env::var_os("CARGO_MANIFEST_DIR").unwrap_or_default());
    let lessons = manifest.join("../../lessons");
    println!("cargo:rerun-if-changed=../../lessons");
    let mut entries = String::new();
    // Paths relative to the manifest, so that the generated code does not
    // depend on where this checkout lies (a target directory shared by two
    // checkouts must not embed the other one's lessons).
    for name in files_ending(&lessons, "toml")? {
        entries.push_str(&entry(&name, &format!("/../../lessons/{name}")));
    }
    let mut records = String::new();
    for name in files_ending(&lessons.join("data"), "csv")? {
        records.push_str(&entry(
            &format!("data/{name}"),
            &format!("/../../lessons/data/{name}"),
        ));
    }
    let code = format!(
        "/// `(file name, contents)` of every `lessons/*.toml`, by file name.\n\
         const EMBEDDED: &[(&str, &str)] = &[\n{entries}];\n\
         /// `(data/name, contents)` of every `lessons/data/*.csv`, by file name.\n\
         const EMBEDDED_DATA: &[(&str, &str)] = &[\n{records}];\n"
    );
    let out = PathBuf::from(env::var_os("OUT_DIR").unwrap_or_default());
    fs::write(out.join("embedded_lessons.rs"), code)
}

/// One `(name, include_str!(manifest + relative))` entry of a table.
fn entry(name: &str, relative: &str) -> String {
    format!("    ({name:?}, include_str!(concat!(env!(\"CARGO_MANIFEST_DIR\"), {relative:?}))),\n")
}

/// The names of the files of `dir` ending in `.extension` (none if it does
/// not exist), sorted.
fn files_ending(dir: &Path, extension: &str) -> io::Result<Vec<String>> {
    let entries = match fs::read_dir(dir) {
        Ok(entries) => entries,
        Err(error) if error.kind() == io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(error) => return Err(error),
    };
    let mut names = Vec::new();
    for entry in entries {
        let path = entry?.path();
        if path.is_file() && path.extension().is_some_and(|ext| ext == extension) {
            let name = path.file_name().and_then(|n| n.to_str()).ok_or_else(|| {
                io::Error::other(format!("lesson file name is not UTF-8: {}", path.display()))
            })?;
            names.push(name.to_string());
        }
    }
    names.sort();
    Ok(names)
}
