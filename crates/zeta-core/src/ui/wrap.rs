//! Word wrapping to a width in terminal columns, done here (not by the
//! paragraph widget) so that the lesson pane knows how many lines it has.

use unicode_width::UnicodeWidthStr;

/// The display width of `text` in columns.
pub fn width(text: &str) -> usize {
    UnicodeWidthStr::width(text)
}

/// `text` broken into lines of at most `max` columns: at spaces where it can,
/// inside a word only when the word alone is too long, and then never
/// inside a number that fits on a line of its own. Continuation lines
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
        let mut start = prefix.len();
        for c in word.chars() {
            let mut buf = [0; 4];
            if width(&line) + width(c.encode_utf8(&mut buf)) > max {
                let room = max - width(indent);
                let carried = line.split_off(break_before_number(&line, c, start, room));
                lines.push(std::mem::take(&mut line));
                line.push_str(indent);
                line.push_str(&carried);
                start = indent.len();
            }
            line.push(c);
        }
    }
    if !line.is_empty() || lines.is_empty() {
        lines.push(line);
    }
    lines
}

/// Whether `c` belongs to a number as written (`0.5261`, `1e−7`).
fn in_number(c: char) -> bool {
    c.is_ascii_digit() || c == '.'
}

/// Where to break `line` (a word too long for the line, after its first
/// `start` bytes of indent) when `next` does not fit: before the number
/// the line ends in, if `next` continues it, the line holds more than that
/// number and the number's head and `next` fit in the `room` columns of a
/// continuation line; else at its end. A number longer than a line is
/// broken.
fn break_before_number(line: &str, next: char, start: usize, room: usize) -> usize {
    if !line.ends_with(in_number) || !in_number(next) {
        return line.len();
    }
    let number = line.trim_end_matches(in_number).len();
    if number > start && line.len() - number < room {
        number
    } else {
        line.len()
    }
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
    fn a_number_is_never_broken_across_lines() {
        let line = "= 0.5261419930260242·sin(0.19122607263363425)";
        let numbers = ["0.5261419930260242", "0.19122607263363425"];
        for max in 24..line.len() {
            let wrapped = wrap(line, max, "    ");
            for number in numbers {
                assert!(
                    wrapped.iter().any(|l| l.contains(number)),
                    "{max}: {wrapped:?}"
                );
            }
            assert!(
                wrapped.iter().all(|l| width(l) <= max),
                "{max}: {wrapped:?}"
            );
        }
        // A number longer than the line itself is broken, not lost.
        assert_eq!(wrap("123456", 4, ""), ["1234", "56"]);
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
