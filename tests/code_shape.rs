//! The shape of the code, checked on its source.
//!
//! - The files of the core's `lesson/` import each other in one direction only.
//!   Every path a file writes from `super::` or `crate::lesson::` (in `use`
//!   lines and in code, outside comments and its tests) is an edge from its
//!   module to the module that path names; a `mod.rs` also depends on the
//!   children it names (`formula::render_all`, `pub use goal::Goal`), and a
//!   name it re-exports stands for the child it comes from. The graph must
//!   have no cycle.
//! - Outside the core's `app/`, no code changes the model but through `update`:
//!   none calls a `&mut self` method of `Model` or assigns to one of its
//!   fields on a value named `model` (the name every function gives it).
//! - Names that once collided mean one thing, no `pub use … as` gives a
//!   type a second name, and no free function shares its name with a
//!   module its file declares.
//! - The design notes in `docs/` stand on their own: they lean on no file
//!   outside the repository, and every path they name exists.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::Path;

/// The terminal crate's sources and the core's.
const SRC: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/src");
const CORE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/crates/zeta-core/src");
const LESSON: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/crates/zeta-core/src/lesson");

/// A module by its path: `lesson::validate::model`.
type Module = String;

/// Every module of the core's `lesson/` with its code (comments and the tests
/// module left out).
fn modules() -> BTreeMap<Module, String> {
    let mut found = BTreeMap::new();
    read_dir(Path::new(LESSON), "lesson", &mut found);
    found
}

fn read_dir(dir: &Path, module: &str, found: &mut BTreeMap<Module, String>) {
    for entry in fs::read_dir(dir).expect("the lesson folder is readable") {
        let path = entry.expect("a directory entry").path();
        let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or("");
        if path.is_dir() {
            read_dir(&path, &format!("{module}::{stem}"), found);
        } else if path.extension().is_some_and(|e| e == "rs") {
            let name = match stem {
                "mod" => module.to_string(),
                _ => format!("{module}::{stem}"),
            };
            let text = fs::read_to_string(&path).expect("a readable source file");
            found.insert(name, code(&text));
        }
    }
}

/// `text` without comment lines and without its `#[cfg(test)] mod tests`.
fn code(text: &str) -> String {
    let body = text.split("#[cfg(test)]\nmod tests").next().unwrap_or("");
    body.lines()
        .filter(|line| !line.trim_start().starts_with("//"))
        .collect::<Vec<_>>()
        .join("\n")
}

