//! ASCII mode: text and cells without Braille, box drawing or other
//! non-ASCII characters, for terminals and logs that cannot show them.

use std::borrow::Cow;

use ratatui::buffer::Buffer;

/// Unicode that zeta writes, and its ASCII spelling.
const SPELLINGS: &[(char, &str)] = &[
    ('ζ', "zeta"),
    ('ω', "w"),
    ('λ', "lambda"),
    ('σ', "sigma"),
    ('φ', "phi"),
    ('θ', "theta"),
    ('τ', "tau"),
    ('δ', "delta"),
    ('μ', "mu"),
    ('π', "pi"),
    ('Δ', "d"),
    ('√', "sqrt"),
    ('·', "*"),
    ('×', "x"),
    ('−', "-"),
    ('–', "-"),
    ('—', "-"),
    ('±', "+/-"),
    ('²', "^2"),
    ('³', "^3"),
    ('⁻', "^-"),
    ('¹', "^1"),
    ('\u{307}', "_dot"),
    // x̄, the rest value: `xbar`, never `x?`, which a masked value looks like.
    ('\u{304}', "bar"),
    ('ẋ', "x'"),
    ('ẍ', "x''"),
    ('≈', "~"),
    ('≤', "<="),
    ('≥', ">="),
    ('≠', "!="),
    ('→', "->"),
    ('←', "<-"),
    ('↑', "^"),
    ('↓', "v"),
    ('✓', "ok"),
    ('✗', "x"),
    ('▸', ">"),
    ('▏', "|"),
    ('⇧', "S-"),
    ('▶', ">"),
    ('•', "*"),
    ('…', "..."),
    ('°', " deg"),
    ('∞', "inf"),
    ('∫', "integral "),
    ('■', "#"),
    ('□', "."),
    ('┄', "-"),
    ('‖', "||"),
    ('“', "\""),
    ('”', "\""),
    ('‘', "'"),
    ('’', "'"),
];

/// Pairs spelled together, as key labels write them: `←→` is `<>`, not `<-->`.
const PAIRS: [(&str, &str); 2] = [("←→", "<>"), ("↑↓", "^v")];

/// `text` spelled in ASCII: `ωn·√(1 − ζ²)` becomes `wn*sqrt(1 - zeta^2)`.
/// Characters without a spelling become `?`.
pub fn transliterate(text: &str) -> Cow<'_, str> {
    if text.is_ascii() {
        return Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len());
    let mut text = Cow::Borrowed(text);
    for (pair, spelling) in PAIRS {
        if text.contains(pair) {
            text = Cow::Owned(text.replace(pair, spelling));
        }
    }
    for c in text.chars() {
        if c.is_ascii() {
            out.push(c);
        } else if let Some((_, spelling)) = SPELLINGS.iter().find(|(u, _)| *u == c) {
            out.push_str(spelling);
        } else if let Some(dot_count) = braille_dots(c) {
            out.push(density(dot_count));
        } else {
            out.push(box_drawing(c).unwrap_or('?'));
        }
    }
    Cow::Owned(out)
}

/// Replaces every non-ASCII cell of `buf` by one ASCII character: Braille
/// by a character as dense as its dots, box drawing by `+ - |`, anything
/// else by its spelling's first character. Applied last in ASCII mode, it
/// guarantees the frame is pure ASCII whatever a widget drew.
pub fn downgrade(buf: &mut Buffer) {
    for cell in buf.content.iter_mut() {
        let symbol = cell.symbol();
        if symbol.is_ascii() {
            continue;
        }
        let replacement = symbol.chars().next().map_or(' ', single_cell);
        cell.set_char(replacement);
    }
}

fn single_cell(c: char) -> char {
    if let Some(dots) = braille_dots(c) {
        return density(dots);
    }
    if let Some(line) = box_drawing(c) {
        return line;
    }
    SPELLINGS
        .iter()
        .find(|(u, _)| *u == c)
        .and_then(|(_, spelling)| spelling.chars().next())
        .unwrap_or('?')
}

/// The number of raised dots of a Braille pattern character.
fn braille_dots(c: char) -> Option<u32> {
    let code = c as u32;
    (0x2800..=0x28FF)
        .contains(&code)
        .then(|| (code - 0x2800).count_ones())
}

fn density(dots: u32) -> char {
    match dots {
        0 => ' ',
        1..=2 => '.',
        3..=5 => '*',
        _ => '#',
    }
}

fn box_drawing(c: char) -> Option<char> {
    match c {
        '─' | '━' | '┄' | '┈' | '═' | '╌' => Some('-'),
        '│' | '┃' | '┆' | '┊' | '║' | '╎' => Some('|'),
        '┌' | '┐' | '└' | '┘' | '├' | '┤' | '┬' | '┴' | '┼' | '╭' | '╮' | '╯' | '╰' | '┏' | '┓'
        | '┗' | '┛' | '╔' | '╗' | '╚' | '╝' | '┣' | '┫' | '┳' | '┻' | '╋' => {
            Some('+')
        }
        '▀' | '▄' | '█' | '▌' | '▐' | '░' | '▒' | '▓' => Some('#'),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ratatui::layout::Rect;

    #[test]
    fn spells_formulas_in_ascii() {
        assert_eq!(
            transliterate("ωd = ωn·√(1 − ζ²)"),
            "wd = wn*sqrt(1 - zeta^2)"
        );
        assert_eq!(
            transliterate("λ1,2 = −2.500 ± j19.843"),
            "lambda1,2 = -2.500 +/- j19.843"
        );
        assert_eq!(transliterate("plain"), "plain");
        assert_eq!(transliterate("θ\u{307}0"), "theta_dot0");
        assert_eq!(transliterate("x\u{304} = 12.5"), "xbar = 12.5");
        assert_eq!(
            transliterate("←→/hl step · ↑↓ select"),
            "<>/hl step * ^v select"
        );
    }

    #[test]
    fn every_cell_becomes_ascii() {
        let mut buf = Buffer::empty(Rect::new(0, 0, 6, 1));
        for (x, symbol) in ["⣿", "⠁", "─", "┼", "ζ", "\u{1F600}"].iter().enumerate() {
            buf[(x as u16, 0)].set_symbol(symbol);
        }
        downgrade(&mut buf);
        let row: String = (0..6).map(|x| buf[(x, 0)].symbol().to_string()).collect();
        assert_eq!(row, "#.-+z?");
    }
}
