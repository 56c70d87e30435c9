//! Writing a report's files next to each other without ever replacing one:
//! `stem.svg` and `stem.csv`, else `stem-1.*`, `stem-2.*`, … — the first
//! number for which no file of either name exists.

use std::fs::OpenOptions;
use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// How many numbered names are tried before giving up.
const MAX_NUMBER: usize = 9999;

/// Writes each `(extension, contents)` of `files` as `dir/stem[-n].extension`
/// with one n for all, the smallest free; returns the paths written. A file
/// is only ever created (never truncated), so a file that appears meanwhile
/// is not overwritten either: the next number is tried.
pub fn write_new(dir: &Path, stem: &str, files: &[(&str, &str)]) -> io::Result<Vec<PathBuf>> {
    for number in 0..=MAX_NUMBER {
        let name = match number {
            0 => stem.to_string(),
            n => format!("{stem}-{n}"),
        };
        let paths: Vec<PathBuf> = files
            .iter()
            .map(|(extension, _)| dir.join(format!("{name}.{extension}")))
            .collect();
        if paths.iter().any(|path| path.exists()) {
            continue;
        }
        match create_all(&paths, files) {
            Ok(()) => return Ok(paths),
            Err(error) if error.kind() == io::ErrorKind::AlreadyExists => continue,
            Err(error) => return Err(error),
        }
    }
    Err(io::Error::other(format!(
        "{stem}-1 to {stem}-{MAX_NUMBER} are all taken in {}",
        dir.display()
    )))
}

/// Creates every path with its contents; on a failure removes those it
/// created, so that no half report is left.
fn create_all(paths: &[PathBuf], files: &[(&str, &str)]) -> io::Result<()> {
    for (i, (path, (_, contents))) in paths.iter().zip(files).enumerate() {
        let written = OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(path)
            .and_then(|mut file| file.write_all(contents.as_bytes()));
        if let Err(error) = written {
            // The path may be another's file (AlreadyExists): remove only ours.
            let ours = if error.kind() == io::ErrorKind::AlreadyExists {
                i
            } else {
                i + 1
            };
            for created in &paths[..ours] {
                let _ = std::fs::remove_file(created);
            }
            return Err(error);
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_numbered_and_nothing_is_overwritten() {
        let dir = tempfile::tempdir().unwrap();
        let files = [("svg", "<svg/>"), ("csv", "a\n")];
        let first = write_new(dir.path(), "plot", &files).unwrap();
        assert_eq!(
            first,
            [dir.path().join("plot.svg"), dir.path().join("plot.csv")]
        );
        // A CSV alone already taking the next name moves both on.
        std::fs::write(dir.path().join("plot-1.csv"), "mine").unwrap();
        let second = write_new(dir.path(), "plot", &[("svg", "two"), ("csv", "two")]).unwrap();
        assert_eq!(second[0], dir.path().join("plot-2.svg"));
        assert_eq!(
            std::fs::read_to_string(dir.path().join("plot-1.csv")).unwrap(),
            "mine"
        );
        assert_eq!(std::fs::read_to_string(&first[0]).unwrap(), "<svg/>");
        assert!(!dir.path().join("plot-1.svg").exists());
    }

    #[test]
    fn a_missing_folder_is_an_error_not_a_panic() {
        let dir = tempfile::tempdir().unwrap();
        let missing = dir.path().join("no such folder");
        let error = write_new(&missing, "plot", &[("svg", "x")]).unwrap_err();
        assert_eq!(error.kind(), io::ErrorKind::NotFound);
    }
}