fn is_ident(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// The paths of a use tree written at `at`: `super::scope::{Lookup,
/// EQUIVALENT}` gives `super::scope::Lookup` and `super::scope::EQUIVALENT`.
/// Returns them and where the tree ends.
fn use_tree(chars: &[char], mut at: usize, prefix: &[String]) -> (Vec<Vec<String>>, usize) {
    let mut path = prefix.to_vec();
    loop {
        let start = at;
        while at < chars.len() && is_ident(chars[at]) {
            at += 1;
        }
        if at > start {
            let segment: String = chars[start..at].iter().collect();
            if segment != "self" {
                path.push(segment);
            }
        }
        if chars.get(at..at + 2) != Some(&[':', ':']) {
            return (vec![path], at);
        }
        at += 2;
        if chars.get(at) == Some(&'{') {
            let mut paths = Vec::new();
            at += 1;
            loop {
                while chars
                    .get(at)
                    .is_some_and(|c| c.is_whitespace() || *c == ',')
                {
                    at += 1;
                }
                if at >= chars.len() || chars[at] == '}' {
                    return (paths, at + 1);
                }
                let (inner, end) = use_tree(chars, at, &path);
                paths.extend(inner);
                at = end;
            }
        }
    }
}

/// Every path in `code` that starts at one of `roots` (`super`,
/// `crate::lesson`, or a child module's name), not in the middle of
/// another path.
fn paths_from(code: &str, roots: &[String]) -> Vec<Vec<String>> {
    let chars: Vec<char> = code.chars().collect();
    let mut paths = Vec::new();
    for at in 0..chars.len() {
        let before = at.checked_sub(1).map(|i| chars[i]);
        if before.is_some_and(|c| is_ident(c) || c == ':') {
            continue;
        }
        let rest: String = chars[at..chars.len().min(at + 64)].iter().collect();
        if roots
            .iter()
            .any(|root| rest.starts_with(&format!("{root}::")))
        {
            paths.extend(use_tree(&chars, at, &[]).0);
        }
    }
    paths
}

/// The import graph: each module with the modules it uses.
fn graph(modules: &BTreeMap<Module, String>) -> BTreeMap<Module, BTreeSet<Module>> {
    let children = |parent: &str| -> Vec<String> {
        let prefix = format!("{parent}::");
        modules
            .keys()
            .filter_map(|m| m.strip_prefix(&prefix))
            .filter(|rest| !rest.contains("::"))
            .map(String::from)
            .collect()
    };
    // What each `mod.rs` re-exports: `Goal` → `lesson::goal`.
    let mut exported: BTreeMap<(Module, String), Module> = BTreeMap::new();
    for (module, code) in modules {
        for line in code.lines().filter(|l| l.starts_with("pub use ")) {
            for path in use_tree(&line.chars().collect::<Vec<_>>(), 8, &[]).0 {
                let (Some(child), Some(name)) = (path.first(), path.last()) else {
                    continue;
                };
                exported.insert((module.clone(), name.clone()), format!("{module}::{child}"));
            }
        }
    }
    let resolve = |from: &str, path: &[String]| -> Module {
        let mut segments = path.iter().peekable();
        let mut current: Vec<&str> = from.split("::").collect();
        if segments.peek().is_some_and(|s| *s == "crate") {
            segments.next();
            segments.next();
            current = vec!["lesson"];
        }
        for segment in segments {
            let here = current.join("::");
            if segment == "super" {
                current.pop();
            } else if modules.contains_key(&format!("{here}::{segment}")) {
                current.push(segment);
            } else {
                return match exported.get(&(here.clone(), segment.clone())) {
                    Some(child) => child.clone(),
                    None => here,
                };
            }
        }
        current.join("::")
    };
    let mut edges = BTreeMap::new();
    for (module, code) in modules {
        let mut roots = vec!["super".to_string(), "crate::lesson".to_string()];
        roots.extend(children(module));
        let declarations: String = code
            .lines()
            .filter(|l| !l.trim_start().starts_with("mod ") && !l.starts_with("pub mod "))
            .collect::<Vec<_>>()
            .join("\n");
        let mut uses = BTreeSet::new();
        for path in paths_from(&declarations, &roots) {
            let mut absolute = path.clone();
            if !matches!(path[0].as_str(), "super" | "crate") {
                absolute.insert(0, "self".into());
            }
            let target = match absolute[0].as_str() {
                "self" => resolve(module, &absolute[1..]),
                _ => resolve(module, &absolute),
            };
            if &target != module {
                uses.insert(target);
            }
        }
        edges.insert(module.clone(), uses);
    }
    edges
}

/// A cycle of the graph, as the modules along it, if there is one.
fn cycle(edges: &BTreeMap<Module, BTreeSet<Module>>) -> Option<Vec<Module>> {
    fn visit(
        module: &Module,
        edges: &BTreeMap<Module, BTreeSet<Module>>,
        path: &mut Vec<Module>,
        done: &mut BTreeSet<Module>,
    ) -> Option<Vec<Module>> {
        if let Some(start) = path.iter().position(|m| m == module) {
            let mut found = path[start..].to_vec();
            found.push(module.clone());
            return Some(found);
        }
        if done.contains(module) {
            return None;
        }
        path.push(module.clone());
        for next in edges.get(module).into_iter().flatten() {
            if let Some(found) = visit(next, edges, path, done) {
                return Some(found);
            }
        }
        path.pop();
        done.insert(module.clone());
        None
    }
    let mut done = BTreeSet::new();
    edges
        .keys()
        .find_map(|module| visit(module, edges, &mut Vec::new(), &mut done))
}

fn uses(edges: &BTreeMap<Module, BTreeSet<Module>>, from: &str, to: &str) -> bool {
    edges.get(from).is_some_and(|targets| targets.contains(to))
}

#[test]
fn the_lesson_files_import_each_other_in_one_direction() {
    let edges = graph(&modules());
    assert_eq!(cycle(&edges), None, "an import cycle in the core's lesson/");
}

#[test]
fn the_graph_sees_use_lines_inline_paths_and_re_exports() {
    let edges = graph(&modules());
    for (from, to) in [
        ("lesson::setting", "lesson::physics_scope"),
        ("lesson::goal", "lesson::step_scope"),
        ("lesson::parameters", "lesson::setting"),
        ("lesson::validate::model", "lesson::validate"),
        ("lesson::validate::build", "lesson::assumption"),
        ("lesson::validate::build", "lesson"),
        ("lesson", "lesson::formula"),
        ("lesson", "lesson::goal"),
    ] {
        assert!(uses(&edges, from, to), "{from} should use {to}: {edges:#?}");
    }
}

#[test]
fn a_cycle_is_found_when_one_is_written() {
    let mut modules = modules();
    modules
        .get_mut("lesson::scope")
        .expect("lesson::scope exists")
        .push_str("\nuse super::parameters::Inputs;\n");
    let found = cycle(&graph(&modules)).expect("scope → parameters → scope is a cycle");
    assert!(found.contains(&"lesson::scope".to_string()), "{found:?}");
    assert!(
        found.contains(&"lesson::parameters".to_string()),
        "{found:?}"
    );
}

/// The `&mut self` methods and the fields of `Model`, from the core's `app/model.rs`.
fn model_mutators() -> (Vec<String>, Vec<String>) {
    let text = fs::read_to_string(format!("{CORE}/app/model.rs")).expect("app/model.rs");
    let code = code(&text);
    let methods = code
        .split("fn ")
        .skip(1)
        .filter_map(|rest| {
            let (name, after) = rest.split_once('(')?;
            let first = after.split([',', ')']).next()?.trim();
            (first == "&mut self").then(|| name.trim().to_string())
        })
        .collect();
    let body = code
        .split("pub struct Model {")
        .nth(1)
        .and_then(|rest| rest.split("\n}").next())
        .unwrap_or("");
    let fields = body
        .lines()
        .filter_map(|line| line.trim().strip_prefix("pub "))
        .filter_map(|rest| rest.split_once(':'))
        .map(|(name, _)| name.trim().to_string())
        .collect();
    (methods, fields)
}

/// The places in `code` where `model` is changed by `methods` or by an
/// assignment to one of `fields` (or a part of one).
fn mutations(code: &str, methods: &[String], fields: &[String]) -> Vec<String> {
    let mut found = Vec::new();
    let mut rest = code;
    while let Some(at) = rest.find("model.") {
        let before = rest[..at].chars().next_back();
        let after = &rest[at + "model.".len()..];
        rest = after;
        if before.is_some_and(|c| is_ident(c) || c == '.') {
            continue;
        }
        let name: String = after.chars().take_while(|&c| is_ident(c)).collect();
        let tail = &after[name.len()..];
        if methods.contains(&name) && tail.starts_with('(') {
            found.push(format!("model.{name}(…)"));
        } else if fields.contains(&name) {
            let chain_end = tail
                .find(|c: char| !(is_ident(c) || c == '.'))
                .unwrap_or(tail.len());
            let next = tail[chain_end..].trim_start();
            let assigns = ["=", "+=", "-=", "*=", "/="]
                .iter()
                .any(|op| next.starts_with(op) && !next.starts_with("=="));
            if assigns {
                found.push(format!("model.{name}{} = …", &tail[..chain_end]));
            }
        }
    }
    found
}

fn rust_files(dir: &Path, found: &mut Vec<std::path::PathBuf>) {
    for entry in fs::read_dir(dir).expect("a readable source folder") {
        let path = entry.expect("a directory entry").path();
        if path.is_dir() {
            rust_files(&path, found);
        } else if path.extension().is_some_and(|e| e == "rs") {
            found.push(path);
        }
    }
}

#[test]
fn outside_the_app_only_update_changes_the_model() {
    let (methods, fields) = model_mutators();
    assert!(
        methods.contains(&"open".to_string()) && fields.contains(&"notice".to_string()),
        "the model's mutators are read: {methods:?} {fields:?}"
    );
    let mut files = Vec::new();
    rust_files(Path::new(SRC), &mut files);
    rust_files(Path::new(CORE), &mut files);
    let app = Path::new(CORE).join("app");
    let mut changes = Vec::new();
    for file in files.iter().filter(|f| !f.starts_with(&app)) {
        let text = fs::read_to_string(file).expect("a readable source file");
        for change in mutations(&code(&text), &methods, &fields) {
            changes.push(format!("{}: {change}", file.display()));
        }
    }
    assert!(
        changes.is_empty(),
        "send an Action to update instead:\n{}",
        changes.join("\n")
    );
}

#[test]
fn a_direct_change_of_the_model_is_seen() {
    let (methods, fields) = model_mutators();
    let code = "model.open(1, 0);\nif model.notice == None {}\nmodel.notice = Some(x);\n\
                model.animation.playing = true;\nstore.open();\nupdate(model, Action::Quit);";
    assert_eq!(
        mutations(code, &methods, &fields),
        [
            "model.open(…)",
            "model.notice = …",
            "model.animation.playing = …"
        ]
    );
}

/// Every source file of both crates with its code (comments and tests left out).
fn crate_sources() -> Vec<(std::path::PathBuf, String)> {
    let mut files = Vec::new();
    rust_files(Path::new(SRC), &mut files);
    rust_files(Path::new(CORE), &mut files);
    files
        .into_iter()
        .map(|file| {
            let text = fs::read_to_string(&file).expect("a readable source file");
            (file, code(&text))
        })
        .collect()
}

/// The files that declare `keyword name` at the start of a line (after
/// `pub`, `pub(crate)` or `pub(super)`).
fn declarations(
    sources: &[(std::path::PathBuf, String)],
    keyword: &str,
    name: &str,
) -> Vec<String> {
    let mut found = Vec::new();
    for (file, code) in sources {
        for line in code.lines() {
            let line = line.trim_start();
            let line = ["pub ", "pub(crate) ", "pub(super) "]
                .iter()
                .find_map(|p| line.strip_prefix(p))
                .unwrap_or(line);
            let Some(rest) = line.strip_prefix(keyword).and_then(|r| r.strip_prefix(' ')) else {
                continue;
            };
            let declared: String = rest.chars().take_while(|&c| is_ident(c)).collect();
            if declared == name {
                found.push(file.display().to_string());
            }
        }
    }
    found
}

#[test]
fn names_that_collided_mean_one_thing() {
    let sources = crate_sources();
    let types = ["struct", "enum", "trait", "type"];
    for name in ["Model", "Binding", "Equivalent"] {
        let found: Vec<String> = types
            .iter()
            .flat_map(|keyword| declarations(&sources, keyword, name))
            .collect();
        assert_eq!(found.len(), 1, "{name} is declared in {found:?}");
    }
    assert_eq!(declarations(&sources, "fn", "wrap").len(), 1, "fn wrap");
    for (file, code) in &sources {
        let aliases: Vec<&str> = code
            .lines()
            .filter(|l| l.trim_start().starts_with("pub use ") && l.contains(" as "))
            .collect();
        assert!(
            aliases.is_empty(),
            "{}: a second name {aliases:?}",
            file.display()
        );
    }
}

#[test]
fn no_function_shadows_a_module_of_its_file() {
    for (file, code) in crate_sources() {
        let modules: Vec<String> = code
            .lines()
            .filter_map(|l| {
                let l = l.trim_start();
                l.strip_prefix("pub mod ")
                    .or_else(|| l.strip_prefix("mod "))
            })
            .filter_map(|rest| rest.strip_suffix(';'))
            .map(String::from)
            .collect();
        // Free functions only: a method named like a module shadows nothing.
        let top_level: Vec<&str> = code
            .lines()
            .filter(|l| !l.starts_with(char::is_whitespace))
            .collect();
        let sources = [(file.clone(), top_level.join("\n"))];
        for module in &modules {
            let shadows = declarations(&sources, "fn", module);
            assert!(
                shadows.is_empty(),
                "{}: fn {module} and mod {module}",
                file.display()
            );
        }
    }
}

#[test]
fn the_docs_stand_on_their_own_and_name_files_that_exist() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for doc in ["design.md", "architecture.md", "numerics.md"] {
        let text = fs::read_to_string(root.join("docs").join(doc)).expect("a doc");
        assert!(
            !text.contains("../shared"),
            "{doc} leans on a file outside the repo"
        );
        for quoted in text.split('`').skip(1).step_by(2) {
            let path = quoted.trim_end_matches(['/', ',', '.']);
            let in_repo = [
                "src/", "tests/", "docs/", "lessons/", "benches/", "crates/", "xtask/",
            ]
            .iter()
            .any(|dir| path.starts_with(dir));
            if in_repo && !path.contains(['*', ' ', '<']) {
                let core = Path::new("crates/zeta-core").join(path);
                let moved = match root.join(&core).exists() {
                    true => format!(" (the core's code is in {})", core.display()),
                    false => String::new(),
                };
                assert!(
                    root.join(path).exists(),
                    "{doc} names {path}, which is not there{moved}"
                );
            }
        }
    }
}

