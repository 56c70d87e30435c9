//! The only place that knows keys (zeta's own, [`event`]; the front ends
//! convert theirs): each row of [`table::ROWS`]
//! maps keys, in the contexts where they work, to [`Action`]s. The footer
//! and the help overlay are generated from the same table, so they cannot
//! drift; their labels are derived from the keys as the table writes them
//! ([`keys`]), which is how test scripts write keys too. The mouse, which
//! does nothing a key cannot, is in [`mouse`].

use std::sync::LazyLock;

use event::{Event, KeyCode, KeyEvent, KeyModifiers};

use crate::app::action::EditorAction;
use crate::app::{Action, Focus, Mode, Model};

pub mod event;
mod keys;
pub mod mouse;
mod table;
pub use keys::{Key, parse_key};
pub use mouse::{DOUBLE_CLICK, Pointer};
use table::{Does, Row};

/// Where a binding works.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Context {
    /// Everywhere.
    Always,
    /// Browsing, whatever has focus.
    Browse,
    /// Browsing with this panel focused.
    Focused(Focus),
    /// Browsing while the plot pane shows the animation.
    Animation,
    /// Browsing with the plot pane focused on the lesson's record.
    Record,
    /// Typing into a text field.
    Editing,
    Help,
    LessonList,
}

impl Context {
    /// Whether a binding for this context applies to `model` now.
    fn applies(self, model: &Model) -> bool {
        match (self, &model.mode) {
            (Context::Always, _) => true,
            (Context::Browse, Mode::Browse) => true,
            (Context::Focused(focus), Mode::Browse) => model.focus == focus,
            (Context::Animation, Mode::Browse) => model.is_animating(),
            (Context::Record, Mode::Browse) => {
                model.focus == Focus::Plot && model.plot == crate::lesson::PlotKind::Record
            }
            (Context::Editing, Mode::Editing(_)) => true,
            (Context::Help, Mode::Help) => true,
            (Context::LessonList, Mode::LessonList { .. }) => true,
            _ => false,
        }
    }

    /// The heading of the context in the help overlay.
    pub fn heading(self) -> &'static str {
        HELP_ORDER
            .iter()
            .find(|(c, _)| *c == self)
            .map_or("", |(_, h)| h)
    }
}

