//! Keys written as text, the one spelling the key table and the test
//! scripts share: a character is its key; `<name>` is a named key (`enter
//! esc tab backtab up down left right home end bksp del pgup pgdn space lt
//! gt`, or one character) and `<c-x>`, `<s-right>` add Ctrl or Shift.

use super::event::{KeyCode, KeyEvent, KeyModifiers};

/// A key: a code and the modifiers that must be held.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Key {
    pub code: KeyCode,
    pub modifiers: KeyModifiers,
}

/// The named keys: how they are written, and how help and footer show them.
const NAMED: [(&str, KeyCode, &str); 17] = [
    ("enter", KeyCode::Enter, "Enter"),
    ("esc", KeyCode::Esc, "Esc"),
    ("tab", KeyCode::Tab, "Tab"),
    ("backtab", KeyCode::BackTab, "⇧Tab"),
    ("up", KeyCode::Up, "↑"),
    ("down", KeyCode::Down, "↓"),
    ("left", KeyCode::Left, "←"),
    ("right", KeyCode::Right, "→"),
    ("home", KeyCode::Home, "Home"),
    ("end", KeyCode::End, "End"),
    ("bksp", KeyCode::Backspace, "Bksp"),
    ("del", KeyCode::Delete, "Del"),
    ("pgup", KeyCode::PageUp, "PgUp"),
    ("pgdn", KeyCode::PageDown, "PgDn"),
    ("space", KeyCode::Char(' '), "Space"),
    ("lt", KeyCode::Char('<'), "<"),
    ("gt", KeyCode::Char('>'), ">"),
];

impl Key {
    /// A character key.
    pub const fn char(c: char) -> Key {
        Key {
            code: KeyCode::Char(c),
            modifiers: KeyModifiers::NONE,
        }
    }

    /// Whether `event` is this key. Shift is part of a character (`N`, `+`),
    /// so it is ignored for character keys.
    pub fn matches(&self, event: &KeyEvent) -> bool {
        let ignored = match self.code {
            KeyCode::Char(_) => KeyModifiers::SHIFT,
            _ => KeyModifiers::NONE,
        };
        self.code == event.code && self.modifiers - ignored == event.modifiers - ignored
    }

    /// How help and footer show the key: `Ctrl-U`, `⇧→`, `Space`, `−`, `n`.
    pub fn label(&self) -> String {
        let named = NAMED.iter().find(|(_, code, _)| *code == self.code);
        let base = match (named, self.code) {
            (Some((_, _, shown)), _) => shown.to_string(),
            (None, KeyCode::Char('-')) => "−".to_string(),
            (None, KeyCode::Char(c)) => c.to_string(),
            (None, other) => format!("{other:?}"),
        };
        if self.modifiers.contains(KeyModifiers::CONTROL) {
            format!("Ctrl-{}", base.to_uppercase())
        } else if self.modifiers.contains(KeyModifiers::SHIFT) {
            format!("⇧{base}")
        } else {
            base
        }
    }
}

/// The first key written in `text`, and the text after it; test scripts
/// (`"<tab><enter><c-u>2*sqrt(k*m)<enter>"`) are read by calling it until
/// nothing is left.
pub fn parse_key(text: &str) -> Result<(Key, &str), String> {
    let Some(c) = text.chars().next() else {
        return Err("no key".to_string());
    };
    if c != '<' {
        return Ok((Key::char(c), &text[c.len_utf8()..]));
    }
    let end = text
        .find('>')
        .ok_or_else(|| format!("unclosed '<' in {text:?}"))?;
    Ok((named_key(&text[1..end])?, &text[end + 1..]))
}

fn named_key(name: &str) -> Result<Key, String> {
    let (modifiers, base) = match name.split_once('-') {
        Some(("c", base)) => (KeyModifiers::CONTROL, base),
        Some(("s", base)) => (KeyModifiers::SHIFT, base),
        _ => (KeyModifiers::NONE, name),
    };
    let mut chars = base.chars();
    let code = match (NAMED.iter().find(|(n, _, _)| *n == base), chars.next()) {
        (Some((_, code, _)), _) => *code,
        (None, Some(single)) if chars.next().is_none() => KeyCode::Char(single),
        _ => return Err(format!("unknown key <{base}>")),
    };
    Ok(Key { code, modifiers })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_parse_one_at_a_time() {
        let key = |text| parse_key(text).map(|(k, rest)| (k.code, k.modifiers, rest));
        let none = KeyModifiers::NONE;
        let cases = [
            ("a<enter>", KeyCode::Char('a'), none, "<enter>"),
            ("<enter>x", KeyCode::Enter, none, "x"),
            ("<c-u>", KeyCode::Char('u'), KeyModifiers::CONTROL, ""),
            ("<s-right>", KeyCode::Right, KeyModifiers::SHIFT, ""),
            ("<lt>", KeyCode::Char('<'), none, ""),
        ];
        for (text, code, modifiers, rest) in cases {
            assert_eq!(key(text), Ok((code, modifiers, rest)), "{text}");
        }
        assert!(key("<nope>").unwrap_err().contains("<nope>"));
        assert!(key("<enter").is_err());
        assert!(key("").is_err());
    }

    #[test]
    fn labels_are_what_the_help_shows() {
        let label = |text| parse_key(text).unwrap().0.label();
        assert_eq!(label("<c-u>"), "Ctrl-U");
        assert_eq!(label("<s-right>"), "⇧→");
        assert_eq!(label("<backtab>"), "⇧Tab");
        assert_eq!(label("<space>"), "Space");
        assert_eq!(label("-"), "−");
        assert_eq!(label("N"), "N");
    }
}