/// What the core's code may not name: the compiler cannot say it, because
/// std offers files, the environment, threads, processes and clocks on
/// every target (on wasm32 they compile and fail at run time). The core's
/// dependencies are the compiler's: CI checks the core alone for
/// wasm32-unknown-unknown, where no terminal crate builds.
const PLATFORM: [&str; 13] = [
    "std::fs",
    "std::env",
    "std::thread",
    "std::process",
    "std::net",
    "Instant",
    "SystemTime",
    "stdin()",
    "stdout()",
    "stderr()",
    "println!",
    "eprintln!",
    "crossterm",
];

/// The platform names of [`PLATFORM`] that `code` uses.
fn platform_names(code: &str) -> Vec<&'static str> {
    PLATFORM
        .iter()
        .copied()
        .filter(|name| {
            code.match_indices(name).any(|(at, _)| {
                let before = code[..at].chars().next_back();
                !before.is_some_and(|c| is_ident(c) && !name.starts_with("std::"))
            })
        })
        .collect()
}

#[test]
fn the_core_reaches_no_file_clock_thread_or_environment() {
    let mut files = Vec::new();
    rust_files(Path::new(CORE), &mut files);
    let mut found = Vec::new();
    for file in files {
        let text = fs::read_to_string(&file).expect("a readable source file");
        for name in platform_names(&code(&text)) {
            found.push(format!("{}: {name}", file.display()));
        }
    }
    assert!(
        found.is_empty(),
        "the core asks its front end instead (an Effect, an argument):\n{}",
        found.join("\n")
    );
}

#[test]
fn a_platform_name_in_the_core_is_seen() {
    let code = "use std::fs;\nlet now = std::time::Instant::now();\nlet s = x.stdout();\n\
                fn mystdin() {}\nlet v = std::env::var(\"NO_COLOR\");";
    assert_eq!(
        platform_names(code),
        ["std::fs", "std::env", "Instant", "stdout()"]
    );
}
