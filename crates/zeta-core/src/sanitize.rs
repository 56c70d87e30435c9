//! Text from a file on its way to a terminal: the one place that makes it
//! harmless. A raw ESC could move the cursor or recolour the screen, a CR
//! overwrite what was printed, a BEL ring, a NUL cut the line in some
//! terminals, and a right-to-left override make `cba.csv` read as
//! `vsc.abc`. Each such character is written out visibly instead: C0
//! controls and DEL in caret notation (`^[` for ESC, as `cat -v` does),
//! C1 controls and the bidirectional controls as `<U+202E>`.
//!
//! Line breaks and tabs are kept; every other character passes unchanged.

use std::borrow::Cow;

/// `text` with every control character but `\n` and `\t` made visible.
///
/// ```
/// use zeta_core::sanitize::for_terminal;
/// assert_eq!(for_terminal("x\u{1b}[2J (mm)"), "x^[[2J (mm)");
/// assert_eq!(for_terminal("a\u{202e}vsc.b"), "a<U+202E>vsc.b");
/// assert_eq!(for_terminal("line 1\nline 2"), "line 1\nline 2");
/// ```
pub fn for_terminal(text: &str) -> Cow<'_, str> {
    if !text.chars().any(is_unsafe) {
        return Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len() + 8);
    for c in text.chars() {
        if is_unsafe(c) {
            visible(c, &mut out);
        } else {
            out.push(c);
        }
    }
    Cow::Owned(out)
}

/// `text` on one line: as [`for_terminal`], and line breaks and tabs made
/// visible too (`^J`, `^I`), for a name or a cell quoted inside a message.
pub fn for_one_line(text: &str) -> Cow<'_, str> {
    if !text.chars().any(|c| is_unsafe(c) || c == '\n' || c == '\t') {
        return Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len() + 8);
    for c in text.chars() {
        if is_unsafe(c) || c == '\n' || c == '\t' {
            visible(c, &mut out);
        } else {
            out.push(c);
        }
    }
    Cow::Owned(out)
}

/// A control character (C0 but `\n` and `\t`, DEL, C1) or a
/// bidirectional control (U+061C, U+200E–U+200F, U+202A–U+202E,
/// U+2066–U+2069).
fn is_unsafe(c: char) -> bool {
    (c.is_control() && c != '\n' && c != '\t') || is_bidi_control(c)
}

fn is_bidi_control(c: char) -> bool {
    matches!(c, '\u{061C}' | '\u{200E}' | '\u{200F}' | '\u{202A}'..='\u{202E}' | '\u{2066}'..='\u{2069}')
}

/// `c` in caret notation (C0, DEL) or as `<U+XXXX>`.
fn visible(c: char, out: &mut String) {
    let code = c as u32;
    if code < 0x20 {
        out.push('^');
        out.push(char::from(b'@' + code as u8));
    } else if code == 0x7f {
        out.push_str("^?");
    } else {
        out.push_str(&format!("<U+{code:04X}>"));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plain_text_is_borrowed_unchanged() {
        let text = "Weg (µm) · ζ = 0.05\tω\n";
        assert!(matches!(for_terminal(text), Cow::Borrowed(t) if t == text));
    }

    #[test]
    fn every_c0_control_but_line_break_and_tab_is_shown_in_caret_notation() {
        assert_eq!(for_terminal("\0\x07\r\x1b\x7f"), "^@^G^M^[^?");
        assert_eq!(for_terminal("a\tb\nc"), "a\tb\nc");
    }

    #[test]
    fn c1_and_bidirectional_controls_are_shown_by_code_point() {
        assert_eq!(for_terminal("\u{9b}31m"), "<U+009B>31m");
        assert_eq!(for_terminal("\u{2066}x\u{2069}"), "<U+2066>x<U+2069>");
        assert_eq!(for_terminal("\u{200f}"), "<U+200F>");
    }

    #[test]
    fn one_line_text_shows_its_breaks() {
        assert_eq!(for_one_line("a\nb\tc\x1b"), "a^Jb^Ic^[");
    }

    #[test]
    fn nothing_below_space_survives_but_line_break_and_tab() {
        let all: String = (0u32..0x2100).filter_map(char::from_u32).collect();
        let clean = for_terminal(&all);
        assert!(
            clean
                .chars()
                .all(|c| c >= ' ' && c != '\u{7f}' || c == '\n' || c == '\t'),
            "{clean:?}"
        );
        assert!(!clean.chars().any(is_unsafe));
    }
}
