//! What a question gives: the names a student's answer may use (the
//! lesson's parameters, and any the exercise adds), and the reason an
//! answer that uses another name is not graded.

use crate::expr::{Expr, Token, builtin_constant, is_builtin_function};

use super::names::display_name;

/// The names of `answer` that are neither given nor built in, in order
/// and without repeats (variables and functions alike).
pub fn not_given(answer: &Expr, given: &[String]) -> Vec<String> {
    let mut names: Vec<String> = Vec::new();
    for token in answer.rpn() {
        let name = match token {
            Token::Var(name) if builtin_constant(name).is_none() => name,
            Token::Func(name, _) if !is_builtin_function(name) => name,
            _ => continue,
        };
        if !given.iter().any(|g| g == name) && !names.iter().any(|n| n == name) {
            names.push(name.clone());
        }
    }
    names
}

/// Why a name that is not given is refused, naming the `given` set: "ζ is
/// what the question asks for: work it out from m, c and k" when `asked`,
/// else "c_cr is not given by the question: use only m, c and k".
pub fn refusal(name: &str, asked: bool, given: &[String]) -> String {
    let shown = display_name(name);
    let given = listed(given);
    if asked {
        format!("{shown} is what the question asks for: work it out from {given}")
    } else {
        format!("{shown} is not given by the question: use only {given}")
    }
}

/// Why a lesson parameter's name alone is not graded: "c is the value you
/// set; type its number".
pub fn bare_parameter(name: &str) -> String {
    format!(
        "{} is the value you set; type its number",
        display_name(name)
    )
}

/// `m, c and k`, each name as shown.
pub fn listed(names: &[String]) -> String {
    let shown: Vec<String> = names.iter().map(|n| display_name(n)).collect();
    match shown.split_last() {
        None => "the numbers in the question".to_string(),
        Some((last, [])) => last.clone(),
        Some((last, rest)) => format!("{} and {last}", rest.join(", ")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn given() -> Vec<String> {
        ["m", "c", "k"].map(String::from).to_vec()
    }

    #[test]
    fn derived_names_and_lesson_functions_are_not_given() {
        let answer = Expr::parse("c/c_cr + sqrt(k)*pi + x(0) + c_cr").unwrap();
        assert_eq!(not_given(&answer, &given()), ["c_cr", "x"]);
        assert!(not_given(&Expr::parse("2*sqrt(k*m)").unwrap(), &given()).is_empty());
    }

    #[test]
    fn the_reason_names_what_to_work_from() {
        assert_eq!(
            refusal("zeta", true, &given()),
            "ζ is what the question asks for: work it out from m, c and k"
        );
        assert_eq!(
            refusal("omega_n", false, &["k".into(), "m".into()]),
            "ωn is not given by the question: use only k and m"
        );
        assert_eq!(listed(&["theta0".into()]), "θ0");
    }
}
