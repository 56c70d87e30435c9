//! The only place that knows terminal keys: each binding maps a key, in the
//! contexts where it works, to an [`Action`]. The footer and the help
//! overlay are generated from the same table, so they cannot drift. The
//! mouse, which does nothing a key cannot, is in [`mouse`].

use ratatui::crossterm::event::{Event, KeyCode, KeyEvent, KeyEventKind, KeyModifiers};

use crate::app::action::EditorAction;
use crate::app::lab::CursorMove;
use crate::app::{Action, Focus, Mode, Model};

pub mod mouse;
pub use mouse::{DOUBLE_CLICK, Pointer};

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
        match self {
            Context::Always => "anywhere",
            Context::Browse => "reading a lesson",
            Context::Focused(Focus::Lesson) => "lesson pane",
            Context::Focused(Focus::Params) => "parameter panel",
            Context::Focused(Focus::Plot) => "plot pane",
            Context::Animation => "animation",
            Context::Record => "record (plot pane)",
            Context::Editing => "typing a value or an answer",
            Context::Help => "help",
            Context::LessonList => "lesson list",
        }
    }
}

/// A key: a code and the modifiers that must be held.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Key {
    pub code: KeyCode,
    pub modifiers: KeyModifiers,
}

const fn key(code: KeyCode) -> Key {
    Key {
        code,
        modifiers: KeyModifiers::NONE,
    }
}

const fn ch(c: char) -> Key {
    key(KeyCode::Char(c))
}

const fn shift(code: KeyCode) -> Key {
    Key {
        code,
        modifiers: KeyModifiers::SHIFT,
    }
}

const fn ctrl(c: char) -> Key {
    Key {
        code: KeyCode::Char(c),
        modifiers: KeyModifiers::CONTROL,
    }
}

impl Key {
    /// Whether `event` is this key. Shift is part of a character (`N`, `+`),
    /// so it is ignored for character keys.
    fn matches(&self, event: &KeyEvent) -> bool {
        let held = if matches!(event.code, KeyCode::Char(_)) {
            event.modifiers - KeyModifiers::SHIFT
        } else {
            event.modifiers
        };
        let wanted = if matches!(self.code, KeyCode::Char(_)) {
            self.modifiers - KeyModifiers::SHIFT
        } else {
            self.modifiers
        };
        self.code == event.code && held == wanted
    }
}

/// One entry of the table.
pub struct Binding {
    pub context: Context,
    pub keys: &'static [Key],
    /// How the keys are written in the footer and help: `n/p`, `←→`.
    pub label: &'static str,
    /// What they do, for the help overlay.
    pub help: &'static str,
    /// The few words shown in the footer; empty to leave it out of the footer.
    pub footer: &'static str,
    pub action: Action,
}

