//! A measured record a lesson names (`record = "data/lab-decay.csv"`): a
//! table of time and signal read by [`crate::identify::table`], embedded in
//! the binary with the lessons or read from the teacher's folder by the
//! front end that read the lesson file ([`Source::records`]).

use std::path::{Component, Path};
use std::sync::Arc;

use crate::identify::table::{self, Layout};
use crate::identify::{MIN_SAMPLES, Record};

use super::Lesson;
use super::measured::MeasuredRecord;

use super::loader;
use super::source::Source;

/// The record `name` of the lesson in `source`, identified: the embedded one for a
/// built-in lesson, else the file `name` next to the lesson file. `name`
/// is a relative path (`data/lab-decay.csv`) that stays inside the folder.
pub fn resolve(source: &Source, name: &str) -> Result<MeasuredRecord, String> {
    if relative_path(name).is_none() {
        return Err(format!(
            "record '{name}' must be a relative path inside the lesson folder, e.g. \"data/lab-decay.csv\""
        ));
    }
    let text =
        match loader::embedded_record(source, name) {
            Some(text) => text.to_string(),
            None => source.records.get(name).cloned().unwrap_or_else(|| {
                Err(format!("the record {name} was not read with the lesson"))
            })?,
        };
    MeasuredRecord::identified(from_text(&text, name)?)
}

/// `name` as a path, if it is a relative one that stays inside the lesson's
/// folder (only plain components: no `..`, no root).
pub fn relative_path(name: &str) -> Option<&Path> {
    let path = Path::new(name);
    let inside = path
        .components()
        .all(|part| matches!(part, Component::Normal(_)));
    (!name.trim().is_empty() && inside).then_some(path)
}

/// Puts `record` in place of the record of the first lesson that has one
/// (the lab lesson), which then measures it; the index of that lesson.
pub fn measure(lessons: &mut [Lesson], record: Record) -> Result<usize, String> {
    let index = lessons
        .iter()
        .position(|lesson| lesson.record.is_some())
        .ok_or("no lesson shows a record (the lab lesson is not among the lessons)")?;
    let measured = MeasuredRecord::identified(record)?;
    replace(&mut lessons[index], measured)?;
    Ok(index)
}

/// Puts `measured` in place of `lesson`'s record; its start follows.
pub fn replace(lesson: &mut Lesson, measured: MeasuredRecord) -> Result<(), String> {
    let measured = Arc::new(measured);
    lesson.inputs = lesson
        .inputs
        .clone()
        .with_record(Some(Arc::clone(&measured)));
    lesson.start = lesson
        .inputs
        .resolve(&lesson.inputs.start_texts())
        .map_err(|e| e.to_string())?;
    lesson.record = Some(measured);
    Ok(())
}

/// The record in `text` (a table whose first two columns are time and
/// signal), with at least [`MIN_SAMPLES`] samples; the error names `name`.
pub fn from_text(text: &str, name: &str) -> Result<Record, String> {
    let record = table::read(text, name, &Layout::default()).map_err(|e| e.to_string())?;
    enough(record, name)
}

/// `record` if it has at least [`MIN_SAMPLES`] samples; the error names `name`.
pub fn enough(record: Record, name: &str) -> Result<Record, String> {
    if record.time.len() < MIN_SAMPLES {
        return Err(format!(
            "{name}: {} samples, a record needs at least {MIN_SAMPLES}",
            record.time.len()
        ));
    }
    Ok(record)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lesson_at(name: &str) -> Source {
        Source::new(name.to_string(), String::new())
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
        assert_eq!(
            short,
            "data/short.csv: 2 samples, a record needs at least 16"
        );
        let bad = from_text("0,1\n1,x\n", "data/bad.csv").unwrap_err();
        assert!(bad.starts_with("data/bad.csv:2:"), "{bad}");
    }

    #[test]
    fn the_lab_lesson_measures_a_record_it_is_given() {
        let mut lessons = loader::load_embedded().unwrap();
        let rows: String = (0..400)
            .map(|i| {
                format!(
                    "{},{}\n",
                    i as f64 / 50.0,
                    (-0.1 * i as f64 / 50.0).exp() * (5.0 * i as f64 / 50.0).cos()
                )
            })
            .collect();
        let record = from_text(&rows, "mine.csv").unwrap();
        let index = measure(&mut lessons, record.clone()).unwrap();
        let lab = &lessons[index];
        assert_eq!(lab.id, "lab-decrement");
        assert_eq!(lab.record.as_ref().unwrap().record, record);
        let omega_d = lab.start.lookup("omega_d_fit");
        assert!(
            matches!(omega_d, Some(crate::lesson::scope::Lookup::Value(w)) if (w - 5.0).abs() < 1e-6),
            "{omega_d:?}"
        );
        let flat: String = (0..20).map(|i| format!("{i},1\n")).collect();
        let flat = from_text(&flat, "flat.csv").unwrap();
        let error = measure(&mut lessons, flat).unwrap_err();
        assert!(
            error.starts_with("the record cannot be identified"),
            "{error}"
        );
        let mut none: Vec<Lesson> = lessons.into_iter().filter(|l| l.record.is_none()).collect();
        assert!(
            measure(&mut none, record)
                .unwrap_err()
                .starts_with("no lesson shows a record")
        );
    }
}
