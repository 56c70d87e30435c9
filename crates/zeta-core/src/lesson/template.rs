//! Lesson text that follows the student's numbers. In a step's text, its
//! `after`, the exercise's question, hints, explanation and mistakes' words,
//! the preset names and values and the summary:
//!
//! - `{expr}` is the value of a lesson expression at the lesson's starting
//!   values (the student's own when they are drawn), in the step's scope,
//!   as substituted numbers are shown (`0.125`, `19.843`, `−2.5`); `{expr:N}`
//!   with exactly N decimals. In a preset's value it is the exact number.
//! - `{drawn: …}` is shown only when the numbers are drawn for a student,
//!   `{undrawn: …}` only when they are not (the lesson's own numbers); the
//!   text inside may hold `{expr}`: "the tutorial's bob has 2 kg{drawn:;
//!   yours has {m} kg}".
//! - `{{` and `}}` are a brace.
//!
//! Text without a brace is shown as written.

use crate::expr::Expr;
use crate::format::{self, number_text};

use super::eval_error::EvalError;
use super::step_scope::StepScope;

/// The most decimals `{expr:N}` may ask for.
const MAX_DECIMALS: usize = 12;

/// A parsed template.
#[derive(Debug, Clone, PartialEq)]
pub struct Template {
    parts: Vec<Part>,
}

#[derive(Debug, Clone, PartialEq)]
enum Part {
    Text(String),
    Value {
        expr: Expr,
        decimals: Option<usize>,
    },
    /// Shown only when the numbers are drawn (`true`) or only when not.
    When(bool, Vec<Part>),
}

/// Why a template cannot be read: the message and its column (from 1, in
/// characters).
#[derive(Debug, Clone, PartialEq)]
pub struct TemplateError {
    pub column: usize,
    pub message: String,
}

/// Where the rendered text goes: prose shows numbers for people, an
/// expression (a preset's value) needs them exactly.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    Prose,
    Exact,
}

/// Whether `text` needs rendering at all.
pub fn is_template(text: &str) -> bool {
    text.contains(['{', '}'])
}

impl Template {
    pub fn parse(text: &str) -> Result<Template, TemplateError> {
        let chars: Vec<char> = text.chars().collect();
        let mut at = 0;
        let parts = parse_parts(&chars, &mut at, false)?;
        Ok(Template { parts })
    }

    /// The text with every `{…}` replaced, at the names of `scope`;
    /// `drawn` when the numbers are the student's own. The error names the
    /// `{…}` without a value and why.
    pub fn render(&self, scope: &StepScope, drawn: bool, style: Style) -> Result<String, String> {
        let mut out = String::new();
        render_parts(&self.parts, scope, drawn, style, &mut out)?;
        Ok(out)
    }

    /// The names the template's expressions use.
    pub fn variables(&self) -> Vec<String> {
        let mut names = Vec::new();
        collect_variables(&self.parts, &mut names);
        names
    }
}

fn collect_variables(parts: &[Part], names: &mut Vec<String>) {
    for part in parts {
        match part {
            Part::Text(_) => {}
            Part::Value { expr, .. } => names.extend(expr.variables()),
            Part::When(_, inner) => collect_variables(inner, names),
        }
    }
}

fn render_parts(
    parts: &[Part],
    scope: &StepScope,
    drawn: bool,
    style: Style,
    out: &mut String,
) -> Result<(), String> {
    for part in parts {
        match part {
            Part::Text(text) => out.push_str(text),
            Part::Value { expr, decimals } => {
                let value = scope
                    .evaluate(expr)
                    .map_err(|e: EvalError| format!("{{{}}}: {}", expr.source(), e.message()))?;
                out.push_str(&match (style, decimals) {
                    (Style::Exact, _) => number_text(value),
                    (Style::Prose, None) => format::typeset_compact(value),
                    (Style::Prose, Some(n)) => {
                        format::fixed(value, *n).replace('-', &format::MINUS.to_string())
                    }
                });
            }
            Part::When(when, inner) if *when == drawn => {
                render_parts(inner, scope, drawn, style, out)?
            }
            Part::When(..) => {}
        }
    }
    Ok(())
}

/// The parts from `*at` to the end (or, `inside` a `{drawn: …}`, to its
/// closing brace, which is consumed).
fn parse_parts(chars: &[char], at: &mut usize, inside: bool) -> Result<Vec<Part>, TemplateError> {
    let mut parts = Vec::new();
    let mut text = String::new();
    while *at < chars.len() {
        let c = chars[*at];
        let next = chars.get(*at + 1).copied();
        match c {
            '{' if next == Some('{') => {
                text.push('{');
                *at += 2;
            }
            '}' if next == Some('}') => {
                text.push('}');
                *at += 2;
            }
            '}' if inside => {
                *at += 1;
                push_text(&mut parts, &mut text);
                return Ok(parts);
            }
            '}' => {
                return Err(TemplateError {
                    column: *at + 1,
                    message: "a '}' without its '{' (write }} for a brace)".to_string(),
                });
            }
            '{' => {
                push_text(&mut parts, &mut text);
                parts.push(parse_brace(chars, at)?);
            }
            c => {
                text.push(c);
                *at += 1;
            }
        }
    }
    if inside {
        return Err(TemplateError {
            column: chars.len() + 1,
            message: "a '{drawn: …' or '{undrawn: …' without its closing '}'".to_string(),
        });
    }
    push_text(&mut parts, &mut text);
    Ok(parts)
}

