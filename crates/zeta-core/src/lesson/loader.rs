//! Where lessons come from: the files embedded in the binary at build time
//! (`build.rs` includes every `lessons/*.toml`) or the [`Source`]s of a
//! teacher's folder, which the front end reads (the terminal's
//! `zeta::lesson_folder`). Loading checks every file ([`validate`]), checks
//! that ids are unique across files, and sorts by (order, id); it fails
//! with every problem found, each naming `file:line:column`.

use serde::Deserialize;
use toml::Spanned;

use super::Lesson;
use super::schema::LessonFile;
use super::source::{Problem, Source};
use super::validate::{self, Compiled, Depth};

include!(concat!(env!("OUT_DIR"), "/embedded_lessons.rs"));

/// The lessons embedded in the binary, named `lessons/<file>`.
pub fn embedded_sources() -> Vec<Source> {
    EMBEDDED
        .iter()
        .map(|(name, text)| Source::new(format!("lessons/{name}"), text.to_string()))
        .collect()
}

/// The embedded record `name` (`data/lab-decay.csv`) when `source` is one
/// of the embedded lessons; a teacher's lessons read their own files.
pub fn embedded_record(source: &Source, name: &str) -> Option<&'static str> {
    let embedded = EMBEDDED
        .iter()
        .any(|(file, text)| source.name == format!("lessons/{file}") && source.text == *text);
    let (_, text) = EMBEDDED_DATA.iter().find(|(n, _)| *n == name)?;
    embedded.then_some(*text)
}

/// The lesson file in `source`, or the first problem its TOML has (syntax,
/// an unknown field, a missing field, a value of the wrong type). A file
/// written for another `format_version` is reported as such.
pub fn parse(source: &Source) -> Result<LessonFile, Problem> {
    toml::from_str::<LessonFile>(&source.text).map_err(|error| {
        if let Some(problem) = version_mismatch(source) {
            return problem;
        }
        let location = error.span().map(|span| source.location(span.start));
        source.problem(location, error.message().trim_end())
    })
}

/// A problem when the file declares a `format_version` other than ours.
fn version_mismatch(source: &Source) -> Option<Problem> {
    #[derive(Deserialize)]
    struct VersionOnly {
        format_version: Option<Spanned<i64>>,
    }
    let version = toml::from_str::<VersionOnly>(&source.text)
        .ok()?
        .format_version?;
    validate::check_version(source, &version)
}

/// Every lesson of `sources`, sorted by (order, id), or every problem, fully
/// checked (every preset evaluated, as `zeta check-lessons` does).
pub fn load(sources: &[Source]) -> Result<Vec<Lesson>, Vec<Problem>> {
    load_checked(sources, Depth::Full)
}

/// Every lesson of `sources`, checked as deeply as `depth` says.
pub fn load_checked(sources: &[Source], depth: Depth) -> Result<Vec<Lesson>, Vec<Problem>> {
    let mut compiled = Vec::with_capacity(sources.len());
    let mut problems = Vec::new();
    for source in sources {
        match parse(source) {
            Ok(file) => compiled.push(validate::compile(source, &file, depth)),
            Err(problem) => problems.push(problem),
        }
    }
    problems.extend(validate::duplicate_ids(&compiled));
    let mut lessons = Vec::with_capacity(compiled.len());
    for Compiled {
        lesson,
        problems: found,
        ..
    } in compiled
    {
        problems.extend(found);
        lessons.extend(lesson);
    }
    if !problems.is_empty() {
        let file_order = |file: &str| sources.iter().position(|s| s.name == file);
        problems.sort_by(|a, b| {
            (file_order(&a.file), a.location).cmp(&(file_order(&b.file), b.location))
        });
        return Err(problems);
    }
    lessons.sort_by(|a, b| (a.order, &a.id).cmp(&(b.order, &b.id)));
    Ok(lessons)
}

/// The lessons embedded in the binary.
pub fn load_embedded() -> Result<Vec<Lesson>, Vec<Problem>> {
    load(&embedded_sources())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn source(text: &str) -> Source {
        Source::new("t.toml".to_string(), text.to_string())
    }

    #[test]
    fn toml_errors_carry_their_location() {
        let problem = parse(&source("format_version = 1\nid = \"a\"\nsteps = [\n")).unwrap_err();
        assert_eq!(
            problem.to_string(),
            "t.toml:3:10: unclosed array, expected `]`"
        );
    }

    #[test]
    fn another_format_version_is_named_as_such() {
        let problem =
            parse(&source("format_version = 2\nid = \"a\"\nnew_field = 1\n")).unwrap_err();
        assert_eq!(
            problem.to_string(),
            "t.toml:1:18: format_version 2 is not supported: this zeta reads format_version 1"
        );
    }

    #[test]
    fn embedded_lessons_are_the_lessons_folder() {
        let names: Vec<String> = embedded_sources().into_iter().map(|s| s.name).collect();
        let mut on_disk: Vec<String> =
            std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/../../lessons"))
                .map(|entries| {
                    entries
                        .filter_map(|e| e.ok())
                        .map(|e| e.file_name().to_string_lossy().into_owned())
                        .filter(|name| name.ends_with(".toml"))
                        .map(|name| format!("lessons/{name}"))
                        .collect()
                })
                .unwrap_or_default();
        on_disk.sort();
        assert_eq!(names, on_disk);
    }
}