/// Every binding, in the order the footer and help list them.
pub static BINDINGS: &[Binding] = &[
    Binding {
        context: Context::Always,
        keys: &[ctrl('c')],
        label: "Ctrl-C",
        help: "quit at once",
        footer: "",
        action: Action::ForceQuit,
    },
    Binding {
        context: Context::Editing,
        keys: &[key(KeyCode::Enter)],
        label: "Enter",
        help: "commit the text (an error keeps it for you to fix)",
        footer: "commit",
        action: Action::Commit,
    },
    Binding {
        context: Context::Editing,
        keys: &[key(KeyCode::Esc)],
        label: "Esc",
        help: "cancel: the last good value stays",
        footer: "cancel",
        action: Action::Back,
    },
    Binding {
        context: Context::Editing,
        keys: &[key(KeyCode::Left)],
        label: "←→",
        help: "move the cursor",
        footer: "move",
        action: Action::Editor(EditorAction::Left),
    },
    Binding {
        context: Context::Editing,
        keys: &[key(KeyCode::Right)],
        label: "→",
        help: "",
        footer: "",
        action: Action::Editor(EditorAction::Right),
    },
    Binding {
        context: Context::Editing,
        keys: &[key(KeyCode::Home), ctrl('a')],
        label: "Home/End",
        help: "to the start or the end",
        footer: "",
        action: Action::Editor(EditorAction::Home),
    },
    Binding {
        context: Context::Editing,
        keys: &[key(KeyCode::End), ctrl('e')],
        label: "End",
        help: "",
        footer: "",
        action: Action::Editor(EditorAction::End),
    },
    Binding {
        context: Context::Editing,
        keys: &[key(KeyCode::Backspace)],
        label: "Bksp/Del",
        help: "delete before or after the cursor",
        footer: "",
        action: Action::Editor(EditorAction::Backspace),
    },
    Binding {
        context: Context::Editing,
        keys: &[key(KeyCode::Delete)],
        label: "Del",
        help: "",
        footer: "",
        action: Action::Editor(EditorAction::Delete),
    },
    Binding {
        context: Context::Editing,
        keys: &[ctrl('u')],
        label: "Ctrl-U",
        help: "clear the text",
        footer: "clear",
        action: Action::Editor(EditorAction::Clear),
    },
    Binding {
        context: Context::Help,
        keys: &[key(KeyCode::Esc), ch('?'), ch('q')],
        label: "Esc/?",
        help: "close the help",
        footer: "close help",
        action: Action::ToggleHelp,
    },
    Binding {
        context: Context::Help,
        keys: &[key(KeyCode::Up), ch('k')],
        label: "↑↓",
        help: "scroll the help",
        footer: "scroll",
        action: Action::Scroll(-1),
    },
    Binding {
        context: Context::Help,
        keys: &[key(KeyCode::Down), ch('j')],
        label: "↓",
        help: "",
        footer: "",
        action: Action::Scroll(1),
    },
    Binding {
        context: Context::Help,
        keys: &[key(KeyCode::PageUp)],
        label: "PgUp",
        help: "",
        footer: "",
        action: Action::Scroll(-10),
    },
    Binding {
        context: Context::Help,
        keys: &[key(KeyCode::PageDown), ch(' ')],
        label: "PgDn",
        help: "",
        footer: "",
        action: Action::Scroll(10),
    },
    Binding {
        context: Context::LessonList,
        keys: &[key(KeyCode::Up), ch('k')],
        label: "↑↓",
        help: "choose a lesson",
        footer: "choose",
        action: Action::ListMove(-1),
    },
    Binding {
        context: Context::LessonList,
        keys: &[key(KeyCode::Down), ch('j')],
        label: "↓",
        help: "",
        footer: "",
        action: Action::ListMove(1),
    },
    Binding {
        context: Context::LessonList,
        keys: &[key(KeyCode::Enter)],
        label: "Enter",
        help: "open the lesson",
        footer: "open",
        action: Action::ListOpen,
    },
    Binding {
        context: Context::LessonList,
        keys: &[key(KeyCode::Esc), ch('L')],
        label: "Esc",
        help: "close the list",
        footer: "close",
        action: Action::Back,
    },
    Binding {
        context: Context::Animation,
        keys: &[ch(' ')],
        label: "Space",
        help: "play or pause the animation",
        footer: "play/pause",
        action: Action::TogglePlay,
    },
    Binding {
        context: Context::Animation,
        keys: &[ch('.')],
        label: ". ,",
        help: "one frame forward or back (pauses)",
        footer: "frame",
        action: Action::StepFrame(1),
    },
    Binding {
        context: Context::Animation,
        keys: &[ch(',')],
        label: ",",
        help: "",
        footer: "",
        action: Action::StepFrame(-1),
    },
    Binding {
        context: Context::Animation,
        keys: &[ch('f')],
        label: "f/s",
        help: "the animation faster or slower",
        footer: "speed",
        action: Action::Speed(2.0),
    },
    Binding {
        context: Context::Animation,
        keys: &[ch('s')],
        label: "s",
        help: "",
        footer: "",
        action: Action::Speed(0.5),
    },
    Binding {
        context: Context::Focused(Focus::Lesson),
        keys: &[key(KeyCode::Right), ch('l')],
        label: "←→/hl",
        help: "previous or next step",
        footer: "step",
        action: Action::NextStep,
    },
    Binding {
        context: Context::Focused(Focus::Lesson),
        keys: &[key(KeyCode::Left), ch('h')],
        label: "←",
        help: "",
        footer: "",
        action: Action::PrevStep,
    },
    Binding {
        context: Context::Focused(Focus::Lesson),
        keys: &[key(KeyCode::Up), ch('k')],
        label: "↑↓/jk",
        help: "scroll the lesson",
        footer: "scroll",
        action: Action::Scroll(-1),
    },
    Binding {
        context: Context::Focused(Focus::Lesson),
        keys: &[key(KeyCode::Down), ch('j')],
        label: "↓",
        help: "",
        footer: "",
        action: Action::Scroll(1),
    },
    Binding {
        context: Context::Focused(Focus::Lesson),
        keys: &[key(KeyCode::PageUp)],
        label: "PgUp/PgDn",
        help: "scroll by a page",
        footer: "",
        action: Action::Scroll(-10),
    },
    Binding {
        context: Context::Focused(Focus::Lesson),
        keys: &[key(KeyCode::PageDown), ch(' ')],
        label: "PgDn",
        help: "",
        footer: "",
        action: Action::Scroll(10),
    },
    Binding {
        context: Context::Focused(Focus::Params),
        keys: &[key(KeyCode::Up), ch('k')],
        label: "↑↓/jk",
        help: "select a parameter",
        footer: "select",
        action: Action::SelectParam(-1),
    },
    Binding {
        context: Context::Focused(Focus::Params),
        keys: &[key(KeyCode::Down), ch('j')],
        label: "↓",
        help: "",
        footer: "",
        action: Action::SelectParam(1),
    },
    Binding {
        context: Context::Focused(Focus::Params),
        keys: &[key(KeyCode::Enter)],
        label: "Enter",
        help: "type a value or an expression (e.g. 2*sqrt(k*m))",
        footer: "edit",
        action: Action::EditParam,
    },
    Binding {
        context: Context::Focused(Focus::Params),
        keys: &[key(KeyCode::Right), ch('+'), ch('=')],
        label: "←→/+−",
        help: "nudge the value by 1 % (with Shift: 10 %)",
        footer: "nudge",
        action: Action::Nudge(0.01),
    },
    Binding {
        context: Context::Focused(Focus::Params),
        keys: &[key(KeyCode::Left), ch('-')],
        label: "←",
        help: "",
        footer: "",
        action: Action::Nudge(-0.01),
    },
    Binding {
        context: Context::Focused(Focus::Params),
        keys: &[shift(KeyCode::Right), ch('>')],
        label: "⇧→",
        help: "",
        footer: "",
        action: Action::Nudge(0.1),
    },
    Binding {
        context: Context::Focused(Focus::Params),
        keys: &[shift(KeyCode::Left), ch('<')],
        label: "⇧←",
        help: "",
        footer: "",
        action: Action::Nudge(-0.1),
    },
    Binding {
        context: Context::Focused(Focus::Params),
        keys: &[ch('r')],
        label: "r",
        help: "reset the parameters to the lesson's values",
        footer: "reset",
        action: Action::ResetParams,
    },
    Binding {
        context: Context::Record,
        keys: &[key(KeyCode::Right), ch('l')],
        label: "←→/hl",
        help: "move the cursor one sample along the record",
        footer: "cursor",
        action: Action::MoveCursor(CursorMove::Samples(1)),
    },
    Binding {
        context: Context::Record,
        keys: &[key(KeyCode::Left), ch('h')],
        label: "←",
        help: "",
        footer: "",
        action: Action::MoveCursor(CursorMove::Samples(-1)),
    },
    Binding {
        context: Context::Record,
        keys: &[shift(KeyCode::Right)],
        label: "Shift-←→",
        help: "move the cursor ten samples",
        footer: "",
        action: Action::MoveCursor(CursorMove::Samples(10)),
    },
    Binding {
        context: Context::Record,
        keys: &[shift(KeyCode::Left)],
        label: "Shift-←",
        help: "",
        footer: "",
        action: Action::MoveCursor(CursorMove::Samples(-10)),
    },
    Binding {
        context: Context::Record,
        keys: &[key(KeyCode::PageDown), ch(']')],
        label: "PgDn/PgUp ] [",
        help: "move the cursor to the next or previous peak or trough",
        footer: "",
        action: Action::MoveCursor(CursorMove::Turning(1)),
    },
    Binding {
        context: Context::Record,
        keys: &[key(KeyCode::PageUp), ch('[')],
        label: "PgUp",
        help: "",
        footer: "",
        action: Action::MoveCursor(CursorMove::Turning(-1)),
    },
    Binding {
        context: Context::Record,
        keys: &[ch(' '), ch('m')],
        label: "Space/m",
        help: "pick the peak under the cursor, or unpick it",
        footer: "pick",
        action: Action::TogglePick,
    },
    Binding {
        context: Context::Focused(Focus::Plot),
        keys: &[key(KeyCode::Right), ch('l')],
        label: "←→",
        help: "the next or previous plot",
        footer: "plot",
        action: Action::CyclePlot(1),
    },
    Binding {
        context: Context::Focused(Focus::Plot),
        keys: &[key(KeyCode::Left), ch('h')],
        label: "←",
        help: "",
        footer: "",
        action: Action::CyclePlot(-1),
    },
    Binding {
        context: Context::Browse,
        keys: &[ch('n')],
        label: "n/p",
        help: "next or previous step",
        footer: "step",
        action: Action::NextStep,
    },
    Binding {
        context: Context::Browse,
        keys: &[ch('p')],
        label: "p",
        help: "",
        footer: "",
        action: Action::PrevStep,
    },
    Binding {
        context: Context::Browse,
        keys: &[ch(']'), ch('N')],
        label: "[ ]",
        help: "previous or next lesson",
        footer: "",
        action: Action::NextLesson,
    },
    Binding {
        context: Context::Browse,
        keys: &[ch('['), ch('P')],
        label: "[",
        help: "",
        footer: "",
        action: Action::PrevLesson,
    },
    Binding {
        context: Context::Browse,
        keys: &[ch('L')],
        label: "L",
        help: "the list of lessons",
        footer: "lessons",
        action: Action::OpenLessonList,
    },
    Binding {
        context: Context::Browse,
        keys: &[
            ch('1'),
            ch('2'),
            ch('3'),
            ch('4'),
            ch('5'),
            ch('6'),
            ch('7'),
            ch('8'),
            ch('9'),
        ],
        label: "1-9",
        help: "apply one of the step's presets",
        footer: "preset",
        action: Action::Preset(0),
    },
    Binding {
        context: Context::Browse,
        keys: &[ch('a')],
        label: "a",
        help: "answer the step's exercise",
        footer: "answer",
        action: Action::StartAnswer,
    },
    Binding {
        context: Context::Browse,
        keys: &[ch('t')],
        label: "t",
        help: "a tip: the exercise's next hint",
        footer: "hint",
        action: Action::Hint,
    },
    Binding {
        context: Context::Browse,
        keys: &[ch('R')],
        label: "R",
        help: "reveal the exercise's answer",
        footer: "",
        action: Action::Reveal,
    },
    Binding {
        context: Context::Browse,
        keys: &[ch('g')],
        label: "g",
        help: "the next plot (G: the previous)",
        footer: "plot",
        action: Action::CyclePlot(1),
    },
    Binding {
        context: Context::Browse,
        keys: &[ch('G')],
        label: "G",
        help: "",
        footer: "",
        action: Action::CyclePlot(-1),
    },
    Binding {
        context: Context::Browse,
        keys: &[ch('e')],
        label: "e",
        help: "export the plot as an SVG and a CSV",
        footer: "export",
        action: Action::Export,
    },
    Binding {
        context: Context::Browse,
        keys: &[key(KeyCode::Tab)],
        label: "Tab",
        help: "move focus: lesson, parameters, plot (Shift-Tab: back)",
        footer: "focus",
        action: Action::FocusNext,
    },
    Binding {
        context: Context::Browse,
        keys: &[key(KeyCode::BackTab)],
        label: "⇧Tab",
        help: "",
        footer: "",
        action: Action::FocusPrev,
    },
    Binding {
        context: Context::Browse,
        keys: &[ch('z')],
        label: "z",
        help: "zoom: the focused panel gets the whole screen, and back",
        footer: "zoom",
        action: Action::ToggleZoom,
    },
    Binding {
        context: Context::Browse,
        keys: &[key(KeyCode::Esc)],
        label: "Esc",
        help: "back to the lesson pane",
        footer: "",
        action: Action::Back,
    },
    Binding {
        context: Context::Browse,
        keys: &[ch('?')],
        label: "?",
        help: "this help",
        footer: "help",
        action: Action::ToggleHelp,
    },
    Binding {
        context: Context::Browse,
        keys: &[ch('q')],
        label: "q",
        help: "quit (your place is saved)",
        footer: "quit",
        action: Action::Quit,
    },
];

