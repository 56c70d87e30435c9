//! How a lesson name is shown to the student: `omega_d` → ωd, `lambda1` → λ1.

use crate::expr::symbol_for;

/// The name as shown: its symbol when it has one ([`symbol_for`]: `omega_n`
/// → ωn, `zeta` → ζ); otherwise, when it starts with a symbol's name
/// followed by digits or `_`, the symbol with the rest as its subscript
/// (`lambda1` → λ1, `lambda_re` → λre, and `_` between digits becomes a
/// comma: `lambda1_2` → λ1,2); otherwise the name as written (`c_cr`, `T_d`).
///
/// ```
/// use zeta_core::lesson::display_name;
/// assert_eq!(display_name("omega_d"), "ωd");
/// assert_eq!(display_name("lambda1_2"), "λ1,2");
/// assert_eq!(display_name("c_cr"), "c_cr");
/// ```
pub fn display_name(name: &str) -> String {
    if let Some(symbol) = symbol_for(name) {
        return symbol;
    }
    let Some(split) = name.find(|c: char| c.is_ascii_digit() || c == '_') else {
        return name.to_string();
    };
    let (base, rest) = name.split_at(split);
    let Some(symbol) = symbol_for(base) else {
        return name.to_string();
    };
    let rest = rest.strip_prefix('_').unwrap_or(rest);
    // `theta_dot0` is θ̇0: a combining dot above for a time derivative.
    match rest.strip_prefix("dot") {
        Some(index) => symbol + "\u{307}" + &subscript(index),
        None => symbol + &subscript(rest),
    }
}

/// `rest` with every `_` between two digits made a comma.
fn subscript(rest: &str) -> String {
    let chars: Vec<char> = rest.chars().collect();
    chars
        .iter()
        .enumerate()
        .map(|(i, &c)| {
            let between_digits = i > 0
                && chars[i - 1].is_ascii_digit()
                && chars.get(i + 1).is_some_and(char::is_ascii_digit);
            if c == '_' && between_digits { ',' } else { c }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn symbols_subscripts_and_plain_names() {
        assert_eq!(display_name("zeta"), "ζ");
        assert_eq!(display_name("omega_n"), "ωn");
        assert_eq!(display_name("pi"), "π");
        assert_eq!(display_name("tau2"), "τ2");
        assert_eq!(display_name("lambda_im"), "λim");
        assert_eq!(display_name("theta_dot0"), "θ\u{307}0");
        assert_eq!(display_name("lambda_1_2"), "λ1,2");
        assert_eq!(display_name("x0"), "x0");
        assert_eq!(display_name("T_d"), "T_d");
        assert_eq!(display_name("E0"), "E0");
        assert_eq!(display_name("zetas"), "zetas");
    }
}