/// A row of the table, read: its keys with their actions, and its labels.
pub struct Binding {
    pub context: Context,
    /// Every key with what it does, in the order the row writes them.
    pub keys: Vec<(Key, Action)>,
    /// How the help writes the keys: `n/p`, `←→/hl`.
    pub label: String,
    /// How the footer writes them: the label without the vi letters (`←→`).
    footer_keys: String,
    /// What they do, for the help overlay.
    pub help: &'static str,
    /// The footer's word and its rank, if the footer shows the row.
    footer: Option<(&'static str, usize)>,
}

/// Every binding, in table order (a unit test reads each row).
pub static BINDINGS: LazyLock<Vec<Binding>> = LazyLock::new(|| {
    let read = table::ROWS.iter().map(read).collect::<Result<_, _>>();
    read.expect("every row of the key table reads (a unit test checks it)")
});

/// One word of a row's keys: its keys (a range has several), its label
/// and whether the label shows it (not when in parentheses).
fn word(text: &str) -> Result<(Vec<Key>, String, bool), String> {
    let hidden = text.strip_prefix('(').and_then(|t| t.strip_suffix(')'));
    let inner = hidden.filter(|t| !t.is_empty()).unwrap_or(text);
    let keys = match inner.chars().collect::<Vec<_>>()[..] {
        [first, '-', last] if first < last => (first..=last).map(Key::char).collect(),
        _ => match parse_key(inner).map_err(|e| format!("{text:?}: {e}"))? {
            (key, "") => vec![key],
            _ => return Err(format!("{text:?} is more than one key")),
        },
    };
    let label = match &keys[..] {
        [key] => key.label(),
        _ => inner.to_string(),
    };
    Ok((keys, label, inner == text))
}

/// Key pairs written as one: arrows and vi letters side by side, brackets
/// and stops with a space between.
const TOGETHER: [&str; 7] = ["←→", "↑↓", "hl", "jk", "+−", "[ ]", ". ,"];

/// One column of a label, the shown keys at one place of each entry: `→`
/// and `←` are `←→`, `n` and `p` are `n/p`.
fn column(labels: &[String]) -> String {
    let written = |t: &&&str| match labels {
        [a, b] => [format!("{a}{b}"), format!("{b}{a}")].contains(&t.replace(' ', "")),
        _ => false,
    };
    TOGETHER
        .iter()
        .find(written)
        .map_or(labels.join("/"), |t| t.to_string())
}

/// Reads a row: parses its keys and derives its labels, column by column
/// (`<right> l` and `<left> h` give `←→/hl`).
fn read(row: &Row) -> Result<Binding, String> {
    let Row(context, entries, help, footer) = *row;
    let mut keys = Vec::new();
    let mut columns: Vec<Vec<String>> = Vec::new();
    for (text, does) in entries {
        for (place, text) in text.split(' ').enumerate() {
            let (word_keys, label, shown) = word(text)?;
            for (n, key) in word_keys.into_iter().enumerate() {
                let action = match does {
                    Does::Act(action) => action.clone(),
                    Does::Each(nth) => nth(n),
                };
                keys.push((key, action));
            }
            if shown {
                columns.resize(columns.len().max(place + 1), Vec::new());
                columns[place].push(label);
            }
        }
    }
    let columns: Vec<String> = columns.iter().map(|c| column(c)).collect();
    let vi = |c: &&String| c.chars().all(|c| "hjkl".contains(c));
    let footer_keys: Vec<String> = columns.iter().filter(|c| !vi(c)).cloned().collect();
    let (label, footer_keys) = (columns.join("/"), footer_keys.join("/"));
    Ok(Binding {
        context,
        keys,
        label,
        footer_keys,
        help,
        footer,
    })
}

/// The action for a key press in the model's current context (the front
/// ends pass presses only); a key bound to nothing here gives `None`.
pub fn action_for_key(model: &Model, event: &KeyEvent) -> Option<Action> {
    let bound = BINDINGS
        .iter()
        .filter(|b| b.context.applies(model))
        .flat_map(|b| &b.keys)
        .find(|(key, action)| key.matches(event) && offered(model, action));
    if let Some((_, action)) = bound {
        return Some(action.clone());
    }
    let held = KeyModifiers::CONTROL | KeyModifiers::ALT;
    match (event.code, &model.mode) {
        (KeyCode::Char(c), Mode::Editing(_)) if !event.modifiers.intersects(held) => {
            Some(Action::Editor(EditorAction::Insert(c)))
        }
        _ => None,
    }
}

/// The action for a key press or pasted text; the mouse needs a [`Pointer`].
pub fn action_for_event(model: &Model, event: &Event) -> Option<Action> {
    match event {
        Event::Key(key) => action_for_key(model, key),
        Event::Paste(text) if model.is_editing() => {
            Some(Action::Editor(EditorAction::Paste(text.clone())))
        }
        _ => None,
    }
}

/// Footer ranks below this outrank the keys of the focused panel or the
/// open mode, which outrank the rest; every rank is below 100.
const ESSENTIALS: usize = 7;

/// One hint of the footer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Hint {
    /// The keys, as written in the footer: `n/p`.
    pub keys: &'static str,
    /// What they do: `step`.
    pub what: &'static str,
    /// Its rank, the most important lowest: the essentials, then the keys
    /// of the focused panel or open mode, then the rest.
    pub priority: usize,
}

/// A footer word's priority: the essentials, then the keys of the focused
/// panel or of the open mode (editing, help, the list), then the rest, each
/// group by rank.
fn priority(context: Context, rank: usize) -> usize {
    let group = match context {
        _ if rank < ESSENTIALS => 0,
        Context::Browse | Context::Always | Context::Animation => 2,
        _ => 1,
    };
    group * 100 + rank
}

/// The footer: the keys that work now, in table order, each word once; a
/// binding whose keys an earlier one takes (the record's ←→) is left out.
pub fn footer(model: &Model) -> Vec<Hint> {
    let mut hints: Vec<Hint> = Vec::new();
    let mut taken: Vec<&Key> = Vec::new();
    for binding in BINDINGS.iter() {
        let works = binding.context.applies(model) && offered(model, &binding.keys[0].1);
        if !works {
            continue;
        }
        let shadowed = binding.keys.iter().all(|(key, _)| taken.contains(&key));
        taken.extend(binding.keys.iter().map(|(key, _)| key));
        let Some((what, rank)) = binding.footer else {
            continue;
        };
        if !shadowed && !hints.iter().any(|h| h.what == what) {
            let (keys, priority) = (&binding.footer_keys, priority(binding.context, rank));
            hints.push(Hint {
                keys,
                what,
                priority,
            });
        }
    }
    hints
}

/// Whether an action has anything to act on at the current step.
fn offered(model: &Model, action: &Action) -> bool {
    let step = model.step();
    match action {
        Action::Preset(_) => !step.presets.is_empty(),
        Action::StartAnswer | Action::Hint | Action::Reveal => step.exercise.is_some(),
        _ => true,
    }
}

