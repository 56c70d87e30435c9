//! Markdown for pasting into a report: pipe tables whose cells cannot break
//! the table, and fenced blocks.

use std::fmt::Write as _;

/// A pipe table: the header row, the `---` row, then one row each.
pub fn table<const N: usize>(header: [&str; N], rows: &[[String; N]]) -> String {
    let mut out = line(header.iter().map(|h| cell(h)));
    out.push_str(&line(header.iter().map(|_| "---".to_string())));
    for row in rows {
        out.push_str(&line(row.iter().map(|c| cell(c))));
    }
    out
}

/// `| a | b |` and a line break.
fn line(cells: impl Iterator<Item = String>) -> String {
    let mut out = String::from("|");
    for cell in cells {
        let _ = write!(out, " {cell} |");
    }
    out.push('\n');
    out
}

/// `text` as one table cell: `|` escaped (`peak \|x\|`), line breaks as spaces.
fn cell(text: &str) -> String {
    text.replace('|', "\\|").replace('\n', " ")
}

/// `lines` in a fenced block, shown as written (formulas keep their spacing).
pub fn fenced(lines: &[String]) -> String {
    format!("```text\n{}\n```\n", lines.join("\n"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_cannot_break_the_table() {
        let rows = [["peak |x|".to_string(), "a\nb".to_string()]];
        assert_eq!(
            table(["figure", "value"], &rows),
            "| figure | value |\n| --- | --- |\n| peak \\|x\\| | a b |\n"
        );
        assert_eq!(fenced(&["x = 1".to_string()]), "```text\nx = 1\n```\n");
    }
}