/// The action for a key press in the model's current context; key releases
/// and repeats of nothing bound give `None`.
pub fn action_for_key(model: &Model, event: &KeyEvent) -> Option<Action> {
    if event.kind == KeyEventKind::Release {
        return None;
    }
    let binding = BINDINGS
        .iter()
        .filter(|b| b.context.applies(model) && offered(model, &b.action))
        .find(|b| b.keys.iter().any(|k| k.matches(event)));
    if let Some(binding) = binding {
        return Some(specialise(&binding.action, event));
    }
    match (event.code, &model.mode) {
        (KeyCode::Char(c), Mode::Editing(_))
            if !event
                .modifiers
                .intersects(KeyModifiers::CONTROL | KeyModifiers::ALT) =>
        {
            Some(Action::Editor(EditorAction::Insert(c)))
        }
        _ => None,
    }
}

/// Fills in what the key itself says: which preset a digit names.
fn specialise(action: &Action, event: &KeyEvent) -> Action {
    match (action, event.code) {
        (Action::Preset(_), KeyCode::Char(digit)) => {
            Action::Preset(digit.to_digit(10).map_or(0, |d| d as usize - 1))
        }
        _ => action.clone(),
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

/// Footer words, most important first. The first [`ESSENTIALS`] always
/// come first; then the keys of the focused panel or of the open mode,
/// then the rest, each group in this order: when the footer is too narrow,
/// the hints that rank last are left out.
const FOOTER_PRIORITY: &[&str] = &[
    "quit",
    "commit",
    "cancel",
    "close help",
    "close",
    "open",
    "help",
    "step",
    "scroll",
    "select",
    "edit",
    "nudge",
    "play/pause",
    "cursor",
    "pick",
    "choose",
    "hint",
    "answer",
    "focus",
    "zoom",
    // The plot's tab strip shows `g:` too.
    "plot",
    "preset",
    "clear",
    "move",
    "reset",
    "lessons",
    "frame",
    "speed",
    "export",
];

/// How many words at the head of [`FOOTER_PRIORITY`] outrank the focused panel's keys.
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

/// The keys of a label as the footer writes them: without the vi letters
/// the help lists too (`←→/hl` → `←→`), for room.
fn footer_keys(label: &'static str) -> &'static str {
    match label.rsplit_once('/') {
        Some((keys, vi)) if !vi.is_empty() && vi.chars().all(|c| "hjkl".contains(c)) => keys,
        _ => label,
    }
}

/// A footer word's rank: the essentials, then the keys of the focused
/// panel or of the open mode (editing, help, the list), then the rest.
fn footer_rank(binding: &Binding) -> usize {
    let count = FOOTER_PRIORITY.len();
    let word = FOOTER_PRIORITY
        .iter()
        .position(|&w| w == binding.footer)
        .unwrap_or(count);
    let group = match binding.context {
        _ if word < ESSENTIALS => 0,
        Context::Browse | Context::Always | Context::Animation => 2,
        _ => 1,
    };
    group * (count + 1) + word
}

/// The footer: the keys that work now, in table order, each word once; a
/// binding whose keys an earlier one takes (the record's ←→) is left out.
pub fn footer(model: &Model) -> Vec<Hint> {
    let mut hints: Vec<Hint> = Vec::new();
    let mut taken: Vec<Key> = Vec::new();
    for binding in BINDINGS {
        let works = binding.context.applies(model) && offered(model, &binding.action);
        let shadowed = binding.keys.iter().all(|k| taken.contains(k));
        if works {
            taken.extend(binding.keys);
        }
        let shown = !binding.footer.is_empty()
            && works
            && !shadowed
            && !hints.iter().any(|h| h.what == binding.footer);
        if shown {
            hints.push(Hint {
                keys: footer_keys(binding.label),
                what: binding.footer,
                priority: footer_rank(binding),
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

/// The order of the help's sections: what a reader needs first.
const HELP_ORDER: [Context; 10] = [
    Context::Browse,
    Context::Focused(Focus::Lesson),
    Context::Focused(Focus::Params),
    Context::Focused(Focus::Plot),
    Context::Record,
    Context::Animation,
    Context::Editing,
    Context::LessonList,
    Context::Help,
    Context::Always,
];

/// Every binding with a description, grouped by context, for the help overlay.
pub fn help() -> Vec<(Context, Vec<(&'static str, &'static str)>)> {
    HELP_ORDER
        .iter()
        .map(|&context| {
            let rows = BINDINGS
                .iter()
                .filter(|b| b.context == context && !b.help.is_empty())
                .map(|b| (b.label, b.help))
                .collect();
            (context, rows)
        })
        .filter(|(_, rows): &(Context, Vec<_>)| !rows.is_empty())
        .collect()
}

/// Parses a key script such as `"jj<tab>c<enter>2*sqrt(k*m)<enter>"` into
/// key presses, for journey tests and demos: a character is its key;
/// `<name>` is a named key (`enter esc tab backtab up down left right home
/// end bksp del pgup pgdn space lt gt`) and `<c-x>`, `<s-right>` add Ctrl or
/// Shift. An unknown `<name>` is an error naming it.
pub fn parse_script(script: &str) -> Result<Vec<KeyEvent>, String> {
    let mut keys = Vec::new();
    let mut rest = script;
    while let Some(c) = rest.chars().next() {
        if c == '<' {
            let end = rest
                .find('>')
                .ok_or_else(|| format!("unclosed '<' in {rest:?}"))?;
            keys.push(named_key(&rest[1..end])?);
            rest = &rest[end + 1..];
        } else {
            keys.push(KeyEvent::new(KeyCode::Char(c), KeyModifiers::NONE));
            rest = &rest[c.len_utf8()..];
        }
    }
    Ok(keys)
}

fn named_key(name: &str) -> Result<KeyEvent, String> {
    let (modifiers, base) = match name.split_once('-') {
        Some(("c", base)) => (KeyModifiers::CONTROL, base),
        Some(("s", base)) => (KeyModifiers::SHIFT, base),
        _ => (KeyModifiers::NONE, name),
    };
    let code = match base {
        "enter" => KeyCode::Enter,
        "esc" => KeyCode::Esc,
        "tab" => KeyCode::Tab,
        "backtab" => KeyCode::BackTab,
        "up" => KeyCode::Up,
        "down" => KeyCode::Down,
        "left" => KeyCode::Left,
        "right" => KeyCode::Right,
        "home" => KeyCode::Home,
        "end" => KeyCode::End,
        "bksp" => KeyCode::Backspace,
        "del" => KeyCode::Delete,
        "pgup" => KeyCode::PageUp,
        "pgdn" => KeyCode::PageDown,
        "space" => KeyCode::Char(' '),
        "lt" => KeyCode::Char('<'),
        "gt" => KeyCode::Char('>'),
        single if single.chars().count() == 1 => {
            KeyCode::Char(single.chars().next().unwrap_or(' '))
        }
        other => return Err(format!("unknown key <{other}>")),
    };
    Ok(KeyEvent::new(code, modifiers))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_binding_is_in_the_help_order() {
        for binding in BINDINGS {
            assert!(HELP_ORDER.contains(&binding.context), "{}", binding.label);
        }
        for binding in BINDINGS.iter().filter(|b| !b.footer.is_empty()) {
            assert!(
                FOOTER_PRIORITY.contains(&binding.footer),
                "{}",
                binding.footer
            );
        }
    }

    #[test]
    fn scripts_parse_into_keys() {
        let keys = parse_script("a<enter><c-u><s-right><lt>").unwrap();
        assert_eq!(keys[0].code, KeyCode::Char('a'));
        assert_eq!(keys[1].code, KeyCode::Enter);
        assert_eq!(
            (keys[2].code, keys[2].modifiers),
            (KeyCode::Char('u'), KeyModifiers::CONTROL)
        );
        assert_eq!(
            (keys[3].code, keys[3].modifiers),
            (KeyCode::Right, KeyModifiers::SHIFT)
        );
        assert_eq!(keys[4].code, KeyCode::Char('<'));
        assert!(parse_script("<nope>").unwrap_err().contains("<nope>"));
        assert!(parse_script("<enter").is_err());
    }
}