/// The help's sections, in the order a reader needs them, with their headings.
const HELP_ORDER: [(Context, &str); 10] = [
    (Context::Browse, "reading a lesson"),
    (Context::Focused(Focus::Lesson), "lesson pane"),
    (Context::Focused(Focus::Params), "parameter panel"),
    (Context::Focused(Focus::Plot), "plot pane"),
    (Context::Record, "record (plot pane)"),
    (Context::Animation, "animation"),
    (Context::Editing, "typing a value or an answer"),
    (Context::LessonList, "lesson list"),
    (Context::Help, "help"),
    (Context::Always, "anywhere"),
];

/// Every binding with a description, grouped by context, for the help overlay.
pub fn help() -> Vec<(Context, Vec<(&'static str, &'static str)>)> {
    HELP_ORDER
        .iter()
        .map(|&(context, _)| {
            let rows = BINDINGS
                .iter()
                .filter(|b| b.context == context)
                .map(|b| (b.label.as_str(), b.help))
                .collect();
            (context, rows)
        })
        .filter(|(_, rows): &(Context, Vec<_>)| !rows.is_empty())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use table::Does::{Act, Each};

    fn read_one(entries: &'static [(&'static str, Does)]) -> Binding {
        read(&Row(Context::Browse, entries, "", None)).unwrap()
    }

    #[test]
    fn every_row_reads_into_the_help_with_one_rank_a_word() {
        for row in table::ROWS {
            let binding = read(row).unwrap_or_else(|e| panic!("{:?}: {e}", row.2));
            let in_help = HELP_ORDER.iter().any(|(c, _)| *c == binding.context);
            assert!(in_help, "{}", binding.label);
            assert!(!binding.help.is_empty(), "{}", binding.label);
            let Some((word, rank)) = binding.footer else {
                continue;
            };
            assert!(rank < 100, "{word}");
            for other in table::ROWS.iter().filter_map(|r| r.3) {
                assert!(other.0 != word || other.1 == rank, "{word} has two ranks");
            }
        }
    }

    #[test]
    fn labels_come_from_the_keys_column_by_column() {
        let step = read_one(&[
            ("<right> l", Act(Action::NextStep)),
            ("<left> h", Act(Action::PrevStep)),
        ]);
        assert_eq!(
            (step.label.as_str(), step.footer_keys.as_str()),
            ("←→/hl", "←→")
        );
        assert_eq!(step.keys.len(), 4);
        assert_eq!(step.keys[3].1, Action::PrevStep);
        let nudge = read_one(&[
            ("<right> + (=)", Act(Action::Nudge(1.0))),
            ("<left> -", Act(Action::Nudge(-1.0))),
        ]);
        assert_eq!(
            (nudge.label.as_str(), nudge.footer_keys.as_str()),
            ("←→/+−", "←→/+−")
        );
        assert_eq!(
            read_one(&[("<esc> ? (q)", Act(Action::Back))]).label,
            "Esc/?"
        );
        assert_eq!(
            read_one(&[("g", Act(Action::Quit)), ("(G)", Act(Action::Back))]).label,
            "g"
        );
        let lessons = read_one(&[
            ("] (N)", Act(Action::NextLesson)),
            ("[ (P)", Act(Action::PrevLesson)),
        ]);
        assert_eq!(lessons.label, "[ ]");
        assert_eq!(
            read_one(&[("<home>", Act(Action::Quit)), ("<end>", Act(Action::Back))]).label,
            "Home/End"
        );
        assert!(
            read(&Row(
                Context::Browse,
                &[("<nope>", Act(Action::Quit))],
                "",
                None
            ))
            .is_err()
        );
    }

    #[test]
    fn a_range_gives_each_key_its_place() {
        let presets = read_one(&[("1-9", Each(Action::Preset))]);
        assert_eq!(presets.label, "1-9");
        assert_eq!(presets.keys.len(), 9);
        let digit = |c| KeyEvent::new(KeyCode::Char(c), KeyModifiers::NONE);
        let for_key = |c| {
            presets
                .keys
                .iter()
                .find(|(k, _)| k.matches(&digit(c)))
                .map(|(_, a)| a.clone())
        };
        assert_eq!(for_key('1'), Some(Action::Preset(0)));
        assert_eq!(for_key('9'), Some(Action::Preset(8)));
        assert_eq!(for_key('0'), None);
    }

    #[test]
    fn ctrl_c_quits_from_anywhere() {
        let ctrl_c = KeyEvent::new(KeyCode::Char('c'), KeyModifiers::CONTROL);
        let always = BINDINGS.iter().filter(|b| b.context == Context::Always);
        let actions: Vec<&Action> = always
            .flat_map(|b| &b.keys)
            .filter(|(k, _)| k.matches(&ctrl_c))
            .map(|(_, a)| a)
            .collect();
        assert_eq!(actions, [&Action::Quit]);
    }
}