fn push_text(parts: &mut Vec<Part>, text: &mut String) {
    if !text.is_empty() {
        parts.push(Part::Text(std::mem::take(text)));
    }
}

/// The `{…}` at `*at` (its opening brace).
fn parse_brace(chars: &[char], at: &mut usize) -> Result<Part, TemplateError> {
    let open = *at;
    *at += 1;
    let rest: String = chars[*at..].iter().collect();
    for (keyword, when) in [("drawn:", true), ("undrawn:", false)] {
        if let Some(after) = rest.strip_prefix(keyword) {
            *at += keyword.chars().count();
            // One space after the colon is the template's, not the text's.
            if after.starts_with(' ') {
                *at += 1;
            }
            return Ok(Part::When(when, parse_parts(chars, at, true)?));
        }
    }
    let Some(length) = chars[*at..].iter().position(|&c| c == '}') else {
        return Err(TemplateError {
            column: open + 1,
            message: "a '{' without its '}' (write {{ for a brace)".to_string(),
        });
    };
    let inner: String = chars[*at..*at + length].iter().collect();
    let start = *at;
    *at += length + 1;
    let (source, decimals) = match inner.rsplit_once(':') {
        Some((source, digits))
            if !digits.trim().is_empty() && digits.trim().chars().all(|c| c.is_ascii_digit()) =>
        {
            let decimals: usize = digits.trim().parse().unwrap_or(usize::MAX);
            if decimals > MAX_DECIMALS {
                return Err(TemplateError {
                    column: start + source.chars().count() + 2,
                    message: format!("at most {MAX_DECIMALS} decimals, got {}", digits.trim()),
                });
            }
            (source, Some(decimals))
        }
        _ => (inner.as_str(), None),
    };
    let expr = Expr::parse(source).map_err(|e| TemplateError {
        column: start + 1 + e.position().unwrap_or(0),
        message: format!("{{{inner}}}: {}", e.kind()),
    })?;
    Ok(Part::Value { expr, decimals })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lesson::Setting;
    use crate::physics::Params;

    fn render(text: &str, drawn: bool) -> String {
        let setting = Setting::theory(&Params::REFERENCE).unwrap();
        let scope = StepScope::new(&setting);
        Template::parse(text)
            .unwrap()
            .render(&scope, drawn, Style::Prose)
            .unwrap()
    }

    #[test]
    fn values_are_shown_as_substituted_numbers_or_with_fixed_decimals() {
        assert_eq!(
            render("c = {c} N·s/m, ζ = {zeta}", false),
            "c = 0.5 N·s/m, ζ = 0.125"
        );
        assert_eq!(render("{-c/(2*m)}", false), "−2.5");
        assert_eq!(render("{2*sqrt(k*m):3}", false), "4.000");
        assert_eq!(render("{omega_d}", false), "19.843");
        assert_eq!(render("a {{set}} stays", false), "a {set} stays");
    }

    #[test]
    fn drawn_and_undrawn_parts_follow_whose_numbers_they_are() {
        let text = "the tutorial's bob has 2 kg{drawn: ; yours has {m} kg}.";
        assert_eq!(render(text, false), "the tutorial's bob has 2 kg.");
        assert_eq!(
            render(text, true),
            "the tutorial's bob has 2 kg; yours has 0.1 kg."
        );
        let either = "{undrawn:the tutorial's}{drawn:your} curve";
        assert_eq!(render(either, false), "the tutorial's curve");
        assert_eq!(render(either, true), "your curve");
    }

    #[test]
    fn exact_values_for_expressions() {
        let setting = Setting::theory(&Params::REFERENCE).unwrap();
        let scope = StepScope::new(&setting);
        let template = Template::parse("-{v0}").unwrap();
        assert_eq!(template.render(&scope, true, Style::Exact).unwrap(), "-10");
        let template = Template::parse("{omega_d}").unwrap();
        let exact = template.render(&scope, true, Style::Exact).unwrap();
        assert_eq!(
            exact.parse::<f64>().unwrap(),
            setting.physics().derived().omega_d.unwrap()
        );
    }

    #[test]
    fn a_bad_template_says_where() {
        let error = |text| Template::parse(text).unwrap_err();
        assert_eq!(error("a {c").column, 3);
        assert_eq!(error("a } b").column, 3);
        assert!(error("{drawn: yours").message.contains("closing"));
        let bad = error("x {2*} y");
        assert!(bad.message.starts_with("{2*}: "), "{}", bad.message);
        assert!(error("{c:20}").message.contains("at most 12"));
        assert!(!is_template("plain text"));
        assert!(is_template("{c}"));
    }

    #[test]
    fn undefined_names_are_an_error_when_rendered() {
        let setting = Setting::theory(&Params::REFERENCE).unwrap();
        let scope = StepScope::new(&setting);
        let template = Template::parse("{nosuch}").unwrap();
        let error = template.render(&scope, false, Style::Prose).unwrap_err();
        assert_eq!(error, "{nosuch}: unknown name 'nosuch'");
        assert_eq!(template.variables(), ["nosuch"]);
    }
}
