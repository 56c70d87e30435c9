//! docs/user-guide.md cannot lie about the keys: its table is generated from
//! `keymap::BINDINGS` (the rows of src/keymap/table.rs), and this test fails when the two differ. After
//! changing a binding, `ZETA_UPDATE_GUIDE=1 cargo test --test user_guide --
//! --test-threads=1` rewrites the table (one thread: the other tests read
//! the file being rewritten).

use std::fs;
use std::path::Path;

use zeta::keymap::event::{KeyCode, KeyModifiers};
use zeta::keymap::{BINDINGS, Context, Key};

const GUIDE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/user-guide.md");
const BEGIN: &str = "<!-- keys:begin -->\n";
const END: &str = "<!-- keys:end -->\n";

/// How a key is written in the guide: `Ctrl-U`, `Shift-→`, `Space`, `q`
/// (a letter with Ctrl in capitals, as keyboards print it).
fn key_name(key: &Key) -> String {
    let base = match key.code {
        KeyCode::Char(' ') => "Space".to_string(),
        KeyCode::Char('|') => "\\|".to_string(),
        KeyCode::Char(c) if key.modifiers.contains(KeyModifiers::CONTROL) => {
            c.to_ascii_uppercase().to_string()
        }
        KeyCode::Char(c) => c.to_string(),
        KeyCode::Enter => "Enter".into(),
        KeyCode::Esc => "Esc".into(),
        KeyCode::Tab => "Tab".into(),
        KeyCode::BackTab => "Shift-Tab".into(),
        KeyCode::Backspace => "Backspace".into(),
        KeyCode::Delete => "Delete".into(),
        KeyCode::Home => "Home".into(),
        KeyCode::End => "End".into(),
        KeyCode::PageUp => "PgUp".into(),
        KeyCode::PageDown => "PgDn".into(),
        KeyCode::Up => "↑".into(),
        KeyCode::Down => "↓".into(),
        KeyCode::Left => "←".into(),
        KeyCode::Right => "→".into(),
        other => format!("{other:?}"),
    };
    let mut name = String::new();
    if key.modifiers.contains(KeyModifiers::CONTROL) {
        name.push_str("Ctrl-");
    }
    let char_key = matches!(key.code, KeyCode::Char(_));
    if key.modifiers.contains(KeyModifiers::SHIFT) && !char_key {
        name.push_str("Shift-");
    }
    name + &base
}

/// The rows of one context, as `(label, every key, description)`.
fn rows(context: Context) -> Vec<(&'static str, Vec<String>, &'static str)> {
    BINDINGS
        .iter()
        .filter(|b| b.context == context)
        .map(|b| {
            let keys = b.keys.iter().map(|(key, _)| key_name(key)).collect();
            (b.label.as_str(), keys, b.help)
        })
        .collect()
}

/// The guide's table of keys.
fn table() -> String {
    let mut text = String::new();
    for (context, _) in zeta::keymap::help() {
        text.push_str(&format!("\n### {}\n\n", context.heading()));
        text.push_str("| shown as | keys | what they do |\n| --- | --- | --- |\n");
        for (label, keys, help) in rows(context) {
            let keys: Vec<String> = keys.iter().map(|k| format!("`{k}`")).collect();
            text.push_str(&format!(
                "| {} | {} | {help} |\n",
                label.replace('|', "\\|"),
                keys.join(" ")
            ));
        }
    }
    text.push('\n');
    text
}

#[test]
fn the_guide_lists_every_key_as_the_keymap_has_it() {
    let guide = fs::read_to_string(GUIDE).expect("docs/user-guide.md");
    let (Some(begin), Some(end)) = (guide.find(BEGIN), guide.find(END)) else {
        panic!("docs/user-guide.md lacks the {BEGIN:?} … {END:?} markers");
    };
    let current = &guide[begin + BEGIN.len()..end];
    let wanted = table();
    if current != wanted && std::env::var_os("ZETA_UPDATE_GUIDE").is_some() {
        let updated = format!("{}{wanted}{}", &guide[..begin + BEGIN.len()], &guide[end..]);
        fs::write(Path::new(GUIDE), updated).expect("the guide is rewritten");
        return;
    }
    assert_eq!(
        current, wanted,
        "docs/user-guide.md's key table differs from the keymap; \
         rerun with ZETA_UPDATE_GUIDE=1 to regenerate it"
    );
}

#[test]
fn every_label_and_description_appears_in_the_guide() {
    let guide = fs::read_to_string(GUIDE).expect("docs/user-guide.md");
    for binding in BINDINGS.iter() {
        assert!(
            guide.contains(&binding.label) && guide.contains(binding.help),
            "the guide does not mention {:?} ({})",
            binding.label,
            binding.help
        );
    }
}

#[test]
fn key_names_are_what_a_student_reads_on_the_keyboard() {
    let key = |code, modifiers| Key { code, modifiers };
    assert_eq!(
        key_name(&key(KeyCode::Char('u'), KeyModifiers::CONTROL)),
        "Ctrl-U"
    );
    assert_eq!(
        key_name(&key(KeyCode::Right, KeyModifiers::SHIFT)),
        "Shift-→"
    );
    assert_eq!(key_name(&key(KeyCode::Char('N'), KeyModifiers::SHIFT)), "N");
    assert_eq!(
        key_name(&key(KeyCode::Char(' '), KeyModifiers::NONE)),
        "Space"
    );
}
