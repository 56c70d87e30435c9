//! Word wrapping to a width in terminal columns, done here (not by the
//! paragraph widget) so that the lesson pane knows how many lines it has.

use unicode_width::UnicodeWidthStr;

/// The display width of `text` in columns.
pub fn width(text: &str) -> usize {
    UnicodeWidthStr::width(text)
}

/// `text` broken into lines of at most `max` columns: at spaces where it can,
/// inside a word only when the word alone is too long. Continuation lines
/// start with `indent` (counted in the width). Never returns no lines.
pub fn wrap(text: &str, max: usize, indent: &str) -> Vec<String> {
    let max = max.max(width(indent) + 1).max(1);
    let mut lines = Vec::new();
    let mut line = String::new();
    for word in text.split(' ').filter(|w| !w.is_empty()) {
        let prefix = if lines.is_empty() && line.is_empty() {
            ""
        } else {
            indent
        };
        let needed = if line.is_empty() {
            width(prefix) + width(word)
        } else {
            width(&line) + 1 + width(word)
        };
        if needed <= max {
            if line.is_empty() {
                line.push_str(prefix);
            } else {
                line.push(' ');
            }
            line.push_str(word);
            continue;
        }
        if !line.is_empty() {
            lines.push(std::mem::take(&mut line));
        }
        let prefix = if lines.is_empty() { "" } else { indent };
        line.push_str(prefix);
        for c in word.chars() {
            let mut buf = [0; 4];
            if width(&line) + width(c.encode_utf8(&mut buf)) > max {
                lines.push(std::mem::take(&mut line));
                line.push_str(indent);
            }
            line.push(c);
        }
    }
    if !line.is_empty() || lines.is_empty() {
        lines.push(line);
    }
    lines
}

/// `text` cut to at most `max` columns, with `…` (or `...` when `ascii`)
/// marking the cut.
pub fn truncate(text: &str, max: usize, ascii: bool) -> String {
    if width(text) <= max {
        return text.to_string();
    }
    let ellipsis = if ascii { "..." } else { "…" };
    let room = max.saturating_sub(width(ellipsis));
    let mut out = String::new();
    for c in text.chars() {
        let mut buf = [0; 4];
        if width(&out) + width(c.encode_utf8(&mut buf)) > room {
            break;
        }
        out.push(c);
    }
    if max >= width(ellipsis) {
        out.push_str(ellipsis);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wraps_at_spaces_with_a_hanging_indent() {
        assert_eq!(
            wrap("one two three four", 9, "  "),
            ["one two", "  three", "  four"]
        );
        assert_eq!(
            wrap("ζ = c/c_cr is small", 12, ""),
            ["ζ = c/c_cr", "is small"]
        );
    }

    #[test]
    fn breaks_a_word_longer_than_the_line() {
        assert_eq!(wrap("abcdefgh", 3, ""), ["abc", "def", "gh"]);
    }

    #[test]
    fn no_line_exceeds_the_width() {
        let text =
            "When ζ < 1 the discriminant is negative and the roots form a complex-conjugate pair";
        for max in 1..40 {
            for line in wrap(text, max, "  ") {
                assert!(width(&line) <= max.max(3), "{max}: {line:?}");
            }
        }
        assert_eq!(wrap("", 10, ""), [""]);
    }

    #[test]
    fn truncates_with_an_ellipsis() {
        assert_eq!(truncate("underdamped", 6, false), "under…");
        assert_eq!(truncate("underdamped", 6, true), "und...");
        assert_eq!(truncate("ok", 6, true), "ok");
        assert_eq!(truncate("underdamped", 0, false), "");
    }
}
