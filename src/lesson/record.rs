//! A measured record a lesson names (`record = "data/lab-decay.csv"`): a
//! table of time and signal read by [`crate::identify::table`], embedded in
//! the binary with the lessons or read from the teacher's folder.

use std::fs;
use std::path::{Component, Path};

use crate::identify::table::{self, Layout};
use crate::identify::{MIN_SAMPLES, Record};

use super::measured::MeasuredRecord;

use super::loader;
use super::source::{MAX_BYTES, Source};

/// The record `name` of the lesson in `source`, identified: the embedded one for a
/// built-in lesson, else the file `name` next to the lesson file. `name`
/// is a relative path (`data/lab-decay.csv`) that stays inside the folder.
pub fn resolve(source: &Source, name: &str) -> Result<MeasuredRecord, String> {
    let path = Path::new(name);
    let inside = path
        .components()
        .all(|part| matches!(part, Component::Normal(_)));
    if name.trim().is_empty() || !inside {
        return Err(format!(
            "record '{name}' must be a relative path inside the lesson folder, e.g. \"data/lab-decay.csv\""
        ));
    }
    let text = match loader::embedded_record(source, name) {
        Some(text) => text.to_string(),
        None => read_beside(source, path)?,
    };
    MeasuredRecord::identified(from_text(&text, name)?)
}

/// The record in `text` (a table whose first two columns are time and
/// signal), with at least [`MIN_SAMPLES`] samples; the error names `name`.
pub fn from_text(text: &str, name: &str) -> Result<Record, String> {
    let record = table::read(text, name, &Layout::default()).map_err(|e| e.to_string())?;
    if record.time.len() < MIN_SAMPLES {
        return Err(format!(
            "{name}: {} samples, a record needs at least {MIN_SAMPLES}",
            record.time.len()
        ));
    }
    Ok(record)
}

/// The text of `path` in the folder of the lesson file `source`.
fn read_beside(source: &Source, path: &Path) -> Result<String, String> {
    let folder = Path::new(&source.name).parent().unwrap_or(Path::new(""));
    let file = folder.join(path);
    let shown = file.display();
    let size = fs::metadata(&file)
        .map_err(|e| match e.kind() {
            std::io::ErrorKind::NotFound => format!("the record {shown} does not exist"),
            _ => format!("cannot read the record {shown}: {e}"),
        })?
        .len();
    if size > MAX_BYTES {
        return Err(format!(
            "the record {shown} has {size} bytes, more than the {MAX_BYTES} a lesson's record may have"
        ));
    }
    fs::read_to_string(&file).map_err(|e| format!("cannot read the record {shown}: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lesson_at(name: &str) -> Source {
        Source {
            name: name.to_string(),
            text: String::new(),
        }
    }

    #[test]
    fn a_record_next_to_a_teachers_lesson_is_read() {
        let dir = std::env::temp_dir().join(format!("zeta-record-{}", std::process::id()));
        fs::create_dir_all(dir.join("data")).unwrap();
        let rows: String = (0..200)
            .map(|i| format!("{i},{}\n", (-0.02 * i as f64).exp() * (0.5 * i as f64).cos()))
            .collect();
        fs::write(dir.join("data/mine.csv"), rows).unwrap();
        let source = lesson_at(&dir.join("lab.toml").display().to_string());
        let record = resolve(&source, "data/mine.csv").unwrap();
        assert_eq!(record.record.time.len(), 200);
        assert!((record.value("omega_d_fit").unwrap().unwrap() - 0.5).abs() < 1e-6);
        let missing = resolve(&source, "data/none.csv").unwrap_err();
        assert!(missing.ends_with("data/none.csv does not exist"), "{missing}");
        fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn a_path_leaving_the_folder_is_refused() {
        for name in ["../x.csv", "/etc/passwd", " ", "data/../../x.csv"] {
            let error = resolve(&lesson_at("t/lab.toml"), name).unwrap_err();
            assert!(error.contains("relative path inside"), "{name}: {error}");
        }
    }

    #[test]
    fn a_short_or_unreadable_table_says_why() {
        let short = from_text("0,1\n1,2\n", "data/short.csv").unwrap_err();
        assert_eq!(short, "data/short.csv: 2 samples, a record needs at least 16");
        let bad = from_text("0,1\n1,x\n", "data/bad.csv").unwrap_err();
        assert!(bad.starts_with("data/bad.csv:2:"), "{bad}");
    }
}
